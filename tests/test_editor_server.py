"""The curve editor's server: security (token, Host, Origin, paths, sizes), the edit protocol,
undo/redo, saving, recovery, disk-change detection, the draw models and the ``edit`` verb.

Browser-driven tests are in test_editor_browser.py; these run in-process (Starlette TestClient)
or against the geometry and edit functions directly.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import struct
import subprocess
import sys
import time
import urllib.request
from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytest.importorskip("starlette")
pytest.importorskip("uvicorn")
try:
    from starlette.testclient import TestClient
except (ImportError, RuntimeError) as e:  # it needs httpx2 (or httpx)
    pytest.skip(f"starlette's TestClient is not available: {e}", allow_module_level=True)

from starlette.websockets import WebSocketDisconnect  # noqa: E402

import motioncurves as mc  # noqa: E402
from motioncurves import format as fmt  # noqa: E402
from motioncurves.editor import geometry, ops  # noqa: E402
from motioncurves.editor.server import MAX_BODY, create_app  # noqa: E402
from motioncurves.editor.session import EditorSession, recovery_path  # noqa: E402
from motioncurves.extrapolation import CONSTANT, CYCLE, CYCLE_OFFSET, EXTEND, LINEAR, OSCILLATE  # noqa: E402

EXAMPLES = Path(mc.__file__).parent / "examples"
TOKEN = "test-token-123"
PORT = 8765
BASE = f"http://127.0.0.1:{PORT}"
ORIGIN = {"origin": BASE}
WS = f"ws://127.0.0.1:{PORT}/ws"


@pytest.fixture
def clip_file(tmp_path: Path) -> Path:
    dst = tmp_path / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", dst)
    return dst


@pytest.fixture
def client(clip_file: Path):
    app = create_app(clip_file, TOKEN, port=PORT)
    with TestClient(app, base_url=BASE) as c:
        yield c


def decode(raw: bytes) -> tuple[dict[str, Any], np.ndarray]:
    (n,) = struct.unpack("<I", raw[:4])
    header = json.loads(raw[4:4 + n])
    off = 4 + n
    off += (-off) % 8
    return header, np.frombuffer(raw[off:], dtype="<f8")


def request(ws: Any, op: str, **payload: Any) -> dict[str, Any]:
    request.counter = getattr(request, "counter", 0) + 1  # type: ignore[attr-defined]
    rid = request.counter  # type: ignore[attr-defined]
    ws.send_text(json.dumps({"id": rid, "op": op, **payload}))
    while True:
        h, _ = decode(ws.receive_bytes())
        if h.get("id") == rid:
            return h


# -------------------------------------------------------------------------------------------------
# security
# -------------------------------------------------------------------------------------------------


def test_the_page_is_public_and_sets_no_cookie(client: TestClient) -> None:
    """The page and the static files are the package's own files: they need no token, and no
    response ever sets a cookie (a cookie would reach every other server on 127.0.0.1)."""
    for path in ("/", f"/?token={TOKEN}", "/static/js/main.js", "/static/editor.css"):
        r = client.get(path)
        assert r.status_code == 200, path
        assert "set-cookie" not in r.headers, path
        assert not r.history  # answered directly, no redirect
    r = client.get("/")
    assert r.headers["content-type"].startswith("text/html") and "<canvas" in r.text
    assert not client.cookies


def test_the_document_needs_the_token(client: TestClient) -> None:
    assert client.get("/document").status_code == 403
    assert client.get("/document", headers={"authorization": "Bearer wrong"}).status_code == 403
    assert client.get("/document?token=wrong").status_code == 403
    for auth in (f"Bearer {TOKEN}", f"bearer {TOKEN}"):
        r = client.get("/document", headers={"authorization": auth})
        assert r.status_code == 200 and r.headers["content-type"] == "application/octet-stream"
        assert "set-cookie" not in r.headers
    assert client.get(f"/document?token={TOKEN}").status_code == 200  # for scripts
    # a token in a cookie is not a token
    assert client.get("/document", headers={"cookie": f"token={TOKEN}; mc_editor={TOKEN}"}).status_code == 403


def test_security_headers(client: TestClient) -> None:
    r = client.get(f"/?token={TOKEN}")
    csp = r.headers["content-security-policy"]
    assert "default-src 'none'" in csp and "script-src 'self'" in csp and "frame-ancestors 'none'" in csp
    assert r.headers["x-content-type-options"] == "nosniff"
    assert r.headers["referrer-policy"] == "no-referrer"
    assert r.headers["cache-control"] == "no-store"


def test_every_other_path_needs_the_token(clip_file: Path) -> None:
    with TestClient(create_app(clip_file, TOKEN, port=PORT), base_url=BASE) as c:
        for path in ("/document", "/nothing", "/ws", "/static/../server.py", "/index.html", "/document/",
                     "/static", "/static/nothing.js"):
            assert c.get(path).status_code == 403, path
        assert c.post("/", content=b"{}").status_code == 403


def test_unknown_paths_are_404(client: TestClient) -> None:
    q = f"?token={TOKEN}"
    for path in ("/nothing", "/index.html", "/static/", "/static/nothing.js", "/static/../server.py",
                 "/static/%2e%2e/server.py", "/static/js/../../server.py", "/etc/passwd", "/static/index.html",
                 "/favicon.ico", "/static/js/main.js/x", "/document/", "/static", "/ws/"):
        r = client.get(path + q, follow_redirects=False)
        assert r.status_code == 404, path
        assert "location" not in r.headers and TOKEN not in r.text, path
    r = client.get("/static/js/main.js" + q)
    assert r.status_code == 200
    assert r.headers["content-type"].startswith("text/javascript")
    assert client.get("/static/editor.css" + q).headers["content-type"].startswith("text/css")


def test_foreign_host_is_refused(clip_file: Path) -> None:
    app = create_app(clip_file, TOKEN, port=PORT)
    # only the host the printed URL names: "localhost" may resolve to another address (::1) that
    # another process holds, so the server never answers to it
    for base in ("http://evil.example:8765", "http://127.0.0.1:9999", "http://localhost.evil.example:8765",
                 "http://127.0.0.2:8765", f"http://localhost:{PORT}", f"http://[::1]:{PORT}", "http://127.0.0.1",
                 f"http://0.0.0.0:{PORT}", f"http://127.1:{PORT}"):
        with TestClient(app, base_url=base) as c:
            assert c.get("/").status_code == 403, base
            assert c.get(f"/document?token={TOKEN}").status_code == 403, base
    with TestClient(app, base_url=BASE) as c:
        assert c.get("/").status_code == 200


def test_foreign_origin_is_refused(client: TestClient) -> None:
    q = f"/document?token={TOKEN}"
    for origin in ("http://evil.example", f"http://evil.example:{PORT}", "null", f"https://127.0.0.1:{PORT}",
                   "http://127.0.0.1:1", f"http://localhost:{PORT}"):
        assert client.get(q, headers={"origin": origin}).status_code == 403, origin
        assert client.get("/static/js/main.js", headers={"origin": origin}).status_code == 403, origin
    assert client.get(q, headers={"origin": BASE}).status_code == 200
    assert client.get(q, headers={"sec-fetch-site": "cross-site"}).status_code == 403
    assert client.get("/static/js/main.js", headers={"sec-fetch-site": "cross-site"}).status_code == 403
    # opening the printed URL from elsewhere (another page, the redirect file) is a navigation to /
    nav = {"sec-fetch-site": "cross-site", "sec-fetch-mode": "navigate"}
    assert client.get("/", headers=nav).status_code == 200
    assert client.get(q, headers=nav).status_code == 403


def test_request_bodies_are_limited(client: TestClient) -> None:
    q = f"/document?token={TOKEN}"
    assert client.post(q, content=b"x" * (MAX_BODY + 1)).status_code == 413
    assert client.post(q, content=b"{}").status_code == 405

    def chunks() -> Any:  # no Content-Length: the limit holds on the bytes received
        for _ in range(MAX_BODY // 1024 + 2):
            yield b"x" * 1024

    assert client.post(q, content=chunks()).status_code == 413


def test_websocket_needs_token_and_origin(client: TestClient) -> None:
    with pytest.raises(WebSocketDisconnect):
        with client.websocket_connect(WS, headers=ORIGIN):
            pass
    with pytest.raises(WebSocketDisconnect):
        with client.websocket_connect(f"{WS}?token={TOKEN}", headers={"origin": "http://evil.example"}):
            pass
    with pytest.raises(WebSocketDisconnect):
        with client.websocket_connect(WS, headers=dict(ORIGIN), subprotocols=["motioncurves", "motioncurves.token.x"]):
            pass
    # the page's way: the token as a subprotocol beside the one the server selects
    offer = ["motioncurves", f"motioncurves.token.{TOKEN}"]
    with client.websocket_connect(WS, headers=dict(ORIGIN), subprotocols=offer) as ws:
        assert ws.accepted_subprotocol == "motioncurves"
        h, data = decode(ws.receive_bytes())
        assert h["type"] == "hello" and h["document"] == "/document" and len(data) == 0
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        h, data = decode(ws.receive_bytes())
        assert h["type"] == "hello" and h["document"] == "/document" and len(data) == 0
        version = h["version"]
    # the document it announces, over HTTP (with the token)
    r = client.get("/document", headers={"authorization": f"Bearer {TOKEN}"})
    assert r.status_code == 200 and r.headers["content-type"] == "application/octet-stream"
    h, data = decode(r.content)
    assert h["type"] == "document" and h["version"] == version
    assert [c["name"] for c in h["channels"]] == ["ball.tx", "ball.ty", "ball.sy"]
    # (in the compact layout: geometry.unpack reads it as the page does)
    rows = geometry.unpack(h["channels"], data)
    assert all(rows[c["name"]][0].shape == (c["nkeys"], len(geometry.KEY_COLUMNS))
               and rows[c["name"]][1].shape == (c["nseg"], 8) for c in h["channels"])


def test_websocket_rejects_non_json_and_binary(client: TestClient) -> None:
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        decode(ws.receive_bytes())
        ws.send_text("not json")
        h, _ = decode(ws.receive_bytes())
        assert h["ok"] is False
        ws.send_bytes(b"\x00\x01")
        with pytest.raises(WebSocketDisconnect):
            ws.receive_bytes()


# -------------------------------------------------------------------------------------------------
# the edit protocol
# -------------------------------------------------------------------------------------------------


def test_move_undo_redo_save(client: TestClient, clip_file: Path) -> None:
    original = mc.load(clip_file)
    rec = recovery_path(clip_file)
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        decode(ws.receive_bytes())
        edit = {"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 2.0, "dv": 0.25}}}
        h = request(ws, "preview", edit=edit)
        assert h["ok"] and h["preview"] and h["state"]["dirty"] is False
        assert not rec.exists()
        h = request(ws, "commit", edit=edit)
        assert h["ok"] and h["state"]["dirty"] and h["state"]["can_undo"]
        assert h["select"] == {"ball.ty": [2]}
        assert [c["name"] for c in h["channels"]] == ["ball.ty"]
        assert rec.exists(), "a recovery copy is written after each edit"
        v_commit = h["state"]["version"]
        h = request(ws, "undo")
        assert h["ok"] and not h["state"]["dirty"] and h["state"]["can_redo"]
        assert h["state"]["version"] > v_commit, "the document's version only grows (undo too)"
        assert not rec.exists(), "back at the saved state: no recovery copy"
        h = request(ws, "redo")
        assert h["state"]["dirty"]
        assert mc.load(clip_file)["ball.ty"].keys == original["ball.ty"].keys, "nothing written before save"
        h = request(ws, "save")
        assert h["ok"] and not h["state"]["dirty"]
        assert not rec.exists()
    saved = mc.load(clip_file)
    from motioncurves import edit as mc_edit

    expected = original.with_channel("ball.ty", mc_edit.move_keys(original["ball.ty"], [2], 2.0, 0.25))
    assert fmt.clip_to_dict(saved) == fmt.clip_to_dict(expected)
    t = np.linspace(-5, 70, 301)
    # bit for bit on one evaluation path (fast=None twice could straddle the kernels' background load)
    assert np.array_equal(saved.sample(t, fast=False), expected.sample(t, fast=False))


def test_invalid_documents_are_refused(client: TestClient, clip_file: Path) -> None:
    before = clip_file.read_bytes()
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        decode(ws.receive_bytes())
        bad = [
            {"type": "keys", "channel": "ball.ty", "keys": {"2": {"t": 22, "v": "high"}}},
            {"type": "keys", "channel": "ball.ty", "keys": {"2": {"t": 22, "v": 1, "interp": "wobbly"}}},
            {"type": "keys", "channel": "ball.ty", "keys": {"2": {"t": 22, "v": 1, "tangent": "free"}}},
            {"type": "keys", "channel": "ball.ty", "keys": {"2": {"t": 22, "v": 1, "colour": 3}}},
            {"type": "keys", "channel": "ball.ty", "keys": {"2": {"t": 40, "v": 1}}},
            {"type": "add_channel", "name": "x.y", "doc": {"keys": []}},
            {"type": "add_channel", "name": "x.y", "doc": {"keys": [{"t": 1, "v": 1}], "pre": "sideways"}},
            {"type": "channel", "name": "ball.ty", "settings": {"post": {"mode": "cycle", "count": 0}}},
            {"type": "channel", "name": "ball.ty", "settings": {"keys": []}},
            {"type": "paste", "at": 3, "channels": {"ball.ty": [{"t": 0, "v": float("1e400")}]}},
            {"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 100, "dv": 0}}},
            {"type": "move", "channels": {"ball.ty": {"idx": [99], "dt": 1, "dv": 0}}},
            {"type": "move", "channels": {"nope": {"idx": [0], "dt": 1, "dv": 0}}},
            {"type": "handle", "channel": "ball.ty", "key": 2, "side": "up", "dt": 1, "dv": 0},
            {"type": "explode"},
            "not an object",
        ]
        for edit in bad:
            text = json.dumps({"id": 1, "op": "commit", "edit": edit}).replace("Infinity", "1e999")
            ws.send_text(text)
            h, _ = decode(ws.receive_bytes())
            assert h["ok"] is False, edit
            assert h["error"]
            assert not h["state"]["can_undo"]
        assert request(ws, "save")["ok"]
    assert mc.load(clip_file).to_dict() == fmt.loads(before).to_dict()


def test_typed_keys_go_through_the_loader(client: TestClient, clip_file: Path) -> None:
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        decode(ws.receive_bytes())
        doc = {"t": 23.5, "v": 1.125, "interp": "bezier", "tangent": ["free", "aligned"],
               "in": [-2.0, 0.5], "out": [3.0, -0.25]}
        h = request(ws, "commit", edit={"type": "keys", "channel": "ball.ty", "keys": {"2": doc}})
        assert h["ok"], h
        request(ws, "save")
    k = mc.load(clip_file)["ball.ty"].keys[2]
    assert (k.t, k.v, k.tangent, k.in_handle) == (23.5, 1.125, ("free", "aligned"), (-2.0, 0.5))
    assert k.out_handle == pytest.approx((3.0, -0.25))


def test_insert_delete_interp_tangent_paste_bake(client: TestClient, clip_file: Path) -> None:
    from motioncurves import edit as mc_edit

    original = mc.load(clip_file)
    ty = original["ball.ty"]
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        decode(ws.receive_bytes())
        h = request(ws, "commit", edit={"type": "insert", "channels": ["ball.ty"], "t": 17})
        assert h["ok"] and h["select"] == {"ball.ty": [2]}
        exp = mc_edit.insert_key(ty, 17.0)
        h = request(ws, "commit", edit={"type": "delete", "channels": {"ball.ty": [5, 6]}})
        assert h["ok"] and "deviation" in h["info"]
        exp, _ = mc_edit.delete_keys(exp, [5, 6])
        h = request(ws, "commit", edit={"type": "interp", "channels": {"ball.ty": [0]}, "interp": "linear"})
        exp = mc_edit.set_interpolation(exp, [0], "linear")
        h = request(ws, "commit", edit={"type": "tangent", "channels": {"ball.ty": [3]}, "mode": "free",
                                        "side": "both"})
        exp = mc_edit.set_tangents(exp, [3], "free", side="both")
        h = request(ws, "commit", edit={"type": "paste", "at": 70.0,
                                        "channels": {"ball.ty": [{"t": 0, "v": 0.5}, {"t": 4, "v": 0.75}]}})
        assert h["ok"] and h["select"]["ball.ty"] == [len(exp.keys), len(exp.keys) + 1]
        exp = exp.with_keys([*exp.keys, mc.Key(70, 0.5), mc.Key(74, 0.75)])
        h = request(ws, "commit", edit={"type": "bake", "channels": ["ball.tx"]})
        assert h["ok"]
        baked = mc_edit.bake(original["ball.tx"], step=1.0)
        # a channel losing all its keys is removed
        h = request(ws, "commit", edit={"type": "delete", "channels": {"ball.sy": list(range(6))}})
        assert h["ok"] and "ball.sy" in h["removed"]
        request(ws, "save")
    saved = mc.load(clip_file)
    assert list(saved.channels) == ["ball.tx", "ball.ty"]
    assert fmt.clip_to_dict(saved)["channels"]["ball.ty"] == fmt.clip_to_dict(
        original.with_channel("ball.ty", exp))["channels"]["ball.ty"]
    assert fmt.clip_to_dict(saved)["channels"]["ball.tx"] == fmt.clip_to_dict(
        original.with_channel("ball.tx", baked))["channels"]["ball.tx"]


def test_insert_on_easing_segment_is_explained(client: TestClient) -> None:
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        decode(ws.receive_bytes())
        h = request(ws, "commit", edit={"type": "insert", "channels": ["ball.sy"], "t": 13})
        assert h["ok"] is False and "easing" in h["error"]


def test_channels_add_rename_remove_settings(client: TestClient, clip_file: Path) -> None:
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        decode(ws.receive_bytes())
        assert request(ws, "commit", edit={"type": "add_channel", "name": "cube.rx",
                                           "doc": {"keys": [{"t": 4, "v": 0}]}})["ok"]
        assert request(ws, "commit", edit={"type": "add_channel", "name": "cube.rx",
                                           "doc": {"keys": [{"t": 4, "v": 0}]}})["ok"] is False
        h = request(ws, "commit", edit={"type": "rename_channel", "name": "cube.rx", "to": "cube.ry"})
        assert h["ok"] and h["removed"] == ["cube.rx"] and "cube.ry" in h["order"]
        h = request(ws, "commit", edit={"type": "channel", "name": "ball.ty",
                                        "settings": {"post": {"mode": "cycle", "count": 2}, "weighted": False}})
        assert h["ok"], h
        assert request(ws, "commit", edit={"type": "remove_channel", "name": "ball.tx"})["ok"]
        request(ws, "save")
    saved = mc.load(clip_file)
    assert list(saved.channels) == ["ball.ty", "ball.sy", "cube.ry"]
    assert saved["ball.ty"].post.count == 2 and not saved["ball.ty"].weighted


def test_a_second_tab_sees_the_edits(client: TestClient) -> None:
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as a, \
            client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as b:
        decode(a.receive_bytes())
        decode(b.receive_bytes())
        request(a, "commit", edit={"type": "move", "channels": {"ball.tx": {"idx": [1], "dt": 0, "dv": 1}}})
        h, _ = decode(b.receive_bytes())
        assert h["type"] == "update" and [c["name"] for c in h["channels"]] == ["ball.tx"]
        assert h["state"]["dirty"]


# -------------------------------------------------------------------------------------------------
# sessions: new files, recovery, disk changes
# -------------------------------------------------------------------------------------------------


def test_new_file_is_created_on_first_save(tmp_path: Path) -> None:
    path = tmp_path / "new.json"
    s = EditorSession(path)
    assert s.state()["new"] and not path.exists()
    s.commit({"type": "add_channel", "name": "a.tx", "doc": {"keys": [{"t": 0, "v": 1}, {"t": 10, "v": 2}]}})
    assert not path.exists()
    s.save()
    assert mc.load(path)["a.tx"](5.0) == pytest.approx(1.5)
    with pytest.raises(mc.FormatError):
        EditorSession(tmp_path / "missing" / "x.json")


def test_recovery_is_offered_and_restored(clip_file: Path) -> None:
    s = EditorSession(clip_file)
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 1.0, "dv": 0.5}}})
    edited = s.clip
    rec = recovery_path(clip_file)
    assert rec.exists() and rec.name == ".ball.json.recovery.json"
    data = json.loads(rec.read_text())
    assert fmt.clip_from_dict(data["document"]).to_dict() == edited.to_dict()
    # the server dies here; the next session offers the recovered edits
    s2 = EditorSession(clip_file)
    assert s2.recovery and s2.recovery["matches_file"] and not s2.dirty
    s2.restore_recovery()
    assert s2.dirty and s2.clip.to_dict() == edited.to_dict()
    s2.save()
    assert not rec.exists() and mc.load(clip_file).to_dict() == edited.to_dict()
    # discarding removes it
    s3 = EditorSession(clip_file)
    s3.commit({"type": "move", "channels": {"ball.tx": {"idx": [0], "dt": 0, "dv": 1}}})
    s4 = EditorSession(clip_file)
    assert s4.recovery
    s4.discard_recovery()
    assert not rec.exists() and s4.state()["recovery"] is None


def test_disk_changes_are_detected(clip_file: Path) -> None:
    s = EditorSession(clip_file)
    assert not s.check_disk()
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 1.0, "dv": 0.5}}})
    time.sleep(0.01)
    other = mc.load(clip_file).without_channel("ball.sy")
    other.save(clip_file)
    assert s.check_disk() and s.state()["disk"] == "changed"
    with pytest.raises(ops.EditError, match="changed on disk"):
        s.save()
    s.save(force=True)
    assert s.state()["disk"] == "ok" and "ball.sy" in mc.load(clip_file).channels
    # touching the file without changing it is not a change
    os.utime(clip_file, None)
    assert s.check_disk() is False and s.state()["disk"] == "ok"
    clip_file.unlink()
    assert s.check_disk() and s.state()["disk"] == "deleted"
    s.save()
    assert clip_file.exists()


def test_reload_from_disk(clip_file: Path) -> None:
    s = EditorSession(clip_file)
    s.commit({"type": "move", "channels": {"ball.ty": {"idx": [2], "dt": 1.0, "dv": 0.5}}})
    mc.load(clip_file).without_channel("ball.sy").save(clip_file)
    out = s.reload()
    assert "ball.sy" in out.removed and not s.dirty and not s.undo_stack
    assert not recovery_path(clip_file).exists()


# -------------------------------------------------------------------------------------------------
# handle drags: Blender's rules and the exact monotonicity condition
# -------------------------------------------------------------------------------------------------


def _monotone(a: float, b: float) -> bool:
    return a + b <= 1 or (1 - a - b) ** 2 <= a * b


def test_constrained_handles_stay_monotone() -> None:
    rng = np.random.default_rng(3)
    for _ in range(2000):
        seg = float(rng.uniform(0.5, 20))
        other = float(rng.uniform(0, 1.3)) * seg
        dt = float(rng.uniform(-1, 3)) * seg
        dv = float(rng.normal())
        ndt, ndv = ops.constrain_handle((dt, dv), "out", seg, other, True)
        assert ndt >= 0
        if other / seg <= 4 / 3:
            assert _monotone(ndt / seg, other / seg), (dt, other, seg)
        limit = ops.monotone_extent_limits(other / seg)[1]
        if dt > 0 and _monotone(dt / seg, other / seg) and dt / seg <= limit - 2e-5:
            assert (ndt, ndv) == (dt, dv), "valid handles are left alone"
        if ndt > 0 and dt > 0:
            assert ndv / ndt == pytest.approx(dv / dt), "shortened along its own direction"


def test_handles_may_reach_past_the_segment_while_monotone() -> None:
    seg, b = 10.0, 0.02
    lo, hi = ops.monotone_extent_limits(b)
    assert hi > 1, "with a short other handle the limit is beyond the segment"
    ndt, _ = ops.constrain_handle((1.05 * seg, 1.0), "out", seg, b * seg, True)
    assert ndt == pytest.approx(1.05 * seg), "not clamped to the segment"
    ndt, _ = ops.constrain_handle((5 * seg, 1.0), "out", seg, b * seg, True)
    assert ndt / seg == pytest.approx(hi - ops.HANDLE_PAD)


def test_drag_handle_modes_follow_blender() -> None:
    c = mc.load(EXAMPLES / "bouncing_ball.json")["ball.ty"]
    # auto_clamped key 2: both sides become aligned, the other handle mirrors (its length kept)
    hin, hout = c.handles
    d = ops.drag_handle(c, 2, "out", 2.0, 0.6)
    k = d.keys[2]
    assert k.tangent == ("aligned", "aligned")
    assert k.out_handle == pytest.approx((2.0, 0.6))
    length = math.hypot(*hin[2])
    assert math.hypot(*k.in_handle) == pytest.approx(length)
    assert k.in_handle[0] * 0.6 == pytest.approx(k.in_handle[1] * 2.0)  # collinear
    # vector key 1: the dragged side becomes free, the other keeps its mode
    d = ops.drag_handle(c, 1, "out", 1.0, 0.5)
    assert d.keys[1].tangent == ("vector", "free") and d.keys[1].out_handle == (1.0, 0.5)
    # free handles move alone
    d2 = ops.drag_handle(d, 1, "in", -1.0, 0.2)
    assert d2.keys[1].out_handle == (1.0, 0.5) and d2.keys[1].in_handle == (-1.0, 0.2)
    # pointing the wrong way in time is refused by construction
    d3 = ops.drag_handle(c, 2, "out", -3.0, 0.5)
    assert d3.keys[2].out_handle[0] == 0.0


# -------------------------------------------------------------------------------------------------
# draw models: the Bézier segments the browser draws equal the engine
# -------------------------------------------------------------------------------------------------


def _bez_eval(r: np.ndarray, t: float) -> float:
    x0, x1, x2, x3, y0, y1, y2, y3 = r
    h = x3 - x0
    s = min(max((t - x0) / h, 0.0), 1.0)
    a, b = (x1 - x0) / h, (x2 - x0) / h
    c1, c2, c3 = 3 * a, 3 * b - 6 * a, 1 + 3 * a - 3 * b
    lo, hi, u = 0.0, 1.0, s
    for _ in range(100):
        f = ((c3 * u + c2) * u + c1) * u - s
        if abs(f) <= 1e-15:
            break
        fp = (3 * c3 * u + 2 * c2) * u + c1
        if f > 0:
            hi = u
        else:
            lo = u
        un = u - f / fp if fp else 0.5 * (lo + hi)
        if not lo < un < hi:
            un = 0.5 * (lo + hi)
        if abs(un - u) <= 1e-16:
            u = un
            break
        u = un
    m = 1 - u
    return float(m**3 * y0 + 3 * m * m * u * y1 + 3 * m * u * u * y2 + u**3 * y3)


def _model_eval(m: geometry.ChannelModel, t: float) -> float:
    """A Python transcription of static/js/model.js Channel.evaluate (kept in step with it)."""
    e = m.ends
    t0, t1 = e["t0"], e["t1"]
    P = t1 - t0
    tm, off = t, 0.0
    for side in ("pre", "post"):
        r = e[side]
        if side == "pre":
            outside, dist, anchor = t < t0, t0 - t, t0
        else:
            outside, dist, anchor = t >= t1, t - t1, t1
        if not outside:
            continue
        mode = r["mode"]
        if mode in (CYCLE, CYCLE_OFFSET, OSCILLATE) and P > 0:
            k = 0 if (side == "post" and dist == 0) else max(math.ceil(dist / P), 0)
            if r["count"] > 0 and k > r["count"]:
                mode = LINEAR if r["beyond"] == LINEAR else CONSTANT
            else:
                rr = dist - (k - 1) * P
                refl = mode == OSCILLATE and k % 2 == 1
                mapped = (t1 - rr if refl else t - k * P) if side == "post" else (t0 + rr if refl else t + k * P)
                tm = min(max(mapped, t0), t1)
                if mode == CYCLE_OFFSET:
                    off = k * e["delta"] if side == "post" else -k * e["pre_delta"]
                break
        if mode == LINEAR:
            return float(r["value"] + r["slope"] * (t - anchor))
        if mode != EXTEND:
            return float(r["value"])
    if tm == t1 and e["post"]["mode"] != EXTEND:
        return float(e["post"]["value"] + off)
    j = int(np.clip(np.searchsorted(m.segs[:, 0], tm, side="right") - 1, 0, len(m.segs) - 1))
    for s, v in m.knot_values:
        if s == j and tm == m.segs[j, 0]:
            return float(v + off)
    return _bez_eval(m.segs[j], tm) + off


def _span(v: np.ndarray) -> float:
    """The channel's value range (its magnitude, or 1, for a flat channel)."""
    span = float(np.ptp(v))
    return span if span > 0 else max(1.0, float(np.max(np.abs(v))))


@pytest.mark.parametrize("example", sorted(p.name for p in EXAMPLES.glob("*.json")))
def test_draw_models_equal_the_engine(example: str) -> None:
    clip = mc.load(EXAMPLES / example)
    lo, hi = clip.time_range
    span = hi - lo
    times = np.unique(np.concatenate([np.linspace(lo - 2.3 * span, hi + 2.3 * span, 1501),
                                      np.arange(math.floor(lo) - 30, hi + 30, 0.25)]))
    vals = clip.sample(times)
    for name, ch in clip.channels.items():
        for m in geometry.channel_models(name, ch):
            row = clip.names.index(m.name)
            got = np.array([_model_eval(m, float(t)) for t in times])
            scale = _span(vals[row])
            assert np.max(np.abs(got - vals[row])) <= 1e-6 * scale, m.name


def test_draw_models_of_other_channel_kinds() -> None:
    from motioncurves.bspline import BSplineCurve

    doc = {"motioncurves": 1, "channels": {
        "a.spline": {"bspline": {"degree": 5, "knots": [0] * 6 + [10, 20] + [30] * 6,
                                 "control": [0, 1, -1, 2, 0, 1, 0, 3]}, "post": "cycle"},
        "a.cubic": {"bspline": {"degree": 3, "knots": [0, 0, 0, 0, 12, 24, 24, 24, 24],
                                "control": [0, 0.2, 0.9, 0.4, 1]}},
        "a.ease": {"keys": [{"t": 0, "v": 0, "interp": "elastic"}, {"t": 20, "v": 1, "interp": "bounce"},
                            {"t": 40, "v": -1, "interp": "expo", "easing": "in_out"}, {"t": 50, "v": 2}],
                   "pre": "oscillate", "post": {"mode": "cycle_offset", "count": 2, "beyond": "linear"}},
        "a.dual": {"keys": [{"t": 0, "v": 0}, {"t": 10, "v": 1, "v_in": 3, "interp": "step_next"},
                            {"t": 20, "v": 2, "interp": "linear"}, {"t": 30, "v": 0}],
                   "weighted": False, "post": "linear", "pre": "linear"},
        "one.key": {"keys": [{"t": 5, "v": 2, "interp": "linear"}], "post": "linear"}}}
    clip = fmt.clip_from_dict(doc)
    assert isinstance(clip["a.spline"], BSplineCurve)
    times = np.unique(np.concatenate([np.linspace(-80, 160, 4001), np.arange(-5, 60, 0.5)]))
    vals = clip.sample(times)
    for name, ch in clip.channels.items():
        for m in geometry.channel_models(name, ch):
            row = clip.names.index(m.name)
            got = np.array([_model_eval(m, float(t)) for t in times])
            scale = _span(vals[row])
            assert np.max(np.abs(got - vals[row])) <= 1e-6 * scale, m.name


def test_exact_segments_are_sent_exactly() -> None:
    c = mc.load(EXAMPLES / "bouncing_ball.json")["ball.ty"]
    (m,) = geometry.channel_models("ball.ty", c)
    pw = c.piecewise
    assert len(m.segs) == pw.n_segments, "Bézier and cubic segments need no approximation"
    for s in range(pw.n_segments):
        if pw.kinds[s] == 1:
            assert np.array_equal(m.segs[s], pw.coef[s, :8])
    assert np.array_equal(m.keys[:, 0], c.times) and np.array_equal(m.keys[:, 3:5], c.handles[0])


# -------------------------------------------------------------------------------------------------
# the edit verb
# -------------------------------------------------------------------------------------------------


def _src_env() -> dict[str, str]:
    env = dict(os.environ)
    src = str(Path(mc.__file__).resolve().parents[1])
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    return env


def test_edit_verb_prints_the_url_first(clip_file: Path) -> None:
    proc = subprocess.Popen([sys.executable, "-m", "motioncurves", "edit", str(clip_file), "--no-browser"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_src_env())
    try:
        line = proc.stdout.readline().strip() if proc.stdout else ""
        assert line.startswith("http://127.0.0.1:") and "/#token=" in line, line
        base, token = line.split("#token=", 1)
        assert len(token) >= 32
        deadline = time.time() + 20
        while True:
            try:
                with urllib.request.urlopen(line, timeout=5) as r:
                    assert r.status == 200 and b"<canvas" in r.read()
                break
            except OSError:
                if time.time() > deadline:
                    raise
                time.sleep(0.1)
        with pytest.raises(urllib.error.HTTPError) as e:
            urllib.request.urlopen(base + "document", timeout=5)
        assert e.value.code == 403
        req = urllib.request.Request(base + "document", headers={"Authorization": f"Bearer {token}"})
        with urllib.request.urlopen(req, timeout=5) as r:
            assert r.status == 200 and r.headers["content-type"] == "application/octet-stream"
    finally:
        proc.terminate()
        proc.wait(10)


def test_edit_verb_user_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from motioncurves.cli import main

    assert main(["edit", str(tmp_path / "clip.bvh"), "--no-browser"]) == 1
    assert "motioncurves files" in capsys.readouterr().err
    assert main(["edit", str(tmp_path / "nope" / "clip.json"), "--no-browser"]) == 1
    assert "folder does not exist" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text('{"motioncurves": 1, "channels": {"a": {"keys": [{"t": 0}]}}}')
    assert main(["edit", str(bad), "--no-browser"]) == 1
    err = capsys.readouterr().err
    assert "bad.json" in err and "channel a" in err and "Traceback" not in err


def test_report_is_the_motion_report_and_incremental(clip_file: Path) -> None:
    report = pytest.importorskip("motioncurves.report")
    from motioncurves import edit as mc_edit
    from motioncurves.editor.server import ReportCache, _flag

    clip = mc.load(clip_file)
    cache = ReportCache()
    got = cache.compute(clip)
    want = [_flag(f) for f in report.motion_report(clip).to_dict()["flags"]]
    assert got is not None and sorted(map(str, got)) == sorted(map(str, want))
    kept = cache.flags["ball.tx"]
    edited = clip.with_channel("ball.ty", mc_edit.move_keys(clip["ball.ty"], [2], 0.0, 0.5))
    got = cache.compute(edited)
    assert cache.flags["ball.tx"] is kept, "unchanged channels are not analysed again"
    want = [_flag(f) for f in report.motion_report(edited).to_dict()["flags"]]
    assert got is not None and sorted(map(str, got)) == sorted(map(str, want))


def test_report_over_the_websocket(client: TestClient) -> None:
    pytest.importorskip("motioncurves.report")
    with client.websocket_connect(f"{WS}?token={TOKEN}", headers=ORIGIN) as ws:
        decode(ws.receive_bytes())
        h = request(ws, "report")
        assert h["ok"] and h["available"] and h["report"]
        assert {"channel", "t0", "t1", "kind", "message", "severity"} <= set(h["report"][0])
