"""B-spline channels: exact conversion to pieces vs scipy's BSpline (committed fixtures, degrees 0-5,
clamped and unclamped, repeated interior knots), knot insertion, conversion from keyed C2 curves and
back, validation, extrapolation through the engine, property tests."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motioncurves.bspline import BSplineCurve, bspline_to_pieces, from_curve, from_pieces, insert_knot
from motioncurves.curve import Curve
from motioncurves.extrapolation import Extrapolation
from motioncurves.keys import Key

DATA = Path(__file__).parent / "data" / "reference"
CASES = json.loads((DATA / "scipy_bspline.json").read_text())["cases"]
TOL = 1e-9


def _rel_err(got, want) -> float:
    want = np.asarray(want)
    scale = max(float(np.ptp(want)), float(np.max(np.abs(want))) * 1e-3, 1e-300)
    return float(np.max(np.abs(np.asarray(got) - want)) / scale)


def eval_pieces(breaks: np.ndarray, coef: np.ndarray, x: np.ndarray, derivative: int = 0) -> np.ndarray:
    """Horner on the pieces, independent of the engine; right-continuous, last piece closed."""
    i = np.clip(np.searchsorted(breaks, x, side="right") - 1, 0, len(coef) - 1)
    u = x - breaks[i]
    c = coef[i]
    k = c.shape[1] - 1
    for _ in range(derivative):
        c = c[:, 1:] * np.arange(1, c.shape[1])
        k -= 1
    if k < 0:
        return np.zeros_like(x)
    y = c[:, -1].copy()
    for p in range(c.shape[1] - 2, -1, -1):
        y = y * u + c[:, p]
    return y


def curve_of(case) -> BSplineCurve:
    return BSplineCurve(case["degree"], case["knots"], case["control"])


# -- conformance ------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", CASES, ids=lambda c: c["name"])
def test_pieces_match_scipy_bspline(case):
    k = case["degree"]
    breaks, coef = bspline_to_pieces(case["knots"], case["control"], k)
    assert coef.shape == (len(breaks) - 1, k + 1)
    assert np.all(np.diff(breaks) > 0)
    t = np.array(case["knots"])
    n = len(case["control"])
    assert breaks[0] == t[k] and breaks[-1] == t[n]
    np.testing.assert_array_equal(breaks, np.unique(t[(t >= t[k]) & (t <= t[n])]))
    x = np.array(case["x"])
    assert _rel_err(eval_pieces(breaks, coef, x), case["y"]) <= TOL
    if k >= 1:
        assert _rel_err(eval_pieces(breaks, coef, x, 1), case["dy"]) <= TOL


@pytest.mark.parametrize("case", CASES, ids=lambda c: c["name"])
def test_engine_matches_scipy_bspline(case):
    c = curve_of(case)
    x = np.array(case["x"])
    assert _rel_err(c(x), case["y"]) <= TOL
    if case["degree"] >= 1:
        inside = x < c.domain[1]  # at the end the post extrapolation holds
        assert _rel_err(c(x[inside], 1), np.array(case["dy"])[inside]) <= TOL


def test_fixtures_cover_the_brief():
    kinds = {(c["degree"], c["clamped"], "repeated" in c["name"]) for c in CASES}
    for k in range(6):
        assert (k, True, False) in kinds and (k, False, False) in kinds
        if k >= 1:
            assert (k, True, True) in kinds and (k, False, True) in kinds


def test_jumps_take_the_value_from_the_right():
    from scipy.interpolate import BSpline

    # degree 0 and a knot of multiplicity k + 1 inside a cubic
    for k, t, c in (
        (0, [0.0, 1.0, 2.0, 3.0], [1.0, 5.0, -2.0]),
        (3, [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2], [0.0, 1.0, 2.0, 3.0, 9.0, 8.0, 7.0, 6.0]),
    ):
        cur = BSplineCurve(k, t, c)
        ref = BSpline(np.array(t, float), np.array(c), k)
        assert float(cur(1.0)) == pytest.approx(float(ref(1.0)))
        assert float(cur(1.0)) == pytest.approx(float(ref(1.0 + 1e-12)), abs=1e-9)
        assert float(cur(1.0 - 1e-12)) == pytest.approx(float(ref(1.0 - 1e-12)), abs=1e-9)


def test_unclamped_domain_and_zero_length_intervals_dropped():
    t = [-2.0, -1.0, 0.0, 1.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    breaks, coef = bspline_to_pieces(t, np.arange(6.0), 2)
    np.testing.assert_array_equal(breaks, [0.0, 1.0, 2.0, 3.0])
    assert coef.shape == (3, 3)
    cur = BSplineCurve(2, t, np.arange(6.0))
    assert cur.domain == (0.0, 3.0)
    assert not cur.clamped


# -- extrapolation ----------------------------------------------------------------------------------


def test_extrapolation_outside_the_base_interval():
    t = [0, 0, 0, 0, 1, 2.5, 4, 4, 4, 4]
    c = [0.0, 2.0, -1.0, 3.0, 1.0, 2.0]
    ref = BSplineCurve(3, t, c)
    lo, hi = ref.domain
    v0, v1 = float(ref(lo)), float(ref(hi - 1e-15))
    assert float(ref(lo - 3)) == pytest.approx(v0)
    assert float(ref(hi + 3)) == pytest.approx(v1)
    lin = ref.replace(pre=Extrapolation("linear"), post=Extrapolation("linear"))
    d0 = float(ref(lo, 1))
    d1 = float(ref.piecewise.one_sided(np.array([hi]), 1, "left")[0])
    assert float(lin(lo - 2)) == pytest.approx(v0 - 2 * d0)
    assert float(lin(hi + 2)) == pytest.approx(v1 + 2 * d1)
    cyc = ref.replace(pre="cycle", post="cycle")
    x = np.linspace(lo + 0.01, hi - 0.01, 37)
    np.testing.assert_allclose(cyc(x + (hi - lo)), ref(x), atol=1e-12)
    np.testing.assert_allclose(cyc(x - 2 * (hi - lo)), ref(x), atol=1e-12)
    off = ref.replace(post="cycle_offset")
    np.testing.assert_allclose(off(x + (hi - lo)), ref(x) + (v1 - v0), atol=1e-12)


# -- knot insertion ---------------------------------------------------------------------------------


@pytest.mark.parametrize("case", CASES, ids=lambda c: c["name"])
def test_insert_knot_matches_scipy_and_keeps_shape(case):
    cur = curve_of(case)
    x0, times = case["insert"]
    new = insert_knot(cur, x0, times)
    assert len(new.knots) == len(cur.knots) + times
    assert sum(1 for k in new.knots if k == x0) == times
    x = np.array(case["x"])
    scale = max(float(np.max(np.abs(case["y"]))), 1.0)
    assert np.max(np.abs(new(x) - cur(x))) <= 1e-12 * scale
    if "ins_knots" in case:
        np.testing.assert_allclose(new.knots, case["ins_knots"], rtol=0, atol=0)
        np.testing.assert_allclose(new.control, case["ins_control"], rtol=1e-12, atol=1e-12 * scale)


def test_too_short_interval_is_reported():
    with pytest.raises(ValueError, match="too short"):
        bspline_to_pieces([-0.5, 0.0, 0.0, 2.2e-313, 5.0, 5.5], [1.0, 0.0, 2.0], 2)


def test_insert_knot_limits():
    cur = BSplineCurve(3, [0, 0, 0, 0, 1, 2, 2, 2, 2], [0.0, 1.0, 3.0, 2.0, 5.0])
    # up to multiplicity k + 1 (a C-1 knot the curve does not use), then refused
    full = insert_knot(cur, 1.0, 3)
    x = np.linspace(0, 2, 101)
    np.testing.assert_allclose(full(x), cur(x), atol=1e-13)
    with pytest.raises(ValueError, match="multiplicity"):
        insert_knot(full, 1.0)
    with pytest.raises(ValueError, match="base interval"):
        insert_knot(cur, 2.5)
    with pytest.raises(ValueError, match="times"):
        insert_knot(cur, 0.5, 0)
    # at the end of an unclamped base interval
    un = BSplineCurve(2, [-2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0], [1.0, -1.0, 2.0, 0.0])
    lo, hi = un.domain
    e = insert_knot(un, hi)
    xs = np.linspace(lo, hi, 51)
    np.testing.assert_allclose(e(xs), un(xs), atol=1e-13)
    assert un.insert_knot(lo).domain == (lo, hi)


# -- from keyed curves and back ---------------------------------------------------------------------


def test_natural_curve_to_bspline_and_back():
    rng = np.random.default_rng(5)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.1, 3.0, 12))])
    v = rng.normal(0, 4, 13)
    keys = [Key(a, b, tangent="natural") for a, b in zip(t, v, strict=True)]
    curve = Curve(keys, pre="linear", post="cycle")
    bs = from_curve(curve)
    assert bs.degree == 3 and bs.clamped
    interior = np.array(bs.knots[4:-4])
    np.testing.assert_array_equal(interior, t[1:-1])  # C2: simple knots at the keys
    x = np.linspace(t[0] - 5, t[-1] + 30, 2001)
    scale = float(np.ptp(v))
    assert np.max(np.abs(bs(x) - curve(x))) <= 1e-12 * scale
    breaks, coef = bs.pieces
    pw = curve.piecewise
    np.testing.assert_array_equal(breaks, pw.breaks)
    np.testing.assert_allclose(coef, pw.coef[:, :4], rtol=1e-10, atol=1e-12 * scale)
    # a natural cubic spline interpolant is exactly scipy's make_interp_spline natural B-spline
    from scipy.interpolate import make_interp_spline

    ref = make_interp_spline(t, v, k=3, bc_type="natural")
    np.testing.assert_allclose(bs.control, ref.c, rtol=1e-9, atol=1e-10 * scale)


@pytest.mark.parametrize(("mode", "interp", "mult"), [
    ("natural", "bezier", 1),
    ("catmull_rom", "bezier", 2),
    ("monotone", "bezier", 2),
    ("flat", "linear", 3),
    ("flat", "constant", 4),
])
def test_multiplicity_follows_continuity(mode, interp, mult):
    t = np.array([0.0, 1.0, 2.5, 3.0, 5.0])
    v = np.array([0.0, 2.0, -1.0, 0.5, 3.0])
    # a constant last segment would jump at the last key, which a B-spline cannot (see below)
    interps = [interp] * 3 + ["linear"] * 2 if interp == "constant" else [interp] * 5
    curve = Curve([Key(a, b, tangent=mode, interp=i) for a, b, i in zip(t, v, interps, strict=True)])
    bs = from_curve(curve)
    for x in t[1:-1]:
        assert bs.knots.count(float(x)) == mult
    xs = np.linspace(0, 5, 401)
    np.testing.assert_allclose(bs(xs), curve(xs), atol=1e-12)


def test_from_pieces_general_degree_and_checks():
    cur = BSplineCurve(5, [0] * 6 + [1, 2, 2, 3] + [4] * 6, np.arange(10.0) ** 1.5)
    breaks, coef = cur.pieces
    back = from_pieces(breaks, coef, 5)
    x = np.linspace(0, 4, 301)
    np.testing.assert_allclose(back(x), cur(x), atol=1e-11)
    assert back.knots.count(2.0) == 2
    padded = np.pad(coef, ((0, 0), (0, 3)))
    np.testing.assert_allclose(from_pieces(breaks, padded, 5)(x), cur(x), atol=1e-11)
    with pytest.raises(ValueError, match="above power 3"):
        from_pieces(breaks, coef, 3)
    with pytest.raises(ValueError, match="strictly increasing"):
        from_pieces([0.0, 0.0, 1.0], np.zeros((2, 4)))


def test_from_curve_refuses_non_polynomial_segments_and_end_jumps():
    curve = Curve([Key(0.0, 0.0, interp="sine"), Key(1.0, 1.0)])
    with pytest.raises(ValueError, match="polynomial"):
        from_curve(curve)
    curve = Curve([Key(0.0, 0.0, interp="linear"), Key(1.0, 1.0, interp="constant"), Key(2.0, 3.0)])
    with pytest.raises(ValueError, match="jumps at its first or last key"):
        from_curve(curve)
    curve = Curve([Key(0.0, 0.0, v_in=1.0, interp="linear"), Key(1.0, 1.0)])
    with pytest.raises(ValueError, match="jumps at its first or last key"):
        from_curve(curve)


# -- validation -------------------------------------------------------------------------------------


@pytest.mark.parametrize(("args", "match"), [
    ((3, [0, 0, 0, 0, 1, 1, 1], [0, 1, 2]), r"knots: .* needs .* 7 knots, got 7|control: a degree 3"),
    ((2, [0, 0, 0, 1, 1, 1, 1], [0, 1, 2]), r"knots: .* needs len\(control\) \+ degree \+ 1 = 6 knots, "
                                            r"got 7"),
    ((1, [0, 0, 2, 1, 3], [0, 1, 2]), r"knots\[3\] = 1.0 is unsorted"),
    ((1, [0, 0, float("nan"), 3, 3], [0, 1, 2]), r"knots\[2\] is nan"),
    ((1, [0, 0, 1, 3, 3], [0, float("inf"), 2]), r"control\[1\] is inf"),
    ((-1, [0, 1], [0, 1]), r"degree must be an integer >= 0"),
    ((1.5, [0, 0, 1, 1], [0, 1]), r"degree must be an integer >= 0"),
    ((1, [1, 1, 1, 1], [0, 1]), r"multiplicity|empty"),
    ((1, [0, 0, 1, 1, 1, 2, 2], [0, 1, 2, 3, 4]), r"knots\[2\] = 1.0 has multiplicity 3"),
])
def test_validation_names_the_field(args, match):
    with pytest.raises(ValueError, match=match):
        BSplineCurve(*args)


def test_scipy_round_trip_and_repr():
    from scipy.interpolate import make_interp_spline

    spl = make_interp_spline(np.linspace(0, 1, 8), np.sin(np.arange(8.0)), k=4)
    cur = BSplineCurve.from_scipy(spl, unit="deg")
    assert cur.unit == "deg" and cur.degree == 4
    x = np.linspace(0, 1, 33)
    np.testing.assert_allclose(cur.to_scipy()(x), spl(x), atol=1e-14)
    assert "degree 4" in repr(cur)


# -- property tests ---------------------------------------------------------------------------------


@st.composite
def bsplines(draw):
    k = draw(st.integers(0, 5))
    n_inner = draw(st.integers(0, 8))
    inner = sorted(draw(st.lists(st.sampled_from([0.5, 1.0, 1.25, 2.0, 3.5, 4.0, 4.75]), min_size=n_inner,
                                 max_size=n_inner)))
    # cap multiplicities at k + 1
    capped: list[float] = []
    for x in inner:
        if capped.count(x) < k + 1:
            capped.append(x)
    clamped = draw(st.booleans())
    if clamped:
        t = [0.0] * (k + 1) + capped + [5.0] * (k + 1)
    else:
        t = [-0.5 * (k - i) for i in range(k + 1)] + capped + [5.0 + 0.5 * i for i in range(k + 1)]
        t[k] = 0.0
    n = len(t) - k - 1
    c = draw(st.lists(st.floats(-100, 100), min_size=n, max_size=n))
    return BSplineCurve(k, t, c)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cur=bsplines())
def test_random_bsplines_match_scipy(cur):
    lo, hi = cur.domain
    x = np.concatenate([np.linspace(lo, hi, 97), np.array(cur.knots)])
    x = x[(x >= lo) & (x <= hi)]
    ref = cur.to_scipy()(x)
    scale = max(float(np.max(np.abs(cur.control))), 1.0)
    assert np.max(np.abs(cur(x) - ref)) <= 1e-12 * scale


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cur=bsplines(), where=st.floats(0.0, 1.0), times=st.integers(1, 3))
def test_knot_insertion_preserves_values(cur, where, times):
    lo, hi = cur.domain
    x0 = lo + where * (hi - lo)
    near = np.array(cur.knots)[np.abs(np.array(cur.knots) - x0) < 1e-6 * (hi - lo)]
    if len(near):  # keep intervals representable: insert at the knot itself instead
        x0 = float(near[0])
    have = cur.knots.count(x0)
    times = min(times, cur.degree + 1 - have)
    if times < 1:
        return
    new = insert_knot(cur, x0, times)
    x = np.linspace(lo, hi, 211)
    scale = max(float(np.max(np.abs(cur.control))), 1.0)
    assert np.max(np.abs(new(x) - cur(x))) <= 1e-12 * scale
