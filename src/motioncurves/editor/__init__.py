"""The curve editor: ``motioncurves edit FILE`` serves a graph editor to the browser.

The server (:mod:`.server`, Starlette on uvicorn, 127.0.0.1 only) keeps the truth: the clip, its
undo history and the file; the front end (plain ES modules and a canvas, under ``static/``, no
build step) draws the Bézier segments the server computed (:mod:`.geometry`) and sends edits
(:mod:`.ops`) over one WebSocket. See docs/editor.md.
"""

from __future__ import annotations

from typing import Any

__all__ = ["create_app", "serve", "require_extra"]


def require_extra() -> None:
    """Raise :class:`motioncurves.errors.MissingExtra` unless the editor's server packages
    (the ``[editor]`` extra: starlette, uvicorn, websockets) are installed."""
    from ..errors import require

    for module in ("starlette", "uvicorn", "websockets"):
        require(module, "editor", "the graph editor")


def create_app(path: Any, token: str, **kw: Any) -> Any:
    """The ASGI app for one file and one token (see :func:`.server.create_app`)."""
    require_extra()
    from .server import create_app as _create

    return _create(path, token, **kw)


def serve(file: Any, **kw: Any) -> int:
    require_extra()
    from .server import serve as _serve

    return _serve(file, **kw)
