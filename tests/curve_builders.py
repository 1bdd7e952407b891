"""Random engine channels and sample times for the evaluation tests (seeded: every segment kind,
every extrapolation mode with counts, beyond rules and seams, knot values, near-vertical Bezier
handles; sorted, random, exact-breakpoint, repeated, reversed, NaN and single times)."""

from __future__ import annotations

import numpy as np

from motioncurves.extrapolation import CONSTANT, CYCLE, CYCLE_OFFSET, EXTEND, LINEAR, OSCILLATE
from motioncurves.piecewise import BEZIER, EASING, EndRule, Piecewise, SegmentTable

MODES = (CONSTANT, LINEAR, CYCLE, CYCLE_OFFSET, OSCILLATE, EXTEND)


def rule(rng: np.random.Generator, mode: int | None = None) -> EndRule:
    mode = int(rng.choice(MODES)) if mode is None else mode
    cyclic = mode in (CYCLE, CYCLE_OFFSET, OSCILLATE)
    return EndRule(mode=mode, value=float(rng.normal()), slope=float(rng.normal()),
                   count=int(rng.integers(0, 4)) if cyclic else 0,
                   beyond=int(rng.choice((CONSTANT, LINEAR))), seam=int(rng.integers(0, 3)))


def bezier_row(rng: np.random.Generator, t0: float, t1: float, steep: bool = False) -> np.ndarray:
    h = t1 - t0
    if steep:  # near-vertical handles: time extents of ~1e-9 of the segment (or exactly 0)
        a, b = (float(rng.choice([0.0, 1e-12, 1e-9, 1e-6])) for _ in range(2))
    else:
        a, b = rng.uniform(0, 1, 2)
    y = rng.normal(size=4) * 3
    return np.array([t0, t0 + a * h, t1 - b * h, t1, *y])


def easing_row(rng: np.random.Generator) -> np.ndarray:
    """An EASING row: family, direction, begin, end, back, amplitude, period (0: the default)."""
    v0, v1 = rng.normal(size=2) * 3
    if rng.random() < 0.1:
        v1 = v0  # no change (elastic's blend divides by it)
    return np.array([rng.integers(0, 10), rng.integers(0, 3), v0, v1, rng.uniform(0, 3),
                     rng.choice([0.0, rng.uniform(0, 5)]), rng.choice([0.0, rng.uniform(0.2, 3)])])


def channel(rng: np.random.Generator, n: int, kinds: str = "poly", *, degree: int = 3, knots: bool = False,
            pre: EndRule | None = None, post: EndRule | None = None, uniform: bool = False,
            steep: bool = False, start: float = 0.0) -> Piecewise:
    if uniform:
        b = start + np.arange(n + 1) * 0.75
    else:
        b = start + np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 2.0, n))])
    width = max(degree + 1, 8)
    coef = np.zeros((n, width))
    k = np.zeros(n, np.int8)
    for s in range(n):
        r = rng.random()
        bez = kinds == "bezier" or (kinds == "mixed" and r < 0.5) or (kinds == "easing" and r < 0.2)
        if kinds == "easing" and r >= 0.4:
            k[s] = EASING
            coef[s, :7] = easing_row(rng)
        elif bez:
            k[s] = BEZIER
            coef[s, :8] = bezier_row(rng, b[s], b[s + 1], steep and rng.random() < 0.7)
        else:
            coef[s, :degree + 1] = rng.normal(size=degree + 1)
    kv = None
    if knots:
        kv = np.where(rng.random(n) < 0.5, rng.normal(size=n), np.nan)
    return Piecewise(b, k, coef, pre or rule(rng), post or rule(rng), float(rng.normal()), kv)


def times_for(p: SegmentTable, rng: np.random.Generator, m: int = 400) -> dict[str, np.ndarray]:
    lo = float(np.min(p.t_first))
    hi = float(np.max(p.t_last))
    span = hi - lo
    grid = np.linspace(lo - 3.3 * span, hi + 3.3 * span, m)
    # breakpoints and repetition boundaries of the cycles, exactly
    period = (p.t_last - p.t_first)[:, None]
    exact = np.unique(np.concatenate([p.breaks, (p.t_first[:, None] + period * np.arange(-4, 6)).ravel()]))
    rnd = rng.uniform(lo - 3 * span, hi + 3 * span, m)
    nan = rnd.copy()
    nan[::7] = np.nan
    rep = np.repeat(np.sort(rng.uniform(lo - span, hi + span, m // 8)), 8)
    return {
        "sorted": grid,
        "random": rnd,
        "exact": exact,
        "exact_shuffled": rng.permutation(exact),
        "repeated": rep,
        "reversed": grid[::-1].copy(),
        "nan": nan,
        "inside": np.sort(rng.uniform(lo, hi, 4 * m)),
        "single": np.array([0.5 * (lo + hi)]),
    }
