// The graph's cached layer, rasterised by the page itself: a device-pixel RGBA buffer written with
// typed arrays and put on the layer canvas in one call.
//
// Why: the canvas's own anti-aliased strokes cost Skia's software rasteriser (what headless and
// GPU-less machines use) about a millisecond per hundred Bézier segments at a device scale factor
// of 2, so a hundred channels re-stroked on every pan or zoom step drop to a few frames per second.
// A curve of a channel is a function of time, so it can be drawn column by column: every device
// pixel column gets the interval [lo, hi] of values the curve takes over it (the curves are
// flattened to pieces about a pixel long as they are traced, with the extrapolation and cycles of
// the graph's own tracing code), then the stroke is that graph dilated by a disc of the line's
// radius (a round-capped, round-joined stroke: neighbouring columns within the radius widen each
// column's interval by sqrt(r^2 - d^2)), with fractional coverage at both ends of each pixel span,
// blended over what is below. Grid, tints and key marks are written the same way.

export class Raster {
  constructor() {
    this.w = 0; this.h = 0;
    this.img = null;
    this.d = null;   // Uint8ClampedArray RGBA
    this.u32 = null;
    this.clip = [0, 0, 0, 0];  // what may be written: [x0, y0, x1, y1) device pixels
  }

  // a buffer of w x h device pixels (bg: fill it with that opaque colour 0xRRGGBB)
  begin(w, h, bg = null) {
    if (!this.img || this.w !== w || this.h !== h) {
      this.w = w; this.h = h;
      this.img = new ImageData(w, h);
      this.d = this.img.data;
      this.u32 = new Int32Array(this.d.buffer);  // int32 pixels (0xAABBGGRR): small-integer arithmetic
    }
    this.clip = [0, 0, w, h];
    if (bg !== null) this.u32.fill(abgr(bg, 255));
  }

  setClip(x0, y0, x1, y1) {
    this.clip = [Math.max(0, Math.floor(x0)), Math.max(0, Math.floor(y0)), Math.min(this.w, Math.ceil(x1)), Math.min(this.h, Math.ceil(y1))];
  }

  // the picture moved by (dx, dy) device pixels (what comes into view is left to redraw)
  shift(dx, dy) {
    const off = dy * this.w + dx, n = this.u32.length;
    if (off > 0) this.u32.copyWithin(off, 0, n - off);
    else if (off < 0) this.u32.copyWithin(0, -off, n);
  }

  // rows of the picture from templates (one per kind of row): rowKind[y] indexes templates
  rows(templates, rowKind) {
    const cl = this.clip, x0 = cl[0], y0 = cl[1], x1 = cl[2], y1 = cl[3], W = this.w, u = this.u32;
    if (x0 === 0 && x1 === W) {
      for (let y = y0; y < y1; y++) u.set(templates[rowKind[y]], y * W);
      return;
    }
    for (let y = y0; y < y1; y++) {
      const t = templates[rowKind[y]];
      for (let x = x0, i = y * W + x0; x < x1; x++, i++) u[i] = t[x];
    }
  }

  // the buffer onto an opaque canvas (device pixels; the transform is ignored)
  put(ctx) { ctx.putImageData(this.img, 0, 0); }

  // blend colour rgb with opacity a (0..1) over the device rectangle [x0, x1) x [y0, y1)
  rect(x0, y0, x1, y1, rgb, a) {
    const cl = this.clip;
    x0 = Math.max(cl[0], pixel(x0)); x1 = Math.min(cl[2], pixel(x1));
    y0 = Math.max(cl[1], pixel(y0)); y1 = Math.min(cl[3], pixel(y1));
    if (x1 <= x0 || y1 <= y0 || a <= 0) return;
    const u = this.u32, W = this.w;
    if (a >= 1) {
      const v = abgr(rgb, 255);
      for (let y = y0; y < y1; y++) u.fill(v, y * W + x0, y * W + x1);
      return;
    }
    // runs of equal pixels (a tint over the background and the grid) are blended once
    const k = Math.round(a * 256), src = abgr(rgb, 255);
    let last = -1, out = 0;
    for (let y = y0; y < y1; y++) {
      for (let i = y * W + x0, e = y * W + x1; i < e; i++) {
        const p = u[i];
        if (p !== last) { last = p; out = blend(p, src, k); }
        u[i] = out;
      }
    }
  }

  // one-device-pixel lines (the grid): a column at x, a row at y; dash: [on, off] device pixels
  vline(x, y0, y1, rgb, a = 1) { const c = Math.floor(x); this.rect(c, y0, c + 1, y1, rgb, a); }
  hline(y, x0, x1, rgb, a = 1, dash = null) {
    const r = Math.floor(y);
    if (!dash) { this.rect(x0, r, x1, r + 1, rgb, a); return; }
    for (let x = Math.max(0, Math.floor(x0)); x < x1; x += dash[0] + dash[1]) this.rect(x, r, Math.min(x + dash[0], x1), r + 1, rgb, a);
  }

  // a vertical span [lo, hi] (device px, fractional) of column c in colour src (as abgr), with
  // opacity k256 (0..256): full rows blended at k256, the two end rows by their coverage
  span(c, lo, hi, src, k256) {
    const cl = this.clip;
    if (c < cl[0] || c >= cl[2] || hi < cl[1] || lo >= cl[3]) return;
    const y0 = Math.max(cl[1], Math.floor(lo)), y1 = Math.min(cl[3] - 1, Math.ceil(hi) - 1);
    const u = this.u32, W = this.w;
    let i = y0 * W + c;
    // the end rows by their coverage; between them runs of equal pixels are blended once
    let y = y0;
    if (y < lo) {
      const cov = Math.min(y + 1, hi) - lo;
      if (cov > 0) u[i] = blend(u[i], src, (k256 * cov + 0.5) | 0);
      y++; i += W;
    }
    const full = Math.min(y1, Math.floor(hi) - 1);
    if (k256 >= 256) {
      for (; y <= full; y++, i += W) u[i] = src;
    } else {
      let last = -1, out = 0;
      for (; y <= full; y++, i += W) {
        const p = u[i];
        if (p !== last) { last = p; out = blend(p, src, k256); }
        u[i] = out;
      }
    }
    for (; y <= y1; y++, i += W) {
      const cov = Math.min(y + 1, hi) - Math.max(y, lo);
      if (cov > 0) u[i] = blend(u[i], src, (k256 * cov + 0.5) | 0);
    }
  }

  // a pre-rendered mark (Sprite) centred on device (x, y)
  sprite(s, x, y) {
    const ox = pixel(x) - s.cx, oy = pixel(y) - s.cy;
    const W = this.w, u = this.u32, cl = this.clip, cx0 = cl[0], cy0 = cl[1], cx1 = cl[2], cy1 = cl[3];
    if (ox >= cx1 || oy >= cy1 || ox + s.w <= cx0 || oy + s.h <= cy0) return;
    const inside = ox >= cx0 && oy >= cy0 && ox + s.w <= cx1 && oy + s.h <= cy1;
    const px = s.px, py = s.py, col = s.col, kk = s.k, n = px.length;
    for (let j = 0; j < n; j++) {
      const X = ox + px[j], Y = oy + py[j];
      if (!inside && (X < cx0 || Y < cy0 || X >= cx1 || Y >= cy1)) continue;
      const i = Y * W + X, k = kk[j];
      u[i] = k >= 256 ? col[j] : blend(u[i], col[j], k);
    }
  }
}

// A mark drawn once with the canvas (anti-aliased), then copied wherever it is needed.
export class Sprite {
  constructor(size, dpr, draw) {
    const n = Math.ceil(size * dpr) + 2;
    const c = document.createElement("canvas");
    c.width = n; c.height = n;
    const ctx = c.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    draw(ctx, n / dpr / 2);
    this.w = n; this.h = n; this.cx = Math.floor(n / 2); this.cy = Math.floor(n / 2);
    // the pixels it covers: position, colour, opacity (0..256)
    const d = ctx.getImageData(0, 0, n, n).data;
    const px = [], py = [], col = [], k = [];
    for (let y = 0; y < n; y++) {
      for (let x = 0; x < n; x++) {
        const i = (y * n + x) * 4;
        if (!d[i + 3]) continue;
        px.push(x); py.push(y); col.push(abgr((d[i] << 16) | (d[i + 1] << 8) | d[i + 2], 255)); k.push(Math.round(d[i + 3] * 256 / 255));
      }
    }
    this.px = Int32Array.from(px); this.py = Int32Array.from(py); this.col = Int32Array.from(col); this.k = Int32Array.from(k);
  }
}

// Per-column value intervals of one curve, in device pixels, and the pen that fills them: the
// graph's tracing code draws into it as it would into a canvas path (moveTo, lineTo,
// bezierCurveTo in CSS pixels), the Béziers flattened to pieces about two pixels long.
export class ColumnPen {
  constructor() {
    this.w = 0; this.dpr = 1;
    this.lo = null; this.hi = null;
    this.c0 = 0; this.c1 = -1;
    this.p = new Float64Array(2);  // the pen's position (device px)
  }
  reset(w, dpr) {
    if (this.w !== w) { this.w = w; this.lo = new Float32Array(w).fill(Infinity); this.hi = new Float32Array(w).fill(-Infinity); }
    this.dpr = dpr;
    this.c0 = w; this.c1 = -1;
  }
  beginPath() {}
  moveTo(x, y) { this.p[0] = snap(x * this.dpr); this.p[1] = snap(y * this.dpr); }
  lineTo(x, y) { const X = snap(x * this.dpr), Y = snap(y * this.dpr), p = this.p; this.line(p[0], p[1], X, Y); p[0] = X; p[1] = Y; }
  bezierCurveTo(x1, y1, x2, y2, x3, y3) {
    const d = this.dpr, p = this.p, X0 = p[0], Y0 = p[1];
    const X1 = snap(x1 * d), Y1 = snap(y1 * d), X2 = snap(x2 * d), Y2 = snap(y2 * d), X3 = snap(x3 * d), Y3 = snap(y3 * d);
    if ((X3 < 0 && X0 < 0) || (X0 >= this.w && X3 >= this.w)) { p[0] = X3; p[1] = Y3; this.line(X3, Y3, X3, Y3); return; }
    const span = Math.abs(X3 - X0) + 0.25 * (Math.abs(Y1 - Y0) + Math.abs(Y2 - Y1) + Math.abs(Y3 - Y2));
    const n = Math.min(256, Math.max(1, Math.ceil(span / 2)));
    let px = X0, py = Y0;
    for (let k = 1; k <= n; k++) {
      const u = k / n, m = 1 - u;
      const a = m * m * m, b = 3 * m * m * u, c = 3 * m * u * u, e = u * u * u;
      const X = snap(a * X0 + b * X1 + c * X2 + e * X3), Y = snap(a * Y0 + b * Y1 + c * Y2 + e * Y3);
      this.line(px, py, X, Y);
      px = X; py = Y;
    }
    p[0] = X3; p[1] = Y3;
  }
  // a piece narrower than two pixels (CSS px): its columns take [lo, hi] (the graph's dense path)
  add(xa, xb, lo, hi) {
    const d = this.dpr;
    xa = snap(xa * d); xb = snap(xb * d);
    if (xb < 0 || xa >= this.w) return;
    const ca = Math.max(0, Math.floor(xa)), cb = Math.min(this.w - 1, Math.floor(xb));
    lo = snap(lo * d); hi = snap(hi * d);
    const L = this.lo, Hh = this.hi;
    for (let c = ca; c <= cb; c++) { if (lo < L[c]) L[c] = lo; if (hi > Hh[c]) Hh[c] = hi; }
    if (ca < this.c0) this.c0 = ca;
    if (cb > this.c1) this.c1 = cb;
  }
  // the straight piece (xa, ya) - (xb, yb) widens the intervals of the columns it crosses
  line(xa, ya, xb, yb) {
    if (xb < xa) { let t = xa; xa = xb; xb = t; t = ya; ya = yb; yb = t; }
    if (xb < 0 || xa >= this.w || !(xa === xa) || !(ya === ya) || !(yb === yb)) return;
    const lo = this.lo, hi = this.hi;
    const ca = Math.max(0, Math.floor(xa)), cb = Math.min(this.w - 1, Math.floor(xb));
    const dx = xb - xa, k = dx > 0 ? (yb - ya) / dx : 0;
    for (let c = ca; c <= cb; c++) {
      let a, b;
      if (dx > 0) {
        const t0 = Math.max(xa, c), t1 = Math.min(xb, c + 1);
        a = ya + k * (t0 - xa); b = ya + k * (t1 - xa);
      } else { a = ya; b = yb; }
      if (a > b) { const t = a; a = b; b = t; }
      if (a < lo[c]) lo[c] = a;
      if (b > hi[c]) hi[c] = b;
    }
    if (ca < this.c0) this.c0 = ca;
    if (cb > this.c1) this.c1 = cb;
  }
  // the stroke of what was traced (line width lw CSS px, colour 0xRRGGBB, opacity a) blended
  // into the raster; the intervals are cleared for the next curve
  // over: a colour to pre-mix the stroke's colour with at opacity a (then drawn opaque, with only
  // its anti-aliased ends blended: much cheaper, and the same over that colour)
  stroke(raster, lw, rgb, a, over = null, keep = null) {
    if (this.c1 < this.c0) { if (keep) keep.clear(); return; }
    if (keep) keep.take(this);
    strokeColumns(raster, this.lo, this.hi, this.c0, this.c1, 0, this.dpr, lw, rgb, a, over);
    const lo = this.lo, hi = this.hi, W = this.w;
    for (let c = this.c0; c <= this.c1; c++) { lo[c] = Infinity; hi[c] = -Infinity; }
    this.c0 = W; this.c1 = -1;
  }
}

// The per-column intervals of one curve kept from the last full drawing (for a pan: moved with
// the picture, only the columns that come into view traced again).
export class KeptColumns {
  constructor(w) { this.w = w; this.lo = new Float32Array(w).fill(Infinity); this.hi = new Float32Array(w).fill(-Infinity); this.c0 = w; this.c1 = -1; this.dy = 0; this.y0 = Infinity; this.y1 = -Infinity; }
  clear() { this.lo.fill(Infinity); this.hi.fill(-Infinity); this.c0 = this.w; this.c1 = -1; this.dy = 0; this.y0 = Infinity; this.y1 = -Infinity; }
  take(pen) {
    this.lo.fill(Infinity); this.hi.fill(-Infinity);
    this.lo.set(pen.lo.subarray(pen.c0, pen.c1 + 1), pen.c0);
    this.hi.set(pen.hi.subarray(pen.c0, pen.c1 + 1), pen.c0);
    this.c0 = pen.c0; this.c1 = pen.c1; this.dy = 0;
    this.y0 = Infinity; this.y1 = -Infinity;
    this.extent(pen.c0, pen.c1);
  }
  // the values' range (for a band of rows: which curves may reach it), over columns a..b
  extent(a, b) {
    const lo = this.lo, hi = this.hi;  // as stored: the picture's rows less dy
    let y0 = this.y0, y1 = this.y1;
    for (let c = a; c <= b; c++) { if (hi[c] >= lo[c]) { if (lo[c] < y0) y0 = lo[c]; if (hi[c] > y1) y1 = hi[c]; } }
    this.y0 = y0; this.y1 = y1;
  }
  // may the stroke (radius r device px) touch rows [ya, yb)?
  reaches(ya, yb, r) { return this.c1 >= this.c0 && this.y1 + this.dy + r >= ya && this.y0 + this.dy - r < yb; }
  // the picture moved by (dx, dy) device px: the occupied columns move, the vacated ones empty
  shift(dx, dy) {
    this.dy += dy;
    if (!dx || this.c1 < this.c0) return;
    const w = this.w, lo = this.lo, hi = this.hi, a = this.c0, b = this.c1 + 1;
    const na = Math.max(0, a + dx), nb = Math.min(w, b + dx);
    if (nb > na) { lo.copyWithin(na, na - dx, nb - dx); hi.copyWithin(na, na - dx, nb - dx); }
    const clear = (x0, x1) => { if (x1 > x0) { lo.fill(Infinity, x0, x1); hi.fill(-Infinity, x0, x1); } };
    if (nb > na) { clear(a, Math.min(b, na)); clear(Math.max(a, nb), b); } else clear(a, b);
    this.c0 = nb > na ? na : w; this.c1 = nb > na ? nb - 1 : -1;
  }
  // columns [a, b] replaced by what the pen traced there (values brought to this frame's offset)
  merge(pen, a, b) {
    a = Math.max(0, a); b = Math.min(this.w - 1, b);
    for (let c = a; c <= b; c++) {
      this.lo[c] = pen.lo[c] - this.dy; this.hi[c] = pen.hi[c] - this.dy;
      pen.lo[c] = Infinity; pen.hi[c] = -Infinity;
    }
    if (pen.c1 >= pen.c0) for (let c = pen.c0; c <= pen.c1; c++) { pen.lo[c] = Infinity; pen.hi[c] = -Infinity; }
    pen.c0 = pen.w; pen.c1 = -1;
    // a conservative range (empty columns are skipped when stroking)
    if (this.c1 < this.c0) { this.c0 = a; this.c1 = b; } else { this.c0 = Math.min(this.c0, a); this.c1 = Math.max(this.c1, b); }
    this.extent(a, b);
  }
  stroke(raster, dpr, lw, rgb, a, over) {
    if (this.c1 >= this.c0) strokeColumns(raster, this.lo, this.hi, this.c0, this.c1, this.dy, dpr, lw, rgb, a, over);
  }
}

// The stroke of a curve given by per-column intervals lo/hi (+ dy) over columns c0..c1, blended into
// the raster within its clip.
function strokeColumns(raster, lo, hi, cA, cB, dy, dpr, lw, rgb, a, over) {
  {
    const cl = raster.clip;
    const r = (lw * dpr) / 2, R = Math.floor(r);
    const e1 = R >= 1 ? Math.sqrt(Math.max(r * r - 1, 0)) : 0;
    const W = lo.length;
    let src = abgr(rgb, 255), k256 = Math.round(a * 256);
    if (over !== null && k256 < 256) { src = blend(abgr(over, 255), src, k256); k256 = 256; }
    const c0 = Math.max(cl[0], cA - R), c1 = Math.min(cl[2] - 1, cB + R);
    const ya = cl[1] - dy, yb = cl[3] - dy, u = raster.u32;
    for (let c = c0; c <= c1; c++) {
      // the column's interval, widened by the disc of radius r over its neighbours (R <= 2 here;
      // wider lines take the general loop)
      let L = Infinity, H = -Infinity;
      if (hi[c] >= lo[c]) { L = lo[c] - r; H = hi[c] + r; }
      if (R >= 1) {
        if (c > 0 && hi[c - 1] >= lo[c - 1]) { const p = lo[c - 1] - e1, q = hi[c - 1] + e1; if (p < L) L = p; if (q > H) H = q; }
        if (c + 1 < W && hi[c + 1] >= lo[c + 1]) { const p = lo[c + 1] - e1, q = hi[c + 1] + e1; if (p < L) L = p; if (q > H) H = q; }
        for (let d = 2; d <= R; d++) {
          const e = Math.sqrt(Math.max(r * r - d * d, 0));
          for (const cc of [c - d, c + d]) {
            if (cc < 0 || cc >= W || hi[cc] < lo[cc]) continue;
            if (lo[cc] - e < L) L = lo[cc] - e;
            if (hi[cc] + e > H) H = hi[cc] + e;
          }
        }
      }
      if (!(H > L) || H < ya || L >= yb) continue;
      L += dy; H += dy;
      // the span [L, H]: the end rows by their coverage, the rows between opaque (or blended)
      let y = L < cl[1] ? cl[1] : Math.floor(L);
      const yEnd = Math.min(cl[3] - 1, Math.ceil(H) - 1);
      let i = y * W + c;
      if (y < L) {
        const cov = Math.min(y + 1, H) - L;
        if (cov > 0) u[i] = blend(u[i], src, (k256 * cov + 0.5) | 0);
        y++; i += W;
      }
      const full = Math.min(yEnd, Math.floor(H) - 1);
      if (k256 >= 256) {
        for (; y <= full; y++, i += W) u[i] = src;
      } else {
        for (; y <= full; y++, i += W) u[i] = blend(u[i], src, k256);
      }
      for (; y <= yEnd; y++, i += W) {
        const cov = Math.min(y + 1, H) - Math.max(y, L);
        if (cov > 0) u[i] = blend(u[i], src, (k256 * cov + 0.5) | 0);
      }
    }
  }
}

// Device coordinates rounded to 2^-20 px: a point computed a rounding error either side of a
// column's edge (a key on a whole pixel) falls in the same column wherever the view was panned
// to by whole pixels, so a moved picture and a fresh one trace the same columns.
const SNAP = 1048576;
function snap(a) { return Math.round(a * SNAP) / SNAP; }
// the nearest pixel edge (halves up, after the same rounding: ties fall the same way wherever the view is)
export function pixel(a) { return Math.round(snap(a)); }

export function rgbOf(hex) { return parseInt(hex.slice(1, 7), 16); }

// A row of device pixels for the background templates: fill, column ranges, single columns.
export class Row {
  constructor(w, rgb) { this.u = new Int32Array(w).fill(abgr(rgb, 255)); this.w = w; }
  copy() { const r = Object.create(Row.prototype); r.u = this.u.slice(); r.w = this.w; return r; }
  range(x0, x1, rgb, a) {
    x0 = Math.max(0, pixel(x0)); x1 = Math.min(this.w, pixel(x1));
    if (x1 <= x0) return;
    if (a >= 1) { this.u.fill(abgr(rgb, 255), x0, x1); return; }
    const src = abgr(rgb, 255), k = Math.round(a * 256), u = this.u;
    for (let i = x0; i < x1; i++) u[i] = blend(u[i], src, k);
  }
  col(x, rgb) { if (x >= 0 && x < this.w) this.u[x] = abgr(rgb, 255); }
}

// src over dst (both 0xAABBGGRR, opaque) with weight k of 256
function blend(dst, src, k) {
  const m = 256 - k;
  const r = ((dst & 255) * m + (src & 255) * k) >> 8;
  const g = (((dst >> 8) & 255) * m + ((src >> 8) & 255) * k) >> 8;
  const b = (((dst >> 16) & 255) * m + ((src >> 16) & 255) * k) >> 8;
  return OPAQUE | (b << 16) | (g << 8) | r;
}

const OPAQUE = -16777216;  // 0xff000000 as an int32

// 0xRRGGBB -> the int32 pixel 0xAABBGGRR (ImageData's byte order on little-endian machines)
function abgr(rgb, a) {
  return (a << 24) | ((rgb & 255) << 16) | (((rgb >> 8) & 255) << 8) | ((rgb >> 16) & 255);
}
