// The transport between the page and whoever answers its requests: JSON requests out, binary
// frames (JSON header + float64 arrays, model.js decodeFrame) back. Requests carry an id; replies
// resolve the request's promise. The editor (editor.js) uses this interface only:
//
//   new Transport(handlers)   handlers: open(), close(), message(msg), settled()
//   connect()                 start; open() once connected; server messages go to message(msg)
//   request(op, payload)      a Promise of {header, data, received} (header.ok false: refused)
//   get(path)                 a Promise of a fetch Response for "/document" or "/scene.json"
//                             (HostWire: of a HostBody, the part of a Response the page reads)
//   connected, busy, closedByUs, token
//
// Two transports: Wire (the editor server: a WebSocket and HTTP, below) and HostWire (a host
// object that carries messages for the page, e.g. the notebook widget's comm, js/widget.js).
//
// The session's token never goes into a cookie (browsers send cookies to every port of a host):
// the page holds it and presents it itself, as "Authorization: Bearer <token>" on HTTP requests
// (wire.get) and as the WebSocket subprotocol "motioncurves.token.<token>" beside "motioncurves",
// the one the server selects.

import { decodeFrame } from "./model.js";

const TOKEN_KEY = "motioncurves.editor.token";

// The token from the address (the printed URL's fragment "#token=...", or "?token=") — then
// removed from the address bar — or, after a reload, from this tab's session storage (which
// belongs to this origin, 127.0.0.1:PORT, alone).
export function takeToken() {
  const fromHash = new URLSearchParams(location.hash.slice(1)).get("token");
  const fromQuery = new URLSearchParams(location.search).get("token");
  const token = fromHash || fromQuery;
  if (token) {
    try { sessionStorage.setItem(TOKEN_KEY, token); } catch { /* storage disabled: this load only */ }
    history.replaceState(null, "", location.pathname);
    return token;
  }
  try { return sessionStorage.getItem(TOKEN_KEY); } catch { return null; }
}

// What both transports share: request ids, the promises waiting for replies, delivery.
class Requests {
  constructor(handlers) {
    this.handlers = handlers;
    this.nextId = 1;
    this.pending = new Map();
    this.connected = false;
    this.closedByUs = false;
    this.token = null;
  }

  // A decoded frame arrived: a reply resolves its request, anything else is a server message.
  deliver(msg) {
    const h = msg.header;
    if (h.type === "reply" && h.id != null && this.pending.has(h.id)) {
      const p = this.pending.get(h.id);
      this.pending.delete(h.id);
      p.resolve(msg);
      this.handlers.settled?.();
      return;
    }
    this.handlers.message?.(msg);
  }

  // The connection is gone: every request waiting for a reply fails.
  lost() {
    this.connected = false;
    for (const p of this.pending.values()) p.reject(new Error("connection lost"));
    this.pending.clear();
    this.handlers.settled?.();
  }

  // Send a request; resolves with {header, data} (header.ok false: the server refused it).
  request(op, payload = {}) {
    if (!this.connected) return Promise.reject(new Error("not connected to the editor server"));
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.send({ id, op, ...payload });
    });
  }

  get busy() { return this.pending.size > 0; }
}

export class Wire extends Requests {
  // early: the socket early.js opened with this token ({ws, take()}), adopted by the first connect
  constructor(token, handlers, early = null) {
    super(handlers);
    this.token = token;
    this.ws = null;
    this.retry = 0;
    this.early = early;
  }

  url() { return `ws://${location.host}/ws`; }

  protocols() { return this.token ? ["motioncurves", `motioncurves.token.${this.token}`] : ["motioncurves"]; }

  // GET one of the server's resources (the document) with the token; a fetch Response.
  get(path) {
    const headers = this.token ? { Authorization: `Bearer ${this.token}` } : {};
    return fetch(path, { headers, credentials: "omit", cache: "no-store", referrerPolicy: "no-referrer" });
  }

  send(msg) { this.ws.send(JSON.stringify(msg)); }

  connect() {
    // the socket early.js opened (still connecting, or open with the messages it kept), else a new one
    const early = this.early;
    this.early = null;
    const kept = early ? early.take() : [];
    const adopted = early && early.ws.readyState <= WebSocket.OPEN;
    if (early && !adopted) early.ws.close();
    const ws = adopted ? early.ws : new WebSocket(this.url(), this.protocols());
    ws.binaryType = "arraybuffer";
    this.ws = ws;
    ws.onopen = () => { this.openedAt = performance.now(); this.connected = true; this.retry = 0; this.handlers.open?.(); };
    ws.onmessage = (ev) => {
      if (!(ev.data instanceof ArrayBuffer)) return;
      const received = performance.now();
      const msg = decodeFrame(ev.data);
      msg.received = received;
      this.deliver(msg);
    };
    ws.onclose = (ev) => {
      // 1013: the server has as many tabs of this document as it allows (ev.reason says so)
      this.refused = ev.code === 1013 ? (ev.reason || "too many editor tabs are open on this document; close one") : null;
      this.lost();
      if (this.closedByUs) return;
      this.handlers.close?.();
      this.retry = Math.min(this.retry + 1, 10);
      setTimeout(() => this.connect(), this.refused ? 5000 : 400 * this.retry);
    };
    // what the adopted socket saw before these handlers, in order (before any later event's task)
    if (adopted) {
      queueMicrotask(() => {
        if (this.ws !== ws) return;
        if (ws.readyState === WebSocket.OPEN) ws.onopen();
        for (const ev of kept) ws.onmessage(ev);
      });
    }
  }
}

// The body of a host's reply to a get: what the page reads of a fetch Response (ok, status,
// arrayBuffer, json, text, blob), on the buffer as it came (a Response would copy a big
// document through a stream: ~1 s for 15 MB in a loaded notebook page).
export class HostBody {
  constructor(buffer, status, type) {
    this.buffer = buffer;
    this.status = status;
    this.ok = status >= 200 && status < 300;
    this.type = type || "application/octet-stream";
  }

  async arrayBuffer() { return this.buffer; }
  async text() { return new TextDecoder().decode(this.buffer); }
  async json() { return JSON.parse(await this.text()); }
  async blob() { return new Blob([this.buffer], { type: this.type }); }
}

// The page's messages carried by a host: host.post(content) sends a JSON-able object, and
// host.listen((content, buffer) => ...) receives {view, id?, status?, type?} with one
// ArrayBuffer (a frame, or a get's body); host.early(path), when there, gives a promise of
// {buffer, status, type} for a get it made already, and host.connected says it asked for the
// greeting already (js/widget.js makes both requests before the page starts).
// Every page a host serves has its own view id; a message names the view it is for ({view}),
// the one it skips ({skip}: an update the asking page already has) or neither (every page).
export class HostWire extends Requests {
  constructor(host, handlers) {
    super(handlers);
    this.host = host;
    this.view = host.view;
    this.gets = new Map();
    this.unlisten = null;
  }

  send(msg) { this.host.post({ ...msg, view: this.view }); }

  connect() {
    this.unlisten = this.host.listen((content, buffer) => this.receive(content, buffer));
    this.connected = true;
    this.openedAt = performance.now();
    this.handlers.open?.();
    if (!this.host.connected) this.host.post({ op: "connect", view: this.view });
  }

  receive(content, buffer) {
    if (!content || !buffer) return;
    if (content.view != null && content.view !== this.view) return;
    if (content.skip != null && content.skip === this.view) return;
    if (content.status != null) {  // the body of a get
      const p = this.gets.get(content.id);
      if (!p) return;
      this.gets.delete(content.id);
      p.resolve(new HostBody(buffer, content.status, content.type));
      return;
    }
    const received = performance.now();
    const msg = decodeFrame(buffer);
    msg.received = received;
    this.deliver(msg);
  }

  get(path) {
    const early = this.host.early?.(path);  // (a get the host made before this page started)
    if (early) return early.then((r) => new HostBody(r.buffer, r.status, r.type));
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.gets.set(id, { resolve, reject });
      this.host.post({ op: "get", id, path, view: this.view });
    });
  }

  // The scene's files (URL paths, /scene.json's "files") fetched over the host, as blob URLs: a
  // function for three.js' LoadingManager.setURLModifier that maps each path to its blob (the page
  // in a notebook has no server of ours to load them from). Throws if one cannot be fetched.
  async urlModifier(paths) {
    const blobs = new Map();
    await Promise.all(paths.map(async (p) => {
      const r = await this.get(p);
      if (!r.ok) throw new Error(`${decodeURIComponent(p.split("/").pop())}: ${(await r.text()).trim()}`);
      blobs.set(p, URL.createObjectURL(await r.blob()));
    }));
    this.sceneBlobs = [...(this.sceneBlobs || []), ...blobs.values()];
    return (url) => {
      const path = url.startsWith(location.origin) ? url.slice(location.origin.length) : url;
      return blobs.get(path) ?? url;
    };
  }

  close() {
    this.closedByUs = true;
    for (const u of this.sceneBlobs || []) URL.revokeObjectURL(u);
    this.unlisten?.();
    for (const p of this.gets.values()) p.reject(new Error("the widget was closed"));
    this.gets.clear();
    this.lost();
  }
}
