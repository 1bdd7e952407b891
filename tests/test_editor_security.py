"""The editor's server on a shared machine and under hostile input (issue 20).

Every test here runs the real server (uvicorn on 127.0.0.1, in a thread or as the
``motioncurves edit`` command) and talks to it over real sockets: raw HTTP, WebSocket clients,
stalled readers and slow senders. What a browser does (the cookie-free token, the redirect file)
is in test_editor_browser_security.py.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import signal
import socket
import stat
import struct
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytest.importorskip("starlette")
pytest.importorskip("uvicorn")
websockets_sync = pytest.importorskip("websockets.sync.client")

import motioncurves as mc  # noqa: E402
from motioncurves import format as fmt  # noqa: E402
from motioncurves.clip import Clip  # noqa: E402
from motioncurves.editor import geometry, ops  # noqa: E402
from motioncurves.editor import session as session_mod  # noqa: E402
from motioncurves.editor.connections import Limits  # noqa: E402
from motioncurves.editor.ops import EditError  # noqa: E402
from motioncurves.editor.server import MAX_BODY, ServerThread, bind, create_app  # noqa: E402
from motioncurves.editor.session import EditorSession, Ticket, recovery_path  # noqa: E402
from motioncurves.editor.sessionlock import lock_path  # noqa: E402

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
        self.protocol = self.app.protocol  # type: ignore[attr-defined]
        self.server = ServerThread(self.app, sock).start()
        self.policy = self.server.policy

    def ws(self, **kw: Any) -> Any:
        """A WebSocket authenticated as the page does: the token as a subprotocol."""
        kw.setdefault("origin", self.origin)
        kw.setdefault("subprotocols", ["motioncurves", f"motioncurves.token.{TOKEN}"])
        return websockets_sync.connect(f"ws://127.0.0.1:{self.port}/ws", compression=None,
                                       max_size=None, open_timeout=10, **kw)

    def raw(self, request: bytes, timeout: float = 10) -> tuple[int, dict[str, str], bytes]:
        """Send raw bytes, read one response: (status, headers, body)."""
        with socket.create_connection(("127.0.0.1", self.port), timeout=timeout) as sock:
            sock.sendall(request)
            return read_response(sock)

    def get(self, path: str, headers: dict[str, str] | None = None) -> tuple[int, dict[str, str], bytes]:
        hdrs = {"Host": f"127.0.0.1:{self.port}", **(headers or {})}
        head = "".join(f"{k}: {v}\r\n" for k, v in hdrs.items())
        return self.raw(f"GET {path} HTTP/1.1\r\n{head}Connection: close\r\n\r\n".encode())

    def stop(self) -> None:
        self.server.stop()


@pytest.fixture
def live(clip_file: Path) -> Iterator[Live]:
    srv = Live(clip_file)
    try:
        yield srv
    finally:
        srv.stop()


def read_response(sock: socket.socket) -> tuple[int, dict[str, str], bytes]:
    data = b""
    while b"\r\n\r\n" not in data:
        b = sock.recv(65536)
        if not b:
            raise ConnectionError(f"closed before a response: {data!r}")
        data += b
    head, _, body = data.partition(b"\r\n\r\n")
    lines = head.decode("latin-1").split("\r\n")
    status = int(lines[0].split()[1])
    headers: dict[str, str] = {}
    for line in lines[1:]:
        k, _, v = line.partition(":")
        name = k.strip().lower()
        headers[name] = (headers[name] + ", " if name in headers else "") + v.strip()
    n = int(headers.get("content-length", "0"))
    while len(body) < n:
        b = sock.recv(65536)
        if not b:
            break
        body += b
    return status, headers, body


def closed_by_server(sock: socket.socket, timeout: float) -> bool:
    """True when the server closes (or resets) the connection within ``timeout`` seconds."""
    sock.settimeout(timeout)
    try:
        while sock.recv(65536):
            pass
        return True
    except (ConnectionResetError, BrokenPipeError):
        return True
    except TimeoutError:
        return False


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
# 1. the token: never a cookie, never in a redirect; only the printed host
# -------------------------------------------------------------------------------------------------


def test_the_token_is_presented_by_the_page_never_a_cookie(live: Live) -> None:
    for path in ("/", "/static/js/main.js", "/static/js/wire.js"):
        status, headers, _ = live.get(path)
        assert status == 200 and "set-cookie" not in headers, path
    assert live.get("/document")[0] == 403
    assert live.get("/document", {"Cookie": f"token={TOKEN}"})[0] == 403
    status, headers, body = live.get("/document", {"Authorization": f"Bearer {TOKEN}"})
    assert status == 200 and "set-cookie" not in headers
    assert decode(body)[0]["type"] == "document"
    with live.ws() as conn:
        assert conn.subprotocol == "motioncurves", "the server selects the protocol, never echoes the token"
        assert Client(conn).greeting["type"] == "hello"
    with pytest.raises(Exception, match="403"):
        live.ws(subprotocols=["motioncurves", "motioncurves.token.wrong"])


def test_no_redirect_repeats_the_url(live: Live) -> None:
    for path in ("/document/", "/static", "/static/", "/ws/", "/document//", "/static/js/", "/index.html"):
        for query in (f"?token={TOKEN}", ""):
            status, headers, body = live.get(path + query, {"Authorization": f"Bearer {TOKEN}"})
            assert status == 404, path + query
            assert "location" not in headers and TOKEN.encode() not in body, path + query


@pytest.mark.parametrize("host", ["localhost:{port}", "[::1]:{port}", "127.0.0.1", "127.0.0.1:{other}",
                                  "127.1:{port}", "0.0.0.0:{port}", "evil.example:{port}", "LOCALHOST:{port}", ""])
def test_only_the_host_of_the_printed_url_is_answered(live: Live, host: str) -> None:
    h = host.format(port=live.port, other=live.port + 1)
    for path in ("/", "/document"):
        status, _, body = live.raw(f"GET {path} HTTP/1.1\r\nHost: {h}\r\nAuthorization: Bearer {TOKEN}\r\n"
                                   f"Connection: close\r\n\r\n".encode())
        assert status in (400, 403), (h, path)
        assert b"<canvas" not in body and not body.startswith(b"\x00")
    assert live.get("/")[0] == 200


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


@pytest.mark.parametrize("to", ["ball\x00height", "ball\nheight", "ball\theight", "ball\x7fheight", "ball\x85h"])
def test_a_new_channel_name_with_a_control_character_is_refused(clip_file: Path, to: str) -> None:
    s = EditorSession(clip_file)
    before = s.clip
    pos = next(i for i, c in enumerate(to) if ord(c) < 32 or 127 <= ord(c) < 160)
    said = rf"^new name has a control character \(U\+{ord(to[pos]):04X} at position {pos}\)$"
    with pytest.raises(EditError, match=said):
        s.commit({"type": "rename_channel", "name": "ball.ty", "to": to})
    with pytest.raises(EditError, match="^name has a control character"):
        s.commit({"type": "add_channel", "name": to, "doc": {"keys": [{"t": 4, "v": 0}]}})
    assert s.clip is before and not s.state()["dirty"]
    with pytest.raises(EditError, match="^new name must be a non-empty string$"):
        s.commit({"type": "rename_channel", "name": "ball.ty", "to": ""})
    s.commit({"type": "rename_channel", "name": "ball.ty", "to": "ball.höhe"})  # not a control character
    assert "ball.höhe" in s.clip.channels


def test_saving_keeps_the_group_and_reports_hard_links(tmp_path: Path) -> None:
    if not hasattr(os, "chown"):
        pytest.skip("no owners and groups on this system")
    gid = 1 if os.geteuid() == 0 else next((g for g in os.getgroups() if g != os.getegid()), None)
    if gid is None:
        pytest.skip("the user belongs to no second group")
    target = tmp_path / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", target)
    os.chown(target, -1, gid)
    os.chmod(target, 0o640)
    s = EditorSession(target)
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0, "dv": 0.5}}})
    out = s.save()
    st = target.stat()
    assert (st.st_gid, stat.S_IMODE(st.st_mode)) == (gid, 0o640), "the file keeps its group and mode"
    assert "message" not in out.info, "one link: nothing to say"
    # a second hard link: the rename makes a new file, and the save says so in one line
    other = tmp_path / "ball_link.json"
    os.link(target, other)
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0, "dv": 0.25}}})
    out = s.save()
    assert out.info["message"] == ("ball.json had 2 hard links; the saved file is a new file, "
                                   "the other links keep the old content")
    assert "\n" not in out.info["message"]
    assert mc.load(target)["ball.ty"].keys[2].v == s.clip["ball.ty"].keys[2].v
    assert mc.load(other)["ball.ty"].keys[2].v != s.clip["ball.ty"].keys[2].v
    assert target.stat().st_gid == gid and target.stat().st_nlink == 1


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


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
def test_the_edit_verb_refuses_a_fifo(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from motioncurves.cli import main

    fifo = tmp_path / "clip.json"
    os.mkfifo(fifo)
    assert _in_thread(lambda: main(["edit", str(fifo), "--no-browser"]), 10) == 1
    assert "not a regular file" in capsys.readouterr().err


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


# -------------------------------------------------------------------------------------------------
# 2. nothing on the event loop waits for the session's lock
# -------------------------------------------------------------------------------------------------


def test_a_held_session_lock_freezes_nothing(live: Live) -> None:
    """While an edit holds the session's lock (here: the test holds it), the server still
    greets new sockets, serves files and answers what needs no edit, promptly."""
    with live.ws() as first:
        c1 = Client(first)
        assert live.session.lock.acquire(timeout=5)
        held = True
        try:
            commit = threading.Thread(target=lambda: c1.request(
                "commit", edit={"type": "move", "channels": {"ball.tx": {"idx": [1], "dt": 0, "dv": 1}}}),
                daemon=True)
            commit.start()  # queued behind the lock, in a worker thread
            t0 = time.monotonic()
            assert live.get("/static/js/main.js")[0] == 200
            with live.ws() as second:
                c2 = Client(second)
                assert c2.greeting["type"] == "hello" and not c2.greeting["state"]["dirty"]
                assert c2.request("state", timeout=5)["ok"]
                assert c2.request("x", raw="not json", timeout=5)["ok"] is False
                assert c2.request("nonsense", timeout=5)["ok"] is False
            elapsed = time.monotonic() - t0
            assert elapsed < 5, f"the server stalled {elapsed:.1f} s behind the session lock"
            assert commit.is_alive(), "the commit waits for the lock, off the event loop"
        finally:
            if held:
                live.session.lock.release()
        commit.join(30)
        assert not commit.is_alive() and live.session.dirty


# -------------------------------------------------------------------------------------------------
# 2. the work one message may cause is bounded
# -------------------------------------------------------------------------------------------------

#: zero in 20 scripts (and "0"): Python's int() reads any string of them as 0
ZEROS = ("0\u0660\u06f0\u07c0\u0966\u09e6\u0a66\u0ae6\u0b66\u0be6\u0c66"
         "\u0ce6\u0d66\u0de6\u0e50\u0ed0\u0f20\u1040\u1090\u17e0\u1810")

COSTLY = {
    "an inner loop of 10^6 repetitions": (
        {"type": "add_channel", "name": "cube.tx", "doc": {
            "keys": [{"t": 0, "v": 0}, {"t": 1, "v": 1}],
            "inner_loop": {"proto_start": 0, "proto_end": 1, "num_pre_loops": 0, "num_post_loops": 1_000_000}}},
        "repetitions"),
    "a bake every 1e-4 frames": ({"type": "bake", "channels": ["ball.tx"], "step": 1e-4}, "one edit makes at most"),
    "a bake every 1e-6 frames": ({"type": "bake", "channels": ["ball.tx", "ball.ty"], "step": 1e-6},
                                 "one edit makes at most"),
    "10^5 aliases of key 0": ({"type": "keys", "channel": "ball.ty",  # int() reads each as 0
                               "keys": {"".join(ZEROS[(i // len(ZEROS) ** j) % len(ZEROS)] for j in range(4)):
                                        {"t": 0, "v": 1} for i in range(100_000)}},
                              "keys given for a channel of"),
    "a few aliases of key 2": ({"type": "keys", "channel": "ball.ty",
                                "keys": {"2": {"t": 22, "v": 1}, "\u0662": {"t": 22, "v": 1}}}, "not a key index"),
    "unicode digits as an index": ({"type": "keys", "channel": "ball.ty", "keys": {"\u0662": {"t": 22, "v": 1}}},
                                   "not a key index"),
    "a padded index": ({"type": "keys", "channel": "ball.ty", "keys": {" 2": {"t": 22, "v": 1}}}, "not a key index"),
    "a zero-padded index": ({"type": "keys", "channel": "ball.ty", "keys": {"02": {"t": 22, "v": 1}}},
                            "not a key index"),
    "an underscored index": ({"type": "keys", "channel": "ball.ty", "keys": {"1_0": {"t": 22, "v": 1}}},
                             "not a key index"),
    "one index 10^5 times": ({"type": "move", "channels": {"ball.ty": {"idx": [2] * 100_000, "dt": 0, "dv": 1}}},
                             "key indices for"),
    "one index twice": ({"type": "delete", "channels": {"ball.ty": [2, 3, 2]}}, "given twice"),
    "one channel 10^5 times": ({"type": "insert", "channels": ["ball.ty"] * 100_000, "t": 13}, "named twice"),
    "a bake naming a channel twice": ({"type": "bake", "channels": ["ball.tx", "ball.tx"]}, "named twice"),
    "a paste of 300,000 keys": ({"type": "paste", "at": 100, "channels": {"ball.ty": [{"t": i, "v": 0}
                                                                                    for i in range(300_000)]}},
                                "one edit makes at most"),
}


@pytest.mark.parametrize("op", ["preview", "commit"])
@pytest.mark.parametrize("case", COSTLY.values(), ids=COSTLY.keys())
def test_costly_requests_are_refused_before_the_work(live: Live, clip_file: Path, case: Any, op: str) -> None:
    edit, message = case
    doc_before = fmt.clip_to_dict(live.session.clip)
    with live.ws() as conn:
        c = Client(conn)
        cpu0 = time.process_time()
        h = c.request(op, edit=edit)
        cpu = time.process_time() - cpu0
        assert h["ok"] is False and message in h["error"], h["error"]
        assert "\n" not in h["error"]
        assert c.request("state")["ok"], "the connection stays open"
    assert fmt.clip_to_dict(live.session.clip) == doc_before and not live.session.dirty
    # (the refusals cost little: what they refuse took 4.5-20 s of CPU before; this is the whole
    # test process, client and JSON included)
    assert cpu < 15, cpu


def test_a_curve_that_needs_millions_of_pieces_is_drawn_with_a_bounded_number(live: Live) -> None:
    """An elastic easing with a period of 1e-4 frames over 100 frames (10^6 oscillations): the
    draw model is cut at the piece budget instead of growing without bound (it took 25 s and
    2 GB at a period of 1e-2 before)."""
    edit = {"type": "add_channel", "name": "cube.tx",
            "doc": {"keys": [{"t": 0, "v": 0, "interp": "elastic", "period": 1e-4}, {"t": 100, "v": 1}]}}
    with live.ws() as conn:
        c = Client(conn)
        h = c.request("preview", edit=edit)
        assert h["ok"] and h["channels"][0]["nseg"] <= geometry.MAX_PIECES
    # a normal easing is still drawn within the tolerance
    m = geometry.channel_models("a", ops.load_channel(live.session.clip, "a", {
        "keys": [{"t": 0, "v": 0, "interp": "elastic"}, {"t": 24, "v": 1}]}))[0]
    assert len(m.segs) < geometry.MAX_PIECES


def test_typed_keys_are_validated_together(live: Live) -> None:
    """Many keys typed at once go through the loader in one call, errors named by the channel's
    own key index."""
    with live.ws() as conn:
        c = Client(conn)
        h = c.request("commit", edit={"type": "keys", "channel": "ball.ty",
                                      "keys": {"3": {"t": 22, "v": 1}, "5": {"t": 40, "v": "high"}}})
        assert h["ok"] is False and "key 5" in h["error"] and "field v" in h["error"], h["error"]
        ty = live.session.clip["ball.ty"]
        keys = {str(i): {"t": k.t, "v": k.v + 1} for i, k in enumerate(ty.keys)}
        h = c.request("commit", edit={"type": "keys", "channel": "ball.ty", "keys": keys})
        assert h["ok"], h
        assert [k.v for k in live.session.clip["ball.ty"].keys] == [k.v + 1 for k in ty.keys]


def test_an_edit_past_its_time_limit_is_abandoned_and_never_committed(clip_file: Path) -> None:
    srv = Live(clip_file, limits=Limits(edit_time_limit=0.5))
    try:
        with srv.ws() as conn:
            c = Client(conn)
            assert srv.session.lock.acquire(timeout=5)  # the edit cannot finish: the lock is busy
            try:
                t0 = time.monotonic()
                h = c.request("commit", edit={"type": "move", "channels": {"ball.tx": {"idx": [1], "dt": 0, "dv": 1}}})
                waited = time.monotonic() - t0
                assert h["ok"] is False and "abandoned" in h["error"], h
                assert waited < 5
            finally:
                srv.session.lock.release()
            time.sleep(0.3)  # the worker now runs the edit: it sees the abandoned ticket
            assert not srv.session.dirty and not srv.session.undo_stack
            h = c.request("commit", edit={"type": "move", "channels": {"ball.tx": {"idx": [1], "dt": 0, "dv": 1}}})
            assert h["ok"] and srv.session.dirty, "the connection and the session carry on"
    finally:
        srv.stop()


# -------------------------------------------------------------------------------------------------
# 2. a client that does not read holds up nobody, and is dropped
# -------------------------------------------------------------------------------------------------


def _stalled_websocket(port: int, origin: str) -> socket.socket:
    """A WebSocket handshake on a raw socket with a tiny receive buffer, then no reading at all."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    sock.connect(("127.0.0.1", port))
    sock.sendall((f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                  f"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
                  f"Sec-WebSocket-Protocol: motioncurves, motioncurves.token.{TOKEN}\r\n"
                  f"Origin: {origin}\r\n\r\n").encode())
    head = b""
    while b"\r\n\r\n" not in head:
        head += sock.recv(1)
    assert head.startswith(b"HTTP/1.1 101"), head
    return sock


def test_a_client_that_never_reads_is_dropped_and_blocks_no_one(tmp_path: Path) -> None:
    path = tmp_path / "big.json"
    chans = {f"obj.c{c}": {"keys": [{"t": 2 * i, "v": math.sin(0.1 * i + c)} for i in range(2000)]} for c in range(4)}
    path.write_text(json.dumps({"motioncurves": 1, "channels": chans}))
    srv = Live(path, limits=Limits(send_queue_frames=8, write_timeout=3))
    stalled = [_stalled_websocket(srv.port, srv.origin) for _ in range(3)]
    try:
        deadline = time.monotonic() + 10
        while len(srv.protocol.hub.clients) < 3 and time.monotonic() < deadline:
            time.sleep(0.05)
        with srv.ws() as conn:
            c = Client(conn)
            waits = []
            for i in range(30):  # each commit broadcasts a 2,000-key channel (~200 KB) to the stalled tabs
                t0 = time.monotonic()
                h = c.request("commit", edit={"type": "move", "channels": {f"obj.c{i % 4}": {
                    "idx": [5], "dt": 0, "dv": 0.01}}})
                waits.append(time.monotonic() - t0)
                assert h["ok"]
            assert max(waits) < 5, waits  # before: the third commit waited 15 s for a tab that never read
            assert len(srv.protocol.hub.clients) == 1, "the stalled tabs were dropped"
        for s in stalled:
            assert closed_by_server(s, 10), "a dropped client's socket is cut"
    finally:
        for s in stalled:
            s.close()
        srv.stop()


# -------------------------------------------------------------------------------------------------
# 2. idle and slow connections, the connection cap, request bodies
# -------------------------------------------------------------------------------------------------


def test_idle_and_slow_header_connections_are_closed(clip_file: Path) -> None:
    srv = Live(clip_file, limits=Limits(header_timeout=1.0, keep_alive=1.0))
    socks: list[socket.socket] = []
    try:
        for _ in range(60):  # connected, silent
            socks.append(socket.create_connection(("127.0.0.1", srv.port)))
        slow = []
        for _ in range(60):  # headers a byte at a time, never finished
            s = socket.create_connection(("127.0.0.1", srv.port))
            s.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1:")
            slow.append(s)
        socks += slow
        kept_alive = socket.create_connection(("127.0.0.1", srv.port))  # one request, then idle
        kept_alive.sendall(f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{srv.port}\r\n\r\n".encode())
        assert read_response(kept_alive)[0] == 200
        socks.append(kept_alive)
        t0 = time.monotonic()
        while time.monotonic() - t0 < 2.5:  # the slow ones keep sending, inside every keep-alive window
            for s in slow:
                with contextlib.suppress(OSError):
                    s.send(b"1")
            assert srv.get("/")[0] == 200, "a normal client is served meanwhile"
            time.sleep(0.3)
        assert all(closed_by_server(s, 3) for s in socks)
        assert len(srv.policy.live) <= 1 and srv.policy.timed_out >= 120
    finally:
        for s in socks:
            s.close()
        srv.stop()


def test_connections_are_capped_and_new_clients_still_get_in(clip_file: Path) -> None:
    srv = Live(clip_file, limits=Limits(max_connections=32, header_timeout=30))
    socks: list[socket.socket] = []
    try:
        for _ in range(100):
            socks.append(socket.create_connection(("127.0.0.1", srv.port)))
        time.sleep(0.5)
        assert len(srv.policy.live) <= 32
        for _ in range(5):  # each new client takes the place of the connection idle the longest
            assert srv.get("/")[0] == 200
        assert srv.policy.evicted >= 68
        closed = sum(closed_by_server(s, 0.2) for s in socks)
        assert closed >= 68
        # an editor's WebSocket is never evicted for an idle one
        with srv.ws() as conn:
            c = Client(conn)
            for _ in range(64):
                socks.append(socket.create_connection(("127.0.0.1", srv.port)))
            time.sleep(0.5)
            assert c.request("state", timeout=5)["ok"]
    finally:
        for s in socks:
            s.close()
        srv.stop()


def test_request_bodies_are_limited_on_the_bytes_received(live: Live) -> None:
    head = (f"POST /document HTTP/1.1\r\nHost: 127.0.0.1:{live.port}\r\nAuthorization: Bearer {TOKEN}\r\n"
            "Transfer-Encoding: chunked\r\n\r\n").encode()
    chunk = b"%x\r\n%s\r\n" % (4096, b"x" * 4096)
    with socket.create_connection(("127.0.0.1", live.port), timeout=10) as sock:
        sock.sendall(head)
        with contextlib.suppress(OSError):  # the server may answer and close before the last chunk
            for _ in range(MAX_BODY // 4096 + 4):
                sock.sendall(chunk)
        status, headers, _ = read_response(sock)
        assert status == 413 and headers.get("connection") == "close"
    status, _, _ = live.raw(head + chunk + b"0\r\n\r\n")
    assert status == 405, "a small body is read, and the method then refused"
    status, _, _ = live.raw(f"POST /document HTTP/1.1\r\nHost: 127.0.0.1:{live.port}\r\n"
                            f"Authorization: Bearer {TOKEN}\r\nContent-Length: {MAX_BODY + 1}\r\n\r\n".encode())
    assert status == 413


def test_a_body_that_never_arrives_times_out(clip_file: Path) -> None:
    srv = Live(clip_file, limits=Limits(body_timeout=0.5))
    try:
        status, headers, _ = srv.raw(f"POST /document HTTP/1.1\r\nHost: 127.0.0.1:{srv.port}\r\n"
                                     f"Authorization: Bearer {TOKEN}\r\nContent-Length: 100\r\n\r\nabc".encode())
        assert status == 408 and headers.get("connection") == "close"
    finally:
        srv.stop()


# -------------------------------------------------------------------------------------------------
# 3. SIGTERM keeps unsaved changes in the recovery copy, and says so
# -------------------------------------------------------------------------------------------------


def _src_env() -> dict[str, str]:
    env = dict(os.environ)
    src = str(Path(mc.__file__).resolve().parents[1])
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    return env


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_stopping_the_server_keeps_and_reports_the_unsaved_changes(clip_file: Path, sig: int) -> None:
    proc = subprocess.Popen([sys.executable, "-m", "motioncurves", "edit", str(clip_file), "--no-browser"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_src_env())
    try:
        assert proc.stdout is not None
        url = proc.stdout.readline().strip()
        base, token = url.split("#token=")
        port = int(base.rsplit(":", 1)[1].strip("/"))
        with websockets_sync.connect(f"ws://127.0.0.1:{port}/ws", origin=f"http://127.0.0.1:{port}",
                                     subprotocols=["motioncurves", f"motioncurves.token.{token}"],
                                     compression=None, max_size=None, open_timeout=30) as conn:
            c = Client(conn)
            h = c.request("commit", edit={"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0, "dv": 0.5}}})
            assert h["ok"] and h["state"]["dirty"]
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    rec = recovery_path(clip_file)
    assert f"unsaved changes are kept in {rec}" in err, err
    assert "Traceback" not in err
    assert proc.returncode == (0 if sig == signal.SIGTERM else 128 + sig)  # SIGTERM: a clean stop
    data = json.loads(rec.read_text())
    assert fmt.clip_from_dict(data["document"])["ball.ty"].keys[2].v == mc.load(clip_file)["ball.ty"].keys[2].v + 0.5
    assert stat.S_IMODE(rec.stat().st_mode) == 0o600, "the recovery copy is the user's alone"


_SLOW_TEARDOWN = """
import atexit, sys, time
atexit.register(time.sleep, 30)  # a slow interpreter teardown (a library's exit handler, a big heap)
from motioncurves.cli import main
sys.argv = ["motioncurves", "edit", sys.argv[1], "--no-browser"]
sys.exit(main())  # the command line's own arguments: the process is the command
"""


def test_sigterm_stops_the_command_without_waiting_for_the_interpreters_teardown(clip_file: Path) -> None:
    """``motioncurves edit`` ends its process once the server has stopped and the recovery copy is
    kept: the interpreter's teardown (0.4-0.5 s at load 14, seconds at load 25) is not part of the
    stop, which docs/editor.md bounds. Here a 30 s exit handler stands for a slow teardown."""
    proc = subprocess.Popen([sys.executable, "-c", _SLOW_TEARDOWN, str(clip_file)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_src_env())
    try:
        assert proc.stdout is not None
        base, token = proc.stdout.readline().strip().split("#token=")
        port = int(base.rsplit(":", 1)[1].strip("/"))
        with websockets_sync.connect(f"ws://127.0.0.1:{port}/ws", origin=f"http://127.0.0.1:{port}",
                                     subprotocols=["motioncurves", f"motioncurves.token.{token}"],
                                     compression=None, max_size=None, open_timeout=30) as conn:
            c = Client(conn)
            assert c.request("commit", edit={"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0,
                                                                                      "dv": 0.5}}})["ok"]
            t0 = time.monotonic()
            proc.send_signal(signal.SIGTERM)
            _, err = proc.communicate(timeout=60)
            took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0 and "Traceback" not in err, err
    rec = recovery_path(clip_file)
    assert f"unsaved changes are kept in {rec}" in err, err
    assert fmt.clip_from_dict(json.loads(rec.read_text())["document"])["ball.ty"].keys[2].v == \
        mc.load(clip_file)["ball.ty"].keys[2].v + 0.5
    assert not lock_path(clip_file).exists(), "the lock is released"
    assert took < 20, took  # (the exit handler would take 30 s)


# -------------------------------------------------------------------------------------------------
# 4. the 3-D preview's scene files: regular files inside the scene's folder only; stopping
#    never waits for a worker thread
# -------------------------------------------------------------------------------------------------

GLTF = Path(__file__).parent / "data" / "gltf" / "InterpolationTest" / "glTF"


@pytest.fixture
def scene_clip(tmp_path: Path) -> Path:
    """A clip converted from a .gltf with an external buffer, beside the model, in ``tmp/doc/``
    (and a file outside that folder)."""
    from motioncurves.cli import main

    doc = tmp_path / "doc"
    doc.mkdir()
    for f in GLTF.iterdir():
        shutil.copy(f, doc / f.name)
    (tmp_path / "outside.txt").write_text("not for the browser")
    assert main(["convert", str(doc / "InterpolationTest.gltf"), str(doc / "clip.json")]) == 0
    return doc / "clip.json"


def _start_edit(clip: Path, script: str | None = None) -> tuple[subprocess.Popen[str], int, str]:
    """``motioncurves edit CLIP --no-browser`` (or ``script``, which runs it) as a process: (it, port, token)."""
    cmd = [sys.executable, "-c", script] if script else [sys.executable, "-m", "motioncurves", "edit", str(clip),
                                                         "--no-browser"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_src_env())
    assert proc.stdout is not None
    url = proc.stdout.readline().strip()
    base, token = url.split("#token=")
    return proc, int(base.rsplit(":", 1)[1].strip("/")), token


def _http_get(port: int, path: str, token: str, timeout: float = 5) -> tuple[int, bytes]:
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as sock:
        sock.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nAuthorization: Bearer {token}\r\n"
                     "Connection: close\r\n\r\n".encode())
        status, _, body = read_response(sock)
    return status, body


def test_scene_files_are_served_only_as_regular_files_inside_the_folder(scene_clip: Path) -> None:
    doc = scene_clip.parent
    srv = Live(scene_clip)
    try:
        ok = srv.get("/scene/interpolation.bin", {"Authorization": f"Bearer {TOKEN}"})
        assert ok[0] == 200 and ok[2] == (doc / "interpolation.bin").read_bytes()
        # a symbolic link out of the folder, swapped in after the session opened
        (doc / "interpolation.bin").unlink()
        (doc / "interpolation.bin").symlink_to("../outside.txt")
        status, _, body = srv.get("/scene/interpolation.bin", {"Authorization": f"Bearer {TOKEN}"})
        assert status == 404 and b"not for the browser" not in body and b"outside the scene's folder" in body
        # a link that stays inside the folder is followed
        (doc / "interpolation.bin").unlink()
        shutil.copy(GLTF / "interpolation.bin", doc / "copy.bin")
        (doc / "interpolation.bin").symlink_to("copy.bin")
        assert srv.get("/scene/interpolation.bin", {"Authorization": f"Bearer {TOKEN}"})[2] == \
            (GLTF / "interpolation.bin").read_bytes()
        # a FIFO and a folder are refused at once, never read
        (doc / "interpolation.bin").unlink()
        os.mkfifo(doc / "interpolation.bin")
        for _ in range(8):
            status, _, body = srv.get("/scene/interpolation.bin", {"Authorization": f"Bearer {TOKEN}"})
            assert status == 404 and b"not a regular file" in body
        os.unlink(doc / "interpolation.bin")
        (doc / "interpolation.bin").mkdir()
        assert srv.get("/scene/interpolation.bin", {"Authorization": f"Bearer {TOKEN}"})[0] == 404
        assert srv.get("/scene.json", {"Authorization": f"Bearer {TOKEN}"})[0] == 200
    finally:
        srv.stop()


def test_a_fifo_in_the_scene_folder_neither_hangs_the_server_nor_its_stopping(scene_clip: Path) -> None:
    doc = scene_clip.parent
    proc, port, token = _start_edit(scene_clip)
    try:
        (doc / "interpolation.bin").unlink()
        os.mkfifo(doc / "interpolation.bin")
        for _ in range(8):
            assert _http_get(port, "/scene/interpolation.bin", token)[0] == 404
        assert _http_get(port, "/scene.json", token)[0] == 200
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=15)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0 and "Traceback" not in err, err


def test_sigterm_with_a_tab_still_loading_the_document_stops_quietly(tmp_path: Path) -> None:
    """A tab whose document is still on its way (a reader slower than the server: the response
    waits on the socket) when SIGTERM comes: the request is cancelled after the grace, and the
    server stops with status 0, saying nothing of uvicorn's cancelled requests (no traceback)."""
    rng = np.random.default_rng(2)
    chans = {f"o{c}.ch": {"keys": [{"t": float(i), "v": float(x)}
                                   for i, x in enumerate(rng.normal(size=1500).round(4))]} for c in range(50)}
    clip = tmp_path / "big.json"
    clip.write_text(json.dumps({"motioncurves": 1, "fps": 24, "channels": chans}))
    proc, port, token = _start_edit(clip)
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=10) as sock:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            sock.sendall(f"GET /document HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
                         f"Authorization: Bearer {token}\r\n\r\n".encode())
            assert sock.recv(12).startswith(b"HTTP/1.1 200")  # (then never read again)
            time.sleep(0.5)
            proc.send_signal(signal.SIGTERM)
            _, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    assert "Traceback" not in err and "ERROR" not in err and "Cancel" not in err, err


_SLOW_EDIT = """
import sys, time
from motioncurves.editor import ops
real = ops.OPS["add_channel"]
def slow(clip, req):  # an edit that takes a minute (a 240,000-key channel on a loaded machine)
    time.sleep(60)
    return real(clip, req)
ops.OPS["add_channel"] = slow
from motioncurves.cli import main
sys.exit(main(["edit", sys.argv[1], "--no-browser"]))
"""


def test_stopping_during_a_long_edit_is_prompt_and_keeps_the_copy_from_before_it(clip_file: Path) -> None:
    proc = subprocess.Popen([sys.executable, "-c", _SLOW_EDIT, str(clip_file)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_src_env())
    try:
        assert proc.stdout is not None
        base, token = proc.stdout.readline().strip().split("#token=")
        port = int(base.rsplit(":", 1)[1].strip("/"))
        with websockets_sync.connect(f"ws://127.0.0.1:{port}/ws", origin=f"http://127.0.0.1:{port}",
                                     subprotocols=["motioncurves", f"motioncurves.token.{token}"],
                                     compression=None, max_size=None, open_timeout=30) as conn:
            c = Client(conn)
            assert c.request("commit", edit={"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0,
                                                                                      "dv": 0.5}}})["ok"]
            conn.send(json.dumps({"id": 99, "op": "commit", "edit": {
                "type": "add_channel", "name": "big.tx", "doc": {"keys": [{"t": 0, "v": 0}, {"t": 1, "v": 1}]}}}))
            time.sleep(1.0)  # the edit is running
            t0 = time.monotonic()
            proc.send_signal(signal.SIGTERM)
            _, err = proc.communicate(timeout=20)
            took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert took < 15, took
    rec = recovery_path(clip_file)
    assert f"unsaved changes are kept in {rec}" in err and "Traceback" not in err, err
    kept = fmt.clip_from_dict(json.loads(rec.read_text())["document"])
    assert "big.tx" not in kept.channels
    assert kept["ball.ty"].keys[2].v == mc.load(clip_file)["ball.ty"].keys[2].v + 0.5


# -------------------------------------------------------------------------------------------------
# 5. two sessions of one file; a recovery copy someone else could have written or read
# -------------------------------------------------------------------------------------------------


def _ws_client(port: int, token: str) -> Any:
    return websockets_sync.connect(f"ws://127.0.0.1:{port}/ws", origin=f"http://127.0.0.1:{port}",
                                   subprotocols=["motioncurves", f"motioncurves.token.{token}"],
                                   compression=None, max_size=None, open_timeout=30)


def _stop(proc: subprocess.Popen[str]) -> str:
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=20)
    return err


def test_two_sessions_of_one_file_keep_their_own_recovery_copies(clip_file: Path) -> None:
    from motioncurves.editor.sessionlock import lock_path, session_recovery_path

    before = mc.load(clip_file)["ball.ty"].keys
    a, port_a, token_a = _start_edit(clip_file)
    b = None
    try:
        assert json.loads(lock_path(clip_file).read_text())["pid"] == a.pid
        b, port_b, token_b = _start_edit(clip_file)
        rec_a, rec_b = recovery_path(clip_file), session_recovery_path(clip_file, b.pid)
        with _ws_client(port_a, token_a) as conn_a, _ws_client(port_b, token_b) as conn_b:
            ca, cb = Client(conn_a), Client(conn_b)
            move = {"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0, "dv": 0.5}}}
            assert ca.request("commit", edit=move)["ok"]
            move_b = {"type": "move", "channels": {"ball.ty": {"idx": [3], "dt": 0, "dv": 0.25}}}
            assert cb.request("commit", edit=move_b)["ok"]
            assert rec_a.exists() and rec_b.exists()
            assert ca.request("save")["ok"]  # A's save leaves B's copy alone
        assert not rec_a.exists() and rec_b.exists()
        err_b = _stop(b)
        assert f"another editor session (pid {a.pid}" in err_b, err_b
        assert f"unsaved changes are kept in {rec_b}" in err_b, err_b
        kept = fmt.clip_from_dict(json.loads(rec_b.read_text())["document"])["ball.ty"].keys
        assert kept[3].v == before[3].v + 0.25 and kept[2].v == before[2].v  # B's edit, not A's
        err_a = _stop(a)
        assert "unsaved" not in err_a and "another editor session" not in err_a, err_a
        assert not lock_path(clip_file).exists(), "the lock is removed when its session ends"
    finally:
        for p in (a, b):
            if p is not None and p.poll() is None:
                p.kill()
                p.wait()


def test_a_stale_lock_is_replaced_and_an_ended_second_session_s_copy_adopted(clip_file: Path) -> None:
    from motioncurves.editor import sessionlock

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                          text=True, check=True)
    pid = int(dead.stdout)
    lock = sessionlock.lock_path(clip_file)
    lock.write_text(json.dumps({"pid": pid, "host": socket.gethostname(), "started": 0}))
    orphan = sessionlock.session_recovery_path(clip_file, pid)
    orphan.write_text("{}")
    orphan.chmod(0o600)
    got = sessionlock.acquire(clip_file, recovery_path(clip_file))
    try:
        assert got.held and got.stale is not None and got.stale.pid == pid and got.other is None
        assert got.adopted == orphan and recovery_path(clip_file).read_text() == "{}" and not orphan.exists()
        assert json.loads(lock.read_text())["pid"] == os.getpid()
        # a second taker sees this live session
        again = sessionlock.acquire(clip_file, recovery_path(clip_file))
        assert not again.held and again.other is not None and again.other.pid == os.getpid()
    finally:
        got.release()
    assert not lock.exists()


def test_a_recovery_copy_others_could_read_is_not_offered(clip_file: Path) -> None:
    s = EditorSession(clip_file)
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 0, "dv": 0.5}}})
    rec = recovery_path(clip_file)
    assert EditorSession(clip_file).recovery is not None  # the user's own, private copy is offered
    rec.chmod(0o644)
    other = EditorSession(clip_file)
    assert other.recovery is None and "others can read" in (other.recovery_refused or "")
    rec.chmod(0o600)
    target = clip_file.with_name("elsewhere.json")
    rec.rename(target)
    rec.symlink_to(target)
    linked = EditorSession(clip_file)
    assert linked.recovery is None and "symbolic link" in (linked.recovery_refused or "")


@pytest.mark.parametrize("port", ["abc", "70000", "-1", "1e3", "٣"])
def test_a_bad_port_is_a_usage_error(clip_file: Path, port: str, capsys: pytest.CaptureFixture[str]) -> None:
    from motioncurves.cli import main

    with pytest.raises(SystemExit) as e:
        main(["edit", str(clip_file), "--no-browser", "--port", port])
    assert e.value.code == 2
    assert "--port" in capsys.readouterr().err


def test_edit_errors_name_the_path_first(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from motioncurves.cli import main

    (tmp_path / "dir.json").mkdir()
    cases = {str(tmp_path / "dir.json"): "is a directory", str(tmp_path / "no" / "x.json"): "the folder does not exist",
             str(tmp_path / "clip.txt"): "the editor edits motioncurves files"}
    (tmp_path / "bad.json").write_text("{not json")
    cases[str(tmp_path / "bad.json")] = ""
    for path, reason in cases.items():
        assert main(["edit", path, "--no-browser"]) == 1
        err = capsys.readouterr().err
        assert err.startswith(f"motioncurves edit: {path}: {reason}") and err.count("\n") == 1, err


_NO_BROWSER = """
import sys, webbrowser
webbrowser.open = lambda *a, **k: False  # no browser can be started
from motioncurves.cli import main
sys.exit(main(["edit", sys.argv[1]]))
"""


def test_a_browser_that_cannot_be_started_is_said_with_the_url(clip_file: Path) -> None:
    proc = subprocess.Popen([sys.executable, "-c", _NO_BROWSER, str(clip_file)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_src_env())
    try:
        assert proc.stdout is not None and proc.stderr is not None
        url = proc.stdout.readline().strip()
        import select

        ready, _, _ = select.select([proc.stderr], [], [], 20)  # said at once, or never
        line = proc.stderr.readline() if ready else ""
        err = _stop(proc)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert line == f"motioncurves edit: could not start a web browser; open {url} in one\n", line + err


def test_a_websocket_beyond_the_tab_cap_is_told_why(clip_file: Path) -> None:
    from websockets.exceptions import ConnectionClosed

    srv = Live(clip_file, limits=Limits(max_clients=2))
    try:
        with srv.ws() as a, srv.ws() as b:
            Client(a), Client(b)
            with srv.ws() as c:  # the handshake succeeds (not a 403, as for a wrong token) ...
                with pytest.raises(ConnectionClosed) as e:
                    c.recv(timeout=10)
            assert e.value.rcvd is not None and e.value.rcvd.code == 1013  # ... then the reason
            assert e.value.rcvd.reason == "too many editor tabs are open on this document (2); close one"
    finally:
        srv.stop()
