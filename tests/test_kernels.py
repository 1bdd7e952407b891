"""The compiled kernels (motioncurves._kernels) against the numpy reference path.

Every fast path must return what ``evaluate(..., fast=False)`` returns, to 1e-12 relative to the
scale of the values: sorted, random, uniform, repeated, out-of-range and NaN times, empty inputs,
every extrapolation mode with counts and beyond rules, knot values, Bezier segments with
near-vertical handles, multi-channel tables with different segment counts, derivatives, the
scalar fast path of ``Piecewise.__call__``, and easing segments of every family and direction.
No timing here: benchmarks/ measures speed.
"""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from curve_builders import MODES, channel, easing_row, rule, times_for
from hypothesis import given, settings
from hypothesis import strategies as st

import motioncurves as mc
from motioncurves import _kernels, museum
from motioncurves.extrapolation import (
    CONSTANT,
    CYCLE,
    CYCLE_OFFSET,
    EXTEND,
    LINEAR,
    OSCILLATE,
    SEAM_FAR,
    SEAM_NEAR,
    SEAM_START,
)
from motioncurves.piecewise import BEZIER, EASING, POLY, EndRule, Piecewise, SegmentTable, evaluate

pytestmark = pytest.mark.skipif(not _kernels.load(),
                                reason=f"compiled kernels unavailable: {_kernels.stats()}")

HYPO = settings(deadline=None, max_examples=60)


#: Tolerance of Bezier derivatives of order d. The reference's Newton iteration stops once
#: |x(u) - s| <= 1e-15, so its u is uncertain by up to 1e-15 / x'(u), and so is the kernels'. Each
#: order of derivative amplifies that by about x'' / x' (the d-th derivative has x'(u)^(2d-1) in its
#: denominator), so where handles are short two correct solvers differ by more than 1e-12 in the
#: second and third derivatives (the conditioning of the problem; see docs/performance.md).
BEZIER_RTOL = {0: 1e-12, 1: 1e-12, 2: 1e-11, 3: 1e-10}


def check(table: SegmentTable, t: np.ndarray, d: int = 0, rtol: float | None = None) -> None:
    if rtol is None:
        # easing: the same formulas, in scalar libm calls instead of numpy's vector ones; elastic's
        # third derivatives reach 1e6 of its value, so they carry the last bits of larger numbers
        rtol = BEZIER_RTOL[d] if ((table.kinds == BEZIER) | (table.kinds == EASING)).any() else 1e-12
    ref = evaluate(table, t, d, fast=False)
    got = evaluate(table, t, d, fast=True)
    assert got.shape == ref.shape
    np.testing.assert_array_equal(np.isnan(got), np.isnan(ref))
    fin = np.isfinite(ref)
    np.testing.assert_array_equal(got[~fin & ~np.isnan(ref)], ref[~fin & ~np.isnan(ref)])
    scale = np.max(np.abs(ref[fin]), initial=1.0)
    np.testing.assert_allclose(got[fin], ref[fin], rtol=rtol, atol=rtol * scale)


# ------------------------------------------------------------------------------------------------
# tests
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("mode_pre", MODES)
@pytest.mark.parametrize("mode_post", MODES)
def test_every_extrapolation_mode(mode_pre: int, mode_post: int) -> None:
    rng = np.random.default_rng(100 * mode_pre + mode_post)
    for count in (0, 1, 2):
        for beyond in (CONSTANT, LINEAR):
            cyc = (CYCLE, CYCLE_OFFSET, OSCILLATE)
            pre = EndRule(mode_pre, 1.5, -0.25, count if mode_pre in cyc else 0, beyond)
            post = EndRule(mode_post, -0.5, 0.75, count if mode_post in cyc else 0, beyond)
            p = channel(rng, 5, "mixed", pre=pre, post=post, knots=True)
            for t in times_for(p.table, rng).values():
                for d in (0, 1, 2, 3):
                    check(p.table, t, d)


@pytest.mark.parametrize("seam", [SEAM_NEAR, SEAM_FAR, SEAM_START])
@pytest.mark.parametrize("mode", [CYCLE, CYCLE_OFFSET, OSCILLATE])
def test_every_seam_rule(mode: int, seam: int) -> None:
    """Exact repetition boundaries (where the seam rule decides) agree with the reference, on jumping
    cycles (unequal ends, dual-valued first knots), counted and forever, for every derivative."""
    rng = np.random.default_rng(10 * mode + seam)
    for count in (0, 1, 3):
        pre = EndRule(mode, 1.5, -0.25, count, LINEAR, seam)
        post = EndRule(mode, -0.5, 0.75, count, CONSTANT, seam)
        for knots in (False, True):
            p = channel(rng, 4, "mixed", pre=pre, post=post, knots=knots, uniform=True)
            tb = p.table
            period = float(tb.t_last[0] - tb.t_first[0])
            seams = tb.t_first[0] + period * np.arange(-5, 7)
            for t in (seams, seams[::-1].copy(), np.sort(np.concatenate([seams, seams + 1e-9, seams - 1e-9]))):
                for d in (0, 1, 2, 3):
                    check(tb, t, d)


@pytest.mark.parametrize("kinds", ["poly", "bezier", "mixed", "easing"])
@pytest.mark.parametrize("uniform", [False, True])
def test_time_patterns(kinds: str, uniform: bool) -> None:
    rng = np.random.default_rng(7)
    for n in (1, 2, 3, 17, 200):
        p = channel(rng, n, kinds, uniform=uniform, knots=True)
        for t in times_for(p.table, rng, 3000).values():
            for d in (0, 1, 2):
                check(p.table, t, d)


def test_long_sorted_runs_use_every_node_table_size() -> None:
    # runs of < 8, 8..47, 48..255 and >= 256 samples per Bezier segment
    rng = np.random.default_rng(3)
    p = channel(rng, 6, "bezier", pre=EndRule(EXTEND), post=EndRule(EXTEND))
    lo, hi = p.domain
    for m in (30, 200, 1000, 5000, 100_000):
        t = np.linspace(lo, hi, m)
        for d in (0, 1, 2, 3):
            check(p.table, t, d)


def test_near_vertical_bezier_handles() -> None:
    rng = np.random.default_rng(11)
    for _ in range(20):
        p = channel(rng, 8, "bezier", steep=True, pre=EndRule(EXTEND), post=EndRule(CYCLE))
        lo, hi = p.domain
        t = np.concatenate([np.linspace(lo - 1, hi + 5, 20_000), p.breaks, np.nextafter(p.breaks, np.inf)])
        check(p.table, np.sort(t), 0)
        check(p.table, rng.permutation(t), 0)
        check(p.table, np.sort(t), 1)


_XP = np.longdouble  # (x86-64: a 64-bit significand, 2^-64 = 5e-20)


def _bern(p: np.ndarray, u: np.ndarray, k: int = 0) -> np.ndarray:
    """Rows of 4 Bernstein control values, or their k-th u-derivative (k = 1, 2), at u (de Casteljau's
    differences: no power-basis cancellation)."""
    if k == 1:
        d = 3 * (p[:, 1:] - p[:, :-1])
        return d[:, 0] * (1 - u) ** 2 + 2 * d[:, 1] * (1 - u) * u + d[:, 2] * u * u
    if k == 2:
        d2 = 6 * (p[:, 2:] - 2 * p[:, 1:-1] + p[:, :-2])
        return d2[:, 0] * (1 - u) + d2[:, 1] * u
    a, b, c = (p[:, i] + (p[:, i + 1] - p[:, i]) * u for i in range(3))
    ab, bc = a + (b - a) * u, b + (c - b) * u
    return ab + (bc - ab) * u


def _bezier_truth(table: SegmentTable, t: np.ndarray, d: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A one-channel table at times t in extended precision: (the samples in BEZIER segments inside
    the keys, their values or d-th time derivatives (d <= 2), the least x'(u) / (x3 - x0) of each
    sample's segment). u by bisection of the Bernstein x(u) = t to 2^-72."""
    b = table.breaks
    n = len(table.kinds)
    seg = np.clip(np.searchsorted(b, t, side="right") - 1, 0, n - 1)
    coef = np.zeros((len(t), 8))
    full = np.asarray(table.coef)[seg]
    coef[:, :min(8, full.shape[1])] = full[:, :8]
    x, y = coef[:, 0:4].astype(_XP), coef[:, 4:8].astype(_XP)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = np.zeros((n, 4))
        xs[:, :min(4, table.coef.shape[1])] = np.asarray(table.coef)[:, :4]
        grid = np.linspace(0, 1, 257)
        q = (np.min([_bern(xs, np.full(n, g), 1) for g in grid], axis=0) / (xs[:, 3] - xs[:, 0]))[seg]
        inside = (t >= b[0]) & (t < b[-1]) & (table.kinds[seg] == BEZIER) & (q >= 0)  # (x monotone)
        tt, lo, hi = t.astype(_XP), np.zeros(len(t), _XP), np.ones(len(t), _XP)
        for _ in range(72):
            mid = (lo + hi) / 2
            below = _bern(x, mid) <= tt
            lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
        u = (lo + hi) / 2
        if d == 0:
            val = _bern(y, u)
        else:
            x1, y1 = _bern(x, u, 1), _bern(y, u, 1)
            val = y1 / x1 if d == 1 else (_bern(y, u, 2) * x1 - y1 * _bern(x, u, 2)) / x1**3
    return inside, val, q


def _weighted_curve(rng: np.random.Generator, n: int, shape: str, regression: str) -> mc.Curve:
    """n + 1 keys with free weighted handles of one shape: extents uniform in [0, 1] of the interval
    ('uniform'), 0 or the whole interval (handles at the interval's ends, 'ends'), zero-length handles
    ('zero'), 1-3 intervals long (overshooting: the anti-regression rule shortens them, 'over'),
    1e-9 of the interval (near-vertical, 'tiny'), or each handle any of these ('mixed')."""
    t = rng.uniform(-50, 50) + np.concatenate([[0.0], np.cumsum(rng.uniform(0.1, 3.0, n))])
    v = rng.normal(size=n + 1) * float(rng.choice([1.0, 100.0]))
    shapes = ("uniform", "ends", "zero", "over", "tiny")
    keys = []
    for i in range(n + 1):
        ext = []
        for h in (t[i] - t[i - 1] if i > 0 else 1.0, t[i + 1] - t[i] if i < n else 1.0):
            sh = shapes[int(rng.integers(0, len(shapes)))] if shape == "mixed" else shape
            f = {"uniform": rng.uniform(0, 1), "ends": float(rng.choice([0.0, 1.0])), "zero": 0.0,
                 "over": rng.uniform(1, 3), "tiny": 1e-9}[sh]
            ext.append((f * h, 0.0 if sh == "zero" else float(rng.normal()) * 2))
        (a, sa), (b, sb) = ext
        keys.append(mc.Key(float(t[i]), float(v[i]), "bezier", "free", (-a, -a * sa), (b, b * sb)))
    return mc.Curve(keys, anti_regression=regression)


def test_bezier_solvers_against_extended_precision() -> None:
    # the kernels' Bezier solvers (sorted runs: the direct solvers of every class and the node table;
    # random times: the node rows; the reference's iteration where x'(u) comes near 0) against u
    # solved by bisection and y evaluated in extended precision: the museum's weighted curves and
    # seeded random curves of every handle shape under every anti-regression rule, on 16 points per
    # interval plus every key and its neighbouring floats, sorted and shuffled, values and the first
    # two derivatives. Where x'(u) / (x3 - x0) >= _WELL_CONDITIONED everywhere on the segment (the
    # segments the vectorised solvers take) within BEZIER_RTOL of the channel's largest |value|;
    # elsewhere (ill-conditioned: any float64 solver is off by the conditioning, here up to 2e-5)
    # values no further from the truth than the numpy reference's plus that tolerance
    rng = np.random.default_rng(2026)
    cases = [(c, 16) for c in (f() for f in museum.exhibits().values()) if isinstance(c, mc.Curve)]
    for shape in ("uniform", "ends", "zero", "over", "tiny", "mixed"):
        for regression in ("contain", "keep_ratio", "keep_start"):
            k = 6 if shape in ("uniform", "mixed") else 2
            cases += [(_weighted_curve(rng, int(rng.integers(2, 25)), shape, regression), 600 if i == 0 else 16)
                      for i in range(k)]
    consts, guess, trial = (getattr(f, "py_func", f) for f in (_kernels._bez_consts, _kernels._direct_guess,
                                                               _kernels._direct_steps))
    checked = {0: 0, 1: 0, 2: 0}
    paths: set[int] = set()
    for cv, per in cases:
        table = cv.piecewise.table
        if not (table.kinds == BEZIER).any():
            continue
        b = table.breaks
        t = np.unique(np.concatenate([(b[:-1, None] + np.diff(b)[:, None] * (np.arange(per) / per)).ravel(), b,
                                      np.nextafter(b, -np.inf), np.nextafter(b, np.inf)]))
        perm = rng.permutation(len(t))
        for d in (0, 1, 2):
            inside, want, q = _bezier_truth(table, t, d)
            good = inside & (q >= _kernels._WELL_CONDITIONED)
            sel = good if d else inside
            if not sel.any():
                continue
            scale = max(float(np.max(np.abs(want[sel]))), 1e-300)
            tol = BEZIER_RTOL[d] * scale
            ref = evaluate(table, t, d, fast=False)[0]
            shuffled = np.empty(len(t))
            shuffled[perm] = evaluate(table, t[perm], d, fast=True)[0]
            for got in (evaluate(table, t, d, fast=True)[0], shuffled):
                err = np.abs(got.astype(_XP) - want).astype(float)
                assert np.all(err[good] <= tol), (d, float(np.max(err[good]) / scale))
                if d == 0:
                    ref_err = np.abs(ref.astype(_XP) - want).astype(float)
                    assert np.all(err[inside] <= ref_err[inside] + tol)
            checked[d] += int(good.sum())
        for s in np.flatnonzero((table.kinds == BEZIER) & (np.diff(b) > 0)):
            h, c1, c2, c3 = consts(*table.coef[s, :4])
            qs = min(c1, c1 + 2 * c2 + 3 * c3)
            if c3 > 0 and 0 < -c2 / (3 * c3) < 1:
                qs = min(qs, c1 - c2 * c2 / (3 * c3))
            if qs >= _kernels._WELL_CONDITIONED:
                paths.add(min(trial(c1, c2, c3) if guess(c1, c2, c3) <= _kernels._DIRECT_GUESS * qs else 99,
                              _kernels._DIRECT_MAX + 1))
    # direct solvers of 3 to _DIRECT_MAX steps and the node table (_DIRECT_MAX + 1) among the segments
    assert set(range(3, _kernels._DIRECT_MAX + 2)) <= paths, paths
    assert min(checked.values()) > 20_000, checked


def test_polynomial_degrees_and_high_derivatives() -> None:
    rng = np.random.default_rng(5)
    for degree in (0, 1, 2, 3, 4, 5, 7, 11):
        p = channel(rng, 30, "poly", degree=degree, knots=True)
        for t in times_for(p.table, rng).values():
            for d in range(0, degree + 3):
                check(p.table, t, d)


def test_multi_channel_tables() -> None:
    rng = np.random.default_rng(9)
    chans = [channel(rng, int(n), str(rng.choice(["poly", "bezier", "mixed"])),
                     knots=bool(rng.random() < 0.5), uniform=bool(rng.random() < 0.3),
                     start=float(rng.uniform(-20, 20)))
             for n in rng.integers(1, 40, 64)]
    table = SegmentTable.pack(chans)
    for t in times_for(table, rng, 2000).values():
        for d in (0, 1, 2):
            check(table, t, d)
    # many channels and few times, many times and few channels: the parallel split both ways
    check(table, np.linspace(-30, 80, 24), 0)
    small = SegmentTable.pack(chans[:2])
    check(small, np.linspace(-30, 80, 200_000), 0)
    check(small, rng.uniform(-30, 80, 200_000), 1)


def test_knot_values_at_exact_breakpoints() -> None:
    b = np.array([0.0, 1.0, 2.0, 3.0])
    coef = np.array([[5.0, 0, 0, 0], [7.0, 0, 0, 0], [9.0, 0, 0, 0]])
    p = Piecewise(b, np.zeros(3, np.int8), coef, EndRule(CONSTANT, 1.0), EndRule(CYCLE, 2.0), 0.5,
                  np.array([1.0, np.nan, 8.0]))
    t = np.array([0.0, 0.5, 1.0, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 9.0])
    check(p.table, t)
    check(p.table, t[::-1].copy())
    got = evaluate(p.table, t, fast=True)[0]
    assert got[0] == 1.0 and got[2] == 7.0 and got[3] == 8.0 and got[5] == 2.0


def test_empty_and_nan_inputs() -> None:
    rng = np.random.default_rng(1)
    p = channel(rng, 4, "mixed")
    assert evaluate(p.table, np.zeros(0), fast=True).shape == (1, 0)
    got = evaluate(p.table, np.full(10, np.nan), fast=True)
    assert np.isnan(got).all()
    table = SegmentTable.pack([p, channel(rng, 3)])
    assert evaluate(table, np.zeros(0), fast=True).shape == (2, 0)


def test_infinite_times_match_the_reference() -> None:
    rng = np.random.default_rng(4)
    for mode in MODES:
        p = channel(rng, 4, "poly", degree=0, pre=rule(rng, mode), post=rule(rng, mode))
        check(p.table, np.array([-np.inf, 0.5, np.inf]))


def test_out_buffer_and_non_contiguous_out() -> None:
    rng = np.random.default_rng(2)
    table = SegmentTable.pack([channel(rng, 5, "mixed") for _ in range(3)])
    t = np.linspace(-5, 15, 1000)
    ref = evaluate(table, t, fast=False)
    out = np.empty((3, 1000))
    assert evaluate(table, t, out=out, fast=True) is out
    np.testing.assert_allclose(out, ref, rtol=1e-12, atol=1e-12)
    big = np.zeros((3, 2000))
    view = big[:, ::2]
    evaluate(table, t, out=view, fast=True)
    np.testing.assert_allclose(view, ref, rtol=1e-12, atol=1e-12)


def test_easing_channels_run_in_the_kernels() -> None:
    rng = np.random.default_rng(6)
    b = np.array([0.0, 1.0, 3.0])
    coef = np.zeros((2, 8))
    coef[0, :7] = (0, 0, 0.0, 1.0, 1.70158, 0.8, 0.3)
    coef[1, :4] = (1.0, 0.5, 0, 0)
    eas = Piecewise(b, np.array([EASING, POLY], np.int8), coef, EndRule(CONSTANT, 0.0), EndRule(CYCLE, 2.0),
                    1.0)
    table = SegmentTable.pack([channel(rng, 5, "mixed"), eas, channel(rng, 3, "bezier")])
    for t in times_for(table, rng).values():
        check(table, t)
    assert _kernels.scalar_evaluator(eas.table) not in (None, False)
    for x in (0.0, 0.5, 1.0, 2.0, 7.3, -0.5):
        for d in (0, 1, 2, 3):
            assert eas(x, d) == pytest.approx(float(evaluate(eas.table, np.array([x]), d, fast=False)[0, 0]),
                                              rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("d", [0, 1, 2, 3])
def test_every_easing_family_and_direction(d: int) -> None:
    rng = np.random.default_rng(40 + d)
    chans = []
    for fam in range(10):
        for direction in range(3):
            b = np.array([0.0, 1.5, 2.0, 4.0])
            coef = np.zeros((3, 8))
            for s in range(3):
                row = easing_row(rng)
                row[0], row[1] = fam, direction
                coef[s, :7] = row
            chans.append(Piecewise(b, np.full(3, EASING, np.int8), coef, rule(rng), rule(rng), 1.0))
    table = SegmentTable.pack(chans)
    for t in times_for(table, rng, 600).values():
        check(table, t, d)


def test_scalar_fast_path() -> None:
    rng = np.random.default_rng(8)
    for kinds in ("poly", "bezier", "mixed", "easing"):
        for _ in range(10):
            p = channel(rng, int(rng.integers(1, 12)), kinds, knots=True)
            lo, hi = p.domain
            ts = np.concatenate([rng.uniform(lo - 3 * (hi - lo), hi + 3 * (hi - lo), 50), p.breaks, [np.nan]])
            for d in (0, 1, 2, 3):
                ref = evaluate(p.table, ts, d, fast=False)[0]
                got = np.array([p(float(x), d) for x in ts])
                assert all(isinstance(p(float(x), d), float) for x in ts[:3])
                scale = max(1.0, np.nanmax(np.abs(ref)))
                np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12 * scale)
    assert _kernels.scalar_evaluator(p.table) not in (None, False)
    # numpy scalars and ints take the same path; derivatives > 3 of polynomials the general one
    poly = channel(rng, 5, "poly", degree=5)
    assert poly(np.float64(1.25)) == pytest.approx(float(poly(np.array([1.25]))[0]), rel=1e-12)
    assert poly(2) == pytest.approx(float(poly(np.array([2.0]))[0]), rel=1e-12)
    assert poly(1.25, 4) == pytest.approx(float(evaluate(poly.table, np.array([1.25]), 4, fast=False)[0, 0]))
    with pytest.raises(ValueError):
        poly(1.0, -1)


def test_scalar_evaluator_survives_pickling() -> None:
    rng = np.random.default_rng(12)
    p = channel(rng, 6, "mixed")
    v = p(1.5)
    q = pickle.loads(pickle.dumps(p))
    assert q(1.5) == v


@HYPO
@given(st.integers(0, 2**32 - 1), st.integers(1, 30), st.sampled_from(["poly", "bezier", "mixed", "easing"]),
       st.integers(0, 3), st.booleans())
def test_random_tables(seed: int, n: int, kinds: str, d: int, knots: bool) -> None:
    rng = np.random.default_rng(seed)
    p = channel(rng, n, kinds, knots=knots, uniform=bool(seed % 3 == 0))
    for t in times_for(p.table, rng, 300).values():
        check(p.table, t, d)


def test_size_threshold_and_disabled(monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(13)
    p = channel(rng, 5)
    t = np.linspace(-1, 10, 50)
    ref = evaluate(p.table, t, fast=False)
    np.testing.assert_allclose(evaluate(p.table, t), ref, rtol=1e-12, atol=1e-12)
    monkeypatch.setenv("MOTIONCURVES_KERNELS", "0")
    assert not _kernels.enabled()
    assert _kernels.evaluate_into(p.table, t, 0, np.empty((1, 50))) is False
    np.testing.assert_array_equal(evaluate(p.table, t), ref)
    with pytest.raises(RuntimeError):
        evaluate(p.table, t, fast=True)


@pytest.mark.parametrize("kinds", ["poly", "mixed"])
def test_random_times_inside_the_keys_at_breakpoints_and_bucket_edges(kinds: str) -> None:
    # unsorted times mostly inside the keys take the bucket table's one-comparison path: exact
    # breakpoints (knot values), their neighbouring floats, and the buckets' own edges, shuffled
    rng = np.random.default_rng(77)
    chans = [channel(rng, int(rng.integers(1, 40)), kinds, knots=bool(i % 2), uniform=i % 3 == 0,
                     degree=int(rng.integers(0, 6))) for i in range(12)]
    table = SegmentTable.pack(chans)
    b = table.breaks
    n = np.diff(table.seg_offsets)
    t0, t1 = table.t_first, table.t_last
    bucket_edges = np.concatenate([t0[c] + np.arange(2 * n[c] + 1) * (t1[c] - t0[c]) / (2 * n[c])
                                   for c in range(len(n))])
    pts = np.concatenate([b, bucket_edges])
    t = rng.permutation(np.concatenate([rng.uniform(float(t0.min()), float(t1.max()), 6000), pts,
                                        np.nextafter(pts, -np.inf), np.nextafter(pts, np.inf)]))
    for d in (0, 1, 2):
        check(table, t, d)


def test_random_times_in_weighted_bezier_segments_use_the_node_rows() -> None:
    # unsorted times in channels of (mostly well-conditioned) Bezier segments take _bez_random:
    # exact breakpoints, their neighbouring floats, bucket edges and out-of-range times, shuffled;
    # near-vertical segments among them go to the reference's solver
    rng = np.random.default_rng(31)
    chans = [channel(rng, int(rng.integers(2, 60)), "bezier", uniform=i % 3 == 0, steep=i % 4 == 1,
                     start=float(rng.uniform(-5, 5))) for i in range(10)]
    table = SegmentTable.pack(chans)
    b = table.breaks
    n = np.diff(table.seg_offsets)
    t0, t1 = table.t_first, table.t_last
    edges = np.concatenate([t0[c] + np.arange(2 * n[c] + 1) * (t1[c] - t0[c]) / (2 * n[c]) for c in range(len(n))])
    pts = np.concatenate([b, edges])
    t = rng.permutation(np.concatenate([rng.uniform(float(t0.min()) - 5, float(t1.max()) + 5, 20_000), pts,
                                        np.nextafter(pts, -np.inf), np.nextafter(pts, np.inf)]))
    for d in (0, 1, 2):
        check(table, t, d)
    ext, bnodes, brow = _kernels._prep(table).tb[0], _kernels._prep(table).tb[9], _kernels._prep(table).tb[10]
    assert bnodes.shape[0] == int((brow >= 0).sum()) > 0
    assert (ext[:, _kernels._BFLAGS] >= 0.5).any()
    assert (brow < 0).any() and np.isfinite(bnodes[:, 1]).all()  # (the near-vertical ones: no node row)


def test_one_compiled_signature_per_entry_point() -> None:
    # whatever the caller passes (writeable or read-only times, every segment kind, sorted or not,
    # any derivative, a strided out=, a scalar of another type), nothing is compiled after load()
    rng = np.random.default_rng(12)
    tables = [SegmentTable.pack([channel(rng, 30, kinds) for _ in range(3)])
              for kinds in ("poly", "bezier", "mixed", "easing")]
    for table in tables:
        for t in (np.linspace(-5, 40, 5000), rng.uniform(-5, 40, 5000)):
            ro = t.copy()
            ro.flags.writeable = False
            for d in (0, 1, 3):
                evaluate(table, t, d, fast=True)
                evaluate(table, ro, d, fast=True)
            view = np.zeros((3, 2 * len(t)))[:, ::2]
            evaluate(table, t, 0, out=view, fast=True)
    p = channel(rng, 5, "mixed")
    for x in (1.5, np.float64(2.5), 3, np.int64(2)):
        p(x)  # type: ignore[arg-type]
    # the tridiagonal solves (large enough for the compiled loop): one and two right-hand sides
    from motioncurves import tridiagonal

    N, m = 16 * 400, 400
    off = np.arange(17) * m
    a, b, c = rng.uniform(-1, 1, N), rng.uniform(2.1, 4, N), rng.uniform(-1, 1, N)
    assert tridiagonal._use_numba(tridiagonal.NUMBA_WHEN) is _kernels._State.tridiagonal
    tridiagonal.solve(a, b, c, rng.normal(size=N), off)
    tridiagonal.solve(a[::1], b, c, rng.normal(size=(N, 2)), off)
    for name in _kernels._ENTRIES:
        disp = {"_drive": _kernels._State.drive, "_scalar": _kernels._State.scalar,
                "_build_buckets": _kernels._State.buckets, "_build_nodes": _kernels._State.nodes,
                "_tridiagonal": _kernels._State.tridiagonal}[name]
        assert len(disp.signatures) == 1, (name, disp.signatures)


@pytest.mark.parametrize("kinds", ["poly", "bezier", "mixed", "easing"])
def test_grouped_random_times_against_the_sorted_path_and_the_reference(kinds: str) -> None:
    # large unsorted blocks are grouped by segment (_grouped: a counting sort, a loop per
    # segment, a scatter back) unless the channel is mostly plain polynomial buckets (then sample
    # by sample, as smaller blocks); every extrapolation mode on each side, knot values, near-vertical
    # handles, degrees 0..5, a channel too long for grouping at this size (m < 2 n), times exactly
    # on every breakpoint and every repetition boundary, their neighbouring floats, two periods
    # beyond each end, +-inf and NaN; block sizes on both sides of the crossover
    rng = np.random.default_rng({"poly": 171, "bezier": 172, "mixed": 173, "easing": 174}[kinds])
    chans = [channel(rng, int(rng.integers(1, 50)), kinds, knots=i % 3 == 1, steep=i % 5 == 2,
                     degree=int(rng.integers(0, 6)) if kinds == "poly" else 3, uniform=i % 4 == 0,
                     pre=rule(rng, MODES[i % 6]), post=rule(rng, MODES[(i + 3) % 6]),
                     start=float(rng.uniform(-3, 3))) for i in range(12)]
    chans.append(channel(rng, 40_000, kinds))
    table = SegmentTable.pack(chans)
    lo, hi = float(table.t_first.min()), float(table.t_last[:-1].max())
    span = hi - lo
    period = (table.t_last - table.t_first)[:, None]
    exact = np.concatenate([table.breaks[table.breaks <= hi],
                            (table.t_first[:, None] + period * np.arange(-2, 4)).ravel()])
    exact = exact[(exact >= lo - 2.5 * span) & (exact <= hi + 2.5 * span)]
    pts = np.concatenate([exact, np.nextafter(exact, -np.inf), np.nextafter(exact, np.inf)])
    for m in (_kernels._GROUP_MIN - 1, _kernels._GROUP_MIN, _kernels._GROUP_BLOCK + 3000):
        t = rng.uniform(lo - 2.5 * span, hi + 2.5 * span, m)
        k = min(len(pts), m // 3)
        t[rng.choice(m, k, replace=False)] = rng.choice(pts, k, replace=False)
        t[rng.choice(m, 40, replace=False)] = np.nan
        t[rng.choice(m, 4, replace=False)] = [np.inf, -np.inf, np.inf, -np.inf]
        order = np.argsort(t, kind="stable")
        fin = np.isfinite(t[order])
        for d in range(4):
            check(table, t, d)
            got = evaluate(table, t, d, fast=True)
            srt = evaluate(table, np.ascontiguousarray(t[order][fin]), d, fast=True)  # (sorted: no NaN)
            want = got[:, order][:, fin]
            np.testing.assert_array_equal(np.isnan(want), np.isnan(srt))
            ok = np.isfinite(srt)
            np.testing.assert_array_equal(want[~ok & ~np.isnan(srt)], srt[~ok & ~np.isnan(srt)])
            rtol = BEZIER_RTOL[d] if kinds != "poly" else 1e-12
            scale = np.max(np.abs(srt[ok]), initial=1.0)
            np.testing.assert_allclose(want[ok], srt[ok], rtol=rtol, atol=rtol * scale)
            if kinds == "poly":  # the same arithmetic as the sorted path, except the sign of zero
                np.testing.assert_array_equal(want[ok], srt[ok])


def test_node_rows_come_from_the_one_node_solver() -> None:
    # _build_nodes (random times) and _bez_run (sorted times) take their nodes of u(s) from one
    # helper, _node_u: the rows hold exactly its values (its Python source, run uncompiled)
    rng = np.random.default_rng(17)
    p = channel(rng, 40, "bezier", steep=True)
    evaluate(p.table, rng.uniform(-1, 60, 5000), fast=True)  # (unsorted times: the node rows are made)
    tb = _kernels._prep(p.table).tb
    coef, bnodes, brow = tb[3], tb[9], tb[10]
    node_u = getattr(_kernels._node_u, "py_func", _kernels._node_u)
    consts = getattr(_kernels._bez_consts, "py_func", _kernels._bez_consts)
    for s in np.flatnonzero(brow >= 0):
        _, c1, c2, c3 = consts(coef[s, 0], coef[s, 1], coef[s, 2], coef[s, 3])
        want = [node_u(q / _kernels._KB, c1, c2, c3) for q in range(_kernels._KB + 1)]
        np.testing.assert_array_equal(bnodes[brow[s], _kernels._BU:_kernels._BM], want)


@pytest.mark.parametrize("knots", [False, True])
def test_random_times_through_the_row_lookup(knots: bool) -> None:
    # large unsorted blocks of channels of polynomial segments (at most 4 coefficients) go through
    # _rows_lookup: per call rows of breakpoints and coefficients and a table of a power of two >=
    # 4 n buckets. Every extrapolation mode, degrees 0..3, knot values, uniform and clustered keys
    # (buckets holding several breakpoints), exact breakpoints, the table's own bucket edges, their
    # neighbouring floats, times far outside, +-inf and NaN: the reference to 1e-12, and the sorted
    # path bit for bit (the same arithmetic)
    rng = np.random.default_rng(1717 + knots)
    chans = []
    for i in range(12):
        n_c = int(rng.integers(1, 60))
        b = float(rng.uniform(-3, 3)) + np.concatenate([[0.0], np.cumsum(np.full(n_c, 0.75) if i % 3 == 0
                                                                         else rng.uniform(0.05, 2.0, n_c))])
        coef = np.zeros((n_c, 8))
        coef[:, :int(rng.integers(1, 5))] = rng.normal(size=(n_c, 1))
        kv = np.where(rng.random(n_c) < 0.15, rng.normal(size=n_c), np.nan) if knots else None
        chans.append(Piecewise(b, np.zeros(n_c, np.int8), coef, rule(rng, MODES[i % 6]), rule(rng, MODES[(i + 2) % 6]),
                               float(rng.normal()), kv))
    b = np.concatenate([[0.0], np.cumsum(np.where(rng.random(80) < 0.2, 1e-3, 1.0))])  # clustered keys
    chans.append(Piecewise(b, np.zeros(80, np.int8), rng.normal(size=(80, 4))))
    table = SegmentTable.pack(chans)
    tb = _kernels._prep(table).tb
    assert tb[8] <= 4 and (tb[0][:, _kernels._FLAGS] >= 0.5).all()  # (the channels this path serves)
    n = np.diff(table.seg_offsets)
    t0, t1 = table.t_first, table.t_last
    edges = np.concatenate([t0[c] + np.arange(nb + 1) * ((t1[c] - t0[c]) / nb)
                            for c in range(len(n)) for nb in [_kernels._rows_buckets.py_func(int(n[c]))]])
    pts = np.concatenate([table.breaks, edges])
    lo, hi = float(t0.min()), float(t1.max())
    span = hi - lo
    t = rng.permutation(np.concatenate([rng.uniform(lo - 0.5 * span, hi + 0.5 * span, 8000), pts,
                                        np.nextafter(pts, -np.inf), np.nextafter(pts, np.inf),
                                        [np.inf, -np.inf, np.nan, np.nan]]))
    assert len(t) >= _kernels._ROWS_MIN and len(t) >= _kernels._ROWS_PER_SEGMENT * n.max()
    order = np.argsort(t, kind="stable")
    fin = np.isfinite(t[order])
    for d in range(4):
        check(table, t, d)
        got = evaluate(table, t, d, fast=True)
        srt = evaluate(table, np.ascontiguousarray(t[order][fin]), d, fast=True)
        want = got[:, order][:, fin]
        np.testing.assert_array_equal(np.isnan(want), np.isnan(srt))
        np.testing.assert_array_equal(want, srt)


def test_row_lookup_finds_every_segment_and_rejects_what_it_did_not_find() -> None:
    # the lookup itself (its Python source, run uncompiled): with gaps of at least a bucket every
    # time inside the keys is found without leaving the loop, bit for bit the reference's value;
    # a table one segment ahead (an off-by-one) or two behind (the walk takes one step) returns
    # NaN for the samples it misses (the caller's sample-by-sample path), never another segment's
    # value
    rng = np.random.default_rng(99)
    n = 37
    p = Piecewise(np.concatenate([[2.0], 2.0 + np.cumsum(rng.uniform(0.5, 1.5, n))]), np.zeros(n, np.int8),
                  rng.normal(size=(n, 4)))
    table = p.table
    breaks, kinds, coef, kv = table.breaks, table.kinds, np.ascontiguousarray(table.coef), table.knot_values
    kv = np.full(n, np.nan) if kv is None or len(kv) != n else np.asarray(kv, dtype=np.float64)
    build = _kernels._rows_build.py_func
    lookup = _kernels._rows_lookup.py_func
    nb = _kernels._rows_buckets.py_func(n)
    assert nb >= 4 * n and nb & (nb - 1) == 0
    rows = np.empty((n, 8))
    tab = np.empty(nb, np.int64)
    build(rows, tab, 0, breaks, kinds, coef, kv, 0, n, 0, 0, 1, 2, 3, 1.0, 1.0, 1.0, 1.0)
    t0, t1 = float(breaks[0]), float(breaks[-1])
    edges = t0 + np.arange(nb) * ((t1 - t0) / nb)
    np.testing.assert_array_equal(tab, np.clip(np.searchsorted(breaks, edges, side="right") - 1, 0, n - 1))
    x = np.concatenate([rng.uniform(t0, t1, 3000), breaks[:-1], np.nextafter(breaks[1:], -np.inf)])
    ref = evaluate(table, x, fast=False)[0]
    out = np.empty(len(x))
    args = (t0, nb / (t1 - t0), float(nb - 1), n - 1)
    assert lookup(x, 0, len(x), out, rows, tab, *args) == 0
    np.testing.assert_array_equal(out, ref)
    for bad_tab in (np.maximum(tab - 2, 0), np.minimum(tab + 1, n - 1)):
        out[:] = 0.0
        todo = lookup(x, 0, len(x), out, rows, bad_tab, *args)
        assert todo > 0 and np.isnan(out).sum() == todo
        ok = ~np.isnan(out)
        np.testing.assert_array_equal(out[ok], ref[ok])
    # (the rows themselves are what the comparison with the reference checks: a wrong right end
    # sends samples to the wrong segment, and the values show it)
    bad_rows = rows.copy()
    bad_rows[:, 1] += 0.25
    lookup(x, 0, len(x), out, bad_rows, tab, *args)
    assert not np.array_equal(out, ref)
    # outside the keys, NaN and +-inf: never accepted
    far = np.array([t0 - 1.0, np.nextafter(t0, -np.inf), t1, t1 + 5.0, np.inf, -np.inf, np.nan])
    out = np.zeros(len(far))
    assert lookup(far, 0, len(far), out, rows, tab, *args) == len(far) and np.isnan(out).all()


def test_sorted_bezier_runs_solve_without_nodes() -> None:
    # sorted runs of 8 or more samples in a Bezier segment whose whole-segment guess is good
    # (_direct_guess <= _DIRECT_GUESS x the least normalised x'(u)) take the direct solver with the
    # number of Newton steps its trial finds (_direct_steps, 2 to _DIRECT_MAX): every sample of such a
    # segment is accepted there (none needs the reference's solver), its values and derivatives are
    # the reference's to BEZIER_RTOL; the others (steep, uneven handles) keep the node table; every
    # derivative, exact breakpoints and their neighbours
    rng = np.random.default_rng(2024)
    chans = [channel(rng, int(rng.integers(2, 30)), "bezier", steep=i % 4 == 3, uniform=i % 2 == 0,
                     start=float(rng.uniform(-2, 2))) for i in range(8)]
    table = SegmentTable.pack(chans)
    coef = _kernels._prep(table).tb[3]
    consts, guess, trial = (getattr(f, "py_func", f) for f in (_kernels._bez_consts, _kernels._direct_guess,
                                                               _kernels._direct_steps))
    solvers = {k: getattr(_kernels, f"_bez_direct{k}") for k in range(2, _kernels._DIRECT_MAX + 1)}
    assert tuple(f.__name__ for f in solvers.values()) == _kernels._DIRECT
    good, other = [], 0
    for s in np.flatnonzero(table.kinds == BEZIER):
        h, c1, c2, c3 = consts(coef[s, 0], coef[s, 1], coef[s, 2], coef[s, 3])
        qmin = min(c1, c1 + 2 * c2 + 3 * c3)
        if c3 > 0 and 0 < -c2 / (3 * c3) < 1:
            qmin = min(qmin, c1 - c2 * c2 / (3 * c3))
        steps = (trial(c1, c2, c3) if qmin >= _kernels._WELL_CONDITIONED
                 and guess(c1, c2, c3) <= _kernels._DIRECT_GUESS * qmin else 99)
        if steps <= _kernels._DIRECT_MAX:
            good.append((int(s), h, c1, c2, c3, steps))
        else:
            other += 1
    assert len(good) > 20 and other > 5
    assert len({g[5] for g in good}) >= 4  # (solvers of several step counts)
    lo, hi = float(table.t_first.min()), float(table.t_last.max())
    b = table.breaks
    t = np.unique(np.concatenate([np.linspace(lo - 1, hi + 1, 40_000), b, np.nextafter(b, -np.inf),
                                  np.nextafter(b, np.inf)]))
    for d in range(4):
        check(table, t, d)
    chan = np.searchsorted(table.seg_offsets, [g[0] for g in good], side="right") - 1
    seen: set[int] = set()
    for (s, h, c1, c2, c3, steps), c in zip(good, chan, strict=True):
        if steps in seen and s % 3:
            continue
        seen.add(steps)
        solve = getattr(solvers[steps], "py_func", solvers[steps])
        ts = np.linspace(coef[s, 0], coef[s, 3], 301)[:-1]
        for d in (0, 1, 2):
            ref = evaluate(table, ts, d, fast=False)[c]
            out = np.empty(len(ts))
            assert solve(ts, out, 0, len(ts), coef, s, d, h, c1, c2, c3, 0) == (0, 0)
            np.testing.assert_allclose(out, ref, rtol=BEZIER_RTOL[d], atol=BEZIER_RTOL[d] * np.abs(ref).max())
        # the order violations it counts in the same loop: those of _order_bad, for a run at the
        # block's start (at 0 or later) or inside it, times in order or not, NaN first
        order_bad = getattr(_kernels._order_bad, "py_func", _kernels._order_bad)
        bad = ts.copy()
        bad[[7, 150]], bad[[151, 299]] = bad[[151, 299]], bad[[7, 150]]
        nan0 = ts.copy()
        nan0[[0, 3, 4]] = np.nan
        for tt in (ts, bad, nan0, nan0[::-1].copy()):
            for i, i0 in ((0, 0), (3, 0), (3, 3), (40, 12)):
                got = solve(tt, np.empty(len(tt)), i, len(tt), coef, s, 0, h, c1, c2, c3, i0)[1]
                assert got == order_bad(tt, i, len(tt), i0)


def _unprobed(m: int, lo: int) -> int:
    """An index k >= lo of a block of m times such that neither of the pairs (k - 1, k) and
    (k, k + 1) is one of _probe_unsorted's spread checks: a disorder there is found only by the
    sorted path's own checks."""
    probed = {1 + (q * (m - 2)) // 32 for q in range(33)}
    k = lo
    while k in probed or k + 1 in probed:
        k += 1
    return k


@pytest.mark.parametrize("kinds", ["poly", "bezier", "mixed", "easing"])
def test_sorted_blocks_found_unsorted_late_are_evaluated_again(kinds: str, monkeypatch: pytest.MonkeyPatch) -> None:
    # a block that the spread checks take for sorted is evaluated by the sorted path, which checks
    # every pair as it reads the times (the polynomial runs in their own loop) and, on a pair out
    # of order or a NaN found late in the block, evaluates the block's first channel again as
    # unsorted and the others as unsorted: a swapped pair, a NaN, -inf and +inf in the middle,
    # each late in the first block (times before, inside and after the keys, exact breakpoints and
    # repeated times, every end rule, knot values), several channels, derivatives 0-3; and the
    # same times without the disorder (sorted through, +-inf at the ends) on the sorted path
    monkeypatch.setattr(_kernels._State, "threads", 1)  # (one task: the blocks of TIME_BLOCK from t[0])
    rng = np.random.default_rng({"poly": 181, "bezier": 182, "mixed": 183, "easing": 184}[kinds])
    # (every end rule but EXTEND: continued to +-inf a polynomial is +-inf in the kernels and NaN in
    # the reference, a difference of its own)
    chans = [channel(rng, int(rng.integers(3, 40)), kinds, knots=i % 2 == 0, steep=i == 2,
                     pre=rule(rng, MODES[i % 5]), post=rule(rng, MODES[(i + 2) % 5])) for i in range(5)]
    table = SegmentTable.pack(chans)
    lo, hi = float(table.t_first.min()), float(table.t_last.max())
    span = hi - lo
    block = _kernels.TIME_BLOCK
    m = block + 3000
    # 10 % of the times before the keys, 70 % inside (each breakpoint twice, repeated times), the
    # rest after them, then -inf and +inf at the ends
    inside = int(0.7 * m) - 2 * len(table.breaks) - 400
    t = np.sort(np.concatenate([rng.uniform(lo - 0.5 * span, lo, m // 10), rng.uniform(lo, hi, inside),
                                table.breaks, table.breaks, np.repeat(rng.uniform(lo, hi, 40), 10),
                                rng.uniform(hi, hi + 0.5 * span, m - m // 10 - inside - 2 * len(table.breaks) - 402)]))
    t = np.concatenate([[-np.inf], t, [np.inf]])
    assert len(t) == m and lo < t[int(0.75 * m)] < hi < t[block - 900]
    probe = getattr(_kernels._probe_unsorted, "py_func", _kernels._probe_unsorted)
    order_bad = getattr(_kernels._order_bad, "py_func", _kernels._order_bad)
    assert not probe(t, 0, block) and order_bad(t, 0, block, 0) == 0
    for d in range(4):
        check(table, t, d)
    # late in the first block, inside the keys (a segment run) and after them (the post rule)
    for k in (_unprobed(block, int(0.75 * m)), _unprobed(block, block - 900)):
        for what in ("earlier", "nan", "-inf", "+inf"):
            u = t.copy()
            u[k] = {"earlier": lo + 0.3 * span, "nan": np.nan, "-inf": -np.inf, "+inf": np.inf}[what]
            assert not probe(u, 0, block) and order_bad(u, 0, block, 0) > 0, what
            for d in range(4):
                check(table, u, d)
                # the second block, sorted, evaluated as such whatever the first was
                np.testing.assert_array_equal(evaluate(table, u, d, fast=True)[:, block:],
                                              evaluate(table, np.ascontiguousarray(u[block:]), d, fast=True))


def test_order_checks_find_every_disorder() -> None:
    # _order_bad over the pieces of a block adds up to the block's pairs out of order (and a NaN at
    # its first time); _probe_unsorted never reports a sorted block unsorted
    probe = getattr(_kernels._probe_unsorted, "py_func", _kernels._probe_unsorted)
    order_bad = getattr(_kernels._order_bad, "py_func", _kernels._order_bad)
    rng = np.random.default_rng(5)
    for m in (1, 2, 3, 40, 1000):
        t = np.sort(rng.normal(size=m))
        t[rng.random(m) < 0.3] = t[0]  # (repeated times are in order)
        t = np.sort(t)
        assert not probe(t, 0, m) and order_bad(t, 0, m, 0) == 0
        cuts = np.unique(np.concatenate([[0, m], rng.integers(0, m + 1, 4)]))
        for _ in range(20):
            u = t.copy()
            i = int(rng.integers(0, m))
            u[i] = rng.choice([np.nan, -np.inf, np.inf, u[i] - 1.0, u[i] + 1.0])
            want = int(np.sum(~(u[1:] >= u[:-1]))) + int(np.isnan(u[0]))
            assert sum(order_bad(u, int(a), int(b), 0) for a, b in zip(cuts[:-1], cuts[1:], strict=True)) == want
            if probe(u, 0, m):
                assert want > 0
    assert probe(np.array([np.nan]), 0, 1) and not probe(np.array([1.0]), 0, 1)
