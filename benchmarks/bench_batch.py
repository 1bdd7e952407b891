"""Batch throughput: files/s for a plain sequential loop and the Dask batch at 1 and 2 workers.

    python -m benchmarks.bench_batch [--clips 1000] [--bvh 24]

Generates small clips (10 channels x 24 keys of default tangents) and copies of a real BVH take
into a temporary folder, then converts them all (motioncurves JSON -> CSV, BVH -> motioncurves
JSON) three ways in one process: a plain Python loop over the verb, ``run_batch`` on a
LocalCluster with one worker, and with two. Cluster start-up is included in the Dask times (it
is what a user waits for), and reported separately.
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

import motioncurves as mc
from motioncurves import batch
from motioncurves.io.cli import cmd_convert

OPTIONS = {"from_format": None, "to_format": None, "clip": None, "fps": None, "time_unit": None, "interp": None,
           "length_unit": None, "base": None, "tolerance": None, "report": False}
BVH = Path(__file__).resolve().parents[1] / "tests" / "data" / "bvh" / "bvh-python_test_freebvh.bvh"


def make_clips(folder: Path, n: int) -> list[Path]:
    rng = np.random.default_rng(1)
    paths = []
    for i in range(n):
        chans = {}
        for c in range(10):
            t = np.cumsum(rng.uniform(1, 6, 24))
            v = np.cumsum(rng.normal(size=24))
            chans[f"obj{i}.ch{c}"] = mc.Curve([mc.Key(a, b) for a, b in zip(t, v, strict=True)])
        p = folder / f"clip_{i:04d}.json"
        mc.Clip(chans).save(p)
        paths.append(p)
    return paths


def run(label: str, jobs: list[batch.Job], workers: int | None) -> tuple[float, float]:
    start = time.perf_counter()
    if workers is None:
        results = [batch.run_job(cmd_convert, OPTIONS, j) for j in jobs]
    else:
        results = batch.run_batch("convert", cmd_convert, OPTIONS, jobs, workers=workers).results
    dt = time.perf_counter() - start
    bad = [r for r in results if r.status != "ok"]
    assert not bad, bad[:3]
    return len(jobs) / dt, dt


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clips", type=int, default=1000)
    ap.add_argument("--bvh", type=int, default=24)
    args = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="mc-bench-batch-"))
    try:
        clips = make_clips(tmp / "clips", args.clips) if (tmp / "clips").mkdir() is None else []
        (tmp / "bvh").mkdir()
        takes = []
        for i in range(args.bvh):
            p = tmp / "bvh" / f"take_{i:03d}.bvh"
            shutil.copyfile(BVH, p)
            takes.append(p)
        cases = [("generated clips -> csv", clips, ".csv"), ("BVH takes -> json", takes, ".json")]
        from dask.distributed import LocalCluster

        t0 = time.perf_counter()
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                     dashboard_address="127.0.0.1:0").close()
        startup = time.perf_counter() - t0
        print(f"LocalCluster start-up + shutdown (2 workers): {startup:.2f} s (included below)")
        print(f"{'case':<26} {'files':>6} {'sequential':>14} {'dask 1 worker':>14} {'dask 2 workers':>15}")
        for label, inputs, ext in cases:
            row = []
            for mode, workers in (("seq", None), ("d1", 1), ("d2", 2)):
                out = tmp / f"out-{mode}-{ext[1:]}"
                out.mkdir()
                jobs = batch.jobs_for(inputs, out, ext=ext)
                rate, _ = run(label, jobs, workers)
                row.append(rate)
            print(f"{label:<26} {len(inputs):>6} {row[0]:>10.1f} f/s {row[1]:>10.1f} f/s {row[2]:>11.1f} f/s"
                  f"   (2 workers vs loop: {row[2] / row[0]:.2f}x)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
