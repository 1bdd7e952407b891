// The WebSocket to the editor's server: JSON requests out, binary frames (JSON header + float64
// arrays) back. Requests carry an id; replies resolve the request's promise.
//
// The session's token never goes into a cookie (browsers send cookies to every port of a host):
// the page holds it and presents it itself, as "Authorization: Bearer <token>" on HTTP requests
// (wire.get) and as the WebSocket subprotocol "motioncurves.token.<token>" beside "motioncurves",
// the one the server selects. Another transport (a notebook widget) replaces this module.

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

export class Wire {
  constructor(token, handlers) {
    this.token = token;
    this.handlers = handlers;
    this.ws = null;
    this.nextId = 1;
    this.pending = new Map();
    this.connected = false;
    this.retry = 0;
    this.closedByUs = false;
  }

  url() { return `ws://${location.host}/ws`; }

  protocols() { return this.token ? ["motioncurves", `motioncurves.token.${this.token}`] : ["motioncurves"]; }

  // GET one of the server's resources (the document) with the token; a fetch Response.
  get(path) {
    const headers = this.token ? { Authorization: `Bearer ${this.token}` } : {};
    return fetch(path, { headers, credentials: "omit", cache: "no-store", referrerPolicy: "no-referrer" });
  }

  connect() {
    const ws = new WebSocket(this.url(), this.protocols());
    ws.binaryType = "arraybuffer";
    this.ws = ws;
    ws.onopen = () => { this.openedAt = performance.now(); this.connected = true; this.retry = 0; this.handlers.open?.(); };
    ws.onmessage = (ev) => {
      if (!(ev.data instanceof ArrayBuffer)) return;
      const received = performance.now();
      const msg = decodeFrame(ev.data);
      msg.received = received;
      const h = msg.header;
      if (h.type === "reply" && h.id != null && this.pending.has(h.id)) {
        const p = this.pending.get(h.id);
        this.pending.delete(h.id);
        p.resolve(msg);
        this.handlers.settled?.();
        return;
      }
      this.handlers.message?.(msg);
    };
    ws.onclose = () => {
      this.connected = false;
      for (const p of this.pending.values()) p.reject(new Error("connection lost"));
      this.pending.clear();
      this.handlers.settled?.();
      if (this.closedByUs) return;
      this.handlers.close?.();
      this.retry = Math.min(this.retry + 1, 10);
      setTimeout(() => this.connect(), 400 * this.retry);
    };
  }

  // Send a request; resolves with {header, data} (header.ok false: the server refused it).
  request(op, payload = {}) {
    if (!this.connected) return Promise.reject(new Error("not connected to the editor server"));
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.ws.send(JSON.stringify({ id, op, ...payload }));
    });
  }

  get busy() { return this.pending.size > 0; }
}
