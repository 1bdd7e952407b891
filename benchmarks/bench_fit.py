"""Fitting benchmark on real motion capture: ``python -m benchmarks.bench_fit [--json OUT] [--quick]``.

Each of the four BVH takes of ``../shared/data/external/bvh`` (copies in ``tests/data/bvh``) is fitted
through the command line (``motioncurves fit TAKE OUT --max-error 0.5%``, start-up included, in a fresh
interpreter) and read back as a user would (the BVH reader for the input, ``motioncurves.load`` for
the fit). Per take it reports

* the keys kept, as a count and a share of the samples (targets: <= 10 % for the walk, <= 25 % for
  the others);
* the worst error on the 1/8-frame grid and on the grid of :func:`motioncurves.measure.dense_times`
  (every key of both curves, 8 points per interval, one-sided limits, two periods of each
  extrapolation), as a share of the channel's value range (target: <= 0.5 % on both);
* the command line's wall and CPU time (targets: < 5 s for the walk, < 10 s for the others), with the
  load average beside them (the machine is shared: CPU time is the steadier figure), and beside it
  ``motioncurves simplify`` of the same take at the same tolerance (its CPU time over fit's);

and the keys with broken (``free``) tangents; then, for the walk, the motion report's flags
(``motioncurves report``) on the raw take and on the fit, and for the walk and the CMU take by kind,
also with the fit sampled at the frames and read as the raw take is (:func:`flags_by_method`),
and, without ``--quick``, the walk repeated to a 60-second take (7200 frames, the loop seams
included) fitted in process, beside least-squares C2 cubic B-splines
(:func:`scipy.interpolate.make_lsq_spline`): with as many uniformly placed breakpoints as the fit has
keys (their worst error on the 1/8-frame grid at the same budget), and with breakpoints inserted
top-down until that error is within the tolerance (the breakpoints C2 needs). Not a unit test:
timings depend on the machine.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
EXTERNAL = ROOT.parent / "shared" / "data" / "external" / "bvh"
LOCAL = ROOT / "tests" / "data" / "bvh"
TAKES = {  # take -> (largest share of samples as keys, CLI seconds)
    "PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh": (0.10, 5.0),
    "npybvh_example_cmu.bvh": (0.25, 10.0),
    "bvh-python_test_mocapbank.bvh": (0.25, 10.0),
    "bvh-python_test_freebvh.bvh": (0.25, 10.0),
}
WALK = "PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh"
CMU = "npybvh_example_cmu.bvh"
REL = 0.005
SECONDS = 60.0


def _src_path() -> None:
    src = str(ROOT / "src")
    if src not in sys.path:
        sys.path.insert(0, src)


def take_path(name: str) -> Path:
    p = EXTERNAL / name
    return p if p.exists() else LOCAL / name


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    return env


def cli(args: list[str]) -> tuple[float, float, subprocess.CompletedProcess[str]]:
    """(wall seconds, CPU seconds of the child, the finished process) of ``motioncurves ARGS``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "motioncurves.cli", *args], env=_env(), capture_output=True,
                       text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if r.returncode != 0:
        raise RuntimeError(f"motioncurves {' '.join(args)} failed: {r.stderr}")
    return wall, cpu, r


def eighth_grid(times: np.ndarray) -> np.ndarray:
    return np.concatenate([(times[:-1, None] + np.diff(times)[:, None] * (np.arange(8) / 8.0)[None, :]).ravel(),
                           times[-1:]])


def worst_errors(src: Any, fitted: Any) -> dict[str, Any]:
    """The worst error of every channel on the 1/8-frame grid and on the measure's grid, as a share
    of the channel's value range."""
    from motioncurves.measure import deviation

    out: dict[str, Any] = {"eighth": (0.0, "", 0.0), "measure": (0.0, "", 0.0)}
    for n in src.names:
        a, b = src.channels[n], fitted.channels[n]
        rng = float(np.ptp(a.values))
        if rng == 0:
            continue
        g = eighth_grid(a.times)
        e = np.abs(np.asarray(a(g)) - np.asarray(b(g)))
        i = int(np.argmax(e))
        if e[i] / rng > out["eighth"][0]:
            out["eighth"] = (float(e[i] / rng), n, float(g[i]))
        d = deviation(a, b)
        if d.value / rng > out["measure"][0]:
            out["measure"] = (float(d.value / rng), n, float(d.at))
    return out


def bench_take(name: str, reps: int, tmp: Path) -> dict[str, Any]:
    import motioncurves as mc

    path = take_path(name)
    out = tmp / (Path(name).stem + "_fit.json")
    best: tuple[float, float] | None = None
    summary = ""
    for _ in range(reps):
        wall, cpu, r = cli(["fit", str(path), str(out), "--max-error", f"{REL * 100:g}%"])
        if best is None or wall < best[0]:
            best = (wall, cpu)
        summary = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
    assert best is not None
    # simplify of the same take at the same tolerance, beside it (its CPU over fit's)
    s_wall, s_cpu, _ = cli(["simplify", str(path), str(tmp / "simplified.json"), "--max-error", f"{REL * 100:g}%"])
    simplified = mc.load(tmp / "simplified.json")
    src, fitted = mc.io.read_any(path), mc.load(out)
    samples = sum(len(src.channels[n].keys) for n in src.names)
    keys = sum(len(fitted.channels[n].keys) for n in fitted.names)
    broken = sum(sum(1 for k in fitted.channels[n].keys if k.interp == "bezier" and k.tangent[0] == "free")
                 for n in fitted.names)
    err = worst_errors(src, fitted)
    share, seconds = TAKES[name]
    return {"take": name, "channels": len(src.names), "frames": len(src.channels[src.names[0]].keys),
            "fps": src.fps, "samples": samples, "keys": keys, "keys_fraction": keys / samples,
            "broken_tangents": broken,
            "worst_eighth": err["eighth"], "worst_measure": err["measure"],
            "cli_wall_seconds": best[0], "cli_cpu_seconds": best[1], "cli_summary": summary,
            "simplify_cpu_seconds": s_cpu, "simplify_wall_seconds": s_wall,
            "simplify_keys": sum(len(simplified.channels[n].keys) for n in simplified.names),
            "targets": {"keys_fraction": share, "error": REL, "cli_seconds": seconds},
            "fit_path": str(out)}


def report_flags(path: Path) -> dict[str, int]:
    _, _, r = cli(["report", str(path), "--format", "json"])
    return dict(json.loads(r.stdout)["summary"])


def flags_by_method(raw_path: Path, fit_path: Path) -> dict[str, Any]:
    """The motion report of the fit read the way the raw take is read: sampled at the take's
    frames (a linear key a frame), so its derivatives and kinks come from the frame samples as the
    raw take's do (Savitzky-Golay, kinks ten robust sigma above the channel's typical change of
    step) instead of from the exact segments (third derivative of each cubic, every broken tangent
    against the median jump of a mostly smooth curve). Per kind (discontinuities by what jumps),
    for the raw take, the fit and the fit sampled; and for each velocity kink flagged on the
    sampled fit, the raw take's own change of step at that frame over the fit's (whether the
    performer's samples kink there too)."""
    import collections

    import motioncurves as mc
    from motioncurves.report import motion_report

    raw, fit = mc.io.read_any(raw_path), mc.load(fit_path)
    t = raw.channels[raw.names[0]].times
    Y = fit.sample(t)
    sampled = mc.Clip({n: mc.Curve([mc.Key(float(a), float(b), interp="linear") for a, b in zip(t, Y[i], strict=True)])
                       for i, n in enumerate(fit.names)}, fps=fit.fps, time_unit=fit.time_unit)

    def kinds(rep: Any) -> dict[str, int]:
        c: collections.Counter[str] = collections.Counter()
        for f in rep.flags:
            c[f.kind + (" (" + f.detail.split(" jumps")[0] + ")" if f.kind == "discontinuity" else "")] += 1
        return dict(sorted(c.items()))

    rep_s = motion_report(sampled)
    ratios = []
    for f in rep_s.flags:
        if f.kind == "discontinuity" and f.detail.startswith("velocity"):
            y = raw.channels[f.channel].values
            m = int(np.searchsorted(t, f.peak_t))
            if 0 < m < len(y) - 1 and f.peak != 0:
                ratios.append((y[m + 1] - 2 * y[m] + y[m - 1]) / (t[m] - t[m - 1]) * raw.fps / f.peak)
    r = np.array(ratios) if ratios else np.zeros(1)
    return {"raw": kinds(motion_report(raw)), "fit": kinds(motion_report(fit)), "fit_sampled": kinds(rep_s),
            "sampled_kinks_raw_over_fit_median": float(np.median(r)),
            "sampled_kinks_raw_at_least_half": float(np.mean(r >= 0.5))}


# -------------------------------------------------------------------------------------------------
# the 60-second take and the least-squares B-spline baselines
# -------------------------------------------------------------------------------------------------


def lsq_uniform(t: np.ndarray, y: np.ndarray, n_breaks: int, grid: np.ndarray) -> np.ndarray:
    from scipy.interpolate import make_lsq_spline

    k = 3
    n_breaks = max(2, min(n_breaks, len(t) // 2))
    inner = np.linspace(t[0], t[-1], n_breaks)[1:-1]
    knots = np.concatenate([[t[0]] * (k + 1), inner, [t[-1]] * (k + 1)])
    return np.asarray(make_lsq_spline(t, y, knots, k=k)(grid))


def lsq_adaptive(t: np.ndarray, y: np.ndarray, tol: float, grid: np.ndarray, base: int = 32) -> int:
    """Breakpoints of a C2 least-squares cubic B-spline with top-down insertion (midpoints of
    intervals out of tolerance on the 1/8-sample grid against the samples' polyline) until it is
    within ``tol`` there; a breakpoint at every sample when Schoenberg-Whitney fails first."""
    from scipy.interpolate import make_lsq_spline

    k = 3
    n = len(t)
    lin = np.interp(grid, t, y)
    idx = np.unique(np.concatenate([np.arange(0, n, base), [n - 1]]))
    for _ in range(200):
        inner = 0.5 * (t[idx[1:-1]] + t[idx[1:-1] + 1])  # never on a sample
        knots = np.concatenate([[t[0]] * (k + 1), inner, [t[-1]] * (k + 1)])
        try:
            f = np.asarray(make_lsq_spline(t, y, knots, k=k)(grid))
        except (np.linalg.LinAlgError, ValueError):
            return n
        e = np.abs(f - lin)
        seg = np.clip(np.searchsorted(t[idx], grid, side="right") - 1, 0, len(idx) - 2)
        worst = np.zeros(len(idx) - 1)
        np.maximum.at(worst, seg, np.where(np.isfinite(e), e, np.inf))
        out = ~(worst <= tol)
        if not out.any():
            return len(idx)
        tight = np.flatnonzero(out & (np.diff(idx) < 2))
        near = np.zeros(len(out), bool)
        near[np.clip(np.concatenate([tight - 1, tight + 1]), 0, len(out) - 1)] = True
        bad = np.flatnonzero((out | near) & (np.diff(idx) >= 2))
        if not len(bad):
            return n
        idx = np.unique(np.concatenate([idx, (idx[bad] + idx[bad + 1]) // 2]))
    return len(idx)


def bench_long_take() -> dict[str, Any]:
    import motioncurves as mc
    from motioncurves import fit as F

    walk = mc.io.read_any(take_path(WALK))
    names = list(walk.names)
    frames = np.arange(len(walk.channels[names[0]].keys), dtype=float)
    raw = walk.sample(walk.frames_to_times(frames))
    n = int(round(SECONDS * walk.fps))
    take = np.tile(raw, int(np.ceil(n / raw.shape[1])))[:, :n]
    t = np.arange(n, dtype=float)
    tol = REL * np.ptp(take, axis=1)
    cpu0, t0 = time.process_time(), time.perf_counter()
    curves, stats = F.fit_arrays(t, take, tol, names=names)
    wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    grid = eighth_grid(t)
    keys = sum(s.keys for s in stats)
    worst = max(s.max_error / s.tolerance for s in stats if s.tolerance > 0)
    lsq_same = 0.0
    lsq_keys = 0
    for c in range(len(names)):
        if tol[c] == 0:
            lsq_keys += 1
            continue
        lin = np.interp(grid, t, take[c])
        lsq_same = max(lsq_same, float(np.max(np.abs(lsq_uniform(t, take[c], stats[c].keys, grid) - lin))) / tol[c])
        lsq_keys += lsq_adaptive(t, take[c], float(tol[c]), grid)
    return {"frames": n, "channels": len(names), "samples": take.size, "fit_wall_seconds": wall,
            "fit_cpu_seconds": cpu, "keys": keys, "keys_fraction": keys / take.size,
            "worst_over_tolerance": worst, "lsq_same_budget_worst_over_tolerance": lsq_same,
            "lsq_adaptive_breakpoints": lsq_keys, "lsq_adaptive_fraction": lsq_keys / take.size}


def segment_bound(name: str) -> dict[str, Any]:
    """A lower bound of the keys any fit of cubic segments needs at the tolerance: every channel
    cut greedily into the longest segments on which *some* cubic stays within the tolerance of the
    input's polyline at 8 points per sample interval (a linear program in its 4 coefficients,
    :func:`scipy.optimize.linprog`), with no continuity between segments. Greedy is optimal for
    this relaxation (a sub-interval of a feasible segment is feasible), and a fit's keys, which
    join its segments continuously, cannot be fewer."""
    from scipy.optimize import linprog

    import motioncurves as mc

    clip = mc.io.read_any(take_path(name))
    s = np.arange(8) / 8.0

    def feasible(t: np.ndarray, y: np.ndarray, i: int, j: int, tol: float) -> bool:
        tt = np.concatenate([(t[i:j, None] + np.diff(t[i:j + 1])[:, None] * s).ravel(), [t[j]]])
        line = np.interp(tt, t, y)
        u = (tt - t[i]) / (t[j] - t[i])
        A = np.stack([np.ones_like(u), u, u * u, u ** 3], axis=1)
        r = linprog(np.zeros(4), A_ub=np.vstack([A, -A]), b_ub=np.concatenate([line + tol, tol - line]),
                    bounds=[(None, None)] * 4, method="highs")
        return bool(r.status == 0)

    keys = samples = 0
    for n in clip.names:
        ch = clip.channels[n]
        t, y = ch.times, ch.values
        samples += len(t)
        if np.ptp(y) == 0:
            keys += 1
            continue
        tol = REL * float(np.ptp(y))
        i, k = 0, 1
        while i < len(t) - 1:
            j = i + 1
            while j + 1 < len(t) and feasible(t, y, i, j + 1, tol):
                j += 1
            i, k = j, k + 1
        keys += k
    return {"take": name, "keys": keys, "samples": samples, "fraction": keys / samples}


def bench(quick: bool = False) -> dict[str, Any]:
    _src_path()
    with open("/proc/loadavg") as f:
        load_before = f.read().split()[:3]
    result: dict[str, Any] = {"tolerance": f"{REL:.1%} of each channel's value range", "takes": []}
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        for name in TAKES:
            result["takes"].append(bench_take(name, 1 if quick else 3, tmp))
        walk_fit = Path(result["takes"][0]["fit_path"])
        result["flags_raw"] = report_flags(take_path(WALK))
        result["flags_fit"] = report_flags(walk_fit)
        result["flags_by_method"] = flags_by_method(take_path(WALK), walk_fit)
        cmu_fit = Path(result["takes"][1]["fit_path"])
        result["flags_by_method_cmu"] = flags_by_method(take_path(CMU), cmu_fit)
    if not quick:
        result["long_take"] = bench_long_take()
    with open("/proc/loadavg") as f:
        result["loadavg"] = {"before": load_before, "after": f.read().split()[:3]}
    return result


def report(r: dict[str, Any]) -> str:
    lines = [f"fit at {r['tolerance']}; load average {' '.join(r['loadavg']['before'])} before, "
             f"{' '.join(r['loadavg']['after'])} after",
             f"{'take':<38}{'keys':>7}{'of':>8}{'kept':>8}{'1/8 frame':>11}{'measure':>9}"
             f"{'CLI wall':>10}{'CPU':>7}  worst at"]
    for tk in r["takes"]:
        e8, em = tk["worst_eighth"], tk["worst_measure"]
        tgt = tk["targets"]
        flag = "" if (tk["keys_fraction"] <= tgt["keys_fraction"] and e8[0] <= REL * (1 + 1e-9)
                      and em[0] <= REL * (1 + 1e-9)) else "  (misses a target)"
        lines.append(f"{tk['take']:<38}{tk['keys']:>7}{tk['samples']:>8}{tk['keys_fraction']:>8.1%}"
                     f"{e8[0]:>11.3%}{em[0]:>9.3%}{tk['cli_wall_seconds']:>9.2f}s{tk['cli_cpu_seconds']:>6.2f}s"
                     f"  {em[1]} t={em[2]:g}{flag}")
        lines.append(f"    {tk['cli_summary']}; {tk['broken_tangents']} keys with broken tangents")
        lines.append(f"    simplify --max-error {REL * 100:g}%: {tk['simplify_keys']} keys, "
                     f"{tk['simplify_cpu_seconds']:.2f} s "
                     f"CPU ({tk['simplify_cpu_seconds'] / max(tk['cli_cpu_seconds'], 1e-9):.2f} x fit's), "
                     f"{tk['simplify_wall_seconds']:.2f} s wall")
    kinds = list(r["flags_raw"])
    lines.append("motion report flags on the walk: " + ", ".join(
        f"{k} {r['flags_raw'][k]} -> {r['flags_fit'][k]}" for k in kinds)
        + f"; total {sum(r['flags_raw'].values())} -> {sum(r['flags_fit'].values())} (raw -> fit)")
    for take, fm in ((WALK, r.get("flags_by_method")), (CMU, r.get("flags_by_method_cmu"))):
        if not fm:
            continue
        lines.append(f"motion report flags by kind on {take}:")
        for label, key in (("raw take", "raw"), ("fit (exact segments)", "fit"),
                           ("fit sampled at the frames (read as the raw take is)", "fit_sampled")):
            lines.append(f"  {label}: {sum(fm[key].values())}: "
                         + ", ".join(f"{k} {v}" for k, v in fm[key].items()))
        lines.append(f"  velocity kinks of the sampled fit: the raw take's own kink at that frame is "
                     f"{fm['sampled_kinks_raw_over_fit_median']:.2f} of the fit's (median); at least half of it at "
                     f"{fm['sampled_kinks_raw_at_least_half']:.0%} of them")
    if "long_take" in r:
        lt = r["long_take"]
        lines.append(f"60 s take ({lt['frames']} frames x {lt['channels']} channels, in process): "
                     f"{lt['fit_wall_seconds']:.2f} s wall, {lt['fit_cpu_seconds']:.2f} s CPU, {lt['keys']} keys "
                     f"({lt['keys_fraction']:.2%}), worst {lt['worst_over_tolerance']:.4f} of the tolerance")
        lines.append(f"  lsq C2 B-spline, as many uniform breakpoints: worst "
                     f"{lt['lsq_same_budget_worst_over_tolerance']:.1f} of the tolerance on the 1/8-frame grid; "
                     f"within it: {lt['lsq_adaptive_breakpoints']} breakpoints ({lt['lsq_adaptive_fraction']:.2%})")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    p.add_argument("--json", help="also write the results as JSON to this file")
    p.add_argument("--quick", action="store_true", help="one run per take, no 60 s take or B-spline baselines")
    p.add_argument("--bound", metavar="TAKE", help="only the lower bound of keys (segments without continuity) "
                   "for this take, e.g. npybvh_example_cmu.bvh")
    args = p.parse_args(argv)
    if args.bound:
        _src_path()
        b = segment_bound(args.bound)
        print(f"{b['take']}: at least {b['keys']} keys of {b['samples']} samples ({b['fraction']:.1%}) for cubic "
              f"segments within {REL:.1%} of each channel's range, with no continuity between them")
        return 0
    missing = [n for n in TAKES if not take_path(n).exists()]
    if missing:
        print(f"takes missing: {', '.join(missing)}", file=sys.stderr)
        return 1
    r = bench(quick=args.quick)
    print(report(r))
    if args.json:
        Path(args.json).write_text(json.dumps(r, indent=1, default=float))
    return 0


if __name__ == "__main__":
    sys.exit(main())
