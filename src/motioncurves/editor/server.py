"""The editor's local web server: a Starlette app, served by uvicorn on 127.0.0.1 only.

:func:`create_app` builds the app for one file and one secret token; :func:`serve` is what
``motioncurves edit`` runs. The browser gets one page (``/``), the bundled static files
(``/static/...``), the document being edited (``/document``: every channel's draw model, in
the binary frame described below) and one WebSocket (``/ws``) over which every edit travels.
Server messages are binary frames: a little-endian uint32 header length, the JSON header,
padding to 8 bytes, then float64 arrays (keys and Bézier segments of the channels the header
describes, see :mod:`.geometry`). Browser messages are JSON text.

Security (see docs/editor.md, "Security"):

* The token never travels in a cookie (browsers send cookies to every port of a host). The
  printed URL carries it in its fragment (``/#token=...``, which browsers never send to any
  server); the page keeps it (session storage, per origin) and presents it as
  ``Authorization: Bearer <token>`` on ``/document`` and as the WebSocket subprotocol
  ``motioncurves.token.<token>`` beside ``motioncurves`` (the one the server selects). Scripts may
  also pass ``?token=``. The page and the static files are the package's public files and need no
  token; every other path does (403 without it).
* Only the Host the printed URL names is accepted (``127.0.0.1:PORT``: no DNS rebinding, and a
  process squatting another address of "localhost" never receives the page's requests); an
  ``Origin``, when sent, must be that origin; cross-site requests are refused (403).
* Unknown paths are 404, never a redirect. Request bodies are limited on the bytes received
  whatever their framing (413), and must arrive in time (408).
* Nothing on the event loop waits for the session's lock; edits run in worker threads with a
  time limit; each WebSocket client has a bounded send queue, and a client that falls behind is
  dropped (its page reconnects and loads the document again). Sockets have header deadlines,
  write-stall limits and a cap (:mod:`.connections`).
"""

from __future__ import annotations

import asyncio
import base64
import collections
import concurrent.futures
import contextlib
import gc
import hashlib
import json
import logging
import mimetypes
import os
import queue
import secrets
import signal
import socket
import sys
import tempfile
import threading
import time
import webbrowser
from collections.abc import AsyncIterator, Callable
from html import escape
from importlib import resources
from pathlib import Path
from typing import Any, cast
from urllib.parse import parse_qs, urlsplit

from starlette.applications import Starlette
from starlette.requests import Request
from starlette.responses import PlainTextResponse, Response
from starlette.routing import Route, WebSocketRoute
from starlette.types import ASGIApp, Message, Receive, Scope, Send
from starlette.websockets import WebSocket, WebSocketDisconnect

from ..errors import FormatError
from . import scenefile
from .connections import Limits, uvicorn_config
from .ops import EditError
from .service import MAX_ID, TIME_LIMITED, Answer, EditorService, ReportCache, _flag, frame, request_id
from .session import EditorSession, Ticket

__all__ = ["Limits", "ServerThread", "bind", "create_app", "serve", "url_for", "uvicorn_config"]
_ = (ReportCache, _flag, MAX_ID)  # importable from here as before (they live in .service)

#: Largest request body accepted (the editor's HTTP routes take none).
MAX_BODY = Limits.max_body
#: Largest WebSocket message accepted from the browser.
MAX_MESSAGE = Limits.max_message
#: How often the file on disk is checked for changes (seconds).
DISK_POLL = 1.0
#: The only host the server answers to (the printed URL's).
HOST = "127.0.0.1"
#: The WebSocket subprotocol the server selects; the page offers the token beside it.
SUBPROTOCOL = "motioncurves"
TOKEN_SUBPROTOCOL = "motioncurves.token."
#: The close code of a WebSocket beyond the session's tab cap (1013: try again later).
TOO_MANY_TABS = 1013
#: At shutdown, how long to wait for an edit in progress before keeping the last recovery copy.
SHUTDOWN_WAIT = 0.5
#: The interpreter's thread switch interval (s) while the file is read (see Opening.run).
OPEN_SWITCH = 0.0005
#: Seconds after the first page connected when the recovery copy's pieces are prepared, if the
#: page has not sent a request before (it does once it has drawn: the motion report).
WARM_DELAY = 3.0
#: Messages larger than this are parsed in a worker thread.
PARSE_ASIDE = 64 * 1024

log = logging.getLogger("motioncurves.editor")

_SECURITY_HEADERS = {
    "x-content-type-options": "nosniff",
    "referrer-policy": "no-referrer",
    "cache-control": "no-store",
    "x-frame-options": "DENY",
    "cross-origin-opener-policy": "same-origin",
    "cross-origin-resource-policy": "same-origin",
}


def _csp(port: int | None, script_hashes: tuple[str, ...] = ()) -> str:
    ws = f"ws://{HOST}:{port}" if port else "ws:"
    # data: and blob: for the 3-D preview's glTF loader (embedded buffers and images); an inline
    # script runs only if it is one the server put in the page itself (its hash, never 'unsafe-inline')
    scripts = " ".join(["'self'", *(f"'sha256-{h}'" for h in script_hashes)])
    return (f"default-src 'none'; script-src {scripts}; style-src 'self'; img-src 'self' data: blob:; font-src 'self'; "
            f"connect-src 'self' {ws} data: blob:; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")


#: The page's first script: inlined into the page it is served with (see :func:`_inline_early`).
EARLY_SCRIPT = "/static/js/early.js"


def _inline_early(index: bytes, files: dict[str, tuple[bytes, str]]) -> tuple[bytes, tuple[str, ...]]:
    """The page with its first script (``static/js/early.js``: the token, the document's fetch,
    the WebSocket) inlined, and the script's CSP hash (base64 SHA-256).

    Inline, it runs as soon as the page has arrived: no request for it to a server whose thread is
    held by the file's reading (a JSON parse holds the interpreter for 0.1 s and more). The page
    as stored names the file (``<script src=...>``), which it still loads where nothing inlines it.
    """
    tag = f'<script src="{EARLY_SCRIPT}"></script>'.encode()
    hit = files.get(EARLY_SCRIPT)
    if tag not in index or hit is None or b"</script" in hit[0].lower():
        return index, ()
    code = hit[0]
    digest = base64.b64encode(hashlib.sha256(code).digest()).decode()
    return index.replace(tag, b"<script>" + code + b"</script>", 1), (digest,)


# -------------------------------------------------------------------------------------------------
# the guard: host, origin, token, bodies
# -------------------------------------------------------------------------------------------------


def _public(scope: Scope, files: frozenset[str]) -> bool:
    """The page and the bundled static files: the package's own public files, no token needed."""
    if scope["type"] != "http" or scope.get("method") not in ("GET", "HEAD"):
        return False
    path = scope.get("path", "")
    return path == "/" or path in files


class Guard:
    """ASGI middleware: 403 for a foreign Host or Origin, a cross-site request or a missing token
    (on everything but the public files), 413/408 for request bodies too large or too slow."""

    def __init__(self, app: ASGIApp, token: str, port: int | None, limits: Limits,
                 public: frozenset[str] = frozenset(), script_hashes: tuple[str, ...] = ()) -> None:
        self.app = app
        self.token = token.encode()
        self.port = port
        self.limits = limits
        self.public = public
        self.script_hashes = script_hashes

    def host_ok(self, host: str | None) -> bool:
        if not host:
            return False
        if self.port is None:
            name, _, port = host.partition(":")
            return name == HOST and (not port or port.isdigit())
        return host == f"{HOST}:{self.port}"

    def origin_ok(self, origin: str) -> bool:
        parts = urlsplit(origin)
        if parts.scheme != "http" or parts.path not in ("", "/") or parts.query or parts.username:
            return False
        return self.host_ok(parts.netloc)

    def _match(self, candidate: str) -> bool:
        return secrets.compare_digest(candidate.encode("utf-8", "replace"), self.token)

    def token_ok(self, scope: Scope, headers: dict[str, str]) -> bool:
        auth = headers.get("authorization", "")
        if auth[:7].lower() == "bearer " and self._match(auth[7:].strip()):
            return True
        for proto in scope.get("subprotocols", ()) if scope["type"] == "websocket" else ():
            if proto.startswith(TOKEN_SUBPROTOCOL) and self._match(proto[len(TOKEN_SUBPROTOCOL):]):
                return True
        qs = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        return any(self._match(t) for t in qs.get("token", []))

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers: dict[str, str] = {}
        for k, v in scope.get("headers", []):
            name = k.decode("latin-1").lower()
            if name in headers:  # a repeated Host, Origin or Authorization is suspicious: refuse
                if name in ("host", "origin", "authorization"):
                    await self._deny(scope, send, 403, "forbidden")
                    return
                headers[name] += "; " + v.decode("latin-1")
            else:
                headers[name] = v.decode("latin-1")
        if not self.host_ok(headers.get("host")):
            where = f"http://{HOST}:{self.port}/" if self.port else f"http://{HOST}/"
            await self._deny(scope, send, 403, f"forbidden: this editor answers at {where} only")
            return
        origin = headers.get("origin")
        if origin is not None and not self.origin_ok(origin):
            await self._deny(scope, send, 403, "forbidden: foreign origin")
            return
        public = _public(scope, self.public)
        site = headers.get("sec-fetch-site")
        navigation = public and scope["path"] == "/" and headers.get("sec-fetch-mode") == "navigate"
        if site == "cross-site" and not navigation:
            # (opening the printed URL from another page or a file is a top-level navigation to /)
            await self._deny(scope, send, 403, "forbidden: cross-site request")
            return
        if not public and not self.token_ok(scope, headers):
            await self._deny(scope, send, 403, "forbidden: this editor session needs its token")
            return
        if scope["type"] == "http":
            replay = await self._read_body(scope, receive, send, headers)
            if replay is None:
                return
            receive = replay
        await self.app(scope, receive, self._with_headers(send))

    async def _read_body(self, scope: Scope, receive: Receive, send: Send,
                         headers: dict[str, str]) -> Receive | None:
        """Read the whole request body (any framing: Content-Length or chunked) before the app
        runs, counting the bytes received: 413 beyond the limit, 408 when too slow."""
        limit = self.limits.max_body
        length = headers.get("content-length")
        if length is not None and (not length.isdigit() or int(length) > limit):
            await self._deny(scope, send, 413, "request too large", close=True)
            return None
        body = bytearray()
        deadline = time.monotonic() + self.limits.body_timeout
        first: Message | None = None
        while True:
            try:
                message = await asyncio.wait_for(receive(), max(deadline - time.monotonic(), 0.0))
            except TimeoutError:
                await self._deny(scope, send, 408, "request body too slow", close=True)
                return None
            if message["type"] != "http.request":
                first = message  # the client went away
                break
            body += message.get("body", b"")
            if len(body) > limit:
                await self._deny(scope, send, 413, "request too large", close=True)
                return None
            if not message.get("more_body", False):
                break
        sent = False

        async def replay() -> Message:
            nonlocal sent
            if first is not None:
                return first
            if not sent:
                sent = True
                return {"type": "http.request", "body": bytes(body), "more_body": False}
            return await receive()

        return replay

    def _with_headers(self, send: Send) -> Send:
        csp = _csp(self.port, self.script_hashes)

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

    async def _deny(self, scope: Scope, send: Send, status: int, text: str, close: bool = False) -> None:
        if scope["type"] == "websocket":
            # closing before accepting makes the server answer the handshake with 403
            await send({"type": "websocket.close", "code": 1008})
            return
        body = (text + "\n").encode()
        hdrs = [(b"content-type", b"text/plain; charset=utf-8"), (b"content-length", str(len(body)).encode()),
                *((k.encode(), v.encode()) for k, v in _SECURITY_HEADERS.items())]
        if close:
            hdrs.append((b"connection", b"close"))
        await send({"type": "http.response.start", "status": status, "headers": hdrs})
        await send({"type": "http.response.body", "body": body})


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


class Client:
    """One connected browser: its WebSocket and a bounded queue of messages for it, sent by its
    own task, so that a client that does not read holds up nobody else. A client whose queue
    overflows, or whose oldest message cannot be sent within the write limit, is dropped: its
    socket is cut (the page reconnects and loads the document again)."""

    def __init__(self, ws: WebSocket, limits: Limits) -> None:
        self.ws = ws
        self.limits = limits
        self.queue: collections.deque[bytes] = collections.deque()
        self.queued = 0
        self.ready = asyncio.Event()
        self.dropped: str | None = None
        self.sent = 0
        self.reader: asyncio.Task[Any] | None = None
        self.sender = asyncio.create_task(self._send_loop())
        ext = ws.scope.get("extensions") or {}
        self._abort: Callable[[], None] | None = (ext.get("motioncurves.transport") or {}).get("abort")

    def send(self, payload: bytes) -> None:
        """Queue ``payload`` (never waits); drop the client when it is too far behind."""
        if self.dropped:
            return
        if self.queue and (len(self.queue) >= self.limits.send_queue_frames
                           or self.queued + len(payload) > self.limits.send_queue_bytes):
            self.drop("too far behind")
            return
        self.queue.append(payload)
        self.queued += len(payload)
        self.ready.set()

    async def _send_loop(self) -> None:
        try:
            while True:
                await self.ready.wait()
                while self.queue:
                    payload = self.queue.popleft()
                    self.queued -= len(payload)
                    try:
                        await asyncio.wait_for(self.ws.send_bytes(payload), self.limits.write_timeout)
                    except TimeoutError:
                        self.drop("stopped reading")
                        return
                    except Exception:  # noqa: BLE001 - a closed tab
                        self.drop("gone")
                        return
                    self.sent += 1
                self.ready.clear()
        except asyncio.CancelledError:
            pass

    def drop(self, reason: str) -> None:
        if self.dropped:
            return
        self.dropped = reason
        self.queue.clear()
        self.queued = 0
        if self._abort is not None:
            self._abort()
        if self.reader is not None and self.reader is not asyncio.current_task():
            self.reader.cancel()
        if self.sender is not asyncio.current_task():
            self.sender.cancel()

    def close(self) -> None:
        if self.sender is not asyncio.current_task():
            self.sender.cancel()


class Hub:
    """The connected browsers of one session (edits made in one tab show in the others)."""

    def __init__(self) -> None:
        self.clients: set[Client] = set()

    def broadcast(self, payload: bytes, skip: Client | None = None) -> None:
        """Queue ``payload`` for every client but ``skip`` (never waits for any of them)."""
        for c in list(self.clients):
            if c is not skip:
                c.send(payload)
                if c.dropped:
                    self.clients.discard(c)


class Workers(concurrent.futures.Executor):
    """A pool of at most ``size`` daemon threads, for :meth:`asyncio.loop.run_in_executor`.

    Unlike :class:`concurrent.futures.ThreadPoolExecutor`, whose threads the interpreter joins
    at exit, nothing ever waits for these: a server that stops while an abandoned edit is still
    computing, or a read is stuck in the kernel, exits at once (the work is abandoned anyway;
    Python threads cannot be stopped). ``shutdown`` never waits, whatever ``wait`` says.
    """

    def __init__(self, size: int, name: str) -> None:
        self.size = size
        self.name = name
        self._queue: queue.SimpleQueue[Any] = queue.SimpleQueue()
        self._idle = threading.Semaphore(0)
        self._threads: list[threading.Thread] = []
        self._lock = threading.Lock()
        self._closed = False

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> concurrent.futures.Future[Any]:
        fut: concurrent.futures.Future[Any] = concurrent.futures.Future()
        with self._lock:
            if self._closed:
                raise RuntimeError("cannot schedule new work after shutdown")
            self._queue.put((fut, fn, args, kwargs))
            if not self._idle.acquire(blocking=False) and len(self._threads) < self.size:
                t = threading.Thread(target=self._work, daemon=True, name=f"{self.name}-{len(self._threads)}")
                self._threads.append(t)
                t.start()
        return fut

    def _work(self) -> None:
        while True:
            item = self._queue.get()
            if item is None:
                return
            fut, fn, args, kwargs = item
            del item
            if fut.set_running_or_notify_cancel():
                try:
                    result = fn(*args, **kwargs)
                except BaseException as e:  # noqa: BLE001 - handed to whoever waits
                    fut.set_exception(e)
                else:
                    fut.set_result(result)
            del fut, fn, args, kwargs
            self._idle.release()

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        with self._lock:
            self._closed = True
            if cancel_futures:
                while True:
                    try:
                        item = self._queue.get_nowait()
                    except queue.Empty:
                        break
                    if item is not None:
                        item[0].cancel()
            for _ in self._threads:
                self._queue.put(None)


class Protocol:
    """Handles the messages of one session's WebSockets.

    Session work runs in worker threads (``pool``); the event loop only parses small messages,
    queues replies and never waits for the session's lock. Previews and commits have a time
    limit: past it the client gets an error and the edit, when it finishes, is not committed.
    """

    def __init__(self, session: EditorSession, limits: Limits | None = None) -> None:
        self.session = session
        self.limits = limits or Limits()
        self.hub = Hub()
        self.service = EditorService(session)
        self.reports = self.service.reports
        self.warmed = False
        self._warm_started = False
        self.pool = Workers(4, "editor-session")
        self.report_pool = Workers(1, "editor-report")
        #: file reads for the 3-D preview (never on the event loop, never behind an edit)
        self.file_pool = Workers(2, "editor-files")
        self._tickets: set[Ticket] = set()
        self._doc_lock: asyncio.Lock | None = None
        self._report: tuple[Any, asyncio.Future[Any]] | None = None
        self.loop: asyncio.AbstractEventLoop | None = None  # the server's, once a client connected
        self._tasks: set[asyncio.Task[None]] = set()

    async def _call(self, fn: Callable[..., Any], *args: Any, pool: Any = None) -> Any:
        loop = asyncio.get_running_loop()
        return await loop.run_in_executor(pool or self.pool, fn, *args)

    async def _limited(self, fn: Callable[[Ticket], Any]) -> Any:
        """Run ``fn(ticket)`` in a worker thread; past the time limit, abandon it (an edit that
        has not committed yet then never does) and raise :class:`EditError`."""
        ticket = Ticket()
        loop = asyncio.get_running_loop()
        fut = loop.run_in_executor(self.pool, fn, ticket)
        fut.add_done_callback(lambda f: f.cancelled() or f.exception())  # collected even if nobody waits
        limit = self.limits.edit_time_limit
        self._tickets.add(ticket)
        try:
            return await asyncio.wait_for(asyncio.shield(fut), limit)
        except TimeoutError:
            if ticket.abandon():
                raise EditError(f"the edit took longer than {limit:g} s and was abandoned; "
                                "nothing was changed") from None
            return await fut  # it committed just in time: its result stands
        except asyncio.CancelledError:  # the server is stopping: the edit must not commit after
            ticket.abandon()
            raise
        finally:
            self._tickets.discard(ticket)

    def hello(self, kind: str = "hello") -> bytes:
        """The whole document (see :meth:`.service.EditorService.hello`)."""
        return self.service.hello(kind)

    async def document(self) -> bytes:
        """The ``/document`` frame, built once per revision however many ask for it."""
        if self._doc_lock is None:
            self._doc_lock = asyncio.Lock()
        async with self._doc_lock:
            return cast(bytes, await self._call(self.service.document))

    def greeting(self) -> bytes:
        """What a new WebSocket gets first: the state, and where to fetch the document. The
        document travels over HTTP (``GET /document``): the page starts fetching it while the
        socket connects, and megabytes of channel data stay off the message channel. Never
        waits for the session's lock."""
        return self.service.greeting()

    def error_frame(self, msg_id: Any, message: str, code: str = "error") -> bytes:
        """An error reply (never waits for the session's lock)."""
        return self.service.error_frame(msg_id, message, code)

    async def run(self, ws: WebSocket) -> None:
        self.loop = asyncio.get_running_loop()
        offered = ws.scope.get("subprotocols") or []
        if len(self.hub.clients) >= self.limits.max_clients:
            # accepted, then closed with its own code and the reason (a refused handshake would
            # look like a wrong token, 403): the page says so and stops offering Save
            await ws.accept(subprotocol=SUBPROTOCOL if SUBPROTOCOL in offered else None)
            await ws.close(code=TOO_MANY_TABS, reason=f"too many editor tabs are open on this document "
                                                      f"({self.limits.max_clients}); close one")
            return
        await ws.accept(subprotocol=SUBPROTOCOL if SUBPROTOCOL in offered else None)
        client = Client(ws, self.limits)
        client.reader = asyncio.current_task()
        self.hub.clients.add(client)
        try:
            client.send(self.greeting())
            if not self.warmed:
                # the recovery copy's pieces, serialised ahead of the first edit: once the page has
                # drawn (its first request) or WARM_DELAY s after it connected, never while it
                # opens (a second of the GIL on a big clip, while the document is being sent)
                self.warmed = True
                self.loop.call_later(WARM_DELAY, self.warm_up)
            while not client.dropped:
                message = await ws.receive()
                if message["type"] == "websocket.disconnect":
                    break
                text = message.get("text")
                if text is None:
                    await ws.close(code=1003)
                    break
                if len(text) > self.limits.max_message:
                    await ws.close(code=1009)
                    break
                await self.handle(client, text)
        except (WebSocketDisconnect, asyncio.CancelledError):
            pass
        finally:
            self.hub.clients.discard(client)
            client.close()

    def warm_up(self) -> None:
        """Start serialising every channel for the recovery copy (once, in the background)."""
        if self._warm_started:
            return
        self._warm_started = True
        threading.Thread(target=self.session.warm_fragments, daemon=True, name="editor-warm-up").start()

    async def handle(self, client: Client, text: str) -> None:
        self.warm_up()
        try:
            msg = json.loads(text) if len(text) <= PARSE_ASIDE else await self._call(json.loads, text)
        except (ValueError, RecursionError):
            client.send(self.error_frame(None, "not valid JSON"))
            return
        if not isinstance(msg, dict):
            client.send(self.error_frame(None, "a message must be an object"))
            return
        msg_id = request_id(msg)
        op = msg.get("op")
        try:
            await self._dispatch(client, op, msg, msg_id)
        except (EditError, FormatError) as e:
            client.send(self.error_frame(msg_id, str(e)))
        except Exception as e:  # noqa: BLE001 - a bug must not cost the user the connection
            log.exception("editor request %r failed", op)
            client.send(self.error_frame(msg_id, f"internal error ({type(e).__name__}: {e}); nothing was changed",
                                         "internal"))

    async def _dispatch(self, client: Client, op: Any, msg: dict[str, Any], msg_id: Any) -> None:
        if op == "report":
            # analysed aside, so that previews and edits are not queued behind it; one analysis
            # at a time, shared by every request for the same clip
            task = asyncio.create_task(self.send_report(client, msg_id))
            self._tasks.add(task)
            task.add_done_callback(self._tasks.discard)
            return
        svc = self.service
        answer: Answer
        if op in TIME_LIMITED:
            answer = await self._limited(lambda ticket: svc.answer(op, msg, msg_id, ticket))
        elif op == "state":  # never waits for the session's lock: answered on the loop
            answer = svc.answer(op, msg, msg_id)
        else:
            answer = await self._call(svc.answer, op, msg, msg_id)
        client.send(answer.reply)
        if answer.update is not None:
            self.hub.broadcast(answer.update, skip=client)
        if answer.everyone is not None:
            self.hub.broadcast(answer.everyone)

    async def send_report(self, client: Client, msg_id: Any) -> None:
        clip = self.session.clip
        if self._report is None or self._report[0] is not clip:
            loop = asyncio.get_running_loop()
            self._report = (clip, loop.run_in_executor(self.report_pool, self.service.reports.compute, clip))
        fut = self._report[1]
        with contextlib.suppress(Exception):
            spans = await asyncio.shield(fut)
            client.send(frame({"type": "reply", "id": msg_id, "ok": True, "report": spans,
                               "available": spans is not None}))

    async def watch_disk(self) -> None:
        while True:
            await asyncio.sleep(DISK_POLL)
            try:
                changed = await self._call(self.session.check_disk)
            except OSError:
                continue
            if changed:
                self.hub.broadcast(frame({"type": "state", "state": self.session.state()}))

    def shutdown(self) -> None:
        """Stop: edits still running are abandoned (they never commit; the recovery copy is the
        document before them) and no worker thread is waited for."""
        for t in list(self._tickets):
            t.abandon()
        for c in list(self.hub.clients):
            c.close()
        for pool in (self.pool, self.report_pool, self.file_pool):
            pool.shutdown(wait=False, cancel_futures=True)


# -------------------------------------------------------------------------------------------------
# the app
# -------------------------------------------------------------------------------------------------


class Opening:
    """A session being opened in the background: ``motioncurves edit`` serves the page (and the
    browser loads it) while the file is read; the page's document, scene and WebSocket wait for
    the session (:func:`create_app` given an ``Opening``; :meth:`run` does the reading).

    ``make`` reads the file (an :class:`EditorSession`); ``on_failure(exc)`` runs in the reading
    thread when it raises (the server then stops and the command reports the error).
    """

    def __init__(self, make: Callable[[], EditorSession], on_failure: Callable[[BaseException], None] | None = None,
                 on_opened: Callable[[EditorSession], None] | None = None) -> None:
        self.make = make
        self.on_failure = on_failure
        self.on_opened = on_opened
        self.future: concurrent.futures.Future[Any] = concurrent.futures.Future()
        self.attach: Callable[[EditorSession], Any] | None = None  # set by create_app

    def run(self) -> None:
        """Read the file and attach the session to the app (in the calling thread)."""
        # While the file is read, the server's thread answers the page's requests (the page, its
        # modules): it gets the interpreter back within OPEN_SWITCH s instead of the default 5 ms
        # each time it has something to do.
        switch = sys.getswitchinterval()
        sys.setswitchinterval(min(switch, OPEN_SWITCH))
        try:
            try:
                session = self.make()
                assert self.attach is not None, "create_app(opening) first"
                opened = self.attach(session)
            except BaseException as e:  # noqa: BLE001 - reported by the command (serve re-raises it)
                self.future.set_exception(e)
                if self.on_failure is not None:
                    self.on_failure(e)
                return
            if self.on_opened is not None:
                self.on_opened(session)
            self.future.set_result(opened)
            # the page is waiting: build its document (every draw model) now, in this thread
            opened[0].service.document()
        finally:
            sys.setswitchinterval(switch)

    @property
    def session(self) -> EditorSession | None:
        """The session, once the file is read (None before, or when reading failed)."""
        f = self.future
        return f.result()[0].session if f.done() and f.exception() is None else None


def create_app(path: str | os.PathLike[str] | EditorSession | Opening, token: str, *, port: int | None = None,
               on_ready: Callable[[], None] | None = None, limits: Limits | None = None,
               scene: str | os.PathLike[str] | None = None) -> Guard:
    """The editor's ASGI app for one file and one secret token.

    ``port`` (when known) pins the accepted Host and Origin to ``127.0.0.1:port``; ``on_ready``
    runs once the server has started (the CLI opens the browser there); ``limits`` are the
    server's sizes and timeouts (:class:`.connections.Limits`; :func:`uvicorn_config` reads them
    from the app); ``scene``: a glTF file for the 3-D preview (default: the one the clip was read
    from, when it is beside it; see :mod:`.scenefile`). ``path`` an :class:`Opening`: the page
    and its static files are served at once, everything else once ``Opening.run`` has read the
    file (a request waits for it; when reading fails, it is answered 503 and the server stops).
    """
    limits = limits or Limits()
    files = static_files()
    index, script_hashes = _inline_early(files.pop("/static/index.html")[0], files)
    app_state: dict[str, Any] = {}

    def attach(session: EditorSession) -> tuple[Protocol, Any, Any]:
        scene_file, scene_note = scenefile.find(session.clip, session.path, scene)
        session.scene_nodes = scene_file.nodes if scene_file is not None else None
        proto = Protocol(session, limits)
        app_state["app"].state.session = session
        app_state["app"].state.protocol = proto
        app_state["guard"].session = session
        app_state["guard"].protocol = proto
        return proto, scene_file, scene_note

    if isinstance(path, Opening):
        opening = path
        opening.attach = attach
        deferred = True
    else:
        session0 = path if isinstance(path, EditorSession) else EditorSession(path)
        opening = Opening(lambda: session0)
        opening.attach = attach
        deferred = False

    async def opened() -> tuple[Protocol, Any, Any]:
        return cast(tuple[Protocol, Any, Any], await asyncio.wrap_future(opening.future))

    def not_open() -> Response:
        exc = opening.future.exception()
        return PlainTextResponse(f"the file could not be opened: {exc}\n", status_code=503)

    async def page(request: Request) -> Response:
        return Response(index, media_type="text/html; charset=utf-8")

    async def static(request: Request) -> Response:
        hit = files.get(request.url.path)
        if hit is None:
            return PlainTextResponse("not found\n", status_code=404)
        return Response(hit[0], media_type=hit[1])

    async def document(request: Request) -> Response:
        try:
            proto = (await opened())[0]
        except Exception:  # noqa: BLE001 - the command reports it; the page is told it failed
            return not_open()
        return Response(await proto.document(), media_type="application/octet-stream")

    async def scene_json(request: Request) -> Response:
        try:
            proto, scene_file, scene_note = await opened()
        except Exception:  # noqa: BLE001
            return not_open()
        session = proto.session

        def describe() -> bytes:
            with session.lock:
                clip = session.clip
            return json.dumps(scenefile.description(clip, scene_file, scene_note), allow_nan=False).encode()

        return Response(await proto._call(describe, pool=proto.file_pool), media_type="application/json")

    async def scene_asset(request: Request) -> Response:
        # opened afresh from the scene's folder: only a regular file still inside it, never
        # blocking (a FIFO swapped in is refused), at most scenefile.MAX_FILE bytes
        try:
            proto, scene_file, _ = await opened()
        except Exception:  # noqa: BLE001
            return not_open()
        path = request.url.path
        hit = scene_file.file_for(path) if scene_file is not None else None
        if hit is None or scene_file is None:
            return PlainTextResponse("not found\n", status_code=404)
        ext = hit.suffix.lower()
        ctype = {".gltf": "model/gltf+json", ".glb": "model/gltf-binary"}.get(ext) or _TYPES.get(ext) \
            or mimetypes.guess_type(hit.name)[0] or "application/octet-stream"
        try:
            data = await proto._call(scene_file.read, path, pool=proto.file_pool)
        except scenefile.Refused as e:
            return PlainTextResponse(f"not served: {e}\n", status_code=404)
        except OSError:
            return PlainTextResponse("not found\n", status_code=404)
        if data is None:
            return PlainTextResponse("not found\n", status_code=404)
        return Response(data, media_type=ctype)

    async def ws_endpoint(ws: WebSocket) -> None:
        try:
            proto = (await opened())[0]
        except Exception:  # noqa: BLE001
            await ws.close(code=1011)
            return
        await proto.run(ws)

    async def not_found(request: Request, exc: Exception) -> Response:
        return PlainTextResponse("not found\n", status_code=404)

    async def watch() -> None:
        with contextlib.suppress(Exception):
            proto = (await opened())[0]
            await proto.watch_disk()

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        if not deferred:
            # build the document (every draw model, in its frame) while the browser loads the page
            threading.Thread(target=opening.future.result()[0].service.document, daemon=True,
                             name="editor-warm-up").start()
        task = asyncio.create_task(watch())
        if on_ready is not None:
            on_ready()
        try:
            yield
        finally:
            task.cancel()
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await task
            if opening.future.done() and opening.future.exception() is None:
                opening.future.result()[0].shutdown()

    app = Starlette(
        routes=[Route("/", page, methods=["GET", "HEAD"]),
                Route("/static/{path:path}", static, methods=["GET", "HEAD"]),
                Route("/document", document, methods=["GET"]),
                Route("/scene.json", scene_json, methods=["GET"]),
                Route(scenefile.PREFIX + "{path:path}", scene_asset, methods=["GET", "HEAD"]),
                WebSocketRoute("/ws", ws_endpoint)],
        exception_handlers={404: not_found},
        lifespan=lifespan,
    )
    app.router.redirect_slashes = False  # "/document/" is 404, never a redirect repeating the URL
    guard = Guard(app, token, port, limits, frozenset(files), script_hashes)
    app_state.update(app=app, guard=guard)
    if not deferred:
        # the session, its scene and protocol at once (tests and the notebook read guard.protocol)
        opening.future.set_result(attach(session0))
    return guard


# -------------------------------------------------------------------------------------------------
# running
# -------------------------------------------------------------------------------------------------


def bind(port: int = 0) -> socket.socket:
    """A listening socket on 127.0.0.1 (``port`` 0: a random free port)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((HOST, port))
    except OSError:
        sock.close()
        raise
    sock.listen(min(Limits.max_connections, socket.SOMAXCONN))
    return sock


class ServerThread:
    """uvicorn serving ``app`` on ``sock`` in a background thread (tests, benchmarks)."""

    def __init__(self, app: ASGIApp, sock: socket.socket, limits: Limits | None = None) -> None:
        import uvicorn

        self.sock = sock
        self.port = sock.getsockname()[1]
        self.config = uvicorn_config(app, limits)
        self.policy = self.config.connection_policy
        self.server = uvicorn.Server(self.config)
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
    """The editor's URL: the token in the fragment, which browsers never send to any server."""
    return f"http://{HOST}:{port}/#token={token}"


def redirect_file(url: str) -> Path:
    """A temporary HTML file, readable by the user only (0600), that sends the browser on to
    ``url``: the browser is started on this file, so the token never appears on a command line
    (``/proc/PID/cmdline`` is world-readable)."""
    fd, name = tempfile.mkstemp(prefix="motioncurves-edit-", suffix=".html")
    link = escape(url, quote=True)
    text = ("<!doctype html>\n<html><head><meta charset=\"utf-8\">"
            f"<meta http-equiv=\"refresh\" content=\"0;url={link}\">"
            "<meta name=\"referrer\" content=\"no-referrer\"><title>motioncurves editor</title></head>\n"
            f"<body><p>Opening the editor: <a href=\"{link}\" rel=\"noreferrer\">{escape(url.split('#')[0])}</a>"
            "</p></body></html>\n")
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    return Path(name)


def serve(file: str | os.PathLike[str], *, port: int = 0, open_browser: bool = True,
          scene: str | os.PathLike[str] | None = None) -> int:
    """Run the editor on ``file`` until interrupted (``motioncurves edit``). Prints the URL first.

    The URL is printed (and the browser started) as soon as the server listens: the file is read
    meanwhile (:class:`Opening`), so that the browser loads the page while it is. A file that
    cannot be read stops the server: its error is raised here, as before any page was served.

    Ctrl+C and SIGTERM both stop it cleanly; either way it says where unsaved changes are kept
    (the recovery copy, written after every edit). Returns 0 (also when stopped by SIGTERM), or
    128 + SIGINT after Ctrl+C.
    ``scene``: a glTF file shown in the 3-D preview.
    """

    from . import sessionlock
    from .session import recovery_path

    where = Path(file).absolute()
    lock = sessionlock.acquire(where, recovery_path(where))
    try:
        if lock.other is not None:
            own = sessionlock.session_recovery_path(where, os.getpid())
            since = time.strftime("%H:%M", time.localtime(lock.other.started))
            print(f"motioncurves edit: {file}: another editor session (pid {lock.other.pid}, since {since}) has "
                  f"this file open; this one keeps its unsaved changes in {own.name} (a save over the other "
                  "session's save asks to be confirmed)", file=sys.stderr)
            return _serve(lambda: EditorSession(file, recovery_file=own), lock, port=port,
                          open_browser=open_browser, scene=scene)
        return _serve(lambda: EditorSession(file), lock, port=port, open_browser=open_browser, scene=scene)
    finally:
        lock.release()


def _opened_notes(session: EditorSession, lock: Any) -> None:
    """What the command says on stderr about the session it opened (locks, recovery copies)."""
    assert session.path is not None and session.recovery_file is not None  # a file's session
    name = session.path.name
    if lock.stale is not None:
        print(f"motioncurves edit: {name}: the editor session {lock.stale.pid} that had this file open has "
              "ended; its lock was replaced", file=sys.stderr)
    if lock.adopted is not None:
        print(f"motioncurves edit: {name}: unsaved edits of an ended second session ({lock.adopted.name}) are "
              f"now this session's recovery copy", file=sys.stderr)
    if session.recovery:
        print(f"motioncurves edit: {name}: unsaved edits from an earlier session were found "
              f"({session.recovery_file.name}); the editor offers to restore them", file=sys.stderr)
    elif session.recovery_refused:
        print(f"motioncurves edit: {name}: the recovery copy {session.recovery_file.name} is not offered: "
              f"{session.recovery_refused}", file=sys.stderr)


def _serve(make: Callable[[], EditorSession], lock: Any, *, port: int, open_browser: bool,
           scene: str | os.PathLike[str] | None) -> int:
    import uvicorn

    sock = bind(port)
    token = secrets.token_urlsafe(32)
    actual = sock.getsockname()[1]
    url = url_for(actual, token)
    opened: list[Path] = []
    server: Any = None

    def launch(uri: str) -> None:
        try:
            ok = webbrowser.open(uri)
        except Exception:  # noqa: BLE001 - whatever the browser's launcher does, say it in one line
            ok = False
        if not ok:
            print(f"motioncurves edit: could not start a web browser; open {url} in one", file=sys.stderr)

    def ready() -> None:
        if open_browser:
            path = redirect_file(url)
            opened.append(path)
            threading.Thread(target=launch, args=(path.as_uri(),), daemon=True).start()

    def on_opened(session: EditorSession) -> None:
        # The clip's keys live as long as the session: keep the cyclic collector from rescanning
        # them (a full pass over 100,000 keys is a visible pause during a drag).
        gc.freeze()
        _opened_notes(session, lock)

    def on_failure(exc: BaseException) -> None:
        if server is not None:
            server.should_exit = True

    opening = Opening(make, on_failure=on_failure, on_opened=on_opened)
    app = create_app(opening, token, port=actual, on_ready=ready, scene=scene)
    server = uvicorn.Server(uvicorn_config(app))
    sys.stdout.write(url + "\n")
    sys.stdout.flush()
    threading.Thread(target=opening.run, daemon=True, name="editor-open").start()
    # Once a stop is asked for, uvicorn's own reports (waiting for connections, the requests still
    # running after the grace cancelled, their CancelledError tracebacks) are not for the user: the
    # editor says itself what became of the unsaved changes.
    quiet = _QuietOnceStopping(server)
    uv_logs = [logging.getLogger(n) for n in ("uvicorn", "uvicorn.error", "uvicorn.asgi")]
    for lg in uv_logs:
        lg.addFilter(quiet)
    stopped_by: list[int] = []
    previous = signal.getsignal(signal.SIGTERM)
    # uvicorn stops on SIGTERM, then raises it again with the handler it found: let that be this
    # one (record it) rather than the default, which would end the process before it says where
    # the unsaved changes are
    signal.signal(signal.SIGTERM, lambda sig, frm: stopped_by.append(sig))
    try:
        server.run(sockets=[sock])
    except KeyboardInterrupt:
        stopped_by.append(signal.SIGINT)
    finally:
        signal.signal(signal.SIGTERM, previous)
        for lg in uv_logs:
            lg.removeFilter(quiet)
        sock.close()
        for path in opened:
            with contextlib.suppress(OSError):
                path.unlink()
    failed = opening.future.exception() if opening.future.done() else None
    if failed is not None:
        raise failed  # the file could not be read: said by the command, as before the page was served
    session = opening.session
    if session is not None:
        # an edit still running holds the session's lock: it is abandoned (never commits), and the
        # copy written after the last change stands
        kept = session.keep_recovery(wait=SHUTDOWN_WAIT)
        if kept is not None:
            print(f"motioncurves edit: unsaved changes are kept in {kept}", file=sys.stderr)
        elif session.dirty:
            print("motioncurves edit: unsaved changes could not be kept (the recovery copy cannot be written)",
                  file=sys.stderr)
    # SIGTERM is the asked-for way to stop a server: a clean stop (0); Ctrl+C says it was interrupted
    if stopped_by and stopped_by[0] != signal.SIGTERM:
        return 128 + stopped_by[0]
    return 0


class _QuietOnceStopping(logging.Filter):
    """Drops log records once the server has been asked to stop."""

    def __init__(self, server: Any) -> None:
        super().__init__()
        self.server = server

    def filter(self, record: logging.LogRecord) -> bool:
        return not self.server.should_exit
