"""The editor's requests on one session, whatever carries them.

The front end (``static/js``) speaks one protocol over either transport: the server's WebSocket
(:mod:`.server`) or a notebook widget's comm (:mod:`.notebook`). Requests are JSON objects
``{"id": ..., "op": ..., ...}``; answers are binary frames (:func:`frame`: a little-endian uint32
header length, the JSON header, padding to 8 bytes, then the float64 arrays of the channels the
header describes, see :mod:`.geometry`). :class:`EditorService` answers every request
synchronously, on the calling thread; the transports decide where that thread runs, how long
it may take and who receives what (:class:`Answer`).

Operations (``op``): ``hello`` (the whole document), ``preview`` (an edit, not committed: a drag
in progress; with ``"delta": true`` the reply carries only the rows of each channel model that
the edit changed, see :func:`model_delta`), ``commit``, ``undo``, ``redo``, ``restore_recovery``, ``discard_recovery``,
``revert`` (the current models of some channels), ``save``, ``reload``, ``state`` and
``report`` (the motion report's flags; the server runs it aside, see :meth:`EditorService.report`).
The edits themselves are :mod:`.ops`' (which calls :mod:`motioncurves.edit`), applied by
:class:`.session.EditorSession`.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import struct
import threading
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import FormatError
from . import geometry
from .ops import EditError
from .session import EditorSession, Outcome, Ticket

__all__ = ["Answer", "EditorService", "ReportCache", "frame", "model_delta", "request_id", "MAX_ID", "TIME_LIMITED"]

log = logging.getLogger("motioncurves.editor")

#: Longest request id echoed back.
MAX_ID = 64
#: The requests a transport should give a time limit (an abandoned one never commits).
TIME_LIMITED = frozenset({"preview", "commit"})


def frame(header: dict[str, Any], data: bytes = b"") -> bytes:
    """One answer: uint32 header length, JSON header, zero padding to 8 bytes, data."""
    h = json.dumps(header, allow_nan=False, separators=(",", ":")).encode()
    pad = (-(4 + len(h))) % 8
    return struct.pack("<I", len(h)) + h + b" " * pad + data


def request_id(msg: dict[str, Any]) -> Any:
    """The request's id as it may be echoed back (an int within 2**53, or a short string), else None."""
    msg_id = msg.get("id")
    if isinstance(msg_id, bool) or not isinstance(msg_id, (int, str, type(None))) or (
            isinstance(msg_id, str) and len(msg_id) > MAX_ID) or (
            isinstance(msg_id, int) and abs(msg_id) > 2**53):
        return None
    return msg_id


@dataclass
class Answer:
    """What one request sends: ``reply`` to the page that asked, ``update`` to every other page
    showing the document, ``everyone`` to all of them (the asking page included, after the reply)."""

    reply: bytes
    update: bytes | None = None
    everyone: bytes | None = None


class ReportCache:
    """The motion report's flags (:func:`motioncurves.report.motion_report`) per channel, kept
    for unchanged channels: after an edit only the edited channels are analysed again. Each
    channel is analysed on its own over the clip's frame range (the report's thresholds are per
    channel), so the flags equal those of the whole clip's report."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.flags: dict[str, tuple[Any, Any, list[dict[str, Any]]]] = {}

    def compute(self, clip: Any) -> list[dict[str, Any]] | None:
        try:
            from ..report import motion_report
        except ImportError:
            return None
        from ..clip import Clip

        if not clip.channels:
            return []
        lo, hi = clip.time_range
        per = clip.fps if clip.time_unit == "second" else 1.0
        window = (lo * per, hi * per, clip.fps, clip.time_unit)
        out: list[dict[str, Any]] = []
        with self.lock:
            for name, ch in clip.channels.items():
                hit = self.flags.get(name)
                if hit is None or hit[0] is not ch or hit[1] != window:
                    sub = Clip({name: ch}, fps=clip.fps, time_unit=clip.time_unit)
                    try:
                        flags = motion_report(sub, frames=(window[0], window[1])).to_dict().get("flags", [])
                    except (ValueError, KeyError, FormatError):
                        flags = []
                    hit = (ch, window, [_flag(f) for f in flags])
                    self.flags[name] = hit
                out.extend(hit[2])
            for stale in [n for n in self.flags if n not in clip.channels]:
                del self.flags[stale]
        return out


def _flag(f: dict[str, Any]) -> dict[str, Any]:
    kind = str(f.get("kind", "flag"))
    return {"channel": f.get("channel"), "t0": f.get("t0"), "t1": f.get("t1"), "kind": kind,
            "message": str(f.get("detail", "")), "severity": "error" if kind == "discontinuity" else "warning"}


def model_delta(old: geometry.ChannelModel, new: geometry.ChannelModel
                ) -> tuple[geometry.ChannelModel, dict[str, int]] | None:
    """``new`` as the rows that differ from ``old`` (bit for bit: NaN and -0.0 included), or None
    when it is not a change of the same kind of model.

    For the keys (and alike the segments, whose count may change where an eased or approximated
    segment is split anew) the rows both share at the start (``k0`` of them) and at the end
    (``nkeys_old - k1``) are kept: ``new.keys`` is ``old.keys[:k0]``, the model's key rows as cut
    here, then ``old.keys[k1:]``. Returns the cut model and the patch ``{k0, k1, s0, s1, nkeys,
    nseg}`` (``nkeys``, ``nseg``: the counts of ``new``)."""
    if old.kind != new.kind or old.name != new.name:
        return None

    def shared(a: Any, b: Any) -> tuple[int, int]:
        a, b = np.ascontiguousarray(a, "<f8"), np.ascontiguousarray(b, "<f8")
        m = min(len(a), len(b))
        if m == 0 or a.shape[1:] != b.shape[1:]:
            return 0, 0
        ai, bi = a.view("<i8"), b.view("<i8")
        same = (ai[:m] == bi[:m]).all(axis=1)
        head = int(m if same.all() else same.argmin())
        tail_same = (ai[len(a) - m:] == bi[len(b) - m:]).all(axis=1)[::-1]
        tail = int(m if tail_same.all() else tail_same.argmin())
        return head, min(tail, m - head)

    kh, kt = shared(old.keys, new.keys)
    sh, st = shared(old.segs, new.segs)
    nk, ns = int(new.keys.shape[0]), int(new.segs.shape[0])
    cut = dataclasses.replace(new, keys=new.keys[kh:nk - kt], segs=new.segs[sh:ns - st])
    return cut, {"k0": kh, "k1": int(old.keys.shape[0]) - kt, "s0": sh, "s1": int(old.segs.shape[0]) - st,
                 "nkeys": nk, "nseg": ns}


class EditorService:
    """Answers the front end's requests on one :class:`.session.EditorSession` (thread-safe: the
    session's lock orders the edits; :meth:`error_frame` and the ``state`` request never wait for it)."""

    def __init__(self, session: EditorSession) -> None:
        self.session = session
        self.reports = ReportCache()
        self._doc: tuple[int, bytes] | None = None
        self._doc_lock = threading.Lock()

    # -- frames -------------------------------------------------------------------------------
    def hello(self, kind: str = "hello") -> bytes:
        """The whole document: every channel's draw model (the page's ``/document``, a ``reset``)."""
        s = self.session
        with s.lock:
            descs, data = geometry.pack(s.models(), compact=True)
            header = {"type": kind, "tables": geometry.tables(), "order": s.order(), "channels": descs,
                      "state": s.state(), "version": s.revision}
        return frame(header, data)

    def document(self) -> bytes:
        """The ``document`` frame, built once per revision however many ask for it."""
        with self._doc_lock:
            hit = self._doc
            if hit is not None and hit[0] == self.session.revision:
                return hit[1]
            rev = self.session.revision
            payload = self.hello("document")
            self._doc = (rev, payload)
            return payload

    def greeting(self) -> bytes:
        """What a page gets when it connects: the state, and where to fetch the document (the page
        fetches it while it connects). Never waits for the session's lock."""
        s = self.session
        return frame({"type": "hello", "document": "/document", "version": s.revision, "state": s.state()})

    def outcome_frame(self, kind: str, out: Outcome, msg_id: Any = None, preview_clip: Any = None,
                      extra: dict[str, Any] | None = None, delta: bool = False) -> bytes:
        """A ``reply`` or ``update``: the draw models of the channels ``out`` changed (of
        ``preview_clip`` when given, a drag's uncommitted result), removals, order, selection.

        ``delta`` (a preview whose page holds the current revision): a channel whose model keeps
        its key and segment counts is sent as the rows that differ from the current model's
        (:func:`model_delta`), its descriptor's ``patch`` naming them."""
        s = self.session
        with s.lock:
            clip = preview_clip if preview_clip is not None else s.clip
            models: list[geometry.ChannelModel] = []
            patches: list[dict[str, int] | None] = []
            for name in out.changed:
                if name in clip.channels:
                    if preview_clip is None:
                        got = s.models([name])
                        models.extend(got)
                        patches.extend([None] * len(got))
                    else:
                        ch = clip.channels[name]
                        new = geometry.channel_models(name, ch, s.key_ids(ch))
                        olds = {m.name: m for m in s.models([name])} if delta and name in s.clip.channels else {}
                        for m in new:
                            cut = model_delta(olds[m.name], m) if m.name in olds else None
                            models.append(m if cut is None else cut[0])
                            patches.append(None if cut is None else cut[1])
            # whole models in the compact layout, the rows of a patch as they are (model.js patchedChannel)
            descs, data = geometry.pack(models, compact=[p is None for p in patches])
            for d, patch in zip(descs, patches, strict=True):
                if patch is not None:
                    d.update(nkeys=patch["nkeys"], nseg=patch["nseg"], patch=patch)
            # rev: the revision these channel models are of (a page keeps the newest per channel)
            header: dict[str, Any] = {"type": kind, "ok": True, "channels": descs, "removed": out.removed,
                                      "state": s.state(), "rev": s.revision}
            if out.order_changed or out.removed:
                header["order"] = list(clip.names)
            if msg_id is not None:
                header["id"] = msg_id
            if out.select is not None:
                header["select"] = out.select
            if out.info:
                header["info"] = out.info
            if extra:
                header.update(extra)
        return frame(header, data)

    def error_frame(self, msg_id: Any, message: str, code: str = "error") -> bytes:
        """An error reply (never waits for the session's lock)."""
        return frame({"type": "reply", "id": msg_id, "ok": False, "error": message, "code": code,
                      "state": self.session.state()})

    def replies(self, out: Outcome, msg_id: Any) -> Answer:
        """The reply to the editing page and the update for the others."""
        reply = self.outcome_frame("reply", out, msg_id)
        update = self.outcome_frame("update", Outcome(out.changed, out.removed, out.order_changed))
        return Answer(reply, update)

    def state_frame(self, msg_id: Any) -> bytes:
        """A reply that carries the session's state only."""
        return frame({"type": "reply", "id": msg_id, "ok": True, "state": self.session.state()})

    def report(self, msg_id: Any) -> bytes:
        """The motion report's flags of the current clip (slow on a big clip: run it aside)."""
        spans = self.reports.compute(self.session.clip)
        return frame({"type": "reply", "id": msg_id, "ok": True, "report": spans, "available": spans is not None})

    # -- requests -----------------------------------------------------------------------------
    def answer(self, op: Any, msg: dict[str, Any], msg_id: Any, ticket: Ticket | None = None) -> Answer:
        """Carry out one request; raises :class:`.ops.EditError` or :class:`FormatError` when it
        cannot be (nothing changed). With a ``ticket`` (previews and commits under a time limit),
        a commit happens only if the transport has not abandoned it."""
        s = self.session
        if op == "hello":
            return Answer(self.hello())
        if op == "preview":
            with s.lock:  # (the delta is against the revision the page holds: the current one)
                out, clip = s.preview(msg.get("edit"), base=msg.get("base"))
                delta = msg.get("delta") is True and msg.get("base") == s.revision
                return Answer(self.outcome_frame("reply", out, msg_id, clip, {"preview": True}, delta=delta))
        if op == "commit":
            with s.lock:  # the replies show the revision this edit made
                out = s.commit(msg.get("edit"), msg.get("sel"), ticket=ticket, base=msg.get("base"),
                               client=msg.get("client"))
                return self.replies(out, msg_id)
        if op in ("undo", "redo", "restore_recovery"):
            with s.lock:
                if op == "undo":
                    out = s.undo(msg.get("client"))
                elif op == "redo":
                    out = s.redo(msg.get("client"))
                else:
                    out = s.restore_recovery(msg.get("sel"), msg.get("client"))
                return self.replies(out, msg_id)
        if op == "revert":
            names = msg.get("channels")
            if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
                raise EditError("channels must be a list of names")
            chans = s.clip.channels
            return Answer(self.outcome_frame("reply", Outcome([n for n in dict.fromkeys(names) if n in chans]),
                                             msg_id))
        if op == "save":
            reply = self.outcome_frame("reply", s.save(bool(msg.get("force", False))), msg_id)
            return Answer(reply, update=frame({"type": "state", "state": s.state()}))
        if op == "reload":
            s.reload()
            reset = self.hello("reset")
            return Answer(self.state_frame(msg_id), everyone=reset)
        if op == "discard_recovery":
            s.discard_recovery()
            return Answer(self.state_frame(msg_id))
        if op == "state":
            return Answer(self.state_frame(msg_id))
        if op == "report":
            return Answer(self.report(msg_id))
        raise EditError(f"unknown request {str(op)[:MAX_ID]!r}")

    def respond(self, msg: Any) -> Answer:
        """:meth:`answer` for a decoded message, with errors as error replies (a transport that
        runs every request on one thread, such as the notebook widget's kernel)."""
        if not isinstance(msg, dict):
            return Answer(self.error_frame(None, "a message must be an object"))
        msg_id = request_id(msg)
        try:
            return self.answer(msg.get("op"), msg, msg_id)
        except (EditError, FormatError) as e:
            return Answer(self.error_frame(msg_id, str(e)))
        except Exception as e:  # noqa: BLE001 - a bug must not cost the user the editor
            log.exception("editor request %r failed", msg.get("op"))
            return Answer(self.error_frame(msg_id, f"internal error ({type(e).__name__}: {e}); nothing was changed",
                                           "internal"))
