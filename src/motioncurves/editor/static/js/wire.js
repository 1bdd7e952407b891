// The WebSocket to the editor's server: JSON requests out, binary frames (JSON header + float64
// arrays) back. Requests carry an id; replies resolve the request's promise.

import { decodeFrame } from "./model.js";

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

  url() {
    const q = this.token ? `?token=${encodeURIComponent(this.token)}` : "";
    return `ws://${location.host}/ws${q}`;
  }

  connect() {
    const ws = new WebSocket(this.url());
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
