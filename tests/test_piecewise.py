"""The engine: evaluation, calculus, continuity, restructuring, scipy conversion."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BPoly, CubicSpline, PPoly

from motioncurves import basis
from motioncurves.extrapolation import CONSTANT, CYCLE, CYCLE_OFFSET, EXTEND, LINEAR, OSCILLATE
from motioncurves.piecewise import BEZIER, POLY, EndRule, Piecewise, SegmentTable, evaluate, solve_bezier_x


def random_ppoly(rng: np.random.Generator, n: int = 20, k: int = 4) -> PPoly:
    x = np.cumsum(rng.uniform(0.1, 2.0, n + 1))
    c = rng.normal(size=(k, n))
    return PPoly(c, x)


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 30), k=st.integers(1, 8))
def test_agrees_with_scipy_ppoly(seed: int, n: int, k: int) -> None:
    rng = np.random.default_rng(seed)
    pp = random_ppoly(rng, n, k)
    pw = Piecewise.from_ppoly(pp)
    t = np.concatenate([rng.uniform(pp.x[0] - 1, pp.x[-1] + 1, 300), pp.x])
    for d in range(min(k, 4)):
        assert rel_err(np.asarray(pw(t, d)), pp(t, d)) < 1e-12


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 20), k=st.integers(0, 6))
def test_agrees_with_scipy_bpoly_and_round_trips(seed: int, n: int, k: int) -> None:
    rng = np.random.default_rng(seed)
    x = np.cumsum(rng.uniform(0.2, 2.0, n + 1))
    bp = BPoly(rng.normal(size=(k + 1, n)), x)
    pw = Piecewise.from_bpoly(bp)
    t = rng.uniform(x[0], x[-1], 400)
    assert rel_err(np.asarray(pw(t)), bp(t)) < 1e-12
    back = pw.to_bpoly()
    assert rel_err(back(t), bp(t)) < 1e-12  # type: ignore[operator]
    pp = pw.to_ppoly()
    assert rel_err(pp(t), bp(t)) < 1e-12  # type: ignore[operator]


def test_scalar_in_float_out_and_nan() -> None:
    pw = Piecewise.from_poly([0, 1, 2], [[0, 1], [1, -1]])
    y = pw(0.5)
    assert isinstance(y, float) and y == 0.5
    out = np.asarray(pw(np.array([np.nan, 0.25, np.nan])))
    assert np.isnan(out[0]) and np.isnan(out[2]) and out[1] == 0.25
    assert np.asarray(pw(np.zeros(0))).shape == (0,)
    assert np.asarray(pw(np.ones((2, 3)) * 0.5)).shape == (2, 3)


@pytest.mark.parametrize(
    "breaks, msg",
    [([0, 1, 1, 2], "duplicate"), ([0, 2, 1], "unsorted"), ([0, np.nan, 1], "finite"), ([0], "at least 2")],
)
def test_bad_breakpoints_name_index_and_value(breaks: list[float], msg: str) -> None:
    n = max(len(breaks) - 1, 1)
    with pytest.raises(ValueError, match=msg):
        Piecewise.from_poly(breaks, np.zeros((n, 2)))


def test_bad_coefficients() -> None:
    with pytest.raises(ValueError, match=r"shape"):
        Piecewise.from_poly([0, 1, 2], np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"coef\[1, 0\]"):
        Piecewise.from_poly([0, 1, 2], [[0.0, 1.0], [np.inf, 0.0]])


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_derivative_of_antiderivative_is_identity(seed: int) -> None:
    rng = np.random.default_rng(seed)
    pw = Piecewise.from_ppoly(random_ppoly(rng, int(rng.integers(1, 15)), int(rng.integers(1, 7))))
    t = rng.uniform(*pw.domain, 200)
    anti = pw.antiderivative()
    assert rel_err(np.asarray(anti.derivative()(t)), np.asarray(pw(t))) < 1e-12
    assert rel_err(np.asarray(anti(t, 1)), np.asarray(pw(t))) < 1e-12
    # continuous across knots, zero at the start
    assert anti(pw.domain[0]) == 0.0
    assert np.all(anti.continuity(tol=1e-9, max_order=1) >= 0)
    a, b = np.sort(rng.uniform(*pw.domain, 2))
    sp = pw.to_ppoly()
    assert abs(pw.integrate(a, b) - sp.integrate(a, b)) < 1e-10 * max(1.0, abs(sp.integrate(a, b)))  # type: ignore[attr-defined]


def test_bezier_integral_is_exact() -> None:
    # a weighted Bezier segment: integrate and compare with dense quadrature on the y(x) solve
    row = np.array([0.0, 0.8, 1.1, 2.0, 0.0, 2.0, -1.0, 1.0])
    pw = Piecewise(np.array([0.0, 2.0]), np.array([BEZIER]), row[None, :])
    # exact value: integral of y(u) x'(u) du over [0, 1] via numpy polynomials
    px = np.polynomial.Polynomial(basis.bernstein_to_power(3) @ row[:4])
    py = np.polynomial.Polynomial(basis.bernstein_to_power(3) @ row[4:])
    exact = (py * px.deriv()).integ()(1.0) - (py * px.deriv()).integ()(0.0)
    assert abs(pw.integrate(0.0, 2.0) - exact) < 1e-10


def test_roots_extrema_value_range() -> None:
    # (t-1)(t-2)(t-3) on [0, 4]
    c = np.polynomial.polynomial.polyfromroots([1, 2, 3])
    pw = Piecewise.from_poly([0, 1.5, 4], [c, basis.shift_power(c, 1.5)])
    r = pw.roots()
    np.testing.assert_allclose(r, [1, 2, 3], atol=1e-12)
    t, v = pw.extrema()
    inner = t[(t > 0) & (t < 4 - 1e-9)]
    np.testing.assert_allclose(inner, [2 - 1 / np.sqrt(3), 2 + 1 / np.sqrt(3)], atol=1e-10)
    lo, hi = pw.value_range()
    assert abs(lo - np.polyval(c[::-1], 0)) < 1e-12 and abs(hi - np.polyval(c[::-1], 4)) < 1e-9


def test_bezier_roots_and_extrema() -> None:
    row = np.array([0.0, 1.0, 2.0, 3.0, -1.0, 3.0, -3.0, 1.0])  # x linear in u: x = 3u
    pw = Piecewise(np.array([0.0, 3.0]), np.array([BEZIER]), row[None, :])
    # y(u) = -1 + 12u - 24u^2 + 14u^3 ... compare with dense sampling
    t = np.linspace(0, 3, 300001)
    y = np.asarray(pw(t))
    crossings = t[:-1][np.sign(y[:-1]) != np.sign(y[1:])]
    # a root where the samples' sign is float noise (y = 0 at t = 1.5 exactly) may cross twice on
    # the grid (CI of f083eb4: 1.49999 and 1.5 on the kernels' fused multiply-adds): one crossing
    crossings = crossings[np.concatenate([[True], np.diff(crossings) > 1e-3])]
    np.testing.assert_allclose(pw.roots(), crossings, atol=2e-5)
    lo, hi = pw.value_range()
    assert abs(lo - y.min()) < 1e-8 and abs(hi - y.max()) < 1e-8


def constructed_join(order: int) -> Piecewise:
    """Two cubic pieces meeting at t=1 with exactly C^order continuity (order -1..2)."""
    left = np.array([1.0, 2.0, 3.0, 4.0])
    at1 = [basis.horner(left, 1.0, d) for d in range(4)]
    right = np.array([at1[0], at1[1], at1[2] / 2, at1[3] / 6 + 1.0])  # C2, jump in the 3rd
    if order < 2:
        right[2] += 0.5
    if order < 1:
        right[1] += 0.5
    if order < 0:
        right[0] += 0.5
    return Piecewise.from_poly([0, 1, 2], [left, right])


@pytest.mark.parametrize("order", [-1, 0, 1, 2])
def test_continuity_detection(order: int) -> None:
    assert constructed_join(order).continuity().tolist() == [order]


def test_continuity_cubic_spline_is_c2() -> None:
    x = np.array([0, 0.5, 1.3, 2.0, 4.0, 4.1])
    cs = CubicSpline(x, np.sin(x), bc_type="natural")
    cont = Piecewise.from_ppoly(cs).continuity()
    assert np.all(cont >= 2)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), frac=st.floats(0.01, 0.99))
def test_split_preserves_values(seed: int, frac: float) -> None:
    rng = np.random.default_rng(seed)
    pw = Piecewise.from_ppoly(random_ppoly(rng, 5, 4))
    lo, hi = pw.domain
    ts = lo + frac * (hi - lo)
    sp = pw.split(ts)
    assert sp.n_segments == pw.n_segments + (0 if ts in pw.breaks else 1)
    t = np.linspace(lo, hi, 1000)
    assert rel_err(np.asarray(sp(t)), np.asarray(pw(t))) < 1e-12
    # join back a restricted window
    a, b = lo + 0.2 * (hi - lo), lo + 0.7 * (hi - lo)
    left = pw.restrict(lo, a)
    mid = pw.restrict(a, b)
    joined = left.join(mid)
    tt = np.linspace(lo, b, 500)
    assert rel_err(np.asarray(joined(tt)), np.asarray(pw(tt))) < 1e-12


def test_split_bezier_de_casteljau() -> None:
    row = np.array([0.0, 0.1, 1.9, 2.0, 0.0, 3.0, -2.0, 1.0])  # near-vertical start
    pw = Piecewise(np.array([0.0, 2.0]), np.array([BEZIER]), row[None, :])
    sp = pw.split(0.37)
    t = np.linspace(0, 2, 1000)
    assert np.max(np.abs(np.asarray(sp(t)) - np.asarray(pw(t)))) < 1e-12
    assert sp.kinds.tolist() == [BEZIER, BEZIER]
    for d in (1, 2):
        tt = np.linspace(0.05, 1.95, 50)
        assert rel_err(np.asarray(sp(tt, d)), np.asarray(pw(tt, d))) < 1e-9


def test_bezier_solve_and_derivatives_against_finite_differences() -> None:
    row = np.array([0.0, 0.9, 1.2, 2.0, 0.0, 1.5, -0.5, 1.0])
    pw = Piecewise(np.array([0.0, 2.0]), np.array([BEZIER]), row[None, :])
    u = np.linspace(0, 1, 101)
    x = basis.bernstein_eval(row[:4], u)
    y = basis.bernstein_eval(row[4:], u)
    assert np.max(np.abs(np.asarray(pw(x)) - y)) < 1e-13
    assert np.max(np.abs(solve_bezier_x(np.tile(row[:4], (101, 1)), x) - u)) < 1e-12
    t = np.linspace(0.1, 1.9, 37)
    h = 1e-4
    for d in (1, 2, 3):
        fd = (np.asarray(pw(t + h, d - 1)) - np.asarray(pw(t - h, d - 1))) / (2 * h)
        assert np.max(np.abs(np.asarray(pw(t, d)) - fd)) < 1e-5 * max(1, float(np.max(np.abs(fd))))


def test_extrapolation_rules() -> None:
    # a linear ramp 0..1 on [0, 1] then 1..3 on [1, 2]
    coef = [[0.0, 1.0], [1.0, 2.0]]
    base = dict(breaks=[0, 1, 2], coef=coef)

    def make(pre: EndRule, post: EndRule, delta: float = 3.0) -> Piecewise:
        return Piecewise.from_poly(base["breaks"], base["coef"], pre=pre, post=post, cycle_delta=delta)

    p = make(EndRule(CONSTANT, value=0.0), EndRule(LINEAR, value=3.0, slope=2.0))
    np.testing.assert_allclose(p(np.array([-5.0, 2.0, 3.0])), [0.0, 3.0, 5.0])
    np.testing.assert_allclose(p(np.array([-5.0, 3.0]), 1), [0.0, 2.0])
    p = make(EndRule(CYCLE), EndRule(CYCLE_OFFSET, value=3.0))
    # period 2: t=-1.5 -> 0.5; post offset 3 per cycle; exact boundary t=4 -> value at t1 of rep 1
    np.testing.assert_allclose(p(np.array([-1.5, 2.5, 4.0, 6.0])), [0.5, 3.5, 6.0, 9.0])
    p = make(EndRule(OSCILLATE), EndRule(OSCILLATE, value=3.0))
    np.testing.assert_allclose(p(np.array([2.5, 3.5, 4.5, -0.5, -2.5])), [2.0, 0.5, 0.5, 0.5, 2.0])
    np.testing.assert_allclose(p(np.array([2.5, 4.5]), 1), [-2.0, 1.0])
    # counts: one repetition, then hold the original end value (the jump Blender makes)
    p = make(EndRule(CYCLE, value=0.0, count=1), EndRule(CYCLE, value=3.0, count=1, beyond=CONSTANT))
    np.testing.assert_allclose(p(np.array([-1.5, -2.5, 2.5, 4.0, 4.5])), [0.5, 0.0, 0.5, 3.0, 3.0])
    p = make(EndRule(EXTEND), EndRule(EXTEND))
    np.testing.assert_allclose(p(np.array([-1.0, 3.0])), [-1.0, 5.0])


def test_huge_times_cycle_stably() -> None:
    p = Piecewise.from_poly([0, 1, 2], [[0.0, 1.0], [1.0, 2.0]], pre=EndRule(CYCLE), post=EndRule(CYCLE, value=3.0))
    t = np.array([1e8 + 0.5, -1e8 + 0.5])
    np.testing.assert_allclose(p(t), [0.5, 0.5], atol=1e-7)


def test_knot_values() -> None:
    p = Piecewise(np.array([0.0, 1.0, 2.0]), np.zeros(2, np.int8), np.array([[5.0], [7.0]]),
                  knot_values=np.array([1.0, np.nan]))
    np.testing.assert_array_equal(p(np.array([0.0, 0.5, 1.0, 1.5])), [1.0, 5.0, 7.0, 7.0])


def test_packed_table_matches_single_channels() -> None:
    rng = np.random.default_rng(7)
    chans = []
    for i in range(25):
        pp = random_ppoly(rng, int(rng.integers(1, 12)), int(rng.integers(1, 5)))
        chans.append(Piecewise.from_poly(pp.x - 10 * i, pp.c[::-1].T, pre=EndRule(CYCLE), post=EndRule(OSCILLATE)))
    bez = np.array([[0.0, 0.3, 0.9, 1.0, 0.0, 1.0, 1.0, 0.5]])
    chans.append(Piecewise(np.array([0.0, 1.0]), np.array([BEZIER]), bez, post=EndRule(LINEAR, 0.5, 1.0)))
    table = SegmentTable.pack(chans)
    t = rng.uniform(-300, 50, 777)
    both = evaluate(table, t, fast=False)
    for c, p in enumerate(chans):
        # packing changes nothing (the same path: bit for bit); p(t) may take the compiled
        # kernels, which agree with the reference to 1e-12 (a weighted Bezier's own solver)
        np.testing.assert_array_equal(both[c], evaluate(p.table, t, fast=False)[0])
        np.testing.assert_allclose(both[c], np.asarray(p(t)), rtol=1e-12, atol=1e-12)
    out = np.empty_like(both)
    evaluate(table, t, out=out, fast=False)
    np.testing.assert_array_equal(out, both)
    assert table.channel(3).n_segments == chans[3].n_segments
    assert int(table.kinds[-1]) == BEZIER and int(table.kinds[0]) == POLY
