// Modal transforms of the selected keys, as Blender's: G moves, S scales (values about the 2-D
// cursor, times about the playhead), R turns handles about their keys, Shift+D duplicates and moves
// the copies in time. While one runs: the mouse sets the amount; X / Y constrain to time / value;
// typing a number sets it exactly (G 5 Enter: five frames; S 0.5; R 90: degrees); Backspace edits
// it; Enter, Space or a left click confirm; Esc or a right click cancel. The dope sheet's G, S and
// Shift+D act on time only.
//
// The edits are the server's (motioncurves.edit: move_keys, scale_keys, duplicate_keys; ops.rotate
// for handles); the page only predicts what it shows until the server's preview arrives.

import { Channel } from "./model.js";

const LABEL = { grab: "Move", scale: "Scale", rotate: "Rotate handles", dup: "Duplicate" };

// The number typed during a modal transform: digits, a point, a leading minus.
function typedNumber(s) {
  if (!s || s === "-" || s === "." || s === "-.") return null;
  const x = Number(s);
  return Number.isFinite(x) ? x : null;
}

export class Modal {
  constructor(app) {
    this.app = app;
    this.g = null;
  }

  get active() { return !!this.g; }

  // kind: grab | scale | rotate | dup; view: "graph" or "dope" (time only)
  start(kind, view) {
    const app = this.app;
    if (this.g || app.gesture) return false;
    const items = app.selectedItems(true);
    const names = Object.keys(items);
    if (!names.length) { app.emit("status", `Select keys to ${LABEL[kind].toLowerCase()}`); return false; }
    const [mx, my] = app.mouseXY || [app.view.w / 2, app.view.h / 2];
    const timeOnly = view === "dope";
    const g = { kind, view, axis: timeOnly ? "x" : null, typed: "", x0: mx, y0: my, x: mx, y: my,
      rev: app.version, timeOnly };
    if (kind === "grab") {
      const act = app.activeKey && items[app.activeKey.name] && items[app.activeKey.name].includes(app.activeKey.i)
        ? app.activeKey : { name: names[0], i: items[names[0]][0] };
      app.startKeyDrag({ kind: "key", name: act.name, i: act.i }, mx, my);
      if (!app.gesture) return false;
      app.gesture.modal = true;
      g.drag = app.gesture;
      g.drag.moved = true;
    } else {
      const chans = {};
      let nkeys = 0;
      for (const [name, idx] of Object.entries(items)) {
        const ch = app.byName.get(name);
        chans[name] = { idx, ids: idx.map((i) => ch.id(i)), base: ch };
        nkeys += idx.length;
      }
      g.chans = chans;
      g.previews = names.length <= 8 && nkeys <= 5000;
      g.server = {};
      g.inflight = false;
      g.dirty = false;
      app.frozenDisp = new Map();
      for (const ch of app.visibleChannels()) app.frozenDisp.set(ch.name, app.disp(ch));
      if (kind === "scale") {
        // the pivot (in frames, and in the view's values: per channel through its normalisation).
        // The dope sheet and the "2-D cursor" pivot: the playhead in time, the 2-D cursor in
        // value; the graph's default, as Blender's: the centre of the selected keys' bounding box
        if (timeOnly || app.settings.pivot === "cursor") {
          g.pivotFrame = app.playhead;
          g.pivotValue = app.cursorValue;
        } else {
          let t0 = Infinity, t1 = -Infinity, y0 = Infinity, y1 = -Infinity;
          for (const [name, c] of Object.entries(chans)) {
            const d = app.frozenDisp.get(name) || app.disp(c.base);
            for (const i of c.idx) {
              const t = c.base.t(i), y = (c.base.v(i) - d.offset) * d.scale;
              t0 = Math.min(t0, t); t1 = Math.max(t1, t); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
            }
          }
          g.pivotFrame = ((t0 + t1) / 2) * app.fpu;
          g.pivotValue = (y0 + y1) / 2;
        }
        g.pivotY = app.view.vy(g.pivotValue);
      } else if (kind === "rotate") {
        let sx = 0, sy = 0, n = 0;
        for (const [name, c] of Object.entries(chans)) {
          for (const i of c.idx) { const [x, y] = app.keyXY(c.base, i); sx += x; sy += y; n++; }
        }
        g.cx = sx / n; g.cy = sy / n;
      }
      app.live = new Set(names);
      g.type = "modal";
      g.modal = true;
      app.gesture = g;
      app.touch();
    }
    this.g = g;
    this.update();
    return true;
  }

  // pointer position (canvas coordinates of the graph) while the transform runs
  move(x, y, e) {
    const g = this.g;
    if (!g) return;
    g.x = x; g.y = y; g.ctrl = !!(e && e.ctrlKey);
    if (!g.typed) this.update();
  }

  // a key pressed while the transform runs: true when it was the transform's
  key(e) {
    const g = this.g;
    if (!g) return false;
    const k = e.key;
    e.preventDefault();
    if (k === "Escape") { this.cancel(); return true; }
    if (k === "Enter" || k === " " || e.code === "NumpadEnter") { this.confirm(); return true; }
    if ((k === "x" || k === "X") && !g.timeOnly) { g.axis = g.axis === "x" ? null : "x"; this.update(); return true; }
    if ((k === "y" || k === "Y") && !g.timeOnly) { g.axis = g.axis === "y" ? null : "y"; this.update(); return true; }
    if (k === "Backspace") { g.typed = g.typed.slice(0, -1); this.update(); return true; }
    if (/^[0-9.]$/.test(k)) { g.typed += k; this.update(); return true; }
    if (k === "-" || k === "Subtract") { g.typed = g.typed.startsWith("-") ? g.typed.slice(1) : "-" + g.typed; this.update(); return true; }
    return true;  // every other key is swallowed while the transform runs
  }

  // what the transform does now: from the typed number, else from the mouse
  amounts() {
    const g = this.g, app = this.app, v = app.view;
    const typed = typedNumber(g.typed);
    const snap = app.settings.snap !== !!g.ctrl;
    if (g.kind === "grab" || g.kind === "dup") {
      let df, dv;
      if (typed !== null) {
        if (g.axis === "y") { df = 0; dv = typed; } else { df = typed; dv = 0; }
      } else {
        df = (g.x - g.x0) / v.sx;
        dv = -(g.y - g.y0) / v.sy;
        if (snap) df = g.kind === "grab" ? Math.round(g.drag.anchorFrame + df) - g.drag.anchorFrame : Math.round(df);
        if (g.axis === "x") dv = 0;
        if (g.axis === "y") df = 0;
      }
      if (g.kind === "dup") dv = 0;
      return { df, dv, typed: typed !== null };
    }
    if (g.kind === "scale") {
      let f = 1;
      if (typed !== null) f = typed;
      else {
        const px = v.fx(g.pivotFrame), py = g.pivotY;
        const d0 = Math.max(Math.hypot(g.x0 - px, g.y0 - py), 20);
        f = Math.hypot(g.x - px, g.y - py) / d0;
        f = Math.round(f * 1000) / 1000;
      }
      const ts = g.axis === "y" ? 1 : f;
      const vs = g.axis === "x" || g.timeOnly ? 1 : f;
      return { ts, vs, typed: typed !== null };
    }
    // rotate: degrees, counter-clockwise on screen
    let deg;
    if (typed !== null) deg = typed;
    else {
      const a0 = Math.atan2(g.y0 - g.cy, g.x0 - g.cx), a1 = Math.atan2(g.y - g.cy, g.x - g.cx);
      deg = -(a1 - a0) * 180 / Math.PI;
      deg = ((deg + 540) % 360) - 180;
      deg = Math.round(deg * 10) / 10;
    }
    return { deg, typed: typed !== null };
  }

  update() {
    const g = this.g, app = this.app;
    if (!g) return;
    const a = this.amounts();
    g.amounts = a;
    if (g.kind === "grab") {
      app.setKeyOffset(g.drag, a.df / app.fpu, a.dv, !a.typed);
    } else {
      this.predict(a);
      app.schedulePreview(app.gesture);
    }
    app.emit("status", this.describe(a));
    app.render();
  }

  describe(a) {
    const g = this.g;
    const typed = g.typed ? `  typed: ${g.typed}` : "";
    const keys = g.timeOnly ? "type a number" : "X / Y constrain, type a number";
    return `${this.summary(g, a)}${typed} — ${keys}, Enter or click to confirm, Esc or right-click to cancel`;
  }

  // what the transform does, without the hints (the status once it is confirmed)
  summary(g, a) {
    const axis = g.axis === "x" ? (g.timeOnly ? "" : " [time]") : g.axis === "y" ? " [value]" : "";
    let what;
    if (!a) what = "";
    else if (g.kind === "grab" || g.kind === "dup") what = `Δ ${fmt(a.df)} frames${g.kind === "grab" && !g.timeOnly ? `, Δ value ${fmt(a.dv)}` : ""}`;
    else if (g.kind === "scale") what = g.timeOnly ? `time × ${fmt(a.ts)} about frame ${fmt(g.pivotFrame)}` : `time × ${fmt(a.ts)}, value × ${fmt(a.vs)} about (${fmt(g.pivotFrame)}, ${fmt(g.pivotValue)})`;
    else what = `${fmt(a.deg)}°`;
    return `${LABEL[g.kind]}${what ? `: ${what}` : ""}${axis}`;
  }

  // the edit this transform makes (keys named by id); null: nothing to do
  edit(g = this.g) {
    if (!g) return null;
    const app = this.app, a = g.amounts;
    const channels = {};
    for (const [name, c] of Object.entries(g.chans)) channels[name] = c.ids;
    if (g.kind === "scale") {
      if (a.ts === 1 && a.vs === 1) return null;
      const pivots = {};
      for (const name of Object.keys(g.chans)) {
        const d = app.frozenDisp.get(name) || app.disp(app.byName.get(name));
        pivots[name] = g.pivotValue / d.scale + d.offset;
      }
      return { type: "scale", by: "id", channels, time_scale: a.ts, time_pivot: g.pivotFrame / app.fpu,
        value_scale: a.vs, value_pivot: pivots };
    }
    if (g.kind === "rotate") {
      if (!a.deg) return null;
      const aspect = {};
      for (const name of Object.keys(g.chans)) { const [ax, , ay] = app.affine(g.chans[name].base); aspect[name] = ay / ax; }
      return { type: "rotate", by: "id", channels, angle: -a.deg * Math.PI / 180, aspect };
    }
    if (g.kind === "dup") {
      if (!a.df) return null;
      return { type: "duplicate", by: "id", channels, dt: a.df / app.fpu };
    }
    return null;
  }

  // what is drawn until the server answers: scaled keys (rotations and copies: the server's preview)
  predict(a) {
    const g = this.g, app = this.app;
    if (g.kind !== "scale") return;
    for (const [name, c] of Object.entries(g.chans)) {
      const srv = g.server[name];
      if (srv && srv.key === JSON.stringify(a)) { app.byName.set(name, srv.model); continue; }
      const d = app.frozenDisp.get(name) || { scale: 1, offset: 0 };
      const vp = g.pivotValue / d.scale + d.offset, tp = g.pivotFrame / app.fpu;
      app.byName.set(name, predictScale(c.base, c.idx, a.ts, tp, a.vs, vp));
    }
    app.timeline.clipChanged(Object.keys(g.chans));
  }

  // a server preview arrived for the current amounts
  previewed(msg) {
    const g = this.g, app = this.app;
    if (!g) return;
    const key = JSON.stringify(g.amounts);
    for (const d of msg.header.channels || []) g.server[d.name] = { model: new Channel(d, msg.data, app.tables), key };
    if (g.kind !== "dup") for (const n of Object.keys(g.server)) if (g.server[n].key === key) app.byName.set(n, g.server[n].model);
    if (g.kind === "dup") for (const d of msg.header.channels || []) app.byName.set(d.name, g.server[d.name].model);
    app.timeline.clipChanged(Object.keys(g.chans || {}));
    app.render();
  }

  confirm() {
    const g = this.g, app = this.app;
    if (!g) return;
    this.g = null;
    if (g.kind === "grab") {
      const drag = g.drag;
      drag.modal = false;
      if (!drag.targets) { app.finishGesture(drag, false); app.emit("status", "Nothing moved"); return; }
      app.emit("status", `${this.summary(g, g.amounts)} — done`);
      app.endKeyDrag(drag);
      return;
    }
    const edit = this.edit(g);
    app.gesture = null;
    if (!edit) { this.restore(g); app.emit("status", `${LABEL[g.kind]}: nothing changed`); return; }
    app.emit("status", `${this.summary(g, g.amounts)} — done`);
    app.commit(edit, "commit", g.rev).then((h) => { if (!(h && h.ok)) this.restore(g); else this.done(); });
  }

  cancel() {
    const g = this.g, app = this.app;
    if (!g) return;
    this.g = null;
    if (g.kind === "grab") { app.cancelGesture(); app.emit("status", "Move cancelled"); return; }
    app.gesture = null;
    this.restore(g);
    app.emit("status", `${LABEL[g.kind]} cancelled`);
  }

  restore(g) {
    const app = this.app;
    for (const [name, c] of Object.entries(g.chans)) app.byName.set(name, c.base);
    this.done();
    app.timeline.clipChanged(Object.keys(g.chans));
  }

  done() {
    const app = this.app;
    app.live = new Set();
    app.frozenDisp = null;
    app.touch();
    app.emit("selection");
  }
}

function fmt(x) {
  if (!Number.isFinite(x)) return "—";
  return String(Number(x.toPrecision(6)));
}

// A local prediction of keys scaled in time about tp (by ts) and in value about vp (by vs): the
// keys and their handles scale; segments between two scaled keys transform with them, segments
// with one scaled end are stretched (the server's preview follows).
export function predictScale(model, idx, ts, tp, vs, vp) {
  const m = model.clone();
  const n = m.nkeys, C = 12;
  const sel = new Uint8Array(n);
  for (const i of idx) sel[i] = 1;
  const toff = tp - ts * tp, voff = vp - vs * vp;
  const T = (i) => model.keys[i * C], V = (i) => model.keys[i * C + 1];
  const nt = (i) => (sel[i] ? T(i) * ts + toff : T(i));
  const dv = (i) => (sel[i] ? V(i) * vs + voff - V(i) : 0);
  for (const i of idx) {
    const o = i * C;
    m.keys[o] = T(i) * ts + toff;
    m.keys[o + 1] = V(i) * vs + voff;
    if (!Number.isNaN(m.keys[o + 2])) m.keys[o + 2] = m.keys[o + 2] * vs + voff;
    m.keys[o + 3] *= ts; m.keys[o + 4] *= vs; m.keys[o + 5] *= ts; m.keys[o + 6] *= vs;
  }
  // segment rows between key i and i + 1
  let s = 0;
  for (let i = 0; i < n - 1; i++) {
    const a = T(i), b = T(i + 1), na = nt(i), nb = nt(i + 1);
    while (s < model.nseg && model.segs[s * 8] < b) {
      const o = s * 8;
      if (model.segs[o] >= a) {
        for (let j = 0; j < 4; j++) {
          const x = model.segs[o + j], y = model.segs[o + 4 + j];
          if (sel[i] && sel[i + 1]) { m.segs[o + j] = x * ts + toff; m.segs[o + 4 + j] = y * vs + voff; }
          else if (sel[i] || sel[i + 1]) {
            const f = b > a ? (x - a) / (b - a) : 0;
            m.segs[o + j] = na + f * (nb - na);
            m.segs[o + 4 + j] = y + dv(i) * (1 - f) + dv(i + 1) * f;
          }
        }
      }
      s++;
    }
  }
  const last = n - 1;
  m.ends = { ...model.ends, t0: m.keys[0], t1: n > 1 ? m.keys[last * C] : m.keys[0] + 1,
    pre: { ...model.ends.pre, value: model.ends.pre.value + dv(0) },
    post: { ...model.ends.post, value: model.ends.post.value + dv(last) } };
  return m;
}
