"""Arrays in, arrays out, as numpy and scipy do (issue 18 §2): shapes, scalars, ``out=``, the
calculus on Curve (integrals over the extrapolation), scipy's B-spline order, the bundled examples."""

from __future__ import annotations

import os
from typing import Any

import numpy as np
import pytest
from conftest import assert_same_values
from scipy.interpolate import BSpline, make_interp_spline
from scipy.spatial.transform import Rotation

import motioncurves as mc
from motioncurves import Clip, Curve, Extrapolation, Key, museum
from motioncurves.bspline import BSplineCurve
from motioncurves.keys import EASING_INTERPS, EASINGS, TANGENTS
from motioncurves.piecewise import Piecewise
from motioncurves.quaternion import QuaternionCurve, QuaternionKey

MODES = ("constant", "linear", "cycle", "cycle_offset", "oscillate")


def random_curve(seed: int, interps: tuple[str, ...] | None = None) -> Curve:
    """Seeded: every interpolation, tangent mode, dual values, weighted or not, each extrapolation
    mode on each side with counts, ``beyond`` rules and explicit slopes."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 7))
    t = np.cumsum(rng.uniform(0.5, 6.0, n)) + rng.uniform(-10, 10)
    pool = interps or ("constant", "step_next", "linear", "bezier", "bezier", "bezier", *EASING_INTERPS)
    keys = []
    for i in range(n):
        interp = str(rng.choice(pool))
        tangent = str(rng.choice(TANGENTS))
        kw: dict[str, Any] = {}
        if tangent in ("free", "aligned"):
            a, b = rng.uniform(0.1, 1.5, 2)
            kw = {"in_handle": (-a, float(rng.normal() * a)), "out_handle": (b, float(rng.normal() * b))}
            if tangent == "aligned":
                kw["out_handle"] = (b, -kw["in_handle"][1] * b / a)
        if interp in EASING_INTERPS:
            kw["easing"] = str(rng.choice(EASINGS))
        v_in = float(rng.normal()) if i > 0 and rng.uniform() < 0.2 else None
        keys.append(Key(float(t[i]), float(rng.normal(0, 3)), interp=interp, tangent=tangent, v_in=v_in, **kw))

    def side() -> Extrapolation:
        mode = str(rng.choice(MODES))
        if mode == "linear":
            return Extrapolation("linear", slope=float(rng.normal()) if rng.uniform() < 0.5 else None)
        if mode in ("cycle", "cycle_offset", "oscillate"):
            count = int(rng.integers(1, 4)) if rng.uniform() < 0.4 else None
            beyond = str(rng.choice(["constant", "linear"])) if count else "constant"
            return Extrapolation(mode, count=count, beyond=beyond, seam=str(rng.choice(["near", "far", "start"])))
        return Extrapolation(mode)

    return Curve(keys, weighted=bool(rng.uniform() < 0.7), pre=side(), post=side())


def reference_integral(f: Any, breaks: np.ndarray, a: float, b: float) -> float:
    """Adaptive Gauss-Legendre of the curve as evaluated (independent of the closed forms under
    test): pieces between every image of every breakpoint under the repetitions (straight and
    mirrored), bisected until the 16- and 32-point rules agree to 1e-13 of the piece's scale."""
    t0, t1 = float(breaks[0]), float(breaks[-1])
    p = t1 - t0
    lo, hi = min(a, b), max(a, b)
    js = np.arange(np.floor((lo - t1) / p) - 1, np.ceil((hi - t0) / p) + 2)
    images = np.concatenate([(breaks[None, :] + js[:, None] * p).ravel(),
                             ((t0 + t1 - breaks)[None, :] + js[:, None] * p).ravel()])
    cuts = np.unique(np.concatenate([[lo, hi], images[(images > lo) & (images < hi)]]))
    left, right = cuts[:-1], cuts[1:]
    x16, w16 = np.polynomial.legendre.leggauss(16)
    x32, w32 = np.polynomial.legendre.leggauss(32)
    scale = float(np.max(np.abs(f(np.linspace(lo, hi, 4001))))) or 1.0

    def rule(x: np.ndarray, w: np.ndarray, l_: np.ndarray, r_: np.ndarray) -> np.ndarray:
        mid, half = (l_ + r_) / 2, (r_ - l_) / 2
        vals = np.asarray(f((mid[:, None] + half[:, None] * x[None, :]).ravel())).reshape(len(mid), len(x))
        return np.asarray(half * (vals @ w))

    total = 0.0
    for _ in range(80):
        g16, g32 = rule(x16, w16, left, right), rule(x32, w32, left, right)
        # converged, or so narrow that whatever it holds is below the test's tolerance
        ok = (np.abs(g32 - g16) <= 1e-13 * scale * (right - left)) | (right - left <= 1e-12 * (hi - lo))
        total += float(np.sum(g32[ok]))
        left, right = left[~ok], right[~ok]
        if not len(left):
            break
        mid = (left + right) / 2
        left, right = np.concatenate([left, mid]), np.concatenate([mid, right])
    else:
        raise AssertionError("the reference quadrature did not converge")
    return total if b >= a else -total


# -------------------------------------------------------------------------------------------------
# integrals over the extrapolation
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(40))
def test_integrate_over_the_extrapolation_matches_quadrature(seed: int) -> None:
    c = random_curve(seed)
    b = c.piecewise.breaks
    t0, t1 = float(b[0]), float(b[-1])
    p = t1 - t0
    rng = np.random.default_rng(1000 + seed)
    span = float(np.ptp(c(np.linspace(t0 - 3 * p, t1 + 3 * p, 2001)))) or 1.0
    for lo, hi in [(t0 - 2.5 * p, t1 + 2.5 * p), (t1 + 0.3 * p, t1 + 4.1 * p), (t0 - 3.7 * p, t0 - 0.2 * p),
                   tuple(rng.uniform(t0 - 3 * p, t1 + 3 * p, 2)), (t1, t1 + 2 * p), (t0 - 2 * p, t0)]:
        got = c.integrate(lo, hi)
        want = reference_integral(c, b, lo, hi)
        scale = span * abs(hi - lo) + abs(want)
        assert abs(got - want) <= 1e-9 * scale, (seed, lo, hi, got, want, c.pre, c.post)


@pytest.mark.parametrize("mode", ["cycle", "oscillate"])
def test_a_cycling_curve_over_two_periods_is_twice_its_keyed_integral(mode: str) -> None:
    for name in ("walk_cycle", "bouncing_ball", "cusp", "elastic_settle", "natural_spline"):
        c = museum.get(name)
        assert isinstance(c, Curve)
        c = c.replace(pre=mode, post=mode)
        t0, t1 = c.keys[0].t, c.keys[-1].t
        inner = c.integrate(t0, t1)
        assert c.integrate(t0, t0 + 2 * (t1 - t0)) == pytest.approx(2 * inner, rel=1e-12, abs=1e-12)
        assert c.integrate(t0 - 2 * (t1 - t0), t0) == pytest.approx(2 * inner, rel=1e-12, abs=1e-12)


def test_integrate_cycle_offset_and_counts_in_closed_form() -> None:
    # a ramp 0 -> 1 over [0, 1]: cycle_offset makes the line t everywhere, so the integral is b^2/2 - a^2/2
    ramp = Curve([Key(0, 0.0, interp="linear"), Key(1, 1.0, interp="linear")], pre="cycle_offset", post="cycle_offset")
    for a, b in [(-3.25, 4.5), (2.0, 7.0), (-5.5, -1.25)]:
        assert ramp.integrate(a, b) == pytest.approx((b * b - a * a) / 2, rel=1e-13)
    # two repetitions, then a line from the last key (value 1 at t = 1, slope 1 of the linear key)
    counted = ramp.replace(post=Extrapolation("cycle", count=2, beyond="linear"))
    # [1, 3]: two ramps of area 1/2; [3, 4]: the line 1 + (t - 1), from 3 to 4
    assert counted.integrate(1.0, 4.0) == pytest.approx(1.0 + 3.5, rel=1e-13)
    assert counted.integrate(4.0, 1.0) == pytest.approx(-4.5, rel=1e-13)


def test_integrate_refuses_what_is_not_defined() -> None:
    c = museum.get("walk_cycle")
    with pytest.raises(ValueError, match="finite"):
        c.integrate(0.0, np.inf)
    bounded = Piecewise.from_poly([0.0, 1.0, 2.0], [[0.0, 1.0], [1.0, 0.0]], bounded=True)
    assert bounded.integrate(0.0, 2.0) == pytest.approx(1.5)
    with pytest.raises(ValueError, match="bounded"):
        bounded.integrate(0.0, 3.0)


def test_extend_integrates_the_continued_end_polynomials_as_scipy_does() -> None:
    sp = make_interp_spline([0.0, 1.0, 2.5, 4.0], [0.0, 2.0, -1.0, 1.0], k=3)
    from scipy.interpolate import PPoly

    pp = PPoly.from_spline(sp)
    pw = Piecewise.from_ppoly(pp)
    for a, b in [(-2.0, 6.0), (5.0, 7.0), (-3.0, -1.0)]:
        assert pw.integrate(a, b) == pytest.approx(float(pp.integrate(a, b)), rel=1e-11)


def test_curve_calculus_delegates_to_the_engine() -> None:
    c = museum.get("natural_spline")
    assert isinstance(c, Curve)
    pw = c.piecewise
    t = np.linspace(*pw.domain, 97)
    # the same engine segments, on one evaluation path (the kernels may load between two calls)
    np.testing.assert_array_equal(c.derivative(2)(t, fast=False), pw.derivative(2)(t, fast=False))
    np.testing.assert_allclose(c.derivative()(t), c(t, 1), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(c.antiderivative(2)(t, fast=False), pw.antiderivative(2)(t, fast=False))
    np.testing.assert_array_equal(c.roots(0.5), pw.roots(0.5))
    np.testing.assert_array_equal(c.extrema()[0], pw.extrema()[0])
    bez = museum.get("overshoot")
    with pytest.raises(ValueError, match="polynomial"):
        bez.derivative()
    assert isinstance(bez, Curve) and len(bez.extrema()[0]) >= 3


# -------------------------------------------------------------------------------------------------
# shapes: scalars, 0-d arrays, N-d arrays, out=
# -------------------------------------------------------------------------------------------------


def rotation_clip() -> Clip:
    q = QuaternionCurve((QuaternionKey(0, (0, 0, 0, 1)), QuaternionKey(10, (0, 0.6, 0, 0.8)),
                         QuaternionKey(20, (0.48, 0, 0.6, 0.64))), post="cycle")
    return Clip({"a": museum.get("walk_cycle"), "spin": q, "b": museum.get("elastic_settle")})


def test_clip_sample_keeps_the_shape_of_times() -> None:
    clip = rotation_clip()
    assert clip.names == ("a", "spin.x", "spin.y", "spin.z", "spin.w", "b")
    t = np.linspace(-5, 30, 24).reshape(2, 3, 4)
    got = clip.sample(t)
    assert got.shape == (6, 2, 3, 4)
    # shapes, and the same values: two calls, either of which may run in the kernels (their
    # background load may finish between them), so to the paths' agreement, not bit for bit
    assert_same_values(got.reshape(6, -1), clip.sample(t.ravel()))
    assert clip.sample(7.5).shape == (6,)
    assert_same_values(clip.sample(7.5), clip.sample([7.5])[:, 0])
    assert clip.sample(np.array(7.5)).shape == (6,)
    assert clip.sample([]).shape == (6, 0)
    d = clip.sample_dict(t, 1)
    assert d["spin.w"].shape == (2, 3, 4)


def test_clip_sample_out_follows_numpy() -> None:
    clip = rotation_clip()
    t = np.linspace(0, 25, 12).reshape(3, 4)
    want = clip.sample(t)
    out = np.empty((6, 3, 4))
    assert clip.sample(t, out=out) is out
    assert_same_values(out, want)  # (another call: either path, see assert_same_values)
    strided = np.empty((6, 3, 8))[:, :, ::2]
    assert clip.sample(t, out=strided) is strided
    assert_same_values(strided, want)
    f32 = np.empty((6, 3, 4), np.float32)  # would round every value to 7 digits: refused, as numpy.dot does
    with pytest.raises(TypeError, match=r"out has dtype float32; it must be float64"):
        clip.sample(t, out=f32)
    with pytest.raises(ValueError, match=r"shape \(6, 12\); the result has shape \(6, 3, 4\)"):
        clip.sample(t, out=np.empty((6, 12)))
    with pytest.raises(TypeError, match="int64"):
        clip.sample(t, out=np.empty((6, 3, 4), np.int64))
    with pytest.raises(TypeError, match="numpy array"):
        clip.sample(t, out=[[0.0]])  # type: ignore[arg-type]
    frames = clip.sample_frames(0, 4, subframes=3)
    assert frames.shape == (6, 5, 3)


def test_quaternion_curve_is_callable_as_scipy_rotations() -> None:
    clip = rotation_clip()
    q = clip.channels["spin"]
    t = np.linspace(-3, 45, 30).reshape(5, 6)
    got = q(t)
    assert got.shape == (5, 6, 4)
    assert_same_values(got.reshape(-1, 4), q.evaluate(t.ravel()).T)  # (either path, see assert_same_values)
    assert_same_values(np.moveaxis(got, -1, 0), clip.sample(t)[1:5])
    r = Rotation.from_quat(got.reshape(-1, 4))
    np.testing.assert_allclose(r.as_quat(canonical=False), got.reshape(-1, 4), atol=1e-12)
    assert q(5.0).shape == (4,) and q(np.array(5.0)).shape == (4,)
    assert q(t, 1).shape == (5, 6, 4)
    out = np.zeros((5, 6, 4))
    assert q(t, out=out) is out
    assert_same_values(out, got)
    with pytest.raises(ValueError, match="shape"):
        q(t, out=np.zeros((30, 4)))
    comp = clip["spin.y"]
    assert isinstance(comp(5.0), float)
    assert comp(np.array(5.0)).shape == ()


CHANNELS = {
    "curve": lambda: museum.get("bouncing_ball"),
    "bezier": lambda: museum.get("overshoot"),
    "bspline": lambda: museum.get("quintic_bspline"),
    "piecewise": lambda: museum.get("natural_spline").piecewise,
    "bounded": lambda: Piecewise.from_poly([0.0, 1.0, 3.0], [[0.0, 1.0], [1.0, -0.5]], bounded=True),
}


@pytest.mark.parametrize("kind", list(CHANNELS))
def test_scalars_zero_d_arrays_and_out(kind: str) -> None:
    ch = CHANNELS[kind]()
    x = 0.75
    v = ch(x)
    assert type(v) is float
    assert type(ch(1)) is float and type(ch(np.float64(x))) is float
    z = ch(np.array(x))
    assert isinstance(z, np.ndarray) and z.shape == () and z.dtype == np.float64
    assert float(z) == pytest.approx(v, abs=1e-12)
    t = np.linspace(-1, 2, 12).reshape(4, 3)
    full = ch(t)
    assert isinstance(full, np.ndarray) and full.shape == (4, 3)
    out = np.full((4, 3), -7.0)
    assert ch(t, out=out) is out
    assert_same_values(out, full)  # another call: either path (see assert_same_values)
    o0 = np.empty(())
    assert ch(x, out=o0) is o0 and float(o0) == pytest.approx(v, abs=1e-12)
    d1 = np.empty((4, 3))
    ch(t, 1, out=d1)
    assert_same_values(d1, ch(t, 1))
    with pytest.raises(ValueError, match="shape"):
        ch(t, out=np.empty(12))
    with pytest.raises(TypeError, match="dtype"):
        ch(t, out=np.empty((4, 3), bool))


# -------------------------------------------------------------------------------------------------
# scipy's B-spline order
# -------------------------------------------------------------------------------------------------


def test_bspline_takes_scipys_order_by_keyword_and_from_scipy() -> None:
    sp = make_interp_spline([0.0, 1.0, 2.0, 3.5, 5.0], [0.0, 2.0, -1.0, 0.5, 1.0], k=3)
    t, c, k = sp.tck
    ours = BSplineCurve(k, t, c)
    assert BSplineCurve(t=t, c=c, k=k) == ours
    assert BSplineCurve(k, c=c, t=t) == ours
    assert BSplineCurve.from_scipy(sp) == ours
    assert BSplineCurve.from_scipy(sp, post="cycle").post.mode == "cycle"
    x = np.linspace(0, 5, 41)
    np.testing.assert_allclose(BSplineCurve(t=t, c=c, k=k)(x), sp(x), rtol=0, atol=1e-12)
    assert BSplineCurve.from_scipy(BSpline(t, c, k)).replace(unit="deg").unit == "deg"
    with pytest.raises(TypeError, match="both degree and k"):
        BSplineCurve(3, t, c, k=3)
    with pytest.raises(TypeError, match="needs control"):
        BSplineCurve(t=t, k=k)


# -------------------------------------------------------------------------------------------------
# the bundled examples
# -------------------------------------------------------------------------------------------------


def test_examples_open_from_any_directory(tmp_path: Any) -> None:
    here = os.getcwd()
    os.chdir(tmp_path)
    try:
        p = mc.examples.path("bouncing_ball")
        assert p.is_file() and p.name == "bouncing_ball.json"
        assert mc.examples.path("bouncing_ball.json") == p
        clip = mc.load_example("bouncing_ball")
        assert clip.names == ("ball.tx", "ball.ty", "ball.sy")
        assert set(mc.examples.names()) >= {"bouncing_ball", "walk_cycle", "camera_move"}
        with pytest.raises(ValueError, match="no bundled example 'nope'; the examples are blinking_light"):
            mc.load_example("nope")
    finally:
        os.chdir(here)


# -------------------------------------------------------------------------------------------------
# errors from Python calls
# -------------------------------------------------------------------------------------------------


def test_a_free_end_key_needs_no_unused_outer_handle() -> None:
    last = Key(10, 1.0, tangent="free", in_handle=(-2.0, 0.5))
    first = Key(0, 0.0, tangent="free", out_handle=(3.0, 1.0))
    c = Curve([first, last], post="cycle")
    hin, hout = c.handles
    np.testing.assert_array_equal(hin[0], [-3.0, -1.0])  # mirrors the inner handle
    np.testing.assert_array_equal(hout[1], [2.0, -0.5])
    assert np.isfinite(c(np.linspace(-20, 30, 11))).all()
    back = mc.loads(mc.format.dumps(Clip({"x": c})))["x"]
    np.testing.assert_array_equal(back(np.linspace(-20, 30, 11)), c(np.linspace(-20, 30, 11)))
    # a linear extrapolation takes its slope from that handle: then it is needed, and said so
    with pytest.raises(mc.FormatError) as e:
        Curve([first, last], post="linear")
    assert str(e.value) == ("key 1, field out_handle: a free tangent needs its handle: give out_handle=(dt, dv) "
                            "(the linear extrapolation after the keys takes its slope)")
    assert Curve([first, last], post=Extrapolation("linear", slope=0.5))(12.0) == pytest.approx(2.0)
    # a linear last key: the chord's slope (Blender's rule), no handle needed
    assert Curve([first, last.replace(interp="linear")], post="linear")(12.0) == pytest.approx(1.2)


def test_python_errors_name_python_parameters_and_plain_numbers() -> None:
    with pytest.raises(mc.FormatError) as e:
        Curve([Key(0, 0.0, tangent="free", out_handle=(1, 0)), Key(5, 1.0, tangent=("free", "auto")),
               Key(9, 0.0)])
    assert str(e.value) == "key 1, field in_handle: a free tangent needs its handle: give in_handle=(dt, dv)"
    with pytest.raises(mc.FormatError, match="field out_handle: handle"):
        Curve([Key(0, 0.0, tangent="free", out_handle=(-1, 0)), Key(5, 1.0)])
    bad: list[Any] = [
        lambda: Curve([Key(np.float64(0), 0.0), Key(np.float64(0), 1.0)]),
        lambda: Piecewise.from_poly(np.array([0.0, 2.0, 1.0]), [[0.0], [1.0]]),
        lambda: Piecewise.from_poly(np.array([0.0, np.nan]), [[0.0]]),
        lambda: Piecewise.from_poly([0.0, 1.0], np.array([[np.inf]])),
        lambda: Clip({"a": museum.get("steps")}).sample_frames(np.float64(0), np.float64(np.nan)),
        lambda: Clip({"a": museum.get("steps")}, fps=np.float64(-24.0)),
        lambda: BSplineCurve(np.int64(2), np.array([0.0, 0, 0, 2, 1, 1]), np.array([0.0, 1, 2])),
        lambda: museum.get("steps").integrate(np.float64(0), np.float64(np.inf)),
    ]
    for f in bad:
        with pytest.raises((ValueError, TypeError)) as e:
            f()
        assert "np." not in str(e.value) and "float64(" not in str(e.value), str(e.value)


def test_the_readme_python_example_runs_and_says_what_it_shows(tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")
    block = re.search(r"```python\n(.*?)\n```", text, flags=re.S)
    assert block is not None
    monkeypatch.chdir(tmp_path)  # from anywhere, not the repository root
    shown = 0
    scope: dict[str, Any] = {}
    for line in block.group(1).splitlines():
        code, _, comment = line.partition("  #")
        code = code.strip()
        if not code:
            continue
        if "=" in code.split("(")[0] or code.startswith("import"):
            exec(code, scope)
            continue
        value = eval(code, scope)
        claim = comment.strip()
        if claim.startswith("(") or claim.startswith("array(") or re.match(r"^-?\d", claim):
            expected = claim.split(":")[0].strip()
            assert repr(value) == expected or str(value) == expected, (code, value, expected)
            shown += 1
    assert shown >= 4


def test_a_clip_indexed_by_a_non_string_says_channels_are_named() -> None:
    clip = mc.load_example("bouncing_ball")
    with pytest.raises(KeyError, match="named by strings"):
        clip[0]  # type: ignore[index]
    assert 0 not in clip
