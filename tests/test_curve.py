"""Keyed curves: segments, handles, anti-regression, dual values, extrapolation; external baselines."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from conftest import DATA, EXTERNAL
from hypothesis import given, settings
from hypothesis import strategies as st

import motioncurves as mc
from motioncurves import basis
from motioncurves.curve import anti_regression
from motioncurves.extrapolation import Extrapolation
from motioncurves.keys import Key

BASELINES = DATA / "baselines"


def _copy_external(rel: str) -> Path:
    """External data used by a test lives in tests/data (copied from ../shared when missing)."""
    dst = BASELINES / Path(rel).name
    if not dst.exists():
        src = EXTERNAL / rel
        if not src.exists():
            pytest.skip(f"{dst} is missing")
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, dst)
    return dst


# -- interpolation basics ---------------------------------------------------------------------------


def test_segment_kinds() -> None:
    keys = [Key(0, 1.0, "constant"), Key(2, 3.0, "step_next"), Key(4, 5.0, "linear"), Key(6, 7.0, "linear")]
    c = mc.Curve(keys)
    t = np.array([0, 1, 1.999, 2, 3, 4, 5, 6, 7])
    np.testing.assert_allclose(c(t), [1, 1, 1, 3, 5, 5, 6, 7, 7])
    np.testing.assert_allclose(c(t, 1), [0, 0, 0, 0, 0, 1, 1, 1, 0])  # at the last key: the left limit


@st.composite
def explicit_curves(draw: st.DrawFn) -> mc.Curve:
    n = draw(st.integers(1, 8))
    gaps = draw(st.lists(st.floats(0.05, 20), min_size=n, max_size=n))
    t = np.cumsum(gaps) - 100
    vals = draw(st.lists(st.floats(-50, 50), min_size=n, max_size=n))
    keys = []
    for i in range(n):
        mode = draw(st.sampled_from(["free", "aligned", "vector", "flat"]))
        interp = draw(st.sampled_from(["bezier", "bezier", "linear", "constant", "step_next"]))
        a = draw(st.floats(0.01, 3.0))  # unweighted channels need handles with a time extent
        b = draw(st.floats(0.01, 3.0))
        kin = (-a * gaps[i], draw(st.floats(-30, 30)))
        kout = (b * (gaps[i + 1] if i + 1 < n else 1.0), draw(st.floats(-30, 30)))
        keys.append(Key(t[i], vals[i], interp, (mode, mode), kin, kout))
    weighted = draw(st.booleans())
    rule = draw(st.sampled_from(["contain", "keep_ratio", "keep_start"]))
    return mc.Curve(keys, weighted=weighted, anti_regression=rule,
                    pre=draw(st.sampled_from(["constant", "linear", "cycle", "oscillate", "cycle_offset"])),
                    post=draw(st.sampled_from(["constant", "linear", "cycle", "oscillate", "cycle_offset"])))


@settings(max_examples=150, deadline=None)
@given(explicit_curves())
def test_every_curve_passes_through_its_keys(c: mc.Curve) -> None:
    t = c.times
    np.testing.assert_allclose(c(t), c.values, rtol=0, atol=1e-9 * max(1.0, float(np.max(np.abs(c.values)))))


@settings(max_examples=100, deadline=None)
@given(explicit_curves(), st.floats(-3, 3), st.integers(-4, 4))
def test_cycle_periodicity(c: mc.Curve, frac: float, k: int) -> None:
    if len(c.keys) < 2:
        return
    t0, t1 = c.times[0], c.times[-1]
    period = t1 - t0
    t = t0 + (frac % 1.0) * period
    if not (t0 < t < t1):
        return
    shifted_t = t + k * period
    if not (t0 + k * period < shifted_t < t1 + k * period):
        return  # the shift rounds onto a repetition boundary (t = t1 - 7e-15, k = -1: exactly t0 - 0 P)
    for mode in ("cycle", "cycle_offset", "oscillate"):
        cc = c.replace(pre=mode, post=mode)
        base = float(cc(t))  # type: ignore[arg-type]
        shifted = float(cc(t + k * period))  # type: ignore[arg-type]
        if mode == "cycle":
            expect = base
        elif mode == "cycle_offset":
            expect = base + k * (c.values[-1] - c.values[0])
        else:  # oscillate: even repetitions run forwards, odd ones backwards
            expect = base if k % 2 == 0 else float(cc(t0 + t1 - t))  # type: ignore[arg-type]
        tol = 1e-8 * max(1.0, abs(expect), float(np.ptp(c.values)) * (abs(k) + 1))
        assert abs(shifted - expect) <= tol, (mode, k, shifted, expect)


def test_cycle_counts_and_beyond() -> None:
    keys = [Key(0, 0.0, "linear"), Key(10, 1.0, "linear")]
    c = mc.Curve(keys, post=Extrapolation("cycle_offset", count=2, beyond="linear"),
                 pre=Extrapolation("cycle", count=1))
    # two offset repetitions after, then the original end key's linear extrapolation (slope 0.1)
    np.testing.assert_allclose(c(np.array([15.0, 20.0, 25.0, 30.0, 35.0])), [1.5, 2.0, 2.5, 3.0, 3.5])
    np.testing.assert_allclose(c(np.array([-5.0, -10.0, -15.0])), [0.5, 0.0, 0.0])


def test_exact_boundaries_take_the_repetition_nearer_the_keys() -> None:
    keys = [Key(0, 0.0, "linear"), Key(10, 1.0, "constant")]
    c = mc.Curve(keys, pre="cycle", post="cycle")
    # the keyed range jumps from 1 back to 0 at each boundary
    assert c(10.0) == 1.0 and c(20.0) == 1.0 and c(-10.0) == 0.0
    assert c(20.000001) == pytest.approx(1e-7)


def test_single_key() -> None:
    c = mc.Curve([Key(5, 2.0, tangent="free", in_handle=(-1, -1), out_handle=(1, 3))], post="linear", pre="cycle")
    np.testing.assert_allclose(c(np.array([0.0, 5.0, 7.0])), [2.0, 2.0, 8.0])
    assert mc.Curve([Key(5, 2.0, "linear")], post="linear")(9.0) == 2.0


def test_linear_extrapolation_rules() -> None:
    k0 = Key(0, 0.0, "bezier", ("free", "free"), (-1.0, -2.0), (1.0, 0.0))
    k1 = Key(3, 3.0, "linear", ("free", "free"), (-1.0, 0.0), (1.0, 5.0))
    c = mc.Curve([k0, k1], pre="linear", post="linear")
    assert c(-1.0) == pytest.approx(-2.0)  # first key's in handle slope 2
    assert c(4.0) == pytest.approx(4.0)  # last key interp linear: chord to the neighbour, slope 1
    c = mc.Curve([k0, k1.replace(interp="bezier")], pre="linear", post="linear")
    assert c(4.0) == pytest.approx(8.0)  # last key bezier: its out handle, slope 5
    c = mc.Curve([k0.replace(interp="constant"), k1], pre="linear", post={"mode": "linear", "slope": -1.0}
                 if False else Extrapolation("linear", slope=-1.0))
    assert c(-1.0) == 0.0 and c(5.0) == pytest.approx(1.0)


def test_dual_values() -> None:
    k0 = Key(0, 0.0, "linear", v_in=-5.0)
    k1 = Key(10, 1.0, "linear", v_in=2.0)
    k2 = Key(20, 0.0, "constant")
    c = mc.Curve([k0, k1, k2])
    assert c(-1.0) == -5.0  # a dual-valued first key holds v_in before it under constant extrapolation
    assert c(9.999999) == pytest.approx(2.0, abs=1e-6)  # arrives at v_in
    assert c(10.0) == 1.0  # right-continuous: v at the key itself
    cont = c.piecewise.continuity()
    assert cont.tolist()[0] == -1


def test_dual_value_ignored_after_constant_segment() -> None:
    c = mc.Curve([Key(0, 1.0, "constant"), Key(10, 3.0, "linear", v_in=7.0), Key(20, 3.0)])
    assert c(9.9) == 1.0 and c(10.0) == 3.0


def test_weighted_third_handles_compile_to_polynomials() -> None:
    h = 6.0
    k0 = Key(0, 0.0, tangent="free", in_handle=(-2, 0), out_handle=(h / 3, 1.0))
    k1 = Key(h, 2.0, tangent="free", in_handle=(-h / 3, -0.5), out_handle=(2, 0))
    w = mc.Curve([k0, k1])
    u = mc.Curve([k0, k1], weighted=False)
    assert w.piecewise.kinds.tolist() == [0]  # POLY
    t = np.linspace(0, h, 101)
    np.testing.assert_allclose(w(t), u(t), atol=1e-13)
    # Hermite with slopes 3/6 and 1.5/6
    m0, m1 = 1.0 / 2.0, 0.5 / 2.0
    ref = basis.horner(basis.hermite_to_power(h) @ np.array([0.0, 2.0, m0, m1]), t)
    np.testing.assert_allclose(u(t), ref, atol=1e-13)


def test_unweighted_vertical_handle_is_an_error() -> None:
    k0 = Key(0, 0.0, tangent="free", in_handle=(-1, 0), out_handle=(0.0, 1.0))
    with pytest.raises(mc.FormatError, match="key 0, field out_handle: handle .* is vertical"):
        mc.Curve([k0, Key(1, 1.0, tangent="flat")], weighted=False)(0.5)


@settings(max_examples=300, deadline=None)
@given(st.floats(0, 5), st.floats(0, 5), st.sampled_from(["contain", "keep_ratio", "keep_start"]))
def test_anti_regression_makes_x_monotone(a: float, b: float, rule: str) -> None:
    a2, b2 = anti_regression(a, b, rule)
    u = np.linspace(0, 1, 2001)
    x = 3 * a2 * u * (1 - u) ** 2 + 3 * (1 - b2) * u**2 * (1 - u) + u**3
    if rule == "keep_ratio":
        # Ts's rule verbatim (pxr/base/ts: a pair within 1e-6 of the limit counts as regressive;
        # padded pairs of very unequal handles may turn back by a hair, as in Ts)
        r1, r2 = a + 1e-6, b + 1e-6
        if not (a <= 1 and b <= 1) and r1 * r1 + r2 * r2 - 2 * (r1 + r2) + r1 * r2 + 1 > 0:
            if a < 1e-6:
                want = (a, 1 - 1e-5)
            elif b < 1e-6:
                want = (1 - 1e-5, b)
            else:
                r = a / b
                ob = (np.sqrt(r) + r + 1) / (r * r + r + 1)
                want = (r * ob - 1e-5, ob - 1e-5)
        else:
            want = (a, b)
        assert (a2, b2) == pytest.approx(want, rel=1e-14, abs=1e-15)
        assert float(np.max(np.maximum.accumulate(x) - x)) <= 1e-5, "turns back by less than the pad"
        return
    assert np.all(np.diff(x) >= -1e-12)
    monotone = a + b <= 1 or (1 - a - b) ** 2 <= a * b
    if rule == "contain":
        assert (a2, b2) == (min(a, 1.0), min(b, 1.0))
    elif monotone:
        assert (a2, b2) == (a, b)
    else:  # keep_start lands just inside the limit (Ts's padding)
        assert a2 + b2 <= 1 or (1 - a2 - b2) ** 2 < a2 * b2
        gap = (1 - a2 - b2) if a2 + b2 <= 1 else a2 * b2 - (1 - a2 - b2) ** 2
        assert 0 <= gap <= 1e-4
        assert a2 == pytest.approx(min(a, 4 / 3), abs=2e-5)


def test_contain_scales_each_handle_along_its_direction() -> None:
    k0 = Key(0, 0.0, tangent="free", in_handle=(-1, 0), out_handle=(8.0, 4.0))
    k1 = Key(4, 1.0, tangent="free", in_handle=(-1.0, 0.0), out_handle=(1, 0))
    pw = mc.Curve([k0, k1]).piecewise
    row = pw.coef[0]
    np.testing.assert_allclose(row[[1, 5]], [4.0, 2.0])  # (8, 4) scaled by 4/8


# -- external baselines -----------------------------------------------------------------------------


@pytest.mark.parametrize("framework", ["Mayapy", "AnimX", "Ts"])
def test_two_knot_bezier_baselines(framework: str) -> None:
    """OpenUSD's TwoKnotBezier baseline as evaluated by Maya, AnimX and Ts."""
    path = _copy_external(f"usd_ts_baselines/tsTest_{framework}Framework_test_Baseline_TsTestBaseline.txt")
    text = path.read_text()
    samples = np.array(text.split("-----", 1)[1].split(), dtype=float).reshape(-1, 2)
    c = mc.Curve([Key(1, 1.0, tangent="free", in_handle=(0.0, 0.0), out_handle=(0.5, 0.5)),
                  Key(5, 2.0, tangent="free", in_handle=(-0.5, 0.0), out_handle=(0.0, 0.0))])
    got = np.asarray(c(samples[:, 0]))
    # the baselines print 7 decimals
    assert np.max(np.abs(got - samples[:, 1])) < 1e-5


def css_curve(x1: float, y1: float, x2: float, y2: float, extrapolate: bool = False) -> mc.Curve:
    """CSS cubic-bezier(x1, y1, x2, y2): a weighted segment from (0, 0) to (1, 1)."""
    k0 = Key(0, 0.0, tangent="free", in_handle=(-x1, -y1), out_handle=(x1, y1))
    k1 = Key(1, 1.0, tangent="free", in_handle=(x2 - 1, y2 - 1), out_handle=(1 - x2, 1 - y2))
    mode = "linear" if extrapolate else "constant"
    return mc.Curve([k0, k1], pre=mode, post=mode)


def chromium_tables() -> dict:
    return json.loads(_copy_external("easing_vectors/chromium_gfx_cubic_bezier.json").read_text())


def test_chromium_cubic_bezier_solve_tables() -> None:
    data = chromium_tables()
    n = 0
    for table in data["solve_tables"]:
        c = css_curve(*table["control_points"])
        xy = np.array(table["x_y"], dtype=float)
        got = np.asarray(c(xy[:, 0]))
        assert np.max(np.abs(got - xy[:, 1])) <= table["epsilon"], table["name"]
        n += len(xy)
    for case in data["exact_solve"]:
        assert css_curve(*case["control_points"])(case["x"]) == pytest.approx(case["y"], abs=1e-12)
    assert n > 30


def test_chromium_cubic_bezier_slope_and_range() -> None:
    data = chromium_tables()
    st_ = data["slope_table"]
    c = css_curve(*st_["control_points"])
    xs = np.array(st_["x_slope"], dtype=float)
    inside = (xs[:, 0] >= 0) & (xs[:, 0] < 1)
    got = np.asarray(c(xs[inside, 0], 1))
    assert np.max(np.abs(got - xs[inside, 1])) <= st_["epsilon"]
    for case in data["range"]["cases"]:
        lo, hi = css_curve(*case["cp"]).piecewise.value_range()
        assert lo == pytest.approx(case["min"], abs=data["range"]["epsilon"])
        assert hi == pytest.approx(case["max"], abs=data["range"]["epsilon"])


def test_chromium_out_of_range_extrapolation() -> None:
    """Chromium extrapolates along the end tangents; so does linear extrapolation after a bezier key
    (the slope of the outward handle), wherever that handle has a time extent."""
    checked = 0
    for case in chromium_tables()["input_out_of_range"]["cases"]:
        x1, y1, x2, y2 = case["cp"]
        x = case["x"]
        if (x < 0 and x1 <= 0) or (x > 1 and x2 >= 1):
            continue  # degenerate end tangent: Chromium then borrows the other control point
        c = css_curve(x1, y1, x2, y2, extrapolate=True)
        assert c(x) == pytest.approx(case["y"], abs=1e-12), case
        checked += 1
    assert checked >= 4


def test_inner_loop_evaluates_as_its_expansion_and_round_trips(tmp_path: Path) -> None:
    doc = {"motioncurves": 1, "channels": {"c": {
        "inner_loop": {"proto_start": 2, "proto_end": 6, "num_pre_loops": 1, "num_post_loops": 2, "value_offset": 0.5},
        "keys": [{"t": 0, "v": 5.0, "tangent": "flat"},  # hidden: inside the looped interval [-2, 14]
                 {"t": 2, "v": 0.0, "tangent": "flat"}, {"t": 4, "v": 1.0, "tangent": "flat"},
                 {"t": 20, "v": 3.0, "tangent": "flat"}]}}}
    clip = mc.Clip.from_dict(doc)
    c = clip["c"]
    # the explicit equivalent: copies r = -1..2 of the prototype keys, closed by the start key at 14
    explicit = []
    for r in range(-1, 3):
        explicit += [Key(2 + 4 * r, 0.5 * r, tangent="flat"), Key(4 + 4 * r, 1.0 + 0.5 * r, tangent="flat")]
    explicit += [Key(14, 1.5, tangent="flat"), Key(20, 3.0, tangent="flat")]
    ref = mc.Curve(explicit)
    t = np.linspace(-5, 25, 601)
    np.testing.assert_allclose(c(t), ref(t), atol=1e-12)
    assert c(0.0) == pytest.approx(ref(0.0))  # the hidden key is not passed through
    out = tmp_path / "loop.json"
    clip.save(out)
    saved = json.loads(out.read_text())["channels"]["c"]
    assert saved["inner_loop"]["num_post_loops"] == 2 and len(saved["keys"]) == 4
    np.testing.assert_array_equal(mc.load(out)["c"](t, fast=False), c(t, fast=False))  # one path: bit for bit


def test_inner_loop_needs_a_key_at_its_start() -> None:
    doc = {"motioncurves": 1, "channels": {"c": {"inner_loop": {"proto_start": 1, "proto_end": 3},
                                                  "keys": [{"t": 0, "v": 0}, {"t": 2, "v": 1}]}}}
    with pytest.raises(mc.FormatError, match="channel c, field inner_loop.proto_start: inner loop: no key"):
        mc.Clip.from_dict(doc)
    doc["channels"]["c"]["inner_loop"] = {"proto_start": 1, "proto_end": 0}
    with pytest.raises(mc.FormatError, match="inner_loop.proto_end"):
        mc.Clip.from_dict(doc)


def test_extrema_include_corners_bounces_and_flat_keys_between_pieces() -> None:
    """Extrema at knots where the derivative does not vanish smoothly: a linear peak, the ball's
    ground contacts (C0 bounces) and its squash minima (a flat auto-clamped key before an eased
    piece); the extreme values equal a dense grid's."""
    peak = mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(1, 1.0, interp="linear"), mc.Key(2, 0.0)])
    assert 1.0 in peak.extrema()[0].tolist()
    clip = mc.load_example("bouncing_ball")
    ty_t, ty_v = clip["ball.ty"].extrema()
    assert {12.0, 32.0, 46.0} <= set(ty_t.tolist()) and np.all(ty_v[np.isin(ty_t, [12, 32, 46])] == 0.0)
    sy_t, sy_v = clip["ball.sy"].extrema()
    assert dict(zip(sy_t.tolist(), sy_v.tolist(), strict=True))[12.0] == pytest.approx(0.7)
    for name in clip.names:
        c = clip[name]
        lo, hi = c.key_span
        dense = np.asarray(c(np.linspace(lo, hi, 64 * int(hi - lo) + 1)))
        _, v = c.extrema()
        assert v.min() <= dense.min() + 1e-9 and v.max() >= dense.max() - 1e-9, name
