"""The cost of refining the measure's peaks: ``python -m benchmarks.bench_measure [--json OUT]``.

:func:`motioncurves.measure.deviation` evaluates both channels on the grid of
:func:`~motioncurves.measure.dense_times` and then refines every grid peak that matters by a bounded
search between its neighbours (:func:`~motioncurves.measure.refine`). This compares, in one process
and interleaved, the grid alone (the measure before the refinement: ``max |a - b|`` on the same grid)
with the refined measure, by CPU time, on

* every museum exhibit against a perturbed copy (keys moved by 1e-3 of their range, tangents
  resolved again): small channels, where fixed costs dominate;
* a keyed channel of 2,000 random Bezier keys against its ``auto`` re-tangented copy;
* a fit's report (:func:`motioncurves.fit.fit_clip` measures every channel it fits): the CMU
  BVH take's 96 channels, whose measure refines all channels in one vectorised search.

It prints the CPU seconds of each, their ratio and how much the refinement raised the figure (the
grid's under-report). Not a unit test: timings depend on the machine (report the load average).
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path
from typing import Any

import numpy as np

import motioncurves as mc
from motioncurves import measure, museum

ROOT = Path(__file__).resolve().parents[1]
CMU = ROOT / "tests" / "data" / "bvh" / "npybvh_example_cmu.bvh"


def grid_only(a: Any, b: Any) -> float:
    """The measure without refinement: the largest difference on the grid itself."""
    t = measure.dense_times(a, b)
    return float(np.max(np.abs(np.asarray(a(t), float).ravel() - np.asarray(b(t), float).ravel())))


def perturbed(c: mc.Curve, rng: np.random.Generator) -> mc.Curve:
    vals = np.array([k.v for k in c.keys], float)
    span = float(np.ptp(vals)) or 1.0
    return c.replace(keys=tuple(k.replace(v=k.v + 1e-3 * span * float(rng.normal())) for k in c.keys))


def cpu(fn: Any, repeat: int) -> tuple[float, Any]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.process_time()
        out = fn()
        best = min(best, time.process_time() - t0)
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="OUT")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    rng = np.random.default_rng(15)
    pairs = []
    for name in museum.exhibits():
        c = museum.get(name)
        if isinstance(c, mc.Curve) and len(c.keys) >= 2:
            try:
                pairs.append((name, c, perturbed(c, rng)))
            except (ValueError, mc.FormatError):
                continue
    t = np.cumsum(rng.uniform(0.5, 2.0, 2000))
    big = mc.Curve([mc.Key(float(x), float(y), interp="bezier", tangent="auto_clamped")
                    for x, y in zip(t, np.cumsum(rng.normal(size=len(t))), strict=True)])
    rows: list[dict[str, Any]] = []

    def row(case: str, old: Any, new: Any) -> None:
        (c_old, v_old), (c_new, v_new) = cpu(old, args.repeat), cpu(new, args.repeat)
        o, n = np.atleast_1d(np.asarray(v_old, float)), np.atleast_1d(np.asarray(v_new, float))
        up = [(y - x) / x for x, y in zip(o, n, strict=True) if x > 0]
        rows.append({"case": case, "grid_cpu_s": c_old, "refined_cpu_s": c_new, "ratio": c_new / c_old,
                     "grid_value": float(o.max()), "refined_value": float(n.max()),
                     "raised_by": max(up, default=0.0), "below_grid": int(np.sum(n < o * (1 - 1e-12)))})

    row(f"museum ({len(pairs)} exhibits)", lambda: [grid_only(a, b) for _, a, b in pairs],
        lambda: [measure.deviation(a, b).value for _, a, b in pairs])
    big2 = big.replace(keys=tuple(k.replace(tangent="auto") for k in big.keys))
    row("2,000 Bezier keys", lambda: grid_only(big, big2), lambda: measure.deviation(big, big2).value)
    if CMU.exists():
        from motioncurves import fit

        clip = mc.io.read_any(CMU)
        out, _ = fit.fit_clip(clip, "0.5%")
        refs = [clip.channels[n] for n in clip.names]
        outs = [out.channels[n] for n in clip.names]
        import motioncurves.measure as M

        def fit_measure(refined: bool) -> float:
            if refined:
                return max(x[0] for x in fit._measure_all(refs, outs))
            saved = M.refine_rows
            try:  # the grid alone: the same code with the refinement switched off
                M.refine_rows = lambda *a, **k: (np.zeros(0, np.int64), np.zeros(0), np.zeros(0))
                return max(x[0] for x in fit._measure_all(refs, outs))
            finally:
                M.refine_rows = saved

        row(f"fit measure, CMU take ({len(refs)} channels)", lambda: fit_measure(False), lambda: fit_measure(True))
    load = open("/proc/loadavg").read().split()[:3] if os.path.exists("/proc/loadavg") else []
    print(f"load average {' '.join(load)}")
    print(f"{'case':42s} {'grid CPU s':>11s} {'refined CPU s':>14s} {'ratio':>6s} {'raised by (max)':>16s}")
    for r in rows:
        print(f"{r['case']:42s} {r['grid_cpu_s']:11.4f} {r['refined_cpu_s']:14.4f} {r['ratio']:6.2f} "
              f"{100 * r['raised_by']:15.3f}%")
    if args.json:
        Path(args.json).write_text(json.dumps({"load": load, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
