// The graph's view transform: frames across, values up; and nice grid steps.

export const RULER_H = 26;   // time ruler band at the top of the canvas (CSS px)
export const GUTTER_W = 58;  // value labels band at the left
export const MARKER_BAND = 18;  // markers: a band along the bottom of the graph

// The graph's scale pivots (App.settings.pivot), as the page names them.
export const PIVOT_NAMES = { bbox: "bounding box centre", cursor: "2-D cursor" };

export class View {
  constructor() {
    this.fx0 = -5;     // frame at the plot's left edge (x = 0)
    this.sx = 8;       // pixels per frame
    this.vy0 = 1.5;    // value at the plot's top edge (y = RULER_H)
    this.sy = 100;     // pixels per value unit
    this.w = 800;      // canvas size, CSS px
    this.h = 600;
    this.moved = false;  // the user panned, zoomed or framed a part: a resize keeps the view
  }
  fx(f) { return (f - this.fx0) * this.sx; }
  xf(x) { return this.fx0 + x / this.sx; }
  vy(v) { return RULER_H + (this.vy0 - v) * this.sy; }
  yv(y) { return this.vy0 - (y - RULER_H) / this.sy; }
  get plotH() { return Math.max(this.h - RULER_H, 1); }
  frameRange() { return [this.xf(0), this.xf(this.w)]; }
  valueRange() { return [this.yv(this.h), this.yv(RULER_H)]; }

  zoomAt(x, y, kx, ky) {
    this.moved = true;
    const f = this.xf(x), v = this.yv(y);
    this.sx = clamp(this.sx * kx, 1e-4, 1e5);
    this.sy = clamp(this.sy * ky, 1e-9, 1e12);
    this.fx0 = f - x / this.sx;
    this.vy0 = v + (y - RULER_H) / this.sy;
  }
  pan(dx, dy) {
    this.moved = true;
    this.fx0 -= dx / this.sx;
    this.vy0 += dy / this.sy;
  }
  // Fit frames [f0, f1] x values [v0, v1] into the plot with margins.
  fit(f0, f1, v0, v1, left = GUTTER_W + 24, right = 24, top = 24, bottom = 28) {
    if (!(f1 > f0)) { const c = Number.isFinite(f0) ? f0 : 0; f0 = c - 10; f1 = c + 10; }
    if (!(v1 > v0)) {
      const c = Number.isFinite(v0) ? v0 : 0, r = Math.max(Math.abs(c) * 0.1, 1);
      v0 = c - r; v1 = c + r;
    }
    const W = Math.max(this.w - left - right, 40), H = Math.max(this.plotH - top - bottom, 40);
    this.sx = W / (f1 - f0);
    this.sy = H / (v1 - v0);
    this.fx0 = f0 - left / this.sx;
    this.vy0 = v1 + top / this.sy;
  }
  snapshot() { return { fx0: this.fx0, sx: this.sx, vy0: this.vy0, sy: this.sy }; }
  restore(s) { Object.assign(this, s); this.moved = true; }
}

function clamp(x, a, b) { return Math.min(Math.max(x, a), b); }

// A "nice" step (1, 2 or 5 times a power of ten) so that step * pxPerUnit >= minPx.
export function niceStep(pxPerUnit, minPx, integer = false) {
  const raw = minPx / pxPerUnit;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  let step = p;
  for (const m of [1, 2, 5, 10]) { if (m * p >= raw) { step = m * p; break; } }
  if (integer && step < 1) step = 1;
  return step;
}

export function formatNumber(x, step) {
  if (!Number.isFinite(x)) return "";
  const dec = Math.max(0, Math.min(8, -Math.floor(Math.log10(step) + 1e-9)));
  const s = x.toFixed(dec);
  return s === "-0" || /^-0\.0*$/.test(s) ? s.slice(1) : s;
}

// A value shown in a field or a readout: short, exact enough.
export function formatValue(x) {
  if (!Number.isFinite(x)) return "—";
  if (x === 0) return "0";
  const a = Math.abs(x);
  if (a >= 1e6 || a < 1e-4) return x.toExponential(4);
  return formatDigits(x, 7);
}

// x with at most `digits` significant digits, trailing zeros dropped. A value that is a float32
// (glTF's and other binary files' numbers, read into float64: 0.3 arrives as 0.30000001192092896)
// is shown with the precision it holds: the shortest text that reads back as that float32, when
// that is no longer than `digits`.
export function formatDigits(x, digits) {
  if (!Number.isFinite(x)) return "";
  if (x !== 0 && Math.fround(x) === x) {
    for (let p = 1; p <= Math.min(digits, 9); p++) {
      const s = x.toPrecision(p);
      if (Math.fround(Number(s)) === x) return String(Number(s));
    }
  }
  return String(Number(x.toPrecision(digits)));
}
