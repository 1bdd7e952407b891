"""Bulk loading and compiling (motioncurves.columns, tangents.bulk, tangents.blender_bulk, the
bulk loader and writer) against the per-channel path, which stays the reference: a Curve compiled
alone."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import motioncurves as mc
from motioncurves import columns, museum, tridiagonal
from motioncurves import format as fmt
from motioncurves.curve import Curve
from motioncurves.extrapolation import Extrapolation
from motioncurves.keys import EASING_INTERPS, TANGENTS, Key
from motioncurves.piecewise import SegmentTable, evaluate

SRC = Path(__file__).resolve().parents[1] / "src"
SIDES = ("constant", "linear", "cycle", "cycle_offset", "oscillate")


def _examples(n: int) -> int:
    """Examples per property (MC_EXAMPLES=N for a longer run)."""
    return int(os.environ.get("MC_EXAMPLES", n))


#: MC_NO_SHRINK=1 reports the first failing example as drawn (shrinking is slow on a busy machine)
PHASES = [Phase.explicit, Phase.reuse, Phase.generate] + ([] if os.environ.get("MC_NO_SHRINK") else [Phase.shrink])


# -- random clips of every mode ------------------------------------------------------------------


@st.composite
def curves(draw: Any) -> Curve:
    """A random valid keyed curve: any interpolation, tangent modes (one family or mixed, the
    sides may differ), extrapolation with counts and seams, weighted or not, every smoothing and
    anti-regression rule, dual values and tension/continuity/bias."""
    n = draw(st.integers(1, 12))
    gaps = draw(st.lists(st.floats(0.05, 40.0), min_size=n, max_size=n))
    scale = draw(st.sampled_from([1.0, 1e-3, 1e3]))
    t = np.cumsum(gaps) * scale + draw(st.floats(-100, 100))
    v = draw(st.lists(st.floats(-50, 50), min_size=n, max_size=n))
    family = draw(st.sampled_from(["blender", "classic", "maya", "explicit", "any"]))
    pool = {"blender": ["auto", "auto", "auto_clamped", "auto_clamped", "vector", "aligned", "free"],
            "classic": ["catmull_rom", "cardinal", "tcb", "monotone", "natural", "natural", "plateau"],
            "maya": ["maya_spline", "maya_clamped", "maya_auto", "flat"],
            "explicit": ["free", "aligned", "vector", "flat"], "any": list(TANGENTS)}[family]
    interps = ["bezier"] * 6 + ["linear", "constant", "step_next"] + list(EASING_INTERPS[:3]) + ["back", "elastic"]
    keys = []
    for i in range(n):
        a = draw(st.sampled_from(pool))
        b = a if draw(st.booleans()) else draw(st.sampled_from(pool))
        kw: dict[str, Any] = {}
        if draw(st.integers(0, 9)) == 0:
            kw["v_in"] = draw(st.floats(-50, 50))
        if {a, b} & {"cardinal", "tcb"}:
            kw.update(tension=draw(st.floats(-1, 1)), continuity=draw(st.floats(-1, 1)), bias=draw(st.floats(-1, 1)))
        interp = draw(st.sampled_from(interps))
        if interp in EASING_INTERPS:
            kw["easing"] = draw(st.sampled_from(["auto", "in", "out", "in_out"]))
        hin = (-draw(st.floats(0, 3)) * scale, draw(st.floats(-5, 5)))
        hout = (draw(st.floats(0, 3)) * scale, draw(st.floats(-5, 5)))
        keys.append(Key(float(t[i]), float(v[i]), interp, (a, b), hin, hout, **kw))

    def side() -> Extrapolation:
        mode = draw(st.sampled_from(SIDES))
        if mode in ("cycle", "cycle_offset", "oscillate") and draw(st.booleans()):
            return Extrapolation(mode, count=draw(st.integers(1, 3)), seam=draw(st.sampled_from(["near", "far"])))
        if mode == "linear" and draw(st.integers(0, 3)) == 0:
            return Extrapolation("linear", slope=draw(st.floats(-2, 2)))
        return Extrapolation(mode)

    pre, post = side(), side()
    if draw(st.integers(0, 2)) == 0:  # cycling forever on both sides: cycle-aware handles, periodic splines
        pre = post = Extrapolation(draw(st.sampled_from(["cycle", "cycle_offset"])))
    return Curve(keys, weighted=draw(st.booleans()) or family == "blender",
                 auto_smoothing=draw(st.sampled_from(["none", "continuous_acceleration"])),
                 anti_regression=draw(st.sampled_from(["contain", "keep_ratio", "keep_start"])), pre=pre, post=post,
                 frames_per_unit=draw(st.sampled_from([1.0, 24.0])))


def compilable(c: Curve) -> bool:
    try:
        c.piecewise  # noqa: B018
    except (mc.FormatError, ValueError):
        return False
    return True


def _padded(a: np.ndarray, width: int) -> np.ndarray:
    return np.pad(a, ((0, 0), (0, width - a.shape[1])))


def assert_same_tables(ref: SegmentTable, got: SegmentTable) -> None:
    """Bit for bit (coefficient rows compared zero padded to the same width)."""
    for name in ("seg_offsets", "breaks", "kinds", "knot_values", "pre_mode", "post_mode", "pre_value", "post_value",
                 "pre_slope", "post_slope", "pre_count", "post_count", "pre_beyond", "post_beyond", "cycle_delta",
                 "pre_cycle_delta", "pre_seam", "post_seam"):
        np.testing.assert_array_equal(getattr(got, name), getattr(ref, name), err_msg=name)
    w = max(ref.coef.shape[1], got.coef.shape[1])
    np.testing.assert_array_equal(_padded(got.coef, w), _padded(ref.coef, w))


def assert_close(got: np.ndarray, ref: np.ndarray) -> None:
    """Equal, or within 1e-12 of each channel's magnitude (NaN where the reference is NaN)."""
    finite = np.where(np.isfinite(ref), np.abs(ref), 0.0)
    scale = np.maximum(1.0, finite.max(axis=1, keepdims=True))
    with np.errstate(invalid="ignore"):
        ok = (got == ref) | (np.abs(got - ref) <= 1e-12 * scale) | (np.isnan(ref) & np.isnan(got))
    assert ok.all(), np.argwhere(~ok)[:5]


def _sample_times(table: SegmentTable) -> np.ndarray:
    lo, hi = float(table.t_first.min()), float(table.t_last.max())
    span = max(hi - lo, 1.0)
    return np.concatenate([np.linspace(lo - 2 * span, hi + 2 * span, 801), table.breaks])


@settings(max_examples=_examples(40), deadline=None, phases=PHASES,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(curves(), min_size=1, max_size=12))
def test_bulk_agrees_with_the_per_channel_path(chans: list[Curve]) -> None:
    """Handles and the packed engine table of a random clip, resolved and compiled in bulk, are
    those of each curve compiled alone, bit for bit; its samples agree (1e-12 relative)."""
    chans = [c for c in chans if compilable(c)]
    if not chans:
        return
    table = columns.KeyTable.of_curves(chans)
    hin, hout = columns.resolve_handles(table)
    for i, c in enumerate(chans):
        a, b = table.key_offsets[i], table.key_offsets[i + 1]
        np.testing.assert_array_equal(hin[a:b], c.handles[0])
        np.testing.assert_array_equal(hout[a:b], c.handles[1])
    got = columns.compile_table(table, hin, hout)
    ref = SegmentTable.pack([c.piecewise for c in chans])
    assert_same_tables(ref, got)
    times = _sample_times(ref)
    assert_close(evaluate(got, times, fast=False), evaluate(ref, times, fast=False))


@settings(max_examples=_examples(20), deadline=None, phases=PHASES,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(curves(), min_size=1, max_size=8))
def test_a_saved_clip_loads_in_bulk_as_it_was(chans: list[Curve]) -> None:
    """save -> load through the bulk loader gives the per-channel curves' samples; the bulk writer
    writes the key-by-key writer's text. (The text itself may change in the last bits on a second
    save: an aligned handle turned on resolving is read back as given and turned again.)"""
    chans = [c.replace(frames_per_unit=1.0) for c in chans if compilable(c)]
    if not chans:
        return
    clip = mc.Clip({f"c{i}": c for i, c in enumerate(chans)})
    text = fmt.dumps(clip)
    back = mc.loads(text)
    assert fmt.dumps(back) == fmt._pretty(fmt.clip_to_dict(back), 0, 4) + "\n"
    assert fmt.dumps(clip) == text
    times = _sample_times(back.table)  # type: ignore[arg-type]
    assert_close(back.sample(times), np.array([c(times) for c in chans]))


def test_the_museum_compiles_in_bulk_as_alone() -> None:
    keyed = {n: c for n, c in museum.exhibits().items()}
    chans = [f() for f in keyed.values()]
    chans = [c for c in chans if isinstance(c, Curve) and c.inner_loop is None]
    assert len(chans) >= 10
    table = columns.KeyTable.of_curves(chans)
    hin, hout = columns.resolve_handles(table)
    assert_same_tables(SegmentTable.pack([c.piecewise for c in chans]), columns.compile_table(table, hin, hout))


def test_runs_of_many_channels_in_one_batch_cover_blenders_branches() -> None:
    """Long mixed channels (cut rounds between runs, cycles with every key free, aligned twins,
    vector bounds) agree bit for bit in bulk."""
    rng = np.random.default_rng(3)
    chans = []
    for c in range(60):
        n = int(rng.integers(3, 60))
        t = np.cumsum(rng.uniform(0.3, 5.0, n))
        v = np.cumsum(rng.normal(0, 2, n))
        pool = ["auto"] * 10 + ["auto_clamped"] * 3 + ["vector", "aligned", "free"]
        keys = [Key(float(a), float(b), tangent=(str(rng.choice(pool)), str(rng.choice(pool))),
                    in_handle=(-0.4, float(rng.normal())), out_handle=(0.4, float(rng.normal())))
                for a, b in zip(t, v, strict=True)]
        if c % 3 == 0:
            keys = [k.replace(tangent=("auto", "auto")) for k in keys]
        side = Extrapolation("cycle") if c % 2 else Extrapolation("linear")
        chans.append(Curve(keys, pre=side, post=side, auto_smoothing="continuous_acceleration"))
    table = columns.KeyTable.of_curves(chans)
    hin, hout = columns.resolve_handles(table)
    for i, c in enumerate(chans):
        a, b = table.key_offsets[i], table.key_offsets[i + 1]
        np.testing.assert_array_equal(hin[a:b], c.handles[0])
        np.testing.assert_array_equal(hout[a:b], c.handles[1])


# -- today's solver (scipy's) and the numpy one ----------------------------------------------------


def _scipy_solve(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    from scipy.linalg import solve_banded

    x = np.empty_like(np.asarray(d, dtype=float))
    for s, e in zip(offsets[:-1].tolist(), offsets[1:].tolist(), strict=True):
        m = e - s
        if m == 0:
            continue
        ab = np.zeros((3, m))
        ab[0, 1:] = c[s:e - 1]
        ab[1] = b[s:e]
        ab[2, :-1] = a[s + 1:e]
        with np.errstate(all="ignore"):
            try:
                x[s:e] = solve_banded((1, 1), ab, d[s:e])
            except (np.linalg.LinAlgError, ValueError):
                x[s:e] = np.nan
    return x


@settings(max_examples=_examples(20), deadline=None, phases=PHASES,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(curves(), min_size=1, max_size=10))
def test_handles_agree_with_scipys_banded_solves(chans: list[Curve]) -> None:
    """The numpy Thomas solves give the handles scipy's LAPACK solves gave (today's path) to
    1e-12 relative."""
    chans = [c for c in chans if compilable(c)]
    if not chans:
        return
    table = columns.KeyTable.of_curves(chans)
    hin, hout = columns.resolve_handles(table)
    real = tridiagonal.solve
    tridiagonal.solve = _scipy_solve  # type: ignore[assignment]
    try:
        hin2, hout2 = columns.resolve_handles(table)
    finally:
        tridiagonal.solve = real  # type: ignore[assignment]
    for x, y in ((hin, hin2), (hout, hout2)):
        scale = np.maximum(1.0, np.abs(y))
        assert np.all(np.abs(x - y) <= 1e-12 * scale * 64), np.max(np.abs(x - y) / scale)


def test_locked_unknowns_hold_their_bound_whatever_the_solver(monkeypatch: pytest.MonkeyPatch) -> None:
    """Blender's bounded solve locks an unknown at its bound; a solver that returns a locked row a
    rounding error off (here: every solution one ulp up) must not keep the rounds going (it did,
    forever, in the bulk path), and both paths give the same handles."""
    real = tridiagonal.solve
    calls = [0]

    def nudged(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, off: np.ndarray) -> np.ndarray:
        calls[0] += 1
        if calls[0] > 2000:
            raise RuntimeError("the bounded solve does not settle")
        return np.nextafter(real(a, b, c, d, off), np.inf)

    rng = np.random.default_rng(3)
    chans = []
    for i in range(40):
        t = np.cumsum(rng.uniform(0.5, 4, 12))
        v = np.where(np.arange(12) % 2, 1.0, -1.0) * rng.uniform(0.5, 3, 12)
        side = Extrapolation("cycle") if i % 2 else Extrapolation()
        chans.append(Curve([Key(float(a), float(b), "bezier", "auto_clamped") for a, b in zip(t, v, strict=True)],
                           auto_smoothing="continuous_acceleration", pre=side, post=side))
    table = columns.KeyTable.of_curves(chans)
    monkeypatch.setattr(tridiagonal, "solve", nudged)
    hin, hout = columns.resolve_handles(table)
    refs = [c.handles for c in chans]
    assert calls[0] > 2  # the per-channel path solved (and re-solved) each channel
    for i, (ri, ro) in enumerate(refs):
        a, b = table.key_offsets[i], table.key_offsets[i + 1]
        np.testing.assert_array_equal(hin[a:b], ri)
        np.testing.assert_array_equal(hout[a:b], ro)


def test_batched_solves_are_the_solves_alone_bit_for_bit() -> None:
    rng = np.random.default_rng(0)
    lengths = np.concatenate([rng.integers(0, 30, 500), [1, 2, 3, 4000]])
    off = np.concatenate([[0], np.cumsum(lengths)])
    N = int(off[-1])
    a, c = rng.uniform(-1, 1, N), rng.uniform(-1, 1, N)
    b = rng.uniform(2.1, 4.0, N) * rng.choice([-1, 1], N)
    d = rng.normal(size=N)
    x = tridiagonal.solve(a, b, c, d, off)
    ref = _scipy_solve(a, b, c, d, off)
    np.testing.assert_allclose(x, ref, rtol=1e-13, atol=1e-13)
    for k in [0, 1, 2, 3, 100, len(lengths) - 1]:
        s, e = off[k], off[k + 1]
        np.testing.assert_array_equal(tridiagonal.solve(a[s:e], b[s:e], c[s:e], d[s:e], np.array([0, e - s])), x[s:e])
    two = tridiagonal.solve(a, b, c, np.column_stack([d, 2 * d + 1]), off)
    np.testing.assert_array_equal(two[:, 0], x)
    p = tridiagonal.periodic_solve(a, b, c, d, off)
    for k in np.flatnonzero((lengths > 0) & (lengths < 40))[:50]:
        s, e = off[k], off[k + 1]
        m = e - s
        dense = np.zeros((m, m))
        for i in range(m):
            dense[i, (i - 1) % m] += a[s + i]
            dense[i, i] += b[s + i]
            dense[i, (i + 1) % m] += c[s + i]
        np.testing.assert_allclose(p[s:e], np.linalg.solve(dense, d[s:e]), rtol=1e-12, atol=1e-12)


def test_a_zero_pivot_spoils_only_its_own_system() -> None:
    a = np.array([0.0, 1.0, 0.0, 1.0])
    b = np.array([1.0, 1.0, 2.0, 2.0])  # system 0: [[1, 1], [1, 1]] is singular
    c = np.array([1.0, 0.0, 1.0, 0.0])
    x = tridiagonal.solve(a, b, c, np.array([1.0, 2.0, 3.0, 3.0]), np.array([0, 2, 4]))
    assert not np.isfinite(x[:2]).all()
    np.testing.assert_allclose(x[2:], [1.0, 1.0])


def test_the_compiled_solver_is_the_numpy_one_bit_for_bit() -> None:
    from motioncurves import _kernels

    pytest.importorskip("numba")
    if not _kernels.load():
        pytest.skip(f"compiled kernels unavailable: {_kernels.stats()}")
    kernel = _kernels._State.tridiagonal
    # loaded with the evaluation kernels: large solves take it, small ones stay in numpy
    assert tridiagonal._use_numba(1.0) is kernel and tridiagonal._use_numba(1e-4) is None
    rng = np.random.default_rng(1)
    lengths = np.concatenate([rng.integers(1, 20, 200), [3000]])
    off = np.concatenate([[0], np.cumsum(lengths)])
    N = int(off[-1])
    a, c = rng.uniform(-1, 1, N), rng.uniform(-1, 1, N)
    b, d = rng.uniform(2.1, 4, N), rng.normal(size=(N, 2))
    x = np.empty((N, 2))
    kernel(a, b, c, d, x, off[:-1].copy(), lengths.astype(np.int64))  # type: ignore[operator]
    np.testing.assert_array_equal(x, tridiagonal.solve(a, b, c, d, off))
    # a read-only, strided right-hand side converts to the one compiled signature (no new compile)
    d.flags.writeable = False
    x1 = np.empty(N)
    kernel(a, b, c, d[:, :1], x1[:, None], off[:-1], lengths)  # type: ignore[operator]
    np.testing.assert_array_equal(x1, x[:, 0])
    assert len(kernel.signatures) == 1  # type: ignore[attr-defined]


def test_bspline_pieces_agree_with_scipy() -> None:
    from scipy.interpolate import BSpline, PPoly

    from motioncurves.bspline import bspline_to_pieces

    rng = np.random.default_rng(2)
    for k in range(6):
        n = k + 8
        t = np.sort(np.round(rng.uniform(-5, 5, n + k + 1), 1))
        t[: k + 1] = t[0]
        t[-k - 1:] = t[-1]
        cc = rng.normal(size=n)
        breaks, coef = bspline_to_pieces(t, cc, k)
        pp = PPoly.from_spline(BSpline(t, cc, k, extrapolate=False))
        x = np.asarray(pp.x)
        j = np.arange(k, n)
        j = j[x[j + 1] > x[j]]
        np.testing.assert_array_equal(breaks[:-1], x[j])
        ref = np.asarray(pp.c)[::-1, j].T
        np.testing.assert_allclose(coef, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())


# -- the loader, the writer, laziness ---------------------------------------------------------------


def _alone(c: Curve) -> Curve:
    """The same curve as a new object with no bulk results (the per-channel path)."""
    return Curve(c.keys, weighted=c.weighted, auto_smoothing=c.auto_smoothing, anti_regression=c.anti_regression,
                 pre=c.pre, post=c.post, unit=c.unit, rotation_order=c.rotation_order,
                 frames_per_unit=c.frames_per_unit, meta=c.meta)


@settings(max_examples=_examples(20), deadline=None, phases=PHASES,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(curves(), min_size=1, max_size=8), st.integers(0, 3))
def test_a_clip_built_from_curves_is_written_in_bulk(chans: list[Curve], n_loaded: int) -> None:
    """A clip of Curve objects (not loaded) is resolved and written from one key table, beside
    loaded channels too: the text is the key-by-key writer's, character for character."""
    chans = [c for c in chans if compilable(c)]
    if not chans:
        return
    loaded = mc.loads(fmt.dumps(mc.Clip({f"c{i}": _alone(c) for i, c in enumerate(chans)})))
    mixed = {f"c{i}": loaded.channels[f"c{i}"] if i < n_loaded else c for i, c in enumerate(chans)}
    clip = mc.Clip(mixed)
    text = fmt.dumps(clip)
    assert all("_bulk" in c.__dict__ for c in clip.channels.values())
    ref = mc.Clip({name: _alone(c) for name, c in mixed.items()})
    assert text == fmt._pretty(fmt.clip_to_dict(ref), 0, 4) + "\n"
    assert not any("_bulk" in c.__dict__ for c in ref.channels.values())


def _doc(n_channels: int, n: int = 20, kind: str = "auto_clamped") -> str:
    rng = np.random.default_rng(n_channels)
    chans = {}
    for c in range(n_channels):
        t = np.cumsum(rng.uniform(1, 5, n)).round(3).tolist()
        v = rng.normal(size=n).round(4).tolist()
        if kind == "free":
            keys = [{"t": a, "v": b, "tangent": "free", "in": [-0.5, 0.1], "out": [0.5, -0.1]}
                    for a, b in zip(t, v, strict=True)]
        else:
            keys = [{"t": a, "v": b} for a, b in zip(t, v, strict=True)]
        chans[f"n{c}.ch"] = {"keys": keys}
    return json.dumps({"motioncurves": 1, "fps": 24, "channels": chans})


def test_loading_makes_no_key_objects_until_asked() -> None:
    clip = mc.loads(_doc(50))
    ch = clip.channels["n3.ch"]
    clip.sample(np.arange(100.0))
    fmt.dumps(clip)
    clip.time_range  # noqa: B018
    assert all("keys" not in c.__dict__ for c in clip.channels.values())
    assert all("_bulk" in c.__dict__ for c in clip.channels.values())
    keys = ch.keys
    assert len(keys) == 20 and isinstance(keys[0], Key) and keys[0].in_handle is None
    one = Curve(keys)
    np.testing.assert_array_equal(one.handles[0], ch.handles[0])
    assert one == ch


def test_a_table_backed_curve_is_a_curve() -> None:
    clip = mc.loads(_doc(3, kind="free"))
    c = clip.channels["n1.ch"]
    assert c.replace(post="linear").post.mode == "linear"
    assert "keys" not in c.replace(post="linear").__dict__  # still no Key objects
    edited = c.with_keys(c.keys[:5])
    assert edited.n_keys == 5
    assert isinstance(c.piecewise, mc.Piecewise)
    # the table-backed curve and the one compiled alone: the same segments bit for bit, then the same
    # values on one evaluation path (the kernels may load between two calls: ~1e-15, not bit for bit)
    alone = Curve(c.keys)
    assert_same_tables(alone.piecewise.table, c.piecewise.table)
    np.testing.assert_array_equal(c.piecewise(np.linspace(0, 50, 9), fast=False),
                                  alone(np.linspace(0, 50, 9), fast=False))
    with pytest.raises(ValueError):
        c.handles[0][0, 0] = 1.0  # the handles are shared with the clip: read-only


def test_bulk_loader_errors_are_the_channel_by_channel_ones() -> None:
    good = json.loads(_doc(5))
    broken = [
        ("n2.ch", 7, "t", "abc"), ("n4.ch", 0, "v", None), ("n1.ch", 3, "tangent", "sideways"),
        ("n3.ch", 2, "in", [0.5, 1.0]), ("n0.ch", 19, "t", 0.0), ("n2.ch", 1, "interp", ["bezier"]),
        ("n1.ch", 1, "easing", "weird"), ("n3.ch", 4, "t", True),
    ]
    for name, key, field, value in broken:
        doc = json.loads(json.dumps(good))
        doc["channels"][name]["keys"][key][field] = value
        with pytest.raises(mc.FormatError) as bulk:
            fmt.clip_from_dict(doc, file="x.json")
        with pytest.raises(mc.FormatError) as alone:
            fmt._channels_one_by_one(doc["channels"], 1.0, "x.json")
        assert str(bulk.value) == str(alone.value)
        assert bulk.value.channel == name and bulk.value.key == key


def test_bulk_clip_with_other_channel_kinds() -> None:
    base = json.loads(_doc(4))
    base["channels"]["spline"] = {"bspline": {"degree": 3, "knots": [0, 0, 0, 0, 5, 10, 10, 10, 10],
                                              "control": [0, 1, 3, 2, 0]}}
    base["channels"]["rot"] = {"quaternion": {"keys": [{"t": 0, "q": [0, 0, 0, 1]}, {"t": 10, "q": [0, 1, 0, 0]}]}}
    base["channels"]["dual"] = {"keys": [{"t": 0, "v": 1}, {"t": 4, "v": 2, "v_in": 5}], "post": "cycle"}
    base["channels"]["loop"] = {"keys": [{"t": 0, "v": 0}, {"t": 2, "v": 1}, {"t": 4, "v": 0}],
                                "inner_loop": {"proto_start": 0, "proto_end": 4, "num_post_loops": 2}}
    clip = fmt.clip_from_dict(base)
    alone = fmt._channels_one_by_one(base["channels"], 1.0, None)
    times = np.linspace(-5, 30, 301)
    ref = mc.Clip(alone).sample(times)
    np.testing.assert_allclose(clip.sample(times), ref, rtol=1e-12, atol=1e-12)
    assert fmt.dumps(clip) == fmt.dumps(mc.Clip(alone))


def test_readers_build_table_backed_curves(tmp_path: Path) -> None:
    data = Path(__file__).parent / "data" / "bvh" / "bvh-python_test_freebvh.bvh"
    clip = mc.io.read_any(data)
    keyed = [c for c in clip.channels.values() if isinstance(c, Curve)]
    assert keyed and all("_src" in c.__dict__ and "keys" not in c.__dict__ for c in keyed)
    src = {id(c.__dict__["_src"][0]) for c in keyed}
    assert len(src) == 1  # one key table for the file
    clip.sample(np.arange(10.0))
    ref = [Curve(c.keys, **{f: getattr(c, f) for f in ("unit", "rotation_order")}) for c in keyed]
    t = np.linspace(-3, 40, 200)
    for c, r in zip(keyed, ref, strict=True):  # the same segments, then the values on one path
        assert_same_tables(r.piecewise.table, c.piecewise.table)
    np.testing.assert_array_equal(np.array([c(t, fast=False) for c in keyed]),
                                  np.array([c(t, fast=False) for c in ref]))
    csv = tmp_path / "a.csv"
    csv.write_text("time,a,b\n0,1,2\n1,3,5\n2,0,0\n")
    got = mc.io.read_any(csv)
    assert all("_src" in c.__dict__ for c in got.channels.values())
    np.testing.assert_array_equal(got.sample([0.5, 1.5]), [[2.0, 1.5], [3.5, 2.5]])


# -- numpy alone (Blender's Python) -----------------------------------------------------------------

_BLOCKER = textwrap.dedent("""
    import sys

    class _Blocker:
        # a meta-path finder that refuses scipy and numba, as a Python without them would
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in ("scipy", "numba"):
                raise ModuleNotFoundError(f"No module named {name!r} (blocked)", name=name)
            return None

    sys.meta_path.insert(0, _Blocker())
""")


def test_load_compile_and_sample_with_numpy_alone(tmp_path: Path) -> None:
    """In a Python where scipy and numba cannot be imported (Blender's), loading, compiling and
    sampling work and give the results computed here with them available."""
    chans: dict[str, Any] = {}
    for name, ex in museum.exhibits().items():
        c = ex()
        chans[name] = c
    chans["natural_cycle"] = Curve([Key(float(t), float(np.sin(t)), tangent="natural") for t in range(0, 12, 2)],
                                   pre="cycle", post="cycle")
    chans["auto_cycle"] = Curve([Key(float(t), float(np.cos(t)), tangent="auto") for t in range(0, 12, 3)],
                                pre="cycle", post="cycle")
    clip = mc.Clip(chans)
    path = tmp_path / "all.json"
    clip.save(path)
    t = np.linspace(-30.0, 80.0, 1001)
    expected = mc.load(path).sample(t)
    np.save(tmp_path / "expected.npy", expected)
    code = _BLOCKER + textwrap.dedent(f"""
        import numpy as np
        import motioncurves as mc
        from motioncurves import format as fmt
        clip = mc.load({str(path)!r})
        got = clip.sample(np.linspace(-30.0, 80.0, 1001))
        expected = np.load({str(tmp_path / 'expected.npy')!r})
        assert np.array_equal(np.isnan(got), np.isnan(expected))
        ok = np.isnan(expected) | (np.abs(got - expected) <= 1e-12 * np.maximum(1, np.abs(expected)))
        assert ok.all(), np.nanmax(np.abs(got - expected))
        # the per-channel path too (Curve compiled alone, B-spline conversion)
        for name, ch in clip.channels.items():
            fresh = ch.replace(keys=ch.keys) if isinstance(ch, mc.Curve) else ch
            fresh.piecewise
        fmt.dumps(clip)
        assert "scipy" not in sys.modules and "numba" not in sys.modules, sorted(
            m for m in sys.modules if m.split(".")[0] in ("scipy", "numba"))
        try:
            import scipy  # noqa: F401
        except ModuleNotFoundError:
            print("numpy alone: ok")
    """)
    env = dict(os.environ, PYTHONPATH=str(SRC) + os.pathsep + os.environ.get("PYTHONPATH", ""),
               MOTIONCURVES_KERNELS="0")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "numpy alone: ok" in res.stdout
