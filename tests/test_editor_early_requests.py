"""The editor server's page makes its first requests before any of its scripts has loaded: the
document (``GET /document`` with the session's token), the scene's description and the WebSocket
are asked for by the page's first script (static/js/early.js, which the server puts inline in the
page, allowed by its hash in the Content-Security-Policy) while every script file it loads is held
back, and the editor, once its module runs, takes those very requests over (one of each, no second
fetch, no second socket). The page loads its editor as one module (the bundle js/build.mjs makes,
static/vendor/page.bundle.js) before its first frame, not a graph of fifteen.

No timing: the scripts are held (Playwright routes) until what must come before them is seen."""

from __future__ import annotations

import base64
import hashlib
import re
import shutil
import time
import urllib.request
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from editor_support import EXAMPLES

TOKEN = "early-requests-token"


def _serve(tmp_path: Path, example: str) -> tuple[Any, int]:
    from motioncurves.editor.server import ServerThread, bind, create_app

    path = tmp_path / example
    shutil.copy(EXAMPLES / example, path)
    sock = bind(0)
    port = sock.getsockname()[1]
    return ServerThread(create_app(path, TOKEN, port=port), sock).start(), port


def test_the_page_carries_its_first_script_inline_allowed_by_its_hash(tmp_path: Path) -> None:
    server, port = _serve(tmp_path, "bouncing_ball.json")
    try:
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=30) as r:
            html, csp = r.read(), r.headers["content-security-policy"]
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/static/js/early.js", timeout=30) as r:
            early = r.read()
    finally:
        server.stop()
    inline = re.findall(rb"<script>(.*?)</script>", html, re.S)
    assert inline == [early], "early.js is not the page's one inline script"
    assert html.index(b"<script>") < html.index(b"<link rel=\"stylesheet\"")  # before anything else loads
    digest = base64.b64encode(hashlib.sha256(early).digest()).decode()
    scripts = csp.split("script-src ", 1)[1].split(";", 1)[0].split()
    assert scripts == ["'self'", f"'sha256-{digest}'"], csp  # that script alone; never 'unsafe-inline'
    assert b'type="module" src="/static/vendor/page.bundle.js"' in html and b"modulepreload" not in html


def test_the_document_and_the_socket_are_asked_for_before_any_script_has_loaded(browser: Any,
                                                                                  tmp_path: Path) -> None:
    from motioncurves.editor.server import url_for

    server, port = _serve(tmp_path, "bouncing_ball.json")
    page = browser.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    held: list[Any] = []
    modules: list[str] = []
    fetched: list[tuple[str, str | None]] = []
    sockets: list[str] = []

    def route(r: Any) -> None:
        req = r.request
        path = urlsplit(req.url).path
        if req.resource_type == "script":
            modules.append(path)
            held.append(r)  # every script file waits until the page's first requests are seen
            return
        if path in ("/document", "/scene.json"):
            fetched.append((path, req.headers.get("authorization")))
        r.continue_()

    try:
        page.on("websocket", lambda ws: sockets.append(ws.url))
        page.route("**/*", route)
        page.goto(url_for(port, TOKEN) + "&preview=0", wait_until="commit")
        page.wait_for_function("() => document.readyState !== 'loading'")
        deadline = time.monotonic() + 30
        while (not held or len(fetched) < 2 or not sockets) and time.monotonic() < deadline:
            page.wait_for_timeout(20)  # polls for the page's requests, a condition (30 s to fail)
        # (before the change, /document was fetched from a module: held here, so never asked for)
        assert held, "no script was asked for"
        assert sorted(fetched) == [("/document", f"Bearer {TOKEN}"), ("/scene.json", f"Bearer {TOKEN}")]
        assert sockets == [f"ws://127.0.0.1:{port}/ws"]
        assert page.evaluate("() => window.mcEditor === undefined")  # the editor's module has not run
        assert page.evaluate("() => location.hash") == ""  # the token left the address bar
        # the socket's first message (the greeting) came before the editor: kept for it
        page.wait_for_function("() => window.__mcEarly.socket && window.__mcEarly.socket.kept.length > 0")
        for r in held:
            r.continue_()
        held.clear()
        page.unroute("**/*")
        page.wait_for_function("() => !!(window.mcEditor && window.mcEditor.ready)")
        page.evaluate("() => window.mcEditor.idle()")
        # the editor took the early requests over: one document, one description, one socket
        assert [p for p, _ in fetched].count("/document") == 1, fetched
        assert [p for p, _ in fetched].count("/scene.json") == 1, fetched
        assert len(sockets) == 1, sockets
        assert page.evaluate("() => window.mcEditor.app.wire.connected")
        assert len(page.evaluate("() => window.mcEditor.channels()")) > 0
        # one module before the first frame: the page's bundle
        assert modules[:1] == ["/static/vendor/page.bundle.js"], modules
        first = page.evaluate("""() => {
          const f = performance.getEntriesByName('mc: first frame')[0].startTime;
          return performance.getEntriesByType('resource').filter((e) => e.startTime < f
            && /\\.m?js$/.test(new URL(e.name).pathname)).map((e) => new URL(e.name).pathname); }""")
        assert first == ["/static/vendor/page.bundle.js"], first
        # and it edits: an undoable change goes over the adopted socket and comes back
        page.evaluate("() => { const a = window.mcEditor.app; a.selectKey(a.order[0], 0, 'set'); }")
        page.focus("#canvas")
        page.keyboard.press("Delete")
        page.wait_for_function("() => window.mcEditor.state().can_undo")
        assert not errors, errors
    finally:
        for r in held:
            r.continue_()
        page.close()
        server.stop()


def test_a_reload_opens_on_the_token_kept_in_the_tab(browser: Any, tmp_path: Path) -> None:
    """The first script takes the token as wire.js does: from the fragment (then dropped), and
    after a reload from the tab's session storage."""
    from motioncurves.editor.server import url_for

    server, port = _serve(tmp_path, "bouncing_ball.json")
    page = browser.new_page()
    try:
        page.goto(url_for(port, TOKEN) + "&preview=0")
        page.wait_for_function("() => !!(window.mcEditor && window.mcEditor.ready)")
        assert page.evaluate("() => location.href") == f"http://127.0.0.1:{port}/"
        page.reload()
        page.wait_for_function("() => !!(window.mcEditor && window.mcEditor.ready)")
        assert page.evaluate("() => window.__mcEarly.token") == TOKEN
        assert page.evaluate("() => window.mcEditor.app.wire.connected")
        assert len(page.evaluate("() => window.mcEditor.channels()")) > 0
    finally:
        page.close()
        server.stop()
