"""Fitting benchmark on real motion capture: ``python -m benchmarks.bench_fit [--json OUT] [--quick]``.

The 8.9 s, 120 fps, 72-channel walk (PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh, read with the BVH
interchange reader) is fitted through the command line (start-up included), then repeated to a
60-second take (7200 frames, the loop seams included) which is fitted to 0.5% of each channel's
value range. Per channel it reports key counts, max and RMS error, beside

* ``lsq-bspline@same``: :func:`scipy.interpolate.make_lsq_spline` (C2 cubic) with as many
  uniformly placed breakpoints as the fit has keys: the error at the same key budget;
* ``lsq-bspline adaptive``: the same C2 least-squares B-splines with the fit's knot placement
  (top-down insertion until every sample is within tolerance): the keys C2 needs;
* ``smoothing-spline``: :func:`scipy.interpolate.make_smoothing_spline` (lambda by GCV), a
  knot at every sample (on the 8.9 s walk: GCV on the 60 s take takes minutes);

and the fit without its bottom-up pass (``insertion only``). Not a unit test: timings depend on
the machine.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
WALK = ROOT.parent / "shared" / "data" / "external" / "bvh" / "PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh"
SECONDS = 60.0
REL = 0.005


def _src_path() -> None:
    src = str(ROOT / "src")
    if src not in sys.path:
        sys.path.insert(0, src)


def load_walk() -> tuple[list[str], np.ndarray, float]:
    """Channel names, samples (C, N) at every frame, fps: read with mc.io.read_any."""
    _src_path()
    import motioncurves as mc

    clip = mc.io.read_any(WALK)
    n = max(len(clip.channels[c].keys) for c in clip.channels)
    frames = np.arange(n, dtype=float)
    return list(clip.names), clip.sample(clip.frames_to_times(frames)), float(clip.fps)


def cli_fit_seconds(path: Path, reps: int = 3) -> tuple[float, str]:
    """Wall time of ``motioncurves fit WALK OUT --max-error 0.5%`` in a fresh interpreter (best of reps)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    best = float("inf")
    err = ""
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "walk_fit.json"
        for _ in range(reps):
            t0 = time.perf_counter()
            r = subprocess.run([sys.executable, "-m", "motioncurves.cli", "fit", str(path), str(out),
                                "--max-error", "0.5%"], env=env, capture_output=True, text=True)
            best = min(best, time.perf_counter() - t0)
            err = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
            if r.returncode != 0:
                raise RuntimeError(f"the CLI fit failed: {r.stderr}")
    return best, err


def errors(fit: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    e = np.abs(fit - y)
    return float(e.max()), float(np.sqrt(np.mean(e * e)))


def lsq_uniform(t: np.ndarray, y: np.ndarray, n_breaks: int) -> np.ndarray:
    from scipy.interpolate import make_lsq_spline

    k = 3
    n_breaks = max(2, min(n_breaks, len(t) // 2))
    inner = np.linspace(t[0], t[-1], n_breaks)[1:-1]
    knots = np.concatenate([[t[0]] * (k + 1), inner, [t[-1]] * (k + 1)])
    return np.asarray(make_lsq_spline(t, y, knots, k=k)(t))


def lsq_adaptive(t: np.ndarray, y: np.ndarray, tol: float, grid: int = 32) -> tuple[int, np.ndarray]:
    """C2 least-squares cubic B-spline with top-down knot insertion (midpoints of intervals out of
    tolerance) until every sample is within ``tol``; returns (breakpoints, fitted)."""
    from scipy.interpolate import make_lsq_spline

    k = 3
    n = len(t)
    idx = np.unique(np.concatenate([np.arange(0, n, grid), [n - 1]]))
    for _ in range(200):
        # interior knots half a sample after their sample: never on a data point
        inner = 0.5 * (t[idx[1:-1]] + t[idx[1:-1] + 1])
        knots = np.concatenate([[t[0]] * (k + 1), inner, [t[-1]] * (k + 1)])
        try:
            f = np.asarray(make_lsq_spline(t, y, knots, k=k)(t))
        except (np.linalg.LinAlgError, ValueError):
            # Schoenberg-Whitney fails on too-dense knots: every sample a breakpoint is exact
            return n, y.copy()
        e = np.abs(f - y)
        seg = np.clip(np.searchsorted(idx, np.arange(n), side="right") - 1, 0, len(idx) - 2)
        worst = np.zeros(len(idx) - 1)
        np.maximum.at(worst, seg, np.where(np.isfinite(e), e, np.inf))
        out = ~(worst <= tol)  # NaN (an ill-conditioned fit) counts as out of tolerance
        if not out.any():
            return len(idx), f
        # an interval between two samples out of tolerance: split its neighbours instead
        tight = np.flatnonzero(out & (np.diff(idx) < 2))
        near = np.zeros(len(out), bool)
        near[np.clip(np.concatenate([tight - 1, tight + 1]), 0, len(out) - 1)] = True
        bad = np.flatnonzero((out | near) & (np.diff(idx) >= 2))
        if not len(bad):
            return n, y.copy()
        idx = np.unique(np.concatenate([idx, (idx[bad] + idx[bad + 1]) // 2]))
    return len(idx), f


def smoothing_spline(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    from scipy.interpolate import make_smoothing_spline

    return np.asarray(make_smoothing_spline(t, y)(t))


def bench(quick: bool = False) -> dict[str, Any]:
    _src_path()
    from motioncurves import fit as F

    names, walk, fps = load_walk()
    C, n_walk = walk.shape
    result: dict[str, Any] = {"source": WALK.name, "channels": C, "walk_frames": n_walk, "fps": fps,
                              "tolerance": f"{REL:.1%} of each channel's value range"}
    # 1. the walk through the CLI, start-up included
    cli_s, cli_line = cli_fit_seconds(WALK, reps=1 if quick else 3)
    result["cli_walk_seconds"] = cli_s
    result["cli_walk_summary"] = cli_line
    # 2. the 60-second take
    n = int(round(SECONDS * fps))
    reps = int(np.ceil(n / n_walk))
    take = np.tile(walk, reps)[:, :n]
    t = np.arange(n) / fps
    tol = REL * np.ptp(take, axis=1)
    runs = 1 if quick else 3
    best = float("inf")
    for _ in range(runs):
        t0 = time.perf_counter()
        curves, stats = F.fit_arrays(t, take, tol, names=names)
        best = min(best, time.perf_counter() - t0)
    t0 = time.perf_counter()
    _, stats_ins = F.fit_arrays(t, take, tol, names=names, prune=False)
    ins_s = time.perf_counter() - t0
    # the fit on a clip, end to end (sampling the clip's linear channels included)
    import motioncurves as mc

    clip = mc.Clip({nm: mc.Curve([mc.Key(float(a), float(b), interp="linear", tangent="vector")
                                  for a, b in zip(np.arange(n, dtype=float), row, strict=True)])
                    for nm, row in zip(names, take, strict=True)}, fps=fps)
    t0 = time.perf_counter()
    _, clip_stats = F.fit_clip(clip, f"{REL * 100:g}%")
    clip_s = time.perf_counter() - t0
    rows = []
    tot = {"fit": 0, "insertion only": 0, "lsq adaptive": 0}
    lsq_time = sm_time = ad_time = 0.0
    for c in range(C):
        y = take[c]
        s = stats[c]
        fitted = np.asarray(curves[c](t))
        row: dict[str, Any] = {"name": names[c], "range": float(np.ptp(y)), "tolerance": float(tol[c]),
                               "keys": s.keys, "max": errors(fitted, y)[0], "rms": errors(fitted, y)[1],
                               "steps": s.steps, "corners": s.corners,
                               "keys_insertion_only": stats_ins[c].keys}
        tot["fit"] += s.keys
        tot["insertion only"] += stats_ins[c].keys
        if np.ptp(y) == 0:
            row.update(lsq_same=(0.0, 0.0), lsq_adaptive_keys=1, smoothing=(0.0, 0.0))
            tot["lsq adaptive"] += 1
            rows.append(row)
            continue
        a = time.perf_counter()
        row["lsq_same"] = errors(lsq_uniform(t, y, s.keys), y)
        lsq_time += time.perf_counter() - a
        if not quick:
            a = time.perf_counter()
            nb, fa = lsq_adaptive(t, y, float(tol[c]))
            ad_time += time.perf_counter() - a
            row["lsq_adaptive_keys"] = nb
            row["lsq_adaptive"] = errors(fa, y)
            tot["lsq adaptive"] += nb
            # the smoothing spline on the 8.9 s walk itself (GCV on 7200 samples takes minutes)
            yw, tw = walk[c], np.arange(n_walk) / fps
            a = time.perf_counter()
            row["smoothing"] = errors(smoothing_spline(tw, yw), yw)
            sm_time += time.perf_counter() - a
            row["smoothing_tolerance"] = float(REL * np.ptp(yw))
        rows.append(row)
    samples = take.size
    result.update({
        "take_frames": n, "take_seconds": n / fps, "samples": samples,
        "fit_seconds": best, "fit_clip_seconds": clip_s, "insertion_only_seconds": ins_s,
        "keys": tot["fit"], "keys_fraction": tot["fit"] / samples,
        "keys_insertion_only": tot["insertion only"],
        "keys_insertion_only_fraction": tot["insertion only"] / samples,
        "lsq_same_seconds": lsq_time,
        "max_error_over_tolerance": max(r["max"] / r["tolerance"] for r in rows if r["tolerance"] > 0),
        "constant_channels_exact": all(r["max"] == 0.0 for r in rows if r["range"] == 0),
        "clip_fit_keys": sum(s.keys for s in clip_stats),
        "channels_detail": rows,
    })
    # the walk itself, without loop seams: the fit against the adaptive C2 B-spline
    tw = np.arange(n_walk) / fps
    tol_w = REL * np.ptp(walk, axis=1)
    _, stats_w = F.fit_arrays(tw, walk, tol_w, names=names)
    result["walk_keys_fraction"] = sum(s.keys for s in stats_w) / walk.size
    if not quick:
        result.update({"lsq_adaptive_keys": tot["lsq adaptive"],
                       "lsq_adaptive_fraction": tot["lsq adaptive"] / samples,
                       "lsq_adaptive_seconds": ad_time, "smoothing_spline_seconds": sm_time})
        nb_w = sum(lsq_adaptive(tw, walk[c], float(tol_w[c]))[0] if tol_w[c] > 0 else 1 for c in range(C))
        result["lsq_adaptive_walk_fraction"] = nb_w / walk.size
    return result


def report(r: dict[str, Any]) -> str:
    lines = [f"{r['source']}: {r['channels']} channels, {r['walk_frames']} frames at {r['fps']:g} fps",
             f"CLI fit of the walk (start-up included, best of runs): {r['cli_walk_seconds']:.2f} s",
             f"  {r['cli_walk_summary']}",
             f"60 s take: {r['take_frames']} frames x {r['channels']} channels = {r['samples']} samples, "
             f"tolerance {r['tolerance']}",
             f"  fit (samples -> keyed curves):      {r['fit_seconds']:.2f} s, {r['keys']} keys "
             f"({r['keys_fraction']:.2%} of the samples), "
             f"largest error {r['max_error_over_tolerance']:.4f} of "
             f"the tolerance, constant channels exact: {r['constant_channels_exact']}",
             f"  fit_clip (sampling the clip too):   {r['fit_clip_seconds']:.2f} s, "
             f"{r['clip_fit_keys']} keys",
             f"  insertion only (no bottom-up pass): {r['insertion_only_seconds']:.2f} s, "
             f"{r['keys_insertion_only']} "
             f"keys ({r['keys_insertion_only_fraction']:.2%})"]
    lines.append(f"the walk alone (no loop seams): fit {r['walk_keys_fraction']:.2%} of the samples as keys"
                 + (", C2 least-squares B-spline with the same placement "
                    f"{r['lsq_adaptive_walk_fraction']:.2%}" if "lsq_adaptive_walk_fraction" in r else ""))
    if "lsq_adaptive_keys" in r:
        lines.append(f"  lsq C2 B-spline, same placement:    {r['lsq_adaptive_seconds']:.2f} s, "
                     f"{r['lsq_adaptive_keys']} breakpoints ({r['lsq_adaptive_fraction']:.2%})")
        lines.append("  scipy smoothing spline (GCV), on the 8.9 s walk: "
                     f"{r['smoothing_spline_seconds']:.2f} s, a knot per sample")
    lines.append("")
    head = (f"{'channel':<26}{'range':>9}{'keys':>6}{'max':>9}{'rms':>9} | {'lsq@same max':>12}{'rms':>9} | "
            f"{'lsq adapt':>9} | {'smooth max':>10}{'rms':>9}")
    lines.append(head)
    lines.append("-" * len(head))
    for row in r["channels_detail"]:
        ls = row.get("lsq_same", (np.nan, np.nan))
        sm = row.get("smoothing", (np.nan, np.nan))
        ad = row.get("lsq_adaptive_keys", "")
        lines.append(f"{row['name'][:25]:<26}{row['range']:>9.3g}{row['keys']:>6}"
                     f"{row['max']:>9.3g}{row['rms']:>9.3g} | "
                     f"{ls[0]:>12.3g}{ls[1]:>9.3g} | {ad!s:>9} | {sm[0]:>10.3g}{sm[1]:>9.3g}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--json", help="also write the results as JSON to this file")
    p.add_argument("--quick", action="store_true",
                   help="one run, no adaptive B-spline or smoothing baselines")
    args = p.parse_args(argv)
    if not WALK.exists():
        print(f"the walk is missing: {WALK}", file=sys.stderr)
        return 1
    r = bench(quick=args.quick)
    print(report(r))
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1, default=float))
    return 0


if __name__ == "__main__":
    sys.exit(main())
