// Channel models: what the server computed, and the one evaluator of what the editor draws.
//
// Every scalar channel arrives as cubic Bézier segments in time (x0..x3, y0..y3, x0 and x3 the
// segment ends) plus the engine's end rules. evaluate() maps a time into the keyed range exactly as
// motioncurves.piecewise.evaluate does (constant / linear / cycle / cycle with offset / oscillate,
// counts and the beyond rule, the seam rule at exact repetition boundaries, knot values,
// right-continuity) and evaluates the segment's Bézier by solving x(u) = t.

export const CONSTANT = 0, LINEAR = 1, CYCLE = 2, CYCLE_OFFSET = 3, OSCILLATE = 4, EXTEND = 5;
export const SEAM_NEAR = 0, SEAM_FAR = 1, SEAM_START = 2, FAR_SNAP = 1e-12;
export const KEY_COLS = 12;
export const K = { t: 0, v: 1, vin: 2, inDt: 3, inDv: 4, outDt: 5, outDv: 6, interp: 7, inMode: 8, outMode: 9, easing: 10, id: 11 };

export function decodeFrame(buf) {
  const dv = new DataView(buf);
  const hlen = dv.getUint32(0, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buf, 4, hlen)));
  let off = 4 + hlen;
  off += (8 - (off % 8)) % 8;
  const n = Math.floor((buf.byteLength - off) / 8);
  const data = n > 0 ? new Float64Array(buf, off, n) : new Float64Array(0);
  return { header, data };
}

// Solve x(u) = t for a monotone cubic Bézier in x (safeguarded Newton, as the engine does).
export function solveU(x0, x1, x2, x3, t) {
  const h = x3 - x0;
  if (!(h > 0)) return 0;
  const s = Math.min(Math.max((t - x0) / h, 0), 1);
  const a = (x1 - x0) / h, b = (x2 - x0) / h;
  const c1 = 3 * a, c2 = 3 * b - 6 * a, c3 = 1 + 3 * a - 3 * b;
  let u = s, lo = 0, hi = 1;
  for (let it = 0; it < 100; it++) {
    const f = ((c3 * u + c2) * u + c1) * u - s;
    if (Math.abs(f) <= 1e-15) return u;
    const fp = (3 * c3 * u + 2 * c2) * u + c1;
    if (f > 0) hi = u; else lo = u;
    let un = u - f / fp;
    if (!(un > lo && un < hi)) un = 0.5 * (lo + hi);
    if (Math.abs(un - u) <= 1e-16 || hi - lo <= 1e-16) return un;
    u = un;
  }
  return u;
}

function bez(p0, p1, p2, p3, u) {
  const m = 1 - u;
  return m * m * m * p0 + 3 * m * m * u * p1 + 3 * m * u * u * p2 + u * u * u * p3;
}
function bezD1(p0, p1, p2, p3, u) {
  const m = 1 - u;
  return 3 * (m * m * (p1 - p0) + 2 * m * u * (p2 - p1) + u * u * (p3 - p2));
}
function bezD2(p0, p1, p2, p3, u) {
  return 6 * ((1 - u) * (p2 - 2 * p1 + p0) + u * (p3 - 2 * p2 + p1));
}

// A channel model sent as a patch of `base` (a drag preview's reply, motioncurves.editor.service
// model_delta): the model's key rows are base's rows 0..k0, the rows data holds, then base's rows
// from k1 on (nkeys in all); its segments likewise (s0, s1, nseg). Returns the whole model.
export function patchedChannel(base, desc, data, tables) {
  const p = desc.patch;
  const block = new Float64Array((p.nkeys * KEY_COLS) + p.nseg * 8);
  const splice = (rows, at, width, k0, k1, n, off) => {
    const mid = (n - k0 - (rows.length / width - k1)) * width;
    block.set(rows.subarray(0, k0 * width), at);
    block.set(data.subarray(off, off + mid), at + k0 * width);
    block.set(rows.subarray(k1 * width), at + k0 * width + mid);
  };
  splice(base.keys, 0, KEY_COLS, p.k0, p.k1, p.nkeys, desc.keyOff);
  splice(base.segs, p.nkeys * KEY_COLS, 8, p.s0, p.s1, p.nseg, desc.segOff);
  const { patch, ...whole } = desc;
  return new Channel({ ...whole, nkeys: p.nkeys, nseg: p.nseg, keyOff: 0, segOff: p.nkeys * KEY_COLS }, block, tables);
}

// A model's key rows (nkeys x KEY_COLS) and segment rows (nseg x 8) from a compact document
// (motioncurves.editor.geometry.compact_parts: desc.pack names the parts' offsets in `data`,
// float64 units): the same bits as the whole rows; segment times at thirds are computed as the
// server checked they would be (x0 + h / 3, x3 - h / 3: IEEE arithmetic, as numpy's).
const FLOAT_KEYS = [0, 1, 3, 4, 5, 6], CODE_KEYS = [7, 8, 9, 10];
export function unpackModel(desc, data) {
  const p = desc.pack, n = desc.nkeys, m = desc.nseg, W = KEY_COLS;
  const keys = new Float64Array(n * W), segs = new Float64Array(m * 8);
  FLOAT_KEYS.forEach((col, c) => { const o = p.kf + c * n; for (let i = 0; i < n; i++) keys[i * W + col] = data[o + i]; });
  for (let i = 0; i < n; i++) keys[i * W + 2] = p.vin != null ? data[p.vin + i] : NaN;
  const codes = p.codes != null ? new Uint8Array(data.buffer, data.byteOffset + p.codes * 8, 4 * n) : null;
  CODE_KEYS.forEach((col, c) => {
    for (let i = 0; i < n; i++) keys[i * W + col] = codes ? codes[c * n + i] : data[p.kc + c * n + i];
  });
  for (let i = 0; i < n; i++) keys[i * W + 11] = p.id ? p.id[0] + p.id[1] * i : data[p.ids + i];
  if (p.seg === "rows") segs.set(data.subarray(p.segs, p.segs + 8 * m));
  else {
    const [y0k, y3k] = p.yk;
    const cols = [4, 5, 6, 7].filter((c) => !(c === 4 && y0k) && !(c === 7 && y3k));
    for (let j = 0; j < m; j++) {
      const x0 = keys[j * W], x3 = keys[(j + 1) * W], h = x3 - x0, o = j * 8;
      segs[o] = x0; segs[o + 1] = x0 + h / 3; segs[o + 2] = x3 - h / 3; segs[o + 3] = x3;
      if (y0k) segs[o + 4] = keys[j * W + 1];
      if (y3k) segs[o + 7] = keys[(j + 1) * W + 1];
    }
    cols.forEach((col, c) => { const o = p.ys + c * m; for (let j = 0; j < m; j++) segs[j * 8 + col] = data[o + j]; });
  }
  return { keys, segs };
}

export class Channel {
  constructor(desc, data, tables) {
    this.desc = desc;
    this.name = desc.name;
    this.channel = desc.channel;
    this.kind = desc.kind;
    this.editable = desc.editable;
    this.tables = tables;
    this.nkeys = desc.nkeys;
    this.nseg = desc.nseg;
    if (desc.pack) ({ keys: this.keys, segs: this.segs } = unpackModel(desc, data));
    else {
      this.keys = data.slice(desc.keyOff, desc.keyOff + desc.nkeys * KEY_COLS);
      this.segs = data.slice(desc.segOff, desc.segOff + desc.nseg * 8);
    }
    this.ends = desc.ends;
    this.range = desc.range;
    this.kv = new Map((desc.kv || []).map(([s, v]) => [s, v]));
    this.weighted = desc.weighted !== false;
    this.params = desc.params || {};
    // a rotation channel is its own group (its components x, y, z, w); others group by object
    this.group = desc.kind === "quaternion" ? desc.channel : groupOf(desc.channel);
    this.label = labelOf(desc);
  }

  clone() {
    const c = Object.create(Channel.prototype);
    Object.assign(c, this);
    c.keys = this.keys.slice();
    c.segs = this.segs.slice();
    c._ids = null;
    return c;
  }

  // -- keys --------------------------------------------------------------------------------
  t(i) { return this.keys[i * KEY_COLS]; }
  v(i) { return this.keys[i * KEY_COLS + 1]; }
  // (t and v are the model's own; a translated model adds its shift in the drawing transform)
  vin(i) { const x = this.keys[i * KEY_COLS + 2]; return Number.isNaN(x) ? this.v(i) : x; }
  dual(i) { return !Number.isNaN(this.keys[i * KEY_COLS + 2]); }
  hin(i) { const o = i * KEY_COLS; return [this.keys[o + 3], this.keys[o + 4]]; }
  hout(i) { const o = i * KEY_COLS; return [this.keys[o + 5], this.keys[o + 6]]; }
  interp(i) { return this.tables.interps[this.keys[i * KEY_COLS + 7]]; }
  inMode(i) { return this.tables.tangents[this.keys[i * KEY_COLS + 8]]; }
  outMode(i) { return this.tables.tangents[this.keys[i * KEY_COLS + 9]]; }
  easing(i) { return this.tables.easings[this.keys[i * KEY_COLS + 10]]; }
  // the key's stable id: it follows the key through every edit, in every tab
  id(i) { return this.keys[i * KEY_COLS + 11]; }
  // key index of an id (-1: no such key any more)
  indexOf(id) {
    if (!this._ids) {
      this._ids = new Map();
      for (let i = 0; i < this.nkeys; i++) this._ids.set(this.keys[i * KEY_COLS + 11], i);
    }
    const i = this._ids.get(id);
    return i === undefined ? -1 : i;
  }
  readOnly() { return !this.editable; }
  // the in handle matters when the segment arriving at key i is Bézier; the out handle when
  // the segment leaving it is
  hasInHandle(i) { return this.editable && i > 0 && this.interp(i - 1) === "bezier"; }
  hasOutHandle(i) { return this.editable && i < this.nkeys - 1 && this.interp(i) === "bezier"; }

  keyIndexNear(t) {
    // first key with time >= t
    let lo = 0, hi = this.nkeys;
    while (lo < hi) { const m = (lo + hi) >> 1; if (this.t(m) < t) lo = m + 1; else hi = m; }
    return lo;
  }

  // -- segments ----------------------------------------------------------------------------
  segStart(s) { return this.segs[s * 8]; }
  segEnd(s) { return this.segs[s * 8 + 3]; }
  // index of the segment holding t (t_s <= t < t_s+1), clipped to the segments
  segAt(t) {
    const S = this.segs;
    let lo = 0, hi = this.nseg - 1;
    if (t < S[0]) return 0;
    while (lo < hi) {
      const m = (lo + hi + 1) >> 1;
      if (S[m * 8] <= t) lo = m; else hi = m - 1;
    }
    return lo;
  }
  segValue(s, t) {
    const o = s * 8, S = this.segs;
    const u = solveU(S[o], S[o + 1], S[o + 2], S[o + 3], t);
    return bez(S[o + 4], S[o + 5], S[o + 6], S[o + 7], u);
  }
  segDerivative(s, t, d) {
    const o = s * 8, S = this.segs;
    const u = solveU(S[o], S[o + 1], S[o + 2], S[o + 3], t);
    const x1 = bezD1(S[o], S[o + 1], S[o + 2], S[o + 3], u), y1 = bezD1(S[o + 4], S[o + 5], S[o + 6], S[o + 7], u);
    if (d === 1) return y1 / x1;
    const x2 = bezD2(S[o], S[o + 1], S[o + 2], S[o + 3], u), y2 = bezD2(S[o + 4], S[o + 5], S[o + 6], S[o + 7], u);
    return (y2 * x1 - y1 * x2) / (x1 * x1 * x1);
  }
  // value of the extended end segment (EXTEND channels): polynomial in u beyond [0, 1]
  segExtend(s, t) {
    const o = s * 8, S = this.segs;
    const u = (t - S[o]) / (S[o + 3] - S[o]);
    return bez(S[o + 4], S[o + 5], S[o + 6], S[o + 7], u);
  }

  // Map t to the keyed range: {tm, off, sign, left} or {direct: value}. The repetition follows
  // motioncurves.extrapolation.repetition_index; left: reflected into a repetition that owns its
  // start (seam start), where t1 is the keyed curve's left limit.
  map(t, d = 0) {
    const e = this.ends, t0 = e.t0, t1 = e.t1, P = t1 - t0;
    for (const side of ["pre", "post"]) {
      const r = e[side];
      const seam = r.seam || SEAM_NEAR;
      const cyclic = r.mode === CYCLE || r.mode === CYCLE_OFFSET || r.mode === OSCILLATE;
      let outside, dist, anchor;
      if (side === "pre") { outside = t < t0; dist = t0 - t; anchor = t0; }
      else {
        outside = t > t1 || (t === t1 && (d === 0 || (cyclic && seam === SEAM_START)));
        dist = t - t1; anchor = t1;
      }
      if (!outside) continue;
      let mode = r.mode;
      if (cyclic && P > 0) {
        const q = dist / P;
        let k;
        if (seam === SEAM_FAR) {  // a rounding error from a boundary is on it (integer ticks)
          const whole = Math.round(q);
          k = Math.floor(Math.abs(q - whole) <= FAR_SNAP * Math.max(1, Math.abs(q)) ? whole : q) + 1;
        } else if (seam === SEAM_START && side === "post") k = Math.floor(q) + 1;
        else k = Math.ceil(q);
        if (side === "post" && q === 0 && seam !== SEAM_START) k = 0;
        k = Math.max(k, 0);
        if (r.count > 0 && k > r.count) {
          mode = r.beyond === LINEAR ? LINEAR : CONSTANT;
        } else {
          const rr = dist - (k - 1) * P;
          const refl = mode === OSCILLATE && k % 2 === 1;
          let mapped;
          if (side === "post") mapped = refl ? t1 - rr : t - k * P;
          else mapped = refl ? t0 + rr : t + k * P;
          mapped = Math.min(Math.max(mapped, t0), t1);
          let off = 0;
          if (mode === CYCLE_OFFSET) off = side === "post" ? k * e.delta : -k * e.pre_delta;
          return { tm: mapped, off, sign: refl && d % 2 === 1 ? -1 : 1, left: refl && seam === SEAM_START };
        }
      }
      if (mode === CONSTANT || mode === CYCLE || mode === CYCLE_OFFSET || mode === OSCILLATE) {
        return { direct: d === 0 ? r.value : 0 };
      }
      if (mode === LINEAR) return { direct: d === 0 ? r.value + r.slope * (t - anchor) : d === 1 ? r.slope : 0 };
      // EXTEND: evaluate the end segment beyond its interval
      return { tm: t, off: 0, sign: 1, extend: side };
    }
    return { tm: t, off: 0, sign: 1 };
  }

  // This channel moved as a whole by (dt, dv): drawn with a shifted transform (a drag of all its
  // keys), nothing copied.
  translated(dt, dv) {
    const c = Object.create(Channel.prototype);
    Object.assign(c, this);
    c.shift = [dt, dv];
    return c;
  }

  // The value the editor draws at time t (in the clip's time unit).
  evaluate(t) {
    if (this.shift) return this.unshifted().evaluate(t - this.shift[0]) + this.shift[1];
    if (Number.isNaN(t)) return NaN;
    const m = this.map(t, 0);
    if (m.direct !== undefined) return m.direct;
    const tm = m.tm;
    if (m.extend) {
      const s = m.extend === "pre" ? 0 : this.nseg - 1;
      return this.segExtend(s, tm);
    }
    if (tm === this.ends.t1 && this.ends.post.mode !== EXTEND && !m.left) return this.ends.post.value + m.off;
    const s = this.segAt(tm);
    if (this.kv.size && tm === this.segStart(s) && this.kv.has(s)) return this.kv.get(s) + m.off;
    return this.segValue(s, tm) + m.off;
  }

  unshifted() { const c = Object.create(Channel.prototype); Object.assign(c, this); c.shift = null; return c; }

  // First or second derivative (per time unit) of the drawn model.
  derivative(t, d) {
    if (this.shift) return this.unshifted().derivative(t - this.shift[0], d);
    const m = this.map(t, d);
    if (m.direct !== undefined) return m.direct;
    let s;
    if (m.extend) s = m.extend === "pre" ? 0 : this.nseg - 1;
    else s = this.segAt(m.tm);
    if (m.tm >= this.ends.t1 && !m.extend) s = this.nseg - 1;
    return this.segDerivative(s, m.tm, d) * m.sign;
  }
}

export function groupOf(channel) {
  const i = channel.lastIndexOf(".");
  return i > 0 ? channel.slice(0, i) : "";
}

function labelOf(desc) {
  const ch = desc.channel;
  const i = ch.lastIndexOf(".");
  const base = i > 0 ? ch.slice(i + 1) : ch;
  return desc.kind === "quaternion" ? desc.component : base;
}

// Colours: x/y/z/w components as Blender (red, green, blue, yellow), others spread by hash.
const AXIS = { x: "#e8575a", y: "#7ac74f", z: "#4c9bf0", w: "#e3c14b" };
const AXIS_VARIANT = { t: 0, l: 0, r: 1, s: 2 };
export function defaultColor(name) {
  const last = name.slice(name.lastIndexOf(".") + 1).toLowerCase();
  const m = /^(t|r|s|rot|loc|scale|)?([xyzw])$/.exec(last);
  if (m && AXIS[m[2]]) {
    // location, rotation and scale of one axis: the axis colour, lighter or deeper
    const variant = AXIS_VARIANT[(m[1] || "t")[0]] ?? 0;
    return shade(AXIS[m[2]], variant === 1 ? 0.28 : variant === 2 ? -0.22 : 0);
  }
  const rgb = { r: AXIS.x, red: AXIS.x, g: AXIS.y, green: AXIS.y, b: AXIS.z, blue: AXIS.z, a: "#b8bcc6", alpha: "#b8bcc6" };
  if (rgb[last]) return rgb[last];
  let h = 2166136261;
  for (let i = 0; i < name.length; i++) { h ^= name.charCodeAt(i); h = Math.imul(h, 16777619); }
  // finalise (murmur3's fmix32) so that names differing in one character get distant hues
  h ^= h >>> 16; h = Math.imul(h, 0x85ebca6b); h ^= h >>> 13; h = Math.imul(h, 0xc2b2ae35); h ^= h >>> 16;
  const hue = ((h >>> 0) / 4294967296) * 360;
  return hslToHex(hue, 60, 63);
}

function shade(hex, k) {
  const n = parseInt(hex.slice(1), 16);
  const ch = [(n >> 16) & 255, (n >> 8) & 255, n & 255].map((c) => Math.round(k >= 0 ? c + (255 - c) * k : c * (1 + k)));
  return "#" + ch.map((c) => c.toString(16).padStart(2, "0")).join("");
}

function hslToHex(h, s, l) {
  s /= 100; l /= 100;
  const k = (n) => (n + h / 30) % 12;
  const a = s * Math.min(l, 1 - l);
  const f = (n) => l - a * Math.max(-1, Math.min(k(n) - 3, Math.min(9 - k(n), 1)));
  const hex = (x) => Math.round(x * 255).toString(16).padStart(2, "0");
  return `#${hex(f(0))}${hex(f(8))}${hex(f(4))}`;
}

// Exact monotonicity limits of a weighted segment: for the other handle's extent b (fraction of
// the segment), the extents a with a + b <= 1 or (1 - a - b)^2 <= a b.
export function monotoneLimits(b) {
  b = Math.max(b, 0);
  const disc = b * (4 - 3 * b);
  if (disc < 0) return [0, 0];
  const root = Math.sqrt(disc);
  return [b > 1 ? ((2 - b) - root) / 2 : 0, ((2 - b) + root) / 2];
}

export const HANDLE_PAD = 1e-5;

// A dragged handle offset made valid (same rule as the server's ops.constrain_handle).
export function constrainHandle(dt, dv, side, seg, otherExtent, weighted) {
  const sign = side === "out" ? 1 : -1;
  if (dt * sign < 0) dt = 0;
  if (seg == null || !(seg > 0)) return [dt, dv];
  if (!weighted) {
    if (dt === 0 && dv !== 0) dt = sign * seg * 1e-3;
    return [dt, dv];
  }
  const a = Math.abs(dt) / seg;
  let [lo, hi] = monotoneLimits(otherExtent / seg);
  hi = Math.max(hi - HANDLE_PAD, 0);
  lo = lo > 0 ? lo + HANDLE_PAD : 0;
  const target = Math.min(Math.max(a, lo), hi);
  if (target === a) return [dt, dv];
  if (a > 0) { const lam = target / a; return [dt * lam, dv * lam]; }
  return [sign * target * seg, dv];
}
