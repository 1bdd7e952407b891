"""The Python API at its edges (issue 15 §4): restriction, scipy conversion both ways, read-only
arrays, infinite times, float derivative orders."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy.interpolate import BPoly, CubicSpline, PPoly, make_interp_spline

from motioncurves import Clip, Curve, Extrapolation, Key, museum
from motioncurves.bspline import BSplineCurve
from motioncurves.extrapolation import CYCLE, SEAM_START
from motioncurves.keys import BASIC_INTERPS, EASING_INTERPS
from motioncurves.piecewise import Piecewise, SegmentTable, evaluate
from motioncurves.quaternion import QuaternionCurve, QuaternionKey

MODES = ("constant", "linear", "cycle", "cycle_offset", "oscillate")


def random_curve(seed: int, interp: str, pre: str, post: str, n: int = 7) -> Curve:
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(1.0, 6.0, n))
    v = rng.normal(0.0, 3.0, n)
    keys = []
    for i in range(n):
        a, b = rng.uniform(0.1, 0.9, 2)
        keys.append(Key(float(t[i]), float(v[i]), interp=interp, tangent="free",
                        in_handle=(-a, float(rng.normal() * a)), out_handle=(b, float(rng.normal() * b))))
    return Curve(keys, pre=pre, post=post)


def dense(a: float, b: float, n: int = 801) -> np.ndarray:
    return np.linspace(a, b, n)


# -------------------------------------------------------------------------------------------------
# restrict
# -------------------------------------------------------------------------------------------------


def test_restrict_takes_the_new_end_values_and_value_range() -> None:
    c = Curve([Key(0, 0), Key(10, 5), Key(20, 1)])
    r = c.piecewise.restrict(3, 14)
    assert r(14.0) == pytest.approx(float(c(14.0)), abs=1e-12)
    assert r(14.0) == pytest.approx(3.592, abs=1e-9)
    assert r(20.0) == pytest.approx(float(c(14.0)), abs=1e-12)  # held after the window
    assert r(-5.0) == pytest.approx(float(c(3.0)), abs=1e-12)
    t = dense(3, 14, 20001)
    lo, hi = r.value_range()
    assert lo == pytest.approx(float(np.min(c(t))), abs=1e-6) and lo == pytest.approx(1.08, abs=1e-9)
    assert hi == pytest.approx(5.0, abs=1e-12) and hi >= float(np.max(c(t)))


@pytest.mark.parametrize("interp", ["bezier", "linear", "constant", "step_next", "quad", "elastic"])
@pytest.mark.parametrize("mode", MODES)
def test_restrict_is_the_curve_on_the_window_and_anchors_its_sides(interp: str, mode: str) -> None:
    c = random_curve(11, interp, mode, mode)
    pw = c.piecewise
    lo, hi = pw.domain
    a, b = lo + 0.31 * (hi - lo), lo + 0.77 * (hi - lo)
    if interp in EASING_INTERPS:  # easing segments cannot be split: cut at keys
        a, b = float(c.times[1]), float(c.times[-2])
    r = pw.restrict(a, b)
    t = dense(a, b)[:-1]
    np.testing.assert_allclose(r(t), pw(t), rtol=0, atol=1e-9 * (1 + np.max(np.abs(pw(t)))))
    end = float(pw.one_sided(np.array([b]), 0, "left")[0])
    start = float(np.asarray(pw(np.array([a])))[0])
    if mode == "constant":
        assert r(b + 3.0) == pytest.approx(end, abs=1e-9) and r(a - 3.0) == pytest.approx(start, abs=1e-9)
    elif mode == "linear":
        slope = float(pw.one_sided(np.array([b]), 1, "left")[0])
        assert r(b + 2.0) == pytest.approx(end + 2.0 * slope, abs=1e-8)
    else:  # the window repeats
        period = b - a
        inner = dense(a, b, 41)[1:-1]
        want = r(inner)
        if mode == "cycle":
            np.testing.assert_allclose(r(inner + period), want, atol=1e-9)
        elif mode == "cycle_offset":
            np.testing.assert_allclose(r(inner + period), want + (end - start), atol=1e-8)
        else:
            np.testing.assert_allclose(r(a + b - inner + period), want, atol=1e-8)
    vlo, vhi = r.value_range()
    vals = r(dense(a, b, 20001)[:-1])
    span = float(np.ptp(vals)) or 1.0
    tol = 1e-4 if interp in EASING_INTERPS else 1e-9  # easing extrema are found numerically
    assert vlo <= float(np.min(vals)) + tol * span and vhi >= float(np.max(vals)) - tol * span
    assert vlo >= float(np.min(vals)) - 1e-3 * span and vhi <= float(np.max(vals)) + 1e-3 * span


# -------------------------------------------------------------------------------------------------
# from scipy
# -------------------------------------------------------------------------------------------------


def test_from_ppoly_accepts_the_zero_length_intervals_of_from_spline() -> None:
    x = np.linspace(0, 10, 9)
    y = np.sin(x)
    for k in (1, 2, 3, 5):
        pp = PPoly.from_spline(make_interp_spline(x, y, k=k))
        assert np.any(np.diff(pp.x) == 0)
        pw = Piecewise.from_ppoly(pp)
        assert np.all(np.diff(pw.breaks) > 0)
        t = np.concatenate([dense(-4, 14, 3001), x])
        for d in range(k + 1):
            np.testing.assert_allclose(pw(t, d), pp(t, d), rtol=1e-10, atol=1e-10)


def test_from_ppoly_keeps_extrapolate() -> None:
    rng = np.random.default_rng(4)
    # whole-number breakpoints and a grid of binary fractions: every repetition boundary is exact
    # (where a jumping periodic curve's seam is only a rounding error away, scipy's fmod and the
    # engine's repetition count may pick different repetitions)
    x = np.cumsum(rng.integers(1, 4, 6)).astype(float)
    c = rng.normal(size=(4, 5))
    span = x[-1] - x[0]
    t = np.concatenate([np.arange(x[0] - 2 * span, x[-1] + 2 * span, 1 / 64), x,
                        x[0] + np.arange(-3, 4) * span])
    for ext in (True, False, "periodic"):
        pp = PPoly(c, x, extrapolate=ext)
        pw = Piecewise.from_ppoly(pp)
        for d in range(3):
            mine, theirs = np.asarray(pw(t, d)), pp(t, d)
            np.testing.assert_array_equal(np.isnan(mine), np.isnan(theirs))
            ok = ~np.isnan(theirs)
            np.testing.assert_allclose(mine[ok], theirs[ok], rtol=1e-10, atol=1e-10)
        assert pw.bounded == (ext is False)
        back = pw.to_ppoly()
        assert back.extrapolate == ext
        np.testing.assert_allclose(back(t), pp(t), rtol=1e-12, atol=1e-12, equal_nan=True)
        bp = BPoly.from_power_basis(PPoly(c, x), extrapolate=ext)
        pwb = Piecewise.from_bpoly(bp)
        np.testing.assert_allclose(pwb(t), bp(t), rtol=1e-9, atol=1e-9, equal_nan=True)
    periodic = Piecewise.from_ppoly(PPoly(c, x, extrapolate="periodic"))
    assert periodic.pre.mode == periodic.post.mode == CYCLE and periodic.post.seam == SEAM_START


def test_from_ppoly_refuses_an_empty_end_interval_with_its_own_polynomial() -> None:
    pp = PPoly(np.array([[1.0, 5.0], [0.0, 7.0]]), [0.0, 1.0, 1.0])  # PPoly: 7 at x=1, 9.5 at x=1.5
    assert pp(1.0) == 7.0
    with pytest.raises(ValueError, match="interval 1 of the PPoly is empty"):
        Piecewise.from_ppoly(pp)
    inner = PPoly(np.array([[1.0, 5.0, 2.0], [0.0, 7.0, 1.0]]), [0.0, 1.0, 1.0, 2.0])  # never used inside
    pw = Piecewise.from_ppoly(inner)
    t = dense(-1, 3, 401)
    np.testing.assert_allclose(pw(t), inner(t), atol=1e-12)
    # a bounded PPoly evaluates its empty last interval at x_n too
    pp.extrapolate = False
    with pytest.raises(ValueError, match="at the last breakpoint"):
        Piecewise.from_ppoly(pp)


# -------------------------------------------------------------------------------------------------
# to scipy
# -------------------------------------------------------------------------------------------------


def test_to_ppoly_refuses_a_hold_it_cannot_carry_and_keeps_the_domain_on_request() -> None:
    c = Curve([Key(0, 0, tangent="natural"), Key(10, 5, tangent="natural"), Key(20, 1, tangent="natural")])
    assert c(30.0) == 1.0
    with pytest.raises(ValueError, match="PPoly cannot hold this curve's extrapolation: the pre rule holds 0"):
        c.piecewise.to_ppoly()
    with pytest.raises(ValueError, match="BPoly cannot hold"):
        c.piecewise.to_bpoly()
    pp = c.piecewise.to_ppoly(extrapolate=False)
    t = dense(0, 20, 401)
    np.testing.assert_allclose(pp(t), c(t), atol=1e-12)
    assert np.isnan(pp(30.0)) and np.isnan(pp(-1.0))
    with pytest.raises(ValueError, match="cannot hold"):
        c.piecewise.to_ppoly(extrapolate=True)


def test_to_ppoly_refuses_step_next_knot_values() -> None:
    c = Curve([Key(0, 0, "step_next"), Key(10, 5, "linear"), Key(20, 1)])
    assert c(0.0) == 0.0 and c(0.5) == 5.0
    for ext in (None, True, False):
        with pytest.raises(ValueError, match="step-next"):
            c.piecewise.to_ppoly(extrapolate=ext)


def test_to_ppoly_refuses_a_dual_valued_last_key() -> None:
    c = Curve([Key(0, 0, "linear"), Key(10, 5, "linear", v_in=2.0)], pre="constant", post="constant")
    assert c(10.0) == 5.0
    with pytest.raises(ValueError, match="dual-valued last key"):
        c.piecewise.to_ppoly(extrapolate=False)


def test_to_ppoly_carries_what_ppoly_holds() -> None:
    # linear ends continuing linear end segments: the end polynomials continued
    lin = Curve([Key(0, 0, "linear"), Key(4, 2, "linear"), Key(9, -1, "linear")], pre="linear", post="linear")
    pp = lin.piecewise.to_ppoly()
    assert pp.extrapolate is True
    t = dense(-20, 30, 1001)
    np.testing.assert_allclose(pp(t), lin(t), atol=1e-12)
    # a constant curve held: its end polynomials are the holds
    flat = Curve([Key(0, 2, "constant"), Key(5, 2, "constant")])
    np.testing.assert_allclose(flat.piecewise.to_ppoly()(t), flat(t), atol=0)
    # a seamless cycle is periodic
    cyc = Curve([Key(0, 0, tangent="flat"), Key(5, 3, tangent="flat"), Key(10, 0, tangent="flat")],
                pre="cycle", post="cycle")
    pp = cyc.piecewise.to_ppoly()
    assert pp.extrapolate == "periodic"
    np.testing.assert_allclose(pp(t), cyc(t), atol=1e-12)
    # a cycle that jumps at its seam gives the boundary to another repetition than PPoly does
    jump = Curve([Key(0, 0, "linear"), Key(10, 4, "linear")], pre="cycle", post="cycle")
    with pytest.raises(ValueError, match="each period owning its start"):
        jump.piecewise.to_ppoly()
    start = jump.replace(post=Extrapolation("cycle", seam="start"), pre=Extrapolation("cycle", seam="start"))
    assert start.piecewise.to_ppoly().extrapolate == "periodic"
    # a counted cycle is not periodic
    counted = cyc.replace(post=Extrapolation("cycle", count=2))
    with pytest.raises(ValueError, match="cycles 2 times"):
        counted.piecewise.to_ppoly(extrapolate="periodic")
    # CubicSpline's own PPoly round trips
    cs = CubicSpline([0, 1, 3, 4], [0, 2, -1, 1])
    back = Piecewise.from_ppoly(cs).to_ppoly()
    np.testing.assert_allclose(back(t), cs(t), rtol=1e-12, atol=1e-12)


# -------------------------------------------------------------------------------------------------
# read-only arrays
# -------------------------------------------------------------------------------------------------


def test_immutable_values_expose_read_only_arrays() -> None:
    c = Curve([Key(0, 0), Key(10, 5), Key(20, 1)])
    before = float(c(5.0))
    pw = c.piecewise
    for arr in (pw.coef, pw.breaks, pw.kinds, pw.table.coef, pw.table.breaks, pw.table.kinds,
                pw.table.knot_values, pw.table.seg_offsets, pw.table.t_first, pw.table.t_last,
                pw.table.break_offsets, pw.table.pre_value, *c.handles, c.columns.t):
        with pytest.raises(ValueError, match="read-only"):
            arr[0] = 100
    assert float(c(5.0)) == before
    b = BSplineCurve(3, (0, 0, 0, 0, 1, 2, 2, 2, 2), (0, 1, 3, 2, 0))
    for arr in b.pieces:
        with pytest.raises(ValueError, match="read-only"):
            arr[0] = 1.0
    clip = Clip({"a": c})
    assert clip.table is not None
    with pytest.raises(ValueError, match="read-only"):
        clip.table.coef[0, 0] = 1.0


def test_a_piecewise_does_not_share_its_callers_arrays() -> None:
    breaks = np.array([0.0, 1.0, 2.0])
    coef = np.array([[0.0, 1.0], [1.0, -1.0]])
    pw = Piecewise.from_poly(breaks, coef)
    assert pw(0.5) == 0.5
    coef[0, 1] = 100.0
    breaks[1] = 1.5
    assert pw(0.5) == 0.5 and pw.breaks[1] == 1.0
    assert breaks.flags.writeable and coef.flags.writeable  # the caller's arrays are left as they were


def test_bounded_curves_cannot_be_packed() -> None:
    pw = Piecewise.from_ppoly(PPoly(np.array([[1.0]]), [0.0, 1.0], extrapolate=False))
    with pytest.raises(ValueError, match="bounded"):
        SegmentTable.pack([pw])


# -------------------------------------------------------------------------------------------------
# infinite times, derivative orders
# -------------------------------------------------------------------------------------------------


def _channels() -> list[object]:
    out: list[object] = [f() for f in museum.exhibits().values()]
    for i, interp in enumerate(BASIC_INTERPS + ("quad", "back", "elastic")):
        for j, mode in enumerate(MODES):
            out.append(random_curve(100 + 7 * i + j, interp, mode, mode))
            if mode in ("cycle", "cycle_offset", "oscillate"):
                e = Extrapolation(mode, count=2, beyond="linear")
                out.append(random_curve(300 + 7 * i + j, interp, e, e))
    return out


@pytest.mark.parametrize("fast", [False, True])
def test_infinite_times_give_limits_without_warnings(fast: bool) -> None:
    t = np.array([-np.inf, np.inf, np.nan])
    for ch in _channels():
        pw = ch.piecewise  # type: ignore[attr-defined]
        for d in range(3):
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                v = evaluate(pw.table, t, d, fast=fast)[0]
            assert np.isnan(v[2])
            for side, rule, x in (("pre", pw.pre, v[0]), ("post", pw.post, v[1])):
                mode = rule.mode
                if mode in (2, 3, 4) and rule.count:
                    mode = rule.beyond
                if mode == 0:  # held
                    assert x == (rule.value if d == 0 else 0.0), (ch, side, d)
                elif mode == 1:  # a line
                    sign = -1.0 if side == "pre" else 1.0
                    if d == 0:
                        assert x == (rule.value if rule.slope == 0 else np.copysign(np.inf, sign * rule.slope))
                    else:
                        assert x == (rule.slope if d == 1 else 0.0)
                elif mode in (2, 3, 4):  # a cycle forever has no limit
                    assert np.isnan(x)
    rot = QuaternionCurve((QuaternionKey(0.0, (0, 0, 0, 1)), QuaternionKey(4.0, (0, 0, 1, 0))))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        q = rot.evaluate(t)
        cyc = rot.replace(post="cycle").evaluate(t) if hasattr(rot, "replace") else q
    np.testing.assert_array_equal(q[:, 0], [0, 0, 0, 1])
    np.testing.assert_array_equal(q[:, 1], [0, 0, 1, 0])
    assert np.isnan(cyc[:, 2]).all()


def test_derivative_orders_may_be_integral_floats() -> None:
    c = Curve([Key(0, 0), Key(10, 5), Key(20, 1)])
    t = np.array([2.0, 7.5, 13.0])
    np.testing.assert_array_equal(c(t, 1.0), c(t, 1))
    assert c(7.5, derivative=1.0) == c(7.5, derivative=1)
    assert c.piecewise(7.5, np.int64(2)) == c(7.5, 2)
    clip = Clip({"a": c, "r": QuaternionCurve((QuaternionKey(0.0, (0, 0, 0, 1)),
                                               QuaternionKey(4.0, (0, 0, 1, 0))))})
    np.testing.assert_array_equal(clip.sample(t, 2.0), clip.sample(t, 2))
    for bad in (1.5, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="derivative must be"):
            c(t, bad)
        with pytest.raises(ValueError, match="derivative must be"):
            c(7.5, bad)
        with pytest.raises(ValueError, match="derivative must be"):
            clip.sample(t, bad)
    for bad_type in ("1", True, None):
        with pytest.raises(TypeError, match="derivative must be an integer"):
            c(t, bad_type)
