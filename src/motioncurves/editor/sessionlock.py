"""Which editing session has a file open: a lock file beside it, and per-session recovery copies.

``motioncurves edit FILE`` takes ``.FILE.editing`` (beside the file, created with ``O_EXCL``,
readable by the user only) holding its process id, host, start time and the process's kernel
start time. The session holding it keeps its unsaved changes in the usual recovery copy
``.FILE.recovery.json``; a second session started while the first runs warns and keeps its own
in ``.FILE.recovery.PID.json``, so that neither overwrites (nor, by saving, deletes) the other's.

A lock is *stale* when its process is gone: on the same host, no process has its id, or the
process with that id started at another time (the id was reused); such a lock is replaced. A
lock of another host (a shared folder) is taken as live. When the lock holder starts and finds
no recovery copy of its own but the copy of a second session that has ended, it adopts the
newest such copy (renames it to ``.FILE.recovery.json``), so that it is offered like any other.

Recovery copies and locks are trusted only when they are regular files owned by the user that
nobody else can read or write (:func:`private_file_problem`).
"""

from __future__ import annotations

import contextlib
import json
import os
import socket
import stat
import time
from dataclasses import dataclass
from pathlib import Path

__all__ = ["EditLock", "Holder", "acquire", "lock_path", "private_file_problem", "session_recovery_path"]


def lock_path(path: Path) -> Path:
    """The lock file of ``path``: ``.NAME.editing`` beside it."""
    return path.with_name(f".{path.name}.editing")


def session_recovery_path(path: Path, pid: int) -> Path:
    """The recovery copy of a session that does not hold the lock: ``.NAME.recovery.PID.json``."""
    return path.with_name(f".{path.name}.recovery.{pid}.json")


@dataclass(frozen=True)
class Holder:
    """The session that wrote a lock file."""

    pid: int
    host: str
    started: float
    #: the kernel's start time of the process (clock ticks since boot; Linux), or None
    ticks: int | None = None


def _ticks(pid: int) -> int | None:
    """The kernel start time of process ``pid`` (field 22 of ``/proc/PID/stat``), or None."""
    try:
        raw = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    try:
        return int(raw[raw.rindex(")") + 2:].split()[19])
    except (ValueError, IndexError):
        return None


def alive(holder: Holder) -> bool:
    """Whether the session that wrote the lock still runs (another host's: assumed so)."""
    if holder.host != socket.gethostname():
        return True
    try:
        os.kill(holder.pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass  # another user's process: it exists
    except OSError:
        return True
    if holder.ticks is not None:
        now = _ticks(holder.pid)
        if now is not None and now != holder.ticks:
            return False  # the id now names another process
    return True


def private_file_problem(st: os.stat_result) -> str | None:
    """Why a recovery copy or lock with status ``st`` (of ``os.lstat``) is not to be trusted, or
    None: not a regular file, owned by another user, or readable or writable by others."""
    if stat.S_ISLNK(st.st_mode):
        return "it is a symbolic link"
    if not stat.S_ISREG(st.st_mode):
        return "it is not a regular file"
    if hasattr(os, "geteuid") and st.st_uid != os.geteuid():
        return "it belongs to another user"
    if st.st_mode & 0o066:
        return f"others can read or change it (mode {stat.S_IMODE(st.st_mode):o}; chmod 600 it to have it offered)"
    return None


def _read_holder(path: Path) -> Holder | None:
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0))
    except OSError:
        return None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode) or st.st_size > 4096:
            return None
        data = json.loads(os.read(fd, 4096))
        ticks = data.get("ticks")
        return Holder(int(data["pid"]), str(data["host"]), float(data["started"]),
                      int(ticks) if isinstance(ticks, int) else None)
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None
    finally:
        os.close(fd)


@dataclass
class EditLock:
    """The outcome of :func:`acquire` for one session."""

    path: Path
    #: this session holds the lock (it then uses the usual recovery copy)
    held: bool
    #: the live session that holds it instead, if any
    other: Holder | None = None
    #: a stale lock that was replaced (its session ended without removing it)
    stale: Holder | None = None
    #: the recovery copy of an ended second session adopted as this session's
    adopted: Path | None = None

    def release(self) -> None:
        """Remove the lock file if it is still this session's."""
        if not self.held:
            return
        holder = _read_holder(self.path)
        if holder is not None and holder.pid == os.getpid() and holder.host == socket.gethostname():
            with contextlib.suppress(OSError):
                self.path.unlink()
        self.held = False


def acquire(path: Path, recovery: Path) -> EditLock:
    """Take the lock of the file ``path`` for this process (``recovery``: the usual recovery copy).

    Returns an :class:`EditLock`: ``held`` is False when another live session holds it
    (``other``), or when the folder does not allow a lock file (then nothing is shared to
    protect: no recovery copy can be written there either)."""
    lock = lock_path(path)
    me = {"pid": os.getpid(), "host": socket.gethostname(), "started": time.time(), "ticks": _ticks(os.getpid())}
    stale: Holder | None = None
    for _ in range(3):
        try:
            fd = os.open(lock, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600)
        except FileExistsError:
            holder = _read_holder(lock)
            if holder is not None and alive(holder):
                return EditLock(lock, False, other=holder)
            stale = holder
            with contextlib.suppress(FileNotFoundError):
                os.unlink(lock)  # stale or unreadable: replace it (O_EXCL again: one winner)
            continue
        except OSError:
            return EditLock(lock, False)
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            json.dump(me, f)
        out = EditLock(lock, True, stale=stale)
        out.adopted = _adopt(path, recovery)
        return out
    return EditLock(lock, False)


def _adopt(path: Path, recovery: Path) -> Path | None:
    """With no recovery copy of its own, the lock holder takes the newest copy left by a second
    session that has ended (renamed to ``recovery``); its former path, or None."""
    if os.path.lexists(recovery):
        return None
    prefix, suffix = f".{path.name}.recovery.", ".json"
    best: tuple[float, Path] | None = None
    try:
        names = os.listdir(path.parent)
    except OSError:
        return None
    for name in names:
        pid = name[len(prefix):-len(suffix)] if name.startswith(prefix) and name.endswith(suffix) else ""
        if not pid.isascii() or not pid.isdigit():
            continue
        if alive(Holder(int(pid), socket.gethostname(), 0.0)):
            continue  # that session still runs (or its id was reused: left alone)
        p = path.parent / name
        try:
            st = os.lstat(p)
        except OSError:
            continue
        if private_file_problem(st) is None and (best is None or st.st_mtime > best[0]):
            best = (st.st_mtime, p)
    if best is None:
        return None
    try:
        os.replace(best[1], recovery)
    except OSError:
        return None
    return best[1]
