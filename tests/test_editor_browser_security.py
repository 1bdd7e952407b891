"""The editor's token in a real browser (headless Chromium via Playwright; issue 20).

* the token reaches no other server on 127.0.0.1: after the editor is opened, a page served on
  another port receives no cookie, header, path or referrer carrying it, and every request the
  browser made that carried the token went to the editor's own origin;
* ``motioncurves edit`` starts the browser on a redirect file only the user can read, so the
  token is never on the browser's command line; Chromium opened on that file reaches the editor;
* a page whose socket the server drops reconnects and loads the document again.

Skipped when Playwright or /usr/bin/chromium is missing.
"""

from __future__ import annotations

import http.server
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

import motioncurves as mc

CHROMIUM = "/usr/bin/chromium"
EXAMPLES = Path(mc.__file__).parent / "examples"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]
TOKEN = "browser-security-token-5f1c9a7e2b"


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (pip install playwright)")
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"no Chromium at {CHROMIUM} (apt-get install chromium)")
    pytest.importorskip("uvicorn")
    pytest.importorskip("starlette")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        yield b
        b.close()


@pytest.fixture
def clip_file(tmp_path: Path) -> Path:
    dst = tmp_path / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", dst)
    return dst


class Served:
    def __init__(self, path: Path, **kw: Any) -> None:
        from motioncurves.editor.server import ServerThread, bind, create_app, url_for

        sock = bind(0)
        self.port = sock.getsockname()[1]
        self.app = create_app(path, TOKEN, port=self.port, **kw)
        self.server = ServerThread(self.app, sock).start()
        self.url = url_for(self.port, TOKEN)
        self.origin = f"http://127.0.0.1:{self.port}"

    def stop(self) -> None:
        self.server.stop()


class Recorder(http.server.BaseHTTPRequestHandler):
    """Another local server: records every request it receives, serves a page that looks for
    the token in what a page of its own can reach."""

    seen: list[dict[str, Any]] = []
    page = (b"<!doctype html><title>other</title><script>"
            b"window.found = {cookie: document.cookie, storage: JSON.stringify(Object.assign({}, sessionStorage,"
            b" localStorage))};</script><img src='/pixel.png'>")

    def do_GET(self) -> None:  # noqa: N802 - http.server's name
        Recorder.seen.append({"path": self.path, "headers": dict(self.headers.items())})
        body = self.page if self.path.startswith("/page") or self.path == "/" else b""
        self.send_response(200)
        self.send_header("content-type", "text/html")
        self.send_header("content-length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args: Any) -> None:
        pass


def _wait(page: Any, expr: str, timeout: float = 30) -> Any:
    deadline = time.monotonic() + timeout
    while True:
        got = page.evaluate(expr)
        if got:
            return got
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {expr}")
        time.sleep(0.05)


def test_the_token_never_reaches_another_port(browser: Any, clip_file: Path) -> None:
    srv = Served(clip_file)
    other = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Recorder)
    Recorder.seen = []
    threading.Thread(target=other.serve_forever, daemon=True).start()
    oport = other.server_address[1]
    ctx = browser.new_context()
    try:
        page = ctx.new_page()
        sent: list[tuple[str, dict[str, str]]] = []
        def record(r: Any) -> None:
            try:
                sent.append((r.url, r.all_headers()))
            except Exception:  # noqa: BLE001 - a request of a page being reloaded
                sent.append((r.url, dict(r.headers)))

        page.on("request", record)
        page.goto(srv.url)
        _wait(page, "() => !!(window.mcEditor && window.mcEditor.ready)")
        assert TOKEN not in page.url, "the token is removed from the address bar"
        assert ctx.cookies() == [], "the editor sets no cookie"
        # a reload still works: the tab's session storage (this origin's only) keeps the token
        page.reload()
        _wait(page, "() => !!(window.mcEditor && window.mcEditor.ready)")
        # the editor's own requests: the token only ever goes to the editor
        carrying = [(u, h) for u, h in sent if TOKEN in u or any(TOKEN in v for v in h.values())]
        assert carrying, "the page presents its token (document, WebSocket)"
        assert all(u.startswith(srv.origin + "/") for u, _ in carrying), carrying
        assert {u.split("?")[0].split("#")[0].removeprefix(srv.origin) for u, _ in carrying} <= {
            "/", "/document", "/ws", "/scene.json"}  # (the 3-D preview's scene description)
        # another server on 127.0.0.1, visited in the same browser (same tab, then a new one)
        page.goto(f"http://127.0.0.1:{oport}/page?from=editor")
        found = _wait(page, "() => window.found")
        tab = ctx.new_page()
        tab.goto(f"http://127.0.0.1:{oport}/page2")
        found2 = _wait(tab, "() => window.found")
        for f in (found, found2):
            assert TOKEN not in json.dumps(f)
        assert Recorder.seen, "the other server was visited"
        for req in Recorder.seen:
            assert TOKEN not in req["path"]
            for k, v in req["headers"].items():
                assert TOKEN not in v, (k, v)
            assert "cookie" not in {k.lower() for k in req["headers"]}, req["headers"]
    finally:
        ctx.close()
        other.shutdown()
        srv.stop()


def _recorder_script(tmp_path: Path) -> tuple[Path, Path]:
    """A stand-in for the user's browser ($BROWSER): records its command line and the file it
    was given (its permissions, its text)."""
    out = tmp_path / "browser-call.json"
    script = tmp_path / "fake-browser"
    script.write_text(f"""#!{sys.executable}
import json, os, sys
from urllib.parse import unquote, urlsplit
arg = sys.argv[1]
path = unquote(urlsplit(arg).path) if arg.startswith("file:") else arg
st = os.stat(path) if os.path.exists(path) else None
with open({str(out)!r} + ".part", "w") as f:
    json.dump({{"argv": sys.argv, "cmdline": open("/proc/self/cmdline", "rb").read().decode(errors="replace"),
               "path": path, "mode": st.st_mode & 0o777 if st else None, "uid": st.st_uid if st else None,
               "text": open(path).read() if st else None}}, f)
os.replace({str(out)!r} + ".part", {str(out)!r})  # complete when it appears
""")
    script.chmod(0o755)
    return script, out


def test_the_browser_is_opened_on_a_private_redirect_file(browser: Any, clip_file: Path, tmp_path: Path) -> None:
    script, out = _recorder_script(tmp_path)
    env = dict(os.environ)
    src = str(Path(mc.__file__).resolve().parents[1])
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    env["BROWSER"] = str(script)
    env.pop("DISPLAY", None)
    env.pop("WAYLAND_DISPLAY", None)
    proc = subprocess.Popen([sys.executable, "-m", "motioncurves", "edit", str(clip_file)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        assert proc.stdout is not None
        url = proc.stdout.readline().strip()
        token = url.split("#token=")[1]
        deadline = time.monotonic() + 30
        while not out.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        call = json.loads(out.read_text())
        assert token not in " ".join(call["argv"]) and token not in call["cmdline"], call["argv"]
        assert call["argv"][1].startswith("file://") and call["path"].endswith(".html")
        assert call["mode"] == 0o600 and call["uid"] == os.getuid(), "readable by the user only"
        assert url in call["text"].replace("&amp;", "&")
        # a browser opened on that file reaches the editor
        page = browser.new_page()
        try:
            page.goto(call["argv"][1])
            page.wait_for_url(url.split("#")[0] + "**", timeout=30_000)
            _wait(page, "() => !!(window.mcEditor && window.mcEditor.ready)")
            assert page.evaluate("() => window.mcEditor.channels()") == ["ball.tx", "ball.ty", "ball.sy"]
        finally:
            page.close()
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=30)
        assert not Path(call["path"]).exists(), "the redirect file is removed when the server stops"
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_a_dropped_page_reconnects_and_loads_the_document_again(browser: Any, clip_file: Path) -> None:
    from websockets.sync.client import connect

    srv = Served(clip_file)
    page = browser.new_page()
    try:
        page.goto(srv.url)
        _wait(page, "() => !!(window.mcEditor && window.mcEditor.ready)")
        proto = srv.app.protocol  # type: ignore[attr-defined]
        assert len(proto.hub.clients) == 1
        v0 = page.evaluate("() => window.mcEditor.keys('ball.tx')[1].v")
        # the server drops the page's client (as when it falls too far behind) ...
        proto.loop.call_soon_threadsafe(lambda: [c.drop("test") for c in list(proto.hub.clients)])
        _wait(page, "() => !window.mcEditor.app.wire.connected", 10)
        # ... and edits happen meanwhile, from another tab
        with connect(f"ws://127.0.0.1:{srv.port}/ws", origin=srv.origin, compression=None, max_size=None,
                     subprotocols=["motioncurves", f"motioncurves.token.{TOKEN}"]) as ws:
            ws.recv(timeout=10)
            ws.send(json.dumps({"id": 1, "op": "commit", "edit": {"type": "move", "channels": {
                "ball.tx": {"idx": [1], "dt": 0, "dv": 2.5}}}}))
            ws.recv(timeout=10)
        # the page reconnects and shows the document as it now is
        _wait(page, f"() => window.mcEditor.app.wire.connected && window.mcEditor.keys('ball.tx')[1].v === {v0 + 2.5}")
        assert page.evaluate("() => window.mcEditor.state().dirty") is True
    finally:
        page.close()
        srv.stop()


def test_a_tab_beyond_the_cap_is_told_so_and_cannot_save(browser: Any, clip_file: Path) -> None:
    from websockets.sync.client import connect

    from motioncurves.editor.connections import Limits

    srv = Served(clip_file, limits=Limits(max_clients=1))
    page = browser.new_page()
    try:
        with connect(f"ws://127.0.0.1:{srv.port}/ws", origin=srv.origin, compression=None, max_size=None,
                     subprotocols=["motioncurves", f"motioncurves.token.{TOKEN}"]) as ws:
            ws.recv(timeout=10)  # the one tab allowed
            page.goto(srv.url)
            text = _wait(page, "() => document.querySelector('[data-banner=conn]')?.textContent", 20)
            assert "too many editor tabs are open on this document (1); close one" in text, text
            assert page.evaluate("() => document.getElementById('btn-save').disabled") is True
        # once the other tab closes, this one gets in (and may save again)
        _wait(page, "() => window.mcEditor && window.mcEditor.app.wire.connected", 20)
        assert page.evaluate("() => document.getElementById('btn-save').disabled") is False
    finally:
        page.close()
        srv.stop()
