"""The editor's server on a shared machine and under hostile input (issue 20).

Every test here runs the real server (uvicorn on 127.0.0.1, in a thread or as the
``motioncurves edit`` command) and talks to it over real sockets: raw HTTP, WebSocket clients,
stalled readers and slow senders. What a browser does (the cookie-free token, the redirect file)
is in test_editor_browser_security.py.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import stat
import struct
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("starlette")
pytest.importorskip("uvicorn")
websockets_sync = pytest.importorskip("websockets.sync.client")

import motioncurves as mc  # noqa: E402
from motioncurves import format as fmt  # noqa: E402
from motioncurves.clip import Clip  # noqa: E402
from motioncurves.editor import session as session_mod  # noqa: E402
from motioncurves.editor.ops import EditError  # noqa: E402
from motioncurves.editor.server import ServerThread, bind, create_app  # noqa: E402
from motioncurves.editor.session import EditorSession, Ticket, recovery_path  # noqa: E402

EXAMPLES = Path(mc.__file__).parent / "examples"
TOKEN = "security-test-token-0123456789abcdef"


@pytest.fixture
def clip_file(tmp_path: Path) -> Path:
    dst = tmp_path / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", dst)
    return dst


def decode(raw: bytes) -> tuple[dict[str, Any], bytes]:
    (n,) = struct.unpack("<I", raw[:4])
    return json.loads(raw[4:4 + n]), raw[4 + n:]


class Live:
    """The editor's app on a free 127.0.0.1 port, served by uvicorn in a thread."""

    def __init__(self, path: Path, **kw: Any) -> None:
        self.session = EditorSession(path)
        sock = bind(0)
        self.port = sock.getsockname()[1]
        self.origin = f"http://127.0.0.1:{self.port}"
        self.app = create_app(self.session, TOKEN, port=self.port, **kw)
        self.server = ServerThread(self.app, sock).start()

    def ws(self, **kw: Any) -> Any:
        kw.setdefault("origin", self.origin)
        return websockets_sync.connect(f"ws://127.0.0.1:{self.port}/ws?token={TOKEN}", compression=None,
                                       max_size=None, open_timeout=10, **kw)

    def stop(self) -> None:
        self.server.stop()


@pytest.fixture
def live(clip_file: Path) -> Iterator[Live]:
    srv = Live(clip_file)
    try:
        yield srv
    finally:
        srv.stop()


class Client:
    """A WebSocket client speaking the editor's protocol."""

    def __init__(self, conn: Any) -> None:
        self.conn = conn
        self.next_id = 0
        self.greeting, _ = decode(conn.recv(timeout=10))

    def request(self, op: str, timeout: float = 30, raw: str | None = None, **payload: Any) -> dict[str, Any]:
        self.next_id += 1
        rid = self.next_id
        self.conn.send(raw if raw is not None else json.dumps({"id": rid, "op": op, **payload}))
        while True:
            h, _ = decode(self.conn.recv(timeout=timeout))
            if h.get("id") == rid or (raw is not None and h.get("type") == "reply"):
                return h


# -------------------------------------------------------------------------------------------------
# 2. a failed edit leaves the document exactly as before, and the connection open
# -------------------------------------------------------------------------------------------------


def _nan_meta(live: Live) -> str:
    return ('{"id": 7, "op": "commit", "edit": {"type": "add_channel", "name": "cube.tx", '
            '"doc": {"keys": [{"t": 0, "v": 1}], "meta": {"note": NaN}}}}')


def _huge_time(live: Live) -> str:
    return ('{"id": 7, "op": "commit", "edit": {"type": "keys", "channel": "ball.ty", '
            '"keys": {"2": {"t": 1' + "0" * 400 + ', "v": 1}}}}')


@pytest.mark.parametrize("message", [_nan_meta, _huge_time], ids=["nan-in-meta", "huge-integer-time"])
def test_a_failed_commit_changes_nothing_and_keeps_the_connection(live: Live, clip_file: Path,
                                                                 message: Any) -> None:
    before = clip_file.read_bytes()
    doc_before = fmt.clip_to_dict(live.session.clip)
    with live.ws() as conn:
        c = Client(conn)
        h = c.request("commit", raw=message(live))
        assert h["id"] == 7 and h["ok"] is False and h["error"]
        assert not h["state"]["dirty"] and not h["state"]["can_undo"]
        assert fmt.clip_to_dict(live.session.clip) == doc_before
        assert not recovery_path(clip_file).exists()
        # the same socket still works: an edit, its recovery copy, a save
        h = c.request("commit", edit={"type": "move", "channels": {"ball.tx": {"idx": [1], "dt": 0, "dv": 1}}})
        assert h["ok"] and h["state"]["dirty"]
        assert recovery_path(clip_file).exists()
        assert c.request("save")["ok"]
    assert clip_file.read_bytes() != before
    assert mc.load(clip_file)["ball.tx"].keys[1].v == mc.load(EXAMPLES / "bouncing_ball.json")["ball.tx"].keys[1].v + 1


def test_an_unwritable_document_is_never_committed(clip_file: Path) -> None:
    """Whatever the loader lets through, the session serialises the new document before it
    changes anything: a clip that cannot be written is refused and the session is as before."""
    s = EditorSession(clip_file)
    doc_before = fmt.clip_to_dict(s.clip)
    bad = Clip(dict(s.clip.channels), fps=s.clip.fps, time_unit=s.clip.time_unit, meta={"note": math.nan})
    with pytest.raises(EditError, match="cannot be written"):
        s._push("bad", bad)
    assert fmt.clip_to_dict(s.clip) == doc_before and not s.dirty and not s.undo_stack
    assert not recovery_path(clip_file).exists()
    s.save()
    assert mc.load(clip_file).to_dict() == fmt.clip_from_dict(doc_before).to_dict()


LOADER_CASES = {
    "nan in the clip's meta": '{"motioncurves": 1, "meta": {"a": NaN}, "channels": {}}',
    "infinity deep in a key's meta": ('{"motioncurves": 1, "channels": {"a": {"keys": [{"t": 0, "v": 0, '
                                      '"meta": {"x": [1, {"y": -Infinity}]}}]}}}'),
    "nan in a channel's meta": ('{"motioncurves": 1, "channels": {"a": {"keys": [{"t": 0, "v": 0}], '
                                '"meta": {"m": NaN}}}}'),
    "a huge integer key time": '{"motioncurves": 1, "channels": {"a": {"keys": [{"t": 1' + "0" * 400 + ', "v": 0}]}}}',
    "a huge integer among many keys": ('{"motioncurves": 1, "channels": {"a": {"keys": [{"t": 0, "v": 0}, '
                                       '{"t": 1' + "0" * 400 + ', "v": 0}]}}}'),
    "a huge integer handle": ('{"motioncurves": 1, "channels": {"a": {"keys": [{"t": 0, "v": 0, "tangent": "free", '
                              '"in": [-1, 0], "out": [1' + "0" * 400 + ', 0]}, {"t": 5, "v": 1}]}}}'),
    "a huge integer loop bound": ('{"motioncurves": 1, "channels": {"a": {"keys": [{"t": 0, "v": 0}], '
                                  '"inner_loop": {"proto_start": 0, "proto_end": 1' + "0" * 400 + '}}}}'),
    "an integer of 5000 digits": '{"motioncurves": 1, "fps": 1' + "0" * 5000 + ', "channels": {}}',
}


@pytest.mark.parametrize("text", LOADER_CASES.values(), ids=LOADER_CASES.keys())
def test_the_loader_refuses_numbers_it_cannot_write_back(text: str, tmp_path: Path) -> None:
    with pytest.raises(mc.FormatError) as e:
        fmt.loads(text, file="clip.json")
    assert str(e.value).startswith("clip.json") and "\n" not in str(e.value)
    # and `motioncurves check` says so on one line (exit 1), as for any bad file
    from motioncurves.cli import main

    path = tmp_path / "clip.json"
    path.write_text(text)
    assert main(["check", str(path)]) == 1


# -------------------------------------------------------------------------------------------------
# 2. time limits and history
# -------------------------------------------------------------------------------------------------


def test_an_abandoned_edit_is_not_committed(clip_file: Path) -> None:
    s = EditorSession(clip_file)
    t = Ticket()
    assert t.abandon()
    with pytest.raises(EditError, match="abandoned"):
        s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0, "dv": 1}}}, ticket=t)
    assert not s.dirty and not s.undo_stack
    t2 = Ticket()
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0, "dv": 1}}}, ticket=t2)
    assert s.dirty and not t2.abandon(), "a committed edit cannot be abandoned any more"


def test_the_undo_history_is_bounded_in_keys(clip_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(session_mod, "MAX_HISTORY_KEYS", 5_000)
    s = EditorSession(clip_file)
    for i in range(12):  # each bake of ball.tx to 0.25-frame keys: ~240 keys, before and after
        s.commit({"type": "bake", "channels": ["ball.tx"], "step": 0.25 + 0.001 * i})
    held = sum(st.weight for st in s.undo_stack)
    assert held <= 5_000 and 1 <= len(s.undo_stack) < 12
    assert all(st.weight > 0 for st in s.undo_stack)
    while s.undo_stack:  # what is kept still undoes correctly, step by step
        s.undo()
    assert s.state()["can_redo"]


# -------------------------------------------------------------------------------------------------
# 3. files: symbolic links, FIFOs and huge files, SIGTERM
# -------------------------------------------------------------------------------------------------


def test_saving_writes_through_a_symbolic_link(tmp_path: Path) -> None:
    real_dir = tmp_path / "assets"
    real_dir.mkdir()
    target = real_dir / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", target)
    os.chmod(target, 0o640)
    link_dir = tmp_path / "shot"
    link_dir.mkdir()
    link = link_dir / "ball.json"
    link.symlink_to(Path("..") / "assets" / "ball.json")
    s = EditorSession(link)
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0, "dv": 0.5}}})
    s.save()
    assert link.is_symlink() and os.readlink(link) == str(Path("..") / "assets" / "ball.json")
    assert stat.S_IMODE(target.stat().st_mode) == 0o640, "the target keeps its permissions"
    assert mc.load(target)["ball.ty"].keys[2].v == s.clip["ball.ty"].keys[2].v
    assert sorted(p.name for p in real_dir.iterdir()) == ["ball.json"], "no temporary file left"
    assert sorted(p.name for p in link_dir.iterdir()) == ["ball.json"]
    assert s.check_disk() is False and s.state()["disk"] == "ok"


def _in_thread(fn: Any, timeout: float) -> Any:
    out: dict[str, Any] = {}

    def run() -> None:
        try:
            out["value"] = fn()
        except BaseException as e:  # noqa: BLE001 - handed to the test
            out["error"] = e

    th = threading.Thread(target=run, daemon=True)
    th.start()
    th.join(timeout)
    assert not th.is_alive(), f"{fn} did not return within {timeout} s"
    if "error" in out:
        raise out["error"]
    return out["value"]


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
def test_the_disk_watcher_never_blocks_on_a_fifo(clip_file: Path) -> None:
    s = EditorSession(clip_file)
    clip_file.unlink()
    os.mkfifo(clip_file)  # nobody writes to it: opening it to read would block forever
    try:
        assert _in_thread(s.check_disk, 10) is True
        assert s.state()["disk"] == "changed"
        with pytest.raises(mc.FormatError, match="not a regular file"):
            _in_thread(s.reload, 10)
        with pytest.raises(EditError):
            s.save()  # refuses: the file changed on disk
        with pytest.raises(EditError, match="not a regular file"):
            _in_thread(lambda: s.save(force=True), 10)
        assert stat.S_ISFIFO(os.stat(clip_file).st_mode)
        with pytest.raises(mc.FormatError, match="not a regular file"):
            _in_thread(lambda: EditorSession(clip_file), 10)
    finally:
        clip_file.unlink()


def test_the_disk_watcher_reads_no_more_than_it_expects(clip_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    s = EditorSession(clip_file)
    size = clip_file.stat().st_size
    reads: list[int] = []
    real_read = os.read

    def counting_read(fd: int, n: int) -> bytes:
        b = real_read(fd, n)
        reads.append(len(b))
        return b

    monkeypatch.setattr(session_mod.os, "read", counting_read)
    # a huge file swapped in (sparse: 64 GiB of nothing): noticed without reading a byte
    huge = clip_file.with_name("huge.tmp")
    with open(huge, "wb") as f:
        f.truncate(64 << 30)
    os.replace(huge, clip_file)
    assert _in_thread(s.check_disk, 10) is True and s.state()["disk"] == "changed"
    assert sum(reads) == 0
    assert _in_thread(s.check_disk, 10) is False  # and not looked at again while unchanged
    # the same size as the saved file but other bytes: read, at most once, at most size + 1 bytes
    original = (EXAMPLES / "bouncing_ball.json").read_bytes()
    clip_file.write_bytes(original[:-2] + b" \n")
    assert len(original) == size
    assert s.check_disk() is False and s.state()["disk"] == "changed"
    assert 0 < sum(reads) <= size + 1
    # back to the saved bytes (another mtime): ok again
    clip_file.write_bytes(original)
    assert s.check_disk() is True and s.state()["disk"] == "ok"
