"""Batch throughput: files/s for a plain sequential loop and the Dask batch at 1 and 2 workers.

    python -m benchmarks.bench_batch [--clips 1000] [--bvh 24] [--counts]

Generates small clips (10 channels x 24 keys of default tangents) and copies of a real BVH take
into a temporary folder, then converts them all (motioncurves JSON -> CSV, BVH -> motioncurves
JSON) three ways in one process: a plain Python loop over the verb, ``run_batch`` on a
LocalCluster with one worker, and with two. Cluster start-up is included in the Dask times (it
is what a user waits for), and reported separately.

``--counts`` instead times the summary's key counts: the sequential loop as it runs (each job counts
``keys_in``/``keys_out`` from the clips its verb read and wrote) beside the same loop reading every
input and output once more to count them (what a job did before), interleaved, in wall-clock and
CPU time, with the load average.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

import motioncurves as mc
from motioncurves import batch
from motioncurves.io.cli import cmd_convert


def _convert_options() -> dict[str, object]:
    """``convert``'s options as its command line gives them by default (as ``batch.dispatch`` passes them)."""
    from motioncurves.cli import build_parser

    args = build_parser().parse_args(["convert", "IN", "OUT"])
    return {k: v for k, v in vars(args).items() if k not in ("paths", "func")}


OPTIONS = _convert_options()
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


def rereading(job: batch.Job) -> batch.Result:
    """A job as it ran before: its result, then every input and output read once more to count keys."""
    res = batch.run_job(cmd_convert, OPTIONS, job)
    res.keys_in = batch._count_keys(job.input)
    res.keys_out = batch._count_keys(job.output)
    return res


def counts_case(tmp: Path, cases: list[tuple[str, list[Path], str]], repeat: int) -> None:
    print(f"summary key counts, sequential loop; load average {os.getloadavg()[0]:.2f}")
    print(f"{'case':<26} {'files':>6} {'counted from the job':>22} {'re-reading (before)':>22}  ratio (wall, CPU)")
    for label, inputs, ext in cases:
        times: dict[str, list[tuple[float, float]]] = {"now": [], "before": []}
        for r in range(repeat):
            for mode in ("now", "before"):
                out = tmp / f"counts-{mode}-{r}-{ext[1:]}"
                out.mkdir()
                jobs = batch.jobs_for(inputs, out, ext=ext)
                w0, c0 = time.perf_counter(), time.process_time()
                results = [batch.run_job(cmd_convert, OPTIONS, j) if mode == "now" else rereading(j) for j in jobs]
                times[mode].append((time.perf_counter() - w0, time.process_time() - c0))
                assert all(r.status == "ok" for r in results), [r for r in results if r.status != "ok"][:3]
                shutil.rmtree(out)
        now = [statistics.median(x) for x in zip(*times["now"], strict=True)]
        before = [statistics.median(x) for x in zip(*times["before"], strict=True)]
        print(f"{label:<26} {len(inputs):>6} {now[0]:>9.2f} s ({now[1]:6.2f} CPU) "
              f"{before[0]:>9.2f} s ({before[1]:6.2f} CPU)  {before[0] / now[0]:.2f}x, {before[1] / now[1]:.2f}x")
    print(f"load average at the end {os.getloadavg()[0]:.2f}")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clips", type=int, default=1000)
    ap.add_argument("--bvh", type=int, default=24)
    ap.add_argument("--counts", action="store_true", help="only the summary's key counts, before and now")
    ap.add_argument("--repeat", type=int, default=3, help="--counts: repeats (medians)")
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
        if args.counts:
            counts_case(tmp, cases, args.repeat)
            return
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
