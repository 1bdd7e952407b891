// Drawing the graph: grid, curves (native Bézier from the server's control points), extrapolation,
// keys, handles, playhead, overlays, report spans. devicePixelRatio-aware; the channels that are
// not being dragged are cached in an offscreen layer so a drag only redraws what moves.

import { LINEAR, CYCLE, CYCLE_OFFSET, OSCILLATE, EXTEND, KEY_COLS } from "./model.js";
import { RULER_H, GUTTER_W, MARKER_BAND, niceStep, formatNumber, formatValue } from "./view.js";
import { Raster, ColumnPen, KeptColumns, Sprite, Row, rgbOf, pixel } from "./raster.js";

const C = {
  bg: "#1c1d20", plot: "#1e1f23", gridMinor: "#25262b", grid: "#2d2f35", zero: "#41444c",
  ruler: "#24252a", rulerText: "#9da1a9", rulerTick: "#3a3c43", gutter: "rgba(30,31,35,0.88)",
  label: "#8d919a", range: "rgba(90,140,255,0.035)", rangeEdge: "rgba(110,150,255,0.35)",
  playhead: "#4d8dff", playheadText: "#ffffff", keyFill: "#16171a", keyStroke: "#d8d8d8",
  keySel: "#ffae3d", keySelStroke: "#fff6e0", active: "#ffffff", box: "rgba(255,255,255,0.75)",
  boxFill: "rgba(120,160,255,0.10)", readonly: "#8a8d94", outside: "rgba(8,9,11,0.34)",
  marker: "rgba(255,255,255,0.16)", markerFlag: "#c9ccd3", markerText: "#c9ccd3",
  preview: "rgba(255,160,50,0.16)", previewEdge: "#d98a35",
};
const PLOT_RGB = 0x1e1f23;
// how far a zoom gesture scales the last full picture before the layer is traced afresh
const ZOOM_IN = 2.5, ZOOM_OUT = 0.7;  // C.plot: the colour the layer's strokes are pre-mixed over
export const HANDLE_COLORS = {
  free: "#cfcfcf", aligned: "#e07fe0", vector: "#74c96b", flat: "#58c1de", auto: "#e3ce5b",
  auto_clamped: "#ee7d66", catmull_rom: "#58c1de", cardinal: "#58c1de", tcb: "#58c1de",
  monotone: "#58c1de", natural: "#58c1de", plateau: "#58c1de",
};
const FONT = "11px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";
const FONT_B = "600 11px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";
const PLAYHEAD_LABEL_H = 16;  // the playhead value labels' boxes (px)

export class Renderer {
  constructor(canvas, app) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d", { alpha: false });
    this.app = app;
    this.dpr = 1;
    this.layer = document.createElement("canvas");
    this.lctx = this.layer.getContext("2d", { alpha: false });
    this.layerKey = "";
    this.frames = 0;
    this.dense = new Dense();
    this.liveDense = new Dense();
    this.raster = new Raster();
    this.pen = new ColumnPen();
    this.sprites = null;
    this.kept = new Map();   // channel -> its curve's column intervals (keyed, pre, post) from the last full drawing
  }

  resize() {
    const r = this.canvas.parentElement.getBoundingClientRect();
    if (r.width < 2 || r.height < 2) return false;  // hidden (the dope sheet alone): keep the size
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(Math.floor(r.width), 10), h = Math.max(Math.floor(r.height), 10);
    if (w === this.app.view.w && h === this.app.view.h && dpr === this.dpr && this.canvas.width) return false;
    this.dpr = dpr;
    this.app.view.w = w;
    this.app.view.h = h;
    for (const c of [this.canvas, this.layer]) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
    this.canvas.style.width = `${w}px`;
    this.canvas.style.height = `${h}px`;
    this.layerKey = "";
    this.scaleKey = "";
    return true;
  }

  // crisp 1-px lines: positions on device-pixel centres
  px(x) { const d = this.dpr; return (Math.round(x * d) + 0.5) / d; }

  draw() {
    const app = this.app, v = app.view, ctx = this.ctx, dpr = this.dpr;
    const key = [v.fx0, v.sx, v.vy0, v.sy, v.w, v.h, dpr, app.layerVersion].join(",");
    const scaled = key !== this.layerKey && app.zoomingNow && this.drawScaled(ctx);
    if (scaled) this.transient = true;
    else if (key !== this.layerKey) {
      this.transient = false;
      const t0 = performance.now();
      // a pan by whole device pixels moves the picture and draws only what came into view
      const scaleKey = [v.sx, v.sy, v.w, v.h, dpr, app.layerVersion, app.fpu, app.settings.normalize].join(",");
      const dx = (this.at ? this.at[0] - v.fx0 : 0) * v.sx * dpr, dy = (this.at ? v.vy0 - this.at[1] : 0) * v.sy * dpr;
      const rdx = Math.round(dx), rdy = Math.round(dy);
      if (this.at && scaleKey === this.scaleKey && Math.abs(dx - rdx) < 1e-3 && Math.abs(dy - rdy) < 1e-3
          && Math.abs(rdx) < this.layer.width / 2 && Math.abs(rdy) < this.layer.height / 2) this.shiftLayer(rdx, rdy);
      else this.drawLayer();
      this.scaleKey = scaleKey;
      this.at = [v.fx0, v.vy0];
      this.layerKey = key;
      this.layerMs = performance.now() - t0;
    }
    // the raster straight onto the frame (one copy), the few marks on top; with many selected
    // keys the marks are drawn once into the layer canvas, which is then copied
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (scaled) { /* drawn */ } else if (this.marksInLayer) ctx.drawImage(this.layer, 0, 0);
    else ctx.putImageData(this.raster.img, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    if (!this.marksInLayer) this.drawMarks(ctx, this.layerOrder());
    // channels being dragged: moved rigidly (every key of each: one pre-drawn image, shifted),
    // or drawn each frame (native paths for a few, pixel columns for many)
    const rigid = app.gesture && app.gesture.rigid ? this.rigid : null;
    if (rigid && rigid.key === app.gesture) {
      const [dx, dy] = app.gesture.offset || [0, 0];
      ctx.drawImage(rigid.canvas, dx - rigid.mx, dy - rigid.my, rigid.w, rigid.h);
    }
    const manyLive = !rigid && app.live.size > 4;
    if (manyLive) this.liveDense.begin(this.canvas.width, this.canvas.height);
    if (!rigid) {
      for (const ch of app.visibleChannels()) {
        if (app.live.has(ch.name)) this.drawChannel(ctx, ch, true, manyLive ? this.liveDense : null);
      }
      if (manyLive) this.liveDense.finish(ctx, v.w, v.h);
      if (manyLive) this.liveDense.begin(this.canvas.width, this.canvas.height);
      for (const ch of app.visibleChannels()) {
        if (app.live.has(ch.name)) this.drawKeys(ctx, ch, manyLive ? this.liveDense : null);
      }
      if (manyLive) this.liveDense.finish(ctx, v.w, v.h);
    }
    this.drawOverlays(ctx);
    this.drawMarkers(ctx);
    this.drawPlayhead(ctx);
    this.drawCursor(ctx);
    if (app.modal.active) this.drawModal(ctx, app.modal.g);
    if (app.box) this.drawBox(ctx, app.box);
    this.drawRuler(ctx);
    this.drawGutter(ctx);
    if (app.hover) this.drawHover(ctx, app.hover);
    this.frames++;
  }

  // During a zoom gesture: the last full picture of the layer scaled to the view (the transform
  // that takes the frames and values it was drawn for to where they are now), what it does not
  // cover in the plot's colour. False (the layer is traced afresh) when there is no such picture,
  // it shows another document or size, or it would be scaled beyond ZOOM_IN / ZOOM_OUT times in
  // either axis (blurred, or mostly blank): a long gesture is traced afresh now and then.
  drawScaled(ctx) {
    const v = this.app.view, s = this.full, d = this.dpr;
    if (!s || s.w !== v.w || s.h !== v.h || s.dpr !== d || s.version !== this.app.layerVersion) return false;
    const kx = v.sx / s.sx, ky = v.sy / s.sy;
    if (!(kx <= ZOOM_IN && ky <= ZOOM_IN && kx >= ZOOM_OUT && ky >= ZOOM_OUT)) return false;
    if (!this.transient) {
      // the picture: the layer canvas holds it already when the marks were drawn into it
      if (!this.marksInLayer) this.raster.put(this.lctx);
    }
    // x' = (fx0 - fx0') sx' + x kx;  y' = R + (vy0' - vy0) sy' + (y - R) ky  (CSS px; R the ruler)
    const ox = (s.fx0 - v.fx0) * v.sx, oy = RULER_H + (v.vy0 - s.vy0) * v.sy - RULER_H * ky;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = C.plot;
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.imageSmoothingEnabled = false;  // (a transient picture: the cheapest scaling)
    ctx.setTransform(kx, 0, 0, ky, ox * d, oy * d);
    ctx.drawImage(this.layer, 0, 0);
    ctx.imageSmoothingEnabled = true;
    return true;
  }

  // The cached layer (everything but what moves: dragged channels, playhead, ruler, overlays),
  // rasterised into device pixels by the page (raster.js): background, tints, grid, the curves
  // of every channel not being dragged, their unselected keys; then, natively on top, the few
  // things that need it (selected keys, handles, the active key).
  drawLayer() {
    const ctx = this.lctx, dpr = this.dpr;
    const R = this.raster, T = [performance.now()];
    R.begin(this.layer.width, this.layer.height);
    this.rasterBackground(R);
    T.push(performance.now());
    // unselected channels first, channels with a selection on top
    const order = this.layerOrder();
    this.pen.reset(this.layer.width, dpr);
    for (const ch of order) this.rasterChannel(R, ch);
    T.push(performance.now());
    const sp = this.keySprites();
    this.keyStyleKey = this.keyStyle(order);
    for (const ch of order) this.rasterKeys(R, ch, sp);
    T.push(performance.now());
    // selected keys and handles: on the frame (few of them), or in the layer canvas (many)
    this.marksInLayer = this.markCount(order) > 400;
    if (this.marksInLayer) { R.put(ctx); ctx.setTransform(dpr, 0, 0, dpr, 0, 0); this.drawMarks(ctx, order); }
    T.push(performance.now());
    this.layerPhases = { background: T[1] - T[0], curves: T[2] - T[1], keys: T[3] - T[2], marks: T[4] - T[3] };
    this.pictured();
    const drawn = new Set(order.map((c) => c.name));
    for (const n of [...this.kept.keys()]) if (!drawn.has(n)) this.kept.delete(n);
  }

  // How the keys of the view are drawn: smaller marks when many keys are in view (thousands over
  // many channels: the graph stays readable), and per channel whether its keys are too dense to
  // draw (rasterKeys). Sets this.smallKeys; returns a key that changes when any of it does.
  keyStyle(order) {
    const v = this.app.view;
    let inView = 0, dense = "";
    for (const ch of order) {
      const [ax, bx] = this.affine(ch);
      const n = ch.keyIndexNear((v.w - bx) / ax) - ch.keyIndexNear(-bx / ax);
      inView += n;
      const i0 = Math.max(ch.keyIndexNear((-8 - bx) / ax) - 1, 0), i1 = Math.min(ch.keyIndexNear((v.w + 8 - bx) / ax) + 1, ch.nkeys);
      dense += (i1 - i0) > v.w / 5 ? "1" : "0";
    }
    this.smallKeys = inView > 2500;
    return (this.smallKeys ? "s" : "n") + dense;
  }

  // the selected (and active) keys drawn natively, with the handles of selected keys
  markCount(order) {
    let n = 0;
    for (const ch of order) { const s = this.app.selectionOf(ch.name); if (s) n += s.size; }
    return n;
  }
  drawMarks(ctx, order) {
    const app = this.app;
    for (const ch of order) if (app.hasSelection(ch.name) || (app.activeKey && app.activeKey.name === ch.name)) this.drawKeys(ctx, ch, null, true);
  }

  // the layer drawn with the canvas's own strokes (the way it was drawn before raster.js; kept to
  // compare the two in the same page: window.mcEditor.app.renderer.drawLayerNative())
  drawLayerNative() {
    const app = this.app, ctx = this.lctx, v = app.view, dpr = this.dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = C.plot;
    ctx.fillRect(0, 0, v.w, v.h);
    this.drawKeyRange(ctx);
    this.drawGrid(ctx);
    this.drawReport(ctx);
    const order = app.visibleChannels().filter((c) => !app.live.has(c.name));
    order.sort((a, b) => (app.hasSelection(a.name) ? 1 : 0) - (app.hasSelection(b.name) ? 1 : 0));
    this.dense.begin(this.layer.width, this.layer.height);
    for (const ch of order) this.drawChannel(ctx, ch, false);
    this.dense.finish(ctx, v.w, v.h);
    this.dense.begin(this.layer.width, this.layer.height);
    for (const ch of order) this.drawKeys(ctx, ch, this.dense);
    this.dense.finish(ctx, v.w, v.h);
  }

  // The layer after a pan of (dx, dy) device pixels: the raster moved, the strips that came into
  // view drawn (within a clip: the tracing reaches a few pixels beyond them, so the strokes meet
  // exactly), the native marks on top again.
  shiftLayer(dx, dy) {
    const app = this.app, ctx = this.lctx, dpr = this.dpr, R = this.raster, W = this.layer.width, H = this.layer.height;
    const order = this.layerOrder();
    // a channel not traced in the last full drawing, or keys drawn otherwise now (marks smaller
    // or left out where dense): drawn afresh
    if (order.some((c) => !this.kept.has(c.name)) || this.keyStyle(order) !== this.keyStyleKey) { this.drawLayer(); return; }
    R.shift(dx, dy);
    // the curves' kept intervals move too; the columns that come into view are traced again
    // the new columns, and the old edge's (their strokes lacked the neighbours beyond the edge)
    const E = 3;
    const strip = dx > 0 ? [0, Math.min(W, dx + E)] : dx < 0 ? [Math.max(0, W + dx - E), W] : null;
    const pen = this.pen;
    pen.reset(W, dpr);
    for (const ch of order) {
      const k = this.kept.get(ch.name);
      for (const part of [k.keyed, k.pre, k.post]) part.shift(dx, dy);
      if (!strip) continue;
      const m = 8 * dpr, a = strip[0] - m, b = strip[1] + m;
      this.traceWindow(ch, [a / dpr, b / dpr], k, a, b);
    }
    // what came into view, and after a vertical move the band under the ruler (its grid rows are
    // not drawn and the report's strip stays at the top: neither moves with the picture)
    const rects = [];
    if (strip) rects.push([strip[0], 0, strip[1], H]);
    const band = (RULER_H + 3) * dpr;
    if (dy > 0) rects.push([0, 0, W, band + dy]);
    else if (dy < 0) rects.push([0, 0, W, band], [0, H + dy, W, H]);
    const sp = this.keySprites();
    for (const [x0, y0, x1, y1] of rects) {
      R.setClip(x0, y0, x1, y1);
      this.rasterBackground(R);
      for (const ch of order) this.strokeKept(R, ch);
      for (const ch of order) this.rasterKeys(R, ch, sp);
    }
    R.setClip(0, 0, W, H);
    if (this.marksInLayer) {
      R.put(ctx);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      this.drawMarks(ctx, order);
    }
    this.pictured();
  }

  // the layer is a full picture of the view as it is now (what a zoom gesture scales)
  pictured() {
    const v = this.app.view;
    this.full = { fx0: v.fx0, sx: v.sx, vy0: v.vy0, sy: v.sy, w: v.w, h: v.h, dpr: this.dpr, version: this.app.layerVersion };
  }

  // a channel traced over [x0, x1] CSS px into the pen; columns [a, b] (device) taken into its kept intervals
  traceWindow(ch, win, k, a, b) {
    const pen = this.pen;
    const [ax, bx, ay, by] = this.affine(ch);
    const tL = (win[0] - bx) / ax, tR = (win[1] - bx) / ax, e = ch.ends;
    if (e.t1 > tL && e.t0 < tR) {
      this.trace(pen, ch.segs, ch.segAt(Math.max(tL, e.t0)), ch.segAt(Math.min(tR, e.t1)), ax, bx, ay, by, false, true, pen);
    }
    k.keyed.merge(pen, Math.floor(a), Math.ceil(b));
    for (const side of ["post", "pre"]) {
      if (side === "post" ? (tR > e.t1) : (tL < e.t0)) this.extrap(pen, ch, side, ax, bx, ay, by, tL, tR, pen);
      k[side].merge(pen, Math.floor(a), Math.ceil(b));
    }
  }

  layerOrder() {
    const app = this.app;
    const order = app.visibleChannels().filter((c) => !app.live.has(c.name));
    order.sort((a, b) => (app.hasSelection(a.name) ? 1 : 0) - (app.hasSelection(b.name) ? 1 : 0));
    return order;
  }

  // key range and preview-range tints, the grid, the report's spans, into the raster (within its
  // clip): every row is one of a few templates (plain, or one of the horizontal lines), copied.
  // The templates are made once per view (a pan's strips and bands share them).
  rasterBackground(R) {
    const app = this.app, v = app.view, d = this.dpr, W = this.layer.width, H = this.layer.height;
    const key = [v.fx0, v.sx, v.vy0, v.sy, W, H, d, app.layerVersion].join(",");
    if (!this._bg || this._bg.key !== key) this._bg = this.backgroundPlan(key);
    const bg = this._bg, cl = R.clip;
    R.rows(bg.templates, bg.kind);
    for (let i = 0; i < bg.strips.length; i += 3) {
      const x0 = bg.strips[i], w = bg.strips[i + 1], err = bg.strips[i + 2];
      if (x0 + w < cl[0] || x0 >= cl[2]) continue;
      R.rect(x0, bg.top, x0 + w, bg.top + 3 * d, err ? 0xff6e6e : 0xffb95a, err ? 0.85 : 0.7);
    }
  }

  backgroundPlan(key) {
    const app = this.app, v = app.view, d = this.dpr, H = this.layer.height, W = this.layer.width, top = RULER_H * d;
    const col = (x) => pixel(x * d);
    const pre = new Row(W, rgbOf(C.plot));
    const r = app.keyRange();
    if (r) pre.range(v.fx(r[0]) * d, v.fx(r[1]) * d, 0x5a8cff, 0.035);
    const pr = app.timeline.preview;
    if (pr) {
      const a = v.fx(pr[0]) * d, b = v.fx(pr[1]) * d;
      if (a > 0) pre.range(0, a, 0x08090b, 0.34);
      if (b < W) pre.range(b, W, 0x08090b, 0.34);
    }
    const [f0, f1] = v.frameRange();
    const fs = niceStep(v.sx, 64);
    const fMinor = fs / (String(fs).startsWith("2") ? 4 : 5);
    if (fMinor * v.sx >= 10) for (let f = Math.ceil(f0 / fMinor) * fMinor; f <= f1; f += fMinor) pre.col(col(v.fx(f)), rgbOf(C.gridMinor));
    for (let f = Math.ceil(f0 / fs) * fs; f <= f1; f += fs) pre.col(col(v.fx(f)), rgbOf(C.grid));
    // rows: 0 plain, 1 minor line, 2 line, 3 zero line, 4 dashed (normalised view's +-1)
    const kind = new Uint8Array(H);
    const mark = (y, k) => { const row = col(v.vy(y)); if (row >= top && row < H) kind[row] = k; };
    const vs = niceStep(v.sy, 42);
    const [a, b] = v.valueRange();
    if ((vs / 5) * v.sy >= 10) for (let y = Math.ceil(a / (vs / 5)) * (vs / 5); y <= b; y += vs / 5) mark(y, 1);
    for (let y = Math.ceil(a / vs) * vs; y <= b; y += vs) mark(y, 2);
    mark(0, 3);
    if (app.settings.normalize) { mark(-1, 4); mark(1, 4); }
    const dash = pre.copy();
    for (let x = 0; x < W; x += 8 * d) dash.range(x, x + 4 * d, rgbOf(C.zero), 1);
    const templates = [pre.copy(), new Row(W, rgbOf(C.gridMinor)), new Row(W, rgbOf(C.grid)), new Row(W, rgbOf(C.zero)), dash];
    // the report's spans (as drawReport): shading over every kind of row, a strip along the top
    // (x, width, is an error) for the spans in view
    const strips = [];
    if (app.settings.report && app.report && app.report.length) {
      const focus = app.focusChannels(1000).map((c) => c.channel);
      const visn = new Set(focus.length ? focus : app.visibleChannels().map((c) => c.channel));
      const strong = focus.length > 0 && (focus.length < app.visibleChannels().length || focus.length === 1);
      for (const sp of app.report) {
        if (sp.channel && !visn.has(sp.channel)) continue;
        const x0 = v.fx(sp.f0) * d, w = Math.max((v.fx(sp.f1) - v.fx(sp.f0)) * d, 2 * d);
        if (x0 + w < 0 || x0 >= W) continue;
        const err = sp.severity === "error";
        if (strong) for (const t of templates) t.range(x0, x0 + w, err ? 0xff5a5a : 0xffb046, err ? 0.09 : 0.055);
        strips.push(x0, w, err ? 1 : 0);
      }
    }
    return { key, top, kind, templates: templates.map((t) => t.u), strips };
  }

  // one channel's curve over the whole view (keyed range, then its fainter extrapolation), traced
  // into the column pen, stroked, and kept (a part out of view is kept empty)
  rasterChannel(R, ch) {
    const app = this.app, v = app.view, pen = this.pen;
    const [ax, bx, ay, by] = this.affine(ch);
    const rgb = rgbOf(app.colorOf(ch.name));
    const selected = app.hasSelection(ch.name);
    const locked = app.isLocked(ch.name);
    const tL = -bx / ax, tR = (v.w - bx) / ax;
    const e = ch.ends, k = this.keptOf(ch.name);
    if (e.t1 > tL && e.t0 < tR) {
      const i0 = ch.segAt(Math.max(tL, e.t0)), i1 = ch.segAt(Math.min(tR, e.t1));
      this.trace(pen, ch.segs, i0, i1, ax, bx, ay, by, false, true, pen);
      pen.stroke(R, selected ? 2 : 1.5, rgb, locked ? 0.45 : selected ? 1 : 0.85, PLOT_RGB, k.keyed);
    } else k.keyed.clear();
    for (const side of ["post", "pre"]) {
      if (side === "post" ? !(tR > e.t1) : !(tL < e.t0)) { k[side].clear(); continue; }
      this.extrap(pen, ch, side, ax, bx, ay, by, tL, tR, pen);
      pen.stroke(R, 1.25, rgb, locked ? 0.3 : 0.5, PLOT_RGB, k[side]);
    }
  }

  keptOf(name) {
    let k = this.kept.get(name);
    const W = this.layer.width;
    if (!k || k.keyed.w !== W) { k = { keyed: new KeptColumns(W), pre: new KeptColumns(W), post: new KeptColumns(W) }; this.kept.set(name, k); }
    return k;
  }

  // a channel's strokes from its kept intervals (after a pan), within the raster's clip
  strokeKept(R, ch) {
    const app = this.app, k = this.kept.get(ch.name);
    if (!k) return;
    // (a band of rows: only the curves that reach it)
    const ya = R.clip[1], yb = R.clip[3], r = 1.5 * this.dpr;
    if (!k.keyed.reaches(ya, yb, r) && !k.pre.reaches(ya, yb, r) && !k.post.reaches(ya, yb, r)) return;
    const rgb = rgbOf(app.colorOf(ch.name)), selected = app.hasSelection(ch.name), locked = app.isLocked(ch.name);
    k.keyed.stroke(R, this.dpr, selected ? 2 : 1.5, rgb, locked ? 0.45 : selected ? 1 : 0.85, PLOT_RGB);
    for (const side of ["post", "pre"]) k[side].stroke(R, this.dpr, 1.25, rgb, locked ? 0.3 : 0.5, PLOT_RGB);
  }

  keySprites() {
    const d = this.dpr;
    if (this.sprites && this.sprites.dpr === d) return this.sprites;
    const circle = (alpha) => new Sprite(10, d, (c, m) => {
      c.globalAlpha = alpha; c.lineWidth = 1; c.fillStyle = C.keyFill; c.strokeStyle = C.keyStroke;
      c.beginPath(); c.arc(m, m, 3.4, 0, 2 * Math.PI); c.fill(); c.stroke();
    });
    const small = (alpha) => new Sprite(7, d, (c, m) => {
      c.globalAlpha = alpha; c.lineWidth = 1; c.fillStyle = C.keyFill; c.strokeStyle = C.keyStroke;
      c.beginPath(); c.arc(m, m, 2.2, 0, 2 * Math.PI); c.fill(); c.stroke();
    });
    const square = (alpha) => new Sprite(8, d, (c, m) => {
      c.globalAlpha = alpha; c.lineWidth = 1; c.fillStyle = C.plot; c.strokeStyle = C.readonly;
      c.beginPath(); c.rect(m - 2.5, m - 2.5, 5, 5); c.fill(); c.stroke();
    });
    this.sprites = { dpr: d, key: circle(1), keyLocked: circle(0.5), dual: small(1), dualLocked: small(0.5), ro: square(1), roLocked: square(0.5) };
    return this.sprites;
  }

  // the unselected keys of a channel (none where denser than one per 5 px), dense selected keys as
  // dots; only those whose marks reach the raster's clip
  rasterKeys(R, ch, sp) {
    const app = this.app, v = app.view, d = this.dpr;
    const [ax, bx, ay, by] = this.affine(ch);
    const tL = (-8 - bx) / ax, tR = (v.w + 8 - bx) / ax;
    let i0 = Math.max(ch.keyIndexNear(tL) - 1, 0), i1 = Math.min(ch.keyIndexNear(tR) + 1, ch.nkeys);
    const sel = app.selectionOf(ch.name);
    const dense = (i1 - i0) > v.w / 5;
    const cl = R.clip;
    if (cl[0] > 0 || cl[2] < this.layer.width) {
      i0 = Math.max(i0, ch.keyIndexNear((cl[0] / d - 8 - bx) / ax) - 1);
      i1 = Math.min(i1, ch.keyIndexNear((cl[2] / d + 8 - bx) / ax) + 1);
    }
    const k = this.kept.get(ch.name);
    if (k && (cl[1] > 0 || cl[3] < this.layer.height) && !k.keyed.reaches(cl[1], cl[3], 6 * d)) {
      // a band of rows the curve does not reach: only the keys beyond the view's sides (not on
      // its columns, whose curve values are kept) may still put a mark there
      let near = false;
      const hits = (i) => {
        const ys = [ay * ch.v(i) + by, ch.editable && ch.dual(i) ? ay * ch.vin(i) + by : NaN];
        for (const y of ys) if (y * d + 6 * d >= cl[1] && y * d - 6 * d < cl[3]) near = true;
      };
      for (let i = i0; i < i1 && ax * ch.t(i) + bx < 0; i++) hits(i);
      for (let i = i1 - 1; i >= i0 && ax * ch.t(i) + bx >= v.w; i--) hits(i);
      if (!near) return;
    }
    const K = ch.keys, locked = app.isLocked(ch.name);
    if (dense) {
      if (!sel || !sel.size) return;
      const r = Math.max(1, Math.round(1.5 * d));
      for (let i = i0; i < i1; i++) {
        if (!sel.has(i)) continue;
        const x = pixel((ax * K[i * KEY_COLS] + bx) * d), y = pixel((ay * K[i * KEY_COLS + 1] + by) * d);
        R.rect(x - r, y - r, x + r + 1, y + r + 1, 0xffae3d, 1);
      }
      return;
    }
    const mark = !ch.editable ? (locked ? sp.roLocked : sp.ro)
      : this.smallKeys ? (locked ? sp.dualLocked : sp.dual) : (locked ? sp.keyLocked : sp.key);
    for (let i = i0; i < i1; i++) {
      if (sel && sel.has(i)) continue;  // drawn natively on top (an unselected active key: both)
      const x = ax * K[i * KEY_COLS] + bx, y = ay * K[i * KEY_COLS + 1] + by;
      R.sprite(mark, x * d, y * d);
      if (ch.editable && ch.dual(i)) R.sprite(locked ? sp.dualLocked : sp.dual, x * d, (ay * ch.vin(i) + by) * d);
    }
  }

  // Pre-draw the channels of a rigid drag (every key of each moves by the same screen offset)
  // into an image with a margin of half the view on each side, drawn shifted each frame.
  prepareRigid(gesture, channels) {
    const app = this.app, v = app.view, dpr = this.dpr;
    const mx = Math.round(v.w / 2), my = Math.round(v.h / 2);
    const r = this.rigid || (this.rigid = { canvas: document.createElement("canvas"), dense: new Dense() });
    const W = v.w + 2 * mx, H = v.h + 2 * my;
    r.canvas.width = Math.round(W * dpr); r.canvas.height = Math.round(H * dpr);
    Object.assign(r, { mx, my, w: W, h: H, key: gesture });
    const ctx = r.canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const saved = v.snapshot(), sw = v.w, sh = v.h;
    v.fx0 -= mx / v.sx; v.vy0 += my / v.sy; v.w = W; v.h = H;
    try {
      r.dense.begin(r.canvas.width, r.canvas.height);
      for (const ch of channels) this.drawChannel(ctx, ch, false, null, r.dense);
      r.dense.finish(ctx, W, H);
      r.dense.begin(r.canvas.width, r.canvas.height);
      for (const ch of channels) this.drawKeys(ctx, ch, r.dense);
      r.dense.finish(ctx, W, H);
    } finally {
      v.restore(saved); v.w = sw; v.h = sh;
      this._cols = null;
    }
  }

  drawKeyRange(ctx) {
    const app = this.app, v = app.view;
    const r = app.keyRange();
    if (!r) return;
    const x0 = v.fx(r[0]), x1 = v.fx(r[1]);
    ctx.fillStyle = C.range;
    ctx.fillRect(x0, RULER_H, x1 - x0, v.h - RULER_H);
    // outside the preview range the graph is dimmed (as Blender does)
    const pr = app.timeline.preview;
    if (pr) {
      const a = v.fx(pr[0]), b = v.fx(pr[1]);
      ctx.fillStyle = C.outside;
      if (a > 0) ctx.fillRect(0, RULER_H, a, v.h - RULER_H);
      if (b < v.w) ctx.fillRect(b, RULER_H, v.w - b, v.h - RULER_H);
    }
  }

  // Timeline markers: a faint line through the graph, a flag and its name in the bottom band
  drawMarkers(ctx) {
    const app = this.app, v = app.view, tl = app.timeline;
    if (!tl.markers.length) return;
    const g = app.gesture && app.gesture.type === "marker" && app.gesture.moved ? app.gesture : null;
    const y1 = v.h - MARKER_BAND;
    ctx.font = FONT;
    ctx.textBaseline = "middle";
    ctx.textAlign = "left";
    // left to right: a label may reach the next marker's flag, shortened with an ellipsis to fit
    // (left out where not even a few letters fit); the labels drawn are kept for the tests
    const shown = tl.markers.map((m) => ({ m, f: g && g.marker === m ? g.frame : m.frame }));
    shown.sort((a, b) => a.f - b.f);
    this.markerLabels = [];
    for (let j = 0; j < shown.length; j++) {
      const { m, f } = shown[j];
      const x = this.px(v.fx(f));
      const next = j + 1 < shown.length ? this.px(v.fx(shown[j + 1].f)) - 7 : Infinity;
      if (x < -200 || x > v.w + 4) continue;
      const current = Math.round(tl.frame) === f;
      ctx.strokeStyle = current ? "rgba(255,255,255,0.45)" : C.marker;
      ctx.lineWidth = 1;
      ctx.setLineDash([3, 4]);
      ctx.beginPath(); ctx.moveTo(x, RULER_H); ctx.lineTo(x, y1); ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = current ? "#ffffff" : C.markerFlag;
      ctx.beginPath();
      ctx.moveTo(x - 5, y1 + 2); ctx.lineTo(x + 5, y1 + 2); ctx.lineTo(x + 5, y1 + 9); ctx.lineTo(x, y1 + 14); ctx.lineTo(x - 5, y1 + 9);
      ctx.closePath();
      ctx.fill();
      const text = m.name ? fitText(ctx, m.name, next - (x + 8) - 8) : "";
      if (text) {
        const w = ctx.measureText(text).width;
        ctx.fillStyle = "rgba(20,21,24,0.78)";
        ctx.fillRect(x + 8, y1 + 2, w + 8, 13);
        ctx.fillStyle = current ? "#ffffff" : C.markerText;
        ctx.fillText(text, x + 12, y1 + 9);
        this.markerLabels.push({ name: m.name, text, x0: x + 8, x1: x + 16 + w });
      }
    }
  }

  drawGrid(ctx) {
    const v = this.v = this.app.view;
    const [f0, f1] = v.frameRange();
    const fs = niceStep(v.sx, 64);
    const fMinor = fs / (String(fs).startsWith("2") ? 4 : 5);
    ctx.lineWidth = 1 / this.dpr;
    const lines = (step, color, vertical) => {
      ctx.strokeStyle = color;
      ctx.beginPath();
      if (vertical) {
        for (let f = Math.ceil(f0 / step) * step; f <= f1; f += step) {
          const x = this.px(v.fx(f));
          ctx.moveTo(x, RULER_H); ctx.lineTo(x, v.h);
        }
      } else {
        const [a, b] = v.valueRange();
        for (let y = Math.ceil(a / step) * step; y <= b; y += step) {
          const yy = this.px(v.vy(y));
          ctx.moveTo(0, yy); ctx.lineTo(v.w, yy);
        }
      }
      ctx.stroke();
    };
    if (fMinor * v.sx >= 10) lines(fMinor, C.gridMinor, true);
    lines(fs, C.grid, true);
    const vs = niceStep(v.sy, 42);
    if ((vs / 5) * v.sy >= 10) lines(vs / 5, C.gridMinor, false);
    lines(vs, C.grid, false);
    // zero line (and +-1 in normalised view)
    ctx.strokeStyle = C.zero;
    ctx.beginPath();
    const z = this.px(v.vy(0));
    ctx.moveTo(0, z); ctx.lineTo(v.w, z);
    ctx.stroke();
    if (this.app.settings.normalize) {
      ctx.setLineDash([4, 4]);
      ctx.beginPath();
      for (const y of [-1, 1]) { const yy = this.px(v.vy(y)); ctx.moveTo(0, yy); ctx.lineTo(v.w, yy); }
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }

  drawReport(ctx) {
    const app = this.app, v = app.view;
    if (!app.settings.report || !app.report || !app.report.length) return;
    const focus = app.focusChannels(1000).map((c) => c.channel);
    const vis = new Set(focus.length ? focus : app.visibleChannels().map((c) => c.channel));
    // the spans of the channels in focus are shaded; with nothing in focus, a strip marks them
    const strong = focus.length > 0 && (focus.length < app.visibleChannels().length || focus.length === 1);
    for (const s of app.report) {
      if (s.channel && !vis.has(s.channel)) continue;
      const x0 = v.fx(s.f0), x1 = v.fx(s.f1);
      const w = Math.max(x1 - x0, 2);
      const err = s.severity === "error";
      if (strong) {
        ctx.fillStyle = err ? "rgba(255,90,90,0.09)" : "rgba(255,176,70,0.055)";
        ctx.fillRect(x0, RULER_H, w, v.h - RULER_H);
      }
      ctx.fillStyle = err ? "rgba(255,110,110,0.85)" : "rgba(255,185,90,0.7)";
      ctx.fillRect(x0, RULER_H, w, 3);
    }
  }

  // screen affine of a channel: X = ax t + bx, Y = ay v + by
  affine(ch) {
    const app = this.app, v = app.view, d = app.disp(ch);
    const ax = app.fpu * v.sx, ay = -d.scale * v.sy;
    let bx = -v.fx0 * v.sx, by = RULER_H + (v.vy0 + d.offset * d.scale) * v.sy;
    if (ch.shift) { bx += ax * ch.shift[0]; by += ay * ch.shift[1]; }
    return [ax, bx, ay, by];
  }

  drawChannel(ctx, ch, live, liveDense = null, layerDense = null) {
    const app = this.app, v = app.view;
    const [ax, bx, ay, by] = this.affine(ch);
    const color = app.colorOf(ch.name);
    const selected = app.hasSelection(ch.name) || live;
    const locked = app.isLocked(ch.name);
    const tL = (0 - bx) / ax, tR = (v.w - bx) / ax;
    const e = ch.ends;
    ctx.lineJoin = "round";
    ctx.lineCap = "round";
    ctx.strokeStyle = color;
    // dense parts go to per-pixel columns, rasterised directly (only in the cached layer: a
    // dragged channel is one channel, its path is cheap)
    const dense = live ? liveDense : (layerDense || this.dense);
    const cols = dense ? this.columns() : null;
    // keyed range
    const lw = selected ? 2 : 1.5;
    const alpha = locked ? 0.45 : selected ? 1 : 0.85;
    ctx.globalAlpha = alpha;
    ctx.lineWidth = lw;
    if (e.t1 > tL && e.t0 < tR) {
      ctx.beginPath();
      const i0 = ch.segAt(Math.max(tL, e.t0)), i1 = ch.segAt(Math.min(tR, e.t1));
      this.trace(ctx, ch.segs, i0, i1, ax, bx, ay, by, false, true, cols);
      ctx.stroke();
      if (cols) cols.flush(dense, color, alpha, lw);
    }
    // extrapolation, fainter
    const ealpha = locked ? 0.3 : 0.5;
    ctx.globalAlpha = ealpha;
    ctx.lineWidth = 1.25;
    for (const side of ["post", "pre"]) {
      if (side === "post" ? !(tR > e.t1) : !(tL < e.t0)) continue;
      ctx.beginPath();
      this.extrap(ctx, ch, side, ax, bx, ay, by, tL, tR, cols);
      ctx.stroke();
      if (cols) cols.flush(dense, color, ealpha, 1.25);
    }
    ctx.globalAlpha = 1;
  }

  columns() {
    const w = this.app.view.w;
    if (!this._cols || this._cols.cssW !== w || this._cols.dpr !== this.dpr) this._cols = new Columns(w, this.dpr);
    return this._cols;
  }

  // Trace Bézier rows i0..i1 of S with the affine (ax, bx, ay, by); reversed: from i1 down to i0
  // with each row's control points reversed (a reflected repetition). Segments narrower than
  // 2 px go into per-pixel columns (min/max, drawn as one filled span per column: the level of
  // detail for dense channels); the others are native Bézier curves; jumps between rows become
  // vertical lines.
  trace(ctx, S, i0, i1, ax, bx, ay, by, reversed, start, cols) {
    let lx = NaN, ly = NaN, pen = false;
    const n = i1 - i0 + 1;
    for (let k = 0; k < n; k++) {
      const s = reversed ? i1 - k : i0 + k, o = s * 8;
      let X0 = ax * S[o] + bx, X1 = ax * S[o + 1] + bx, X2 = ax * S[o + 2] + bx, X3 = ax * S[o + 3] + bx;
      let Y0 = ay * S[o + 4] + by, Y1 = ay * S[o + 5] + by, Y2 = ay * S[o + 6] + by, Y3 = ay * S[o + 7] + by;
      if (reversed) {
        [X0, X3] = [X3, X0]; [X1, X2] = [X2, X1];
        [Y0, Y3] = [Y3, Y0]; [Y1, Y2] = [Y2, Y1];
      }
      const w = Math.abs(X3 - X0);
      if (cols && w < 2) {
        const ym = (Y0 + 3 * Y1 + 3 * Y2 + Y3) / 8;
        let lo = Math.min(Y0, Y3, ym), hi = Math.max(Y0, Y3, ym);
        if (k > 0) { lo = Math.min(lo, ly); hi = Math.max(hi, ly); }
        cols.add(Math.min(X0, X3), Math.max(X0, X3), lo, hi);
        pen = false;
      } else {
        if (!pen) {
          if (k === 0) { if (start) ctx.moveTo(X0, Y0); else ctx.lineTo(X0, Y0); }
          else { ctx.moveTo(lx, ly); ctx.lineTo(X0, Y0); }
          pen = true;
        } else if (Math.abs(Y0 - ly) > 0.01 || Math.abs(X0 - lx) > 0.01) ctx.lineTo(X0, Y0);
        if (w < 1) ctx.lineTo(X3, Y3);
        else if (w < 3) ctx.lineTo((X0 + 3 * X1 + 3 * X2 + X3) / 8, (Y0 + 3 * Y1 + 3 * Y2 + Y3) / 8), ctx.lineTo(X3, Y3);
        else ctx.bezierCurveTo(X1, Y1, X2, Y2, X3, Y3);
      }
      lx = X3; ly = Y3;
    }
    if (!pen && n > 0) ctx.moveTo(lx, ly);
  }

  // The extrapolation of one side over [tL, tR], traced from left to right: the post side starts
  // at the last key, the pre side where it enters the view (a pen that started at the first key
  // would draw a line back across the repetitions). Sampled parts (dense cycles, extend) take
  // their samples on a grid of whole multiples of a step in time, so a view panned by whole
  // pixels traces the same polyline (the layer then moves its picture and traces only the new
  // columns; see raster.js).
  extrap(ctx, ch, side, ax, bx, ay, by, tL, tR, cols = null) {
    const e = ch.ends, r = e[side], t0 = e.t0, t1 = e.t1, P = t1 - t0;
    const post = side === "post";
    const anchor = post ? t1 : t0;
    const edge = post ? tR : tL;
    const endY = post ? ch.segs[(ch.nseg - 1) * 8 + 7] : ch.segs[4];
    const X = (t) => ax * t + bx;
    let started = false;
    const to = (x, y) => { if (started) ctx.lineTo(x, y); else { ctx.moveTo(x, y); started = true; } };
    const line = (value, slope, from, until) => {
      to(X(from), ay * (value + slope * (from - anchor)) + by);
      to(X(until), ay * (value + slope * (until - anchor)) + by);
    };
    // samples of the evaluator over [a, b] (a < b), at a and b and at the multiples of step between
    const sampled = (a, b, step) => {
      to(X(a), ay * ch.evaluate(a) + by);
      for (let k = Math.floor(a / step) + 1, t = k * step; t < b; k++, t = k * step) to(X(t), ay * ch.evaluate(t) + by);
      to(X(b), ay * ch.evaluate(b) + by);
    };
    if (post) to(X(anchor), ay * endY + by);
    const cyclic = r.mode === CYCLE || r.mode === CYCLE_OFFSET || r.mode === OSCILLATE;
    if (cyclic && P > 0) {
      const K = r.count > 0 ? r.count : Infinity;
      const dist = Math.abs(edge - anchor);
      const kMax = Math.min(K, Math.ceil(dist / P));
      const tooDense = P * ax < 1.5;
      const beyond = Number.isFinite(K) && dist > K * P;
      const from = post ? t1 + K * P : t0 - K * P;
      const slope = r.beyond === LINEAR ? r.slope : 0;
      // before the counted repetitions (pre side): the line from the view's edge to where they begin
      if (!post && beyond) line(r.value, slope, edge, from);
      const kFirst = Math.max(1, Math.floor(((post ? tL - t1 : t0 - tR)) / P));
      const reps = [];
      for (let k = kFirst; k <= kMax && reps.length < 400; k++) reps.push(k);
      if (!post) reps.reverse();
      if (tooDense) {
        // too many repetitions to trace: sample the evaluator every 2 px
        const a = post ? t1 : Math.max(tL, t0 - kMax * P), b = post ? Math.min(tR, t1 + kMax * P) : t0;
        const lo = Math.max(a, tL - 4 / ax), hi = Math.min(b, tR + 4 / ax);
        if (hi > lo) sampled(lo, hi, 2 / ax);
      } else {
        for (const k of reps) {
          const refl = r.mode === OSCILLATE && k % 2 === 1;
          const off = r.mode === CYCLE_OFFSET ? (post ? k * e.delta : -k * e.pre_delta) : 0;
          // time transform t = st * tm + a
          let st = 1, a;
          if (post) { if (refl) { st = -1; a = 2 * t1 + (k - 1) * P; } else a = k * P; }
          else if (refl) { st = -1; a = 2 * t0 - (k - 1) * P; } else a = -k * P;
          const AX = ax * st, BX = ax * a + bx, BY = ay * off + by;
          // the visible part of this repetition, in mapped time
          let m0 = st > 0 ? tL - a : a - tR, m1 = st > 0 ? tR - a : a - tL;
          m0 = Math.max(m0, t0); m1 = Math.min(m1, t1);
          if (m1 < m0) continue;
          const i0 = ch.segAt(m0), i1 = ch.segAt(m1);
          this.trace(ctx, ch.segs, i0, i1, AX, BX, ay, BY, st < 0, !started, cols);
          started = true;
        }
      }
      if (post && beyond) line(r.value, slope, from, edge);
      return;
    }
    if (r.mode === EXTEND) {
      const step = 3 / ax, a = Math.min(anchor, edge), b = Math.max(anchor, edge);
      const lo = Math.max(a, tL - 2 * step), hi = Math.min(b, tR + 2 * step);
      if (hi > lo) sampled(lo, hi, step);
      if (!post) to(X(anchor), ay * endY + by);
      return;
    }
    // linear, or constant (and cycles of a zero-length range)
    const slope = r.mode === LINEAR ? r.slope : 0;
    if (post) line(r.value, slope, anchor, edge);
    else { line(r.value, slope, edge, anchor); to(X(anchor), ay * endY + by); }
  }

  // keys (and the handles of selected keys) drawn natively; selectedOnly: just the selected and the
  // active keys and the handles (the raster drew the others)
  drawKeys(ctx, ch, raster = null, selectedOnly = false) {
    const app = this.app, v = app.view;
    const [ax, bx, ay, by] = this.affine(ch);
    const tL = (-8 - bx) / ax, tR = (v.w + 8 - bx) / ax;
    const i0 = Math.max(ch.keyIndexNear(tL) - 1, 0), i1 = Math.min(ch.keyIndexNear(tR) + 1, ch.nkeys);
    const sel = app.selectionOf(ch.name);
    const dense = (i1 - i0) > v.w / 5;
    const K = ch.keys;
    const locked = app.isLocked(ch.name);
    // handles of selected keys (not where keys are denser than one per 5 px: clutter)
    if (ch.editable && sel && sel.size && !locked && !dense) {
      for (const i of sel) {
        if (i < i0 || i >= i1) continue;
        this.drawHandles(ctx, ch, i, ax, bx, ay, by);
      }
    }
    const r = 3.4;
    if (dense && raster && sel && sel.size) {
      // dense selected keys: small squares straight into the pixel raster
      const d = this.dpr;
      for (let i = i0; i < i1; i++) {
        if (!sel.has(i)) continue;
        raster.dot(Math.round((ax * K[i * KEY_COLS] + bx) * d), Math.round((ay * K[i * KEY_COLS + 1] + by) * d),
          0xffae3d, Math.max(1, Math.round(1.5 * d)));
      }
    }
    const unsel = new Path2D(), selp = new Path2D();
    for (let i = i0; i < i1; i++) {
      const isSel = sel && sel.has(i);
      if (dense && (!isSel || raster)) continue;
      if (selectedOnly && ((!isSel && !(app.activeKey && app.activeKey.name === ch.name && app.activeKey.i === i)) || dense)) continue;
      const x = ax * K[i * KEY_COLS] + bx, y = ay * K[i * KEY_COLS + 1] + by;
      const p = isSel ? selp : unsel;
      if (!ch.editable) { p.rect(x - 2.5, y - 2.5, 5, 5); continue; }
      p.moveTo(x + r, y);
      p.arc(x, y, r, 0, 2 * Math.PI);
      if (ch.dual(i)) {
        const yi = ay * ch.vin(i) + by;
        p.moveTo(x + 2.2, yi);
        p.arc(x, yi, 2.2, 0, 2 * Math.PI);
      }
    }
    ctx.lineWidth = 1;
    ctx.globalAlpha = locked ? 0.5 : 1;
    ctx.fillStyle = ch.editable ? C.keyFill : C.plot;
    ctx.strokeStyle = ch.editable ? C.keyStroke : C.readonly;
    ctx.fill(unsel);
    ctx.stroke(unsel);
    ctx.fillStyle = C.keySel;
    ctx.strokeStyle = C.keySelStroke;
    ctx.fill(selp);
    ctx.stroke(selp);
    const act = app.activeKey;
    if (act && act.name === ch.name && act.i < ch.nkeys) {
      const x = ax * ch.t(act.i) + bx, y = ay * ch.v(act.i) + by;
      ctx.strokeStyle = C.active;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.arc(x, y, r + 2.2, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  }

  drawHandles(ctx, ch, i, ax, bx, ay, by) {
    const app = this.app;
    const t = ch.t(i);
    const x = ax * t + bx;
    for (const side of ["in", "out"]) {
      if (side === "in" ? !ch.hasInHandle(i) : !ch.hasOutHandle(i)) continue;
      const [dt, dv] = side === "in" ? ch.hin(i) : ch.hout(i);
      const v0 = side === "in" ? ch.vin(i) : ch.v(i);
      const y = ay * v0 + by;
      const hx = ax * (t + dt) + bx, hy = ay * (v0 + dv) + by;
      const mode = side === "in" ? ch.inMode(i) : ch.outMode(i);
      const color = HANDLE_COLORS[mode] || "#ccc";
      const hsel = app.isHandleSelected(ch.name, i, side);
      ctx.strokeStyle = color;
      ctx.globalAlpha = 0.9;
      ctx.lineWidth = 1.25;
      ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(hx, hy); ctx.stroke();
      ctx.globalAlpha = 1;
      ctx.beginPath(); ctx.arc(hx, hy, hsel ? 3.6 : 3, 0, 2 * Math.PI);
      ctx.fillStyle = hsel ? "#ffffff" : C.keyFill;
      ctx.fill();
      ctx.lineWidth = 1.25;
      ctx.stroke();
    }
  }

  drawPlayhead(ctx) {
    const app = this.app, v = app.view;
    const x = this.px(v.fx(app.playhead));
    ctx.strokeStyle = C.playhead;
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(x, RULER_H); ctx.lineTo(x, v.h); ctx.stroke();
    // values where the playhead crosses the curves of the channels in focus
    const focus = app.focusChannels(10);
    ctx.font = FONT;
    ctx.textBaseline = "middle";
    const t = app.playhead / app.fpu;
    const labels = [];
    for (const ch of focus) {
      const val = ch.evaluate(t);
      if (!Number.isFinite(val)) continue;
      const [, , ay, by] = this.affine(ch);
      const y = ay * val + by;
      if (y < RULER_H || y > v.h) continue;
      ctx.fillStyle = app.colorOf(ch.name);
      ctx.beginPath(); ctx.arc(x, y, 3, 0, 2 * Math.PI); ctx.fill();
      const text = formatValue(val);
      labels.push({ name: ch.name, text, dot: y, y, w: ctx.measureText(text).width + 8 });
    }
    // labels whose boxes would overlap are pushed apart: a sweep down the sorted centres keeps
    // each box below the one above it, a sweep up keeps the last ones inside the graph
    const H = PLAYHEAD_LABEL_H, gap = 1;
    labels.sort((a, b) => a.dot - b.dot);
    for (let i = 1; i < labels.length; i++) labels[i].y = Math.max(labels[i].y, labels[i - 1].y + H + gap);
    for (let i = labels.length - 1; i >= 0; i--) {
      const bottom = i === labels.length - 1 ? v.h - H / 2 : labels[i + 1].y - H - gap;
      labels[i].y = Math.max(Math.min(labels[i].y, bottom), RULER_H + H / 2);
    }
    for (const l of labels) {
      const color = app.colorOf(l.name);
      if (Math.abs(l.y - l.dot) > 0.5) {  // a leader from the curve's point to its moved label
        ctx.strokeStyle = color;
        ctx.beginPath(); ctx.moveTo(x + 3, l.dot); ctx.lineTo(x + 6, l.y); ctx.stroke();
      }
      ctx.fillStyle = "rgba(20,21,24,0.85)";
      ctx.fillRect(x + 6, l.y - H / 2, l.w, H);
      ctx.fillStyle = color;
      ctx.fillText(l.text, x + 10, l.y);
      l.x0 = x + 6; l.x1 = x + 6 + l.w; l.y0 = l.y - H / 2; l.y1 = l.y + H / 2;
    }
    this.playheadLabels = labels;  // what was drawn (the browser tests read it)
  }

  // the 2-D cursor: the playhead's frame and the cursor value (S scales values about it)
  drawCursor(ctx) {
    const app = this.app, v = app.view;
    const y = v.vy(app.cursorValue);
    if (y < RULER_H || y > v.h) return;
    const x = this.px(v.fx(app.playhead)), yy = this.px(y);
    ctx.strokeStyle = "rgba(77,141,255,0.9)";
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(x - 9, yy); ctx.lineTo(x + 9, yy); ctx.stroke();
    ctx.beginPath(); ctx.arc(x, yy, 4.5, 0, 2 * Math.PI); ctx.stroke();
  }

  // a modal transform: a dashed line from its pivot to the pointer, and the constraint's axis
  drawModal(ctx, g) {
    const app = this.app, v = app.view;
    let px = null, py = null;
    if (g.kind === "scale") { px = v.fx(g.pivotFrame); py = g.pivotY; }
    else if (g.kind === "rotate") { px = g.cx; py = g.cy; }
    ctx.save();
    if (px !== null) {
      ctx.strokeStyle = "rgba(255,255,255,0.55)";
      ctx.lineWidth = 1;
      ctx.setLineDash([4, 4]);
      ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(g.x, g.y); ctx.stroke();
      ctx.setLineDash([]);
    }
    if (g.axis && !g.timeOnly) {
      const ax = g.axis === "x";
      ctx.strokeStyle = ax ? "rgba(232,87,90,0.7)" : "rgba(122,199,79,0.7)";
      ctx.lineWidth = 1;
      const cx = px ?? g.x0, cy = py ?? g.y0;
      ctx.beginPath();
      if (ax) { ctx.moveTo(0, this.px(cy)); ctx.lineTo(v.w, this.px(cy)); } else { ctx.moveTo(this.px(cx), RULER_H); ctx.lineTo(this.px(cx), v.h); }
      ctx.stroke();
    }
    ctx.restore();
  }

  drawOverlays(ctx) {
    const app = this.app, v = app.view;
    const orders = [];
    if (app.settings.velocity) orders.push([1, [6, 4], "velocity"]);
    if (app.settings.acceleration) orders.push([2, [2, 3], "acceleration"]);
    if (!orders.length) return;
    const focus = app.focusChannels(12);
    const mid = RULER_H + v.plotH / 2, amp = v.plotH * 0.38;
    let legendY = RULER_H + 14;
    ctx.font = FONT;
    ctx.textBaseline = "middle";
    for (const [d, dash, label] of orders) {
      for (const ch of focus) {
        const n = Math.ceil(v.w / 2);
        const vals = new Float64Array(n + 1);
        let peak = 0;
        for (let i = 0; i <= n; i++) {
          const t = v.xf(i * 2) / app.fpu;
          const y = ch.derivative(t, d) / Math.pow(app.fpu, d);
          vals[i] = y;
          if (Number.isFinite(y)) peak = Math.max(peak, Math.abs(y));
        }
        if (!(peak > 0)) peak = 1;
        ctx.strokeStyle = app.colorOf(ch.name);
        ctx.globalAlpha = 0.8;
        ctx.lineWidth = 1.25;
        ctx.setLineDash(dash);
        ctx.beginPath();
        let pen = false;
        for (let i = 0; i <= n; i++) {
          const y = vals[i];
          if (!Number.isFinite(y)) { pen = false; continue; }
          const yy = mid - (y / peak) * amp;
          if (pen) ctx.lineTo(i * 2, yy); else ctx.moveTo(i * 2, yy);
          pen = true;
        }
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.globalAlpha = 1;
        const text = `${label} ${ch.name}  peak ${formatValue(peak)}/frame${d === 2 ? "²" : ""}`;
        const w = ctx.measureText(text).width + 12;
        ctx.fillStyle = "rgba(20,21,24,0.8)";
        ctx.fillRect(v.w - w - 10, legendY - 8, w, 16);
        ctx.fillStyle = app.colorOf(ch.name);
        ctx.fillText(text, v.w - w - 4, legendY);
        legendY += 17;
      }
    }
    ctx.strokeStyle = "rgba(255,255,255,0.12)";
    ctx.setLineDash([3, 3]);
    ctx.beginPath(); ctx.moveTo(GUTTER_W, this.px(mid)); ctx.lineTo(v.w, this.px(mid)); ctx.stroke();
    ctx.setLineDash([]);
  }

  drawBox(ctx, b) {
    const x = Math.min(b.x0, b.x1), y = Math.min(b.y0, b.y1);
    const w = Math.abs(b.x1 - b.x0), h = Math.abs(b.y1 - b.y0);
    ctx.fillStyle = C.boxFill;
    ctx.fillRect(x, y, w, h);
    ctx.strokeStyle = C.box;
    ctx.lineWidth = 1;
    ctx.setLineDash([4, 3]);
    ctx.strokeRect(this.px(x), this.px(y), Math.round(w), Math.round(h));
    ctx.setLineDash([]);
  }

  drawHover(ctx, h) {
    const app = this.app, ch = app.byName.get(h.name);
    if (!ch) return;
    const [ax, bx, ay, by] = this.affine(ch);
    let x, y;
    if (h.kind === "key") { x = ax * ch.t(h.i) + bx; y = ay * ch.v(h.i) + by; }
    else if (h.kind === "handle") {
      const [dt, dv] = h.side === "in" ? ch.hin(h.i) : ch.hout(h.i);
      const v0 = h.side === "in" ? ch.vin(h.i) : ch.v(h.i);
      x = ax * (ch.t(h.i) + dt) + bx; y = ay * (v0 + dv) + by;
    } else return;
    ctx.strokeStyle = "rgba(255,255,255,0.55)";
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.arc(x, y, 7, 0, 2 * Math.PI); ctx.stroke();
  }

  // the time ruler (v: the graph's view, or another view's axis with the same frames: the dope sheet)
  drawRuler(ctx, v = this.app.view) {
    const app = this.app;
    ctx.fillStyle = C.ruler;
    ctx.fillRect(0, 0, v.w, RULER_H);
    const r = app.keyRange();
    if (r) {
      ctx.fillStyle = "rgba(90,140,255,0.16)";
      ctx.fillRect(v.fx(r[0]), RULER_H - 4, v.fx(r[1]) - v.fx(r[0]), 4);
    }
    const pr = app.timeline.preview;
    if (pr) {
      const a = v.fx(pr[0]), b = v.fx(pr[1]);
      ctx.fillStyle = C.preview;
      ctx.fillRect(a, 0, b - a, RULER_H - 1);
      ctx.fillStyle = C.previewEdge;
      ctx.fillRect(this.px(a) - 0.5, 0, 1.5, RULER_H - 1);
      ctx.fillRect(this.px(b) - 1, 0, 1.5, RULER_H - 1);
    }
    ctx.strokeStyle = "#111214";
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(0, this.px(RULER_H - 0.5)); ctx.lineTo(v.w, this.px(RULER_H - 0.5)); ctx.stroke();
    const [f0, f1] = v.frameRange();
    const fs = niceStep(v.sx, 64);
    const minor = fs / (String(fs).startsWith("2") ? 4 : 5);
    ctx.strokeStyle = C.rulerTick;
    ctx.beginPath();
    if (minor * v.sx >= 6) {
      for (let f = Math.ceil(f0 / minor) * minor; f <= f1; f += minor) {
        const x = this.px(v.fx(f)); ctx.moveTo(x, RULER_H - 5); ctx.lineTo(x, RULER_H - 1);
      }
    }
    for (let f = Math.ceil(f0 / fs) * fs; f <= f1; f += fs) {
      const x = this.px(v.fx(f)); ctx.moveTo(x, RULER_H - 10); ctx.lineTo(x, RULER_H - 1);
    }
    ctx.stroke();
    ctx.font = FONT;
    ctx.fillStyle = C.rulerText;
    ctx.textBaseline = "middle";
    ctx.textAlign = "center";
    for (let f = Math.ceil(f0 / fs) * fs; f <= f1; f += fs) {
      const x = v.fx(f);
      if (x < GUTTER_W + 10) continue;
      ctx.fillText(formatNumber(f, fs), x, 9);
    }
    // playhead box
    const x = v.fx(app.playhead);
    const text = formatNumber(app.playhead, Number.isInteger(app.playhead) ? 1 : 0.01);
    ctx.font = FONT_B;
    const w = Math.max(ctx.measureText(text).width + 12, 26);
    ctx.fillStyle = C.playhead;
    roundRect(ctx, x - w / 2, 2, w, RULER_H - 6, 4);
    ctx.fill();
    ctx.fillStyle = C.playheadText;
    ctx.fillText(text, x, RULER_H / 2 - 1);
    ctx.textAlign = "left";
  }

  drawGutter(ctx) {
    const app = this.app, v = app.view;
    ctx.fillStyle = C.gutter;
    ctx.fillRect(0, RULER_H, GUTTER_W, v.h - RULER_H);
    ctx.fillStyle = C.ruler;
    ctx.fillRect(0, 0, GUTTER_W, RULER_H);
    ctx.fillStyle = C.label;
    ctx.font = "600 10px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";
    ctx.textBaseline = "middle";
    ctx.textAlign = "left";
    ctx.fillText(app.timeLabel(), 8, RULER_H / 2);
    ctx.font = FONT;
    ctx.textAlign = "right";
    const vs = niceStep(v.sy, 42);
    const [a, b] = v.valueRange();
    for (let y = Math.ceil(a / vs) * vs; y <= b; y += vs) {
      const yy = v.vy(y);
      if (yy < RULER_H + 8) continue;
      ctx.fillText(formatNumber(y, vs), GUTTER_W - 8, yy);
    }
    ctx.textAlign = "left";
    ctx.strokeStyle = "#111214";
    ctx.beginPath(); ctx.moveTo(this.px(GUTTER_W), RULER_H); ctx.lineTo(this.px(GUTTER_W), v.h); ctx.stroke();
  }
}

// Per-pixel-column extents (device pixels) of dense curve parts: each segment narrower than
// 2 px only widens its columns' [min, max]; flushed as one vertical span per column.
class Columns {
  constructor(cssW, dpr) {
    this.cssW = cssW;
    this.dpr = dpr;
    this.w = Math.max(1, Math.ceil(cssW * dpr) + 1);
    this.lo = new Float32Array(this.w).fill(Infinity);
    this.hi = new Float32Array(this.w).fill(-Infinity);
    this.c0 = this.w; this.c1 = -1;
  }
  add(xa, xb, lo, hi) {
    const d = this.dpr;
    xa *= d; xb *= d;
    if (xb < 0 || xa >= this.w) return;
    const c0 = Math.max(0, Math.floor(xa)), c1 = Math.min(this.w - 1, Math.floor(xb));
    lo *= d; hi *= d;
    for (let c = c0; c <= c1; c++) {
      if (lo < this.lo[c]) this.lo[c] = lo;
      if (hi > this.hi[c]) this.hi[c] = hi;
    }
    if (c0 < this.c0) this.c0 = c0;
    if (c1 > this.c1) this.c1 = c1;
  }
  flush(dense, color, alpha, lw) {
    if (this.c1 < this.c0) return;
    const half = (lw * this.dpr) / 2;
    const rgb = parseInt(color.slice(1), 16);
    for (let c = this.c0; c <= this.c1; c++) {
      const lo = this.lo[c], hi = this.hi[c];
      if (hi < lo) continue;
      dense.span(c, lo - half, hi + half, rgb, alpha);
      this.lo[c] = Infinity; this.hi[c] = -Infinity;
    }
    this.c0 = this.w; this.c1 = -1;
  }
}

// A transparent device-pixel raster for the dense spans, composited onto the layer in one draw
// (tens of thousands of tiny anti-aliased shapes cost the canvas far more than writing pixels).
class Dense {
  constructor() {
    this.canvas = document.createElement("canvas");
    this.ctx = this.canvas.getContext("2d");
    this.img = null;
    this.px = null;
    this.any = false;
  }
  begin(w, h) {
    if (!this.img || this.img.width !== w || this.img.height !== h) {
      this.canvas.width = w; this.canvas.height = h;
      this.img = this.ctx.createImageData(w, h);
      this.px = new Uint32Array(this.img.data.buffer);
    } else if (this.any) this.px.fill(0);
    this.any = false;
  }
  span(c, y0, y1, rgb, alpha) {
    const w = this.img.width, h = this.img.height;
    if (y1 < 0 || y0 >= h || c < 0 || c >= w) return;
    const base = ((rgb & 255) << 16) | (((rgb >> 8) & 255) << 8) | ((rgb >> 16) & 255);
    const full = Math.round(255 * alpha);
    const r0 = Math.max(0, Math.floor(y0)), r1 = Math.min(h - 1, Math.ceil(y1) - 1);
    const px = this.px;
    for (let y = r0; y <= r1; y++) {
      // full coverage inside the span, partial at its ends (anti-aliased)
      let a = full;
      if (y < y0 || y + 1 > y1) {
        const cov = Math.min(y + 1, y1) - Math.max(y, y0);
        if (cov <= 0) continue;
        a = Math.round(full * cov);
      }
      const i = y * w + c;
      if (a >= px[i] >>> 24) px[i] = ((a << 24) | base) >>> 0;
    }
    this.any = true;
  }
  // a filled square of half-size r (device pixels) centred on (x, y)
  dot(x, y, rgb, r) {
    const w = this.img.width, h = this.img.height;
    if (x < -r || x >= w + r || y < -r || y >= h + r) return;
    const c = ((255 << 24) | ((rgb & 255) << 16) | (((rgb >> 8) & 255) << 8) | ((rgb >> 16) & 255)) >>> 0;
    const px = this.px;
    for (let yy = Math.max(0, y - r); yy <= Math.min(h - 1, y + r); yy++) {
      const row = yy * w;
      for (let xx = Math.max(0, x - r); xx <= Math.min(w - 1, x + r); xx++) px[row + xx] = c;
    }
    this.any = true;
  }
  finish(ctx, cssW, cssH) {
    if (!this.any) return;
    this.ctx.putImageData(this.img, 0, 0);
    ctx.drawImage(this.canvas, 0, 0, cssW, cssH);
  }
}

// the longest start of text (with an ellipsis when shortened) that is at most w px wide in the
// context's font; "" when not even two letters fit
function fitText(ctx, text, w) {
  if (ctx.measureText(text).width <= w) return text;
  let lo = 0, hi = text.length;  // the most letters that fit before the ellipsis
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (ctx.measureText(text.slice(0, mid) + "…").width <= w) lo = mid; else hi = mid - 1;
  }
  return lo >= 2 ? text.slice(0, lo) + "…" : "";
}

function roundRect(ctx, x, y, w, h, r) {
  ctx.beginPath();
  ctx.moveTo(x + r, y);
  ctx.arcTo(x + w, y, x + w, y + h, r);
  ctx.arcTo(x + w, y + h, x, y + h, r);
  ctx.arcTo(x, y + h, x, y, r);
  ctx.arcTo(x, y, x + w, y, r);
  ctx.closePath();
}
