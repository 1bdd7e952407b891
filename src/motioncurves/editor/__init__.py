"""The curve editor: ``motioncurves edit FILE`` serves a graph editor to the browser.

The server (:mod:`.server`, Starlette on uvicorn, 127.0.0.1 only) keeps the truth: the clip, its
undo history and the file; the front end (plain ES modules and a canvas, under ``static/``, no
build step) draws the Bézier segments the server computed (:mod:`.geometry`) and sends edits
(:mod:`.ops`) over one WebSocket. See docs/editor.md.
"""

from __future__ import annotations

import os
from typing import Any

__all__ = ["create_app", "serve", "require_extra"]


def require_extra() -> None:
    r"""Check that the editor's server packages are installed.

    Raises
    ------
    MissingExtra
        When starlette, uvicorn or websockets is missing: an ``ImportError`` whose one-line message
        names the command, ``pip install 'motioncurves[editor]'``.

    Notes
    -----
    The command line turns the error into that one line and exit status 1, never a traceback; the
    core install does not pull the server packages in.

    References
    ----------
    .. [1] motioncurves documentation, "The curve editor" (``docs/editor.md``).
    .. [2] Starlette, https://www.starlette.io/; uvicorn, https://www.uvicorn.org/ (the ASGI server).

    Examples
    --------
    >>> from motioncurves import editor
    >>> editor.require_extra()  # installed here: nothing happens
    """
    from ..errors import require

    for module in ("starlette", "uvicorn", "websockets"):
        require(module, "editor", "the graph editor")


def create_app(path: str | os.PathLike[str], token: str, **kw: Any) -> Any:
    r"""The editor's ASGI app for one file and one secret token.

    Parameters
    ----------
    path : str or os.PathLike
        The clip file the editor edits (created on first save when it does not exist).
    token : str
        The secret every request must carry (the URL's ``#token=``, a Bearer header).
    **kw
        ``port``, ``on_ready``, ``limits``, ``scene`` of :func:`.server.create_app`.

    Returns
    -------
    object
        The ASGI application (served by uvicorn, or tested with Starlette's ``TestClient``).

    Raises
    ------
    MissingExtra
        Without the ``[editor]`` extra.

    Notes
    -----
    The server keeps the truth (the clip, its undo history, the file); the browser draws what the
    server computed and sends edits over one WebSocket; every edit calls
    :mod:`motioncurves.edit`, the same maths as the library and the command line. It listens on
    127.0.0.1 only.

    References
    ----------
    .. [1] motioncurves documentation, "The curve editor" (``docs/editor.md``).
    .. [2] Starlette, https://www.starlette.io/; uvicorn, https://www.uvicorn.org/ (the ASGI server).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import editor
    >>> mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])}).save("ball.json")
    >>> app = editor.create_app("ball.json", "secret-token")
    >>> callable(app)
    True
    """
    require_extra()
    from .server import create_app as _create

    return _create(path, token, **kw)


def serve(file: str | os.PathLike[str], **kw: Any) -> int:
    r"""Run the editor on a file until interrupted (``motioncurves edit FILE``); print the URL first.

    Parameters
    ----------
    file : str or os.PathLike
        The clip file.
    **kw
        ``port`` (0: any free one), ``open_browser`` (default True), ``scene`` (a glTF file for the
        3-D preview).

    Returns
    -------
    int
        0, or 128 + the number of the signal that stopped it (Ctrl+C, SIGTERM).

    Raises
    ------
    MissingExtra
        Without the ``[editor]`` extra.

    Notes
    -----
    Either way of stopping says where unsaved changes are kept (a recovery copy written after every
    edit); saves are atomic.

    References
    ----------
    .. [1] motioncurves documentation, "The curve editor" (``docs/editor.md``).
    .. [2] Starlette, https://www.starlette.io/; uvicorn, https://www.uvicorn.org/ (the ASGI server).

    Examples
    --------
    >>> import signal, subprocess, sys, time, urllib.error, urllib.request
    >>> import motioncurves as mc
    >>> mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)])}).save("ball.json")
    >>> cmd = "from motioncurves import editor; raise SystemExit(editor.serve('ball.json', open_browser=False))"
    >>> p = subprocess.Popen([sys.executable, "-c", cmd], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    >>> url = p.stdout.readline().strip()
    >>> url.startswith("http://127.0.0.1:")
    True
    >>> def answers(u):
    ...     try:
    ...         urllib.request.urlopen(u, timeout=1)
    ...     except urllib.error.HTTPError:
    ...         return True
    ...     except OSError:
    ...         return False
    ...     return True
    >>> for _ in range(600):
    ...     if answers(url.split("#")[0]):
    ...         break
    ...     time.sleep(0.1)
    >>> p.send_signal(signal.SIGTERM)
    >>> p.wait()  # SIGTERM is a clean stop
    0
    """
    require_extra()
    from .server import serve as _serve

    return _serve(file, **kw)
