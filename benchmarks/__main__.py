"""``python -m benchmarks``: motioncurves' evaluation against scipy, side by side, in one process.

Prints one table: per case the throughput of motioncurves and of the scipy equivalent (medians of
interleaved repeats), their ratio, and motioncurves' fraction of the machine's write-bandwidth
ceiling, measured in the same run (a compiled fill of an output of the same size, on the same
threads). Then compile and load costs, start-up and CLI wall times, and memory. See
docs/performance.md for how to read it.

Options: ``--quick`` (fewer repeats, no cold compile, no 10^8 run), ``--kernels`` (only the rows
of issue 17's section 3, random and sorted times, and their targets), ``--markdown`` (the table as
markdown, as pasted into docs/performance.md), ``--json FILE``, ``--repeat N``, ``--cpu-time``
(one thread, timed by the thread's CPU time: a comparison per core that a machine shared with
other processes does not distort).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
if str(SRC) not in sys.path:  # run from a checkout without installing
    sys.path.insert(0, str(SRC))

import motioncurves as mc  # noqa: E402
from motioncurves import _kernels, museum  # noqa: E402
from motioncurves.piecewise import evaluate  # noqa: E402

from . import cases  # noqa: E402

EXAMPLE = SRC / "motioncurves" / "examples" / "bouncing_ball.json"


# ------------------------------------------------------------------------------------------------
# timing
# ------------------------------------------------------------------------------------------------


CLOCK = time.perf_counter  # --cpu-time: time.thread_time


def interleaved(fns: list[Callable[[], object]], repeat: int) -> list[float]:
    """Median time of each function, timed in turn (one call each per round)."""
    for f in fns:
        f()  # warm
    times: list[list[float]] = [[] for _ in fns]
    for _ in range(repeat):
        for i, f in enumerate(fns):
            t0 = CLOCK()
            f()
            times[i].append(CLOCK() - t0)
    return [statistics.median(ts) for ts in times]


def per_call(f: Callable[[float], object], x: float, calls: int, repeat: int) -> float:
    """Median seconds per call of ``f(x)`` (loops of ``calls`` calls)."""
    f(x)
    res = []
    for _ in range(repeat):
        t0 = CLOCK()
        for _ in range(calls):
            f(x)
        res.append((CLOCK() - t0) / calls)
    return statistics.median(res)


_FILL: Any = None


def ceiling(n: int, repeat: int, threads: int) -> tuple[float, float]:
    """Write-bandwidth ceiling in M samples/s: a compiled fill of n float64, on 1 and on ``threads``
    threads (the same hand-off as the kernels: the calling thread plus pool threads)."""
    global _FILL
    import numba

    if _FILL is None:
        @numba.njit(nogil=True, cache=False)
        def fill(a: np.ndarray, v: float) -> None:  # pragma: no cover - compiled
            for i in range(a.shape[0]):
                a[i] = v

        _FILL = fill
    out = np.empty(n)
    parts = np.array_split(out, threads)
    pool = ThreadPoolExecutor(max_workers=max(1, threads - 1))

    def par() -> None:
        futs = [pool.submit(_FILL, p, 1.0) for p in parts[1:]]
        _FILL(parts[0], 1.0)
        for f in futs:
            f.result()

    one, many = interleaved([lambda: _FILL(out, 2.0), par], repeat)
    pool.shutdown()
    return n / one / 1e6, n / many / 1e6


def _stream_kernel() -> Any:
    """The compiled streaming loop ``out[i] = t[i] * a + b`` (the upper bound of an evaluation)."""
    import numba

    @numba.njit(nogil=True, cache=False)
    def stream(t: np.ndarray, out: np.ndarray, a: float, b: float) -> None:  # pragma: no cover - compiled
        for i in range(np.uint64(t.shape[0])):
            out[i] = t[i] * a + b

    return stream


class _Stream:
    fn: Any = None

    def __call__(self, t: np.ndarray, out: np.ndarray, a: float, b: float) -> None:
        if self.fn is None:
            self.fn = _stream_kernel()
        self.fn(t, out, a, b)


_STREAM = _Stream()


def numpy_ceiling(n: int, repeat: int) -> float:
    """numpy's own write ceiling in M samples/s: ``out[:] = a * b + c`` for n float64 (two passes
    over the output, three inputs: what a numpy evaluation of one multiply-add per sample costs)."""
    rng = np.random.default_rng(0)
    a, b, c = rng.normal(size=(3, n))
    out = np.empty(n)

    def fma() -> None:
        np.multiply(a, b, out=out)
        np.add(out, c, out=out)

    (x,) = interleaved([fma], repeat)
    return n / x / 1e6


# ------------------------------------------------------------------------------------------------
# the cases
# ------------------------------------------------------------------------------------------------


class Table:
    def __init__(self, ceiling_m: float) -> None:
        self.rows: list[dict[str, Any]] = []
        self.ceiling = ceiling_m

    def add(self, case: str, samples: float, mc_s: float, sp_s: float | None, note: str = "") -> None:
        mcm = samples / mc_s / 1e6
        spm = samples / sp_s / 1e6 if sp_s else None
        self.rows.append({"case": case, "mc_Ms": mcm, "scipy_Ms": spm,
                          "ratio": (sp_s / mc_s) if sp_s else None, "ceiling_frac": mcm / self.ceiling,
                          "mc_time_s": mc_s, "note": note})
        r = self.rows[-1]
        print(f"  {case:<58} {mcm:9.1f} {spm if spm is not None else float('nan'):9.1f} "
              f"{r['ratio'] if r['ratio'] is not None else float('nan'):7.2f}  {r['ceiling_frac']:6.1%}  "
              f"{_fmt_time(mc_s):>9}  {note}", flush=True)


def _fmt_time(s: float) -> str:
    if s < 1e-3:
        return f"{s * 1e6:.2f} us"
    if s < 1:
        return f"{s * 1e3:.2f} ms"
    return f"{s:.2f} s"


def section3(tab: Table, repeat: int) -> None:
    """Only the rows of issue 17's section 3 (``--kernels``): the 1,000-segment cubic and weighted
    Bezier channel at 10^6 sorted and random times, each beside scipy's cubic on the same times."""
    m, cs, table, sorted_t, random_t = _issue2()
    bz = cases.bezier(1000).table
    for name, t in (("sorted", sorted_t), ("random", random_t)):
        a, b = interleaved([partial(evaluate, table, t), partial(cs, t)], repeat)
        tab.add(f"issue-2 cubic, 1,000 segments, 10^6 {name} times", m, a, b)
    # what any evaluation of sorted times can reach here: it reads the times (8 B) and writes the
    # values (8 B), where the ceiling's fill only writes; a compiled out[i] = t[i] * a + b into a
    # warm buffer is the upper bound, beside the evaluation into an out= buffer
    # The rows above are timed after scipy's call (which leaves the times and the output buffer
    # out of the cache); the four below one after the other (times and buffers warm): the
    # allocating call again beside the out= call shows what allocating costs in the same cache
    # state, and a fresh np.empty + compiled fill what a fresh output costs the fill
    out = np.empty((1, m))
    _FILL(np.empty(m), 1.0)  # (compiled by ceiling())
    a, c, al, ff = interleaved([lambda: evaluate(table, sorted_t, out=out),
                                lambda: _STREAM(sorted_t, out[0], 2.0, 1.0),
                                partial(evaluate, table, sorted_t), lambda: _FILL(np.empty(m), 1.0)], repeat)
    tab.add("  the same, sorted, into an out= buffer", m, a, None, "after the row below")
    tab.add("  upper bound: compiled out[i] = t[i] * a + b, warm buffer", m, c, None, "reads t, writes out")
    tab.add("  the same, sorted, allocating, after the upper bound", m, al, None, "the out= row's cache state")
    tab.add("  fresh-output fill: np.empty + compiled fill", m, ff, None, "writes only, as the ceiling")
    a, b = interleaved([partial(evaluate, bz, sorted_t), partial(cs, sorted_t)], repeat)
    tab.add("weighted Bezier, 1,000 segments, 10^6 sorted, values", m, a, b, "scipy: cubic values")
    a, b = interleaved([partial(evaluate, bz, random_t), partial(cs, random_t)], repeat)
    tab.add("weighted Bezier, 10^6 random times", m, a, b, "scipy: cubic, random")


def _issue2() -> tuple[int, Any, Any, np.ndarray, np.ndarray]:
    """The 1,000-segment cubic (scipy's and ours) and its 10^6 sorted and random times."""
    m = 10**6
    rng = np.random.default_rng(42)
    cs, pw = cases.cubic(1000)
    return m, cs, pw.table, np.linspace(0.0, 1000.0, m), rng.uniform(0.0, 1000.0, m)


def run_cases(tab: Table, repeat: int, quick: bool) -> dict[str, Any]:
    extra: dict[str, Any] = {}
    m, cs, table, sorted_t, random_t = _issue2()
    out = np.empty((1, m))

    # issue 2: 1,000-segment cubic vs PPoly (CubicSpline is a PPoly)
    for name, t in (("sorted", sorted_t), ("random", random_t)):
        a, b = interleaved([partial(evaluate, table, t), partial(cs, t)], repeat)
        tab.add(f"issue-2 cubic, 1,000 segments, 10^6 {name} times", m, a, b)
    (a,) = interleaved([lambda: evaluate(table, sorted_t, out=out)], repeat)
    tab.add("  the same, sorted, into an out= buffer", m, a, None)
    for d in (1, 2):
        a, b = interleaved([partial(evaluate, table, sorted_t, d), partial(cs, sorted_t, d)], repeat)
        tab.add(f"cubic, derivative {d}, 10^6 sorted times", m, a, b)

    # weighted Bezier: the y(x) solve, against scipy's polynomial throughput (sorted)
    bz = cases.bezier(1000).table
    for d in (0, 1, 2):
        a, b = interleaved([partial(evaluate, bz, sorted_t, d), partial(cs, sorted_t)], repeat)
        what = "values" if d == 0 else f"derivative {d}"
        tab.add(f"weighted Bezier, 1,000 segments, 10^6 sorted, {what}", m, a, b, "scipy: cubic values")
    a, b = interleaved([lambda: evaluate(bz, random_t), lambda: cs(random_t)], max(3, repeat // 2))
    tab.add("weighted Bezier, 10^6 random times", m, a, b, "scipy: cubic, random")

    # easing presets (Penner's families, every direction), 100 channels: kernels against the numpy
    # reference (scipy has no easing; its cubic throughput on the same times is the yardstick)
    ez = cases.easing_clip(100, 120, seed=4)
    te = np.linspace(-5.0, 245.0, 20_000)
    ez_table = ez.table
    ts_cubic = np.linspace(0.0, 1000.0, 100 * len(te))
    a, r, b = interleaved([lambda: evaluate(ez_table, te), lambda: evaluate(ez_table, te, fast=False),
                           lambda: cs(ts_cubic)], max(3, repeat // 2))
    tab.add("easing presets, 100 channels x 2x10^4 times", 100 * len(te), a, b,
            f"scipy: cubic values; the numpy reference {100 * len(te) / r / 1e6:.1f} M/s")
    extra["easing"] = {"kernels_M_per_s": 100 * len(te) / a / 1e6, "numpy_M_per_s": 100 * len(te) / r / 1e6}

    # the museum: every canonical and pathological exhibit (cusps, near-vertical handles, tiny
    # spacing, huge times, jumping cycles, easing, dual values) in one clip, over and past its keys
    mus = museum.clip()
    mus_table = mus.table
    tm = np.linspace(-48.0, 96.0, 100_000)
    n_mus = len(mus.names)
    ts_mus = np.linspace(0.0, 1000.0, n_mus * len(tm))
    a, r, b = interleaved([lambda: evaluate(mus_table, tm), lambda: evaluate(mus_table, tm, fast=False),
                           lambda: cs(ts_mus)], max(3, repeat // 2))
    tab.add(f"museum, {n_mus} exhibits x 10^5 times", n_mus * len(tm), a, b,
            f"scipy: cubic values; the numpy reference {n_mus * len(tm) / r / 1e6:.1f} M/s")
    extra["museum"] = {"kernels_M_per_s": n_mus * len(tm) / a / 1e6, "numpy_M_per_s": n_mus * len(tm) / r / 1e6}

    # issue 3: a 100-channel clip at 10^5 times, weighted Bezier channels included
    clip3, splines3 = cases.clip(100, 240, seed=3, bezier_every=2)
    t3 = np.linspace(-10.0, 250.0, 100_000)
    n_bez = int((clip3.table.kinds == 1).sum())  # type: ignore[union-attr]
    a, b = interleaved([lambda: clip3.sample(t3), lambda: [s(t3) for s in splines3]], repeat)
    tab.add("issue-3 clip, 100 channels x 10^5 times", 100 * 100_000, a, b,
            f"{n_bez} of {len(clip3.table.kinds)} segments weighted Bezier")  # type: ignore[union-attr]

    # the 10,000-channel clip, 240 frames, default key modes
    big, splines = cases.clip(10_000, 240, seed=10)
    frames = np.arange(240.0)
    big.sample(frames)
    outb = np.empty((len(big.names), 240))
    kinds = np.bincount(big.table.kinds, minlength=3)  # type: ignore[union-attr]
    a, b, c = interleaved([lambda: big.sample(frames), lambda: big.sample(frames, out=outb),
                           lambda: [s(frames) for s in splines]], repeat)
    note = f"{len(big.table.kinds)} segments ({kinds[0]} poly, {kinds[1]} bezier)"  # type: ignore[union-attr]
    tab.add("10,000 channels x 240 frames, clip.sample(frames)", 2.4e6, a, c, note)
    tab.add("  the same, into an out= buffer", 2.4e6, b, c)
    extra["clip10k_ms"] = {"alloc": a * 1e3, "out": b * 1e3, "scipy_loop": c * 1e3}

    # motion blur: sub-frames
    blur, _ = cases.clip(1000, 240, seed=11)
    a, = interleaved([lambda: blur.sample_frames(0, 240, subframes=8, shutter=0.5)], repeat)
    tab.add("1,000 channels x 241 frames x 8 sub-frames, sample_frames", 1000 * 241 * 8, a, None)

    # scalar calls
    curve = mc.Curve([mc.Key(0, 0), mc.Key(3, 2.0), mc.Key(10, 1), mc.Key(12, -1)])
    wcurve = mc.Curve(cases.weighted_keys(np.array([0.0, 3.0, 10.0, 12.0]), np.array([0.0, 2.0, 1.0, -1.0]),
                                          np.random.default_rng(5)))
    small = cases.cubic(3)[0]
    calls = 20_000 if quick else 100_000
    us_mc = per_call(curve, 3.5, calls, 7)
    us_w = per_call(wcurve, 3.5, calls, 7)
    us_sp = per_call(small, 3.5, calls // 10, 7)
    tab.add("scalar call curve(3.5), polynomial segments", 1, us_mc, us_sp, "scipy: CubicSpline(3.5)")
    tab.add("scalar call curve(3.5), weighted Bezier segments", 1, us_w, us_sp, "scipy: CubicSpline(3.5)")
    extra["scalar_us"] = {"poly": us_mc * 1e6, "bezier": us_w * 1e6, "scipy": us_sp * 1e6}
    return extra


# ------------------------------------------------------------------------------------------------
# costs outside the kernels
# ------------------------------------------------------------------------------------------------


def _py(code: str, env: dict[str, str] | None = None) -> tuple[float, str]:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(SRC) + os.pathsep + e.get("PYTHONPATH", "")
    e.update(env or {})
    t0 = time.perf_counter()
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=e, timeout=900)
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        raise RuntimeError(res.stderr)
    return wall, res.stdout.strip()


def compile_costs(quick: bool) -> dict[str, Any]:
    code = ("import time; t0 = time.perf_counter(); import numba; t1 = time.perf_counter()\n"
            "from motioncurves import _kernels; ok = _kernels.load(); t2 = time.perf_counter()\n"
            "import numpy as np; from motioncurves.piecewise import Piecewise, evaluate\n"
            "p = Piecewise.from_poly(np.linspace(0, 10, 11), np.ones((10, 4)))\n"
            "t3 = time.perf_counter(); evaluate(p.table, np.linspace(0, 10, 1000), fast=True); p(2.5)\n"
            "t4 = time.perf_counter(); print(ok, t1 - t0, t2 - t1, t4 - t3)")
    res: dict[str, Any] = {}
    _, warm = _py(code)
    ok, imp, load, first = warm.split()
    res["warm"] = {"numba_import_s": float(imp), "load_s": float(load), "first_call_s": float(first)}
    if not quick:
        with tempfile.TemporaryDirectory() as tmp:
            _, cold = _py(code, {"NUMBA_CACHE_DIR": tmp})
            ok, imp, load, first = cold.split()
            res["cold"] = {"numba_import_s": float(imp), "compile_s": float(load),
                           "first_call_s": float(first)}
        # the policy on a fresh install: the first large call (10^6 samples, default fast=None)
        # with an empty cache returns after its numpy path while a child process compiles
        with tempfile.TemporaryDirectory() as tmp:
            _, out = _py(POLICY, {"NUMBA_CACHE_DIR": tmp})
            res["policy"] = dict(zip(("first_call_s", "numpy_call_s", "ready_after_s"),
                                     map(float, out.split()), strict=True))
    return res


POLICY = """
import time
t0 = time.perf_counter()
import numpy as np
from motioncurves import _kernels
from motioncurves.piecewise import Piecewise, evaluate
rng = np.random.default_rng(0)
b = np.concatenate([[0.0], np.cumsum(rng.uniform(0.25, 1.75, 1000))])
p = Piecewise.from_poly(b, rng.normal(size=(1000, 4)))
t = np.linspace(b[0], b[-1], 10**6)
t1 = time.perf_counter(); evaluate(p.table, t); first = time.perf_counter() - t1
t1 = time.perf_counter(); evaluate(p.table, t, fast=False); np_s = time.perf_counter() - t1
_kernels.load(timeout=900)
print(first, np_s, time.perf_counter() - t0)
"""


#: issue 17's targets: (label, row case, what, goal); what is "ratio" (vs scipy in the same run) or
#: "ceiling" (fraction of the write ceiling measured in the same run)
TARGETS = [
    ("weighted Bezier at random times vs scipy's cubic at random times", "weighted Bezier, 10^6 random times",
     "ratio", 2.0),
    ("polynomial at random times vs scipy", "issue-2 cubic, 1,000 segments, 10^6 random times", "ratio", 6.0),
    ("weighted Bezier on sorted times vs scipy's cubic", "weighted Bezier, 1,000 segments, 10^6 sorted, values",
     "ratio", 3.0),
    ("sorted polynomial, fraction of the write ceiling", "issue-2 cubic, 1,000 segments, 10^6 sorted times",
     "ceiling", 0.65),
]


def targets(rows: list[dict[str, Any]], comp: dict[str, Any], loads: tuple[float, float]) -> list[dict[str, Any]]:
    """Each target of issue 17 as a ratio to its same-run peer, with the load averages."""
    by = {r["case"].strip(): r for r in rows}
    out = []
    for label, case, what, goal in TARGETS:
        r = by.get(case)
        if r is None:
            continue
        val = r["ratio"] if what == "ratio" else r["ceiling_frac"]
        out.append({"target": label, "value": val, "goal": goal, "what": what, "met": val >= goal})
    pol = comp.get("policy")
    if pol:
        out.append({"target": "first 10^6-sample call, empty cache (s)", "value": pol["first_call_s"],
                    "goal": 2.0, "what": "seconds", "met": pol["first_call_s"] <= 2.0})
    print(f"targets (issue 17; load average {loads[0]:.2f} at the start, {loads[1]:.2f} at the end):")
    for t in out:
        v = f"{t['value']:.2f}x" if t["what"] == "ratio" else (f"{t['value']:.1%}" if t["what"] == "ceiling"
                                                                  else f"{t['value']:.2f} s")
        g = f">= {t['goal']:g}x" if t["what"] == "ratio" else (f">= {t['goal']:.0%}" if t["what"] == "ceiling"
                                                               else f"<= {t['goal']:g} s")
        print(f"  {t['target']:<66} {v:>8}  goal {g:<7} {'met' if t['met'] else 'NOT met'}")
    return out


def startup_costs(repeat: int, quick: bool) -> dict[str, Any]:
    res: dict[str, Any] = {}
    imports = [_py("import motioncurves, sys; print('numba' in sys.modules)") for _ in range(repeat)]
    res["import_motioncurves_s"] = statistics.median(w for w, _ in imports)
    res["numba_imported_by_import"] = imports[0][1] == "True"
    argv = ["motioncurves", "sample", str(EXAMPLE), "--frames", "0:240", "--format", "csv"]
    cli = (f"import sys; sys.argv = {argv!r}\n"
           "import io, contextlib\nfrom motioncurves import cli\nbuf = io.StringIO()\n"
           "with contextlib.redirect_stdout(buf):\n    rc = cli.main(sys.argv[1:])\n"
           "print(rc, 'numba' in sys.modules)")
    runs = [_py(cli) for _ in range(repeat)]
    res["cli_sample_warm_s"] = statistics.median(w for w, _ in runs)
    res["cli_numba_imported"] = runs[0][1].endswith("True")
    exe = [sys.executable, "-m", *argv]
    env = dict(os.environ)
    env["PYTHONPATH"] = str(SRC)
    walls = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(exe, capture_output=True, env=env, check=True, timeout=300)
        walls.append(time.perf_counter() - t0)
    res["cli_process_warm_s"] = statistics.median(walls)
    if not quick:
        with tempfile.TemporaryDirectory() as tmp:
            env2 = dict(env, PYTHONPYCACHEPREFIX=tmp)  # no bytecode caches anywhere: fully cold
            t0 = time.perf_counter()
            subprocess.run(exe, capture_output=True, env=env2, check=True, timeout=300)
            res["cli_process_cold_bytecode_s"] = time.perf_counter() - t0
    # what the time goes to: python itself, numpy, scipy
    res["python_bare_s"] = statistics.median(_py("pass")[0] for _ in range(repeat))
    res["import_numpy_scipy_linalg_s"] = statistics.median(_py("import numpy, scipy.linalg")[0]
                                                           for _ in range(repeat))
    return res


def memory_costs(big: bool) -> dict[str, Any]:
    """tracemalloc peaks (numpy allocations are traced) beyond the output."""
    cs, pw = cases.cubic(1000)
    table = pw.table
    res: dict[str, Any] = {}
    m = 10**7
    t = np.linspace(-100.0, 1100.0, m)
    evaluate(table, t[:10])
    tracemalloc.start()
    out = evaluate(table, t)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    res["1e7_alloc_extra_bytes"] = int(peak - out.nbytes)
    del out
    if big:
        m = 10**8
        t = np.linspace(-100.0, 1100.0, m)
        out = np.empty((1, m))
        tracemalloc.start()
        t0 = time.perf_counter()
        evaluate(table, t, out=out)
        el = time.perf_counter() - t0
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        res["1e8_out_peak_bytes"] = int(peak)
        # the first call writes pages never touched before (on a VM the first touch of 800 MB can
        # cost seconds by itself); the second reuses them
        res["1e8_first_seconds"] = el
        t0 = time.perf_counter()
        evaluate(table, t, out=out)
        el = time.perf_counter() - t0
        res["1e8_again_seconds"] = el
        res["1e8_again_Ms"] = m / el / 1e6
    return res


# ------------------------------------------------------------------------------------------------
# main
# ------------------------------------------------------------------------------------------------


def markdown(rows: list[dict[str, Any]]) -> str:
    lines = ["| case | motioncurves M samples/s | scipy M samples/s | ratio | of write ceiling | "
             "motioncurves time | note |", "|---|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        sp = f"{r['scipy_Ms']:.1f}" if r["scipy_Ms"] is not None else "-"
        ratio = f"{r['ratio']:.2f}x" if r["ratio"] is not None else "-"
        lines.append(f"| {r['case'].strip()} | {r['mc_Ms']:.1f} | {sp} | {ratio} | {r['ceiling_frac']:.1%} | "
                     f"{_fmt_time(r['mc_time_s'])} | {r['note']} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats, no cold compile, no 10^8 run")
    ap.add_argument("--repeat", type=int, default=None, help="repeats per case (default 15, quick 5)")
    ap.add_argument("--markdown", action="store_true", help="also print the table as markdown")
    ap.add_argument("--json", metavar="FILE", help="write all results as JSON")
    ap.add_argument("--kernels", action="store_true",
                    help="only the evaluation rows of issue 17's section 3 and their targets (about a minute)")
    ap.add_argument("--cpu-time", action="store_true",
                    help="one thread, timed by the thread's CPU time (per-core efficiency, robust to load)")
    args = ap.parse_args(argv)
    repeat = args.repeat or (5 if args.quick else 15)
    global CLOCK

    load_start = os.getloadavg()[0]
    t0 = time.perf_counter()
    loaded = _kernels.load()
    load_s = time.perf_counter() - t0
    st = _kernels.stats()
    threads = st["threads"]
    if args.cpu_time:
        CLOCK = time.thread_time
        _kernels._State.threads = threads = 1
    print(f"motioncurves {mc.__version__}, numpy {np.__version__}, python {platform.python_version()}, "
          f"{os.cpu_count()} CPUs, kernels {'loaded' if loaded else 'NOT loaded: ' + str(st['failed'])} "
          f"in {load_s:.2f} s, {threads} threads; load average {os.getloadavg()[0]:.2f}"
          + ("; timed by CPU time of one thread" if args.cpu_time else "; wall-clock times"))
    one, many = ceiling(10**6, repeat, threads)
    fma = numpy_ceiling(10**6, repeat)
    print(f"write-bandwidth ceiling (compiled fill of 10^6 float64): {one:.0f} M samples/s on 1 thread, "
          f"{many:.0f} M on {threads}; numpy out[:] = a * b + c of the same size: {fma:.0f} M samples/s "
          f"(each case's fraction of it: its M/s / {fma:.0f})")
    tab = Table(max(one, many))
    print(f"  {'case':<58} {'mc M/s':>9} {'scipy M/s':>9} {'ratio':>7}  {'ceil':>6}  {'mc time':>9}")
    if args.kernels:
        section3(tab, repeat)
        goals = targets(tab.rows, {}, (load_start, os.getloadavg()[0]))
        if args.markdown:
            print(markdown(tab.rows))
        if args.json:
            Path(args.json).write_text(json.dumps({
                "ceiling_Ms": {"one_thread": one, "threads": many, "n_threads": threads, "numpy_fma": fma},
                "rows": tab.rows, "targets": goals, "loadavg": os.getloadavg()}, indent=2))
        return 0
    extra = run_cases(tab, repeat, args.quick)
    print("compile and load (fresh processes):", flush=True)
    comp = compile_costs(args.quick)
    for k, v in comp.items():
        print(f"  {k}: " + ", ".join(f"{a} {b:.3f} s" for a, b in v.items()))
    print("start-up and CLI (fresh processes):", flush=True)
    start = startup_costs(5 if not args.quick else 3, args.quick)
    for k, v in start.items():
        print(f"  {k}: {v:.3f}" if isinstance(v, float) else f"  {k}: {v}")
    print("memory (tracemalloc):", flush=True)
    mem = memory_costs(big=not args.quick)
    for k, v in mem.items():
        print(f"  {k}: {v:.3f}" if isinstance(v, float) else f"  {k}: {v:,}")
    load_end = os.getloadavg()[0]
    print(f"load average at the end {load_end:.2f}")
    goals = targets(tab.rows, comp, (load_start, load_end))
    from . import bench_load  # loading and compiling whole clips, against json and text parses

    loading = bench_load.run(quick=args.quick)
    print(f"load average after the loading benchmark {os.getloadavg()[0]:.2f}")
    if args.markdown:
        print()
        print(markdown(tab.rows))
    if args.json:
        Path(args.json).write_text(json.dumps({
            "ceiling_Ms": {"one_thread": one, "threads": many, "n_threads": threads, "numpy_fma": fma},
            "rows": tab.rows,
            "extra": extra, "compile": comp, "startup": start, "memory": mem, "load_seconds": load_s,
            "targets": goals, "loading": loading,
            "loadavg": os.getloadavg()}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
