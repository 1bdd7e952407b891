"""The editing, fitting and analysis verbs of the ``motioncurves`` command.

Transforming verbs are ``motioncurves VERB IN OUT [options]``: IN is any file motioncurves reads
(its own format or an interchange format), OUT is written atomically in the format of its
extension (it may be IN: a failed run leaves it as it was). ``report FILE`` and ``plot FILE -o OUT``
analyse. Frames are the clip's frames (``--frames A:B``); times, where asked for, are in the
clip's own time unit. Summaries go to stderr; ``--format json`` prints machine-readable results
on stdout. Work that takes more than a second shows a progress bar on stderr.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import sys
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import numpy as np

__all__ = ["register"]


def _cli() -> Any:
    from . import cli

    return cli


def _error(msg: str) -> Exception:
    return _cli().UserError(msg)  # type: ignore[no-any-return]


def _usage(msg: str) -> Exception:
    """A mistake in how the verb was called (an option's value or a missing option): exit 2."""
    return _cli().UsageError(msg)  # type: ignore[no-any-return]


@contextlib.contextmanager
def _progress(desc: str) -> Iterator[Callable[[float], None]]:
    """A callback taking the fraction done; a tqdm bar on stderr appears after one second."""
    from tqdm import tqdm

    bar = tqdm(total=1000, desc=desc, file=sys.stderr, delay=1.0, leave=False, unit="‰",
               bar_format="{desc}: {percentage:3.0f}%|{bar}| {elapsed}<{remaining}",
               disable=not sys.stderr.isatty())  # (stderr of a script keeps its one-line errors)
    state = {"n": 0}

    def update(frac: float) -> None:
        n = int(max(0.0, min(1.0, frac)) * 1000)
        if n > state["n"]:
            bar.update(n - state["n"])
            state["n"] = n

    try:
        yield update
    finally:
        bar.close()


def _read(args: argparse.Namespace, path: str | None = None) -> Any:
    return _cli().read_clip(path or args.input, getattr(args, "clip", None),
                            getattr(args, "from_format", None), verb=getattr(args, "verb", None))


def _json(obj: Any) -> str:
    """``obj`` as the strict JSON a ``--format json`` verb prints (null where there is no number)."""
    return _cli().json_text(obj, indent=1) + "\n"  # type: ignore[no-any-return]


def _write(args: argparse.Namespace, clip: Any) -> None:
    from . import io as mcio

    mcio.write_any(clip, args.output, fmt=getattr(args, "to_format", None))


def _names(clip: Any, wanted: Sequence[str] | None, scalar_only: bool = False) -> list[str]:
    """Channel names (as in the clip's ``channels``) for ``--channel`` options (default all)."""
    if not wanted:
        return list(clip.channels)
    out = []
    for n in wanted:
        if n not in clip.channels:
            raise _error(f"no channel {n!r}; channels are: {', '.join(list(clip.channels)[:20])}"
                         + (" ..." if len(clip.channels) > 20 else ""))
        out.append(n)
    return out


def _floats(text: str, what: str) -> list[float]:
    return list(_cli()._floats(text, what))


def _frame_pair(text: str | None, what: str = "--frames") -> tuple[float, float] | None:
    if text is None:
        return None
    parts = text.split(":")
    if len(parts) != 2:
        raise _usage(f"{what} must be A:B (first and last frame), got {text!r}")
    try:
        a, b = float(parts[0]), float(parts[1])
    except ValueError:
        raise _usage(f"{what} must be A:B with numbers, got {text!r}") from None
    if not (np.isfinite(a) and np.isfinite(b)) or b < a:
        raise _usage(f"{what}: the last frame must not be before the first, got {text!r}")
    return a, b


def _tolerance(text: str) -> tuple[float, bool]:
    from .fit import parse_tolerance

    try:
        return parse_tolerance(text)
    except ValueError as e:
        raise _usage(str(e)) from None


def _max_angle(args: argparse.Namespace) -> float:
    from .fit import DEFAULT_MAX_ANGLE

    a = DEFAULT_MAX_ANGLE if args.max_angle is None else args.max_angle
    if not (math.isfinite(a) and a >= 0):
        raise _usage(f"--max-angle must be a number of degrees >= 0, got {a:g}")
    return float(a)


def _stats_json(stats: Sequence[Any]) -> str:
    return _json({"channels": [s.to_dict() for s in stats]})


def _summary(stats: Sequence[Any], verb: str, fmt: str, text: str | None = None) -> None:
    """The verb's results: ``text`` (the JSON, rendered before OUT was written) on stdout, or a
    summary on stderr."""
    fitted = [s for s in stats if s.skipped is None]
    if fmt == "json":
        sys.stdout.write(text if text is not None else _stats_json(stats))
        return
    samples = sum(s.samples for s in fitted)
    keys = sum(s.keys for s in fitted)
    what = "samples" if verb == "fit" else "keys"
    pct = f" ({100.0 * keys / samples:.1f}%)" if samples else ""
    print(f"motioncurves {verb}: {len(fitted)} channels, {samples} {what} -> {keys} keys{pct}; "
          f"{_largest(fitted)}", file=sys.stderr)
    _report_steps_and_misses(fitted)
    for s in stats:
        if s.skipped:
            print(f"  {s.name}: passed through ({s.skipped})", file=sys.stderr)


def _ratio(s: Any, noise: Mapping[str, float] | None = None) -> float:
    """A channel's error in units of its tolerance; an error at or below the channel's float-noise
    floor (``noise[name]``, :func:`motioncurves.measure.noise_floor`) is exact (0)."""
    floor = (noise or {}).get(s.name, 0.0)
    if s.max_error <= floor:
        return 0.0
    return s.max_error / s.tolerance if s.tolerance > 0 else math.inf


def _noise_floors(clip: Any, names: Sequence[str]) -> dict[str, float]:
    """Each channel's float-noise floor: :data:`motioncurves.measure.NOISE` of its largest value at its
    breakpoints (in degrees for rotations), below which a difference is rounding (handle noise)."""
    from .measure import NOISE, breaks_of, noise_floor
    from .quaternion import QuaternionCurve

    out: dict[str, float] = {}
    for n in names:
        ch = clip.channels.get(n)
        if ch is None:
            continue
        if isinstance(ch, QuaternionCurve):
            out[n] = math.degrees(NOISE)
            continue
        try:
            out[n] = noise_floor(ch(breaks_of(ch)))
        except (TypeError, ValueError):
            out[n] = 0.0
    return out


def _constant_line(stats: Sequence[Any], noise: Mapping[str, float]) -> str | None:
    """The channels whose tolerance is at their float-noise floor (a constant input) and that stayed
    constant: named in one line, with their largest (rounding) difference."""
    const = [s for s in stats if s.tolerance <= noise.get(s.name, 0.0) and s.max_error <= noise.get(s.name, 0.0)]
    if not const:
        return None
    names = ", ".join(s.name for s in const[:6]) + (", ..." if len(const) > 6 else "")
    worst = max(s.max_error for s in const)
    return (f"  {len(const)} constant channel{'s' if len(const) != 1 else ''} stayed constant ({names}; "
            f"differences {worst:.2g} at most, float rounding)")


def _largest(stats: Sequence[Any]) -> str:
    """The largest error (measured on the continuous curve), relative to the tolerance, and where."""
    worst = max(stats, key=_ratio, default=None)
    if worst is None:
        return "largest error 0 of the tolerance"
    where = f" ({worst.name} at t={worst.at:.6g})" if worst.at is not None and worst.max_error > 0 else ""
    return (f"largest error {_ratio(worst):.3f} of the tolerance{where}, measured on the continuous curve")


def _report_steps_and_misses(stats: Sequence[Any], noise: Mapping[str, float] | None = None) -> None:
    """What asked-for steps cost, and every channel the fit could not bring within its tolerance."""
    stepped = [s for s in stats if getattr(s, "steps", 0) and getattr(s, "step_cost", 0.0) > 0]
    if stepped:
        n = sum(s.steps for s in stepped)
        worst = max(stepped, key=lambda s: s.step_cost / s.tolerance if s.tolerance > 0 else math.inf)
        rel = worst.step_cost / worst.tolerance if worst.tolerance > 0 else math.inf
        print(f"  {n} step{'s' if n != 1 else ''} (--steps) in {len(stepped)} channel"
              f"{'s' if len(stepped) != 1 else ''}: a step holds its value through the input's one-frame ramp, "
              f"costing up to {rel:.3g} of the tolerance ({worst.name})", file=sys.stderr)
    over = [s for s in stats if _ratio(s, noise) > 1 + 1e-9 and not (getattr(s, "steps", 0) and
                                                                     s.max_error <= s.step_cost * (1 + 1e-12))]
    for s in over[:10]:
        where = f" at t={s.at:.6g}" if s.at is not None else ""
        print(f"  {s.name}: {_ratio(s, noise):.3g} of its tolerance{where} ({s.max_error:.4g} absolute)",
              file=sys.stderr)
    if len(over) > 10:
        print(f"  ... and {len(over) - 10} more channels over their tolerance", file=sys.stderr)


# -------------------------------------------------------------------------------------------------
# verbs
# -------------------------------------------------------------------------------------------------


def cmd_fit(args: argparse.Namespace) -> int:
    from . import fit

    if _tolerance(args.max_error)[0] == 0:
        raise _cli().UsageError(f"--max-error must be > 0 for fit, got {args.max_error!r} (an exact fit "
                                "of a curve between its samples would need ever more keys)")
    if not args.step > 0:
        raise _usage(f"--step must be > 0, got {args.step:g}")
    smooth = _smooth_options(args) if args.smooth else None
    with _progress("fit") as prog:
        clip = _read(args)
        prog(0.1)
        names = _names(clip, args.channel)
        out, stats = fit.fit_clip(clip, args.max_error, channels=names, smooth=smooth, step=args.step,
                                  corners=not args.no_corners, steps=args.steps, max_angle=_max_angle(args),
                                  progress=lambda f: prog(0.1 + 0.8 * f))
        text = _stats_json(stats) if args.format == "json" else None  # (cannot fail once OUT is written)
        _write(args, out)
        prog(1.0)
    _summary(stats, "fit", args.format, text)
    return 0


def cmd_simplify(args: argparse.Namespace) -> int:
    from . import fit

    if args.max_error is not None:
        _tolerance(args.max_error)
    if args.keys is not None and args.keys < 1:
        raise _usage(f"--keys must be >= 1, got {args.keys}")
    with _progress("simplify") as prog:
        clip = _read(args)
        prog(0.1)
        out, stats = fit.simplify_clip(clip, args.max_error, n_keys=args.keys,
                                       channels=_names(clip, args.channel), max_angle=_max_angle(args),
                                       progress=lambda f: prog(0.1 + 0.8 * f))
        text = _stats_json(stats) if args.format == "json" else None  # (cannot fail once OUT is written)
        _write(args, out)
        prog(1.0)
    if args.format == "json":
        _summary(stats, "simplify", "json", text)
    else:
        from .quaternion import QuaternionCurve

        rot = {n for n, ch in clip.channels.items() if isinstance(ch, QuaternionCurve)}
        done = [s for s in stats if s.skipped is None]
        before = sum(s.samples for s in done)
        after = sum(s.keys for s in done)
        scalar = [s for s in done if s.name not in rot]
        noise = _noise_floors(clip, [s.name for s in done])
        worst_angle = max((s.max_error for s in done if s.name in rot), default=None)
        angles = f", rotations within {worst_angle:.3g} degrees" if worst_angle is not None else ""
        if args.max_error is not None:  # the headline in units of each channel's tolerance
            worst = max(scalar, key=lambda s: (_ratio(s, noise), s.max_error), default=None)
            if worst is None or _ratio(worst, noise) == 0:
                head = "largest error 0 of the tolerance (exact within float rounding)"
            else:
                where = f"{worst.name} at t={worst.at:.6g}; " if worst.at is not None else f"{worst.name}; "
                head = (f"largest error {_ratio(worst, noise):.3f} of the tolerance ({where}"
                        f"{worst.max_error:.4g} absolute)")
        else:  # --keys N: the error that many keys reach, and what share of its channel's range
            worst = max(scalar, key=lambda s: s.max_error, default=None)
            where = ""
            if worst is not None and worst.at is not None:
                lo, hi = fit._value_range(clip.channels[worst.name])
                share = f", {100.0 * worst.max_error / (hi - lo):.3g}% of its range" if hi > lo else ""
                where = f" ({worst.name} at t={worst.at:.6g}{share})"
            head = f"largest deviation {worst.max_error if worst is not None else 0.0:.4g}{where}"
        print(f"motioncurves simplify: {len(done)} channels, {before} -> {after} keys; {head}{angles}"
              ", measured on the continuous curve", file=sys.stderr)
        if args.max_error is not None:
            line = _constant_line(scalar, noise)
            if line:
                print(line, file=sys.stderr)
            _report_steps_and_misses(done, noise)
        for s in stats:
            if s.skipped:
                print(f"  {s.name}: passed through ({s.skipped})", file=sys.stderr)
    return 0


def _times_from(args: argparse.Namespace, clip: Any) -> np.ndarray | None:
    if getattr(args, "times", None) is not None:
        return np.array(_floats(args.times, "--times"))
    if getattr(args, "frames", None) is not None:
        return np.asarray(clip.frames_to_times(_floats(args.frames, "--frames")), dtype=float)
    return None


def cmd_insert(args: argparse.Namespace) -> int:
    from . import edit

    clip = _read(args)
    times = _times_from(args, clip)
    if times is None:
        raise _usage("give the key times with --times (clip time unit) or --frames")
    chans = dict(clip.channels)
    names = _names(clip, args.channel)
    with _progress("insert") as prog:
        for j, n in enumerate(names):
            try:
                chans[n] = edit.insert_keys(chans[n], times.tolist())
            except (ValueError, TypeError) as e:
                raise _error(f"channel {n}: {e}") from None
            prog((j + 1) / len(names))
        _write(args, clip.replace(channels=chans))
    print(f"motioncurves insert: {len(times)} key time(s) in {len(names)} channel(s)", file=sys.stderr)
    return 0


def cmd_delete(args: argparse.Namespace) -> int:
    from . import edit
    from .curve import Curve

    clip = _read(args)
    names = _names(clip, args.channel)
    chans = dict(clip.channels)
    devs: dict[str, float] = {}
    window = _frame_pair(args.range, "--range") if args.range else None
    times = _times_from(args, clip)
    if args.keys is None and times is None and window is None:
        raise _usage("say which keys: --keys I,J (indices), --times, --frames or --range A:B (frames)")
    with _progress("delete") as prog:
        for j, n in enumerate(names):
            ch = chans[n]
            if not isinstance(ch, Curve):
                if args.channel:
                    raise _error(f"channel {n} has no keys to delete (it is a {type(ch).__name__})")
                continue
            kt = ch.times
            sel = np.zeros(len(kt), bool)
            if args.keys is not None:
                idx = [int(x) for x in _floats(args.keys, "--keys")]
                bad = [i for i in idx if not -len(kt) <= i < len(kt)]
                if bad:
                    raise _error(f"channel {n} has {len(kt)} keys: no key {bad[0]}")
                sel[idx] = True
            if times is not None:
                hit = np.isclose(kt[:, None], times[None, :], rtol=0,
                                 atol=1e-9 * max(1.0, float(np.max(np.abs(kt)))))
                missing = times[~hit.any(axis=0)]
                if len(missing) and args.channel:
                    raise _error(f"channel {n} has no key at t={missing[0]:g}")
                sel |= hit.any(axis=1)
            if window is not None:
                fr = kt * (1.0 if clip.time_unit == "frame" else clip.fps)
                sel |= (fr >= window[0] - 1e-9) & (fr <= window[1] + 1e-9)
            if not sel.any():
                continue
            if sel.all():
                raise _error(f"channel {n}: cannot delete every key")
            try:
                chans[n], devs[n] = edit.delete_keys(ch, sel, keep_smooth=not args.free)
            except ValueError as e:
                raise _error(f"channel {n}: {e}") from None
            prog((j + 1) / len(names))
        if not devs:
            raise _error("no key matched: nothing to delete")
        text = _json({"deviation": devs})
        _write(args, clip.replace(channels=chans))
    if args.format == "json":
        sys.stdout.write(text)
    else:
        worst = max(devs.items(), key=lambda kv: kv[1])
        print(f"motioncurves delete: keys deleted in {len(devs)} channel(s); "
              f"largest deviation {worst[1]:.4g} "
              f"({worst[0]})", file=sys.stderr)
    return 0


def cmd_retime(args: argparse.Namespace) -> int:
    from . import edit

    clip = _read(args)
    to_unit = 1.0 if clip.time_unit == "frame" else 1.0 / clip.fps
    affine = args.offset != 0 or args.scale != 1 or args.reverse
    if args.warp and affine:
        raise _usage("give either --warp or --offset/--scale/--reverse, not both")
    if not (math.isfinite(args.scale) and args.scale > 0):
        raise _usage(f"--scale must be > 0 (use --reverse to run backwards), got {args.scale:g}")
    for flag, x in (("--offset", args.offset), ("--pivot", args.pivot)):
        if not math.isfinite(x):
            raise _usage(f"{flag} must be a finite number of frames, got {x!r}")
    if args.fps is not None and not (math.isfinite(args.fps) and args.fps > 0):
        raise _usage(f"--fps must be a positive number of frames per second, got {args.fps:g}")
    if not (affine or args.warp or args.fps is not None or args.unit or args.snap):
        raise _usage("nothing to do: give --offset, --scale, --reverse, --warp, --fps, --unit or --snap")
    with _progress("retime") as prog:
        out = clip
        if args.warp:
            path, _, cname = args.warp.partition(":") if not _exists(args.warp) else (args.warp, "", "")
            wclip = _cli().read_clip(path)
            names = list(wclip.channels)
            if cname and cname not in wclip.channels:
                raise _error(f"the warp file has no channel {cname!r}; channels: {', '.join(names[:10])}")
            if not cname and len(names) != 1:
                raise _error(f"the warp file has {len(names)} channels: name one with --warp FILE:CHANNEL")
            warp = wclip.channels[cname or names[0]]
            from .curve import Curve

            if not isinstance(warp, Curve):
                raise _error("the time warp must be a keyed curve")
            if wclip.time_unit != clip.time_unit:
                raise _error(f"the warp is in {wclip.time_unit}s but the clip in {clip.time_unit}s")
            out = edit.retime(out, warp=warp)
        elif affine:
            out = edit.retime(out, offset=args.offset * to_unit, scale=args.scale, pivot=args.pivot * to_unit,
                              reverse=args.reverse)
        prog(0.4)
        if args.fps is not None:
            out = edit.change_fps(out, args.fps, keep=args.keep)
        if args.unit in ("seconds", "second"):
            out = edit.to_seconds(out)
        elif args.unit in ("frames", "frame"):
            out = edit.to_frames(out)
        if args.snap:
            out = edit.snap_to_frames(out, on_collision=args.on_collision)
        prog(0.8)
        _write(args, out)
    lo, hi = out.time_range
    print(f"motioncurves retime: keys now span t={lo:g}..{hi:g} ({out.time_unit}s, {out.fps:g} fps)",
          file=sys.stderr)
    return 0


def _exists(path: str) -> bool:
    from pathlib import Path

    return Path(path).exists()


def cmd_bake(args: argparse.Namespace) -> int:
    from . import edit

    if not args.step > 0:
        raise _usage(f"--step must be > 0, got {args.step:g}")
    with _progress("bake") as prog:
        clip = _read(args)
        window = _frame_pair(args.frames)
        names = _names(clip, args.channel)
        out = edit.bake(clip, step=args.step, start=None if window is None else window[0],
                        stop=None if window is None else window[1], interp=args.interp, tangent=args.tangent,
                        channels=names)
        prog(0.6)
        _write(args, out)
        # measured on what a reader of OUT sees: OUT read back, where it holds the channels as
        # they were (same names, time unit and fps); else on the baked clip before writing it
        back = _read_back(args, out, names)
        prog(0.8)
        devs = _bake_deviations(clip, back if back is not None else out, names, window)
    counts = sorted({len(out.channels[n].keys) for n in names})
    keys = f"{counts[0]} keys each" if len(counts) == 1 else f"{counts[0]} to {counts[-1]} keys"
    line = f"motioncurves bake: {len(names)} channel(s), {keys}"
    for kind, unit in (("scalar", ""), ("rotation", " degrees")):
        found = [(d, n) for n, (k, d) in devs.items() if k == kind]
        if found:
            d, n = max(found, key=lambda x: (x[0].value, x[1]))
            what = "largest deviation" if kind == "scalar" else "rotations within"
            line += f"; {what} {d.value:.4g}{unit} ({n} at t={d.at:.6g})"
    where = f" within frames {window[0]:g}..{window[1]:g}" if window is not None else ""
    how = f"of {args.output} read back" if back is not None else \
        "before writing: OUT names or times the channels otherwise, and its writer reports what writing costs"
    print(line + (f", measured on the continuous curves{where} ({how})" if devs else ""), file=sys.stderr)
    return 0


def _read_back(args: argparse.Namespace, written: Any, names: Sequence[str]) -> Any:
    """OUT read back with the reader a user would use, when it holds ``names`` in the written
    clip's time unit and fps; None otherwise."""
    try:
        back = _cli().read_clip(args.output, None, getattr(args, "to_format", None), note=False)
    except Exception:  # a format motioncurves writes but does not read
        return None
    same = back.time_unit == written.time_unit and back.fps == written.fps
    if not same or any(n not in back.channels for n in names):
        return None
    return back


def _bake_deviations(clip: Any, baked: Any, names: Sequence[str],
                     window: tuple[float, float] | None) -> dict[str, tuple[str, Any]]:
    """Each baked channel's largest difference from the original, measured on the dense grid of
    :mod:`motioncurves.measure` (every key of both, 8+ points per interval, one-sided limits,
    extrapolation), within the frame window when one is given."""
    from . import measure
    from .quaternion import QuaternionCurve

    lo = hi = None
    if window is not None:
        lo, hi = (float(x) for x in clip.frames_to_times(list(window)))
    out: dict[str, tuple[str, Any]] = {}
    for n in names:
        a, b = clip.channels[n], baked.channels[n]
        t = measure.dense_times(a, b)
        if lo is not None and hi is not None:
            t = t[(t >= lo) & (t <= hi)]
        if isinstance(a, QuaternionCurve):
            d = measure.angle_deviation(a, b, t)
            out[n] = ("rotation", measure.Deviation(math.degrees(d.value), d.at, d.points))
        else:
            out[n] = ("scalar", measure.deviation(a, b, t))
    return out


def _smooth_options(args: argparse.Namespace) -> dict[str, Any]:
    spec = args.smooth if isinstance(getattr(args, "smooth", None), str) else None
    method = args.method if spec is None else spec.split(":")[0]
    opts: dict[str, Any] = {"method": method}
    param = spec.split(":", 1)[1] if spec and ":" in spec else None
    try:
        value = float(param) if param is not None else None
    except ValueError:
        raise _usage(f"--smooth METHOD[:PARAMETER] needs a number after the colon, got {spec!r}") from None
    from .fit import SMOOTHING_METHODS

    if method not in SMOOTHING_METHODS:
        raise _usage(f"unknown smoothing method {method!r}; expected one of {', '.join(SMOOTHING_METHODS)}")
    if method == "butterworth":
        opts["cutoff"] = value if value is not None else getattr(args, "cutoff", 6.0)
        opts["order"] = getattr(args, "order", 2)
    elif method == "gaussian":
        opts["sigma"] = value if value is not None else getattr(args, "sigma", 2.0)
    else:
        opts["lam"] = value if value is not None else getattr(args, "lam", None)
    for flag, key in (("--cutoff", "cutoff"), ("--sigma", "sigma"), ("--lam", "lam")):
        x = opts.get(key)
        if x is not None and not (math.isfinite(x) and x > 0):
            raise _usage(f"{flag} must be a positive number, got {x:g}")
    if opts.get("order") is not None and opts["order"] < 1:
        raise _usage(f"--order must be >= 1, got {opts['order']}")
    return opts


def cmd_smooth(args: argparse.Namespace) -> int:
    from . import fit

    opts = _smooth_options(args)
    if not (math.isfinite(args.step) and args.step > 0):
        raise _usage(f"--step must be > 0, got {args.step:g}")
    with _progress("smooth") as prog:
        clip = _read(args)
        out = fit.smooth_clip(clip, channels=_names(clip, args.channel), step=args.step, **opts)
        prog(0.8)
        _write(args, out)
    print(f"motioncurves smooth: {opts['method']} filter on {len(_names(clip, args.channel))} channel(s)",
          file=sys.stderr)
    return 0


def cmd_euler_filter(args: argparse.Namespace) -> int:
    from . import fit

    if args.period is not None and not (math.isfinite(args.period) and args.period > 0):
        raise _usage(f"--period must be a positive number (a whole turn: 360 degrees, 2 pi radians), "
                     f"got {args.period:g}")
    clip = _read(args)
    names = _names(clip, args.channel) if args.channel else None
    try:
        out, changed = fit.euler_filter_clip(clip, names, period=args.period, flips=args.flips)
    except ValueError as e:
        raise _error(str(e)) from None
    _write(args, out)
    print(f"motioncurves euler-filter: {len(changed)} rotation channel(s) changed"
          + (f" ({', '.join(changed[:8])}{', ...' if len(changed) > 8 else ''})" if changed else ""),
          file=sys.stderr)
    return 0


def _report(args: argparse.Namespace, clip: Any, prog: Callable[[float], None] | None = None) -> Any:
    from .report import motion_report

    channels = _cli().select_channels(clip, args.channel) if args.channel else None
    try:
        return motion_report(clip, channels=channels, speed=args.speed, acceleration=args.acceleration,
                             jerk=args.jerk, hold_frames=args.hold_frames, frames=_frame_pair(args.frames),
                             source=args.file, progress=prog)
    except (ValueError, KeyError) as e:
        raise _error(str(e).strip("'\"")) from None


def cmd_report(args: argparse.Namespace) -> int:
    from .report import format_text

    if args.plot:
        from .plot import require_matplotlib

        require_matplotlib()
    with _progress("report") as prog:
        clip = _read(args, args.file)
        rep = _report(args, clip, lambda f: prog(0.7 * f))
        if args.plot:
            from pathlib import Path

            from . import plot

            plot.plot_clip(clip, args.plot, channels=args.channel, report=rep, title=Path(args.file).name,
                           frames=_frame_pair(args.frames),
                           derivatives=(1, 2))
        prog(1.0)
    if args.format == "json":
        sys.stdout.write(_json(rep.to_dict()))
    else:
        sys.stdout.write(format_text(rep))
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    from . import plot

    plot.require_matplotlib()

    ders: list[int] = []
    if args.derivatives:
        try:
            ders = sorted({int(x) for x in args.derivatives.split(",") if x.strip()})
        except ValueError:
            raise _usage(f"--derivatives is a list of 1, 2, 3, got {args.derivatives!r}") from None
        if any(d not in (1, 2, 3) for d in ders):
            raise _usage("--derivatives are 1 (velocity), 2 (acceleration), 3 (jerk), "
                         f"got {args.derivatives!r}")
    from pathlib import Path

    if Path(args.output).suffix.lower() not in (".png", ".svg", ".pdf"):
        raise _usage(f"-o {args.output}: the plot is written as .png, .svg or .pdf")
    with _progress("plot") as prog:
        clip = _read(args, args.file)
        if args.channel:
            _cli().select_channels(clip, args.channel)
        if args.gallery:  # one panel per channel, each over its own keys
            names = args.channel or list(clip.names)
            plot.plot_gallery({n: clip[n] for n in names}, args.output,
                              title=args.title if args.title is not None else Path(args.file).name)
            prog(1.0)
            print(f"motioncurves plot: wrote {args.output}", file=sys.stderr)
            return 0
        rep = None if args.no_report else _report(args, clip, lambda f: prog(0.5 * f))
        plot.plot_clip(clip, args.output, channels=args.channel, derivatives=ders,
                       frames=_frame_pair(args.frames),
                       report=rep, title=args.title if args.title is not None else Path(args.file).name,
                       normalize=args.normalize)
        prog(1.0)
    print(f"motioncurves plot: wrote {args.output}", file=sys.stderr)
    return 0


# -------------------------------------------------------------------------------------------------
# parsers
# -------------------------------------------------------------------------------------------------


def _io_args(p: argparse.ArgumentParser) -> None:
    """IN OUT (OUT may be IN; written atomically), or many inputs with --out-dir (motioncurves.batch)."""
    from . import batch

    batch.add_io_arguments(p, transform=True)
    p.add_argument("--clip", help="which clip of a file holding several (default: the first)")
    p.add_argument("--from", dest="from_format", metavar="FORMAT",
                   help="the input format (default: from IN's extension)")
    p.add_argument("--to", dest="to_format", metavar="FORMAT",
                   help="the output format (default: from OUT's extension)")


def _channel_arg(p: argparse.ArgumentParser, what: str = "a channel to work on") -> None:
    p.add_argument("--channel", action="append", metavar="NAME", help=f"{what} (repeatable; default all)")


def _max_angle_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--max-angle", type=float, metavar="DEG",
                   help="rotation (quaternion) channels: largest rotation error in degrees "
                        "(default 0.1: motioncurves.fit.DEFAULT_MAX_ANGLE)")


def _report_args(p: argparse.ArgumentParser) -> None:
    from .report import DEFAULT_THRESHOLD

    g = p.add_argument_group("report thresholds (per second; a number is absolute, Nsigma relative to the "
                             "channel's own distribution, off disables)")
    g.add_argument("--speed", default=DEFAULT_THRESHOLD, metavar="T", help=f"default {DEFAULT_THRESHOLD}")
    g.add_argument("--acceleration", default=DEFAULT_THRESHOLD, metavar="T",
                   help=f"default {DEFAULT_THRESHOLD}")
    g.add_argument("--jerk", default=DEFAULT_THRESHOLD, metavar="T", help=f"default {DEFAULT_THRESHOLD}")
    g.add_argument("--hold-frames", type=int, default=6, metavar="N",
                   help="flag holds of at least N frames (default 6)")


def _batched(name: str, func: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
    """The verb as the CLI runs it: through motioncurves.batch when it takes IN OUT / FILE paths."""

    def run(args: argparse.Namespace) -> int:
        if not hasattr(args, "paths"):
            return func(args)
        from . import batch

        if name == "report":
            ext = ".report.json" if args.format == "json" else ".report.txt"
            return batch.dispatch(args, name, func, ext=ext, stdout_output=True)
        return batch.dispatch(args, name, func)

    return run


def register(sub: Any) -> None:
    """Add the editing, fitting and analysis verbs to the ``motioncurves`` sub-parsers."""

    def verb(name: str, func: Callable[[argparse.Namespace], int], help: str) -> argparse.ArgumentParser:
        sp = sub.add_parser(name, help=help, description=help)
        sp.set_defaults(func=_batched(name, func))
        return sp

    p = verb("fit", cmd_fit, "Fit dense samples (every frame) with few cubic keys within a maximum error.")
    _io_args(p)
    p.add_argument("--max-error", required=True, metavar="E",
                   help="largest error: absolute in each channel's units, or a percentage of each channel's "
                        "value range, e.g. 0.5%%")
    _channel_arg(p, "a channel to fit")
    p.add_argument("--step", type=float, default=1.0, metavar="FRAMES",
                   help="sample every FRAMES (default 1)")
    p.add_argument("--smooth", metavar="METHOD[:P]",
                   help="smooth the samples first: butterworth[:CUTOFF_HZ], gaussian[:SIGMA_FRAMES] or "
                        "spline[:LAMBDA]")
    p.add_argument("--no-corners", action="store_true", help="keep every key smooth (no broken tangents)")
    p.add_argument("--steps", action="store_true",
                   help="make one-frame jumps steps (constant keys) instead of one-frame ramps as in the input; "
                        "the reported error then includes what the steps cost")
    _max_angle_arg(p)
    p.add_argument("--format", choices=("text", "json"), default="text",
                   help="json: per-channel results on stdout")

    p = verb("simplify", cmd_simplify,
             "Remove keys while the curves stay within a maximum error (or to N keys).")
    _io_args(p)
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--max-error", metavar="E",
                   help="largest deviation: absolute, or a percentage of each channel's range")
    g.add_argument("--keys", type=int, metavar="N", help="keep N keys per channel")
    _channel_arg(p, "a channel to simplify")
    _max_angle_arg(p)
    p.add_argument("--format", choices=("text", "json"), default="text")

    p = verb("insert", cmd_insert, "Insert keys without changing the curves' shape.")
    _io_args(p)
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--times", help="comma-separated key times in the clip's time unit")
    g.add_argument("--frames", help="comma-separated key frames")
    _channel_arg(p, "a channel to key")

    p = verb("delete", cmd_delete, "Delete keys; the neighbours' handles are refitted to keep the shape.")
    _io_args(p)
    p.add_argument("--keys", help="comma-separated key indices (negative from the end)")
    p.add_argument("--times", help="comma-separated key times in the clip's time unit")
    p.add_argument("--frames", help="comma-separated key frames")
    p.add_argument("--range", metavar="A:B", help="every key from frame A to frame B")
    p.add_argument("--free", action="store_true",
                   help="let smooth neighbours' handles turn freely (closer fit, may kink)")
    _channel_arg(p, "a channel to edit")
    p.add_argument("--format", choices=("text", "json"), default="text")

    p = verb("retime", cmd_retime,
             "Offset, scale, reverse or time-warp a clip; change its fps or time unit; snap keys.")
    _io_args(p)
    p.add_argument("--offset", type=float, default=0.0, metavar="FRAMES", help="shift by FRAMES")
    p.add_argument("--scale", type=float, default=1.0, help="scale time by this factor about --pivot")
    p.add_argument("--pivot", type=float, default=0.0, metavar="FRAME",
                   help="the frame that stays put (default 0)")
    p.add_argument("--reverse", action="store_true", help="run backwards about --pivot")
    p.add_argument("--warp", metavar="FILE[:CHANNEL]",
                   help="a curve mapping new time to old time (strictly increasing; same time unit "
                        "as the clip)")
    p.add_argument("--fps", type=float, help="change the frame rate")
    p.add_argument("--keep", choices=("time", "frames"), default="time",
                   help="with --fps: keep keys at the same seconds (default) or on the same frame numbers")
    p.add_argument("--unit", choices=("seconds", "frames", "second", "frame"), metavar="{seconds,frames}",
                   help="convert the time unit (second or frame also, as convert --time-unit)")
    p.add_argument("--snap", action="store_true", help="round key times to whole frames")
    p.add_argument("--on-collision", choices=("error", "keep_first", "keep_last"), default="error",
                   help="with --snap: keys landing on the same frame")

    p = verb("bake", cmd_bake, "Sample channels at every frame (or sub-frame) into linear or automatic keys.")
    _io_args(p)
    p.add_argument("--step", type=float, default=1.0, metavar="FRAMES",
                   help="key every FRAMES (0.5: half frames)")
    p.add_argument("--frames", metavar="A:B", help="the frame window (default: the keyed range)")
    p.add_argument("--interp", choices=("linear", "auto"), default="linear")
    p.add_argument("--tangent", default="auto_clamped", help="with --interp auto: the automatic tangent mode")
    _channel_arg(p, "a channel to bake")

    p = verb("smooth", cmd_smooth, "Smooth noisy channels (sampled every frame) into linear keys.")
    _io_args(p)
    p.add_argument("--method", choices=("butterworth", "gaussian", "spline"), default="butterworth")
    p.add_argument("--cutoff", type=float, default=6.0, metavar="HZ",
                   help="butterworth cut-off (default 6 Hz)")
    p.add_argument("--order", type=int, default=2,
                   help="butterworth order (default 2, run forwards and back)")
    p.add_argument("--sigma", type=float, default=2.0, metavar="FRAMES",
                   help="gaussian width (default 2 frames)")
    p.add_argument("--lam", type=float,
                   help="smoothing-spline lambda (default: generalised cross-validation)")
    p.add_argument("--step", type=float, default=1.0, metavar="FRAMES",
                   help="sample every FRAMES (default 1)")
    _channel_arg(p, "a channel to smooth")

    p = verb("euler-filter", cmd_euler_filter,
             "Remove 360-degree jumps (and, with --flips, Euler flips) between neighbouring keys of rotation "
             "channels.")
    _io_args(p)
    p.add_argument("--period", type=float,
                   help="a whole turn in the channels' unit (default 360, 2 pi for radians)")
    p.add_argument("--flips", action="store_true",
                   help="also undo gimbal flips: a joint's three channels with a rotation order take, key by "
                        "key, whichever of the two Euler solutions of the same rotation is nearer the previous key")
    _channel_arg(p, "a rotation channel (default: every channel recognised as an Euler angle)")

    p = verb("report", cmd_report,
             "Motion report: fast, jerky, discontinuous, overshooting or held spans, per channel.")
    from . import batch

    batch.add_io_arguments(p, transform=False)
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.add_argument("--plot", metavar="OUT", help="also plot the report (.png, .svg or .pdf)")
    p.add_argument("--frames", metavar="A:B", help="the frame window (default: the keyed range)")
    _channel_arg(p, "a channel to report on (rotation channels as NAME.x ...)")
    p.add_argument("--clip")
    p.add_argument("--from", dest="from_format", metavar="FORMAT")
    _report_args(p)

    p = verb("plot", cmd_plot, "Plot curves with keys and handles, derivative panels and the report's flags.")
    p.add_argument("file")
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="the image to write: .png, .svg or .pdf")
    _channel_arg(p, "a channel to plot")
    p.add_argument("--derivatives", metavar="1,2,3",
                   help="panels for velocity (1), acceleration (2), jerk (3)")
    p.add_argument("--frames", metavar="A:B", help="the frame window")
    p.add_argument("--title", help="the plot's title (default: the file name)")
    p.add_argument("--no-report", action="store_true", help="do not shade the motion report's flags")
    p.add_argument("--gallery", action="store_true",
                   help="small multiples: one panel per channel over its own keys (channels far apart in time)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--normalize", action="store_true", default=None, help="scale each channel to [-1, 1]")
    g.add_argument("--no-normalize", action="store_false", dest="normalize", help="plot raw values")
    p.add_argument("--clip")
    p.add_argument("--from", dest="from_format", metavar="FORMAT")
    _report_args(p)
