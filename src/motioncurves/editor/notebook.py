"""The curve editor as a notebook widget (anywidget): ``mc.widget(clip)`` or ``clip.edit()``.

The widget shows the same front end as ``motioncurves edit`` (graph editor, dope sheet, 3-D
preview; the page's ES modules bundled into one module, ``static/vendor/widget.bundle.js``, by
``js/build.mjs``) in the cell's output, inside a frame of its own so that its styles and keys
stay out of the notebook's. The kernel is the server: the page's requests travel over the
widget's comm (anywidget's ``model.send`` and ``msg:custom``) instead of HTTP and a WebSocket,
and are answered by the server's own :class:`.service.EditorService` on an
:class:`.session.EditorSession` without a file, so every edit is :mod:`.ops`' and
:mod:`motioncurves.edit`'s, as in the server. There is no server of ours and no token: the
notebook's own connection (authenticated by Jupyter) carries everything.

The comm protocol, page to kernel: JSON ``{"view": V, "id": N, "op": ..., ...}`` where ``V``
names the page (one widget may be shown in several outputs) and ``op`` is one of the service's
requests or ``connect`` (answered with the greeting) and ``get`` (``path``: ``/document`` or
``/scene.json``, answered with the resource's bytes). Kernel to page: ``{"view": V}`` (a reply
for page ``V`` only), ``{"skip": V}`` (an update for every page but ``V``) or ``{}`` (for every
page), with the service's binary frame as the message's one buffer; ``get`` replies add
``"status"`` and ``"type"``.

Two-way: :attr:`CurveEditorWidget.clip` is the very :class:`~motioncurves.clip.Clip` given or
last assigned; an edit in the page replaces it with the new clip and notifies the observers of
``"clip"``; assigning it, or :attr:`~CurveEditorWidget.time`, redraws every page.
"""

from __future__ import annotations

import concurrent.futures
import json
import os
import time
import warnings
import weakref
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import anywidget
import traitlets

from ..clip import Clip
from . import scenefile, sessionlock
from .ops import EditError
from .service import Answer, EditorService, request_id
from .session import EditorSession, recovery_path

__all__ = ["CurveEditorWidget", "widget", "BUNDLE"]

#: The undo history every page of a widget and Python share (the page's tab id in a notebook).
TAB = "notebook"

#: The page's modules as one ES module (built by js/build.mjs from static/js; package data).
BUNDLE = Path(__file__).parent / "static" / "vendor" / "widget.bundle.js"


class CurveEditorWidget(anywidget.AnyWidget):  # type: ignore[misc]
    """The curve editor on one clip, shown in a notebook cell.

    Parameters
    ----------
    clip : Clip or path-like
        The clip to edit (kept as given: :attr:`clip` is that very object until an edit replaces
        it), or a motioncurves JSON file, which is then read, edited and saved as
        ``motioncurves edit`` does (recovery copy beside it).
    name : str, optional
        The name the editor shows for a clip without a file.
    height : int, optional
        The height of the editor in the output, in CSS pixels.
    preview : bool or None, optional
        Open with the 3-D preview shown (True) or hidden (False); None: as the user chose last,
        else shown when the channels drive something it can draw.
    layout : {"graph", "dope", "split"} or None, optional
        The views it opens with: the graph editor, the dope sheet, or the graph above the dope
        sheet; None: as the user chose last. (The page's layout follows the output's width: under
        1100 px the key panel and the 3-D preview go under the graph whatever the layout, at 480
        px and under one of them, or the channel list, chosen by tabs; the toolbar stays on one
        line, what it has no room for in its More row.)
    scene : path-like, optional
        A glTF file (``.gltf``/``.glb``) the 3-D preview shows, as ``motioncurves edit --scene``;
        default: the glTF file a clip file was read from, when it lies beside it.
    **kw
        Passed to :class:`anywidget.AnyWidget`.

    Raises
    ------
    TypeError
        When ``clip`` is neither a Clip nor a path.
    motioncurves.errors.FormatError
        When the file (or the scene file) cannot be read (as ``motioncurves edit`` reports it).

    Warns
    -----
    UserWarning
        When another editor session (``motioncurves edit`` or another widget) has the file
        open: this widget then keeps its unsaved changes in a recovery copy of its own, and a
        save over the other session's save asks to be confirmed, as in ``motioncurves edit``.

    Notes
    -----
    Every edit in the page is a request the kernel answers with the server's operations; a drag
    sends previews (the dragged channels' draw models come back, never the whole document) and
    one commit. Undo and redo (the toolbar, Ctrl+Z, :meth:`undo`) are the widget's own history,
    Python's assignments to :attr:`clip` included.

    References
    ----------
    .. [1] anywidget: custom Jupyter widgets from one ES module, https://anywidget.dev

    Examples
    --------
    >>> import motioncurves as mc                                   # doctest: +SKIP
    >>> w = mc.widget(mc.load("bouncing_ball.json"))                # doctest: +SKIP
    >>> w.observe(lambda change: print(change["new"]), "clip")      # doctest: +SKIP
    >>> w.time = 12.5                                               # doctest: +SKIP
    """

    _esm = BUNDLE
    #: The playhead, in the clip's time unit (frames or seconds): set it to move the page's playhead.
    time = traitlets.Float(0.0).tag(sync=True)
    #: The editor's height in the output (CSS pixels).
    height = traitlets.Int(560).tag(sync=True)
    #: The page's selection: [[channel, [key index, ...]], ...] (read :attr:`selection`).
    _selection: Any = traitlets.List([]).tag(sync=True)
    #: The 3-D preview shown (True), hidden (False) or as chosen before (None) when a page opens.
    _preview: Any = traitlets.Bool(None, allow_none=True).tag(sync=True)
    #: The views a page opens with ("graph", "dope", "split"; None: as chosen before).
    _layout: Any = traitlets.Unicode(None, allow_none=True).tag(sync=True)
    #: Frames per clip time unit (the page's playhead is in frames).
    _fpu = traitlets.Float(1.0).tag(sync=True)

    def __init__(self, clip: Clip | str | os.PathLike[str], *, name: str = "notebook clip", height: int = 560,
                 preview: bool | None = None, layout: str | None = None, scene: str | os.PathLike[str] | None = None,
                 **kw: Any) -> None:
        if layout not in (None, "graph", "dope", "split"):
            raise ValueError(f"layout must be 'graph', 'dope' or 'split', not {layout!r}")
        lock: sessionlock.EditLock | None = None
        if isinstance(clip, Clip):
            session = EditorSession(None, clip=clip, name=name)
        elif isinstance(clip, (str, os.PathLike)):
            session, lock = _open_file(Path(clip))
        else:
            raise TypeError(f"widget() edits a motioncurves Clip or a file, not {type(clip).__name__}")
        try:
            self._scene, note = scenefile.find(session.clip, session.path, scene)
        except BaseException:
            if lock is not None:
                lock.release()
            raise
        self._scene_note = note
        session.scene_nodes = self._scene.nodes if self._scene is not None else None
        super().__init__(height=height, _preview=preview, _layout=layout, **kw)
        #: the file's editing lock (sessionlock), released when the widget closes or the kernel ends
        self._unlock = weakref.finalize(self, lock.release) if lock is not None else None
        self._session = session
        self._service = EditorService(session)
        self._clip = session.clip
        self._fpu = _fpu(session.clip)
        self._aside = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="widget-report")
        #: Messages and bytes sent to the pages (what the traffic measurements read).
        self.traffic = {"messages": 0, "bytes": 0}
        #: Wall-clock times (time.time()) of the first opening's steps in the kernel (benchmarks).
        self.timings: dict[str, float] = {}
        #: Seconds the kernel took to answer the page's requests, by op (the last 200 of each;
        #: what the round-trip measurements set against the page's figures).
        self.handling: dict[str, list[float]] = {}
        self.on_msg(self._on_msg)
        # the document (every channel's draw model) is built aside while the output shows the
        # widget and its page starts, so that it is ready, or nearly, when the page asks for it
        # (EditorService.document builds it once per revision: the page's request waits for this)
        self._aside.submit(self._service.document)

    # -- the Python side ------------------------------------------------------------------------
    @property
    def clip(self) -> Clip:
        """The clip being edited: the very object given or last assigned, or the one the last
        edit in the page made. Assigning it makes it the document (one undoable step) and
        redraws the pages; observers of ``"clip"`` are told of every change."""
        return self._clip

    @clip.setter
    def clip(self, clip: Clip) -> None:
        out = self._session.assign(clip, "Set the clip from Python", client=TAB)
        if clip is self._clip:
            return
        self._deliver(Answer(b"", everyone=self._service.outcome_frame("update", out)), None)
        self._sync_clip()

    @property
    def selection(self) -> dict[str, tuple[int, ...]]:
        """The keys selected in the page: channel name -> key indices into ``clip`` (in order).
        Components of a rotation channel are named ``channel.qw`` etc. as in the page."""
        out: dict[str, tuple[int, ...]] = {}
        for item in self._selection:
            if isinstance(item, (list, tuple)) and len(item) == 2 and isinstance(item[0], str):
                out[item[0]] = tuple(int(i) for i in item[1])
        return out

    @property
    def session(self) -> EditorSession:
        """The editing session (undo history, revision, state)."""
        return self._session

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the clip to ``path`` (motioncurves JSON) atomically, as the editor saves: a
        temporary file beside it renamed over it, so a failed save leaves the file as it was.
        The page's Save button saves there from then on. Returns the path written."""
        try:
            self._session.save_as(path)
        except EditError as e:
            raise OSError(str(e)) from None
        self._deliver(Answer(b"", everyone=self._service.state_frame(None)), None)
        assert self._session.path is not None
        return self._session.path

    def undo(self) -> None:
        """Undo the most recent edit (of the page, or an assignment to :attr:`clip`)."""
        self._from_python({"op": "undo", "client": TAB})

    def redo(self) -> None:
        """Redo the most recently undone edit."""
        self._from_python({"op": "redo", "client": TAB})

    def _from_python(self, msg: dict[str, Any]) -> None:
        answer = self._service.answer(msg["op"], msg, None)
        self._deliver(Answer(b"", everyone=answer.update or answer.everyone), None)
        self._sync_clip()

    def _sync_clip(self) -> None:
        new = self._session.clip
        old = self._clip
        if new is old:
            return
        self._clip = new
        self._fpu = _fpu(new)
        self.notify_change(traitlets.Bunch(name="clip", old=old, new=new, owner=self, type="change"))

    # -- the page's requests ---------------------------------------------------------------------
    def _post(self, content: dict[str, Any], payload: bytes) -> None:
        self.traffic["messages"] += 1
        self.traffic["bytes"] += len(payload) + len(json.dumps(content))
        self.send(content, buffers=[payload])

    def _deliver(self, answer: Answer, view: Any) -> None:
        if answer.reply:
            self._post({"view": view}, answer.reply)
        if answer.update is not None:
            self._post({"skip": view}, answer.update)
        if answer.everyone is not None:
            self._post({}, answer.everyone)

    def _on_msg(self, _widget: Any, content: Any, buffers: Any) -> None:
        if not isinstance(content, Mapping):
            return
        content = {**content, "client": TAB}  # one history per widget, whichever page edits
        view = content.get("view")
        op = content.get("op")
        if op == "connect":
            self._post({"view": view}, self._service.greeting())
        elif op == "get":
            self._get(view, content)
        elif op == "report":
            msg_id = request_id(content)
            self._aside.submit(self._report, view, msg_id)
        else:
            t0 = time.perf_counter()
            self._deliver(self._service.respond(content), view)
            self._sync_clip()
            took = self.handling.setdefault(str(op), [])
            took.append(time.perf_counter() - t0)
            del took[:-200]

    def _report(self, view: Any, msg_id: Any) -> None:
        try:
            payload = self._service.report(msg_id)
        except Exception as e:  # noqa: BLE001 - reported in the page, never lost in a thread
            payload = self._service.error_frame(msg_id, f"the motion report failed ({e})")
        self._post({"view": view}, payload)

    def _get(self, view: Any, content: Mapping[str, Any]) -> None:
        path, msg_id = content.get("path"), request_id(dict(content))
        head: dict[str, Any] = {"view": view, "id": msg_id, "status": 200}
        if path == "/document":
            self.timings.setdefault("kernel: document asked", time.time())
            payload, head["type"] = self._service.document(), "application/octet-stream"
            self.timings.setdefault("kernel: document built", time.time())
        elif path == "/scene.json":
            with self._session.lock:
                clip = self._session.clip
            desc = scenefile.description(clip, self._scene, self._scene_note)
            if self._scene is not None:  # what the page fetches over the comm (wire.js HostWire.urlModifier)
                desc["files"] = sorted(self._scene.files)
            payload, head["type"] = json.dumps(desc, allow_nan=False).encode(), "application/json"
        elif isinstance(path, str) and self._scene is not None and self._scene.file_for(path) is not None:
            self._aside.submit(self._scene_asset, head, path)  # (a big file is read off the kernel's thread)
            return
        else:
            payload, head["status"] = b"not found\n", 404
        self._post(head, payload)
        if path == "/document":
            self.timings.setdefault("kernel: document sent", time.time())

    def _scene_asset(self, head: dict[str, Any], path: str) -> None:
        """One file of the glTF scene (read as the editor server serves it: only a regular file
        still inside the scene's folder, at most scenefile.MAX_FILE bytes)."""
        assert self._scene is not None
        note = "not found"
        try:
            data = self._scene.read(path)
        except OSError as e:  # scenefile.Refused included
            data, note = None, f"not served: {e}"
        if data is None:
            head["status"] = 404
            self._post(head, f"{note}\n".encode())
            return
        ext = Path(path).suffix.lower()
        head["type"] = {".gltf": "model/gltf+json", ".glb": "model/gltf-binary", ".bin": "application/octet-stream",
                        ".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg",
                        ".webp": "image/webp"}.get(ext, "application/octet-stream")
        self._post(head, data)

    def close(self) -> None:
        aside = getattr(self, "_aside", None)  # (absent when __init__ failed)
        if aside is not None:
            aside.shutdown(wait=False, cancel_futures=True)
        unlock = getattr(self, "_unlock", None)
        if unlock is not None:
            unlock()
        super().close()


def _open_file(path: Path) -> tuple[EditorSession, sessionlock.EditLock]:
    """The editing session of a file, with its lock taken as ``motioncurves edit`` takes it: when
    another live session holds it, this one warns and keeps its recovery copy apart."""
    where = path.absolute()
    lock = sessionlock.acquire(where, recovery_path(where))
    try:
        if lock.other is None:
            return EditorSession(where), lock
        own = sessionlock.session_recovery_path(where, os.getpid())
        since = time.strftime("%H:%M", time.localtime(lock.other.started))
        who = "a widget of this kernel" if lock.other.pid == os.getpid() else f"pid {lock.other.pid}"
        warnings.warn(f"{path}: another editor session ({who}, since {since}) has this file open; this widget "
                      f"keeps its unsaved changes in {own.name} (a save over the other session's save asks to be "
                      "confirmed)", UserWarning, stacklevel=4)
        return EditorSession(where, recovery_file=own), lock
    except BaseException:
        lock.release()
        raise


def _fpu(clip: Clip) -> float:
    return float(clip.fps) if clip.time_unit == "second" else 1.0


def widget(clip: Clip | str | os.PathLike[str], **kw: Any) -> CurveEditorWidget:
    """The curve editor on ``clip`` as a notebook widget.

    Parameters
    ----------
    clip : Clip or path-like
        The clip to edit, or a motioncurves JSON file.
    **kw
        ``name``, ``height``, ``preview``, ``scene``, ``layout`` (see :class:`CurveEditorWidget`).

    Returns
    -------
    CurveEditorWidget
        The widget (show it as a cell's last expression, or with ``IPython.display.display``).

    Notes
    -----
    ``motioncurves.widget(clip)`` and ``clip.edit()`` call this.

    References
    ----------
    .. [1] anywidget, https://anywidget.dev

    Examples
    --------
    >>> from motioncurves.editor.notebook import widget   # doctest: +SKIP
    >>> w = widget(clip)                                  # doctest: +SKIP
    """
    return CurveEditorWidget(clip, **kw)
