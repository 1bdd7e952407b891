// Drawing the graph: grid, curves (native Bézier from the server's control points), extrapolation,
// keys, handles, playhead, overlays, report spans. devicePixelRatio-aware; the channels that are
// not being dragged are cached in an offscreen layer so a drag only redraws what moves.

import { LINEAR, CYCLE, CYCLE_OFFSET, OSCILLATE, EXTEND, KEY_COLS } from "./model.js";
import { RULER_H, GUTTER_W, MARKER_BAND, niceStep, formatNumber, formatValue } from "./view.js";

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
export const HANDLE_COLORS = {
  free: "#cfcfcf", aligned: "#e07fe0", vector: "#74c96b", flat: "#58c1de", auto: "#e3ce5b",
  auto_clamped: "#ee7d66", catmull_rom: "#58c1de", cardinal: "#58c1de", tcb: "#58c1de",
  monotone: "#58c1de", natural: "#58c1de", plateau: "#58c1de",
};
const FONT = "11px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";
const FONT_B = "600 11px Inter, 'Segoe UI', system-ui, 'DejaVu Sans', sans-serif";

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
    return true;
  }

  // crisp 1-px lines: positions on device-pixel centres
  px(x) { const d = this.dpr; return (Math.round(x * d) + 0.5) / d; }

  draw() {
    const app = this.app, v = app.view, ctx = this.ctx, dpr = this.dpr;
    const key = [v.fx0, v.sx, v.vy0, v.sy, v.w, v.h, dpr, app.layerVersion].join(",");
    if (key !== this.layerKey) {
      const t0 = performance.now();
      this.drawLayer();
      this.layerKey = key;
      this.layerMs = performance.now() - t0;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.layer, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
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

  drawLayer() {
    const app = this.app, ctx = this.lctx, v = app.view, dpr = this.dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = C.plot;
    ctx.fillRect(0, 0, v.w, v.h);
    this.drawKeyRange(ctx);
    this.drawGrid(ctx);
    this.drawReport(ctx);
    const vis = app.visibleChannels();
    // unselected channels first, channels with a selection on top
    const order = vis.filter((c) => !app.live.has(c.name));
    order.sort((a, b) => (app.hasSelection(a.name) ? 1 : 0) - (app.hasSelection(b.name) ? 1 : 0));
    this.dense.begin(this.layer.width, this.layer.height);
    for (const ch of order) this.drawChannel(ctx, ch, false);
    this.dense.finish(ctx, v.w, v.h);
    this.dense.begin(this.layer.width, this.layer.height);
    for (const ch of order) this.drawKeys(ctx, ch, this.dense);
    this.dense.finish(ctx, v.w, v.h);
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
    for (const m of tl.markers) {
      const f = g && g.marker === m ? g.frame : m.frame;
      const x = this.px(v.fx(f));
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
      if (m.name) {
        const w = ctx.measureText(m.name).width;
        ctx.fillStyle = "rgba(20,21,24,0.78)";
        ctx.fillRect(x + 8, y1 + 2, w + 8, 13);
        ctx.fillStyle = current ? "#ffffff" : C.markerText;
        ctx.fillText(m.name, x + 12, y1 + 9);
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

  extrap(ctx, ch, side, ax, bx, ay, by, tL, tR, cols = null) {
    const e = ch.ends, r = e[side], t0 = e.t0, t1 = e.t1, P = t1 - t0;
    const post = side === "post";
    const anchor = post ? t1 : t0;
    const edge = post ? tR : tL;
    const endY = post ? ch.segs[(ch.nseg - 1) * 8 + 7] : ch.segs[4];
    const line = (value, slope, from, to) => {
      ctx.lineTo(ax * from + bx, ay * (value + slope * (from - anchor)) + by);
      ctx.lineTo(ax * to + bx, ay * (value + slope * (to - anchor)) + by);
    };
    ctx.moveTo(ax * anchor + bx, ay * endY + by);
    const cyclic = r.mode === CYCLE || r.mode === CYCLE_OFFSET || r.mode === OSCILLATE;
    if (cyclic && P > 0) {
      const K = r.count > 0 ? r.count : Infinity;
      const dist = Math.abs(edge - anchor);
      const kMax = Math.min(K, Math.ceil(dist / P));
      const tooDense = P * ax < 1.5;
      const kFirst = Math.max(1, Math.floor(((post ? tL - t1 : t0 - tR)) / P));
      const reps = [];
      for (let k = kFirst; k <= kMax && reps.length < 400; k++) reps.push(k);
      if (!post) reps.reverse();
      if (tooDense) {
        // too many repetitions to trace: sample the evaluator every 2 px
        const a = post ? t1 : Math.max(tL, t0 - kMax * P), b = post ? Math.min(tR, t1 + kMax * P) : t0;
        const n = Math.ceil(Math.abs(b - a) * ax / 2) + 1;
        for (let i = 0; i <= n; i++) { const t = a + (b - a) * i / n; ctx.lineTo(ax * t + bx, ay * ch.evaluate(t) + by); }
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
          this.trace(ctx, ch.segs, i0, i1, AX, BX, ay, BY, st < 0, false, cols);
        }
      }
      if (Number.isFinite(K) && dist > K * P) {
        const from = post ? t1 + K * P : t0 - K * P;
        const slope = r.beyond === LINEAR ? r.slope : 0;
        line(r.value, slope, from, edge);
      }
      return;
    }
    if (r.mode === LINEAR) { line(r.value, r.slope, anchor, edge); return; }
    if (r.mode === EXTEND) {
      const n = Math.max(2, Math.ceil(Math.abs(edge - anchor) * ax / 3));
      for (let i = 0; i <= n; i++) { const t = anchor + (edge - anchor) * i / n; ctx.lineTo(ax * t + bx, ay * ch.evaluate(t) + by); }
      return;
    }
    line(r.value, 0, anchor, edge); // constant (and cycles of a zero-length range)
  }

  drawKeys(ctx, ch, raster = null) {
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
    for (const ch of focus) {
      const val = ch.evaluate(t);
      if (!Number.isFinite(val)) continue;
      const [, , ay, by] = this.affine(ch);
      const y = ay * val + by;
      if (y < RULER_H || y > v.h) continue;
      ctx.fillStyle = app.colorOf(ch.name);
      ctx.beginPath(); ctx.arc(x, y, 3, 0, 2 * Math.PI); ctx.fill();
      const text = formatValue(val);
      const w = ctx.measureText(text).width + 8;
      ctx.fillStyle = "rgba(20,21,24,0.85)";
      ctx.fillRect(x + 6, y - 8, w, 16);
      ctx.fillStyle = app.colorOf(ch.name);
      ctx.fillText(text, x + 10, y);
    }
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

function roundRect(ctx, x, y, w, h, r) {
  ctx.beginPath();
  ctx.moveTo(x + r, y);
  ctx.arcTo(x + w, y, x + w, y + h, r);
  ctx.arcTo(x + w, y + h, x, y + h, r);
  ctx.arcTo(x, y + h, x, y, r);
  ctx.arcTo(x, y, x + w, y, r);
  ctx.closePath();
}
