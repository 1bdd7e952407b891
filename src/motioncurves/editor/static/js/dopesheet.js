// The dope sheet: keys in time, one row per channel and per group (and a summary row), sharing
// the graph's time axis, selection, playhead, preview range and markers.
//
// Keys are drawn by the interpolation of the segment they start: Bézier ◆, linear ■, constant
// and step-next ▲, easing ● (selected: orange); a bar joins two keys between which the channel
// holds its value. A group or summary row shows every time at which one of its channels has a
// key. Click / Shift+click / box-drag select (a group row's key selects its channels' keys at that
// time); drag or G moves keys in time (snapping to frames), S scales their times about the
// playhead, Shift+D duplicates, X / Delete, Ctrl+C / Ctrl+V as in the graph: the very same edits
// (motioncurves.edit's move_keys, scale_keys, duplicate_keys), through the same requests.

import { RULER_H, MARKER_BAND } from "./view.js";
import { KEY_COLS } from "./model.js";

export const ROW_H = 22;
export const NAMES_W = 184;
const TOP = RULER_H + 2;
const C = {
  bg: "#1e1f23", row: "#212226", rowAlt: "#1e1f23", group: "#27292f", summary: "#2c2f37",
  names: "#232428", namesLine: "#111214", text: "#d4d6db", muted: "#8e929b", faint: "#62666f",
  key: "#cfd2d8", keyStroke: "#0e0f11", keySel: "#ffae3d", keySelStroke: "#fff6e0", groupKey: "#a4a9b3",
  hold: "rgba(160,168,184,0.34)", holdSel: "rgba(255,174,61,0.45)", readonly: "#7b7f88",
  playhead: "#4d8dff", range: "rgba(90,140,255,0.035)", outside: "rgba(8,9,11,0.34)",
  box: "rgba(255,255,255,0.75)", boxFill: "rgba(120,160,255,0.10)", active: "#2c3a55",
};
const FONT = "11px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";
const FONT_B = "600 11px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";

function shapeOf(interp) {
  if (interp === "bezier") return 0;        // diamond
  if (interp === "linear") return 1;        // square
  if (interp === "constant" || interp === "step_next") return 2;  // triangle
  return 3;                                 // an easing: circle
}

export class DopeSheet {
  constructor(app, canvas) {
    this.app = app;
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d", { alpha: false });
    this.layer = document.createElement("canvas");
    this.lctx = this.layer.getContext("2d", { alpha: false });
    this.layerKey = "";
    this.dpr = 1;
    this.w = 600; this.h = 300;
    this.scrollY = 0;
    this.rows = [];
    this.rowsKey = "";
    this.g = null;
    this.box = null;
    this.bind();
    app.dope = this;
  }

  get shown() { return this.canvas.offsetParent !== null && this.w > 20 && this.h > 20; }

  resize() {
    const r = this.canvas.parentElement.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.floor(r.width), h = Math.floor(r.height);
    if (w < 10 || h < 10) return false;
    if (w === this.w && h === this.h && dpr === this.dpr && this.canvas.width) return false;
    this.dpr = dpr; this.w = w; this.h = h;
    for (const c of [this.canvas, this.layer]) { c.width = Math.round(w * dpr); c.height = Math.round(h * dpr); }
    this.canvas.style.width = `${w}px`;
    this.canvas.style.height = `${h}px`;
    this.layerKey = "";
    return true;
  }

  px(x) { const d = this.dpr; return (Math.round(x * d) + 0.5) / d; }
  fx(f) { return this.app.view.fx(f); }
  xf(x) { return this.app.view.xf(x); }

  // -- rows --------------------------------------------------------------------------------------
  // summary, then per group a group row and (unless collapsed) its channels' rows
  buildRows() {
    const app = this.app;
    const key = `${app.layerVersion}|${app.order.length}`;
    if (key === this.rowsKey) return this.rows;
    const vis = app.visibleChannels();
    const rows = [{ kind: "summary", label: "Summary", names: vis.map((c) => c.name), depth: 0 }];
    const groups = new Map();
    for (const ch of vis) {
      if (!groups.has(ch.group)) groups.set(ch.group, []);
      groups.get(ch.group).push(ch);
    }
    for (const [g, members] of groups) {
      const gk = "group:" + g;
      if (g) rows.push({ kind: "group", label: g, names: members.map((c) => c.name), depth: 0, gk, collapsed: app.prefs.collapsed.has(gk) });
      if (g && app.prefs.collapsed.has(gk)) continue;
      for (const ch of members) rows.push({ kind: "channel", label: g ? ch.label : ch.name, names: [ch.name], depth: g ? 1 : 0, name: ch.name });
    }
    this.rows = rows;
    this.rowsKey = key;
    for (const r of rows) r.times = null;
    return rows;
  }

  rowY(j) { return TOP + j * ROW_H - this.scrollY; }
  rowAt(y) {
    const j = Math.floor((y - TOP + this.scrollY) / ROW_H);
    return j >= 0 && j < this.rows.length ? j : -1;
  }
  maxScroll() { return Math.max(0, this.rows.length * ROW_H - (this.h - TOP - MARKER_BAND)); }

  // the key times (in the clip's time unit) a group or summary row shows, sorted and distinct
  groupTimes(row) {
    if (row.times && row.timesKey === this.app.layerVersion) return row.times;
    const parts = [];
    let total = 0;
    for (const n of row.names) {
      const ch = this.app.channel(n);
      if (!ch) continue;
      const a = new Float64Array(ch.nkeys);
      for (let i = 0; i < ch.nkeys; i++) a[i] = ch.keys[i * KEY_COLS];
      parts.push(a); total += a.length;
    }
    const all = new Float64Array(total);
    let o = 0;
    for (const a of parts) { all.set(a, o); o += a.length; }
    all.sort();
    let m = 0;
    for (let i = 0; i < all.length; i++) if (i === 0 || all[i] !== all[m - 1]) all[m++] = all[i];
    row.times = all.subarray(0, m);
    row.timesKey = this.app.layerVersion;
    return row.times;
  }

  // is any (every) key of the row's channels at time t selected?
  groupSelected(row, t) {
    const app = this.app;
    for (const n of row.names) {
      const s = app.sel.get(n);
      if (!s || !s.size) continue;
      const ch = app.channel(n);
      const i = ch.keyIndexNear(t);
      if (i < ch.nkeys && ch.t(i) === t && s.has(i)) return true;
    }
    return false;
  }

  // hold: the channel keeps key i's value until key i + 1 (every control point of the segments
  // between them at that value: constant on [t_i, t_i+1), whatever happens at t_i+1)
  holds(ch) {
    if (ch._holds) return ch._holds;
    const n = ch.nkeys, out = new Uint8Array(Math.max(n - 1, 0));
    let s = 0;
    for (let i = 0; i < n - 1; i++) {
      const a = ch.t(i), b = ch.t(i + 1), v = ch.v(i);
      let hold = true;
      while (s < ch.nseg && ch.segs[s * 8] < b) {
        if (ch.segs[s * 8] >= a && hold) {
          for (let j = 4; j < 8; j++) if (ch.segs[s * 8 + j] !== v) { hold = false; break; }
        }
        s++;
      }
      out[i] = hold ? 1 : 0;
    }
    ch._holds = out;
    return out;
  }

  // -- drawing -------------------------------------------------------------------------------------
  draw() {
    if (!this.shown) return;
    const app = this.app, ctx = this.ctx, dpr = this.dpr, v = app.view;
    this.buildRows();
    this.scrollY = Math.min(Math.max(this.scrollY, 0), this.maxScroll());
    const live = app.live.size > 0;
    const key = [v.fx0, v.sx, this.scrollY, this.w, this.h, dpr, app.layerVersion, app.fpu].join(",");
    if (live || key !== this.layerKey) {
      this.drawLayer();
      this.layerKey = live ? "" : key;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.layer, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.drawPlayhead(ctx);
    if (this.box) this.drawBox(ctx);
    app.renderer.drawRuler(ctx, this.axis());
    this.drawNamesHead(ctx);
  }

  // the time axis as the ruler needs it (the graph's, this view's width)
  axis() {
    const v = this.app.view, w = this.w;
    return { w, sx: v.sx, fx: (f) => v.fx(f), xf: (x) => v.xf(x), frameRange: () => [v.xf(0), v.xf(w)] };
  }

  drawLayer() {
    const app = this.app, ctx = this.lctx, dpr = this.dpr, v = app.view;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = C.bg;
    ctx.fillRect(0, 0, this.w, this.h);
    const rows = this.rows;
    const j0 = Math.max(0, Math.floor(this.scrollY / ROW_H)), j1 = Math.min(rows.length, Math.ceil((this.scrollY + this.h) / ROW_H));
    // row backgrounds
    for (let j = j0; j < j1; j++) {
      const r = rows[j], y = this.rowY(j);
      ctx.fillStyle = r.kind === "summary" ? C.summary : r.kind === "group" ? C.group : (j % 2 ? C.row : C.rowAlt);
      ctx.fillRect(0, y, this.w, ROW_H);
    }
    // keyed range, preview range, grid
    const kr = app.keyRange();
    if (kr) { ctx.fillStyle = C.range; ctx.fillRect(this.fx(kr[0]), TOP, this.fx(kr[1]) - this.fx(kr[0]), this.h - TOP); }
    this.drawGrid(ctx);
    const pr = app.timeline.preview;
    if (pr) {
      const a = this.fx(pr[0]), b = this.fx(pr[1]);
      ctx.fillStyle = C.outside;
      if (a > 0) ctx.fillRect(0, TOP, a, this.h - TOP);
      if (b < this.w) ctx.fillRect(b, TOP, this.w - b, this.h - TOP);
    }
    // keys
    const fL = v.xf(NAMES_W - 8), fR = v.xf(this.w + 8);
    for (let j = j0; j < j1; j++) {
      const r = rows[j], y = this.rowY(j) + ROW_H / 2;
      if (r.kind === "channel") this.drawChannelKeys(ctx, app.channel(r.name), y, fL, fR);
      else this.drawGroupKeys(ctx, r, y, fL, fR);
    }
    this.drawMarkers(ctx);
    // names
    ctx.fillStyle = C.names;
    ctx.fillRect(0, TOP, NAMES_W, this.h - TOP);
    ctx.font = FONT;
    ctx.textBaseline = "middle";
    for (let j = j0; j < j1; j++) {
      const r = rows[j], y = this.rowY(j);
      if (r.kind === "channel" && app.activeChannel === r.name) { ctx.fillStyle = C.active; ctx.fillRect(0, y, NAMES_W, ROW_H); }
      else if (r.kind !== "channel") { ctx.fillStyle = r.kind === "summary" ? C.summary : C.group; ctx.fillRect(0, y, NAMES_W, ROW_H); }
      const cy = y + ROW_H / 2;
      let x = 10 + r.depth * 16;
      if (r.kind === "group") {
        ctx.fillStyle = C.muted;
        ctx.font = "9px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";
        ctx.fillText(r.collapsed ? "▶" : "▼", x, cy);
        x += 14;
      }
      if (r.kind === "channel") {
        ctx.fillStyle = app.colorOf(r.name);
        ctx.fillRect(x, cy - 5, 10, 10);
        x += 16;
      }
      ctx.font = r.kind === "channel" ? FONT : FONT_B;
      ctx.fillStyle = r.kind === "channel" ? (app.hasSelection(r.name) ? "#ffffff" : C.text) : "#e3e5e9";
      ctx.fillText(clip(ctx, r.label, NAMES_W - x - 8), x, cy);
    }
    ctx.fillStyle = C.namesLine;
    ctx.fillRect(NAMES_W - 1, TOP, 1, this.h - TOP);
  }

  drawGrid(ctx) {
    const app = this.app, v = app.view;
    const step = niceFrames(v.sx, 64);
    const [f0, f1] = [v.xf(NAMES_W), v.xf(this.w)];
    ctx.strokeStyle = "#2a2c32";
    ctx.lineWidth = 1 / this.dpr;
    ctx.beginPath();
    for (let f = Math.ceil(f0 / step) * step; f <= f1; f += step) {
      const x = this.px(this.fx(f));
      ctx.moveTo(x, TOP); ctx.lineTo(x, this.h);
    }
    ctx.stroke();
  }

  // a key's mark: shape by interpolation, filled by selection
  mark(path, shape, x, y, r) {
    if (shape === 0) { path.moveTo(x, y - r); path.lineTo(x + r, y); path.lineTo(x, y + r); path.lineTo(x - r, y); path.closePath(); }
    else if (shape === 1) path.rect(x - r * 0.78, y - r * 0.78, r * 1.56, r * 1.56);
    else if (shape === 2) { path.moveTo(x - r * 0.85, y + r * 0.75); path.lineTo(x, y - r * 0.9); path.lineTo(x + r * 0.85, y + r * 0.75); path.closePath(); }
    else { path.moveTo(x + r * 0.8, y); path.arc(x, y, r * 0.8, 0, 2 * Math.PI); }
  }

  drawChannelKeys(ctx, ch, y, fL, fR) {
    if (!ch) return;
    const app = this.app, v = app.view, fpu = app.fpu;
    const tL = fL / fpu, tR = fR / fpu;
    const i0 = Math.max(ch.keyIndexNear(tL) - 1, 0), i1 = Math.min(ch.keyIndexNear(tR) + 1, ch.nkeys);
    const sel = app.sel.get(ch.name);
    const K = ch.keys;
    const ax = fpu * v.sx, bx = -v.fx0 * v.sx;
    // holds
    if (ch.editable || ch.kind === "keys") {
      const holds = this.holds(ch);
      for (let i = i0; i < Math.min(i1, ch.nkeys - 1); i++) {
        if (!holds[i]) continue;
        const xa = ax * K[i * KEY_COLS] + bx, xb = ax * K[(i + 1) * KEY_COLS] + bx;
        const both = sel && sel.has(i) && sel.has(i + 1);
        ctx.fillStyle = both ? C.holdSel : C.hold;
        ctx.fillRect(xa, y - 3, xb - xa, 6);
      }
    }
    const dense = (i1 - i0) > (this.w - NAMES_W) / 4;
    const r = dense ? 3 : 5.5;
    const paths = [[new Path2D(), new Path2D(), new Path2D(), new Path2D()], [new Path2D(), new Path2D(), new Path2D(), new Path2D()]];
    let lastX = -1e9, lastSel = -1;
    const codes = ch.tables.interps;
    for (let i = i0; i < i1; i++) {
      const x = ax * K[i * KEY_COLS] + bx;
      const isSel = sel && sel.has(i) ? 1 : 0;
      if (dense && x - lastX < 1 && isSel <= lastSel) continue;  // one mark per pixel column
      lastX = x; lastSel = isSel;
      const shape = ch.editable ? shapeOf(codes[K[i * KEY_COLS + 7]]) : 0;
      this.mark(paths[isSel][shape], shape, x, y, r);
    }
    ctx.lineWidth = 1;
    for (let s = 0; s < 2; s++) {
      ctx.fillStyle = s ? C.keySel : (ch.editable ? C.key : C.readonly);
      ctx.strokeStyle = s ? C.keySelStroke : C.keyStroke;
      for (const p of paths[s]) { ctx.fill(p); if (!dense) ctx.stroke(p); }
    }
  }

  drawGroupKeys(ctx, row, y, fL, fR) {
    const app = this.app, v = app.view, fpu = app.fpu;
    const times = this.groupTimes(row);
    if (!times.length) return;
    const lo = lowerBound(times, fL / fpu), hi = lowerBound(times, fR / fpu);
    const dense = (hi - lo) > (this.w - NAMES_W) / 4;
    const r = dense ? 2.5 : 4.8;
    const unsel = new Path2D(), selp = new Path2D();
    const anySel = row.names.some((n) => app.hasSelection(n));
    let lastX = -1e9;
    for (let k = Math.max(lo - 1, 0); k < Math.min(hi + 1, times.length); k++) {
      const x = v.fx(times[k] * fpu);
      const s = anySel && this.groupSelected(row, times[k]);
      if (dense && x - lastX < 1 && !s) continue;
      lastX = x;
      this.mark(s ? selp : unsel, 0, x, y, r);
    }
    ctx.lineWidth = 1;
    ctx.fillStyle = C.groupKey; ctx.strokeStyle = C.keyStroke;
    ctx.fill(unsel); if (!dense) ctx.stroke(unsel);
    ctx.fillStyle = C.keySel; ctx.strokeStyle = C.keySelStroke;
    ctx.fill(selp); if (!dense) ctx.stroke(selp);
  }

  drawMarkers(ctx) {
    const app = this.app, tl = app.timeline;
    ctx.strokeStyle = "rgba(255,255,255,0.16)";
    ctx.lineWidth = 1;
    ctx.setLineDash([3, 4]);
    ctx.beginPath();
    for (const m of tl.markers) { const x = this.px(this.fx(m.frame)); ctx.moveTo(x, TOP); ctx.lineTo(x, this.h); }
    ctx.stroke();
    ctx.setLineDash([]);
  }

  drawPlayhead(ctx) {
    const x = this.px(this.fx(this.app.playhead));
    if (x < NAMES_W) return;
    ctx.strokeStyle = C.playhead;
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(x, RULER_H); ctx.lineTo(x, this.h); ctx.stroke();
  }

  drawBox(ctx) {
    const b = this.box;
    const x = Math.min(b.x0, b.x1), y = Math.min(b.y0, b.y1), w = Math.abs(b.x1 - b.x0), h = Math.abs(b.y1 - b.y0);
    ctx.fillStyle = C.boxFill; ctx.fillRect(x, y, w, h);
    ctx.strokeStyle = C.box; ctx.lineWidth = 1; ctx.setLineDash([4, 3]);
    ctx.strokeRect(this.px(x), this.px(y), Math.round(w), Math.round(h));
    ctx.setLineDash([]);
  }

  drawNamesHead(ctx) {
    ctx.fillStyle = "#24252a";
    ctx.fillRect(0, 0, NAMES_W, RULER_H);
    ctx.fillStyle = C.namesLine;
    ctx.fillRect(NAMES_W - 1, 0, 1, RULER_H);
    ctx.fillRect(0, RULER_H - 1, NAMES_W, 1);
    ctx.fillStyle = C.muted;
    ctx.font = "600 10px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";
    ctx.textBaseline = "middle";
    ctx.fillText("DOPE SHEET", 10, RULER_H / 2);
    ctx.textAlign = "right";
    ctx.fillText(this.app.timeLabel(), NAMES_W - 10, RULER_H / 2);
    ctx.textAlign = "left";
  }

  // -- hit testing -----------------------------------------------------------------------------
  // the key mark under (x, y): {row, name, i} for a channel row, {row, t} for a group row
  hitKey(x, y) {
    const j = this.rowAt(y);
    if (j < 0 || x < NAMES_W) return null;
    const app = this.app, r = this.rows[j], fpu = app.fpu;
    const tq = this.xf(x) / fpu, tol = 7 / (app.view.sx * fpu);
    if (r.kind === "channel") {
      const ch = app.channel(r.name);
      if (!ch) return null;
      let best = null, bd = tol;
      for (let i = Math.max(ch.keyIndexNear(tq - tol) - 1, 0); i < Math.min(ch.keyIndexNear(tq + tol) + 1, ch.nkeys); i++) {
        const d = Math.abs(ch.t(i) - tq);
        if (d <= bd) { bd = d; best = i; }
      }
      return best === null ? null : { row: j, name: r.name, i: best };
    }
    const times = this.groupTimes(r);
    const k = lowerBound(times, tq - tol);
    let best = null, bd = tol;
    for (let q = Math.max(k - 1, 0); q < Math.min(k + 2, times.length); q++) {
      const d = Math.abs(times[q] - tq);
      if (d <= bd) { bd = d; best = times[q]; }
    }
    return best === null ? null : { row: j, t: best };
  }

  // select every key of a group row's channels at time t (add: keep the selection)
  selectAt(row, t, mode) {
    const app = this.app;
    if (mode === "set") { app.sel.clear(); app.hsel.clear(); app.activeKey = null; }
    let first = null;
    for (const n of row.names) {
      const ch = app.channel(n);
      if (!ch || !app.editableVisible(ch)) continue;
      const i = ch.keyIndexNear(t);
      if (i >= ch.nkeys || ch.t(i) !== t) continue;
      let s = app.sel.get(n);
      if (!s) { s = new Set(); app.sel.set(n, s); }
      if (mode === "toggle" && s.has(i)) s.delete(i); else { s.add(i); first = first || { name: n, i }; }
    }
    if (first) app.activeKey = first;
    app.selectionChanged();
    return first;
  }

  // -- input -------------------------------------------------------------------------------------
  bind() {
    const c = this.canvas;
    c.addEventListener("pointerdown", (e) => this.onDown(e));
    c.addEventListener("pointermove", (e) => this.onMove(e));
    c.addEventListener("pointerup", (e) => this.onUp(e));
    c.addEventListener("pointercancel", () => { this.g = null; this.box = null; this.app.cancelGesture(); });
    c.addEventListener("wheel", (e) => this.onWheel(e), { passive: false });
    c.addEventListener("contextmenu", (e) => e.preventDefault());
    c.addEventListener("pointerenter", () => { this.app.activeView = "dope"; });
  }

  pos(e) { const r = this.canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; }

  onDown(e) {
    const app = this.app;
    this.canvas.focus({ preventScroll: true });
    app.activeView = "dope";
    app.emit("closemenus");
    if (app.modal.active) return;
    if (app.gesture || this.g) { if (e.button === 2) { app.cancelGesture(); this.g = null; this.box = null; app.render(); } return; }
    const [x, y] = this.pos(e);
    if (e.button === 1 || (e.button === 0 && app.spaceDown)) {
      e.preventDefault();
      if (app.spaceDown) app.spaceUsed = true;
      this.canvas.setPointerCapture(e.pointerId);
      this.g = { type: "pan", x, y };
      return;
    }
    if (e.button !== 0) return;
    this.canvas.setPointerCapture(e.pointerId);
    if (app.rangePick || (y < RULER_H && (e.ctrlKey || e.altKey || e.metaKey))) {
      const f = Math.round(this.xf(x));
      app.rangePick = false;
      this.g = { type: "range", f0: f, old: app.timeline.preview };
      app.timeline.setPreview(f, f);
      return;
    }
    if (y < RULER_H) {
      if (x < NAMES_W) return;
      this.g = { type: "scrub" };
      app.setPlayhead(app.snapFrame(this.xf(x)));
      return;
    }
    const j = this.rowAt(y);
    if (x < NAMES_W) {
      // the names column: a group row's caret folds it; a name selects its keys
      if (j < 0) return;
      const r = this.rows[j];
      if (r.kind === "group" && x < 10 + 14 + 4) {
        const set = app.prefs.collapsed;
        if (set.has(r.gk)) set.delete(r.gk); else set.add(r.gk);
        app.savePrefs(); app.touch(); app.emit("channels");
        return;
      }
      if (!e.shiftKey) { app.sel.clear(); app.hsel.clear(); app.activeKey = null; }
      for (const n of r.names) {
        const ch = app.channel(n);
        if (!ch || !app.editableVisible(ch)) continue;
        const s = app.sel.get(n) || new Set();
        for (let i = 0; i < ch.nkeys; i++) s.add(i);
        app.sel.set(n, s);
      }
      if (r.kind === "channel") app.activeChannel = r.name;
      app.selectionChanged();
      return;
    }
    const hit = this.hitKey(x, y);
    if (hit) {
      const r = this.rows[hit.row];
      let anchor = null;
      if (hit.name !== undefined) {
        const ch = app.channel(hit.name);
        if (!ch.editable) { app.emit("status", app.readOnlyReason(ch)); return; }
        const s = app.sel.get(hit.name);
        const was = !!(s && s.has(hit.i));
        if (e.shiftKey) {
          if (was) { this.g = { type: "toggle", hit, x0: x, y0: y }; return; }
          app.selectKey(hit.name, hit.i, "add");
        } else if (!was) app.selectKey(hit.name, hit.i, "set");
        else {
          // a selected key: a drag moves the whole selection, a plain click selects only it
          app.activeKey = { name: hit.name, i: hit.i }; app.selectionChanged();
          this.g = { type: "toggle", hit, x0: x, y0: y, mode: "set" };
          return;
        }
        anchor = { kind: "key", name: hit.name, i: hit.i };
      } else {
        const was = this.groupSelected(r, hit.t);
        if (e.shiftKey && was) { this.g = { type: "toggle", hit, x0: x, y0: y }; return; }
        const first = this.selectAt(r, hit.t, e.shiftKey ? "add" : (was ? "keep" : "set"));
        anchor = first ? { kind: "key", ...first } : null;
        if (!anchor) return;
      }
      // a drag moves the selected keys in time
      app.startKeyDrag(anchor, x, y);
      if (app.gesture) { app.gesture.timeOnly = true; app.gesture.view = "dope"; }
      return;
    }
    this.g = { type: "box", mode: e.shiftKey ? "add" : e.altKey ? "remove" : "set" };
    this.box = { x0: x, y0: y, x1: x, y1: y };
  }

  onMove(e) {
    const app = this.app;
    app.activeView = "dope";
    const [x, y] = this.pos(e);
    if (app.modal.active) return;
    const g = this.g, ag = app.gesture;
    if (ag && ag.type === "keys" && ag.view === "dope") {
      if (e.buttons & 2) { app.cancelGesture(); return; }
      app.moveKeyDrag(ag, x, y, e);
      return;
    }
    if (!g) { this.canvas.style.cursor = y < RULER_H && x >= NAMES_W ? "ew-resize" : (this.hitKey(x, y) ? "pointer" : "default"); return; }
    if (g.type === "pan") {
      app.view.pan(x - g.x, 0);
      this.scrollY = Math.min(Math.max(this.scrollY - (y - g.y), 0), this.maxScroll());
      g.x = x; g.y = y;
      app.render();
    } else if (g.type === "scrub") app.setPlayhead(app.snapFrame(this.xf(x)));
    else if (g.type === "range") app.timeline.setPreview(g.f0, Math.round(this.xf(x)));
    else if (g.type === "box") { this.box.x1 = x; this.box.y1 = y; app.render(); }
    else if (g.type === "toggle" && Math.hypot(x - g.x0, y - g.y0) > 3) {
      const h = g.hit;
      this.g = null;
      const anchor = h.name !== undefined ? { kind: "key", name: h.name, i: h.i } : (() => {
        const r = this.rows[h.row];
        for (const n of r.names) { const ch = app.channel(n); const i = ch.keyIndexNear(h.t); if (i < ch.nkeys && ch.t(i) === h.t) return { kind: "key", name: n, i }; }
        return null;
      })();
      if (anchor) {
        app.startKeyDrag(anchor, g.x0, g.y0);
        if (app.gesture) { app.gesture.timeOnly = true; app.gesture.view = "dope"; app.moveKeyDrag(app.gesture, x, y, e); }
      }
    }
  }

  onUp(e) {
    const app = this.app;
    try { this.canvas.releasePointerCapture(e.pointerId); } catch { /* released */ }
    const ag = app.gesture;
    if (ag && ag.type === "keys" && ag.view === "dope" && !ag.modal) { app.endKeyDrag(ag); return; }
    const g = this.g;
    this.g = null;
    if (!g) return;
    if (g.type === "box") { this.finishBox(g); this.box = null; app.render(); }
    else if (g.type === "range") {
      const pr = app.timeline.preview;
      if (!pr || pr[1] - pr[0] <= 1 && g.f0 === Math.round(this.xf(this.pos(e)[0]))) app.timeline.setPreview(g.old ? g.old[0] : null, g.old ? g.old[1] : null);
    } else if (g.type === "toggle") {
      const h = g.hit;
      if (h.name !== undefined) app.selectKey(h.name, h.i, g.mode || "toggle");
      else this.selectAt(this.rows[h.row], h.t, g.mode || "toggle");
    }
  }

  finishBox(g) {
    const app = this.app, b = this.box;
    const moved = Math.abs(b.x1 - b.x0) > 2 || Math.abs(b.y1 - b.y0) > 2;
    if (!moved) { if (g.mode === "set") app.clearSelection(); return; }
    const x0 = Math.max(Math.min(b.x0, b.x1), NAMES_W), x1 = Math.max(b.x0, b.x1);
    const ja = this.rowAt(Math.max(Math.min(b.y0, b.y1), TOP)), jb = this.rowAt(Math.max(b.y0, b.y1));
    const j0 = ja < 0 ? 0 : ja, j1 = jb < 0 ? this.rows.length - 1 : jb;
    if (g.mode === "set") { app.sel.clear(); app.hsel.clear(); app.activeKey = null; }
    const t0 = this.xf(x0) / app.fpu, t1 = this.xf(x1) / app.fpu;
    const names = new Set();
    for (let j = j0; j <= j1; j++) for (const n of this.rows[j].names) names.add(n);
    for (const n of names) {
      const ch = app.channel(n);
      if (!ch || !app.editableVisible(ch)) continue;
      let s = app.sel.get(n);
      for (let i = ch.keyIndexNear(t0); i < ch.nkeys && ch.t(i) <= t1; i++) {
        if (!s) { s = new Set(); app.sel.set(n, s); }
        if (g.mode === "remove") s.delete(i); else { s.add(i); app.activeKey = app.activeKey || { name: n, i }; }
      }
    }
    app.selectionChanged();
  }

  // the wheel scrolls the rows; with Ctrl or Shift it zooms time about the pointer
  onWheel(e) {
    e.preventDefault();
    const app = this.app;
    if (app.modal.active) return;
    const [x] = this.pos(e);
    const delta = e.deltaY || e.deltaX;
    if (e.ctrlKey || e.shiftKey || e.metaKey) {
      const k = Math.exp(-delta * (e.deltaMode === 1 ? 0.05 : 0.0015));
      app.view.zoomAt(x, app.view.h / 2, k, 1);
    } else this.scrollY = Math.min(Math.max(this.scrollY + delta * (e.deltaMode === 1 ? 20 : 1), 0), this.maxScroll());
    app.render();
  }

  // the row of a channel on screen (tests): client coordinates of a key's mark
  keyPos(name, i) {
    const j = this.rows.findIndex((r) => r.kind === "channel" && r.name === name);
    const r = this.canvas.getBoundingClientRect();
    const ch = this.app.channel(name);
    return { x: r.left + this.fx(ch.t(i) * this.app.fpu), y: r.top + this.rowY(j) + ROW_H / 2 };
  }
  rowPos(label, frame) {
    const j = this.rows.findIndex((r) => r.label === label && r.kind !== "channel");
    const r = this.canvas.getBoundingClientRect();
    return { x: r.left + this.fx(frame), y: r.top + this.rowY(j) + ROW_H / 2 };
  }
}

function lowerBound(a, x) {
  let lo = 0, hi = a.length;
  while (lo < hi) { const m = (lo + hi) >> 1; if (a[m] < x) lo = m + 1; else hi = m; }
  return lo;
}

function niceFrames(sx, minPx) {
  const raw = minPx / sx;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 5, 10]) if (m * p >= raw) return Math.max(m * p, 1);
  return Math.max(10 * p, 1);
}

function clip(ctx, text, w) {
  if (ctx.measureText(text).width <= w) return text;
  let s = text;
  while (s.length > 1 && ctx.measureText(s + "…").width > w) s = s.slice(0, -1);
  return s + "…";
}
