"""The ``convert`` verb: ``motioncurves convert IN OUT [--from F] [--to F] [--clip NAME]``.

Formats come from the extensions (those of :data:`motioncurves.io.FORMATS`:
``.json``/``.mc`` motioncurves, ``.gltf``/``.glb``, ``.bvh``, ``.csv``, ``.usda``/``.usdc``/``.usd``,
``.ma``/``.anim``, ``.fbx`` read only; Lottie is a ``.json`` told by its content, or ``--to lottie``)
or ``--from``/``--to``; an output extension nothing writes is a usage error (exit 2) listing the
writable ones. A source holding several clips (a glTF file with several animations, an
FBX file's stacks) keeps them all when the target holds several too (glTF); to a one-clip format
it takes ``--clip NAME``, by default the first, and then says on stderr, in one line, which it
kept of how many, naming them; ``--all --out-dir DIR`` writes one file per clip instead
(``--name`` with ``{clip}``, default ``{stem}_{clip}{ext}``). What the reader did not keep
(:attr:`motioncurves.io.Clips.notes`) is said on stderr as warnings, one line each (a note more
than three channels share once, with the count); ``--strict``, for every source, makes the first
the error. Format options: ``--fps``, ``--time-unit`` (``frame``/``frames`` or
``second``/``seconds``), ``--interp`` for a CSV source, ``--length-unit`` for a BVH source, ``--base`` and
``--tolerance`` for a glTF target, ``--max-error DEGREES`` for a USD or Maya target (a rotation
(quaternion) channel is written as Euler angles ``rotateX/Y/Z`` in degrees, within that angle,
measured on the file read back), ``--frames A:B``, ``--step S`` and ``--max-rows N`` for
a CSV target (the rows sampled; more than :data:`motioncurves.io.csv.MAX_ROWS` are refused unless
``--max-rows`` allows them). ``--report`` for every target: the writer's report as JSON on stdout
(per channel the error measured on the file written and read back, USD through pxr.Ts too, and
notes on what the format cannot hold; infinite figures are ``null`` with a note); the notes also
go to stderr (a note more than three channels share, their names aside, once with the count, for
every target). Bad input exits 1 with one line on stderr, and the output file is
written atomically: a failed conversion leaves an existing OUT untouched.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from typing import Any

import numpy as np

from ..errors import UsageError

__all__ = ["register", "cmd_convert", "cmd_to_euler"]


def register(subparsers: Any) -> None:
    """Add the ``convert`` verb to the main parser's subparsers."""
    from .. import io as mcio

    read_only = [e for e in mcio.extensions() if e not in mcio.extensions(writable=True)]
    p = subparsers.add_parser(
        "convert",
        help="Convert between motioncurves JSON, glTF 2.0, BVH, CSV, USD, Maya, FBX (read) and Lottie.",
        description="Convert IN to OUT; formats from the extensions (" + " ".join(mcio.extensions(writable=True))
        + (f"; read only: {' '.join(read_only)}" if read_only else "")
        + "; a Lottie document is a .json file, told by its content when read, --to lottie when written) "
        "or --from/--to.",
    )
    p.add_argument(
        "--from", dest="from_format", metavar="F",
        help=f"the format of IN ({', '.join(mcio.READERS)})"
    )
    p.add_argument("--to", dest="to_format", metavar="F", help=f"the format of OUT ({', '.join(mcio.WRITERS)})")
    p.add_argument("--clip", help="which clip of a source holding several (default: the first; a glTF target "
                                  "keeps them all)")
    p.add_argument("--all", action="store_true",
                   help="write every clip of a source holding several to its own file (needs --out-dir DIR; "
                        "--name with {clip})")
    p.add_argument("--fps", type=float, help="CSV source: frames per second (default 24)")
    p.add_argument("--time-unit", choices=tuple(TIME_UNIT_NAMES), metavar="{frame,second}",
                   help="CSV source: the unit of the time column (frames or seconds also)")
    p.add_argument("--interp", choices=("linear", "constant"), help="CSV source: the keys' interpolation")
    p.add_argument("--length-unit", help="BVH source: the unit of the position channels (e.g. cm)")
    p.add_argument(
        "--base", metavar="MODEL",
        help="glTF target: a .gltf/.glb model whose nodes the channels name; Lottie target: the Lottie "
             "document whose properties they name"
    )
    p.add_argument("--tolerance", type=float, help="glTF target: error allowed where a channel is resampled")
    p.add_argument("--max-error", type=float, metavar="DEGREES",
                   help="USD or Maya target: the largest rotation error, in degrees, where a rotation (quaternion) "
                        "channel is written as Euler angles (default 1e-4; a rotation measured over it is refused)")
    p.add_argument(
        "--report", action="store_true",
        help="print the writer's report (JSON) on stdout: per channel the error measured on the file written, "
             "read back (USD through pxr.Ts too), and notes on what the format cannot hold"
    )
    p.add_argument("--strict", action="store_true",
                   help="what the reader does not keep, said as a warning on stderr (an unknown or unsupported Maya "
                        "attribute, a glTF channel, USD attribute or FBX layer not read ...), is an error (exit 1)")
    p.add_argument("--frames", metavar="A:B", help="CSV target: the first and last frame sampled (default: the "
                                                   "whole frames covering the keys)")
    p.add_argument("--step", type=float, metavar="FRAMES", help="CSV target: sample every FRAMES (default 1)")
    p.add_argument("--max-rows", type=int, metavar="N",
                   help="CSV target: allow up to N rows (default 1,000,000; a longer sampling is refused)")
    from .. import batch

    batch.add_io_arguments(p, transform=True)
    p.set_defaults(func=cmd_convert_many, file=None)

    p = subparsers.add_parser(
        "to-euler",
        help="Split rotation (quaternion) channels into Euler-angle channels NODE.rx/ry/rz in degrees.",
        description="Write IN's rotation (quaternion) channels as three Euler-angle channels each (NODE.rx, "
        "NODE.ry, NODE.rz in degrees; continuous, keyed at the rotation's keys plus what --max-error needs), "
        "and say the rotation error measured on the curves written.",
    )
    p.add_argument("--order", default="xyz", choices=("xyz", "yzx", "zxy", "xzy", "yxz", "zyx"),
                   help="rotation order, Maya's rotateOrder names: the first axis acts first (default xyz)")
    p.add_argument("--max-error", type=float, metavar="DEGREES",
                   help="the largest rotation error, in degrees (default 1e-4)")
    p.add_argument("--channel", action="append", metavar="NAME",
                   help="a rotation channel to split (repeatable; default every rotation channel)")
    p.add_argument("--clip", help="which clip of a file holding several (default: the first)")
    p.add_argument("--from", dest="from_format", metavar="F", help="the format of IN")
    p.add_argument("--to", dest="to_format", metavar="F", help="the format of OUT")
    p.add_argument("--strict", action="store_true",
                   help="what the reader does not keep, said as a warning on stderr, is an error (exit 1)")
    batch.add_io_arguments(p, transform=True)
    p.set_defaults(func=cmd_to_euler_many, file=None)


def cmd_to_euler_many(args: argparse.Namespace) -> int:
    """``to-euler IN OUT``, or many inputs with ``--out-dir``."""
    from .. import batch

    ext = TARGET_EXTENSIONS.get((args.to_format or "json").lower())
    if ext is None:
        raise UsageError(f"unknown --to format {args.to_format!r}; known: {', '.join(sorted(TARGET_EXTENSIONS))}")
    return batch.dispatch(args, "to-euler", cmd_to_euler, ext=ext)


def cmd_to_euler(args: argparse.Namespace) -> int:
    """Split rotation channels into Euler-angle channels; report the measured rotation error."""
    from .. import io as mcio
    from ..errors import FormatError
    from ..euler import DEFAULT_MAX_ANGLE, split_rotations
    from ..quaternion import QuaternionCurve

    args.file = args.input
    if args.max_error is not None and not (math.isfinite(args.max_error) and args.max_error > 0):
        raise UsageError(f"--max-error must be a positive number of degrees, got {args.max_error!r}")
    limit = DEFAULT_MAX_ANGLE if args.max_error is None else float(args.max_error)
    from ..cli import clips_note, say_notes

    src = mcio.format_of(args.input, _format_name(args.from_format))
    clips = mcio.read_clips(args.input, fmt=src, strict=bool(getattr(args, "strict", False)))
    say_notes("to-euler", clips.notes)  # what the reader did not keep, as convert says it
    name, clip = mcio.pick_clip(clips, args.clip, args.input)
    if args.clip is None and len(clips) > 1:
        print(clips_note("to-euler", args.input, clips, name), file=sys.stderr)
    rot = [n for n, ch in clip.channels.items() if isinstance(ch, QuaternionCurve)]
    names = rot if not args.channel else args.channel
    for n in names:
        if n not in rot:
            raise FormatError(f"{n!r} is not a rotation (quaternion) channel"
                              + (f"; rotation channels: {', '.join(rot[:8])}" if rot else "; the clip has none"),
                              file=args.input, channel=n)
    out, splits = split_rotations(clip, names, order=args.order, max_angle=limit)
    over = [(n, e) for n, e in splits.items() if math.degrees(e.max_error) > limit]
    if over and args.max_error is not None:
        n, e = over[0]
        raise FormatError(f"cannot write rotation {n!r} as Euler angles within {limit:g} degrees: measured "
                          f"{math.degrees(e.max_error):.3g} degrees at t={e.at:g}"
                          + (" (near gimbal lock the angles turn without bound)" if e.notes else "")
                          + "; allow a larger --max-error", file=args.input, channel=n)
    args.file = args.output
    dst = _target_format(args.output, _format_name(args.to_format, "--to"))
    mcio.write_any(out, args.output, fmt=dst)
    worst = max(splits.items(), key=lambda kv: kv[1].max_error, default=None)
    added = sum(e.extra_keys for e in splits.values())
    head = (f"motioncurves to-euler: {len(splits)} rotation channel{'s' if len(splits) != 1 else ''} as Euler "
            f"angles (order {args.order}), {added} keys added for the tolerance")
    if worst is not None:
        head += (f"; largest rotation error {math.degrees(worst[1].max_error):.3g} degrees ({worst[0]} at "
                 f"t={worst[1].at:g}; tolerance {limit:g})")
    print(head, file=sys.stderr)
    for n, e in over:
        print(f"motioncurves to-euler: note: {n}: rotation error {math.degrees(e.max_error):.3g} degrees is over "
              f"the tolerance {limit:g}", file=sys.stderr)
    return 0


#: the extension batch outputs get for a --to format
TARGET_EXTENSIONS = {"motioncurves": ".json", "json": ".json", "gltf": ".gltf", "glb": ".glb", "bvh": ".bvh",
                     "csv": ".csv", "usd": ".usda", "usda": ".usda", "usdc": ".usdc", "maya": ".ma", "ma": ".ma",
                     "anim": ".anim", "lottie": ".json"}


def cmd_convert_many(args: argparse.Namespace) -> int:
    """``convert IN OUT``, or many inputs with ``--out-dir`` (see :mod:`motioncurves.batch`)."""
    from .. import batch

    ext = TARGET_EXTENSIONS.get((args.to_format or "json").lower())
    if ext is None:
        raise UsageError(f"unknown --to format {args.to_format!r}; known: {', '.join(sorted(TARGET_EXTENSIONS))}")
    return batch.dispatch(args, "convert", cmd_convert, ext=ext)


def _target_format(path: str, fmt: str | None) -> str:
    """The format of an output file; an extension (or format) nothing writes is a usage error (exit 2)
    naming the writable extensions, from the registry (:func:`motioncurves.io.extensions`)."""
    from pathlib import Path

    from .. import io as mcio

    known = ", ".join(mcio.extensions(writable=True))
    if fmt is None:
        suffix = Path(path).suffix.lower()
        if suffix not in mcio.extensions():
            raise UsageError(f"{path}: cannot tell the output format from the extension {suffix!r} "
                             f"(known: {known}); name it with --to")
    name = mcio.format_of(path, fmt, reading=False)
    if name not in mcio.WRITERS:
        raise UsageError(f"{path}: motioncurves cannot write {name} files (writable: {known})")
    return name


def _format_name(fmt: str | None, option: str = "--from") -> str | None:
    """A ``--from``/``--to`` value as a format name; an unknown one is a usage error (exit 2)."""
    if fmt is None:
        return None
    from .. import io as mcio

    name = {"json": "motioncurves", "mc": "motioncurves", "glb": "gltf"}.get(fmt.lower(), fmt.lower())
    if name not in mcio.FORMATS:
        raise UsageError(f"unknown {option} format {fmt!r}; known: {', '.join(mcio.FORMATS)}")
    return name


def _clip_file_name(name: str, taken: set[str]) -> str:
    """A clip's name as a file-name part (letters, digits, ``._-``), unique among ``taken``."""
    base = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") or "clip"
    out, i = base, 2
    while out in taken:
        out, i = f"{base}_{i}", i + 1
    taken.add(out)
    return out


def _csv_target_options(args: argparse.Namespace, dst: str) -> dict[str, Any]:
    given = [flag for flag, v in (("--frames", args.frames), ("--step", args.step), ("--max-rows", args.max_rows))
             if v is not None]
    if not given:
        return {}
    if dst != "csv":
        raise UsageError(f"{', '.join(given)} appl{'y' if len(given) > 1 else 'ies'} to a CSV target, not {dst}")
    opts: dict[str, Any] = {}
    if args.frames is not None:
        parts = args.frames.split(":")
        try:
            a, b = (float(x) for x in parts) if len(parts) == 2 else (math.nan, math.nan)
        except ValueError:
            a = b = math.nan
        if not (math.isfinite(a) and math.isfinite(b)):
            raise UsageError(f"--frames must be A:B (first and last frame, numbers), got {args.frames!r}")
        if b < a:
            raise UsageError(f"--frames: the last frame ({b:g}) is before the first ({a:g})")
        opts["frame_range"] = (a, b)
    if args.step is not None:
        if not (math.isfinite(args.step) and args.step > 0):
            raise UsageError(f"--step must be a positive number of frames, got {args.step!r}")
        opts["step"] = float(args.step)
    if args.max_rows is not None:
        if args.max_rows < 1:
            raise UsageError(f"--max-rows must be >= 1, got {args.max_rows}")
        opts["max_rows"] = int(args.max_rows)
    return opts


#: ``--time-unit`` (CSV source) and ``retime --unit``: either spelling, singular or plural
TIME_UNIT_NAMES = {"frame": "frame", "frames": "frame", "second": "second", "seconds": "second"}


def _read_source(args: argparse.Namespace, src: str) -> dict[str, Any]:
    """Every clip of IN by name (``{"": clip}`` for a one-clip format), read with the source options;
    what the reader did not keep is said on stderr, one line each (``--strict``: the error)."""
    from .. import io as mcio
    from ..cli import say_notes

    csv_opts = {
        k: v
        for k, v in (("fps", args.fps), ("time_unit", args.time_unit), ("interp", args.interp))
        if v is not None
    }
    if csv_opts and src != "csv":
        raise UsageError(f"--{next(iter(csv_opts)).replace('_', '-')} applies to a CSV source, not {src}")
    if "time_unit" in csv_opts:
        csv_opts["time_unit"] = TIME_UNIT_NAMES[csv_opts["time_unit"]]
    if args.length_unit is not None:
        if src != "bvh":
            raise UsageError(f"--length-unit applies to a BVH source, not {src}")
        from .bvh import METRES

        if args.length_unit.lower() not in METRES:
            raise UsageError(f"unknown --length-unit {args.length_unit!r}; known: "
                            f"{', '.join(u for u in METRES if len(u) <= 2)} (or their names, e.g. centimetres)")
        csv_opts["length_unit"] = args.length_unit
    if csv_opts and args.clip is not None:
        raise UsageError(f"a {src.upper()} file holds a single clip: --clip does not apply")
    clips = mcio.read_clips(args.input, fmt=src, strict=bool(getattr(args, "strict", False)), **csv_opts)
    say_notes("convert", clips.notes)
    if args.clip is not None:
        name, clip = mcio.pick_clip(clips, args.clip, args.input)
        return {name: clip}
    return dict(clips)


def cmd_convert(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .. import io as mcio
    from ..cli import clips_note

    args.file = args.input  # for the main error handler
    every_clip = bool(getattr(args, "all", False))
    if every_clip and args.clip is not None:
        raise UsageError("give --clip NAME (one clip) or --all (every clip), not both")
    src = mcio.format_of(args.input, _format_name(args.from_format))
    dst = _target_format(args.output.replace("{clip}", "clip"), _format_name(args.to_format, "--to"))
    write_opts: dict[str, Any] = {}
    if dst == "gltf" and args.to_format is not None and args.to_format.lower() in ("glb", "gltf"):
        write_opts["binary"] = args.to_format.lower() == "glb"
    if args.base is not None:
        if dst not in ("gltf", "lottie"):
            raise UsageError(f"--base applies to a glTF or Lottie target, not {dst}")
        write_opts["base"] = args.base
    if args.tolerance is not None:
        if not (math.isfinite(args.tolerance) and args.tolerance > 0):
            raise UsageError(f"--tolerance must be a positive number, got {args.tolerance!r}")
        write_opts["tolerance"] = args.tolerance
    if args.tolerance is not None and dst != "gltf":
        raise UsageError(f"--tolerance applies to a glTF target, not {dst}")
    if args.max_error is not None:
        if dst not in ("usd", "maya"):
            raise UsageError(f"--max-error applies to a USD or Maya target (rotations written as Euler angles), "
                             f"not {dst}")
        if not (math.isfinite(args.max_error) and args.max_error > 0):
            raise UsageError(f"--max-error must be a positive number of degrees, got {args.max_error!r}")
        write_opts["max_angle"] = float(args.max_error)
    write_opts.update(_csv_target_options(args, dst))
    clips = _read_source(args, src)
    if every_clip:  # one file per clip: OUT (from --out-dir and --name) holds "{clip}"
        taken: set[str] = set()
        for name, clip in clips.items():
            out = args.output.replace("{clip}", _clip_file_name(name or Path(args.input).stem, taken))
            args.file = out
            _print_result(args, dst, mcio.write_any(clip, out, fmt=dst, **write_opts), clip, out)
        return 0
    args.file = args.output
    if len(clips) > 1 and dst in MULTI_CLIP_TARGETS:  # every clip, one animation each
        result = mcio.write_any(clips, args.output, fmt=dst, **write_opts)
    else:
        name, clip = next(iter(clips.items()))
        if len(clips) > 1:
            print(clips_note("convert", args.input, clips, name), file=sys.stderr)
        result = mcio.write_any(clip, args.output, fmt=dst, **write_opts)
        _print_result(args, dst, result, clip, args.output)
        return 0
    _print_result(args, dst, result)
    return 0


#: target formats whose files hold several clips (a clip per glTF animation)
MULTI_CLIP_TARGETS = frozenset({"gltf"})


def _print_result(args: argparse.Namespace, dst: str, result: Any, clip: Any = None,
                  out: str | None = None) -> None:
    """A writer's notes on stderr, and with ``--report`` its report (JSON) on stdout; a
    motioncurves document is measured here (read back against the clip). A note more than three
    channels share (the same text, their own names aside) is said once, with the count and the
    first names (:func:`motioncurves.cli.note_groups`), for every target."""
    from ..cli import DIFFERS, SHARED_OVER, channels_text, note_groups

    if dst == "motioncurves" and clip is not None and out is not None:
        from .. import io as mcio
        from .readback import report_of_file

        result = report_of_file(clip, mcio.read_any(out, fmt="motioncurves"), target="a motioncurves document",
                                holds="every key as it is")
    if dst == "gltf" and isinstance(result, dict):
        for note in result.get("notes", []):
            print(f"motioncurves convert: note: {note}", file=sys.stderr)
        resampled: dict[str, list[tuple[str, dict[str, Any]]]] = {}  # by interpolation
        for aname, anim in result.get("animations", {}).items():
            for name, ch in anim.get("channels", {}).items():
                if ch.get("method") == "resampled":
                    resampled.setdefault(str(ch.get("interpolation")), []).append((f"{aname}/{name}", ch))
        for interp, chans in resampled.items():
            if len(chans) <= SHARED_OVER:
                for name, ch in chans:
                    print(f"motioncurves convert: note: {name} resampled to {ch['keys']} {interp} keys, "
                          f"max error {ch['max_error']:.3g}", file=sys.stderr)
                continue
            keys = [int(ch["keys"]) for _, ch in chans]
            errs = [(float(ch["max_error"]), name) for name, ch in chans
                    if isinstance(ch.get("max_error"), (int, float)) and math.isfinite(ch["max_error"])]
            worst = f", largest error {max(errs)[0]:.3g} ({max(errs)[1]})" if errs else ""
            print(f"motioncurves convert: note: {channels_text([n for n, _ in chans])} resampled to "
                  f"{min(keys)}{'' if min(keys) == max(keys) else f'-{max(keys)}'} {interp} keys{worst} "
                  "(--report lists each)", file=sys.stderr)
    elif isinstance(result, dict):
        renamed = {name: entry["name_in_file"] for name, entry in result.items()
                   if isinstance(entry, dict) and entry.get("name_in_file") is not None}
        eulers = {name: entry["euler"] for name, entry in result.items()
                  if isinstance(entry, dict) and isinstance(entry.get("euler"), dict)}
        maya_names = {name: entry["maya_name"] for name, entry in result.items()
                      if isinstance(entry, dict) and isinstance(entry.get("maya_name"), str)}
        said: list[tuple[str | None, str]] = []  # (channel, note): a note many channels share is said once
        for name, entry in result.items():
            for note in entry.get("notes", []) if isinstance(entry, dict) else []:
                if name in renamed and note.startswith("read back as "):
                    continue  # said once below
                if name in maya_names and note.startswith("written as Maya's "):
                    continue  # said once below
                if name in eulers and note.startswith("rotation (quaternion) written as Euler angles"):
                    continue  # said once for all of them below
                said.append((name, note))
        for idx, note, how in note_groups(said):
            if len(idx) == 1:
                print(f"motioncurves convert: note: {said[idx[0]][0]}: {note}", file=sys.stderr)
            else:
                print(f"motioncurves convert: note: {channels_text([said[i][0] for i in idx])}: {note} "
                      f"(--report lists each{DIFFERS[how]})", file=sys.stderr)
        if dst == "bvh":
            print(f"motioncurves convert: note: {_worst_line(result)}", file=sys.stderr)
        if eulers:  # one line for every rotation written as Euler angles (--report has each channel's)
            print(f"motioncurves convert: note: {_euler_summary(eulers)}", file=sys.stderr)
        if maya_names:  # the channels written to Maya's own attributes, in one line
            pairs = ", ".join(f"{a} -> {b}" for a, b in list(maya_names.items())[:4])
            more = f", and {len(maya_names) - 4} more" if len(maya_names) > 4 else ""
            n = len(maya_names)
            print(f"motioncurves convert: note: {n} channel{'s' if n != 1 else ''} written as Maya attributes "
                  f"({pairs}{more}; motioncurves reads them back by their own names, recorded in the file; "
                  "--report lists each as maya_name)", file=sys.stderr)
        if renamed:  # the renaming the target format forces, in one line (each entry's notes say why)
            pairs = ", ".join(f"{a} -> {b if isinstance(b, str) else ' '.join(b)}"
                              for a, b in list(renamed.items())[:4])
            more = f", and {len(renamed) - 4} more" if len(renamed) > 4 else ""
            print(f"motioncurves convert: note: {dst} renames {len(renamed)} channel{'s' if len(renamed) != 1 else ''}"
                  f" when read back ({pairs}{more}; --report lists each as name_in_file)", file=sys.stderr)
    if args.report:
        json.dump(json_report(result), sys.stdout, indent=1, allow_nan=False)
        sys.stdout.write("\n")


def _worst_line(report: dict[str, Any]) -> str:
    """One line for a BVH writer's report: the largest error measured on the file read back
    (value, channel, time) over the channels written; BVH has no tolerance (one sample a frame)."""
    errs = {n: e for n, e in report.items() if isinstance(e, dict) and isinstance(e.get("max_error"), (int, float))
            and math.isfinite(e["max_error"]) and e.get("keys", 0)}
    if not errs:
        return "no channel written to measure"
    worst = max(errs, key=lambda n: float(errs[n]["max_error"]))
    e = errs[worst]
    at = e.get("at")
    unit = " rad" if worst.endswith(".rotation") else ""
    return (f"largest error read back {float(e['max_error']):.3g}{unit} ({worst}"
            + (f", t={float(at):g}" if isinstance(at, (int, float)) else "")
            + f"; over {len(errs)} channels measured between frames; tolerance: none, BVH holds one sample "
              "per frame; --report lists each channel)")


def _euler_summary(eulers: dict[str, dict[str, Any]], shown: int = 3) -> str:
    """One line for the rotation (quaternion) channels a writer stored as Euler angles: how many,
    the first ``shown`` by name, their orders, the keys added and the largest rotation error read
    back (from each report entry's ``euler`` record)."""
    names = list(eulers)
    listed = ", ".join(names[:shown]) + (f", and {len(names) - shown} more" if len(names) > shown else "")
    orders = sorted({str(e.get("order")) for e in eulers.values()})
    added = sum(int(e.get("extra_keys", 0)) for e in eulers.values())
    worst = max(names, key=lambda n: float(eulers[n].get("max_error_deg", 0.0)))
    w = eulers[worst]
    n = len(names)
    return (f"{n} rotation (quaternion) channel{'s' if n != 1 else ''} written as Euler angles in degrees "
            f"({listed}), rotation order{'s' if len(orders) != 1 else ''} {', '.join(orders)}, {added} "
            f"key{'s' if added != 1 else ''} added for the tolerance; largest rotation error read back "
            f"{float(w.get('max_error_deg', 0.0)):.3g} degrees ({worst}; tolerance "
            f"{float(w.get('tolerance_deg', 0.0)):.3g}); --report lists each channel")


def json_report(report: Any) -> Any:
    """A writer's report as valid JSON: every infinite or NaN number becomes ``null``, and the
    entry that held it says so in its ``notes`` (``max_error`` is infinite where a reader could
    not evaluate the file, or a channel was not written)."""

    def clean(x: Any, said: list[str], key: str) -> Any:
        if isinstance(x, float) and not math.isfinite(x):
            said.append(f"{key} is {'infinite' if math.isinf(x) else 'not a number'} (written as null)")
            return None
        if isinstance(x, dict):
            inner: list[str] = []
            out = {k: clean(v, inner, str(k)) for k, v in x.items()}
            if inner:
                if isinstance(out.get("notes"), list):
                    out["notes"] = [*out["notes"], *inner]
                else:
                    said.extend(f"{key}.{n}" for n in inner)
            return out
        if isinstance(x, (list, tuple)):
            return [clean(v, said, key) for v in x]
        if isinstance(x, (np.floating, np.integer)):
            return clean(x.item(), said, key)
        return x

    return clean(report, [], "report")
