"""The paths that make evaluation fast, checked for what they return and what they cost in kind
(imports, allocations, threads), never for time: benchmarks/ measures speed.

* ``import motioncurves`` and the CLI on a small file do not import numba;
* evaluation through the kernels allocates nothing but its output, whatever the size;
* the multi-threaded split gives the same values as one thread, also from several Python threads
  at once;
* ``Clip.sample_frames`` (motion-blur sub-frames) and the scalar fast path of ``Curve.__call__``.
"""

from __future__ import annotations

import subprocess
import sys
import threading
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import _kernels
from motioncurves.extrapolation import CONSTANT, CYCLE, EXTEND, LINEAR
from motioncurves.piecewise import BEZIER, EndRule, Piecewise, SegmentTable, evaluate

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "src" / "motioncurves" / "examples"
needs_kernels = pytest.mark.skipif(not _kernels.load(), reason=f"kernels unavailable: {_kernels.stats()}")


def _run(code: str) -> str:
    env = {"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin"}
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300)
    assert res.returncode == 0, res.stderr
    return res.stdout.strip()


def test_import_and_small_cli_runs_do_not_import_numba() -> None:
    assert _run("import sys, motioncurves; print('numba' in sys.modules)") == "False"
    example = EXAMPLES / "bouncing_ball.json"
    code = ("import sys, io, contextlib\nfrom motioncurves import cli\nbuf = io.StringIO()\n"
            "with contextlib.redirect_stdout(buf):\n"
            f"    rc = cli.main(['sample', {str(example)!r}, '--frames', '0:48', '--format', 'csv'])\n"
            "print(rc, 'numba' in sys.modules, len(buf.getvalue()) > 0)")
    assert _run(code) == "0 False True"


def _clip(n_channels: int = 6) -> mc.Clip:
    rng = np.random.default_rng(0)
    chans: dict[str, mc.Curve] = {}
    for c in range(n_channels):
        times = np.sort(rng.choice(np.arange(0, 49), 6, replace=False)).astype(float)
        keys = [mc.Key(float(a), float(b), tangent="flat" if c % 2 else "auto_clamped")
                for a, b in zip(times, rng.normal(size=6), strict=True)]
        chans[f"n{c}.tx"] = mc.Curve(keys, post="cycle" if c % 3 == 0 else "constant")
    return mc.Clip(chans, fps=24.0)


@pytest.mark.parametrize("centered", [True, False])
def test_sample_frames_times_and_shape(centered: bool) -> None:
    clip = _clip()
    got = clip.sample_frames(2, 10, subframes=4, shutter=0.5, centered=centered)
    assert got.shape == (len(clip.names), 9, 4)
    i = np.arange(4)
    offs = 0.5 * ((i + 0.5) / 4 - 0.5) if centered else 0.5 * (i + 0.5) / 4
    for f in (0, 3, 8):
        want = clip.sample(2 + f + offs)
        np.testing.assert_allclose(got[:, f, :], want, rtol=0, atol=1e-12)
    # one centred sub-frame per frame: the frames themselves
    frames = clip.sample_frames(0, 48, 1)[:, :, 0]
    np.testing.assert_allclose(frames, clip.sample(np.arange(49.0)), atol=1e-12)


def test_sample_frames_in_seconds_derivatives_and_out() -> None:
    base = _clip(3)
    secs = mc.Clip({name: ch.replace(keys=[k.replace(t=k.t / 24.0) for k in ch.keys]) for name, ch in
                    base.channels.items()}, fps=24.0, time_unit="second")
    a = base.sample_frames(0, 20, subframes=3, shutter=0.75)
    b = secs.sample_frames(0, 20, subframes=3, shutter=0.75)
    np.testing.assert_allclose(a, b, atol=1e-9)
    out = np.empty((3, 21, 3))
    assert secs.sample_frames(0, 20, 3, 0.75, out=out) is not None
    np.testing.assert_array_equal(out, b)
    d1 = base.sample_frames(0, 20, 3, 0.75, derivative=1)
    times = (np.arange(21.0)[:, None] + 0.75 * ((np.arange(3) + 0.5) / 3 - 0.5)).ravel()
    np.testing.assert_allclose(d1.reshape(3, -1), base.sample(times, 1), atol=1e-12)
    with pytest.raises(ValueError):
        base.sample_frames(5, 4)
    with pytest.raises(ValueError):
        base.sample_frames(0, 4, subframes=0)
    with pytest.raises(ValueError):
        base.sample_frames(0, 4, shutter=-1)
    with pytest.raises(ValueError):
        base.sample_frames(0, 4, out=np.empty((3, 5)))


@needs_kernels
def test_curve_scalar_fast_path_matches_arrays() -> None:
    c = mc.Curve([mc.Key(0, 0), mc.Key(3, 2.0), mc.Key(10, 1), mc.Key(12, -1)], post="cycle_offset")
    w = mc.Curve([mc.Key(0, 0, tangent="free", in_handle=(-1, 0), out_handle=(1, 1)),
                  mc.Key(10, 1, tangent="free", in_handle=(-5, 0), out_handle=(1, 0))], pre="linear")
    assert (w.piecewise.kinds == BEZIER).any()
    ts = np.array([-5.0, 0.0, 0.25, 3.0, 3.5, 9.99, 10.0, 12.0, 17.5, 40.0])
    for curve in (c, w):
        for d in range(4):
            arr = curve(ts, d)
            for x, v in zip(ts, arr, strict=True):
                got = curve(float(x), d)
                assert type(got) is float
                assert got == pytest.approx(float(v), rel=1e-12, abs=1e-12)
        assert np.isnan(curve(float("nan")))
    assert "_scalar" in c.piecewise.__dict__


@needs_kernels
def test_evaluation_allocates_only_its_output() -> None:
    rng = np.random.default_rng(1)
    b = np.sort(rng.uniform(0, 1000, 1001))
    p = Piecewise.from_poly(b, rng.normal(size=(1000, 4)), pre=EndRule(LINEAR, 0.0, 1.0),
                            post=EndRule(CYCLE))
    m = 2_000_000
    t = np.linspace(-100, 3000, m)
    out = np.empty((1, m))
    evaluate(p.table, t[:1000], out=out[:, :1000])  # warm: prep cached, code loaded
    tracemalloc.start()
    try:
        evaluate(p.table, t, out=out)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.reset_peak()
        res = evaluate(p.table, t)
        _, peak_alloc = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 1 << 20  # with out=: nothing per sample
    assert peak_alloc < res.nbytes + (1 << 20)  # without: the output only


@needs_kernels
def test_threads_agree_with_one_thread_and_with_each_other(monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(2)
    chans = []
    for c in range(40):
        n = int(rng.integers(1, 30))
        b = np.sort(rng.uniform(0, 100, n + 1))
        b = np.unique(b)
        coef = np.zeros((len(b) - 1, 8))
        coef[:, :4] = rng.normal(size=(len(b) - 1, 4))
        chans.append(Piecewise(b, np.zeros(len(b) - 1, np.int8), coef, EndRule(CONSTANT, 1.0),
                               EndRule(EXTEND if c % 2 else CYCLE)))
    table = SegmentTable.pack(chans)
    t = np.linspace(-50, 250, 100_000)
    ref = evaluate(table, t, fast=False)
    monkeypatch.setattr(_kernels._State, "threads", 1)
    one = evaluate(table, t, fast=True)
    monkeypatch.setattr(_kernels._State, "threads", 3)
    results: list[np.ndarray] = []

    def work() -> None:
        results.append(evaluate(table, t, fast=True))

    threads = [threading.Thread(target=work) for _ in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    np.testing.assert_allclose(one, ref, rtol=1e-12, atol=1e-12)
    assert len(results) == 4
    for r in results:
        np.testing.assert_array_equal(r, one)
    # one channel, many times: split along time
    single = SegmentTable.pack(chans[:1])
    np.testing.assert_array_equal(evaluate(single, t, fast=True), evaluate(single, t, fast=True))
    np.testing.assert_allclose(evaluate(single, t, fast=True), evaluate(single, t, fast=False), atol=1e-12)


def test_tasks_cover_the_work_exactly_once() -> None:
    for C, m in ((1, 10), (1, 1_000_000), (3, 200_000), (16, 7), (10_000, 240), (7, 65_536)):
        for nth in (1, 2, 3, 8):
            seen = np.zeros((C, m), np.int8)
            for c0, c1, i0, i1 in _kernels._tasks(C, m, nth):
                seen[c0:c1, i0:i1] += 1
            assert (seen == 1).all(), (C, m, nth)
