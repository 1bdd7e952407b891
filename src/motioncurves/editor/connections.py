"""The editor server's sockets: limits, timeouts and the connection cap (under uvicorn).

uvicorn parses HTTP (h11) and WebSockets (websockets' sans-I/O protocol); this module adds what
a server reachable by every local process needs and uvicorn does not do by itself:

* a deadline for a request's headers (``header_timeout``), from the moment the connection opens
  or its previous response ended: a connection that sends nothing, or its headers a byte at a
  time ("slowloris"), is closed when it passes. Idle keep-alive connections close after
  ``keep_alive`` seconds (uvicorn's own timer);
* a cap on the connections one server holds (``max_connections``): a new connection beyond it
  closes the oldest connection that is waiting for a request's headers, or, when every
  connection is busy (a request in progress, an editor's WebSocket), is itself closed at once;
* a write-stall limit (``write_timeout``): a peer that leaves unsent bytes queued for that long
  without reading any of them is cut off (the socket is aborted and its buffers freed), whatever
  the connection is doing, a response, a WebSocket, or closing;
* an ``abort`` for the app: WebSocket scopes carry ``scope["extensions"]["motioncurves.transport"]
  ["abort"]``, which drops the connection at once (closing a WebSocket politely needs the peer to
  read, which a stalled peer does not do).

Every check runs on the event loop from one timer per server (``tick`` seconds apart): no thread,
no per-connection timer.
"""

from __future__ import annotations

import asyncio
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Limits:
    """What one editor server allows (sizes in bytes, times in seconds)."""

    max_body: int = 64 * 1024               #: request bodies (the editor's HTTP routes take none)
    max_message: int = 32 * 1024 * 1024     #: one WebSocket message from the browser
    max_header: int = 64 * 1024             #: a request's line and headers
    header_timeout: float = 10.0            #: to send a request's headers
    body_timeout: float = 10.0              #: to send a request's body
    keep_alive: float = 5.0                 #: an idle keep-alive connection
    write_timeout: float = 15.0             #: a peer that reads none of what is queued for it
    max_connections: int = 1000             #: sockets one server holds (and never within 100 of the fd limit)
    max_clients: int = 32                   #: editor WebSockets of one session
    send_queue_frames: int = 256            #: messages queued for one WebSocket client
    send_queue_bytes: int = 64 * 1024 * 1024  #: bytes queued for one WebSocket client (besides the one in flight)
    edit_time_limit: float = 30.0           #: a preview or commit
    shutdown_grace: float = 1.0             #: at shutdown, for requests in progress (then cancelled)
    tick: float = 1.0                       #: how often deadlines are checked


def connection_cap(wanted: int) -> int:
    """``wanted``, but at least 100 file descriptors below the process's limit (a desktop's
    default soft limit is 1024): the server must always be able to open its files."""
    try:
        import resource

        soft, _ = resource.getrlimit(resource.RLIMIT_NOFILE)
    except (ImportError, OSError, ValueError):
        return wanted
    if soft == resource.RLIM_INFINITY or soft <= 0:
        return wanted
    return max(16, min(wanted, soft - 100))


class ConnectionPolicy:
    """The live connections of one server, oldest first, and their deadlines."""

    def __init__(self, limits: Limits) -> None:
        self.limits = limits
        self.cap = connection_cap(limits.max_connections)
        self.live: dict[Any, None] = {}  # insertion-ordered: oldest first
        self.refused = 0
        self.evicted = 0
        self.timed_out = 0
        self.stalled = 0
        self._timer: asyncio.TimerHandle | None = None

    def admit(self, proto: Any, *, upgrade: bool = False) -> bool:
        """Register a new connection; False when it must be closed (the server is full)."""
        if not upgrade and len(self.live) >= self.cap:
            # the oldest connection that is waiting for a request's headers (the scan stops at
            # the first: older busy connections, WebSockets and requests in progress, are few)
            victim = next((p for p in self.live if p.waiting_for_headers()), None)
            if victim is None:
                self.refused += 1
                return False
            self.evicted += 1
            self.leave(victim)
            victim.abort()
        self.live[proto] = None
        if self._timer is None:
            self._timer = proto.loop.call_later(self.limits.tick, self._sweep, proto.loop)
        return True

    def leave(self, proto: Any) -> None:
        self.live.pop(proto, None)

    def _sweep(self, loop: asyncio.AbstractEventLoop) -> None:
        self._timer = None
        now = time.monotonic()
        for p in list(self.live):
            verdict = p.check(now)
            if verdict:
                if verdict == "headers":
                    self.timed_out += 1
                else:
                    self.stalled += 1
                self.leave(p)
        if self.live and not loop.is_closed():
            self._timer = loop.call_later(self.limits.tick, self._sweep, loop)


class _Watch:
    """Per-connection bookkeeping shared by the HTTP and WebSocket protocols."""

    transport: Any
    policy: ConnectionPolicy

    def _start_watch(self, waits: bool = True) -> None:
        now = time.monotonic()
        self.wait_start = now if waits else math.inf  # a WebSocket never waits for headers
        self._buffered = 0
        self._progress = now

    def waiting_for_headers(self) -> bool:
        return False

    def abort(self) -> None:
        if self.transport is not None:
            self.transport.abort()

    def check(self, now: float) -> str | None:
        """Enforce the deadlines; the reason when the connection was cut off. Cheap when nothing
        is due: a buffer size and a comparison."""
        t = self.transport
        if t is None:
            return None
        limits = self.policy.limits
        size = t.get_write_buffer_size()
        if size:
            if size < self._buffered:
                self._progress = now
            self._buffered = size
            if now - self._progress > limits.write_timeout:
                t.abort()
                return "stalled"
        else:
            self._buffered = 0
            self._progress = now
        if now - self.wait_start > limits.header_timeout and self.waiting_for_headers():
            if size:
                t.abort()
            else:
                t.close()
            return "headers"
        return None


def protocol_classes(limits: Limits) -> tuple[type, type, ConnectionPolicy]:
    """uvicorn HTTP and WebSocket protocol classes enforcing ``limits`` (one policy per server)."""
    import h11
    from uvicorn.protocols.http.h11_impl import H11Protocol
    from uvicorn.protocols.websockets.websockets_sansio_impl import WebSocketsSansIOProtocol

    policy = ConnectionPolicy(limits)

    class EditorWebSocket(_Watch, WebSocketsSansIOProtocol):  # type: ignore[misc]
        def connection_made(self, transport: Any) -> None:
            super().connection_made(transport)
            self.policy = policy
            self._start_watch(waits=False)
            policy.admit(self, upgrade=True)

        def handle_connect(self, event: Any) -> None:
            super().handle_connect(event)
            scope = getattr(self, "scope", None)
            if scope is not None:
                scope.setdefault("extensions", {})["motioncurves.transport"] = {"abort": self.abort}

        def connection_lost(self, exc: Exception | None) -> None:
            policy.leave(self)
            super().connection_lost(exc)

    class EditorHTTP(_Watch, H11Protocol):  # type: ignore[misc]
        def connection_made(self, transport: Any) -> None:  # type: ignore[override]
            super().connection_made(transport)
            self.policy = policy
            self._start_watch()
            if not policy.admit(self):
                transport.abort()

        def waiting_for_headers(self) -> bool:
            t = self.transport
            return (t is not None and not t.is_closing() and self.conn.their_state is h11.IDLE
                    and (self.cycle is None or self.cycle.response_complete))

        def on_response_complete(self) -> None:
            self.wait_start = time.monotonic()  # the next request's headers are due from now
            super().on_response_complete()

        def handle_websocket_upgrade(self, event: Any) -> None:
            policy.leave(self)
            super().handle_websocket_upgrade(event)

        def connection_lost(self, exc: Exception | None) -> None:
            policy.leave(self)
            super().connection_lost(exc)

    return EditorHTTP, EditorWebSocket, policy


def uvicorn_config(app: Any, limits: Limits | None = None, log_level: str = "warning") -> Any:
    """The uvicorn configuration of an editor server (its protocols enforce ``limits``)."""
    import uvicorn

    limits = limits or getattr(app, "limits", None) or Limits()
    http, ws, policy = protocol_classes(limits)
    # no permessage-deflate: compressing megabytes of float64 costs more than sending them locally
    config = uvicorn.Config(app, log_level=log_level, http=http, ws=ws, ws_max_size=limits.max_message,
                            ws_per_message_deflate=False, lifespan="on", server_header=False, date_header=False,
                            access_log=False, h11_max_incomplete_event_size=limits.max_header,
                            timeout_keep_alive=limits.keep_alive,  # type: ignore[arg-type]
                            # a request still running (an edit, a slow client) is cancelled after
                            # this: stopping never waits for it
                            timeout_graceful_shutdown=limits.shutdown_grace,  # type: ignore[arg-type]
                            backlog=limits.max_connections)
    config.connection_policy = policy  # type: ignore[attr-defined]
    return config


Abort = Callable[[], None]
