"""One editing session of one file: the clip, undo and redo, saving, recovery, disk watching.

The session owns the truth the browser shows. Its clip is immutable; every committed edit pushes
the previous clip on the undo stack (one step per gesture: a drag sends previews, which change
nothing, then one commit). After every change the current document is written atomically to a
recovery copy beside the file (``.NAME.recovery.json``), removed on save and offered when the
file is next opened, so nothing is lost if the server or the browser dies. Saving is atomic
(:func:`motioncurves.format.write_atomic`) and refuses to overwrite a file that changed on disk
since it was opened or last saved, unless forced.

Threads: every public method takes the session's lock, except :meth:`EditorSession.state`, which
never waits for it (the server's event loop calls it; while an edit holds the lock it returns the
state published by the last change). An edit either happens completely (clip, undo step, recovery
copy) or not at all: the new document is serialised before anything changes, and an edit the
server gave up waiting for (a :class:`Ticket` abandoned after its time limit) is not committed.
A file opened through a symbolic link is saved through it (the link's target is replaced
atomically, the link kept); the disk watcher reads only regular files, and never more than the
size it expects.
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
import threading
import time
import weakref
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import format as fmt
from ..clip import Clip
from ..errors import FormatError
from . import geometry, ops
from .ops import EditError

RECOVERY_VERSION = 1
MAX_UNDO = 500
#: The undo history keeps at most this many keys in the channels its steps changed (older steps
#: are forgotten first): a cheap request such as a fine bake must not pile up gigabytes.
MAX_HISTORY_KEYS = 2_000_000


def recovery_path(path: Path) -> Path:
    """Where the recovery copy of ``path`` lives: ``.NAME.recovery.json`` beside it."""
    return path.with_name(f".{path.name}.recovery.json")


@dataclass(frozen=True)
class DiskSignature:
    mtime_ns: int
    size: int
    sha256: str


class NotARegularFile(OSError):
    """The path names a FIFO, a device or a directory: the editor reads regular files only."""


def read_regular(path: Path, limit: int | None = None) -> tuple[os.stat_result, bytes | None]:
    """``(stat, bytes)`` of the regular file at ``path`` (symbolic links followed), read without
    blocking on a FIFO or device (``O_NONBLOCK``; anything but a regular file raises
    :class:`NotARegularFile` before a byte is read). ``bytes`` is None when the file holds more
    than ``limit`` bytes: nothing beyond ``limit + 1`` bytes is ever read."""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_CLOEXEC", 0)
    fd = os.open(path, flags)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise NotARegularFile(f"{path} is not a regular file")
        if limit is not None and st.st_size > limit:
            return st, None
        want = None if limit is None else limit + 1
        chunks: list[bytes] = []
        got = 0
        while want is None or got < want:
            b = os.read(fd, 1 << 20 if want is None else min(1 << 20, want - got))
            if not b:
                break
            chunks.append(b)
            got += len(b)
        if limit is not None and got > limit:
            return st, None
        return st, b"".join(chunks)
    finally:
        os.close(fd)


def _signature(path: Path, limit: int | None = None) -> DiskSignature | None:
    try:
        st, data = read_regular(path, limit)
    except FileNotFoundError:
        return None
    if data is None:
        return None
    return DiskSignature(st.st_mtime_ns, st.st_size, hashlib.sha256(data).hexdigest())


class Ticket:
    """The server's side of one edit running in a worker thread: the edit is committed only if the
    server has not abandoned it (its time limit passed); :meth:`abandon` says whether it was in
    time to stop it. The small lock is held only to flip these flags, never while editing."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.abandoned = False
        self.committed = False

    def claim(self) -> None:
        """Called just before the edit changes the session: raises if it was abandoned."""
        with self._lock:
            if self.abandoned:
                raise EditError("the edit took too long and was abandoned; nothing was changed")
            self.committed = True

    def abandon(self) -> bool:
        """Stop the edit from committing; False if it already did (then wait for its result)."""
        with self._lock:
            if self.committed:
                return False
            self.abandoned = True
            return True


_ABSENT = object()  # a channel that did not exist (before an add, after a remove)


@dataclass
class UndoStep:
    """One committed edit, as what it changed: each channel it touched (the channel object before
    and after, or ``_ABSENT``), the clip's meta (markers) when it changed, and the channel order.
    Undoing it puts those pieces back; it needs them to be exactly as the edit left them (no other
    edit touched them since), so an undo never overwrites another tab's work."""

    label: str
    changes: dict[str, tuple[Any, Any]]
    meta: tuple[Any, Any] | None
    order: tuple[tuple[str, ...], tuple[str, ...]]
    sel_before: Any = None
    sel_after: Any = None
    weight: int = 0  # keys in the channels this step changed (before and after)
    seq: int = 0  # commit order over every tab (the history bound forgets the oldest first)
    #: the documents before and after, while anyone else holds them: an undo that puts back
    #: exactly the document before gives back that very Clip object (a notebook's ``w.clip``)
    clips: tuple[Any, Any] = (None, None)


@dataclass
class Outcome:
    """What a request changed: channels to resend, removed names, selection, errors."""

    changed: list[str] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)
    order_changed: bool = False
    select: Any = None
    info: dict[str, Any] = field(default_factory=dict)


def _size(ch: Any) -> int:
    """Keys (or control points) of a channel: what an undo step holds on to."""
    keys = getattr(ch, "keys", None)
    if keys is not None:
        return len(keys)
    control = getattr(ch, "control", None)
    return len(control) if control is not None else 1


def _weight(a: Clip, b: Clip) -> int:
    total = 0
    for name, ch in b.channels.items():
        old = a.channels.get(name)
        if old is not ch:
            total += _size(ch) + (_size(old) if old is not None else 0)
    return total + sum(_size(ch) for n, ch in a.channels.items() if n not in b.channels)


def _step(label: str, a: Clip, b: Clip, sel_before: Any, sel_after: Any, seq: int) -> UndoStep:
    changes = {n: (a.channels.get(n, _ABSENT), ch) for n, ch in b.channels.items() if a.channels.get(n) is not ch}
    changes.update({n: (ch, _ABSENT) for n, ch in a.channels.items() if n not in b.channels})
    meta = (a.meta, b.meta) if a.meta is not b.meta else None
    return UndoStep(label, changes, meta, (tuple(a.channels), tuple(b.channels)), sel_before, sel_after,
                    _weight(a, b), seq, (weakref.ref(a), weakref.ref(b)))


def _apply_step(clip: Clip, step: UndoStep, backwards: bool) -> Clip:
    """``clip`` with the step's pieces put back (``backwards``: undo) or put again (redo)."""
    k = 0 if backwards else 1
    chans = dict(clip.channels)
    for name, pair in step.changes.items():
        if pair[k] is _ABSENT:
            chans.pop(name, None)
        else:
            chans[name] = pair[k]
    order = step.order[k]
    names = [n for n in order if n in chans] + [n for n in chans if n not in order]
    meta = clip.meta if step.meta is None else step.meta[k]
    out = clip.replace(channels={n: chans[n] for n in names}, meta=meta)
    ref = step.clips[k]
    same = ref() if ref is not None else None
    return same if same is not None and _same_document(out, same) else out


def _conflicts(clip: Clip, step: UndoStep, backwards: bool) -> list[str]:
    """What changed since the step (or since it was undone): channel names and "markers"."""
    k = 1 if backwards else 0
    out = [n for n, pair in step.changes.items() if clip.channels.get(n, _ABSENT) is not pair[k]]
    if step.meta is not None and clip.meta is not step.meta[k]:
        out.append("markers")
    return out


def _same_document(a: Clip, b: Clip) -> bool:
    return (a.fps == b.fps and a.time_unit == b.time_unit and a.meta is b.meta
            and list(a.channels) == list(b.channels)
            and all(ch is b.channels[n] for n, ch in a.channels.items()))


def _key_count(ch: Any) -> int | None:
    from ..curve import Curve
    from ..quaternion import QuaternionCurve

    if isinstance(ch, Curve):
        return ch.n_keys  # (a loaded curve's Key objects are not made)
    return len(ch.keys) if isinstance(ch, QuaternionCurve) else None


#: Undo histories kept (one per tab; the least recently used is forgotten first).
MAX_TABS = 64
#: A tab's id: what the page sends as "client".
MAX_TAB_ID = 64


class EditorSession:
    """The state of one file being edited (thread-safe: every public method takes the lock;
    :meth:`state` never waits for it).

    Revisions and key identity: ``revision`` counts every change of the document; every key of
    a keyed or rotation channel has a stable integer id (:meth:`key_ids`) that follows it
    through every edit (a moved key keeps its id, an inserted or pasted key gets a new one). An
    edit names the revision it was made on (``base``) and its keys by id; made on an older
    revision, it is applied to the current document when every key and channel it names still
    exists (and the result is valid), and refused with a message otherwise, never applied to
    other keys.

    Undo is per tab: each tab (``client``, the id the page sends) undoes and redoes its own edits,
    most recent first; an undo puts back exactly what the edit changed, and is refused (with the
    reason) when another tab has edited those channels or markers since.

    Without a file (``path`` None: the notebook widget's clip, ``clip`` its first document) there
    is no recovery copy and no disk to watch; :meth:`save_as` gives the document a file.
    """

    def __init__(self, path: str | os.PathLike[str] | None, recovery_file: str | os.PathLike[str] | None = None, *,
                 clip: Clip | None = None, name: str = "clip") -> None:
        """``recovery_file``: where this session keeps its recovery copy (default
        :func:`recovery_path`; a second session of the same file has its own, see
        :mod:`.sessionlock`). ``path`` None: a document without a file, ``clip``, shown as ``name``."""
        self.path: Path | None = Path(path).absolute() if path is not None else None
        self.name = name
        self.lock = threading.RLock()
        self.revision = 0  # counts every change of the clip (undo too): the documents' version
        self.disk: DiskSignature | None = None
        if self.path is None:
            self.clip = clip if clip is not None else Clip({})
            self.new = False  # not a file to create: a document without one
        elif self.path.exists():
            self.clip, self.disk = self._read()
            self.new = False
        else:
            if not self.path.parent.is_dir():
                raise FormatError("the folder does not exist", file=str(self.path))
            self.clip = Clip({})
            self.new = True
        self.disk_state = "ok"  # ok | changed | deleted
        self._seen: tuple[int, int, int, int] | None = None  # the file as the watcher last saw it
        self._undo: dict[str, list[UndoStep]] = {"": []}  # per tab ("" is any client without an id)
        self._redo: dict[str, list[UndoStep]] = {"": []}
        self._seq = 0
        self.saved_clip = self.clip
        self._key_ids: dict[int, tuple[Any, np.ndarray]] = {}
        self._next_key = 1
        self.recovery_file: Path | None = None
        if self.path is not None:
            self.recovery_file = recovery_path(self.path) if recovery_file is None else Path(recovery_file).absolute()
        #: why a recovery copy found at start is not offered (another user's, readable by others)
        self.recovery_refused: str | None = None
        self._fragments: dict[str, tuple[Any, str]] = {}
        self._models: dict[int, tuple[Any, list[geometry.ChannelModel]]] = {}
        self._recovered: Clip | None = None
        self.recovery = self._inspect_recovery()
        self.last_saved: float | None = None
        #: the glTF node tree of the scene file shown in the 3-D preview (motion-path edits need it)
        self.scene_nodes: Any = None
        self._published: dict[str, Any] = {}
        self._publish()

    def _file(self, what: str) -> Path:
        """The document's file, or an :class:`EditError` saying it has none (a notebook's clip)."""
        if self.path is None:
            raise EditError(f"this clip has no file to {what}: save it to one first (in a notebook, w.save(path))")
        return self.path

    def _read(self) -> tuple[Clip, DiskSignature]:
        """The file's clip and signature (a regular file only: never blocks on a FIFO)."""
        path = self._file("read")
        try:
            st, data = read_regular(path)
        except FileNotFoundError:
            raise FormatError("no such file", file=str(path)) from None
        except NotARegularFile:
            raise FormatError("not a regular file (the editor edits files, not FIFOs or devices)",
                              file=str(path)) from None
        except OSError as e:
            raise FormatError(f"cannot read: {e.strerror or e}", file=str(path)) from None
        assert data is not None
        clip = fmt.loads(data, file=str(path))
        return clip, DiskSignature(st.st_mtime_ns, st.st_size, hashlib.sha256(data).hexdigest())

    @property
    def clip(self) -> Clip:
        return self._clip

    @clip.setter
    def clip(self, clip: Clip) -> None:
        self._clip = clip
        self.revision += 1

    @property
    def target(self) -> Path:
        """The file saves write: the path with symbolic links resolved (the link is kept)."""
        return Path(os.path.realpath(self._file("save")))

    # -- identity -------------------------------------------------------------------------------
    @property
    def dirty(self) -> bool:
        return not _same_document(self.clip, self.saved_clip)

    @property
    def undo_stack(self) -> list[UndoStep]:
        """The undo history of clients that send no tab id (scripts, tests)."""
        return self._undo[""]

    @property
    def redo_stack(self) -> list[UndoStep]:
        return self._redo[""]

    def _tab(self, client: Any) -> str:
        if client is None or client == "":
            return ""
        if not isinstance(client, str) or len(client) > MAX_TAB_ID:
            raise EditError(f"client must be a string of at most {MAX_TAB_ID} characters")
        if client not in self._undo:
            if len(self._undo) > MAX_TABS:  # forget the tab that edited least recently
                def last(t: str) -> int:
                    steps = self._undo[t] + self._redo[t]
                    return max((st.seq for st in steps), default=-1)
                oldest = min((t for t in self._undo if t), key=last)
                del self._undo[oldest], self._redo[oldest]
            self._undo[client] = []
            self._redo[client] = []
        return client

    def key_ids(self, ch: Any) -> np.ndarray | None:
        """The stable ids of a channel's keys (keyed and rotation channels; None for others)."""
        hit = self._key_ids.get(id(ch))
        if hit is not None and hit[0] is ch:
            return hit[1]
        n = _key_count(ch)
        if n is None:
            return None
        return self._register(ch, self._fresh(n))

    def _fresh(self, n: int) -> np.ndarray:
        ids = np.arange(self._next_key, self._next_key + n, dtype=np.int64)
        self._next_key += n
        return ids

    def _register(self, ch: Any, ids: np.ndarray) -> np.ndarray:
        ids.setflags(write=False)
        self._key_ids[id(ch)] = (ch, ids)
        return ids

    def _inherit(self, old: Clip, res: ops.Result) -> None:
        """Give the keys of every channel the edit made their ids: a key the edit kept (``origins``:
        the old index of each new key, -1 for a new key; by default the same keys when the count
        is the same) keeps its id; a new key gets a new one."""
        for name, ch in res.clip.channels.items():
            hit = self._key_ids.get(id(ch))
            if (hit is not None and hit[0] is ch) or old.channels.get(name) is ch:
                continue
            n = _key_count(ch)
            if n is None:
                continue
            prev = old.channels.get(res.renamed.get(name, name))
            prev_ids = self.key_ids(prev) if prev is not None else None
            origin = res.origins.get(name)
            if prev_ids is None:
                ids = self._fresh(n)
            elif origin is None:
                ids = prev_ids.copy() if len(prev_ids) == n else self._fresh(n)
            else:
                origin = np.asarray(origin, dtype=np.int64)
                ids = np.where(origin >= 0, prev_ids[np.clip(origin, 0, max(len(prev_ids) - 1, 0))], 0)
                new = origin < 0
                ids[new] = self._fresh(int(new.sum()))
            self._register(ch, ids)

    def _prune_ids(self) -> None:
        if len(self._key_ids) <= 4 * max(len(self.clip.channels), 64):
            return
        live: set[int] = {id(c) for c in self.clip.channels.values()}
        live.update(id(c) for c in self.saved_clip.channels.values())
        if self._recovered is not None:
            live.update(id(c) for c in self._recovered.channels.values())
        for stack in (*self._undo.values(), *self._redo.values()):
            for st in stack:
                for pair in st.changes.values():
                    live.update(id(c) for c in pair if c is not _ABSENT)
        self._key_ids = {k: v for k, v in self._key_ids.items() if k in live}

    def state(self) -> dict[str, Any]:
        """The session's state for the page. Never waits for the lock: while another thread holds
        it (an edit in progress) this is the state published by the last change."""
        if not self.lock.acquire(blocking=False):
            return dict(self._published)
        try:
            return dict(self._publish())
        finally:
            self.lock.release()

    def _publish(self) -> dict[str, Any]:
        st = {
            "file": self.path.name if self.path is not None else self.name,
            "path": str(self.path) if self.path is not None else None, "new": self.new, "dirty": self.dirty,
            "can_undo": bool(self.undo_stack), "can_redo": bool(self.redo_stack),
            "undo_label": self.undo_stack[-1].label if self.undo_stack else None,
            "redo_label": self.redo_stack[-1].label if self.redo_stack else None,
            # every tab's own undo history (a tab shows its entry: undo is per tab)
            "history": {t: {"can_undo": bool(u), "can_redo": bool(self._redo[t]),
                            "undo_label": u[-1].label if u else None,
                            "redo_label": self._redo[t][-1].label if self._redo[t] else None}
                        for t, u in self._undo.items() if t},
            "disk": self.disk_state, "recovery": self.recovery, "fps": self.clip.fps, "version": self.revision,
            "time_unit": self.clip.time_unit, "markers": ops.markers_of(self.clip),
        }
        self._published = st
        return st

    # -- draw models ----------------------------------------------------------------------------
    def models(self, names: Iterable[str] | None = None) -> list[geometry.ChannelModel]:
        """Draw models of the given channels (default all), cached per channel object."""
        with self.lock:
            out: list[geometry.ChannelModel] = []
            chans = self.clip.channels
            for name in (chans if names is None else names):
                out.extend(self._models_of(name, chans[name]))
            return out

    def _models_of(self, name: str, ch: Any) -> list[geometry.ChannelModel]:
        hit = self._models.get(id(ch))
        if hit is not None and hit[0] is ch and hit[1][0].channel == name:
            return hit[1]
        ms = geometry.channel_models(name, ch, self.key_ids(ch))
        self._models[id(ch)] = (ch, ms)
        if len(self._models) > 4 * max(len(self.clip.channels), 16):
            live = {id(c) for c in self.clip.channels.values()}
            self._models = {k: v for k, v in self._models.items() if k in live}
        return ms

    def order(self) -> list[str]:
        return list(self.clip.names)

    # -- edits ------------------------------------------------------------------------------------
    def _resolve(self, req: Any, base: Any) -> tuple[Any, bool]:
        """The request with its key ids turned into the current document's indices, and whether
        it is rebased (made on an older revision). Refused: a request from an older revision
        that names keys by position, or names keys or channels that are gone."""
        if base is not None and (isinstance(base, bool) or not isinstance(base, int) or base < 0
                                 or base > self.revision):
            raise EditError(f"base must be a revision of this document (0..{self.revision})")
        stale = base is not None and base < self.revision
        if stale and ops.names_keys_by_index(req):
            raise EditError(f"this edit was made on revision {base} and names keys by position; the document "
                            f"is at revision {self.revision} now, so nothing was changed")
        return ops.resolve_ids(self.clip, req, self.key_ids), stale

    def _apply(self, req: Any, base: Any) -> tuple[ops.Result, bool]:
        req, stale = self._resolve(req, base)
        try:
            return ops.apply(self.clip, req, nodes=self.scene_nodes), stale
        except EditError as e:
            if stale:
                raise EditError(f"another tab changed the document since this edit was made, and it no longer "
                                f"applies: {e}; nothing was changed") from None
            raise

    def preview(self, req: Any, *, base: Any = None) -> tuple[Outcome, Clip]:
        """The result of an edit without committing it (a drag in progress)."""
        with self.lock:
            res, _ = self._apply(req, base)
            self._inherit(self.clip, res)
            return self._diff(self.clip, res.clip, res.select), res.clip

    def commit(self, req: Any, sel_before: Any = None, *, ticket: Ticket | None = None, base: Any = None,
               client: Any = None) -> Outcome:
        """Apply and commit one edit made on revision ``base`` (default: the current one) by tab
        ``client``; with a ``ticket``, only if the server has not abandoned it."""
        with self.lock:
            tab = self._tab(client)
            res, stale = self._apply(req, base)
            out = self._push(res.label, res.clip, sel_before, res.select, ticket=ticket, client=tab, result=res)
            out.info.update(res.info)
            if stale:
                out.info["rebased"] = {"from": base, "to": self.revision - 1}
            return out

    def _push(self, label: str, clip: Clip, sel_before: Any = None, sel_after: Any = None, *,
              ticket: Ticket | None = None, client: str = "", result: ops.Result | None = None) -> Outcome:
        before = self.clip
        out = self._diff(before, clip, sel_after)
        recovery = self._recovery_text(clip)  # the new document must be writable: checked before any change
        if ticket is not None:
            ticket.claim()
        self._inherit(before, result if result is not None else ops.Result(clip, label))
        self.clip = clip
        self._seq += 1
        stack = self._undo[client]
        stack.append(_step(label, before, clip, sel_before, sel_after, self._seq))
        del stack[:-MAX_UNDO]
        self._bound_history()
        self._redo[client].clear()
        self._after_change(recovery)
        self._prune_ids()
        return out

    def _bound_history(self) -> None:
        """Forget the oldest steps (of any tab) while the history holds more than MAX_HISTORY_KEYS
        keys; the newest step is always kept."""
        stacks = [st for st in (*self._undo.values(), *self._redo.values()) if st]
        held = sum(step.weight for st in stacks for step in st)
        while held > MAX_HISTORY_KEYS:
            steps = [(step.seq, st, i) for st in stacks for i, step in enumerate(st)]
            if len(steps) <= 1:
                return
            _, st, i = min(steps, key=lambda x: x[0])
            held -= st.pop(i).weight
            stacks = [x for x in stacks if x]

    def _undo_redo(self, client: Any, backwards: bool) -> Outcome:
        with self.lock:
            tab = self._tab(client)
            src, dst = (self._undo[tab], self._redo[tab]) if backwards else (self._redo[tab], self._undo[tab])
            verb = "undo" if backwards else "redo"
            if not src:
                raise EditError(f"nothing to {verb}")
            step = src[-1]
            gone = _conflicts(self.clip, step, backwards)
            if gone:
                raise EditError(f"cannot {verb} \u201c{step.label}\u201d: {', '.join(gone[:3])}"
                                f"{' and more' if len(gone) > 3 else ''} changed since, in another tab; "
                                f"nothing was changed")
            clip = _apply_step(self.clip, step, backwards)
            recovery = self._recovery_text(clip) if not _same_document(clip, self.saved_clip) else None
            src.pop()
            out = self._diff(self.clip, clip, step.sel_before if backwards else step.sel_after)
            out.info["label"] = step.label
            self.clip = clip
            dst.append(step)
            self._after_change(recovery)
            return out

    def undo(self, client: Any = None) -> Outcome:
        """Undo this tab's most recent edit (refused if another tab changed what it changed)."""
        return self._undo_redo(client, True)

    def redo(self, client: Any = None) -> Outcome:
        return self._undo_redo(client, False)

    @staticmethod
    def _diff(a: Clip, b: Clip, select: Any = None) -> Outcome:
        changed = [n for n, ch in b.channels.items() if a.channels.get(n) is not ch]
        removed_channels = [n for n in a.channels if n not in b.channels]
        removed: list[str] = []
        for n in removed_channels:
            removed.extend(m for m in a.names if m == n or m.rpartition(".")[0] == n)
        return Outcome(changed, removed, list(a.names) != list(b.names), select)

    # -- recovery -------------------------------------------------------------------------------
    def _after_change(self, recovery: str | None = None) -> None:
        if self.dirty:
            self._write_recovery(recovery)
        else:
            self._remove_recovery()
        self._publish()

    def _fragment(self, name: str, ch: Any, clip: Clip | None = None) -> str:
        hit = self._fragments.get(name)
        if hit is not None and hit[0] is ch:
            return hit[1]
        c = self.clip if clip is None else clip
        one = Clip({name: ch}, fps=c.fps, time_unit=c.time_unit)
        text = json.dumps(fmt.clip_to_dict(one)["channels"][name], allow_nan=False)
        self._fragments[name] = (ch, text)
        return text

    def warm_fragments(self) -> None:
        """Serialise every channel for the recovery copy ahead of the first edit (in the
        background: the first edit of a big clip then only serialises what it changed)."""
        for name in list(self.clip.channels):
            with self.lock:
                ch = self.clip.channels.get(name)
                if ch is not None:
                    try:
                        self._fragment(name, ch)
                    except (ValueError, TypeError, OverflowError, RecursionError):
                        pass  # reported by the edit that needs it

    def document_text(self, clip: Clip | None = None) -> str:
        """The document (default: the current one) as compact JSON (per-channel pieces cached)."""
        clip = self.clip if clip is None else clip
        head: dict[str, Any] = {"motioncurves": fmt.VERSION, "fps": clip.fps, "time_unit": clip.time_unit}
        if clip.meta is not None:
            head["meta"] = dict(clip.meta)
        parts = [f"{json.dumps(n)}: {self._fragment(n, ch, clip)}" for n, ch in clip.channels.items()]
        for stale in [n for n in self._fragments if n not in clip.channels]:
            del self._fragments[stale]
        return json.dumps(head, allow_nan=False)[:-1] + ', "channels": {' + ", ".join(parts) + "}}"

    def _recovery_text(self, clip: Clip) -> str:
        """The recovery copy of ``clip``; an :class:`EditError` (and no change) if it cannot be written."""
        try:
            doc = self.document_text(clip)
        except (ValueError, TypeError, OverflowError, RecursionError) as e:
            raise EditError(f"the edited document cannot be written ({e}); nothing was changed") from None
        base = self.disk.sha256 if self.disk else None
        return (f'{{"motioncurves_recovery": {RECOVERY_VERSION}, "file": {json.dumps(str(self.path))}, '
                f'"base_sha256": {json.dumps(base)}, "written": {json.dumps(time.time())}, "document": {doc}}}\n')

    def _write_recovery(self, text: str | None = None) -> None:
        if self.recovery_file is None:
            return
        if text is None:
            try:
                text = self._recovery_text(self.clip)
            except EditError:
                return
        try:
            _write_private(self.recovery_file, text)
        except OSError:
            pass  # a read-only folder: editing still works, there is just no recovery copy

    def keep_recovery(self, wait: float = -1) -> Path | None:
        """At shutdown: make sure unsaved changes are in the recovery copy; its path (None if clean
        or if it cannot be written).

        ``wait``: how long to wait for the session's lock (-1: as long as it takes). When an edit
        the server abandoned still holds it, the copy written after the last change stands (it is
        the document before that edit, which never commits)."""
        if self.recovery_file is None:
            return None
        if not self.lock.acquire(timeout=wait):
            if not self._published.get("dirty"):
                return None
            return self.recovery_file if self.recovery_file.exists() else None
        try:
            if not self.dirty:
                return None
            if not self.recovery_file.exists():
                self._write_recovery()
            return self.recovery_file if self.recovery_file.exists() else None
        finally:
            self.lock.release()

    def _remove_recovery(self) -> None:
        if self.recovery_file is None:
            return
        try:
            self.recovery_file.unlink()
        except FileNotFoundError:
            pass
        except OSError:
            pass

    def _read_recovery(self) -> tuple[dict[str, Any], Clip] | None:
        if self.recovery_file is None:
            return None
        from .sessionlock import private_file_problem

        try:
            problem = private_file_problem(os.lstat(self.recovery_file))
        except OSError:
            return None
        if problem is not None:  # planted by someone else, or shown to them: not offered
            self.recovery_refused = problem
            return None
        try:
            _, raw = read_regular(self.recovery_file)
        except OSError:
            return None
        if raw is None:
            return None
        try:
            data = json.loads(raw)
            if not isinstance(data, dict) or data.get("motioncurves_recovery") != RECOVERY_VERSION:
                return None
            clip = fmt.clip_from_dict(data.get("document"), file=str(self.recovery_file))
        except (ValueError, RecursionError, OverflowError):
            return None
        return data, clip

    def _inspect_recovery(self) -> dict[str, Any] | None:
        got = self._read_recovery()
        if got is None:
            return None
        data, clip = got
        self._recovered = clip
        written = data.get("written")
        base = data.get("base_sha256")
        current = self.disk.sha256 if self.disk else None
        return {"written": written if isinstance(written, (int, float)) else None,
                "channels": len(clip.channels), "matches_file": base == current, "path": str(self.recovery_file)}

    def restore_recovery(self, sel_before: Any = None, client: Any = None) -> Outcome:
        with self.lock:
            clip = self._recovered
            if clip is None:
                self.recovery = None
                self._publish()
                raise EditError("there are no recovered edits to restore")
            out = self._push("Restore recovered edits", clip, sel_before, {}, client=self._tab(client))
            self.recovery = None
            self._recovered = None
            self._publish()
            return out

    def discard_recovery(self) -> None:
        with self.lock:
            self.recovery = None
            self._recovered = None
            if not self.dirty:
                self._remove_recovery()
            self._publish()

    # -- disk -------------------------------------------------------------------------------------
    def check_disk(self) -> bool:
        """Update ``disk_state``; True when it changed since the last call.

        Looks at the file's status first; reads it only when it is a regular file of the size
        saved last and with another modification time (and then no more than that size plus one
        byte), and only once per new status."""
        with self.lock:
            if self.path is None:
                return False
            before = self.disk_state
            try:
                st = os.stat(self.path)
            except FileNotFoundError:
                self.disk_state = "deleted" if self.disk is not None else "ok"
                self._seen = None
            except OSError:
                return False  # unreadable for now (a permission, a loop of links): look again later
            else:
                seen = (st.st_mtime_ns, st.st_size, st.st_ino, st.st_mode)
                regular = stat.S_ISREG(st.st_mode)
                if regular and self.disk is not None and (st.st_mtime_ns, st.st_size) == (self.disk.mtime_ns,
                                                                                           self.disk.size):
                    self.disk_state = "ok"
                elif seen == self._seen and before != "deleted":
                    pass  # nothing new since the last look
                elif not regular or self.disk is None or st.st_size != self.disk.size:
                    self.disk_state = "changed"
                else:
                    try:
                        sig = _signature(self.path, limit=self.disk.size)
                    except OSError:
                        sig = None
                    if sig is not None and sig.sha256 == self.disk.sha256:
                        self.disk = sig
                        self.disk_state = "ok"
                    else:
                        self.disk_state = "changed"
                self._seen = seen
            if self.disk_state != before:
                self._publish()
            return self.disk_state != before

    def save(self, force: bool = False) -> Outcome:
        """Write the document atomically: through a symbolic link to its target (a temporary file
        beside the target, renamed over it), so the link stays a link."""
        with self.lock:
            path = self._file("save")
            self.check_disk()
            if self.disk_state == "changed" and not force:
                raise EditError("the file changed on disk since it was opened; save again to overwrite it, "
                                "or reload it from disk")
            try:
                text = fmt.dumps(self.clip)
            except (ValueError, TypeError, OverflowError, RecursionError) as e:
                raise EditError(f"the document cannot be written ({e}); the file was not changed") from None
            target = self.target
            try:
                if target.exists() and not target.is_file():
                    raise EditError(f"cannot write {path.name}: not a regular file")
                try:
                    links = os.stat(target).st_nlink
                except FileNotFoundError:
                    links = 1
                fmt.write_atomic(target, text)
                st = os.stat(path)
            except OSError as e:
                raise EditError(f"cannot write {path.name}: {e.strerror or e}") from None
            self.disk = DiskSignature(st.st_mtime_ns, st.st_size, hashlib.sha256(text.encode("utf-8")).hexdigest())
            self.disk_state = "ok"
            self._seen = None
            self.saved_clip = self.clip
            self.new = False
            self.last_saved = time.time()
            self._remove_recovery()
            self.recovery = None
            self._publish()
            info: dict[str, Any] = {"saved": str(path), "bytes": len(text)}
            if links > 1:  # the rename made a new file: the other names still show the old one
                info["message"] = (f"{path.name} had {links} hard links; the saved file is a new file, "
                                   "the other links keep the old content")
            return Outcome(info=info)

    def save_as(self, path: str | os.PathLike[str]) -> Outcome:
        """Write the document atomically to ``path`` (overwriting it) and edit that file from now
        on: later saves go there, and its recovery copy sits beside it. A failed save leaves both
        the file and the session as they were."""
        with self.lock:
            new = Path(path).absolute()
            if not new.parent.is_dir():
                raise EditError(f"cannot write {new}: the folder does not exist")
            old = (self.path, self.recovery_file, self.disk, self.disk_state, self._seen, self.new)
            self.path, self.recovery_file, self.disk, self._seen = new, recovery_path(new), None, None
            try:
                out = self.save(force=True)
            except BaseException:
                self.path, self.recovery_file, self.disk, self.disk_state, self._seen, self.new = old
                self._publish()
                raise
            if old[1] is not None and old[1] != self.recovery_file:
                try:
                    old[1].unlink()
                except OSError:
                    pass
            return out

    def assign(self, clip: Clip, label: str = "Set the clip", client: Any = None) -> Outcome:
        """Make ``clip`` (that very object) the document, as one undoable step."""
        if not isinstance(clip, Clip):
            raise TypeError(f"expected a motioncurves Clip, got {type(clip).__name__}")
        with self.lock:
            if clip is self.clip:
                return Outcome()
            return self._push(label, clip, None, {}, client=self._tab(client))

    def reload(self) -> Outcome:
        """Discard everything and read the file again from disk (undo history cleared)."""
        with self.lock:
            self._file("reload")
            clip, disk = self._read()
            out = self._diff(self.clip, clip, {})
            self.clip = clip
            self.disk = disk
            self.disk_state = "ok"
            self._seen = None
            self._undo = {t: [] for t in self._undo}
            self._redo = {t: [] for t in self._redo}
            self.saved_clip = clip
            self._remove_recovery()
            self.recovery = None
            self._publish()
            return out


def _write_private(path: Path, text: str) -> None:
    """Write ``text`` atomically to ``path`` as a file only its owner can read (0600): the recovery
    copy holds the user's unsaved document. A link at ``path`` is replaced, never followed."""
    fd, tmp = fmt.temporary_for(path)  # mkstemp: created 0600
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(text.encode("utf-8"))
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
