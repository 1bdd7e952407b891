"""One editing session of one file: the clip, undo and redo, saving, recovery, disk watching.

The session owns the truth the browser shows. Its clip is immutable; every committed edit pushes
the previous clip on the undo stack (one step per gesture: a drag sends previews, which change
nothing, then one commit). After every change the current document is written atomically to a
recovery copy beside the file (``.NAME.recovery.json``), removed on save and offered when the
file is next opened, so nothing is lost if the server or the browser dies. Saving is atomic
(:func:`motioncurves.format.write_atomic`) and refuses to overwrite a file that changed on disk
since it was opened or last saved, unless forced.
"""

from __future__ import annotations

import hashlib
import json
import os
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


def recovery_path(path: Path) -> Path:
    """Where the recovery copy of ``path`` lives: ``.NAME.recovery.json`` beside it."""
    return path.with_name(f".{path.name}.recovery.json")


@dataclass(frozen=True)
class DiskSignature:
    mtime_ns: int
    size: int
    sha256: str


def _signature(path: Path) -> DiskSignature | None:
    try:
        st = path.stat()
        data = path.read_bytes()
    except FileNotFoundError:
        return None
    return DiskSignature(st.st_mtime_ns, st.st_size, hashlib.sha256(data).hexdigest())


@dataclass
class UndoStep:
    label: str
    before: Clip
    after: Clip
    before_id: int
    after_id: int
    sel_before: Any = None
    sel_after: Any = None


@dataclass
class Outcome:
    """What a request changed: channels to resend, removed names, selection, errors."""

    changed: list[str] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)
    order_changed: bool = False
    select: Any = None
    info: dict[str, Any] = field(default_factory=dict)


class EditorSession:
    """The state of one file being edited (thread-safe: every public method takes the lock)."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path).absolute()
        self.lock = threading.RLock()
        self.revision = 0  # counts every change of the clip (undo too): the documents' version
        if self.path.exists():
            self.clip = fmt.load(self.path)
            self.new = False
        else:
            if not self.path.parent.is_dir():
                raise FormatError("the folder does not exist", file=str(self.path))
            self.clip = Clip({})
            self.new = True
        self.disk = _signature(self.path)
        self.disk_state = "ok"  # ok | changed | deleted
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

    @property
    def clip(self) -> Clip:
        return self._clip

    @clip.setter
    def clip(self, clip: Clip) -> None:
        self._clip = clip
        self.revision += 1

    # -- identity -------------------------------------------------------------------------------
    def _new_id(self) -> int:
        self._next_id += 1
        return self._next_id

    @property
    def dirty(self) -> bool:
        return self.state_id != self.saved_id

    def state(self) -> dict[str, Any]:
        with self.lock:
            return {
                "file": self.path.name, "path": str(self.path), "new": self.new, "dirty": self.dirty,
                "can_undo": bool(self.undo_stack), "can_redo": bool(self.redo_stack),
                "undo_label": self.undo_stack[-1].label if self.undo_stack else None,
                "redo_label": self.redo_stack[-1].label if self.redo_stack else None,
                "disk": self.disk_state, "recovery": self.recovery, "fps": self.clip.fps, "version": self.revision,
                "time_unit": self.clip.time_unit,
            }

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

    def commit(self, req: Any, sel_before: Any = None) -> Outcome:
        with self.lock:
            res = ops.apply(self.clip, req)
            out = self._push(res.label, res.clip, sel_before, res.select)
            out.info.update(res.info)
            return out

    def _push(self, label: str, clip: Clip, sel_before: Any = None, sel_after: Any = None) -> Outcome:
        before, before_id = self.clip, self.state_id
        out = self._diff(before, clip, sel_after)
        self.clip = clip
        self.state_id = self._new_id()
        self.undo_stack.append(UndoStep(label, before, clip, before_id, self.state_id, sel_before, sel_after))
        del self.undo_stack[:-MAX_UNDO]
        self.redo_stack.clear()
        self._after_change()
        return out

    def undo(self) -> Outcome:
        with self.lock:
            if not self.undo_stack:
                raise EditError("nothing to undo")
            step = self.undo_stack.pop()
            out = self._diff(self.clip, step.before, step.sel_before)
            out.info["label"] = step.label
            self.clip, self.state_id = step.before, step.before_id
            self.redo_stack.append(step)
            self._after_change()
            return out

    def redo(self) -> Outcome:
        with self.lock:
            if not self.redo_stack:
                raise EditError("nothing to redo")
            step = self.redo_stack.pop()
            out = self._diff(self.clip, step.after, step.sel_after)
            out.info["label"] = step.label
            self.clip, self.state_id = step.after, step.after_id
            self.undo_stack.append(step)
            self._after_change()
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
    def _after_change(self) -> None:
        if self.dirty:
            self._write_recovery()
        else:
            self._remove_recovery()

    def _fragment(self, name: str, ch: Any) -> str:
        hit = self._fragments.get(name)
        if hit is not None and hit[0] is ch:
            return hit[1]
        one = Clip({name: ch}, fps=self.clip.fps, time_unit=self.clip.time_unit)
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
                    self._fragment(name, ch)

    def document_text(self) -> str:
        """The current document as compact JSON (per-channel pieces cached)."""
        clip = self.clip
        head: dict[str, Any] = {"motioncurves": fmt.VERSION, "fps": clip.fps, "time_unit": clip.time_unit}
        if clip.meta is not None:
            head["meta"] = dict(clip.meta)
        parts = [f"{json.dumps(n)}: {self._fragment(n, ch)}" for n, ch in clip.channels.items()]
        for stale in [n for n in self._fragments if n not in clip.channels]:
            del self._fragments[stale]
        return json.dumps(head)[:-1] + ', "channels": {' + ", ".join(parts) + "}}"

    def _write_recovery(self) -> None:
        doc = self.document_text()
        base = self.disk.sha256 if self.disk else None
        text = (f'{{"motioncurves_recovery": {RECOVERY_VERSION}, "file": {json.dumps(str(self.path))}, '
                f'"base_sha256": {json.dumps(base)}, "written": {json.dumps(time.time())}, "document": {doc}}}\n')
        try:
            fmt.write_atomic(self.recovery_file, text)
        except OSError:
            pass  # a read-only folder: editing still works, there is just no recovery copy

    def _remove_recovery(self) -> None:
        try:
            self.recovery_file.unlink()
        except FileNotFoundError:
            pass
        except OSError:
            pass

    def _read_recovery(self) -> tuple[dict[str, Any], Clip] | None:
        try:
            raw = self.recovery_file.read_bytes()
        except OSError:
            return None
        try:
            data = json.loads(raw)
            if not isinstance(data, dict) or data.get("motioncurves_recovery") != RECOVERY_VERSION:
                return None
            clip = fmt.clip_from_dict(data.get("document"), file=str(self.recovery_file))
        except (ValueError, RecursionError):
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
                raise EditError("there are no recovered edits to restore")
            self.recovery = None
            self._recovered = None
            return self._push("Restore recovered edits", clip, sel_before, {})

    def discard_recovery(self) -> None:
        with self.lock:
            self.recovery = None
            self._recovered = None
            if not self.dirty:
                self._remove_recovery()

    # -- disk -------------------------------------------------------------------------------------
    def check_disk(self) -> bool:
        """Update ``disk_state``; True when it changed since the last call."""
        with self.lock:
            before = self.disk_state
            try:
                st = self.path.stat()
            except FileNotFoundError:
                self.disk_state = "deleted" if self.disk is not None else "ok"
                return self.disk_state != before
            if self.disk is not None and (st.st_mtime_ns, st.st_size) == (self.disk.mtime_ns, self.disk.size):
                self.disk_state = "ok"
            else:
                sig = _signature(self.path)
                if sig is not None and self.disk is not None and sig.sha256 == self.disk.sha256:
                    self.disk = sig
                    self.disk_state = "ok"
                else:
                    self.disk_state = "changed"
            return self.disk_state != before

    def save(self, force: bool = False) -> Outcome:
        with self.lock:
            self.check_disk()
            if self.disk_state == "changed" and not force:
                raise EditError("the file changed on disk since it was opened; save again to overwrite it, "
                                "or reload it from disk")
            text = fmt.dumps(self.clip)
            try:
                fmt.write_atomic(self.path, text)
            except OSError as e:
                raise EditError(f"cannot write {self.path.name}: {e.strerror or e}") from None
            st = self.path.stat()
            self.disk = DiskSignature(st.st_mtime_ns, st.st_size, hashlib.sha256(text.encode("utf-8")).hexdigest())
            self.disk_state = "ok"
            self.saved_id = self.state_id
            self.new = False
            self.last_saved = time.time()
            self._remove_recovery()
            self.recovery = None
            return Outcome(info={"saved": str(self.path), "bytes": len(text)})

    def reload(self) -> Outcome:
        """Discard everything and read the file again from disk (undo history cleared)."""
        with self.lock:
            clip = fmt.load(self.path)
            out = self._diff(self.clip, clip, {})
            self.clip = clip
            self.disk = _signature(self.path)
            self.disk_state = "ok"
            self.undo_stack.clear()
            self.redo_stack.clear()
            self.state_id = self._new_id()
            self.saved_id = self.state_id
            self._remove_recovery()
            self.recovery = None
            return out
