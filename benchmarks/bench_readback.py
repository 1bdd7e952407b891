"""BVH -> glTF's read-back measure, one search against one per grid: ``python -m benchmarks.bench_readback``.

``write_gltf`` of a BVH take measures every joint's rotation against its Euler angles as read, on
three grids each (the whole grid, the keys' range, away from the keys' instants), and refines the
grid peaks of all of them in one ``scipy.optimize.elementwise.find_minimum``
(:func:`motioncurves.measure.refine_many`). This times, in one process and interleaved, the whole
``write_gltf`` (resampling, writing, reading back, measuring) of the CMU take as it is and with
``refine_many`` replaced by a search per problem (what the measure did before: 93 searches for
the take's 31 joints), by CPU time of this thread, and checks that both report the same figures.
Not a unit test: timings depend on the machine (the load average is printed with them).
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from motioncurves import measure
from motioncurves.io.bvh import read_bvh
from motioncurves.io.gltf import write_gltf

ROOT = Path(__file__).resolve().parents[1]
CMU = ROOT / "tests" / "data" / "bvh" / "npybvh_example_cmu.bvh"


def one_search_each(problems: Any, **kw: Any) -> list[Any]:
    """The measure before: a search (``measure.refine``) per problem."""
    return [measure.refine(f, t, e, keep=keep, floor=floor, noise=noise) for f, t, e, keep, floor, noise in problems]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--bvh", type=Path, default=CMU)
    args = ap.parse_args()
    clip = read_bvh(args.bvh)
    batched = measure.refine_many
    times: dict[str, list[float]] = {"one search": [], "a search per grid": []}
    reports: dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeat):
            for name, fn in (("one search", batched), ("a search per grid", one_search_each)):
                measure.refine_many = fn  # type: ignore[assignment]
                try:
                    t0 = time.thread_time()
                    reports[name] = write_gltf(clip, Path(tmp) / "take.glb")
                    times[name].append(time.thread_time() - t0)
                finally:
                    measure.refine_many = batched
    a, b = (reports[k]["animations"] for k in times)
    worst = max(abs(ca["max_error"] - b[n]["channels"][c]["max_error"]) / max(abs(ca["max_error"]), 1e-300)
                for n in a for c, ca in a[n]["channels"].items())
    new, old = (statistics.median(v) for v in times.values())
    load = os.getloadavg()
    print(f"{args.bvh.name} -> .glb, write_gltf CPU s (thread), median of {args.repeat} interleaved, "
          f"load {load[0]:.1f} {load[1]:.1f}")
    print(f"  one search {new:.3f}   a search per grid {old:.3f}   ratio {old / new:.2f}x   "
          f"largest relative difference of a reported max_error {worst:.1e}")


if __name__ == "__main__":
    main()
