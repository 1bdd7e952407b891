"""The ``motioncurves`` command line.

Every user error exits 1 with one clear line on stderr (``FILE: channel NAME, key I, field F:
message``) and no traceback; usage errors exit 2 (argparse). Machine-readable output (JSON, CSV)
goes to stdout and nothing else does.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import Counter
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .batch import BatchError
from .errors import FormatError, MissingExtra, UsageError, UserError
from .io._notes import SHARED_OVER as SHARED_OVER  # (a note more than this many channels share: said once)
from .io._notes import channels_text as channels_text  # (and the readers' notes are said with them too)

# -------------------------------------------------------------------------------------------------
# helpers
# -------------------------------------------------------------------------------------------------


def read_clip(path: str, clip_name: str | None = None, fmt: str | None = None, *, verb: str | None = None,
              note: bool = True, warn: bool | None = None, strict: bool = False) -> Any:
    """Read any file motioncurves understands (its own format, or what ``mc.io`` reads): the clip
    ``clip_name``, by default the first. Taking the first of several says so on stderr, in one line
    naming them all, and what the reader did not keep is said on stderr as warnings, one line each
    (:func:`say_notes`); ``note=False``: neither (for callers that report it themselves, or read
    back a file they wrote), ``warn`` the warnings alone; ``strict``: a reader's note is the error."""
    from . import io as mcio

    clips = mcio.read_clips(Path(path), fmt=fmt, strict=strict)
    name, clip = mcio.pick_clip(clips, clip_name, path)
    if note if warn is None else warn:
        say_notes(verb, clips.notes)
    if note and clip_name is None and len(clips) > 1:
        print(clips_note(verb, path, clips, name), file=sys.stderr)
    return clip


def clips_note(verb: str | None, path: str, clips: dict[str, Any], kept: str) -> str:
    """The one line that says which of a file's clips a verb kept (the first) of how many."""
    names = ", ".join(repr(n) for n in clips)
    more = ", or one file each with --all --out-dir DIR" if verb == "convert" else ""
    return (f"motioncurves {verb or 'read'}: note: {path} holds {len(clips)} clips ({names}); kept the first, "
            f"{kept!r} (choose one with --clip NAME{more})")




_NUMBER = r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w])"


def _template(channel: str | None, text: str, figures: bool = False) -> str:
    """``text`` with ``channel`` and its node (the name before its last dot) as ``<channel>`` and
    ``<node>`` (the same note of many channels: ``Hips.rotateOrder xyz`` on ``Hips.Zrotation``);
    ``figures``: every number as ``#`` too (a measurement each channel has its own of)."""
    import re

    out = text
    if channel:
        out = out.replace(channel, "<channel>")
        node = channel.rpartition(".")[0]
        if node:
            out = re.sub(rf"(?<![\w.]){re.escape(node)}(?![\w])", "<node>", out)
    return re.sub(_NUMBER, "#", out) if figures else out


def _leading_figure(text: str) -> float:
    """The size of a note's first number (its measurement: ``error 3.5 at t=...``), -inf if none."""
    import re

    m = re.search(_NUMBER, text)
    return abs(float(m.group())) if m else -math.inf


def note_groups(items: Sequence[tuple[str | None, str]], *,
                over: int = SHARED_OVER) -> list[tuple[list[int], str, str]]:
    """Notes as ``(channel, text)`` pairs grouped, in their order: a note more than ``over``
    channels share is one group ``(indices, text, how)`` where the first of them appears, ``how``
    saying what differs between them: ``"same"`` nothing (the text), ``"names"`` their own names
    (the text with ``<channel>`` and ``<node>``, :func:`_template`), ``"figures"`` numbers too (a
    measurement each has its own of: the text of the one whose first figure is largest, which
    comes first in ``indices``). Every other note is a group of its own, ``([i], text, "same")``."""
    keyed: dict[str, list[int]] = {}
    for i, (ch, text) in enumerate(items):
        keyed.setdefault(_template(ch, text, figures=True) if ch else f"\0{i}", []).append(i)
    out: list[tuple[list[int], str, str]] = []
    for idx in keyed.values():
        if len(idx) > over and len({items[i][0] for i in idx}) == len(idx):
            texts = {items[i][1] for i in idx}
            named = {_template(items[i][0], items[i][1]) for i in idx}
            if len(texts) == 1:
                out.append((idx, texts.pop(), "same"))
            elif len(named) == 1:
                out.append((idx, named.pop(), "names"))
            else:  # the text of the one with the largest leading figure (an error, a distance)
                worst = max(idx, key=lambda i: _leading_figure(items[i][1]))
                out.append(([worst] + [i for i in idx if i != worst], items[worst][1], "figures"))
        else:
            out.extend(([i], items[i][1], "same") for i in idx)
    return sorted(out, key=lambda g: min(g[0]))


#: what a group's line adds where the channels' notes differ (:func:`note_groups`' ``how``)
DIFFERS = {"same": "", "names": "", "figures": "; the figures are the first-named's, the largest; each channel has "
           "its own"}


def say_notes(verb: str | None, notes: Sequence[Any]) -> None:
    """Print a reader's notes (:attr:`motioncurves.io.Clips.notes`) on stderr as warnings, one line
    each, ``motioncurves VERB: warning: FILE: channel C: ...``; a note of one kind more than three
    channels share once, ``FILE: 60 channels (a, b, c, and 57 more): ...``, with the worst figure
    and the lines where the file has lines (:func:`motioncurves.io.note_lines`)."""
    from .io._notes import note_lines

    head = f"motioncurves {verb or 'read'}: warning: "
    for line in note_lines(notes):
        print(head + line, file=sys.stderr)


def _floats(text: str, what: str) -> list[float]:
    try:
        vals = [float(x) for x in text.split(",") if x.strip() != ""]
    except ValueError:
        raise UsageError(f"{what} must be comma-separated numbers, got {text!r}") from None
    if not vals:
        raise UsageError(f"{what} is empty")
    bad = [v for v in vals if not math.isfinite(v)]
    if bad:
        raise UsageError(f"{what} must be finite numbers, got {bad[0]!r}")
    return vals


def parse_range(text: str, what: str = "--range", integer: bool = False) -> np.ndarray:
    """START:STOP[:STEP], STOP included when it falls on the grid."""
    parts = text.split(":")
    if len(parts) not in (2, 3):
        raise UsageError(f"{what} must be START:STOP or START:STOP:STEP, got {text!r}")
    try:
        nums = [float(p) for p in parts]
    except ValueError:
        raise UsageError(f"{what} must be START:STOP[:STEP] with numbers, got {text!r}") from None
    if not all(math.isfinite(x) for x in nums):
        raise UsageError(f"{what} must contain finite numbers, got {text!r}")
    start, stop = nums[0], nums[1]
    step = nums[2] if len(nums) == 3 else 1.0
    if step <= 0:
        raise UsageError(f"{what}: STEP must be > 0, got {step:g}")
    if stop < start:
        raise UsageError(f"{what}: STOP ({stop:g}) is before START ({start:g})")
    n = int(math.floor((stop - start) / step * (1 + 1e-12) + 1e-9)) + 1
    if n > 50_000_000:
        raise UsageError(f"{what} asks for {n} samples; at most 50,000,000")
    return start + np.arange(n) * step


def sample_times(args: argparse.Namespace, clip: Any) -> np.ndarray:
    if args.times is not None:
        return np.array(_floats(args.times, "--times"))
    if args.range is not None:
        return parse_range(args.range, "--range")
    if args.frames is not None:
        return np.asarray(clip.frames_to_times(parse_range(args.frames, "--frames")))
    return clip.frames_to_times(key_frames(clip))


def key_frames(clip: Any) -> np.ndarray:
    """Whole frames covering the clip's keyed range."""
    lo, hi = clip.time_range
    per = clip.fps if clip.time_unit == "second" else 1.0
    return np.arange(math.floor(lo * per + 1e-9), math.ceil(hi * per - 1e-9) + 1, dtype=float)


def select_channels(clip: Any, names: Sequence[str] | None) -> list[str]:
    if not names:
        return list(clip.names)
    for n in names:
        if n not in clip:
            raise UserError(f"no channel {n!r}; channels are: {', '.join(clip.names[:20])}"
                            + (" ..." if len(clip.names) > 20 else ""))
    from .quaternion import QuaternionCurve

    # a quaternion channel named whole is sampled as its four rows NAME.x .. NAME.w (as clip.names)
    out: list[str] = []
    for n in names:
        if isinstance(clip.channels.get(n), QuaternionCurve):
            out.extend(f"{n}.{c}" for c in "xyzw")
        else:
            out.append(n)
    return out


def _json_floats(a: np.ndarray) -> list[float | None]:
    return [None if not math.isfinite(x) else float(x) for x in a.tolist()]


# -------------------------------------------------------------------------------------------------
# verbs
# -------------------------------------------------------------------------------------------------


def cmd_sample(args: argparse.Namespace) -> int:
    clip = read_clip(args.file, args.clip, verb="sample")
    names = select_channels(clip, args.channel)
    times = sample_times(args, clip)
    if args.derivative < 0:
        raise UsageError("--derivative must be >= 0")
    if len(names) == len(clip.names) and list(names) == list(clip.names):
        values = clip.sample(times, args.derivative)
    else:
        values = np.array([np.asarray(clip[n](times, args.derivative), dtype=float).reshape(-1) for n in names])
    out = sys.stdout
    if args.format == "csv":
        import csv

        w = csv.writer(out, lineterminator="\n")
        w.writerow(["time", *names])
        # the rows as csv.writer writes them (a float's repr never needs quoting), a line per time
        rows = np.column_stack([np.asarray(times, dtype=float).reshape(-1), values.reshape(len(names), -1).T])
        out.writelines(",".join(map(repr, row)) + "\n" for row in rows.tolist())
    else:
        doc = {"times": _json_floats(times), "channels": {n: _json_floats(values[j]) for j, n in enumerate(names)}}
        json.dump(doc, out)
        out.write("\n")
    return 0


def _extrapolation_text(e: Any) -> str:
    """``cycle``, ``cycle x2 then linear``, ``cycle (seam far)``, ``linear slope 0.5``."""
    if isinstance(e, str):
        return e
    text = e["mode"]
    if "slope" in e:
        text += f" slope {e['slope']:g}"
    if "count" in e:
        text += f" x{e['count']} then {e.get('beyond', 'constant')}"
    if "seam" in e:
        text += f" (seam {e['seam']})"
    return text


def cmd_info(args: argparse.Namespace) -> int:
    """Facts about a file's clip; a file holding several clips (and no ``--clip``) lists them all
    by name, each with its facts (JSON: ``{"clips": {NAME: facts}, "notes": [...]}``; one clip: its facts and
    ``"notes"``, every note of the reader as an object of its fields, :meth:`motioncurves.io.Note.as_dict`)."""
    from . import io as mcio
    from .analysis import describe_clip

    if Path(args.file).is_dir():
        raise UserError(f"{args.file} is a directory: info describes one file; give a file in it (check "
                        f"{args.file} checks every file in it, report {args.file} --out-dir DIR reports on each)")
    from .io.cli import _format_name

    clips = mcio.read_clips(Path(args.file), fmt=_format_name(args.from_format), strict=args.strict)
    say_notes("info", clips.notes)
    notes = [n.as_dict() for n in clips.notes]  # (JSON: every note, with its fields)
    if args.clip is not None or len(clips) == 1:
        name, clip = mcio.pick_clip(clips, args.clip, args.file)
        facts = describe_clip(clip)
        if args.format == "json":
            json.dump(_json_safe({**facts, "notes": notes}), sys.stdout, indent=1, allow_nan=False)
            sys.stdout.write("\n")
            return 0
        _print_facts(args.file, clip, facts)
        return 0
    every = {name: describe_clip(clip) for name, clip in clips.items()}
    if args.format == "json":
        json.dump(_json_safe({"clips": every, "notes": notes}), sys.stdout, indent=1, allow_nan=False)
        sys.stdout.write("\n")
        return 0
    print(f"{args.file}: {len(clips)} clips: {', '.join(repr(n) for n in clips)}")
    for name, clip in clips.items():
        _print_facts(f"clip {name!r}", clip, every[name])
    return 0


def _json_safe(obj: Any) -> Any:
    """``obj`` with every non-finite float as None (JSON has no NaN or infinity)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _json_safe(obj.tolist())
    if isinstance(obj, np.generic):
        return _json_safe(obj.item())
    return obj


def json_text(obj: Any, **kw: Any) -> str:
    """``obj`` as strict JSON text (non-finite numbers as null), for ``--format json`` output."""
    return json.dumps(_json_safe(obj), allow_nan=False, **kw)


def _print_facts(title: str, clip: Any, facts: dict[str, Any]) -> None:
    print(f"{title}: {len(facts['channels'])} channels ({len(clip.names)} sampled), "
          f"fps {clip.fps:g}, time unit {clip.time_unit}")
    for name, d in facts["channels"].items():
        t0, t1 = d["time_range"]
        line = f"  {name}: {d.get('keys', d.get('control_points'))} {'keys' if 'keys' in d else 'control points'}, " \
               f"t {t0:g}..{t1:g}"
        if "value_range" in d:
            lo, hi = d["value_range"]
            line += f", values {lo:.6g}..{hi:.6g}{' ' + d['unit'] if d.get('unit') else ''}"
            ex = d["extrapolation"]
            line += f", pre {_extrapolation_text(ex['pre'])}, post {_extrapolation_text(ex['post'])}"
        print(line)
        if d.get("continuity"):
            counts = Counter(c["class"] for c in d["continuity"])
            print("    continuity at knots: " + ", ".join(f"{v} x {k}" for k, v in sorted(counts.items())))
        for o in d.get("overshoot", []):
            print(f"    warning: overshoot in segment {o['segment']} at t={o['t']:.6g}: {o['value']:.6g} "
                  f"outside [{o['low']:.6g}, {o['high']:.6g}] by {o['amount']:.3g}")


def check_one(args: argparse.Namespace) -> int:
    # every clip of the file is read (and so checked); what the reader did not keep is said
    read_clip(args.file, args.clip, note=False, warn=True, strict=bool(getattr(args, "strict", False)), verb="check")
    print("ok")
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    from . import batch

    return batch.dispatch(args, "check", check_one)


def cmd_demo(args: argparse.Namespace) -> int:
    from importlib import resources

    from . import format as fmt

    folder = resources.files("motioncurves") / "examples"
    files = sorted((p for p in folder.iterdir() if p.name.endswith(".json")), key=lambda p: p.name)
    if not files:
        raise UserError("no bundled examples found (is the package installed completely?)")
    print("motioncurves demo: sampling the bundled example clips\n")
    for f in files:
        clip = fmt.loads(f.read_bytes(), file=f.name)
        frames = key_frames(clip)
        times = clip.frames_to_times(frames)
        vals = clip.sample(times)
        vel = clip.sample(times, 1)
        print(f"{f.name}: {len(clip.names)} channels, {len(frames)} frames at {clip.fps:g} fps")
        for j, name in enumerate(clip.names):
            v = vals[j]
            print(f"  {name:<28} min {np.min(v):>10.4f}  max {np.max(v):>10.4f}  "
                  f"peak speed {np.max(np.abs(vel[j])):>9.4f}/{clip.time_unit}  "
                  f"{_sparkline(v)}")
        print()
    print("Try: motioncurves info FILE, motioncurves sample FILE --frames 0:48 --format csv")
    return 0


def cmd_museum(args: argparse.Namespace) -> int:
    """The museum of canonical and pathological curves: listed, saved as a clip, or plotted."""
    import inspect

    from . import museum

    if not (math.isfinite(args.fps) and args.fps > 0):
        raise UsageError(f"--fps must be a positive number, got {args.fps!r}")
    if args.plot:
        from .plot import require_matplotlib

        require_matplotlib()
    clip = museum.clip(fps=args.fps)
    if args.save:
        from .format import save

        save(clip, args.save)
        print(f"{args.save}: {len(clip.names)} exhibits (try: motioncurves edit {args.save})")
    if args.plot:
        from .plot import plot_gallery

        plot_gallery({name: f() for name, f in museum.exhibits().items()}, args.plot,
                     title="The motioncurves museum: canonical and pathological curves")
        print(f"{args.plot}: a plot of every exhibit")
    if not (args.save or args.plot):
        for name, f in museum.exhibits().items():
            doc = " ".join((inspect.getdoc(f) or "").split())
            print(f"{name:<24} {doc}")
    return 0


def cmd_warmup(args: argparse.Namespace) -> int:
    """Compile the evaluation kernels now, into numba's on-disk cache (for container images, CI)."""
    import time

    from . import _kernels

    if not _kernels.enabled():
        raise UserError("the compiled kernels are disabled (MOTIONCURVES_KERNELS=0)")
    start = time.perf_counter()
    ok = _kernels.load()
    st = _kernels.stats()
    if not ok:
        raise UserError(f"the compiled kernels are not available: {st['failed']}")
    took = time.perf_counter() - start
    if st["cache"] is None:
        raise UserError(f"compiled in {took:.1f} s, but there is no writable cache location (the package's "
                        "__pycache__, ~/.cache/numba, the temporary directory): every process will compile "
                        "them again; set NUMBA_CACHE_DIR to a writable directory")
    if st["compiled"]:
        how = "compiled"
    elif st.get("waited"):
        how = "compiled by another process (this one waited for it), loaded"
    else:
        how = "already compiled, loaded"
    print(f"kernels {how} in {took:.1f} s; cache: {st['cache']}")
    return 0


def _sparkline(v: np.ndarray, width: int = 32) -> str:
    bars = "▁▂▃▄▅▆▇█"
    if len(v) == 0:
        return ""
    idx = np.linspace(0, len(v) - 1, min(width, len(v))).round().astype(int)
    s = v[idx]
    lo, hi = float(np.min(s)), float(np.max(s))
    if hi - lo <= 1e-12 * max(1.0, abs(hi)):
        return bars[0] * len(s)
    q = ((s - lo) / (hi - lo) * (len(bars) - 1)).round().astype(int)
    return "".join(bars[i] for i in q)


# -------------------------------------------------------------------------------------------------
# parser
# -------------------------------------------------------------------------------------------------

VERBS: dict[str, Callable[[argparse.Namespace], int]] = {}

#: the help of ``--strict`` (convert, check, info)
_STRICT_HELP = ("what the reader does not keep (a warning on stderr: an attribute or channel not read, a layer "
                "not read ...) is an error (exit 1)")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="motioncurves", description="Animation motion curves: sample, inspect, check.")
    p.add_argument("--version", action="version", version=f"motioncurves {_version()}")
    sub = p.add_subparsers(dest="verb", metavar="VERB")
    sub.required = True

    def verb(name: str, func: Callable[[argparse.Namespace], int], help: str) -> argparse.ArgumentParser:
        sp = sub.add_parser(name, help=help, description=help)
        sp.set_defaults(func=func)
        return sp

    s = verb("sample", cmd_sample, "Sample channels at given times (JSON or CSV on stdout).")
    s.add_argument("file")
    s.add_argument("--channel", action="append", metavar="NAME", help="a channel to sample (repeatable; default all)")
    g = s.add_mutually_exclusive_group()
    g.add_argument("--times", help="comma-separated times in the clip's time unit, e.g. 0,0.5,1")
    g.add_argument("--range", help="START:STOP:STEP in the clip's time unit (STOP included on the grid)")
    g.add_argument("--frames", help="A:B[:STEP] in frames, converted with the clip's fps (B included)")
    s.add_argument("--derivative", type=int, default=0, help="derivative order (per time unit)")
    s.add_argument("--format", choices=("json", "csv"), default="json")
    s.add_argument("--clip", help="which clip of a file holding several (default: the first)")

    i = verb("info", cmd_info, "Channels, keys, ranges, continuity at each knot, overshoot warnings.")
    i.add_argument("file")
    i.add_argument("--format", choices=("text", "json"), default="text")
    i.add_argument("--clip")
    i.add_argument("--from", dest="from_format", metavar="F", help="the format of FILE (default from its extension)")
    i.add_argument("--strict", action="store_true", help=_STRICT_HELP)

    c = verb("check", cmd_check, "Validate files: prints ok, or one line naming the problem (exit 1); what the "
                                 "reader does not keep is a warning on stderr (--strict: an error).")
    c.add_argument("--clip")
    c.add_argument("--strict", action="store_true", help=_STRICT_HELP)
    from . import batch

    batch.add_io_arguments(c, transform=False)

    verb("demo", cmd_demo, "Sample and summarise the bundled example clips.")
    verb("warmup", cmd_warmup, "Compile the fast evaluation kernels now, into the cache (e.g. when building a "
                               "container image); otherwise the first large evaluation does it in the background.")
    m = verb("museum", cmd_museum, "The named canonical and pathological curves: list, --save or --plot them.")
    m.add_argument("--save", metavar="FILE", help="write every exhibit as a channel of one clip (museum.NAME)")
    m.add_argument("--plot", metavar="FILE", help="plot every exhibit (PNG, SVG or PDF by extension)")
    m.add_argument("--fps", type=float, default=24.0)
    for extra in _extra_verbs():
        extra(sub)
    return p


def _extra_verbs() -> list[Callable[[Any], None]]:
    """Verbs contributed by other modules (each registers its own subparser). These modules
    import no optional dependency at module level, so that every verb is listed whatever is
    installed; a verb whose extra is missing says so when it runs."""
    import importlib

    return [importlib.import_module(m).register
            for m in ("motioncurves.io.cli", "motioncurves.edit_cli", "motioncurves.editor.cli",
                      "motioncurves.blender_addon.cli")]


def _verb_parser(parser: argparse.ArgumentParser, verb: str) -> argparse.ArgumentParser:
    """The sub-parser of ``verb`` (for its usage line), else the main parser."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction) and verb in action.choices:
            return action.choices[verb]  # type: ignore[no-any-return]
    return parser


def _version() -> str:
    from . import __version__

    return __version__


_ANNOUNCER: Any = None


def _announce_compiles() -> None:
    """On a terminal, say (once, one line on stderr) that the kernels are being compiled: the
    library logs it on the ``motioncurves.kernels`` logger and prints nothing by itself."""
    global _ANNOUNCER
    if _ANNOUNCER is not None or not sys.stderr.isatty():
        return
    import logging

    class Once(logging.Handler):
        said = False

        def emit(self, record: logging.LogRecord) -> None:
            if record.levelno >= logging.INFO and not self.said:
                self.said = True
                print(f"motioncurves: {record.getMessage()}", file=sys.stderr, flush=True)

    _ANNOUNCER = Once(logging.INFO)
    log = logging.getLogger("motioncurves.kernels")
    log.addHandler(_ANNOUNCER)
    if log.getEffectiveLevel() > logging.INFO:
        log.setLevel(logging.INFO)


#: options whose value may start with a minus sign (a time before the first key: --range -10:2:0.5)
_TIME_OPTIONS = ("--range", "--frames", "--times")


def _negative_ranges(argv: list[str]) -> list[str]:
    """``--range -10:2:0.5`` as ``--range=-10:2:0.5`` (argparse takes a value starting with '-' that
    is not a plain number for an option)."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in _TIME_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") and len(argv[i + 1]) > 1 \
                and (argv[i + 1][1].isdigit() or argv[i + 1][1] == "."):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_negative_ranges(sys.argv[1:] if argv is None else list(argv)))
    _announce_compiles()
    args.as_command = argv is None  # the process's own command line (a verb may end the process)
    try:
        return int(args.func(args) or 0)
    except UsageError as e:
        _verb_parser(parser, args.verb).error(str(e))  # usage on stderr, exit 2
        raise  # pragma: no cover - error() exits
    except FormatError as e:
        print(str(e), file=sys.stderr)
        return 1
    except MissingExtra as e:
        print(f"motioncurves {args.verb}: {e}", file=sys.stderr)
        return 1
    except (UserError, BatchError) as e:
        print(f"motioncurves {args.verb}: {e}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # the reader went away (``| head``): stop quietly, as Unix tools do
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except (ValueError, OSError) as e:
        where = getattr(args, "file", None)
        print(f"{where}: {e}" if where else f"motioncurves: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("motioncurves: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
