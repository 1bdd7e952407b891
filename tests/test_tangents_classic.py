"""Classic tangent modes (catmull_rom, cardinal, tcb, monotone, natural, plateau).

Conformance against committed scipy fixtures (tests/data/reference/scipy_*.json, made by
tests/reference/make_scipy_fixtures.py) to 1e-9 of the value range, formulas, run boundaries,
the periodic case, and property tests (interpolation, no overshoot, continuity per mode). Handles
are checked twice: through the real :class:`~motioncurves.curve.Curve` and through a Hermite
evaluator built here from the handles alone.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motioncurves.curve import Curve
from motioncurves.extrapolation import Extrapolation
from motioncurves.keys import Key
from motioncurves.tangents import resolve
from motioncurves.tangents.classic import (
    cardinal_slopes,
    is_cyclic,
    monotone_slopes,
    natural_runs,
    natural_slopes,
    plateau_slopes,
    resolve_classic,
    tcb_slopes,
)

DATA = Path(__file__).parent / "data" / "reference"
TOL = 1e-9
CYCLE = Extrapolation("cycle")


def _fixture(name: str) -> list[dict]:
    return json.loads((DATA / f"scipy_{name}.json").read_text())["cases"]


def _rel_err(got: np.ndarray, want: np.ndarray) -> float:
    scale = max(float(np.ptp(want)), float(np.max(np.abs(want))) * 1e-3, 1e-300)
    return float(np.max(np.abs(np.asarray(got) - want)) / scale)


# -- an independent Hermite evaluator built from handles ------------------------------------------


def hermite_pieces(t: np.ndarray, v: np.ndarray, vin: np.ndarray, hin: np.ndarray,
                   hout: np.ndarray) -> np.ndarray:
    """Power coefficients (lowest first, in t - t_i) of the Hermite cubic of each segment, from the
    handles' slopes (checking they are a third of the interval)."""
    h = np.diff(t)
    np.testing.assert_allclose(hout[:-1, 0], h / 3, rtol=1e-14)
    np.testing.assert_allclose(hin[1:, 0], -h / 3, rtol=1e-14)
    m0 = hout[:-1, 1] / hout[:-1, 0]
    m1 = hin[1:, 1] / hin[1:, 0]
    y0, y1 = v[:-1], vin[1:]
    d = (y1 - y0) / h
    return np.column_stack([y0, m0, (3 * d - 2 * m0 - m1) / h, (m0 + m1 - 2 * d) / h**2])


def piece_derivs(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Value and first three derivatives of each row's cubic at local x (one x per row): (rows, 4)."""
    a0, a1, a2, a3 = c.T
    return np.column_stack([a0 + x * (a1 + x * (a2 + x * a3)), a1 + x * (2 * a2 + 3 * x * a3),
                            2 * a2 + 6 * a3 * x, 6 * a3])


def joins(t: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(left, right) value and derivatives at the interior keys: end of piece i-1, start of piece i."""
    h = np.diff(t)
    left = piece_derivs(c[:-1], h[:-1])
    right = piece_derivs(c[1:], np.zeros(len(c) - 1))
    return left, right


def keys_of(t, v, mode, vin=None, **kw) -> list[Key]:
    vin = [None] * len(t) if vin is None else vin
    return [Key(float(a), float(b), tangent=mode, v_in=None if c is None else float(c), **kw)
            for a, b, c in zip(t, v, vin, strict=True)]


HOLD = Extrapolation()


def handles(keys, pre=HOLD, post=HOLD):
    return resolve(keys, pre=pre, post=post)


def arrays(keys):
    t = np.array([k.t for k in keys])
    v = np.array([k.v for k in keys])
    vin = np.array([k.value_in for k in keys])
    return t, v, vin


# -- conformance vs scipy (committed fixtures) ----------------------------------------------------


@pytest.mark.parametrize("case", _fixture("natural"), ids=lambda c: c["name"])
@pytest.mark.parametrize("weighted", [True, False])
def test_natural_matches_cubicspline(case, weighted):
    t, v, x = (np.array(case[k]) for k in ("t", "v", "x"))
    c = Curve(keys_of(t, v, "natural"), weighted=weighted)
    assert np.all(c.piecewise.kinds == 0)
    assert _rel_err(c(x), np.array(case["y"])) <= TOL
    assert _rel_err(c(x), np.array(case["y_bspl"])) <= TOL
    dy = np.array(case["dy"])
    inside = x < t[-1]  # at the last key the post extrapolation (constant) holds
    assert _rel_err(c(x[inside], 1), dy[inside]) <= TOL
    keys_at = np.isin(x, t)
    assert _rel_err(natural_slopes(t, v), dy[keys_at]) <= TOL


@pytest.mark.parametrize("case", _fixture("periodic"), ids=lambda c: c["name"])
def test_periodic_matches_cubicspline(case):
    t, v, x = (np.array(case[k]) for k in ("t", "v", "x"))
    c = Curve(keys_of(t, v, "natural"), pre=CYCLE, post=CYCLE)
    y = np.array(case["y"])
    assert _rel_err(c(x), y) <= TOL
    assert _rel_err(c(x, 1), np.array(case["dy"])) <= TOL  # cycling: the seam is C1 and C2
    # and one period either side, through the engine's cycling
    p = t[-1] - t[0]
    inner = x[(x > t[0]) & (x < t[-1])]
    y_in = y[(x > t[0]) & (x < t[-1])]
    if len(inner):
        assert _rel_err(c(inner - p), y_in) <= TOL
        assert _rel_err(c(inner + 2 * p), y_in) <= TOL


@pytest.mark.parametrize("case", _fixture("pchip"), ids=lambda c: c["name"])
def test_monotone_matches_pchip(case):
    t, v, x = (np.array(case[k]) for k in ("t", "v", "x"))
    c = Curve(keys_of(t, v, "monotone"))
    assert _rel_err(c(x), np.array(case["y"])) <= TOL
    dy = np.array(case["dy"])
    inside = x < t[-1]
    assert _rel_err(c(x[inside], 1), dy[inside]) <= TOL
    assert _rel_err(monotone_slopes(t, v), dy[np.isin(x, t)]) <= TOL


@pytest.mark.parametrize("case", _fixture("hermite"), ids=lambda c: c["name"])
@pytest.mark.parametrize("weighted", [True, False])
def test_explicit_slopes_match_cubic_hermite(case, weighted):
    t, v, m, x = (np.array(case[k]) for k in ("t", "v", "m", "x"))
    h = np.diff(t)
    hp = np.concatenate([h[:1], h])
    hn = np.concatenate([h, h[-1:]])
    keys = [Key(t[i], v[i], tangent="free", in_handle=(-hp[i] / 3, -m[i] * hp[i] / 3),
                out_handle=(hn[i] / 3, m[i] * hn[i] / 3)) for i in range(len(t))]
    c = Curve(keys, weighted=weighted)
    assert np.all(c.piecewise.kinds == 0)
    assert _rel_err(c(x), np.array(case["y"])) <= TOL
    inside = x < t[-1]
    assert _rel_err(c(x[inside], 1), np.array(case["dy"])[inside]) <= TOL


def test_fixtures_cover_the_brief():
    counts = {len(c["t"]) for c in _fixture("natural")}
    assert {2, 3}.issubset(counts) and max(counts) >= 50
    counts = {len(c["t"]) for c in _fixture("pchip")}
    assert {2, 3}.issubset(counts) and max(counts) >= 50
    spans = [np.ptp(np.log10(np.diff(c["t"]))) for c in _fixture("pchip") if len(c["t"]) > 10]
    assert max(spans) > 4  # very uneven spacing: intervals over four orders of magnitude


# -- formulas ---------------------------------------------------------------------------------------


T5 = np.array([0.0, 1.0, 3.0, 3.5, 6.0])
V5 = np.array([0.0, 2.0, 1.0, 4.0, 4.5])


def test_catmull_rom_and_cardinal_formula():
    m = cardinal_slopes(T5, V5)
    want = (V5[2:] - V5[:-2]) / (T5[2:] - T5[:-2])
    np.testing.assert_allclose(m[1:-1], want, rtol=1e-15)
    assert m[0] == pytest.approx((V5[1] - V5[0]) / (T5[1] - T5[0]))
    assert m[-1] == pytest.approx((V5[-1] - V5[-2]) / (T5[-1] - T5[-2]))
    tension = np.array([0.0, 0.25, 0.5, 1.0, 0.5])
    np.testing.assert_allclose(cardinal_slopes(T5, V5, tension), (1 - tension) * m, rtol=1e-15)
    assert np.all(cardinal_slopes(T5, V5, 1.0) == 0)


def test_catmull_rom_handles_are_a_third():
    keys = keys_of(T5, V5, "catmull_rom")
    hin, hout = handles(keys)
    m = cardinal_slopes(T5, V5)
    h = np.diff(T5)
    np.testing.assert_allclose(hout[:-1], np.column_stack([h / 3, m[:-1] * h / 3]), rtol=1e-15)
    np.testing.assert_allclose(hin[1:], np.column_stack([-h / 3, -m[1:] * h / 3]), rtol=1e-15)
    # outer sides: the key's slope over the other side's interval
    np.testing.assert_allclose(hin[0], [-h[0] / 3, -m[0] * h[0] / 3])
    np.testing.assert_allclose(hout[-1], [h[-1] / 3, m[-1] * h[-1] / 3])


def test_tcb_reduces_to_cardinal_and_formula():
    tension = np.array([0.1, 0.2, -0.3, 0.4, 0.0])
    m_in, m_out = tcb_slopes(T5, V5, tension, 0.0, 0.0)
    np.testing.assert_allclose(m_in, cardinal_slopes(T5, V5, tension), rtol=1e-14)
    np.testing.assert_allclose(m_out, m_in, rtol=0)
    T, C, B = 0.2, -0.5, 0.3
    m_in, m_out = tcb_slopes(T5, V5, T, C, B)
    i = 2
    a = V5[i] - V5[i - 1]
    d = V5[i + 1] - V5[i]
    hsum = T5[i + 1] - T5[i - 1]
    assert m_out[i] == pytest.approx((1 - T) * ((1 + B) * (1 + C) * a + (1 - B) * (1 - C) * d) / hsum)
    assert m_in[i] == pytest.approx((1 - T) * ((1 + B) * (1 - C) * a + (1 - B) * (1 + C) * d) / hsum)
    # ends: one-sided difference with the tension factor
    assert m_in[0] == m_out[0] == pytest.approx((1 - T) * (V5[1] - V5[0]) / (T5[1] - T5[0]))


def test_tcb_uneven_spacing_adjustment():
    # Kochanek-Bartels: on uniform keys the tangents per unit parameter are
    # TD = (1-T)/2 [(1+B)(1+C) A + (1-B)(1-C) D]; the spacing adjustment keeps the speed on uneven
    # keys, so stretching one interval does not change the slopes in t at the middle key much:
    t = np.array([0.0, 1.0, 2.0])
    v = np.array([0.0, 1.0, 2.0])
    m_in, m_out = tcb_slopes(t, v, 0.0, 0.0, 0.0)
    assert m_in[1] == m_out[1] == pytest.approx(1.0)
    # a straight line stays straight with any spacing (slope = chord)
    t = np.array([0.0, 0.1, 5.0])
    v = 3.0 * t
    m_in, m_out = tcb_slopes(t, v, 0.0, 0.0, 0.0)
    np.testing.assert_allclose([m_in[1], m_out[1]], [3.0, 3.0], rtol=1e-14)
    # bias +1 follows the incoming chord only, -1 the outgoing one (both sides alike when C = 0)
    v = np.array([0.0, 1.0, 1.0])
    m_in, m_out = tcb_slopes(t, v, 0.0, 0.0, 1.0)
    assert m_out[1] == pytest.approx(2 * 1.0 / 5.0)
    m_in, m_out = tcb_slopes(t, v, 0.0, 0.0, -1.0)
    assert m_out[1] == pytest.approx(0.0)


def test_tcb_continuity_breaks_c1():
    keys = keys_of(T5, V5, "tcb", continuity=0.5)
    hin, hout = handles(keys)
    t, v, vin = arrays(keys)
    left, right = joins(t, hermite_pieces(t, v, vin, hin, hout))
    np.testing.assert_allclose(left[:, 0], right[:, 0], atol=1e-12)  # C0
    assert np.all(np.abs(left[:, 1] - right[:, 1]) > 1e-6)  # not C1


def test_monotone_two_keys_is_linear():
    m = monotone_slopes([0.0, 2.0], [1.0, 5.0])
    np.testing.assert_allclose(m, [2.0, 2.0])


def test_plateau_definition():
    t = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    v = np.array([0.0, 1.0, 2.5, 1.0, 1.0, 2.0, 12.0])
    m = plateau_slopes(t, v)
    assert m[0] == 0 and m[-1] == 0  # ends flat
    assert m[1] == pytest.approx(1.25)  # smooth: secants 1, 1.5; spline slope 1.25 <= 3 * 1
    assert m[2] == 0  # a maximum
    assert m[3] == 0 and m[4] == 0  # level with a neighbour
    assert m[5] == 0  # secants 1 and 10: spline slope 5.5 > 3 * 1 would overshoot key 4: flat
    # uneven spacing: the spline slope is the chord of the neighbours
    m = plateau_slopes([0.0, 1.0, 4.0], [0.0, 1.0, 2.0])
    assert m[1] == pytest.approx(0.5)


def test_single_key_and_other_modes_untouched():
    hin = np.full((1, 2), np.nan)
    hout = np.full((1, 2), np.nan)
    k = [Key(0.0, 1.0, tangent="natural")]
    resolve_classic(k, np.array([0.0]), np.array([1.0]), np.array([1.0]), hin, hout, pre=Extrapolation(),
                    post=Extrapolation())
    assert np.all(hin == 0) and np.all(hout == 0)
    keys = [Key(0.0, 0.0, tangent=("flat", "catmull_rom")), Key(1.0, 1.0, tangent=("monotone", "free"),
                                                                   out_handle=(0.5, 7.0)), Key(2.0, 0.0)]
    t, v, vin = arrays(keys)
    hin = np.full((3, 2), np.nan)
    hout = np.full((3, 2), np.nan)
    resolve_classic(keys, t, v, vin, hin, hout, pre=Extrapolation(), post=Extrapolation())
    assert np.isnan(hin[0]).all() and np.isnan(hout[1]).all() and np.isnan(hin[2]).all()
    assert not np.isnan(hout[0]).any() and not np.isnan(hin[1]).any()


def test_pure_functions_validate():
    with pytest.raises(ValueError, match="strictly increasing"):
        natural_slopes([0.0, 1.0, 1.0], [0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="tension"):
        cardinal_slopes([0.0, 1.0, 2.0], [0.0, 1.0, 2.0], [0.1, 0.2])


# -- natural runs, periodic, dual values ------------------------------------------------------------


def test_natural_run_inside_other_modes():
    from scipy.interpolate import CubicSpline

    t = np.array([0.0, 1.0, 2.5, 3.0, 4.5, 6.0, 7.0, 9.0])
    v = np.array([0.0, 3.0, -1.0, 2.0, 0.5, 4.0, 1.0, 0.0])
    modes = ["flat", ("flat", "natural"), "natural", "natural", "natural", ("natural", "flat"), "flat",
             "flat"]
    keys = [Key(a, b, tangent=m) for a, b, m in zip(t, v, modes, strict=True)]
    assert natural_runs(keys) == [(1, 5)]
    hin, hout = handles(keys)
    c = hermite_pieces(t, v, v, hin, hout)
    ref = CubicSpline(t[1:6], v[1:6], bc_type="natural")
    x = np.linspace(t[1], t[5], 300)
    i = np.clip(np.searchsorted(t, x, "right") - 1, 0, len(t) - 2)
    got = piece_derivs(c[i], x - t[i])[:, 0]
    assert _rel_err(got, ref(x)) <= TOL
    left, right = joins(t, c)
    # C2 inside the run (keys 2..4), zero curvature at the run's ends (start of piece 1, end of piece 4)
    np.testing.assert_allclose(left[1:4, :3], right[1:4, :3], atol=1e-12)
    assert abs(right[0, 2]) <= 1e-12
    assert abs(left[4, 2]) <= 1e-12


def test_natural_side_outside_a_run():
    t = np.array([0.0, 1.0, 2.0, 4.0])
    v = np.array([0.0, 1.0, 0.0, 2.0])
    # key 2's out side is natural but key 3's in side is not: key 2 keeps the run's slope (C1)
    keys = [Key(0.0, 0.0, tangent="natural"), Key(1.0, 1.0, tangent="natural"),
            Key(2.0, 0.0, tangent="natural"), Key(4.0, 2.0, tangent="flat")]
    hin, hout = handles(keys)
    assert natural_runs(keys) == [(0, 2)]
    m = natural_slopes(t[:3], v[:3])
    assert hout[2, 1] / hout[2, 0] == pytest.approx(m[2])
    assert hin[2, 1] / hin[2, 0] == pytest.approx(m[2])
    assert hin[0, 1] / hin[0, 0] == pytest.approx(m[0])  # first key's outer side
    # a lone natural side between non-natural keys: the secant
    keys = [Key(0.0, 0.0, tangent="flat"), Key(1.0, 1.0, tangent=("flat", "natural")),
            Key(3.0, 0.0, tangent="flat")]
    hin, hout = handles(keys)
    assert natural_runs(keys) == []
    assert hout[1, 1] / hout[1, 0] == pytest.approx(-0.5)
    # a linear segment splits a run
    keys = keys_of(t, v, "natural")
    keys[1] = keys[1].replace(interp="linear")
    assert natural_runs(keys) == [(0, 1), (2, 3)]


def test_periodic_with_unequal_ends_is_periodic_in_derivatives():
    t = np.array([0.0, 0.7, 2.0, 2.4, 4.0])
    v = np.array([0.0, 2.0, -1.0, 0.5, 1.5])  # v_last != v_first: the value jumps at the seam
    c = Curve(keys_of(t, v, "natural"), pre=CYCLE, post=CYCLE)
    pw = c.piecewise
    for d in (1, 2):
        start = float(pw.one_sided(np.array([t[0]]), d, "right")[0])
        end = float(pw.one_sided(np.array([t[-1]]), d, "left")[0])
        assert start == pytest.approx(end, abs=1e-12)
    # inside, C2 at every key
    hin, hout = handles(c.keys, CYCLE, CYCLE)
    left, right = joins(t, hermite_pieces(t, v, v, hin, hout))
    np.testing.assert_allclose(left[:, :3], right[:, :3], atol=1e-12)
    # and with equal ends it is scipy's periodic spline (checked against fixtures above)
    assert is_cyclic(CYCLE, Extrapolation("cycle_offset"))
    assert not is_cyclic(CYCLE, Extrapolation("cycle", count=2))
    assert not is_cyclic(CYCLE, Extrapolation("constant"))


def test_cyclic_local_modes_wrap_the_seam():
    t = np.array([0.0, 1.0, 2.5, 4.0])
    v = np.array([1.0, 3.0, 0.0, 1.0])
    for mode in ("catmull_rom", "monotone", "tcb", "cardinal"):
        c = Curve(keys_of(t, v, mode, tension=0.3), pre=CYCLE, post=CYCLE)
        pw = c.piecewise
        start = float(pw.one_sided(np.array([t[0]]), 1, "right")[0])
        end = float(pw.one_sided(np.array([t[-1]]), 1, "left")[0])
        assert start == pytest.approx(end, abs=1e-12), mode
    # not cyclic: one-sided ends
    m = cardinal_slopes(t, v)
    assert m[0] == pytest.approx(2.0)
    mp = cardinal_slopes(t, v, periodic=True)
    assert mp[0] == pytest.approx(mp[-1]) == pytest.approx((3.0 - 0.0) / (1.0 + 1.5))


def test_dual_valued_keys_use_v_in():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    v = np.array([0.0, 5.0, 1.0, 2.0])
    vin = np.array([0.0, 1.0, 1.0, 2.0])  # key 1 arrives at 1 and leaves from 5
    for mode in ("natural", "catmull_rom", "monotone", "plateau"):
        keys = keys_of(t, v, mode, vin=[None, 1.0, None, None])
        hin, hout = handles(keys)
        c = hermite_pieces(t, v, vin, hin, hout)
        left, right = joins(t, c)
        assert left[0, 0] == pytest.approx(1.0) and right[0, 0] == pytest.approx(5.0)
        np.testing.assert_allclose(left[:, 1], right[:, 1], atol=1e-12)  # C1 in the derivative
        if mode == "natural":
            np.testing.assert_allclose(left[:, 2], right[:, 2], atol=1e-12)
    # the secants see the arriving value: catmull-rom at key 1 is (1 - 0)/1 and (1 - 5)/1 averaged
    m = cardinal_slopes(t, v, vin=vin)
    assert m[1] == pytest.approx(((1.0 - 0.0) + (1.0 - 5.0)) / 2.0)


# -- property tests ---------------------------------------------------------------------------------

INTERPOLATING = ("catmull_rom", "cardinal", "tcb", "monotone", "natural", "plateau")


@st.composite
def key_data(draw, min_keys=2, max_keys=12):
    n = draw(st.integers(min_keys, max_keys))
    gaps = draw(st.lists(st.floats(1e-3, 1e3), min_size=n - 1, max_size=n - 1))
    t = np.concatenate([[draw(st.floats(-100, 100))], np.zeros(n - 1)])
    t[1:] = t[0] + np.cumsum(gaps)
    v = np.array(draw(st.lists(st.floats(-1e3, 1e3), min_size=n, max_size=n)))
    # sometimes repeated values (flat parts)
    if draw(st.booleans()):
        v = np.round(v / 100.0) * 100.0
    if np.any(np.diff(t) <= 0):
        t = np.arange(n, dtype=float)
    return t, v


def _curve_pieces(t, v, mode, vin=None, pre=HOLD, post=HOLD, **kw):
    keys = keys_of(t, v, mode, vin=vin, **kw)
    hin, hout = handles(keys, pre, post)
    tt, vv, vi = arrays(keys)
    return hermite_pieces(tt, vv, vi, hin, hout)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=key_data(), mode=st.sampled_from(INTERPOLATING), cyclic=st.booleans())
def test_every_mode_passes_through_its_keys(data, mode, cyclic):
    t, v = data
    ex = CYCLE if cyclic else Extrapolation()
    c = _curve_pieces(t, v, mode, pre=ex, post=ex, tension=0.3, continuity=0.2, bias=-0.1)
    h = np.diff(t)
    scale = max(float(np.max(np.abs(v))), 1.0)
    np.testing.assert_allclose(c[:, 0], v[:-1], atol=1e-12 * scale)
    end = piece_derivs(c, h)[:, 0]
    np.testing.assert_allclose(end, v[1:], atol=1e-9 * scale)
    # and the real Curve agrees
    curve = Curve(keys_of(t, v, mode, tension=0.3, continuity=0.2, bias=-0.1), pre=ex, post=ex)
    np.testing.assert_allclose(curve(t), v, atol=1e-9 * scale)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=key_data(min_keys=2, max_keys=10), mode=st.sampled_from(["monotone", "plateau"]),
       cyclic=st.booleans())
def test_monotone_and_plateau_never_overshoot(data, mode, cyclic):
    t, v = data
    ex = CYCLE if cyclic else Extrapolation()
    c = _curve_pieces(t, v, mode, pre=ex, post=ex)
    h = np.diff(t)
    u = np.linspace(0.0, 1.0, 101)
    y = np.array([piece_derivs(np.repeat(c[i : i + 1], len(u), 0), u * h[i])[:, 0] for i in range(len(h))])
    lo = np.minimum(v[:-1], v[1:])[:, None]
    hi = np.maximum(v[:-1], v[1:])[:, None]
    slack = 1e-9 * max(float(np.ptp(v)), 1.0)
    assert np.all(y >= lo - slack) and np.all(y <= hi + slack)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=key_data(min_keys=3), mode=st.sampled_from(INTERPOLATING), continuity=st.sampled_from([0.0, 0.4]))
def test_continuity_per_mode(data, mode, continuity):
    t, v = data
    c = _curve_pieces(t, v, mode, tension=0.25, continuity=continuity, bias=0.3)
    left, right = joins(t, c)
    h = np.diff(t)
    hmin = np.minimum(h[:-1], h[1:])
    vs = max(float(np.ptp(v)), 1.0)
    # C0 always
    np.testing.assert_allclose(left[:, 0], right[:, 0], atol=1e-9 * vs)
    slope_scale = vs / hmin
    if mode != "tcb" or continuity == 0.0:
        assert np.all(np.abs(left[:, 1] - right[:, 1]) <= 1e-9 * slope_scale)
    if mode == "natural":
        assert np.all(np.abs(left[:, 2] - right[:, 2]) <= 1e-7 * slope_scale / hmin)


def test_continuity_figures_through_the_engine():
    rng = np.random.default_rng(3)
    t = np.concatenate([[0.0], np.cumsum(rng.uniform(0.1, 2.0, 15))])
    v = rng.normal(0, 3, 16)
    for mode, order in (("natural", 2), ("catmull_rom", 1), ("monotone", 1), ("plateau", 1), ("cardinal", 1)):
        pw = Curve(keys_of(t, v, mode, tension=0.4)).piecewise
        inner = t[1:-1]
        for d in range(order + 1):
            a = pw.one_sided(inner, d, "left")
            b = pw.one_sided(inner, d, "right")
            assert np.max(np.abs(a - b)) <= 1e-9 * max(1.0, np.max(np.abs(a))), (mode, d)
