"""The ``motioncurves edit FILE`` verb (registered by :mod:`motioncurves.cli`)."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any

EDITABLE_SUFFIXES = (".json", ".mc")


def register(subparsers: Any) -> None:
    """Add the ``edit`` verb to the main parser's subparsers."""
    p = subparsers.add_parser(
        "edit", help="Edit a clip's curves in the browser (a local graph editor).",
        description="Start the curve editor on FILE: a local server on 127.0.0.1 whose URL (with a secret "
                    "token) is printed as the first line; the default browser opens it unless --no-browser. "
                    "A new FILE is created on first save.")
    p.add_argument("file", metavar="FILE")
    p.add_argument("--port", type=_port, default=0, help="port on 127.0.0.1, 0..65535 (default 0: a random "
                   "free port)")
    p.add_argument("--no-browser", action="store_true", help="do not open a browser; just print the URL")
    p.add_argument("--scene", metavar="MODEL", help="a glTF scene (.gltf, .glb) for the 3-D preview: its nodes are "
                   "driven by the clip's NODE.translation.x, NODE.rotation, ... channels (default: the glTF file "
                   "the clip was read from, when it is beside it)")
    p.set_defaults(func=cmd_edit)


def _port(text: str) -> int:
    """``--port``: a decimal integer in 0..65535 (anything else is a usage error, exit 2)."""
    if not (text.isascii() and text.isdigit()) or int(text) > 65535:
        raise argparse.ArgumentTypeError(f"must be a port number 0..65535, got {text!r}")
    return int(text)


def cmd_edit(args: argparse.Namespace) -> int:
    """Every error reads ``motioncurves edit: PATH: reason`` (the CLI adds the verb)."""
    from ..errors import FormatError, UserError

    path = Path(args.file)
    if path.is_dir():
        raise UserError(f"{args.file}: is a directory")
    if path.suffix.lower() not in EDITABLE_SUFFIXES:
        raise UserError(f"{args.file}: the editor edits motioncurves files (.json, .mc); "
                        "convert other formats first")
    if path.exists() and not path.is_file():  # a FIFO or a device: reading it could block forever
        raise UserError(f"{args.file}: not a regular file (the editor edits files)")
    from ..io import format_of

    if path.exists() and format_of(path) == "lottie":
        raise UserError(f"{args.file}: a Lottie animation; the editor edits motioncurves files: "
                        f"motioncurves convert {args.file} clip.json, then edit clip.json")
    from . import require_extra

    require_extra()
    scene = None
    if args.scene is not None:
        scene = Path(args.scene)
        if scene.suffix.lower() not in (".gltf", ".glb"):
            raise UserError(f"{args.scene}: a 3-D scene (--scene) must be a glTF file (.gltf or .glb)")
        if not scene.is_file():
            raise UserError(f"{args.scene}: no such file (--scene)")
    from .server import serve

    try:
        code = serve(path, port=args.port, open_browser=not args.no_browser, scene=scene)
    except FormatError as e:
        named = e.file or args.file
        if Path(named).absolute() == path.absolute():
            named = args.file  # as the user wrote it
        reason = str(FormatError(e.message, channel=e.channel, key=e.key, field=e.field))
        raise UserError(f"{named}: {reason}") from None
    except OSError as e:
        if e.errno is not None and e.filename is None:
            raise UserError(f"cannot listen on 127.0.0.1:{args.port}: {e.strerror}") from None
        raise
    if getattr(args, "as_command", False):
        # The server has stopped, the unsaved changes are in the recovery copy (said on stderr),
        # the lock and the temporary files are gone: nothing is left that the user needs. The
        # interpreter's own teardown (freeing the clip and its draw models, finalising numpy, scipy,
        # numba and LLVM, the libraries' exit handlers) took 0.4-0.5 s at load 14 and seconds at
        # load 25, after the stop the user asked for: the command ends here instead, so that a
        # stop takes at most what docs/editor.md says. (Called as a function, it returns.)
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    return code
