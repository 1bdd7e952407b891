"""The ``motioncurves blender-addon -o motioncurves_blender.zip`` verb (registered by :mod:`motioncurves.cli`)."""

from __future__ import annotations

import argparse
import sys
from typing import Any


def register(subparsers: Any) -> None:
    """Add the ``blender-addon`` verb to the main parser's subparsers."""
    p = subparsers.add_parser(
        "blender-addon", help="Build the Blender extension (a zip for Blender 4.2+) from the installed package.",
        description="Write the motioncurves Blender extension: blender_manifest.toml, the add-on and the wheels of "
                    "motioncurves and (unless --no-editor) of the editor's pure-Python dependencies, all taken from "
                    "this installation (no network). Install it in Blender with Edit > Preferences > Get Extensions "
                    "> Install from Disk, or `blender --command extension install-file -r user_default -e OUT`.")
    p.add_argument("-o", "--output", metavar="OUT", default="motioncurves_blender.zip",
                   help="the zip to write (default: motioncurves_blender.zip)")
    p.add_argument("--no-editor", action="store_true",
                   help="leave out the editor's dependencies (starlette, uvicorn, websockets, ...)")
    p.set_defaults(func=cmd_blender_addon)


def cmd_blender_addon(args: argparse.Namespace) -> int:
    from ..errors import UserError
    from .build import build_extension

    if not str(args.output).lower().endswith(".zip"):
        raise UserError(f"{args.output}: the extension is a .zip file")
    try:
        built = build_extension(args.output, editor=not args.no_editor)
    except OSError as e:
        raise UserError(f"{args.output}: {e.strerror or e}") from e
    for note in built.notes:
        print(f"motioncurves blender-addon: note: {note}", file=sys.stderr)
    print(f"{built.path} ({len(built.wheels)} wheels: {', '.join(built.wheels)})")
    return 0
