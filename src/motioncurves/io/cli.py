"""The ``convert`` verb: ``motioncurves convert IN OUT [--from F] [--to F] [--clip NAME]``.

Formats come from the extensions (``.json`` motioncurves, ``.gltf``/``.glb``, ``.bvh``, ``.csv``)
or ``--from``/``--to``. A source holding several clips (a glTF file with several animations) takes
``--clip NAME`` (default: the first). Format options: ``--fps``, ``--time-unit``, ``--interp`` for
a CSV source, ``--length-unit`` for a BVH source, ``--base`` and ``--tolerance`` for a glTF target
(``--report`` prints the glTF export report as JSON on stdout; resampled channels are noted on
stderr). Bad input exits 1 with one line on stderr, and the output file is written atomically: a
failed conversion leaves an existing OUT untouched.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any

from ..cli import UserError, read_clip

__all__ = ["register", "cmd_convert"]


def register(subparsers: Any) -> None:
    """Add the ``convert`` verb to the main parser's subparsers."""
    p = subparsers.add_parser(
        "convert",
        help="Convert between motioncurves JSON, glTF 2.0, BVH, CSV, USD, Maya, FBX (read) and Lottie.",
        description="Convert IN to OUT; formats from the extensions (.json .gltf .glb .bvh .csv) "
        "or --from/--to.",
    )
    p.add_argument(
        "--from", dest="from_format", metavar="F",
        help="the format of IN (motioncurves, gltf, bvh, csv, usd, maya, fbx, lottie)"
    )
    p.add_argument("--to", dest="to_format", metavar="F", help="the format of OUT")
    p.add_argument("--clip", help="which clip of a source holding several (default: the first)")
    p.add_argument("--fps", type=float, help="CSV source: frames per second (default 24)")
    p.add_argument("--time-unit", choices=("frame", "second"), help="CSV source: the unit of the time column")
    p.add_argument("--interp", choices=("linear", "constant"), help="CSV source: the keys' interpolation")
    p.add_argument("--length-unit", help="BVH source: the unit of the position channels (e.g. cm)")
    p.add_argument(
        "--base", metavar="MODEL",
        help="glTF target: a .gltf/.glb model whose nodes the channels name; Lottie target: the Lottie "
             "document whose properties they name"
    )
    p.add_argument("--tolerance", type=float, help="glTF target: error allowed where a channel is resampled")
    p.add_argument(
        "--report", action="store_true", help="glTF target: print the export report (JSON) on stdout"
    )
    from .. import batch

    batch.add_io_arguments(p, transform=True)
    p.set_defaults(func=cmd_convert_many, file=None)


#: the extension batch outputs get for a --to format
TARGET_EXTENSIONS = {"motioncurves": ".json", "json": ".json", "gltf": ".gltf", "glb": ".glb", "bvh": ".bvh",
                     "csv": ".csv", "usd": ".usda", "usda": ".usda", "usdc": ".usdc", "maya": ".ma", "ma": ".ma",
                     "anim": ".anim", "lottie": ".json"}


def cmd_convert_many(args: argparse.Namespace) -> int:
    """``convert IN OUT``, or many inputs with ``--out-dir`` (see :mod:`motioncurves.batch`)."""
    from .. import batch

    ext = TARGET_EXTENSIONS.get((args.to_format or "json").lower())
    if ext is None:
        raise UserError(f"unknown --to format {args.to_format!r}; known: {', '.join(sorted(TARGET_EXTENSIONS))}")
    return batch.dispatch(args, "convert", cmd_convert, ext=ext)


def _format_name(fmt: str | None) -> str | None:
    if fmt is None:
        return None
    return {"json": "motioncurves", "mc": "motioncurves", "glb": "gltf"}.get(fmt.lower(), fmt.lower())


def cmd_convert(args: argparse.Namespace) -> int:
    from .. import io as mcio

    args.file = args.input  # for the main error handler
    src = mcio.format_of(args.input, _format_name(args.from_format))
    dst = mcio.format_of(args.output, _format_name(args.to_format), reading=False)
    csv_opts = {
        k: v
        for k, v in (("fps", args.fps), ("time_unit", args.time_unit), ("interp", args.interp))
        if v is not None
    }
    if csv_opts and src != "csv":
        raise UserError(f"--{next(iter(csv_opts)).replace('_', '-')} applies to a CSV source, not {src}")
    if args.length_unit is not None and src != "bvh":
        raise UserError(f"--length-unit applies to a BVH source, not {src}")
    write_opts: dict[str, Any] = {}
    if dst == "gltf" and args.to_format is not None and args.to_format.lower() in ("glb", "gltf"):
        write_opts["binary"] = args.to_format.lower() == "glb"
    if args.base is not None:
        if dst not in ("gltf", "lottie"):
            raise UserError(f"--base applies to a glTF or Lottie target, not {dst}")
        write_opts["base"] = args.base
    if args.tolerance is not None:
        if not (math.isfinite(args.tolerance) and args.tolerance > 0):
            raise UserError(f"--tolerance must be a positive number, got {args.tolerance!r}")
        write_opts["tolerance"] = args.tolerance
    if (args.tolerance is not None or args.report) and dst != "gltf":
        raise UserError(f"--tolerance and --report apply to a glTF target, not {dst}")
    if src == "csv" and csv_opts:
        if args.clip is not None:
            raise UserError("a CSV file holds a single clip: --clip does not apply")
        from .csv import read_csv

        clip = read_csv(args.input, **csv_opts)
    elif src == "bvh" and args.length_unit is not None:
        if args.clip is not None:
            raise UserError("a BVH file holds a single clip: --clip does not apply")
        from .bvh import read_bvh

        clip = read_bvh(args.input, length_unit=args.length_unit)
    else:
        clip = read_clip(args.input, args.clip, src)
    args.file = args.output
    result = mcio.write_any(clip, args.output, fmt=dst, **write_opts)
    if dst == "lottie" and isinstance(result, list):
        for note in result:
            print(f"motioncurves convert: note: {note}", file=sys.stderr)
    if dst == "gltf" and isinstance(result, dict):
        for note in result.get("notes", []):
            print(f"motioncurves convert: note: {note}", file=sys.stderr)
        for aname, anim in result.get("animations", {}).items():
            for name, ch in anim.get("channels", {}).items():
                if ch.get("method") == "resampled":
                    print(
                        f"motioncurves convert: note: {aname}/{name} resampled to {ch['keys']} "
                        f"{ch['interpolation']} keys, max error {ch['max_error']:.3g}",
                        file=sys.stderr,
                    )
        if args.report:
            json.dump(result, sys.stdout, indent=1, allow_nan=False, default=float)
            sys.stdout.write("\n")
    return 0
