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
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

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


@dataclass
class UndoStep:
    label: str
    before: Clip
    after: Clip
    before_id: int
    after_id: int
    sel_before: Any = None
    sel_after: Any = None
    weight: int = 0  # keys in the channels this step changed (before and after)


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


class EditorSession:
    """The state of one file being edited (thread-safe: every public method takes the lock;
    :meth:`state` never waits for it)."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path).absolute()
        self.lock = threading.RLock()
        self.revision = 0  # counts every change of the clip (undo too): the documents' version
        self.disk: DiskSignature | None = None
        if self.path.exists():
            self.clip, self.disk = self._read()
            self.new = False
        else:
            if not self.path.parent.is_dir():
                raise FormatError("the folder does not exist", file=str(self.path))
            self.clip = Clip({})
            self.new = True
        self.disk_state = "ok"  # ok | changed | deleted
        self._seen: tuple[int, int, int, int] | None = None  # the file as the watcher last saw it
        self.undo_stack: list[UndoStep] = []
        self.redo_stack: list[UndoStep] = []
        self._next_id = 1
        self.state_id = 0
        self.saved_id = 0
        self.recovery_file = recovery_path(self.path)
        self._fragments: dict[str, tuple[Any, str]] = {}
        self._models: dict[int, tuple[Any, list[geometry.ChannelModel]]] = {}
        self._recovered: Clip | None = None
        self.recovery = self._inspect_recovery()
        self.last_saved: float | None = None
        self._published: dict[str, Any] = {}
        self._publish()

    def _read(self) -> tuple[Clip, DiskSignature]:
        """The file's clip and signature (a regular file only: never blocks on a FIFO)."""
        try:
            st, data = read_regular(self.path)
        except FileNotFoundError:
            raise FormatError("no such file", file=str(self.path)) from None
        except NotARegularFile:
            raise FormatError("not a regular file (the editor edits files, not FIFOs or devices)",
                              file=str(self.path)) from None
        except OSError as e:
            raise FormatError(f"cannot read: {e.strerror or e}", file=str(self.path)) from None
        assert data is not None
        clip = fmt.loads(data, file=str(self.path))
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
        return Path(os.path.realpath(self.path))

    # -- identity -------------------------------------------------------------------------------
    def _new_id(self) -> int:
        self._next_id += 1
        return self._next_id

    @property
    def dirty(self) -> bool:
        return self.state_id != self.saved_id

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
            "file": self.path.name, "path": str(self.path), "new": self.new, "dirty": self.dirty,
            "can_undo": bool(self.undo_stack), "can_redo": bool(self.redo_stack),
            "undo_label": self.undo_stack[-1].label if self.undo_stack else None,
            "redo_label": self.redo_stack[-1].label if self.redo_stack else None,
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
        ms = geometry.channel_models(name, ch)
        self._models[id(ch)] = (ch, ms)
        if len(self._models) > 4 * max(len(self.clip.channels), 16):
            live = {id(c) for c in self.clip.channels.values()}
            self._models = {k: v for k, v in self._models.items() if k in live}
        return ms

    def order(self) -> list[str]:
        return list(self.clip.names)

    # -- edits ------------------------------------------------------------------------------------
    def preview(self, req: Any) -> tuple[Outcome, Clip]:
        """The result of an edit without committing it (a drag in progress)."""
        with self.lock:
            res = ops.apply(self.clip, req)
            return self._diff(self.clip, res.clip, res.select), res.clip

    def commit(self, req: Any, sel_before: Any = None, *, ticket: Ticket | None = None) -> Outcome:
        """Apply and commit one edit; with a ``ticket``, only if the server has not abandoned it."""
        with self.lock:
            res = ops.apply(self.clip, req)
            out = self._push(res.label, res.clip, sel_before, res.select, ticket=ticket)
            out.info.update(res.info)
            return out

    def _push(self, label: str, clip: Clip, sel_before: Any = None, sel_after: Any = None, *,
              ticket: Ticket | None = None) -> Outcome:
        before, before_id = self.clip, self.state_id
        out = self._diff(before, clip, sel_after)
        recovery = self._recovery_text(clip)  # the new document must be writable: checked before any change
        if ticket is not None:
            ticket.claim()
        self.clip = clip
        self.state_id = self._new_id()
        self.undo_stack.append(UndoStep(label, before, clip, before_id, self.state_id, sel_before, sel_after,
                                        _weight(before, clip)))
        del self.undo_stack[:-MAX_UNDO]
        held = sum(step.weight for step in self.undo_stack)
        while len(self.undo_stack) > 1 and held > MAX_HISTORY_KEYS:
            held -= self.undo_stack.pop(0).weight
        self.redo_stack.clear()
        self._after_change(recovery)
        return out

    def undo(self) -> Outcome:
        with self.lock:
            if not self.undo_stack:
                raise EditError("nothing to undo")
            step = self.undo_stack[-1]
            recovery = self._recovery_text(step.before) if step.before_id != self.saved_id else None
            self.undo_stack.pop()
            out = self._diff(self.clip, step.before, step.sel_before)
            out.info["label"] = step.label
            self.clip, self.state_id = step.before, step.before_id
            self.redo_stack.append(step)
            self._after_change(recovery)
            return out

    def redo(self) -> Outcome:
        with self.lock:
            if not self.redo_stack:
                raise EditError("nothing to redo")
            step = self.redo_stack[-1]
            recovery = self._recovery_text(step.after) if step.after_id != self.saved_id else None
            self.redo_stack.pop()
            out = self._diff(self.clip, step.after, step.sel_after)
            out.info["label"] = step.label
            self.clip, self.state_id = step.after, step.after_id
            self.undo_stack.append(step)
            self._after_change(recovery)
            return out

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
        if text is None:
            try:
                text = self._recovery_text(self.clip)
            except EditError:
                return
        try:
            _write_private(self.recovery_file, text)
        except OSError:
            pass  # a read-only folder: editing still works, there is just no recovery copy

    def keep_recovery(self) -> Path | None:
        """At shutdown: make sure unsaved changes are in the recovery copy; its path (None if clean
        or if it cannot be written)."""
        with self.lock:
            if not self.dirty:
                return None
            if not self.recovery_file.exists():
                self._write_recovery()
            return self.recovery_file if self.recovery_file.exists() else None

    def _remove_recovery(self) -> None:
        try:
            self.recovery_file.unlink()
        except FileNotFoundError:
            pass
        except OSError:
            pass

    def _read_recovery(self) -> tuple[dict[str, Any], Clip] | None:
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

    def restore_recovery(self, sel_before: Any = None) -> Outcome:
        with self.lock:
            clip = self._recovered
            if clip is None:
                self.recovery = None
                self._publish()
                raise EditError("there are no recovered edits to restore")
            out = self._push("Restore recovered edits", clip, sel_before, {})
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
                    raise EditError(f"cannot write {self.path.name}: not a regular file")
                fmt.write_atomic(target, text)
                st = os.stat(self.path)
            except OSError as e:
                raise EditError(f"cannot write {self.path.name}: {e.strerror or e}") from None
            self.disk = DiskSignature(st.st_mtime_ns, st.st_size, hashlib.sha256(text.encode("utf-8")).hexdigest())
            self.disk_state = "ok"
            self._seen = None
            self.saved_id = self.state_id
            self.new = False
            self.last_saved = time.time()
            self._remove_recovery()
            self.recovery = None
            self._publish()
            return Outcome(info={"saved": str(self.path), "bytes": len(text)})

    def reload(self) -> Outcome:
        """Discard everything and read the file again from disk (undo history cleared)."""
        with self.lock:
            clip, disk = self._read()
            out = self._diff(self.clip, clip, {})
            self.clip = clip
            self.disk = disk
            self.disk_state = "ok"
            self._seen = None
            self.undo_stack.clear()
            self.redo_stack.clear()
            self.state_id = self._new_id()
            self.saved_id = self.state_id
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
