// The editor: channels from the server, selection, the view, gestures, keyboard and commands.
// The server is the source of truth: every edit is a request; during a drag the editor predicts
// locally (moved keys and the segments they bound), sends previews, and shows the server's
// answer (recomputed automatic tangents included) as soon as it arrives.

import { Channel, defaultColor, constrainHandle, decodeFrame, KEY_COLS, patchedChannel } from "./model.js";
import { View, RULER_H, MARKER_BAND, GUTTER_W, PIVOT_NAMES } from "./view.js";
import { Renderer } from "./render.js";
import { Wire } from "./wire.js";
import { Timeline } from "./timeline.js";
import { Modal } from "./modal.js";
import { NAMES_W as DOPE_NAMES_W } from "./dopesheet.js";

const HIT_KEY = 8, HIT_CURVE = 6;
// a zoom gesture has settled when no step came for this long (ms): the curves are traced afresh
// (app.zoomSettleMs)
const ZOOM_SETTLE_MS = 140;
// How each edit names keys (as the server's ops.KEY_REFS): the page always sends stable key ids
const KEY_REFS = { move: "move", handle: "handle", keys: "keys", delete: "lists", interp: "lists", tangent: "lists",
  scale: "lists", set_keys: "lists", rotate: "lists", duplicate: "lists" };

// This tab's id (kept across reloads of the tab): the server keeps an undo history per tab
function tabId() {
  const key = "motioncurves.editor.tab";
  try {
    let id = sessionStorage.getItem(key);
    if (!id) { id = (crypto.randomUUID ? crypto.randomUUID() : String(Math.random()).slice(2)).slice(0, 36); sessionStorage.setItem(key, id); }
    return id;
  } catch { return String(Math.random()).slice(2, 18); }
}
const SMOOTH_MODES = new Set(["auto", "auto_clamped", "catmull_rom", "cardinal", "tcb", "monotone", "natural", "plateau", "flat"]);

// The page's own marks of its opening (performance.getEntriesByType("mark"), named "mc: ..."):
// benchmarks/bench_editor.py reports them.
export function mark(what) { try { performance.mark(`mc: ${what}`); } catch { /* no User Timing */ } }

export class App {
  // transport: the session token (the editor server's Wire), or a function making a transport
  // from the handlers below (the notebook widget's HostWire; the interface is wire.js's)
  constructor(canvas, transport) {
    this.canvas = canvas;
    this.view = new View();
    this.renderer = new Renderer(canvas, this);
    this.order = [];
    this.byName = new Map();
    this.tables = null;
    this.state = {};
    this.fps = 24; this.fpu = 1; this.timeUnit = "frame";
    this.sel = new Map();        // scalar channel name -> Set of key indices
    this.hsel = new Set();       // "name|i|side" selected handles
    this.activeKey = null;       // {name, i}
    this.activeChannel = null;
    this.live = new Set();       // channels being dragged (drawn outside the cached layer)
    this.layerVersion = 1;
    this.zoomSettleMs = ZOOM_SETTLE_MS;
    this.timeline = new Timeline(this);
    this.layout = "graph";
    this.dope = null;
    this.modal = new Modal(this);
    this.mouseXY = null;         // the pointer over the graph (canvas coordinates)
    this.cursorValue = 0;        // the 2-D cursor's value (its frame is the playhead): S's value pivot
    this.activeView = "graph";   // the view under the pointer: its hotkeys apply
    this.timeline.subscribe((what) => {
      // while playing, the views are drawn in the animation frame that chose the frame (the
      // timeline's tick), beside the frame counter's text: both show the same frame each time
      if (what === "playhead") { this.emit("playhead"); if (this.timeline.playing) this.drawNow(); else this.render(); }
      else if (what === "play") { this.emit("play"); this.render(); }
      else if (what === "range" || what === "markers") { this.savePrefs(); this.touch(); this.emit(what); }
    });
    // pivot: what S scales about in the graph ("bbox": the selected keys' bounding-box centre, as
    // Blender's default; "cursor": the 2-D cursor, the playhead in time); "." switches
    this.settings = { snap: true, normalize: false, velocity: false, acceleration: false, report: true, mayaNav: false,
      pivot: "bbox" };
    this.prefs = { hidden: new Set(), solo: new Set(), locked: new Set(), colors: {}, collapsed: new Set(), filter: "" };
    this.report = null;
    this.box = null;
    this.hover = null;
    this.gesture = null;
    this.clipboard = null;
    this.frozenDisp = null;
    this.spaceDown = false;
    this.forceSave = false;
    this.commitQueue = Promise.resolve();
    this.queued = 0;
    this.ready = false;
    this.openTime = null;
    this.listeners = [];
    this.stats = { frames: 0, previews: 0, previewMs: [], frameTimes: [] };
    this.log = [];               // committed requests, in order (tests replay them)
    this.doc = null;             // the document being fetched: a promise of {header, data}
    this.version = -1;           // the newest server state this page has applied
    this.chRev = new Map();      // per channel: the revision its model is of (never go back)
    this.orderRev = -1;
    this.tabId = tabId();
    this.history = { can_undo: false, can_redo: false, undo_label: null, redo_label: null };
    this.inbox = Promise.resolve();  // server messages, handled in order (a hello waits for its document)
    const handlers = {
      message: (m) => { this.inbox = this.inbox.then(() => this.onMessage(m)).catch((e) => this.emit("error", e.message || String(e))); },
      open: () => { this.emit("connection", true); this.probing = false; },
      close: () => { this.emit("connection", false); this.probeServer(); },
      settled: () => {},
    };
    this.wire = typeof transport === "function" ? transport(handlers) : new Wire(transport, handlers);
    this._raf = 0;
    this._vis = null;
    this._visKey = "";
  }

  on(fn) { this.listeners.push(fn); }
  emit(what, arg) { for (const fn of this.listeners) fn(what, arg); }

  // response: a fetch of /document already under way (the server's page starts it early), or null
  start(response = null) {
    this.doc = response ? this.documentOf(response) : this.fetchDocument();  // while the socket connects
    this.wire.connect();
    this.bindInput();
    new ResizeObserver(() => { this.resizeViews(); this.render(); }).observe(document.getElementById("views"));
    window.addEventListener("resize", () => { this.rect = null; });
    window.addEventListener("scroll", () => { this.rect = null; }, true);
    this.renderer.resize();
  }

  // -- messages ------------------------------------------------------------------------------
  // The document (every channel's draw model) comes over HTTP, in the same binary frame format.
  fetchDocument() { mark("document requested"); return this.documentOf(this.wire.get("/document")); }
  async documentOf(response) {
    const r = await response;
    if (!r.ok) throw new Error(`the editor server refused the document (${r.status})`);
    const buf = await r.arrayBuffer();
    mark("document received");
    const msg = decodeFrame(buf);
    msg.received = performance.now();
    return msg;
  }

  async onMessage(msg) {
    const h = msg.header;
    if (h.type === "hello" && h.document) {
      // a socket (re)connected: load the document it announces (fetched again if it changed)
      let doc = this.doc ? await this.doc.catch(() => null) : null;
      this.doc = null;
      // never older than the hello, nor than what this page has already applied (a reply that
      // arrived while the document was on its way)
      for (let tries = 0; tries < 5; tries++) {
        if (doc && doc.header.version >= h.version && doc.header.version >= this.version) break;
        doc = await this.fetchDocument();
      }
      // the page's layout is settled before the first frame (boot.js: the 3-D preview's space)
      if (!this.ready && this.beforeFirstFrame) {
        const settle = this.beforeFirstFrame;
        this.beforeFirstFrame = null;
        await settle(doc.header.state || h.state || {});
      }
      this.loadAll(doc, !this.ready);
    } else if (h.type === "reset") this.loadAll(msg, false);
    else if (h.type === "update") this.applyChanges(msg);
    else if (h.type === "state") this.setState(h.state);
    else if (h.type === "reply" && h.state) this.setState(h.state);
  }

  loadAll(msg, first) {
    const h = msg.header;
    const tLoad = performance.now();
    this.tables = h.tables;
    this.byName.clear();
    this.chRev.clear();
    for (const d of h.channels) { this.byName.set(d.name, new Channel(d, msg.data, this.tables)); this.chRev.set(d.name, h.version); }
    this.order = h.order;
    this.orderRev = h.version;
    this.sel.clear(); this.hsel.clear(); this.activeKey = null;
    this.setState(h.state);
    this.loadPrefs();
    this.touch();
    this.timeline.clipChanged(null);
    if (first) {
      this.frameAll();
      this.timeline.frame = this.keyRange() ? Math.round(this.keyRange()[0]) : 0;
    }
    if (first) mark("models built");
    const tEmit0 = performance.now();
    this.emit("channels");
    const tEmit1 = performance.now();
    if (first) mark("panels built");
    if (!first) this.refreshReport();
    if (first) {
      // the first full frame marks the editor as open
      const tBuilt = performance.now();
      requestAnimationFrame(() => {
        const t0 = performance.now();
        this.renderer.draw();
        this.ready = true;
        this.openTime = performance.now();
        mark("first frame");
        this.timings = { hello: msg.received, decoded: tLoad, ui: tEmit1 - tEmit0, built: tBuilt, drawStart: t0, drawn: this.openTime };
        this.emit("ready");
        // the motion report is computed after the first frame (it is not needed to start)
        this.refreshReportSoon(50);
      });
    } else this.render();
  }

  setState(s) {
    if (!s) return;
    if (Number.isFinite(s.version)) this.version = Math.max(this.version, s.version);
    const firstState = !this.state.file;
    this.state = s;
    this.fps = s.fps;
    this.timeUnit = s.time_unit;
    this.fpu = s.time_unit === "second" ? s.fps : 1;
    if (s.disk === "ok") this.forceSave = false;
    if (s.markers) this.timeline.setMarkers(s.markers);
    // undo is per tab: this tab's own history
    this.history = (s.history && s.history[this.tabId]) || { can_undo: false, can_redo: false, undo_label: null, redo_label: null };
    this.emit("state", firstState);
  }

  // Channels from a reply or from another tab's edit. Each frame says which revision its models
  // are of (rev): a model older than the one shown is ignored (frames may arrive out of order).
  // The selection follows the keys by their ids (another tab's insert or delete shifts indices).
  applyChanges(msg) {
    const h = msg.header;
    const rev = Number.isFinite(h.rev) ? h.rev : null;
    const fresh = (n) => rev === null || !(this.chRev.get(n) > rev);
    const applied = [];
    for (const d of h.channels || []) {
      if (!fresh(d.name)) continue;
      const old = this.byName.get(d.name);
      const ch = new Channel(d, msg.data, this.tables);
      this.byName.set(d.name, ch);
      if (rev !== null) this.chRev.set(d.name, rev);
      if (old) this.remapSelection(d.name, old, ch);
      applied.push(d.name);
    }
    for (const n of h.removed || []) {
      if (!fresh(n)) continue;
      if (rev !== null) this.chRev.set(n, rev);
      this.byName.delete(n); this.sel.delete(n);
      for (const k of [...this.hsel]) if (k.startsWith(n + "|")) this.hsel.delete(k);
    }
    if (h.order && (rev === null || rev >= this.orderRev)) { this.order = h.order; if (rev !== null) this.orderRev = rev; }
    else for (const d of h.channels || []) if (this.byName.has(d.name) && !this.order.includes(d.name)) this.order.push(d.name);
    if (h.select) this.setSelection(h.select);
    // drop selections of keys that no longer exist
    for (const [n, s] of this.sel) {
      const ch = this.byName.get(n);
      if (!ch) { this.sel.delete(n); continue; }
      for (const i of s) if (i >= ch.nkeys) s.delete(i);
    }
    if (this.activeKey && (!this.byName.get(this.activeKey.name) || this.activeKey.i >= this.byName.get(this.activeKey.name).nkeys)) this.activeKey = null;
    if (h.state) this.setState(h.state);
    this.touch();
    this.timeline.clipChanged([...(h.channels || []).map((d) => d.name), ...(h.removed || [])]);
    this.emit("channels");
  }

  // the same keys selected in a channel's new model (matched by id)
  remapSelection(name, old, ch) {
    const map = (i) => (i < old.nkeys ? ch.indexOf(old.id(i)) : -1);
    const s = this.sel.get(name);
    if (s && s.size) {
      const ns = new Set();
      for (const i of s) { const j = map(i); if (j >= 0) ns.add(j); }
      this.sel.set(name, ns);
    }
    if (this.activeKey && this.activeKey.name === name) {
      const j = map(this.activeKey.i);
      this.activeKey = j >= 0 ? { name, i: j } : null;
    }
    for (const k of [...this.hsel]) {
      const [n, i, side] = k.split("|");
      if (n !== name) continue;
      this.hsel.delete(k);
      const j = map(Number(i));
      if (j >= 0) this.hsel.add(`${n}|${j}|${side}`);
    }
  }

  // An edit that names keys by index (as the page holds them) naming them by stable id instead,
  // with the revision it was made on: the server applies it to those keys whatever other tabs
  // did meanwhile, or refuses it.
  withIds(edit) {
    if (!edit || typeof edit !== "object" || edit.by === "id" || !KEY_REFS[edit.type]) return edit;
    const idOf = (name, i) => {
      const ch = this.byName.get(name);
      if (!ch || !(i >= 0 && i < ch.nkeys)) throw new Error(`${name}: that key is gone`);
      return ch.id(i);
    };
    const out = { ...edit, by: "id" };
    const kind = KEY_REFS[edit.type];
    if (kind === "move") {
      out.channels = {};
      for (const [n, m] of Object.entries(edit.channels)) {
        const { idx, ...rest } = m;
        out.channels[n] = { ...rest, ids: idx.map((i) => idOf(n, i)) };
      }
    } else if (kind === "handle") {
      delete out.key;
      out.key_id = idOf(edit.channel, edit.key);
    } else if (kind === "keys") {
      delete out.keys;
      out.key_ids = {};
      for (const [i, d] of Object.entries(edit.keys)) out.key_ids[idOf(edit.channel, Number(i))] = d;
    } else {
      out.channels = {};
      for (const [n, idx] of Object.entries(edit.channels)) out.channels[n] = idx.map((i) => idOf(n, i));
    }
    return out;
  }

  // After the socket closed: is the server there, and does it still know this tab's token? A
  // restarted server has a new token (and a new URL): this tab can never reconnect.
  async probeServer() {
    if (this.probing || this.restarted) return;
    this.probing = true;
    try {
      while (!this.wire.connected && !this.restarted) {
        let status = 0;
        try { status = (await this.wire.get("/token-check")).status; } catch { status = 0; }
        if (status === 401 || status === 403) {
          this.restarted = true;
          this.wire.closedByUs = true;
          this.emit("restarted");
          break;
        }
        await new Promise((r) => setTimeout(r, 1000));
      }
    } finally { this.probing = false; }
  }

  // -- channels and display ---------------------------------------------------------------------
  channel(name) { return this.byName.get(name); }
  channels() { return this.order.map((n) => this.byName.get(n)).filter(Boolean); }
  colorOf(name) { return this.prefs.colors[name] || defaultColor(name); }
  isLocked(name) { return this.prefs.locked.has(name) || this.prefs.locked.has(groupKey(name)); }
  isHidden(name) { return this.prefs.hidden.has(name) || this.prefs.hidden.has(groupKey(name)); }
  matchesFilter(ch) {
    const f = this.prefs.filter.trim().toLowerCase();
    return !f || ch.name.toLowerCase().includes(f);
  }
  visibleChannels() {
    const key = `${this.layerVersion}|${this.order.length}`;
    if (this._visKey !== key || !this._vis) {
      const solo = this.prefs.solo;
      this._vis = this.channels().filter((ch) => this.matchesFilter(ch) && !this.isHidden(ch.name)
        && (!solo.size || solo.has(ch.name) || solo.has(groupKey(ch.name)))).map((ch) => ch.name);
      this._visKey = key;
    }
    return this._vis.map((n) => this.byName.get(n)).filter(Boolean);
  }
  editableVisible(ch) { return ch.editable && !this.isLocked(ch.name); }

  // value -> display value: identity, or (normalised view) scaled into -1..1
  disp(ch) {
    if (!this.settings.normalize) return { scale: 1, offset: 0 };
    if (this.frozenDisp && this.frozenDisp.has(ch.name)) return this.frozenDisp.get(ch.name);
    return normOf(ch);
  }

  keyRange() {
    let lo = Infinity, hi = -Infinity;
    for (const ch of this.byName.values()) {
      if (!ch.nkeys) continue;
      lo = Math.min(lo, ch.t(0) * this.fpu);
      hi = Math.max(hi, ch.t(ch.nkeys - 1) * this.fpu);
    }
    return lo <= hi ? [lo, hi] : null;
  }

  timeLabel() { return `${this.fps.toFixed(Number.isInteger(this.fps) ? 0 : 2)} fps`; }

  focusChannels(max) {
    const vis = this.visibleChannels();
    const withSel = vis.filter((c) => this.hasSelection(c.name));
    if (withSel.length) return withSel.slice(0, max);
    if (this.activeChannel) { const c = this.byName.get(this.activeChannel); if (c && vis.includes(c)) return [c]; }
    return vis.length <= max ? vis : [];
  }

  // -- selection ---------------------------------------------------------------------------------
  selectionOf(name) { return this.sel.get(name); }
  hasSelection(name) { const s = this.sel.get(name); return !!(s && s.size); }
  isHandleSelected(name, i, side) { return this.hsel.has(`${name}|${i}|${side}`); }
  selectionCount() { let n = 0; for (const s of this.sel.values()) n += s.size; return n; }
  selectedItems(editableOnly = true) {
    const out = {};
    for (const [name, s] of this.sel) {
      if (!s.size) continue;
      const ch = this.byName.get(name);
      if (!ch || (editableOnly && !this.editableVisible(ch))) continue;
      out[name] = [...s].sort((a, b) => a - b);
    }
    return out;
  }
  setSelection(obj) {
    this.sel.clear(); this.hsel.clear();
    for (const [n, idx] of Object.entries(obj || {})) if (idx.length) this.sel.set(n, new Set(idx));
    const first = Object.entries(obj || {}).find(([, idx]) => idx.length);
    this.activeKey = first ? { name: first[0], i: first[1][first[1].length - 1] } : null;
    if (first) this.activeChannel = first[0];
    this.selectionChanged();
  }
  clearSelection() { this.sel.clear(); this.hsel.clear(); this.activeKey = null; this.selectionChanged(); }
  selectKey(name, i, mode) {
    let s = this.sel.get(name);
    if (mode === "set") { this.sel.clear(); this.hsel.clear(); s = null; }
    if (!s) { s = new Set(); this.sel.set(name, s); }
    if (mode === "toggle" && s.has(i)) { s.delete(i); if (this.activeKey && this.activeKey.name === name && this.activeKey.i === i) this.activeKey = null; }
    else { s.add(i); this.activeKey = { name, i }; }
    this.activeChannel = name;
    this.selectionChanged();
  }
  selectAll() {
    this.sel.clear();
    for (const ch of this.visibleChannels()) {
      if (!this.editableVisible(ch) || !ch.nkeys) continue;
      const s = new Set(); for (let i = 0; i < ch.nkeys; i++) s.add(i);
      this.sel.set(ch.name, s);
    }
    this.selectionChanged();
  }
  invertSelection() {
    for (const ch of this.visibleChannels()) {
      if (!this.editableVisible(ch)) continue;
      const old = this.sel.get(ch.name) || new Set(), s = new Set();
      for (let i = 0; i < ch.nkeys; i++) if (!old.has(i)) s.add(i);
      this.sel.set(ch.name, s);
    }
    this.hsel.clear();
    this.selectionChanged();
  }
  selectionChanged() { this.touch(); this.emit("selection"); }

  // -- views: the graph, the dope sheet, or both (split) -------------------------------------------
  setLayout(mode) {
    if (!["graph", "dope", "split"].includes(mode)) return;
    // the frames in view, between the graph's value labels (or the dope sheet's names) and the right
    const before = this.view.w > 0 ? [this.view.xf(this.timeLeft()), this.view.xf(this.view.w)] : null;
    const snap = this.view.snapshot();
    this.layout = mode;
    document.getElementById("views").dataset.layout = mode;
    if (mode === "graph") this.activeView = "graph";
    if (mode === "dope") this.activeView = "dope";
    this.resizeViews();
    // the new layout shows the same frames in its own drawing area (unless the resize framed the
    // whole clip anew): no key the graph showed hides under the dope sheet's names, and back
    const same = ["fx0", "sx"].every((k) => this.view[k] === snap[k]);
    if (before && same && this.view.w > this.timeLeft() && before[1] > before[0]) {
      const L = this.timeLeft();
      this.view.sx = (this.view.w - L) / (before[1] - before[0]);
      this.view.fx0 = before[0] - L / this.view.sx;
    }
    this.savePrefs();
    this.touch();
    this.emit("layout", mode);
  }
  get graphShown() { return this.layout !== "dope"; }
  // where the time axis's drawing area starts: right of the dope sheet's names when it is shown
  // (the split's graph shares its time axis), else right of the graph's value labels
  timeLeft() { return this.layout === "graph" ? GUTTER_W : DOPE_NAMES_W; }
  // the graph's share of the height in the split layout (percent)
  setSplit(pct, save = true) {
    this.split = Math.min(85, Math.max(15, pct));
    document.getElementById("views").style.setProperty("--split", `${this.split}%`);
    this.resizeViews();
    if (save) this.savePrefs();
    this.render();
  }
  readOnlyReason(ch) { return readOnlyReason(ch); }
  resizeViews() {
    const w0 = this.view.w, h0 = this.view.h;
    this.renderer.resize();
    if (this.dope) this.dope.resize();
    // with the graph hidden its width follows the dope sheet's (they share the time axis)
    if (!this.graphShown && this.dope) this.view.w = this.dope.w;
    this.rect = null;
    // the graph gained or lost room (the 3-D view opened beside it, the window changed): while
    // the user has not moved the view, it shows the whole clip again
    if ((this.view.w !== w0 || this.view.h !== h0) && !this.view.moved && this.byName.size) this.frameAll();
  }

  // -- rendering ---------------------------------------------------------------------------------
  touch() { this.layerVersion++; this.render(); }
  render() {
    if (this._raf) return;
    this._raf = requestAnimationFrame((ts) => { this._raf = 0; this.drawViews(ts); });
  }

  // draw now (within an animation frame's callback: playback's tick), instead of at the next one
  drawNow() {
    if (this._raf) { cancelAnimationFrame(this._raf); this._raf = 0; }
    this.drawViews(performance.now());
  }

  drawViews(ts) {
    const t0 = performance.now();
    if (this.graphShown) this.renderer.draw();
    if (this.dope && this.layout !== "graph") this.dope.draw();
    if (this.gesture && this.gesture.measure) this.stats.frameTimes.push({ ts, ms: performance.now() - t0 });
    this.stats.frames++;
    this.emit("frame");
  }

  // Home: the whole clip at the views' current size (measured now, not at the last observed resize)
  frameAll() {
    this.renderer.resize();
    if (this.dope) this.dope.resize();
    if (!this.graphShown && this.dope) this.view.w = this.dope.w;
    this.frameKeys(this.visibleChannels(), null);
    this.view.moved = false;
  }
  frameSelected() {
    const items = this.selectedItems(false);
    if (!Object.keys(items).length) { this.frameAll(); return; }
    this.frameKeys(Object.keys(items).map((n) => this.byName.get(n)).filter(Boolean), items);
    this.view.moved = true;
  }
  frameKeys(chs, items) {
    let f0 = Infinity, f1 = -Infinity, v0 = Infinity, v1 = -Infinity;
    for (const ch of chs) {
      const d = this.disp(ch);
      const idx = items ? items[ch.name] : null;
      const n = idx ? idx.length : ch.nkeys;
      for (let k = 0; k < n; k++) {
        const i = idx ? idx[k] : k;
        const f = ch.t(i) * this.fpu;
        f0 = Math.min(f0, f); f1 = Math.max(f1, f);
        for (const val of [ch.v(i), ch.vin(i)]) {
          const y = (val - d.offset) * d.scale;
          v0 = Math.min(v0, y); v1 = Math.max(v1, y);
        }
      }
      if (!items && ch.range) {
        v0 = Math.min(v0, (ch.range[0] - d.offset) * d.scale);
        v1 = Math.max(v1, (ch.range[1] - d.offset) * d.scale);
      }
      if (!items && ch.kind !== "keys") {
        f0 = Math.min(f0, ch.ends.t0 * this.fpu); f1 = Math.max(f1, ch.ends.t1 * this.fpu);
      }
    }
    if (!Number.isFinite(f0)) { f0 = 0; f1 = 100; v0 = -1; v1 = 1; }
    // the dope sheet's names cover its left: frame the keys right of them when it is shown
    const left = this.layout === "graph" ? undefined : DOPE_NAMES_W + 24;
    this.view.fit(f0, f1, v0, v1, left);
    this.touch();
  }

  // -- coordinates ---------------------------------------------------------------------------------
  affine(ch) { return this.renderer.affine(ch); }
  keyXY(ch, i) {
    const [ax, bx, ay, by] = this.affine(ch);
    return [ax * ch.t(i) + bx, ay * ch.v(i) + by];
  }
  handleXY(ch, i, side) {
    const [ax, bx, ay, by] = this.affine(ch);
    const [dt, dv] = side === "in" ? ch.hin(i) : ch.hout(i);
    const v0 = side === "in" ? ch.vin(i) : ch.v(i);
    return [ax * (ch.t(i) + dt) + bx, ay * (v0 + dv) + by];
  }
  snapFrame(f, invert = false) { return (this.settings.snap !== invert) ? Math.round(f) : f; }

  // -- hit testing ---------------------------------------------------------------------------------
  hitTest(x, y) {
    let best = null, bestD = HIT_KEY + 1;
    const vis = this.visibleChannels();
    for (const ch of vis) {
      if (this.isLocked(ch.name)) continue;
      const [ax, bx, ay, by] = this.affine(ch);
      const tL = (x - HIT_KEY - bx) / ax, tR = (x + HIT_KEY - bx) / ax;
      const i0 = ch.keyIndexNear(tL), i1 = Math.min(ch.keyIndexNear(tR) + 1, ch.nkeys);
      for (let i = i0; i < i1; i++) {
        const kx = ax * ch.t(i) + bx, ky = ay * ch.v(i) + by;
        const d = Math.hypot(kx - x, ky - y);
        if (d < bestD || (d === bestD && best && best.kind !== "key")) { bestD = d; best = { kind: "key", name: ch.name, i }; }
      }
      const s = this.sel.get(ch.name);
      const keysInView = ch.keyIndexNear((this.view.w - bx) / ax) - ch.keyIndexNear(-bx / ax);
      if (ch.editable && s && s.size && s.size < 2000 && keysInView <= this.view.w / 5) {
        for (const i of s) {
          for (const side of ["in", "out"]) {
            if (side === "in" ? !ch.hasInHandle(i) : !ch.hasOutHandle(i)) continue;
            const [hx, hy] = this.handleXY(ch, i, side);
            const d = Math.hypot(hx - x, hy - y);
            if (d + 0.5 < bestD) { bestD = d; best = { kind: "handle", name: ch.name, i, side }; }
          }
        }
      }
    }
    if (best) return best;
    // a curve under the cursor
    let bestC = null, bestCD = HIT_CURVE + 1;
    for (const ch of vis) {
      if (this.isLocked(ch.name)) continue;
      const [ax, bx, ay, by] = this.affine(ch);
      const t = (x - bx) / ax;
      const val = ch.evaluate(t);
      if (!Number.isFinite(val)) continue;
      const d = Math.abs(ay * val + by - y);
      if (d < bestCD) { bestCD = d; bestC = { kind: "curve", name: ch.name, t }; }
    }
    return bestC;
  }

  // -- input -----------------------------------------------------------------------------------
  bindInput() {
    const c = this.canvas;
    c.addEventListener("pointerdown", (e) => this.onDown(e));
    c.addEventListener("pointermove", (e) => this.onMove(e));
    c.addEventListener("pointerup", (e) => this.onUp(e));
    c.addEventListener("pointercancel", () => this.cancelGesture());
    // the status bar's cursor readout (frame, value under the pointer) is the graph's: cleared
    // when the pointer leaves it (it kept the last position's numbers, read as current)
    c.addEventListener("pointerleave", () => this.emit("cursor", null));
    c.addEventListener("wheel", (e) => this.onWheel(e), { passive: false });
    c.addEventListener("contextmenu", (e) => {
      e.preventDefault();
      // not after a right click that cancelled a transform or a drag, nor for the 2-D cursor
      const cancelled = performance.now() - (this.rightCancelAt || -1e9) < 600;
      if (!this.gesture && !e.shiftKey && !this.modal.active && !cancelled) this.emit("contextmenu", e);
    });
    c.addEventListener("auxclick", (e) => e.preventDefault());
    c.addEventListener("dblclick", (e) => {
      const [x, y] = this.pos(e, true);
      const m = this.markerHit(x, y);
      if (m) this.emit("renamemarker", m);
    });
    window.addEventListener("keydown", (e) => this.onKey(e));
    // while a modal transform runs the pointer anywhere moves it, a left click confirms and a
    // right click cancels (captured before the views see them)
    window.addEventListener("pointermove", (e) => {
      if (!this.modal.active) return;
      const r = this.canvasRect();
      this.modal.move(e.clientX - r.left, e.clientY - r.top, e);
    }, true);
    window.addEventListener("pointerdown", (e) => {
      if (!this.modal.active) return;
      e.preventDefault(); e.stopPropagation();
      if (e.button === 2) { this.rightCancelAt = performance.now(); this.modal.cancel(); } else if (e.button === 0) this.modal.confirm();
    }, true);
    window.addEventListener("contextmenu", (e) => { if (this.modal.active || this.gesture) e.preventDefault(); }, true);
    // a right click while the left button drags cancels the drag (chorded buttons give no second
    // pointerdown: mousedown and the pointer's button state tell)
    window.addEventListener("mousedown", (e) => {
      if (e.button === 2 && this.gesture && !this.gesture.modal && !this.gesture.maya) {
        e.preventDefault(); this.rightCancelAt = performance.now(); this.cancelGesture(); this.emit("status", "Cancelled");
      }
    }, true);
    window.addEventListener("keyup", (e) => {
      if (e.code !== "Space") return;
      const tag = (e.target && e.target.tagName) || "";
      const typing = tag === "INPUT" || tag === "SELECT" || tag === "TEXTAREA";
      if (this.spaceDown && !this.spaceUsed && !typing && !this.gesture) this.timeline.toggle();
      this.spaceDown = false;
      this.updateCursor();
    });
    window.addEventListener("blur", () => { this.spaceDown = false; });
  }

  // the canvas's position: read afresh when a gesture starts, cached while it goes on (reading
  // it after DOM changes forces a layout, which would cost every pointer move)
  canvasRect(fresh = false) {
    const now = performance.now();
    if (fresh || !this.rect || (!this.gesture && now - this.rectAt > 250)) {
      this.rect = this.canvas.getBoundingClientRect();
      this.rectAt = now;
    }
    return this.rect;
  }
  pos(e, fresh = false) { const r = this.canvasRect(fresh); return [e.clientX - r.left, e.clientY - r.top]; }

  onDown(e) {
    this.canvas.focus();
    this.emit("closemenus");
    if (this.modal.active) return;
    if (this.gesture) { if (e.button === 2) this.cancelGesture(); return; }
    const [x, y] = this.pos(e, true);
    if (e.button === 2 && e.shiftKey) {
      // Shift+right click places the 2-D cursor: the playhead there, and S's value pivot
      e.preventDefault();
      this.setPlayhead(this.snapFrame(this.view.xf(x)));
      this.cursorValue = this.view.yv(y);
      this.render();
      return;
    }
    if (this.settings.mayaNav && e.altKey && (e.button === 1 || e.button === 2 || e.button === 0)) {
      // Maya's navigation: Alt+middle (or left) drag tracks, Alt+right drag dollies (zooms)
      e.preventDefault();
      this.canvas.setPointerCapture(e.pointerId);
      this.gesture = e.button === 2 ? { type: "zoom", x0: x, y0: y, x, y, view: this.view.snapshot(), maya: true, axis: e.shiftKey }
        : { type: "pan", x, y, maya: true };
      this.updateCursor();
      return;
    }
    if (e.button === 1 || (e.button === 0 && this.spaceDown)) {
      e.preventDefault();
      if (this.spaceDown) this.spaceUsed = true;
      this.canvas.setPointerCapture(e.pointerId);
      this.gesture = e.ctrlKey ? { type: "zoom", x0: x, y0: y, x, y, view: this.view.snapshot() } : { type: "pan", x, y };
      this.updateCursor();
      return;
    }
    if (e.button !== 0) return;
    this.canvas.setPointerCapture(e.pointerId);
    if (this.rangePick || (y < RULER_H && (e.ctrlKey || e.altKey || e.metaKey))) {
      // the preview range: Ctrl/Alt-drag on the ruler, or a drag anywhere after P
      const f = Math.round(this.view.xf(x));
      this.rangePick = false;
      this.gesture = { type: "range", f0: f, f1: f, old: this.timeline.preview };
      this.timeline.setPreview(f, f);
      return;
    }
    if (y < RULER_H) {
      this.gesture = { type: "scrub" };
      this.setPlayhead(this.snapFrame(this.view.xf(x)));
      return;
    }
    const mk = this.markerHit(x, y);
    if (mk) {
      this.gesture = { type: "marker", marker: mk, x0: x, moved: false, frame: mk.frame };
      return;
    }
    if (e.ctrlKey || e.metaKey) { this.insertAtCursor(x, y, e); return; }
    const hit = this.hitTest(x, y);
    if (hit && hit.kind === "handle") {
      this.hsel.clear();
      this.hsel.add(`${hit.name}|${hit.i}|${hit.side}`);
      this.activeKey = { name: hit.name, i: hit.i };
      this.selectionChanged();
      this.startHandleDrag(hit, x, y);
      return;
    }
    if (hit && hit.kind === "key" && !this.byName.get(hit.name).editable) {
      this.emit("status", readOnlyReason(this.byName.get(hit.name)));
      this.selectKey(hit.name, hit.i, e.shiftKey ? "add" : "set");
      this.gesture = { type: "curve-click" };
      return;
    }
    if (hit && hit.kind === "key") {
      const s = this.sel.get(hit.name);
      const was = !!(s && s.has(hit.i));
      if (e.shiftKey) {
        if (was) { this.gesture = { type: "click-toggle", hit, x0: x, y0: y }; return; }
        this.selectKey(hit.name, hit.i, "add");
      } else if (!was) this.selectKey(hit.name, hit.i, "set");
      else {
        // a selected key: a drag moves the whole selection, a plain click selects only it
        this.activeKey = { name: hit.name, i: hit.i }; this.hsel.clear(); this.selectionChanged();
        this.gesture = { type: "click-toggle", hit, x0: x, y0: y, mode: "set" };
        return;
      }
      this.startKeyDrag(hit, x, y);
      return;
    }
    if (hit && hit.kind === "curve") {
      const ch = this.byName.get(hit.name);
      if (!e.shiftKey) { this.sel.clear(); this.hsel.clear(); }
      if (ch.editable) {
        const s = this.sel.get(hit.name) || new Set();
        for (let i = 0; i < ch.nkeys; i++) s.add(i);
        this.sel.set(hit.name, s);
      }
      this.activeChannel = hit.name;
      this.activeKey = null;
      this.selectionChanged();
      this.gesture = { type: "curve-click" };
      return;
    }
    this.gesture = { type: "box", x0: x, y0: y, mode: e.shiftKey ? "add" : (e.altKey ? "remove" : "set") };
    this.box = { x0: x, y0: y, x1: x, y1: y };
  }

  onMove(e) {
    const [x, y] = this.pos(e);
    this.mouseXY = [x, y];
    this.activeView = "graph";
    if (this.modal.active) return;
    const g = this.gesture;
    if (g && !g.modal && !g.maya && (e.buttons & 2) && g.type !== "pan" && g.type !== "zoom") { this.rightCancelAt = performance.now(); this.cancelGesture(); this.emit("status", "Cancelled"); return; }
    this.emit("cursor", [this.view.xf(x), this.view.yv(y)]);
    if (!g) {
      const hit = y > RULER_H ? this.hitTest(x, y) : null;
      const hov = hit && hit.kind !== "curve" ? hit : null;
      if (JSON.stringify(hov) !== JSON.stringify(this.hover)) { this.hover = hov; this.render(); }
      this.canvas.style.cursor = this.spaceDown ? "grab" : (y < RULER_H ? "ew-resize" : (hov ? "pointer" : "default"));
      return;
    }
    if (g.type === "pan") {
      // by whole device pixels (the layer is then moved, not redrawn); the rest is kept for later
      const d = this.renderer.dpr, qx = Math.round((x - g.x) * d) / d, qy = Math.round((y - g.y) * d) / d;
      this.view.pan(qx, qy); g.x += qx; g.y += qy; this.render();
    }
    else if (g.type === "zoom" && g.maya) {
      // Alt+right drag: right or up zooms in, both axes together (Shift: the axis dragged along)
      this.view.restore(g.view);
      const d = (x - g.x0) - (y - g.y0);
      let kx = Math.exp(d * 0.006), ky = kx;
      if (g.axis) { if (Math.abs(x - g.x0) >= Math.abs(y - g.y0)) ky = 1; else kx = 1; }
      this.view.zoomAt(g.x0, g.y0, kx, ky);
      this.zooming();
      this.render();
    } else if (g.type === "zoom") {
      this.view.restore(g.view);
      this.view.zoomAt(g.x0, g.y0, Math.exp((x - g.x0) * 0.01), Math.exp(-(y - g.y0) * 0.01));
      this.zooming();
      this.render();
    } else if (g.type === "scrub") this.setPlayhead(this.snapFrame(this.view.xf(x)));
    else if (g.type === "range") { g.f1 = Math.round(this.view.xf(x)); this.timeline.setPreview(g.f0, g.f1); }
    else if (g.type === "marker") {
      if (!g.moved && Math.abs(x - g.x0) < 3) return;
      g.moved = true;
      g.frame = Math.round(g.marker.frame + (x - g.x0) / this.view.sx);
      this.render();
    }
    else if (g.type === "box") { this.box.x1 = x; this.box.y1 = y; this.render(); }
    else if (g.type === "keys") this.moveKeyDrag(g, x, y, e);
    else if (g.type === "handle") this.moveHandleDrag(g, x, y, e);
    else if (g.type === "click-toggle" && Math.hypot(x - g.x0, y - g.y0) > 3) {
      this.startKeyDrag(g.hit, g.x0, g.y0);
      this.moveKeyDrag(this.gesture, x, y, e);
    }
  }

  onUp(e) {
    const g = this.gesture;
    if (!g || g.modal) return;
    try { this.canvas.releasePointerCapture(e.pointerId); } catch { /* already released */ }
    if (g.type === "keys") { this.endKeyDrag(g); return; }
    if (g.type === "handle") { this.endHandleDrag(g); return; }
    this.gesture = null;
    if (g.type === "box") { this.finishBox(g); this.box = null; this.render(); }
    if (g.type === "range") {
      if (g.f1 === g.f0) { this.timeline.setPreview(g.old ? g.old[0] : null, g.old ? g.old[1] : null); this.emit("status", "Preview range unchanged (drag across frames to set it)"); }
      else this.emit("status", `Preview range ${this.timeline.preview[0]}–${this.timeline.preview[1]}`);
    }
    if (g.type === "marker") {
      if (g.moved && g.frame !== g.marker.frame) this.moveMarker(g.marker, g.frame);
      else if (!g.moved) this.setPlayhead(g.marker.frame);
      this.render();
    }
    if (g.type === "click-toggle") this.selectKey(g.hit.name, g.hit.i, g.mode || "toggle");
    this.updateCursor();
  }

  updateCursor() { this.canvas.style.cursor = this.spaceDown || (this.gesture && this.gesture.type === "pan") ? "grabbing" : "default"; }

  // the wheel zooms about the pointer: Shift+wheel time only, Ctrl+wheel values only (with
  // Shift the browser reports the wheel as horizontal: deltaX)
  onWheel(e) {
    e.preventDefault();
    if (this.modal.active) return;
    const [x, y] = this.pos(e, true);
    const delta = e.deltaY || e.deltaX;
    const k = Math.exp(-delta * (e.deltaMode === 1 ? 0.05 : 0.0015));
    const kx = e.ctrlKey || e.metaKey ? 1 : k, ky = e.shiftKey ? 1 : k;
    this.view.zoomAt(x, y, kx, ky);
    this.zooming();
    this.render();
  }

  // A zoom gesture is under way (the wheel turning, a zoom drag): the graph shows its last full
  // picture scaled to the new view until the gesture settles (ZOOM_SETTLE_MS without a step, or
  // the picture scaled too far: render.js), then traces the curves afresh.
  zooming() {
    clearTimeout(this._zoomTimer);
    this._zoomTimer = setTimeout(() => { this._zoomTimer = 0; this.render(); }, this.zoomSettleMs);
  }
  get zoomingNow() { return !!this._zoomTimer; }

  finishBox(g) {
    const b = this.box;
    const moved = Math.abs(b.x1 - b.x0) > 2 || Math.abs(b.y1 - b.y0) > 2;
    if (!moved) { if (g.mode === "set") this.clearSelection(); return; }
    const x0 = Math.min(b.x0, b.x1), x1 = Math.max(b.x0, b.x1), y0 = Math.min(b.y0, b.y1), y1 = Math.max(b.y0, b.y1);
    if (g.mode === "set") { this.sel.clear(); this.hsel.clear(); this.activeKey = null; }
    for (const ch of this.visibleChannels()) {
      if (this.isLocked(ch.name) || !ch.editable) continue;
      const [ax, bx, ay, by] = this.affine(ch);
      const i0 = ch.keyIndexNear((x0 - bx) / ax), i1 = ch.keyIndexNear((x1 - bx) / ax + 1e-12);
      let s = this.sel.get(ch.name);
      for (let i = i0; i < Math.min(i1 + 1, ch.nkeys); i++) {
        const kx = ax * ch.t(i) + bx, ky = ay * ch.v(i) + by;
        if (kx < x0 || kx > x1 || ky < y0 || ky > y1) continue;
        if (!s) { s = new Set(); this.sel.set(ch.name, s); }
        if (g.mode === "remove") s.delete(i); else { s.add(i); this.activeKey = this.activeKey || { name: ch.name, i }; }
      }
    }
    this.selectionChanged();
  }

  get playhead() { return this.timeline.frame; }
  setPlayhead(f) { this.timeline.setFrame(f); }

  // -- key drags ----------------------------------------------------------------------------------
  startKeyDrag(hit, x, y) {
    const items = this.selectedItems(true);
    if (!Object.keys(items).length || !items[hit.name]) { this.gesture = null; return; }
    const chans = {};
    let lo = -Infinity, hi = Infinity;
    for (const [name, idx] of Object.entries(items)) {
      const ch = this.byName.get(name);
      // the keys by id from the start: other tabs' edits may shift indices during the drag
      chans[name] = { idx, ids: idx.map((i) => ch.id(i)), base: ch, t: idx.map((i) => ch.t(i)), v: idx.map((i) => ch.v(i)) };
      const set = new Set(idx);
      for (const i of idx) {
        if (i > 0 && !set.has(i - 1)) lo = Math.max(lo, ch.t(i - 1) - ch.t(i));
        if (i < ch.nkeys - 1 && !set.has(i + 1)) hi = Math.min(hi, ch.t(i + 1) - ch.t(i));
      }
    }
    const anchor = this.byName.get(hit.name);
    this.frozenDisp = new Map();
    for (const name of Object.keys(chans)) this.frozenDisp.set(name, this.disp(this.byName.get(name)));
    for (const ch of this.visibleChannels()) if (!this.frozenDisp.has(ch.name)) this.frozenDisp.set(ch.name, this.disp(ch));
    // a big selection is predicted locally only (the server recomputes it once, on release)
    const nkeys = Object.values(items).reduce((a, idx) => a + idx.length, 0);
    this.gesture = {
      type: "keys", x0: x, y0: y, chans, lo, hi, measure: true, rev: this.version,
      previews: Object.keys(items).length <= 8 && nkeys <= 5000,
      anchorFrame: anchor.t(hit.i) * this.fpu, moved: false, targets: null,
      server: {}, inflight: false, dirty: false,
    };
    this.live = new Set(Object.keys(chans));
    // every key of every channel moves: the curves translate rigidly (drawn once, then shifted)
    const g = this.gesture;
    g.rigid = Object.keys(chans).length > 2 && Object.values(chans).every((c) => c.idx.length === c.base.nkeys);
    if (g.rigid) {
      const vis = new Set(this.visibleChannels().map((c) => c.name));
      this.renderer.prepareRigid(g, Object.keys(chans).filter((n) => vis.has(n)).map((n) => this.byName.get(n)));
    }
    this.touch();
  }

  moveKeyDrag(g, x, y, e) {
    let dx = x - g.x0, dy = y - g.y0;
    if (!g.moved && Math.hypot(dx, dy) < 3) return;
    g.moved = true;
    if (e.shiftKey || g.timeOnly) { if (Math.abs(dx) >= Math.abs(dy) || g.timeOnly) dy = 0; else dx = 0; }
    let df = dx / this.view.sx;
    if (this.settings.snap !== e.ctrlKey) df = Math.round(g.anchorFrame + df) - g.anchorFrame;
    const dt = df / this.fpu;
    const gap = (this.settings.snap !== e.ctrlKey ? 1 : 1e-3) / this.fpu;
    this.setKeyOffset(g, dt, -dy / this.view.sy, true, gap);
  }

  // The keys of a key gesture moved by dt (time unit) and ddisp (display value units); with
  // clamp, dt stops short of the unselected neighbours (a typed number is taken as it is: the
  // server refuses a move past a neighbour)
  setKeyOffset(g, dt, ddisp, clamp = true, gap = 1 / this.fpu) {
    if (clamp) {
      if (dt <= g.lo) dt = Math.min(g.lo + gap, 0);
      if (dt >= g.hi) dt = Math.max(g.hi - gap, 0);
      if (dt <= g.lo || dt >= g.hi) dt = 0;
    }
    const targets = {};
    for (const [name, c] of Object.entries(g.chans)) {
      const d = this.frozenDisp.get(name) || { scale: 1 };
      const dv = ddisp / d.scale;
      targets[name] = { idx: c.idx, dt, dv, t: c.t.map((t) => t + dt), v: c.v.map((v) => v + dv) };
    }
    g.targets = targets;
    g.offset = [dt * this.fpu * this.view.sx, -ddisp * this.view.sy];
    this.predictKeys(g);
    this.schedulePreview(g);
    this.emit("drag");
  }

  predictKeys(g) {
    for (const [name, c] of Object.entries(g.chans)) {
      const srv = g.server[name];
      const base = srv ? srv.model : c.base;
      const from = srv ? srv.targets : { t: c.t, v: c.v };
      const to = g.targets[name];
      if (!srv && c.idx.length === base.nkeys && base.nkeys > 1) {
        // every key of the channel moves: the whole curve translates
        this.byName.set(name, base.translated(to.dt, to.dv));
      } else this.byName.set(name, predictMove(base, c.idx, from.t, from.v, to.t, to.v));
    }
    this.timeline.clipChanged(Object.keys(g.chans));
    this.render();
  }

  schedulePreview(g) {
    if (g.previews === false) return;
    if (g.inflight) { g.dirty = true; return; }
    const edit = this.gestureEdit(g);
    if (!edit) return;
    g.inflight = true; g.dirty = false;
    const sent = g.type === "keys" ? JSON.parse(JSON.stringify(g.targets)) : g.type === "modal" ? null : { dt: g.dt, dv: g.dv };
    const t0 = performance.now();
    let sentEdit;
    try { sentEdit = this.withIds(edit); } catch { g.inflight = false; return; }
    // a key or handle drag's reply may carry only the changed rows of each model (delta): they
    // patch the model the drag started from, which is of revision g.rev
    const delta = g.type === "keys" || g.type === "handle";
    this.wire.request("preview", { edit: sentEdit, base: g.rev, client: this.tabId, delta }).then((msg) => {
      g.inflight = false;
      this.stats.previews++;
      this.stats.previewMs.push(performance.now() - t0);
      if (this.gesture !== g) return;
      const h = msg.header;
      if (!h.ok) { if (g.type !== "modal") this.emit("error", h.error); }
      else if (g.type === "modal") this.modal.previewed(msg);
      else {
        for (const d of h.channels || []) {
          const base = !d.patch ? null : g.type === "keys" ? g.chans[d.name]?.base : d.name === g.name ? g.base : null;
          if (d.patch && !base) continue;  // (the server patches only the channels the drag edits)
          const model = d.patch ? patchedChannel(base, d, msg.data, this.tables) : new Channel(d, msg.data, this.tables);
          if (g.type === "keys") g.server[d.name] = { model, targets: sent[d.name] || null };
          else g.server[d.name] = { model };
        }
        if (g.type === "keys") {
          for (const n of Object.keys(g.server)) if (!g.server[n].targets) delete g.server[n];
          this.predictKeys(g);
        } else this.predictHandle(g);
      }
      if (g.dirty) this.schedulePreview(g);
    }).catch(() => { g.inflight = false; });
  }

  gestureEdit(g) {
    if (g.type === "modal") return this.modal.edit();
    if (g.type === "keys") {
      if (!g.targets) return null;
      const channels = {};
      for (const [name, m] of Object.entries(g.targets)) channels[name] = { idx: m.idx, ids: g.chans[name].ids, dt: m.dt, dv: m.dv };
      return { type: "move", by: "id", channels };
    }
    if (g.type === "handle") {
      if (g.dt === undefined) return null;
      return { type: "handle", by: "id", channel: g.name, key: g.i, key_id: g.base.id(g.i), side: g.side, dt: g.dt, dv: g.dv };
    }
    return null;
  }

  endKeyDrag(g) {
    if (!g.moved || !g.targets || !changedTargets(g)) {
      this.finishGesture(g, false);
      return;
    }
    const edit = this.gestureEdit(g);
    this.gesture = null;
    this.commit(edit, "commit", g.rev).then((h) => this.finishGesture(g, !!(h && h.ok)));
  }

  finishGesture(g, committed) {
    if (this.gesture === g) this.gesture = null;
    if (!committed) for (const [name, c] of Object.entries(g.chans || {})) this.byName.set(name, c.base);
    if (!committed && g.type === "handle") this.byName.set(g.name, g.base);
    if (!committed) this.timeline.clipChanged(g.type === "handle" ? [g.name] : Object.keys(g.chans || {}));
    this.live = new Set();
    this.frozenDisp = null;
    this.touch();
    this.emit("selection");
  }

  cancelGesture() {
    const g = this.gesture;
    if (!g) return;
    this.gesture = null;
    this.box = null;
    if (g.type === "keys" || g.type === "handle") this.finishGesture(g, false);
    if (g.type === "range") this.timeline.setPreview(g.old ? g.old[0] : null, g.old ? g.old[1] : null);
    this.render();
  }

  // -- handle drags -----------------------------------------------------------------------------
  startHandleDrag(hit, x, y) {
    const ch = this.byName.get(hit.name);
    if (!this.editableVisible(ch)) return;
    this.frozenDisp = new Map();
    for (const c of this.visibleChannels()) this.frozenDisp.set(c.name, this.disp(c));
    this.gesture = { type: "handle", name: hit.name, i: hit.i, side: hit.side, base: ch, rev: this.version, x0: x, y0: y,
      moved: false, server: {}, measure: true, affine: this.affine(ch) };
    this.live = new Set([hit.name]);
    this.touch();
  }

  moveHandleDrag(g, x, y, e) {
    if (!g.moved && Math.hypot(x - g.x0, y - g.y0) < 2) return;
    g.moved = true;
    const [ax, bx, ay, by] = g.affine;
    const ch = g.base, i = g.i;
    const [hx0, hy0] = (() => { const [dt, dv] = g.side === "in" ? ch.hin(i) : ch.hout(i); const v0 = g.side === "in" ? ch.vin(i) : ch.v(i); return [ax * (ch.t(i) + dt) + bx, ay * (v0 + dv) + by]; })();
    let mx = hx0 + (x - g.x0), my = hy0 + (y - g.y0);
    if (e.shiftKey) { if (Math.abs(x - g.x0) >= Math.abs(y - g.y0)) my = hy0; else mx = hx0; }
    const t = (mx - bx) / ax, val = (my - by) / ay;
    const anchorV = g.side === "in" ? ch.vin(i) : ch.v(i);
    g.dt = t - ch.t(i);
    g.dv = val - anchorV;
    this.predictHandle(g);
    this.schedulePreview(g);
    this.emit("drag");
  }

  predictHandle(g) {
    if (g.dt === undefined) return;
    const srv = g.server[g.name];
    const base = srv ? srv.model : g.base;
    this.byName.set(g.name, predictHandle(base, g.i, g.side, g.dt, g.dv));
    this.timeline.clipChanged([g.name]);
    this.render();
  }

  endHandleDrag(g) {
    if (!g.moved || g.dt === undefined) { this.finishGesture(g, false); return; }
    const edit = this.gestureEdit(g);
    this.gesture = null;
    this.commit(edit, "commit", g.rev).then((h) => this.finishGesture(g, !!(h && h.ok)));
  }

  // -- commands -------------------------------------------------------------------------------
  // Commit an edit (queued: edits apply in order); resolves with the reply header.
  // An edit may be a function: it is then built when its turn comes, after every earlier edit
  // has been applied, so that it starts from the current keys (two quick typed edits of one key
  // must not undo each other).
  commit(edit, op = "commit", base = null) {
    this.queued++;
    const sel = this.selectedItems(false);
    // keys are named by id from the moment of the request (what the user saw), with its revision
    let early = null;
    if (typeof edit !== "function") {
      try { early = { payload: this.withIds(edit), base: base ?? this.version }; } catch (err) { early = { error: err }; }
    }
    const run = () => {
      let payload, rev, plain;
      try {
        if (early && early.error) throw early.error;
        if (early) { ({ payload, base: rev } = early); plain = edit; }
        else { plain = edit(); payload = this.withIds(plain); rev = this.version; }
      } catch (err) {  // the key it named is gone (deleted by an earlier edit)
        this.queued--;
        this.emit("error", err.message);
        return Promise.resolve({ ok: false });
      }
      // the log (for tests): the edit as the page meant it (key indices) and as it was sent (ids)
      this.log.push({ op, edit: plain === undefined ? null : JSON.parse(JSON.stringify(plain)),
        sent: payload === undefined ? null : JSON.parse(JSON.stringify(payload)), base: rev });
      return this.send(op, payload, sel, rev);
    };
    const p = this.commitQueue.then(run, run);
    this.commitQueue = p;
    return p;
  }

  send(op, edit, sel, base) {
    const payload = { edit, sel, client: this.tabId };
    if (op === "commit" && Number.isFinite(base) && base >= 0) payload.base = base;
    return this.wire.request(op, payload).then((msg) => {
      const h = msg.header;
      if (!h.ok) { if (h.state) this.setState(h.state); this.emit("error", h.error); return h; }
      this.applyChanges(msg);
      if (h.info && h.info.label) this.emit("status", `${op === "undo" ? "Undid" : "Redid"} ${h.info.label.toLowerCase()}`);
      else if (h.info && h.info.rebased) this.emit("status", "Applied on top of another tab's edits");
      this.refreshReportSoon();
      return h;
    }).catch((err) => { this.emit("error", err.message); return { ok: false }; })
      .finally(() => { this.queued--; });
  }

  undo() { return this.commit(undefined, "undo"); }
  redo() { return this.commit(undefined, "redo"); }

  save() {
    this.queued++;
    const p = this.commitQueue.then(() => this.wire.request("save", { force: this.forceSave })).then((msg) => {
      const h = msg.header;
      if (!h.ok) {
        if (h.state && h.state.disk === "changed") this.emit("diskconflict", h.error);
        else this.emit("error", h.error);
        return h;
      }
      this.setState(h.state);
      // the save's one-line note, when it has one (a hard-linked file became a new file)
      this.emit("status", h.info && h.info.message ? `Saved ${this.state.file}: ${h.info.message}` : `Saved ${this.state.file}`);
      return h;
    }).catch((err) => this.emit("error", err.message)).finally(() => { this.queued--; });
    this.commitQueue = p;
    return p;
  }

  itemsOrActive() {
    const items = this.selectedItems(true);
    return Object.keys(items).length ? items : null;
  }

  // Delete: the keys go, every other key keeps its tangent modes; refit: the neighbours are
  // refitted by least squares to keep the curve's shape (its own command)
  deleteSelected(refit = false) {
    const items = this.itemsOrActive();
    if (!items) { this.emit("status", "Nothing selected to delete"); return; }
    this.commit({ type: "delete", channels: items, refit });
  }

  // a typed number for every selected key: field "frame" | "value", mode set | add | mul | div
  setKeys(field, mode, value) {
    const items = this.itemsOrActive();
    if (!items) { this.emit("status", "Select keys to type their " + field); return null; }
    return this.commit({ type: "set_keys", channels: items, field, mode, value });
  }

  setInterpolation(interp) {
    const items = this.itemsOrActive();
    if (!items) { this.emit("status", "Select keys to change their interpolation"); return; }
    this.commit({ type: "interp", channels: items, interp });
  }

  setTangent(mode, side = "both") {
    let items = this.itemsOrActive();
    if (!items && this.hsel.size) {
      items = {};
      for (const h of this.hsel) { const [n, i, s] = h.split("|"); (items[n] = items[n] || []).push(Number(i)); side = s; }
    }
    if (!items) { this.emit("status", "Select keys to change their tangents"); return; }
    this.commit({ type: "tangent", channels: items, mode, side });
  }

  insertAtCursor(x, y, e) {
    const hit = this.hitTest(x, y);
    let name = hit && (hit.kind === "curve" || hit.kind === "key") ? hit.name : null;
    if (!name) {
      // the nearest editable visible curve at that time
      let best = Infinity;
      for (const ch of this.visibleChannels()) {
        if (!this.editableVisible(ch)) continue;
        const [ax, bx, ay, by] = this.affine(ch);
        const val = ch.evaluate((x - bx) / ax);
        const d = Math.abs(ay * val + by - y);
        if (d < best && d < 40) { best = d; name = ch.name; }
      }
    }
    const ch = name && this.byName.get(name);
    if (!ch || !this.editableVisible(ch)) { this.emit("status", "Ctrl-click on a curve to insert a key there"); return; }
    const f = this.snapFrame(this.view.xf(x), e.shiftKey);
    this.insertKeys([name], f / this.fpu);
  }

  insertKeys(names, t) {
    const ok = names.filter((n) => { const c = this.byName.get(n); return c && this.editableVisible(c); });
    if (!ok.length) { this.emit("status", "Select a channel to insert a key on"); return; }
    this.commit({ type: "insert", channels: ok, t });
  }

  insertAtPlayhead() {
    const items = this.selectedItems(true);
    let names = Object.keys(items);
    if (!names.length && this.activeChannel) names = [this.activeChannel];
    this.insertKeys(names, this.playhead / this.fpu);
  }

  copy() {
    const items = this.selectedItems(false);
    const names = Object.keys(items).filter((n) => this.byName.get(n).kind === "keys");
    if (!names.length) { this.emit("status", "Select keys to copy"); return; }
    let t0 = Infinity;
    for (const n of names) for (const i of items[n]) t0 = Math.min(t0, this.byName.get(n).t(i));
    const channels = {};
    for (const n of names) channels[n] = items[n].map((i) => keyDoc(this.byName.get(n), i, t0));
    this.clipboard = { channels };
    const count = names.reduce((a, n) => a + items[n].length, 0);
    this.emit("status", `Copied ${count} key${count === 1 ? "" : "s"}`);
  }

  paste() {
    if (!this.clipboard) { this.emit("status", "Nothing copied yet"); return; }
    let channels = this.clipboard.channels;
    const names = Object.keys(channels);
    const missing = names.filter((n) => !this.byName.get(n) || !this.editableVisible(this.byName.get(n)));
    if (names.length === 1) {
      const targets = Object.keys(this.selectedItems(true));
      const target = targets.length === 1 ? targets[0] : (this.activeChannel && this.byName.get(this.activeChannel)?.editable ? this.activeChannel : null);
      if (target && target !== names[0]) channels = { [target]: channels[names[0]] };
      else if (missing.length) { this.emit("status", `No channel ${missing[0]} to paste into`); return; }
    } else if (missing.length) {
      channels = Object.fromEntries(Object.entries(channels).filter(([n]) => !missing.includes(n)));
      if (!Object.keys(channels).length) { this.emit("status", "None of the copied channels is here"); return; }
    }
    this.commit({ type: "paste", at: this.playhead / this.fpu, channels });
  }

  // keys typed in the side panel
  setKeyPosition(name, i, t, v) { this.updateKey(name, i, { t, v }); }
  // change some fields of a key, starting from the key as it is when the edit runs
  updateKey(name, i, changes) {
    this.commit(() => ({ type: "keys", channel: name, keys: { [i]: { ...keyDoc(this.byName.get(name), i, 0), ...changes } } }));
  }
  setHandle(name, i, side, dt, dv) { this.commit({ type: "handle", channel: name, key: i, side, dt, dv }); }
  setKeyDoc(name, i, doc) { this.commit({ type: "keys", channel: name, keys: { [i]: doc } }); }
  setChannelSettings(name, settings) { this.commit({ type: "channel", name, settings }); }
  addChannel(name) {
    return this.commit({ type: "add_channel", name, doc: { keys: [{ t: this.playhead / this.fpu, v: 0 }] } });
  }
  removeChannel(name) { this.commit({ type: "remove_channel", name }); }
  renameChannel(name, to) { this.commit({ type: "rename_channel", name, to }); }
  bake(names) { this.commit({ type: "bake", channels: names }); }

  async refreshReport() {
    if (!this.wire.connected) return;
    try {
      const msg = await this.wire.request("report");
      const h = msg.header;
      this.report = h.available ? normaliseReport(h.report || [], this.fpu) : null;
      this.reportAvailable = !!h.available;
      this.touch();
      this.emit("report");
    } catch { /* not connected */ }
  }
  // (debounced; idle() runs a pending refresh at once: the report's arrival redraws the layer)
  refreshReportSoon(ms = 400) {
    clearTimeout(this._reportTimer);
    this._reportTimer = setTimeout(() => { this._reportTimer = 0; this.refreshReport(); }, ms);
  }

  toggle(setting) {
    this.settings[setting] = !this.settings[setting];
    if (setting === "normalize") this.frameAll();
    this.savePrefs();
    this.touch();
    this.emit("settings");
  }

  // the graph's scale pivot: "bbox" (the selection's bounding-box centre) or "cursor" (the 2-D cursor)
  setPivot(pivot) {
    this.settings.pivot = pivot === "cursor" ? "cursor" : "bbox";
    this.savePrefs();
    this.emit("settings");
    this.emit("status", `Scale pivot: ${PIVOT_NAMES[this.settings.pivot]}`);
  }

  focusGraph() {
    if (document.activeElement && document.activeElement.blur) document.activeElement.blur();
    this.canvas.focus({ preventScroll: true });
  }

  // -- preview range and markers -------------------------------------------------------------
  startRangePick() {
    this.rangePick = true;
    this.canvas.style.cursor = "col-resize";
    this.emit("status", "Drag across the frames of the preview range (Esc cancels; Alt+P clears it)");
  }

  // the marker drawn under (x, y): markers sit in a band along the bottom of the graph
  markerHit(x, y) {
    if (y < this.view.h - MARKER_BAND) return null;
    let best = null, bestD = 7;
    for (const m of this.timeline.markers) {
      const d = Math.abs(this.view.fx(m.frame) - x);
      if (d < bestD) { bestD = d; best = m; }
    }
    return best;
  }

  markerEdit(action, fields) { return this.commit({ type: "marker", action, ...fields }); }
  addMarker(frame) {
    if (this.timeline.markerAt(frame)) { this.emit("status", `There is a marker at frame ${frame} already`); return null; }
    return this.markerEdit("add", { frame, name: `F_${frame}` });
  }
  removeMarker(frame) {
    const m = this.timeline.markerAt(frame);
    if (!m) { this.emit("status", `No marker at frame ${frame}`); return null; }
    return this.markerEdit("remove", { frame: m.frame, name: m.name });
  }
  renameMarker(m, to) { return this.markerEdit("rename", { frame: m.frame, name: m.name, to }); }
  moveMarker(m, frame) { return this.markerEdit("move", { frame: m.frame, name: m.name, to: frame }); }

  // -- keyboard --------------------------------------------------------------------------------
  onKey(e) {
    const tag = (e.target && e.target.tagName) || "";
    const typing = tag === "INPUT" || tag === "SELECT" || tag === "TEXTAREA";
    const ctrl = e.ctrlKey || e.metaKey;
    if (this.modal.active && !typing) { this.modal.key(e); return; }
    if (typing && e.key === "Escape" && e.target.closest && e.target.closest("#help")) { this.emit("escape"); this.focusGraph(); return; }
    if (ctrl && e.key.toLowerCase() === "s") { e.preventDefault(); this.save(); return; }
    if (typing) return;
    if (e.key === "Escape") {
      if (this.gesture) this.cancelGesture();
      else if (this.rangePick) { this.rangePick = false; this.updateCursor(); this.emit("status", "Preview range unchanged"); }
      else if (this.timeline.playing) this.timeline.stop({ restore: true });
      this.emit("escape");
      return;
    }
    if (ctrl && e.key === "Tab") {
      // Ctrl+Tab: the graph <-> the dope sheet (as Blender); from the split, the graph alone
      e.preventDefault();
      this.setLayout(this.layout === "graph" ? "dope" : "graph");
      this.emit("status", this.layout === "dope" ? "Dope sheet" : "Graph editor");
      return;
    }
    if (ctrl && e.key.toLowerCase() === "z") { e.preventDefault(); if (e.shiftKey) this.redo(); else this.undo(); return; }
    if (ctrl && e.key.toLowerCase() === "y") { e.preventDefault(); this.redo(); return; }
    if (ctrl && e.key.toLowerCase() === "c") { e.preventDefault(); this.copy(); return; }
    if (ctrl && e.key.toLowerCase() === "v") { e.preventDefault(); this.paste(); return; }
    if (ctrl && e.key.toLowerCase() === "a") { e.preventDefault(); this.selectAll(); return; }
    if (ctrl && e.key.toLowerCase() === "i") { e.preventDefault(); this.invertSelection(); return; }
    if (ctrl && (e.key.toLowerCase() === "x" || e.key === "Delete" || e.key === "Backspace")) { e.preventDefault(); this.deleteSelected(true); return; }
    if (ctrl) return;
    if (e.code === "Space") {
      // a tap plays / pauses; held down, it turns a drag into a pan
      e.preventDefault();
      if (!this.spaceDown && !e.repeat) { this.spaceDown = true; this.spaceUsed = false; this.canvas.style.cursor = "grab"; }
      return;
    }
    if (e.key === "Tab" && e.shiftKey) { e.preventDefault(); this.toggle("snap"); return; }
    const k = e.key;
    const handled = () => e.preventDefault();
    // numpad period frames the selection (with NumLock off it arrives as "Delete": by its code)
    if (e.code === "NumpadDecimal") { handled(); this.frameSelected(); return; }
    // period (Blender's pivot menu): the graph's scale pivot, bounding-box centre or 2-D cursor
    if (k === "." && !this.gesture) { handled(); this.setPivot(this.settings.pivot === "cursor" ? "bbox" : "cursor"); return; }
    if (this.gesture && !this.gesture.modal && (k === "g" || k === "s" || k === "r" || k === "D")) return;
    if (k === "Home") { handled(); this.frameAll(); }
    else if ((k === "r" || k === "R") && !e.shiftKey && this.activeView === "dope") { handled(); this.emit("status", "R turns handles: it works in the graph"); }
    else if (k === "f" || k === "F") { handled(); this.frameSelected(); }
    else if (k === "g" || k === "G") { handled(); this.modal.start("grab", this.activeView); }
    else if (k === "s" && !e.altKey) { handled(); this.modal.start("scale", this.activeView); }
    else if (k === "r" && !e.altKey && this.activeView === "graph") { handled(); this.modal.start("rotate", "graph"); }
    else if (k === "D" && e.shiftKey) { handled(); this.modal.start("dup", this.activeView); }
    else if (k === "a" && !e.altKey) { handled(); this.selectAll(); }
    else if ((k === "a" || k === "å") && e.altKey) { handled(); this.clearSelection(); }
    else if (k === "A" && e.shiftKey) { handled(); this.toggle("acceleration"); }
    else if (k === "x" || k === "X" || k === "Delete" || k === "Backspace") { handled(); this.deleteSelected(false); }
    else if (k === "i" || k === "I") { handled(); this.insertAtPlayhead(); }
    else if (k === "t" || k === "T") { handled(); this.emit("menu", "interp"); }
    else if (k === "v") { handled(); this.emit("menu", "tangent"); }
    else if (k === "V") { handled(); this.toggle("velocity"); }
    else if (k === "n" || k === "N") { handled(); this.toggle("normalize"); }
    else if (k === "R" && e.shiftKey) { handled(); this.toggle("report"); }
    else if (k === "h" && !e.altKey) { handled(); this.hideSelectedChannels(false); }
    else if (k === "H") { handled(); this.hideSelectedChannels(true); }
    else if (k === "h" && e.altKey) { handled(); this.prefs.hidden.clear(); this.savePrefs(); this.touch(); this.emit("channels"); }
    else if (k === "ArrowLeft") { handled(); this.setPlayhead(e.shiftKey ? this.timeline.range()[0] : Math.round(this.playhead) - 1); }
    else if (k === "ArrowRight") { handled(); this.setPlayhead(e.shiftKey ? this.timeline.range()[1] : Math.round(this.playhead) + 1); }
    else if (k === "j" || k === "J") { handled(); this.timeline.shuttle(-1); }
    else if (k === "k" || k === "K") { handled(); this.timeline.stop(); }
    else if (k === "l" || k === "L") { handled(); this.timeline.shuttle(1); }
    else if ((k === "p" || k === "P" || k === "π") && e.altKey) { handled(); this.timeline.setPreview(null); this.emit("status", "Preview range cleared"); }
    else if (k === "p" || k === "P") { handled(); this.startRangePick(); }
    else if ((k === "m" || k === "M" || k === "µ") && e.altKey) { handled(); this.removeMarker(Math.round(this.playhead)); }
    else if (k === "m" || k === "M") { handled(); this.addMarker(Math.round(this.playhead)); }
    else if (k === "ArrowUp") { handled(); this.jumpKey(1); }
    else if (k === "ArrowDown") { handled(); this.jumpKey(-1); }
    else if (k === "?" || k === "F1") { handled(); this.emit("help"); }
  }

  hideSelectedChannels(unselected) {
    const selNames = new Set(Object.keys(this.selectedItems(false)));
    if (!selNames.size && this.activeChannel) selNames.add(this.activeChannel);
    for (const ch of this.visibleChannels()) {
      if (selNames.has(ch.name) !== unselected) this.prefs.hidden.add(ch.name);
    }
    this.savePrefs();
    this.touch();
    this.emit("channels");
  }

  jumpKey(dir) {
    const t = this.playhead / this.fpu;
    let best = null;
    for (const ch of this.visibleChannels()) {
      const i = ch.keyIndexNear(t);
      const cand = dir > 0 ? (i < ch.nkeys && ch.t(i) > t + 1e-9 ? ch.t(i) : (i + 1 < ch.nkeys ? ch.t(i + 1) : null)) : (i > 0 ? ch.t(i - 1) : null);
      if (cand === null) continue;
      if (best === null || (dir > 0 ? cand < best : cand > best)) best = cand;
    }
    if (best !== null) this.setPlayhead(best * this.fpu);
  }

  // -- preferences (per file, in localStorage) ----------------------------------------------
  prefsKey() { return `motioncurves-editor:${this.state.path || ""}`; }
  loadPrefs() {
    try {
      const raw = localStorage.getItem(this.prefsKey());
      if (!raw) return;
      const p = JSON.parse(raw);
      for (const k of ["hidden", "solo", "locked", "collapsed"]) this.prefs[k] = new Set(p[k] || []);
      this.prefs.colors = p.colors || {};
      if (Array.isArray(p.preview) && p.preview.length === 2 && p.preview.every(Number.isFinite)) this.timeline.preview = p.preview.slice();
      Object.assign(this.settings, p.settings || {});
      if (Number.isFinite(p.split)) this.setSplit(p.split, false);
      if (["graph", "dope", "split"].includes(p.layout) && p.layout !== this.layout) {
        this.layout = p.layout;
        document.getElementById("views").dataset.layout = p.layout;
        this.activeView = p.layout === "dope" ? "dope" : "graph";
        this.resizeViews();
        this.emit("layout", p.layout);
      }
    } catch { /* private mode */ }
  }
  savePrefs() {
    try {
      const p = { colors: this.prefs.colors, settings: this.settings, preview: this.timeline.preview,
        layout: this.layout, split: this.split };
      for (const k of ["hidden", "solo", "locked", "collapsed"]) p[k] = [...this.prefs[k]];
      localStorage.setItem(this.prefsKey(), JSON.stringify(p));
    } catch { /* private mode */ }
  }

  // -- for tests and benchmarks --------------------------------------------------------------
  // Settled: nothing in flight, queued or scheduled that would change the picture. A pending
  // report refresh is run now (its answer redraws the layer: a test of the picture taken
  // before it arrives would see the picture change under it).
  idle() {
    if (this._reportTimer) {
      clearTimeout(this._reportTimer);
      this._reportTimer = 0;
      this.refreshReport();
    }
    return new Promise((resolve) => {
      const check = () => {
        if (!this.wire.busy && !this.gesture && this.queued === 0 && !this._raf && !this._zoomTimer) resolve(true);
        else setTimeout(check, 10);
      };
      check();
    });
  }
}

// Why a channel's keys cannot be dragged (shown when one is clicked)
export function readOnlyReason(ch) {
  if (ch.kind === "quaternion") {
    return `${ch.channel} is a rotation (quaternion): its x, y, z, w change together to stay a unit rotation, `
      + "so one component's key cannot be dragged alone. Convert it to Euler channels to edit it here.";
  }
  if (ch.kind === "bspline") {
    return `${ch.channel} is a B-spline: its shape comes from control points, not keys through the curve, `
      + "so these points cannot be dragged. Convert it to keys to edit it here.";
  }
  return `${ch.name} cannot be edited here`;
}

export function groupKey(name) {
  const i = name.lastIndexOf(".");
  return i > 0 ? "group:" + name.slice(0, i) : "group:";
}

export function normOf(ch) {
  const [lo, hi] = ch.range || [0, 0];
  const half = (hi - lo) / 2;
  if (!(half > 1e-12 * Math.max(1, Math.abs(hi)))) return { scale: 1, offset: lo };
  return { scale: 1 / half, offset: (lo + hi) / 2 };
}

function changedTargets(g) {
  for (const m of Object.values(g.targets)) if (m.dt !== 0 || m.dv !== 0) return true;
  return false;
}

// first segment row starting at or after time t
function rowAt(ch, t) {
  let lo = 0, hi = ch.nseg;
  while (lo < hi) { const m = (lo + hi) >> 1; if (ch.segs[m * 8] < t) lo = m + 1; else hi = m; }
  return lo;
}

// A local prediction of keys moved from (fromT, fromV) to (toT, toV): the keys move, and the
// segments they bound are stretched in time and shifted in value (the server's answer follows).
export function predictMove(model, idx, fromT, fromV, toT, toV) {
  const m = model.clone();
  const n = m.nkeys;
  const dT = new Float64Array(n), dV = new Float64Array(n);
  let any = false;
  for (let k = 0; k < idx.length; k++) {
    const i = idx[k];
    if (i >= n) return model;
    dT[i] = toT[k] - fromT[k];
    dV[i] = toV[k] - fromV[k];
    if (dT[i] || dV[i]) any = true;
  }
  if (!any) return m;
  const rows = [];
  for (let i = 0; i <= n; i++) rows.push(i < n ? rowAt(model, model.t(i)) : model.nseg);
  for (let k = 0; k < idx.length; k++) {
    const i = idx[k], o = i * KEY_COLS;
    m.keys[o] += dT[i];
    m.keys[o + 1] += dV[i];
    if (!Number.isNaN(m.keys[o + 2])) m.keys[o + 2] += dV[i];
  }
  const touched = new Set();
  for (const i of idx) { if (i > 0) touched.add(i - 1); touched.add(i); }
  for (const i of touched) {
    if (i >= n - 1 && n > 1) continue;
    const T0 = model.t(i), T1 = n > 1 ? model.t(i + 1) : model.t(i) + 1;
    const N0 = T0 + dT[i], N1 = n > 1 ? T1 + dT[i + 1] : N0 + 1;
    const r0 = rows[i], r1 = n > 1 ? rows[i + 1] : model.nseg;
    for (let s = r0; s < r1; s++) {
      const o = s * 8;
      for (let j = 0; j < 4; j++) {
        const x = model.segs[o + j];
        const f = T1 > T0 ? (x - T0) / (T1 - T0) : 0;
        m.segs[o + j] = N0 + f * (N1 - N0);
        m.segs[o + 4 + j] = model.segs[o + 4 + j] + dV[i] * (1 - f) + (n > 1 ? dV[i + 1] : dV[i]) * f;
      }
    }
  }
  m.ends = { ...model.ends, t0: m.t(0), t1: n > 1 ? m.t(n - 1) : m.t(0) + 1,
    post: { ...model.ends.post, value: model.ends.post.value + dV[n - 1] },
    pre: { ...model.ends.pre, value: model.ends.pre.value + dV[0] } };
  return m;
}

// A local prediction of a dragged handle (mirrored when both sides end up aligned, as the server does)
export function predictHandle(model, i, side, dt, dv) {
  const m = model.clone();
  const n = m.nkeys, o = i * KEY_COLS;
  const other = side === "in" ? "out" : "in";
  const modeOf = (s) => (s === "in" ? m.inMode(i) : m.outMode(i));
  let mine = modeOf(side), theirs = modeOf(other);
  if (SMOOTH_MODES.has(mine)) { mine = "aligned"; if (SMOOTH_MODES.has(theirs)) theirs = "aligned"; }
  else if (mine === "vector") mine = "free";
  const seg = (s) => {
    if (s === "out") return i + 1 < n ? [m.t(i + 1) - m.t(i), -m.hin(i + 1)[0]] : [null, 0];
    return i > 0 ? [m.t(i) - m.t(i - 1), m.hout(i - 1)[0]] : [null, 0];
  };
  const [sl, oe] = seg(side);
  const [ndt, ndv] = constrainHandle(dt, dv, side, sl, oe, m.weighted);
  const col = (s) => (s === "in" ? 3 : 5);
  m.keys[o + col(side)] = ndt; m.keys[o + col(side) + 1] = ndv;
  if (mine === "aligned" && theirs === "aligned") {
    const [odt, odv] = other === "in" ? m.hin(i) : m.hout(i);
    const len = Math.hypot(odt, odv), nrm = Math.hypot(ndt, ndv);
    if (len > 0 && nrm > 0) {
      const [osl, ooe] = seg(other);
      const [mdt, mdv] = constrainHandle(-ndt / nrm * len, -ndv / nrm * len, other, osl, ooe, m.weighted);
      m.keys[o + col(other)] = mdt; m.keys[o + col(other) + 1] = mdv;
    }
  }
  const codes = m.tables.tangents;
  m.keys[o + 8] = codes.indexOf(side === "in" ? mine : theirs);
  m.keys[o + 9] = codes.indexOf(side === "out" ? mine : theirs);
  // move the matching control points of the (exact) Bézier rows next to the key
  const t = m.t(i);
  if (i + 1 < n) {
    const s = rowAt(model, t), so = s * 8;
    if (s < m.nseg && m.segs[so + 3] === m.t(i + 1)) {
      const [hdt, hdv] = m.hout(i);
      m.segs[so + 1] = t + hdt; m.segs[so + 5] = m.v(i) + hdv;
    }
  }
  if (i > 0) {
    const s = rowAt(model, t) - 1, so = s * 8;
    if (s >= 0 && m.segs[so] === m.t(i - 1)) {
      const [hdt, hdv] = m.hin(i);
      m.segs[so + 2] = t + hdt; m.segs[so + 6] = m.vin(i) + hdv;
    }
  }
  return m;
}

// A key as a file-format document (times relative to t0), for the clipboard
export function keyDoc(ch, i, t0) {
  const d = { t: ch.t(i) - t0, v: ch.v(i), interp: ch.interp(i) };
  const im = ch.inMode(i), om = ch.outMode(i);
  d.tangent = im === om ? im : [im, om];
  d.in = ch.hin(i); d.out = ch.hout(i);
  if (ch.dual(i)) d.v_in = ch.vin(i);
  const e = ch.easing(i);
  if (e !== "auto") d.easing = e;
  Object.assign(d, ch.params[String(i)] || {});
  return d;
}

// Flagged spans from the motion report, in frames, whatever the report's field names
function normaliseReport(items, fpu) {
  const out = [];
  for (const it of items) {
    let t0 = it.t0 ?? it.start ?? it.t_start ?? it.begin ?? it.t;
    let t1 = it.t1 ?? it.end ?? it.t_end ?? it.stop ?? t0;
    if (Array.isArray(it.span)) [t0, t1] = it.span;
    if (Array.isArray(it.times)) [t0, t1] = [it.times[0], it.times[it.times.length - 1]];
    if (!Number.isFinite(t0)) continue;
    if (!Number.isFinite(t1)) t1 = t0;
    const unit = it.unit === "frame" ? 1 : fpu;
    out.push({ channel: it.channel ?? null, f0: t0 * unit, f1: t1 * unit, kind: it.kind ?? it.type ?? it.check ?? "flag",
      message: it.message ?? it.text ?? it.description ?? "", severity: it.severity ?? it.level ?? "warning", raw: it });
  }
  return out;
}

