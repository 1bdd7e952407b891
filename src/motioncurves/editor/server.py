"""The editor's local web server: a Starlette app, served by uvicorn on 127.0.0.1 only.

:func:`create_app` builds the app for one file and one secret token; :func:`serve` is what
``motioncurves edit`` runs. The browser gets one page (``/``), the bundled static files
(``/static/...``), the document being edited (``/document``: every channel's draw model, in
the binary frame described below) and one WebSocket (``/ws``) over which every edit travels. Server messages are
binary frames: a little-endian uint32 header length, the JSON header, padding to 8 bytes, then
float64 arrays (keys and Bézier segments of the channels the header describes, see
:mod:`.geometry`). Browser messages are JSON text.

Security (see docs/editor.md): every HTTP request and WebSocket handshake needs the session's
token (``?token=`` in the URL, or the cookie set by the first page load), a local ``Host``
(127.0.0.1 or localhost on the server's port: no DNS rebinding) and, when an ``Origin`` is sent,
the server's own origin; anything else is refused with 403. Unknown paths are 404, request bodies
and WebSocket messages have size limits, and every document the browser sends is validated by the
file loader before it can reach the clip, so the server never writes an invalid file.
"""

from __future__ import annotations

import asyncio
import contextlib
import gc
import hashlib
import json
import mimetypes
import os
import secrets
import socket
import struct
import sys
import threading
import time
import webbrowser
from collections.abc import AsyncIterator, Callable
from http.cookies import SimpleCookie
from importlib import resources
from typing import Any
from urllib.parse import parse_qs, urlsplit

from starlette.applications import Starlette
from starlette.requests import Request
from starlette.responses import PlainTextResponse, Response
from starlette.routing import Route, WebSocketRoute
from starlette.types import ASGIApp, Message, Receive, Scope, Send
from starlette.websockets import WebSocket, WebSocketDisconnect

from ..errors import FormatError
from . import geometry
from .ops import EditError
from .session import EditorSession, Outcome

#: Largest request body accepted (the editor's HTTP routes take none).
MAX_BODY = 64 * 1024
#: Largest WebSocket message accepted from the browser.
MAX_MESSAGE = 32 * 1024 * 1024
#: How often the file on disk is checked for changes (seconds).
DISK_POLL = 1.0
LOCAL_HOSTS = ("127.0.0.1", "localhost")

_SECURITY_HEADERS = {
    "x-content-type-options": "nosniff",
    "referrer-policy": "no-referrer",
    "cache-control": "no-store",
    "x-frame-options": "DENY",
    "cross-origin-opener-policy": "same-origin",
    "cross-origin-resource-policy": "same-origin",
}


def _csp(port: int | None) -> str:
    ws = " ".join(f"ws://{h}:{port}" for h in LOCAL_HOSTS) if port else "ws:"
    return ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; font-src 'self'; "
            f"connect-src 'self' {ws}; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")


def cookie_name(token: str) -> str:
    """The session cookie's name (distinct per token: cookies do not tell ports apart)."""
    return "mc_editor_" + hashlib.sha256(token.encode()).hexdigest()[:12]


# -------------------------------------------------------------------------------------------------
# the guard: host, origin, token, sizes
# -------------------------------------------------------------------------------------------------


class Guard:
    """ASGI middleware refusing (403) requests without the token or with a foreign Host/Origin,
    and (413) oversized bodies."""

    def __init__(self, app: ASGIApp, token: str, port: int | None) -> None:
        self.app = app
        self.token = token
        self.port = port
        self.cookie = cookie_name(token)

    def host_ok(self, host: str | None) -> bool:
        if not host:
            return False
        name, _, port = host.rpartition(":") if host.count(":") == 1 else (host, "", "")
        if name not in LOCAL_HOSTS:
            return False
        if self.port is None:
            return True
        return port == str(self.port)

    def origin_ok(self, origin: str) -> bool:
        parts = urlsplit(origin)
        if parts.scheme != "http" or parts.path not in ("", "/") or parts.query or parts.username:
            return False
        return self.host_ok(parts.netloc)

    def token_of(self, scope: Scope, headers: dict[str, str]) -> bool:
        qs = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        for t in qs.get("token", []):
            if secrets.compare_digest(t.encode(), self.token.encode()):
                return True
        raw = headers.get("cookie")
        if raw:
            jar: SimpleCookie = SimpleCookie()
            try:
                jar.load(raw)
            except Exception:  # noqa: BLE001 - a malformed cookie header is just no cookie
                return False
            morsel = jar.get(self.cookie)
            if morsel is not None and secrets.compare_digest(morsel.value.encode(), self.token.encode()):
                return True
        return False

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers: dict[str, str] = {}
        for k, v in scope.get("headers", []):
            name = k.decode("latin-1").lower()
            if name in headers:  # a repeated Host or Origin is suspicious: refuse
                if name in ("host", "origin"):
                    await self._deny(scope, send, 403, "forbidden")
                    return
                headers[name] += "; " + v.decode("latin-1")
            else:
                headers[name] = v.decode("latin-1")
        if not self.host_ok(headers.get("host")):
            await self._deny(scope, send, 403, "forbidden: not a local host")
            return
        origin = headers.get("origin")
        if origin is not None and not self.origin_ok(origin):
            await self._deny(scope, send, 403, "forbidden: foreign origin")
            return
        if headers.get("sec-fetch-site") == "cross-site":
            await self._deny(scope, send, 403, "forbidden: cross-site request")
            return
        if not self.token_of(scope, headers):
            await self._deny(scope, send, 403, "forbidden: this editor session needs its token")
            return
        if scope["type"] == "http":
            length = headers.get("content-length")
            if length is not None and (not length.isdigit() or int(length) > MAX_BODY):
                await self._deny(scope, send, 413, "request too large")
                return
            receive = _limited(receive, MAX_BODY)
        await self.app(scope, receive, self._with_headers(send))

    def _with_headers(self, send: Send) -> Send:
        csp = _csp(self.port)

        async def wrapped(message: Message) -> None:
            if message["type"] == "http.response.start":
                hdrs = list(message.get("headers", []))
                present = {k.lower() for k, _ in hdrs}
                for k, v in _SECURITY_HEADERS.items():
                    if k.encode() not in present:
                        hdrs.append((k.encode(), v.encode()))
                hdrs.append((b"content-security-policy", csp.encode()))
                message = {**message, "headers": hdrs}
            await send(message)

        return wrapped

    async def _deny(self, scope: Scope, send: Send, status: int, text: str) -> None:
        if scope["type"] == "websocket":
            # closing before accepting makes the server answer the handshake with 403
            await send({"type": "websocket.close", "code": 1008})
            return
        body = (text + "\n").encode()
        await send({"type": "http.response.start", "status": status,
                    "headers": [(b"content-type", b"text/plain; charset=utf-8"),
                                (b"content-length", str(len(body)).encode()),
                                *((k.encode(), v.encode()) for k, v in _SECURITY_HEADERS.items())]})
        await send({"type": "http.response.body", "body": body})


def _limited(receive: Receive, limit: int) -> Receive:
    seen = 0

    async def wrapped() -> Message:
        nonlocal seen
        message = await receive()
        if message["type"] == "http.request":
            seen += len(message.get("body", b""))
            if seen > limit:
                raise ValueError("request body too large")
        return message

    return wrapped


# -------------------------------------------------------------------------------------------------
# static files
# -------------------------------------------------------------------------------------------------

_TYPES = {".js": "text/javascript; charset=utf-8", ".css": "text/css; charset=utf-8",
          ".html": "text/html; charset=utf-8", ".svg": "image/svg+xml", ".json": "application/json",
          ".png": "image/png", ".woff2": "font/woff2"}


def static_files() -> dict[str, tuple[bytes, str]]:
    """Every bundled front-end file: URL path -> (bytes, content type). Read once."""
    out: dict[str, tuple[bytes, str]] = {}
    root = resources.files("motioncurves.editor") / "static"

    def walk(node: Any, prefix: str) -> None:
        for child in node.iterdir():
            if child.name.startswith("."):
                continue
            if child.is_dir():
                walk(child, f"{prefix}{child.name}/")
            else:
                ext = os.path.splitext(child.name)[1].lower()
                ctype = _TYPES.get(ext) or mimetypes.guess_type(child.name)[0] or "application/octet-stream"
                out[f"/static/{prefix}{child.name}"] = (child.read_bytes(), ctype)

    walk(root, "")
    return out


# -------------------------------------------------------------------------------------------------
# the wire
# -------------------------------------------------------------------------------------------------


def frame(header: dict[str, Any], data: bytes = b"") -> bytes:
    """One server message: uint32 header length, JSON header, zero padding to 8 bytes, data."""
    h = json.dumps(header, allow_nan=False, separators=(",", ":")).encode()
    pad = (-(4 + len(h))) % 8
    return struct.pack("<I", len(h)) + h + b" " * pad + data


def _channels_header(models: list[geometry.ChannelModel]) -> tuple[list[dict[str, Any]], bytes]:
    return geometry.pack(models)


class Hub:
    """The connected browsers of one session (edits made in one tab show in the others)."""

    def __init__(self) -> None:
        self.clients: set[WebSocket] = set()

    async def broadcast(self, payload: bytes, skip: WebSocket | None = None) -> None:
        for ws in list(self.clients):
            if ws is skip:
                continue
            try:
                await ws.send_bytes(payload)
            except Exception:  # noqa: BLE001 - a closed tab
                self.clients.discard(ws)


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


class Protocol:
    """Handles the messages of one session's WebSockets."""

    def __init__(self, session: EditorSession) -> None:
        self.session = session
        self.hub = Hub()
        self.reports = ReportCache()
        self.warmed = False
        self._tasks: set[asyncio.Task[None]] = set()

    def hello(self, kind: str = "hello") -> bytes:
        """The whole document: every channel's draw model (the page's ``/document``, a ``reset``)."""
        s = self.session
        with s.lock:
            descs, data = _channels_header(s.models())
            header = {"type": kind, "tables": geometry.tables(), "order": s.order(), "channels": descs,
                      "state": s.state(), "version": s.revision}
        return frame(header, data)

    def greeting(self) -> bytes:
        """What a new WebSocket gets first: the state, and where to fetch the document. The
        document travels over HTTP (``GET /document``): the page starts fetching it while the
        socket connects, and megabytes of channel data stay off the message channel."""
        s = self.session
        with s.lock:
            return frame({"type": "hello", "document": "/document", "version": s.revision, "state": s.state()})

    def outcome_frame(self, kind: str, out: Outcome, msg_id: Any = None, preview_clip: Any = None,
                      extra: dict[str, Any] | None = None) -> bytes:
        s = self.session
        with s.lock:
            clip = preview_clip if preview_clip is not None else s.clip
            models: list[geometry.ChannelModel] = []
            for name in out.changed:
                if name in clip.channels:
                    if preview_clip is None:
                        models.extend(s.models([name]))
                    else:
                        models.extend(geometry.channel_models(name, clip.channels[name]))
            descs, data = _channels_header(models)
            header: dict[str, Any] = {"type": kind, "ok": True, "channels": descs, "removed": out.removed,
                                      "state": s.state()}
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
        return frame({"type": "reply", "id": msg_id, "ok": False, "error": message, "code": code,
                      "state": self.session.state()})

    async def run(self, ws: WebSocket) -> None:
        await ws.accept()
        self.hub.clients.add(ws)
        try:
            await ws.send_bytes(self.greeting())
            if not self.warmed:
                self.warmed = True
                threading.Thread(target=self.session.warm_fragments, daemon=True, name="editor-warm-up").start()
            while True:
                message = await ws.receive()
                if message["type"] == "websocket.disconnect":
                    break
                text = message.get("text")
                if text is None:
                    await ws.close(code=1003)
                    break
                if len(text) > MAX_MESSAGE:
                    await ws.close(code=1009)
                    break
                await self.handle(ws, text)
        except WebSocketDisconnect:
            pass
        finally:
            self.hub.clients.discard(ws)

    async def handle(self, ws: WebSocket, text: str) -> None:
        try:
            msg = json.loads(text)
        except (ValueError, RecursionError):
            await ws.send_bytes(self.error_frame(None, "not valid JSON"))
            return
        if not isinstance(msg, dict):
            await ws.send_bytes(self.error_frame(None, "a message must be an object"))
            return
        msg_id = msg.get("id")
        if not isinstance(msg_id, (int, str, type(None))):
            msg_id = None
        op = msg.get("op")
        s = self.session
        try:
            if op == "hello":
                await ws.send_bytes(await asyncio.to_thread(self.hello))
            elif op == "preview":
                out, clip = await asyncio.to_thread(s.preview, msg.get("edit"))
                await ws.send_bytes(await asyncio.to_thread(self.outcome_frame, "reply", out, msg_id, clip,
                                                            {"preview": True}))
            elif op in ("commit", "undo", "redo", "restore_recovery"):
                if op == "commit":
                    out = await asyncio.to_thread(s.commit, msg.get("edit"), msg.get("sel"))
                elif op == "undo":
                    out = await asyncio.to_thread(s.undo)
                elif op == "redo":
                    out = await asyncio.to_thread(s.redo)
                else:
                    out = await asyncio.to_thread(s.restore_recovery, msg.get("sel"))
                await ws.send_bytes(await asyncio.to_thread(self.outcome_frame, "reply", out, msg_id))
                others = await asyncio.to_thread(self.outcome_frame, "update", Outcome(out.changed, out.removed,
                                                                                       out.order_changed))
                await self.hub.broadcast(others, skip=ws)
            elif op == "revert":
                names = msg.get("channels")
                if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
                    raise EditError("channels must be a list of names")
                out = Outcome([n for n in names if n in s.clip.channels])
                await ws.send_bytes(await asyncio.to_thread(self.outcome_frame, "reply", out, msg_id))
            elif op == "save":
                out = await asyncio.to_thread(s.save, bool(msg.get("force", False)))
                await ws.send_bytes(self.outcome_frame("reply", out, msg_id))
                await self.hub.broadcast(frame({"type": "state", "state": s.state()}), skip=ws)
            elif op == "reload":
                await asyncio.to_thread(s.reload)
                payload = await asyncio.to_thread(self.hello, "reset")
                await ws.send_bytes(frame({"type": "reply", "id": msg_id, "ok": True, "state": s.state()}))
                await self.hub.broadcast(payload)
            elif op == "discard_recovery":
                await asyncio.to_thread(s.discard_recovery)
                await ws.send_bytes(frame({"type": "reply", "id": msg_id, "ok": True, "state": s.state()}))
            elif op == "report":
                # analysed aside, so that previews and edits are not queued behind it
                task = asyncio.create_task(self.send_report(ws, msg_id))
                self._tasks.add(task)
                task.add_done_callback(self._tasks.discard)
            elif op == "state":
                await ws.send_bytes(frame({"type": "reply", "id": msg_id, "ok": True, "state": s.state()}))
            else:
                raise EditError(f"unknown request {op!r}")
        except EditError as e:
            await ws.send_bytes(self.error_frame(msg_id, str(e)))
        except FormatError as e:
            await ws.send_bytes(self.error_frame(msg_id, str(e)))

    async def send_report(self, ws: WebSocket, msg_id: Any) -> None:
        clip = self.session.clip
        spans = await asyncio.to_thread(self.reports.compute, clip)
        with contextlib.suppress(Exception):
            await ws.send_bytes(frame({"type": "reply", "id": msg_id, "ok": True, "report": spans,
                                       "available": spans is not None}))

    async def watch_disk(self) -> None:
        while True:
            await asyncio.sleep(DISK_POLL)
            try:
                changed = await asyncio.to_thread(self.session.check_disk)
            except OSError:
                continue
            if changed:
                await self.hub.broadcast(frame({"type": "state", "state": self.session.state()}))


# -------------------------------------------------------------------------------------------------
# the app
# -------------------------------------------------------------------------------------------------


def create_app(path: str | os.PathLike[str] | EditorSession, token: str, *, port: int | None = None,
               on_ready: Callable[[], None] | None = None) -> ASGIApp:
    """The editor's ASGI app for one file and one secret token.

    ``port`` (when known) pins the accepted Host and Origin to that port; ``on_ready`` runs once
    the server has started (the CLI opens the browser there).
    """
    session = path if isinstance(path, EditorSession) else EditorSession(path)
    files = static_files()
    index = files.pop("/static/index.html")[0]
    proto = Protocol(session)
    cname = cookie_name(token)

    async def page(request: Request) -> Response:
        resp = Response(index, media_type="text/html; charset=utf-8")
        if request.query_params.get("token"):
            resp.set_cookie(cname, token, httponly=True, samesite="strict", path="/")
        return resp

    async def static(request: Request) -> Response:
        hit = files.get(request.url.path)
        if hit is None:
            return PlainTextResponse("not found\n", status_code=404)
        return Response(hit[0], media_type=hit[1])

    async def document(request: Request) -> Response:
        return Response(await asyncio.to_thread(proto.hello, "document"), media_type="application/octet-stream")

    async def ws_endpoint(ws: WebSocket) -> None:
        await proto.run(ws)

    async def not_found(request: Request, exc: Exception) -> Response:
        return PlainTextResponse("not found\n", status_code=404)

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        # compute the draw models while the browser loads the page (the first hello needs them)
        threading.Thread(target=session.models, daemon=True, name="editor-warm-up").start()
        task = asyncio.create_task(proto.watch_disk())
        if on_ready is not None:
            on_ready()
        try:
            yield
        finally:
            task.cancel()
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await task

    app = Starlette(
        routes=[Route("/", page, methods=["GET", "HEAD"]),
                Route("/static/{path:path}", static, methods=["GET", "HEAD"]),
                Route("/document", document, methods=["GET"]),
                WebSocketRoute("/ws", ws_endpoint)],
        exception_handlers={404: not_found},
        lifespan=lifespan,
    )
    app.state.session = session
    app.state.protocol = proto
    return Guard(app, token, port)


# -------------------------------------------------------------------------------------------------
# running
# -------------------------------------------------------------------------------------------------


def bind(port: int = 0) -> socket.socket:
    """A listening socket on 127.0.0.1 (``port`` 0: a random free port)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind(("127.0.0.1", port))
    except OSError:
        sock.close()
        raise
    sock.listen(64)
    return sock


def uvicorn_config(app: ASGIApp, log_level: str = "warning") -> Any:
    import uvicorn

    # no permessage-deflate: compressing megabytes of float64 costs more than sending them locally
    return uvicorn.Config(app, log_level=log_level, ws="websockets-sansio", ws_max_size=MAX_MESSAGE,
                          ws_per_message_deflate=False,
                          lifespan="on", server_header=False, date_header=False, access_log=False,
                          h11_max_incomplete_event_size=64 * 1024)


class ServerThread:
    """uvicorn serving ``app`` on ``sock`` in a background thread (tests, benchmarks)."""

    def __init__(self, app: ASGIApp, sock: socket.socket) -> None:
        import uvicorn

        self.sock = sock
        self.port = sock.getsockname()[1]
        self.server = uvicorn.Server(uvicorn_config(app))
        self.thread = threading.Thread(target=self.server.run, kwargs={"sockets": [sock]}, daemon=True)

    def start(self, timeout: float = 10.0) -> ServerThread:
        self.thread.start()
        deadline = time.monotonic() + timeout
        while not self.server.started:
            if time.monotonic() > deadline or not self.thread.is_alive():
                raise RuntimeError("the editor server did not start")
            time.sleep(0.01)
        return self

    def stop(self) -> None:
        self.server.should_exit = True
        self.thread.join(10)
        with contextlib.suppress(OSError):
            self.sock.close()


def url_for(port: int, token: str) -> str:
    return f"http://127.0.0.1:{port}/?token={token}"


def serve(file: str | os.PathLike[str], *, port: int = 0, open_browser: bool = True) -> int:
    """Run the editor on ``file`` until interrupted (``motioncurves edit``). Prints the URL first."""
    import uvicorn

    session = EditorSession(file)
    # The clip's keys live as long as the session: keep the cyclic collector from rescanning them
    # (a full pass over 100,000 keys is a visible pause during a drag).
    gc.freeze()
    sock = bind(port)
    token = secrets.token_urlsafe(32)
    actual = sock.getsockname()[1]
    url = url_for(actual, token)

    def ready() -> None:
        if open_browser:
            threading.Thread(target=webbrowser.open, args=(url,), daemon=True).start()

    app = create_app(session, token, port=actual, on_ready=ready)
    sys.stdout.write(url + "\n")
    sys.stdout.flush()
    if session.recovery:
        print(f"motioncurves edit: unsaved edits from an earlier session were found "
              f"({session.recovery_file.name}); the editor offers to restore them", file=sys.stderr)
    server = uvicorn.Server(uvicorn_config(app))
    try:
        server.run(sockets=[sock])
    finally:
        sock.close()
    if session.dirty:
        print(f"motioncurves edit: unsaved changes are kept in {session.recovery_file}", file=sys.stderr)
    return 0
