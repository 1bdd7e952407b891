"""The numpy paths of ``piecewise.evaluate``: the path that serves while the compiled kernels are
not loaded (``_evaluate_grid``) gives the reference's values bit for bit, and the reference's own
pieces (the many-channel segment search, the Bezier power rows) do not depend on what is evaluated
beside them. Seeded random tables of every segment kind and every extrapolation mode, and the
museum, at sorted, random, exact-breakpoint, repeated, reversed, NaN and infinite times.
No timing here: benchmarks/ measures speed.
"""

from __future__ import annotations

import numpy as np
import pytest
from curve_builders import MODES, channel, rule, times_for

from motioncurves import museum
from motioncurves.extrapolation import CONSTANT, EXTEND, LINEAR
from motioncurves.piecewise import (
    SegmentTable,
    _bezier_power,
    _evaluate_grid,
    _evaluate_reference,
    _locate,
    evaluate,
    solve_bezier_x,
)


def same(table: SegmentTable, t: np.ndarray, d: int) -> None:
    t = np.ascontiguousarray(t, dtype=np.float64)
    ref = np.empty((table.n_channels, len(t)))
    _evaluate_reference(table, t, d, ref)
    got = np.full_like(ref, 12345.0)
    _evaluate_grid(table, t, d, got)
    np.testing.assert_array_equal(got, ref)  # (NaN where NaN)


def random_table(seed: int, kinds: str, acyclic: bool) -> SegmentTable:
    rng = np.random.default_rng(seed)
    modes = (CONSTANT, LINEAR, EXTEND) if acyclic else MODES
    chans = [channel(rng, int(rng.integers(1, 14)), kinds, knots=bool(rng.random() < 0.5),
                     uniform=bool(rng.random() < 0.3), start=float(rng.uniform(-5, 5)),
                     steep=bool(rng.random() < 0.3), pre=rule(rng, int(rng.choice(modes))),
                     post=rule(rng, int(rng.choice(modes))), degree=int(rng.integers(0, 6)))
             for _ in range(int(rng.integers(1, 7)))]
    return SegmentTable.pack(chans)


@pytest.mark.parametrize("kinds", ["poly", "bezier", "mixed", "easing"])
@pytest.mark.parametrize("acyclic", [True, False])
def test_grid_path_is_the_reference_bit_for_bit(kinds: str, acyclic: bool) -> None:
    for seed in range(6):
        table = random_table(1000 * seed + len(kinds), kinds, acyclic)
        rng = np.random.default_rng(seed)
        for t in times_for(table, rng, 160).values():
            for d in range(4):
                same(table, t, d)
        same(table, np.array([-np.inf, np.nan, 0.5, np.inf]), 0)
        same(table, np.array([-np.inf, 0.5, np.inf]), 1)


def test_grid_path_on_the_museum_many_channels_and_long_times() -> None:
    table = museum.clip().table
    assert table is not None
    rng = np.random.default_rng(3)
    for t in times_for(table, rng, 600).values():
        for d in range(4):
            same(table, t, d)
    # more times than one block, sorted and not; many channels and few times (blocks of channels)
    same(table, np.linspace(-60.0, 120.0, 70_001), 0)
    same(table, rng.uniform(-60.0, 120.0, 70_001), 1)
    wide = SegmentTable.pack([table.channel(c) for c in range(table.n_channels)] * 40)
    same(wide, np.arange(-30.0, 100.0), 0)


def test_evaluate_without_kernels_takes_the_grid_path(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MOTIONCURVES_KERNELS", "0")
    table = random_table(7, "mixed", acyclic=False)
    t = np.linspace(-20.0, 40.0, 997)
    np.testing.assert_array_equal(evaluate(table, t), evaluate(table, t, fast=False))
    out = np.empty((table.n_channels, len(t)))
    assert evaluate(table, t, 2, out=out) is out
    np.testing.assert_array_equal(out, evaluate(table, t, 2, fast=False))


def test_many_channel_search_is_exact() -> None:
    # ties with breakpoints of this and of other channels, their neighbouring floats, outside
    rng = np.random.default_rng(5)
    table = SegmentTable.pack([channel(rng, int(rng.integers(1, 9)), "poly", uniform=bool(c % 2),
                                       start=float(rng.integers(-3, 3))) for c in range(30)])
    b = table.breaks
    t = np.concatenate([b, np.nextafter(b, -np.inf), np.nextafter(b, np.inf), rng.uniform(-10, 30, 2000),
                        [-np.inf, np.inf]])
    ch = rng.integers(0, table.n_channels, len(t))
    seg = _locate(table, ch, t)
    for c in range(table.n_channels):
        sel = ch == c
        s0, s1 = table.seg_offsets[c], table.seg_offsets[c + 1]
        bc = b[s0 + c:s1 + c + 1]
        want = np.clip(np.searchsorted(bc, t[sel], side="right") - 1, 0, len(bc) - 2) + s0
        np.testing.assert_array_equal(seg[sel], want)


def test_bezier_rows_do_not_depend_on_their_neighbours() -> None:
    # each row's power coefficients and Bezier parameter are those it gets alone
    rng = np.random.default_rng(8)
    n = 300
    ctrl = rng.normal(size=(n, 4)) * rng.choice([1e-3, 1.0, 1e3], (n, 1))
    batch = _bezier_power(ctrl)
    alone = np.array([_bezier_power(ctrl[i:i + 1])[0] for i in range(n)])
    np.testing.assert_array_equal(batch, alone)
    x0 = rng.normal(size=n)
    h = rng.uniform(1e-3, 5.0, n)
    a, b = rng.uniform(0, 1, (2, n)) * rng.choice([1e-9, 1.0], (2, n))
    xs = np.stack([x0, x0 + a * h, x0 + h - b * h, x0 + h], 1)
    t = x0 + h * rng.uniform(-0.1, 1.1, n)
    u = solve_bezier_x(xs, t)
    np.testing.assert_array_equal(u, [solve_bezier_x(xs[i:i + 1], t[i:i + 1])[0] for i in range(n)])
    x = ((xs[:, 3] - 3 * xs[:, 2] + 3 * xs[:, 1] - xs[:, 0]) * u + 3 * (xs[:, 2] - 2 * xs[:, 1] + xs[:, 0])) * u
    x = (x + 3 * (xs[:, 1] - xs[:, 0])) * u + xs[:, 0]
    np.testing.assert_allclose(x, np.clip(t, xs[:, 0], xs[:, 3]), rtol=0, atol=1e-13 * 5)
