// Motion paths: the selected object's world positions over the clip's frames, as a polyline
// with a tick per frame and its keys marked, recomputed whenever a channel it depends on changes
// (a key dragged in the graph included). Editable as Maya's motion trails: dragging a frame point
// asks the server for the "path" edit (motioncurves.editor.ops.op_path: the object's translation
// channels keyed at that frame, shape kept elsewhere), previewed while dragging and committed on
// release as one undo step. The drag follows the object's driven translation axes: a plane
// facing the camera when all three are driven, the plane of two, the line of one.

import * as THREE from "../vendor/three.bundle.js";
import { Channel } from "./model.js";
import { dotTexture, COLORS } from "./shapes.js";

const MAX_FRAMES = 1200;
const HIT_PX = 9;
const PAST = new THREE.Color(0x6f9cff), FUTURE = new THREE.Color(0xd7dae0);

export class MotionPath {
  constructor(pv) {
    this.pv = pv;
    this.app = pv.app;
    this.group = new THREE.Group();
    this.group.name = "motion path";
    this.group.renderOrder = 10;
    pv.scene.add(this.group);
    this.valid = false;
    this.frames = [];
    this.world = [];       // Float64 world positions, 3 per frame
    this.keyFrames = [];
    this.dragging = null;
    this.hover = -1;
    this.drawnPlayhead = NaN;
    const dot = dotTexture();
    const pts = (size, color, opacity = 1) => new THREE.PointsMaterial({ size, sizeAttenuation: false, map: dot, color,
      transparent: true, opacity, alphaTest: 0.3, depthTest: false, depthWrite: false });
    this.lineMat = new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.95, depthTest: false, depthWrite: false });
    this.tickMat = pts(4, 0xffffff, 0.85);
    this.tickMat.vertexColors = true;
    this.keyMat = pts(9, COLORS.key);
    this.nowMat = pts(12, 0xffffff);
    this.hotMat = pts(13, COLORS.accent);
  }

  reset() { this.clear(); this.valid = false; this.dragging = null; }
  invalidate() { this.valid = false; }

  clear() {
    for (const o of [...this.group.children]) { this.group.remove(o); if (o.geometry) o.geometry.dispose(); }
  }

  entry() {
    const e = this.pv.selected;
    if (!e || !this.pv.showPath) return null;
    for (let o = e.node; o; o = o.parent) { const x = this.pv.byObject.get(o); if (x && x.drivers.length) return e; }
    return null;
  }

  // the frames playback loops over (the preview range, or the clip's keys), as Blender's "scene range"
  frameRange() {
    const r = this.app.timeline.range();
    if (!r) return null;
    let f0 = Math.floor(r[0] + 1e-9), f1 = Math.ceil(r[1] - 1e-9);
    if (f1 - f0 > MAX_FRAMES) {
      const c = Math.round(this.app.timeline.frame);
      f0 = Math.max(f0, c - MAX_FRAMES / 2); f1 = Math.min(f1, f0 + MAX_FRAMES);
    }
    return [f0, f1];
  }

  // the world matrix of a node at time t (driven ancestors evaluated, the others as they are)
  worldAt(node, t, out) {
    const chain = [];
    for (let o = node; o && o !== this.pv.scene; o = o.parent) chain.push(o);
    out.identity();
    const m = new THREE.Matrix4(), p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
    for (let i = chain.length - 1; i >= 0; i--) {
      const o = chain[i], e = this.pv.byObject.get(o);
      if (e && e.drivers.length) { this.pv.evalLocal(e, t, p, q, s); m.compose(p, q, s); } else { o.updateMatrix(); m.copy(o.matrix); }
      out.multiply(m);
    }
    return out;
  }

  compute(e) {
    const range = this.frameRange();
    this.frames = []; this.world = []; this.keyFrames = [];
    if (!range) return;
    const fpu = this.app.fpu, w = new THREE.Matrix4();
    for (let f = range[0]; f <= range[1]; f++) {
      this.worldAt(e.node, f / fpu, w);
      this.frames.push(f);
      this.world.push(w.elements[12], w.elements[13], w.elements[14]);
    }
    // the object's keys: of its translation channels when it has any, else of all its channels
    const tr = e.desc.translate.filter(Boolean).map((d) => d.channel);
    const names = tr.length ? tr : e.drivers;
    const seen = new Set();
    for (const n of names) {
      const ch = this.app.channel(n);
      if (!ch) continue;
      for (let i = 0; i < ch.nkeys; i++) {
        const f = ch.t(i) * fpu;
        if (f < range[0] - 1e-9 || f > range[1] + 1e-9) continue;
        const k = Math.round(f * 1e6);
        if (seen.has(k)) continue;
        seen.add(k);
        this.worldAt(e.node, ch.t(i), w);
        this.keyFrames.push({ frame: f, p: [w.elements[12], w.elements[13], w.elements[14]] });
      }
    }
  }

  update() {
    const e = this.entry();
    if (!e) { if (this.group.children.length) this.clear(); this.valid = false; this.entryShown = null; return; }
    const ph = this.app.timeline.frame;
    if (this.valid && this.entryShown === e && ph === this.drawnPlayhead && !this.dragging) return;
    if (!this.valid || this.entryShown !== e) { this.compute(e); this.valid = true; this.entryShown = e; }
    this.drawnPlayhead = ph;
    this.clear();
    const n = this.frames.length;
    if (!n) return;
    const pos = new Float32Array(this.world), col = new Float32Array(n * 3);
    for (let i = 0; i < n; i++) (this.frames[i] <= ph ? PAST : FUTURE).toArray(col, i * 3);
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
    g.setAttribute("color", new THREE.BufferAttribute(col, 3));
    const line = new THREE.Line(g, this.lineMat);
    const ticks = new THREE.Points(g, this.tickMat);
    const kg = new THREE.BufferGeometry();
    kg.setAttribute("position", new THREE.Float32BufferAttribute(this.keyFrames.flatMap((k) => k.p), 3));
    const keys = new THREE.Points(kg, this.keyMat);
    for (const o of [line, ticks, keys]) { o.renderOrder = 10; o.frustumCulled = false; }
    this.group.add(line, ticks, keys);
    const cur = this.frames.indexOf(Math.round(ph));
    const hot = this.dragging ? this.dragging.target : (this.hover >= 0 ? this.point(this.hover) : null);
    if (cur >= 0 && Math.abs(ph - Math.round(ph)) < 1e-9 && !this.dragging) this.group.add(this.marker(this.point(cur), this.nowMat));
    if (hot) this.group.add(this.marker(hot, this.hotMat));
  }

  marker(p, mat) {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute([p.x, p.y, p.z], 3));
    const m = new THREE.Points(g, mat);
    m.renderOrder = 11;
    m.frustumCulled = false;
    return m;
  }

  point(i) { return new THREE.Vector3(this.world[3 * i], this.world[3 * i + 1], this.world[3 * i + 2]); }
  points() { const out = []; for (let i = 0; i < this.frames.length; i++) out.push(this.point(i)); return out; }

  // the frame point under the pointer (page coordinates), or -1
  hit(ev) {
    if (!this.valid || !this.entry()) return -1;
    const r = this.pv.canvas.getBoundingClientRect(), cam = this.pv.activeCamera();
    let best = -1, bd = HIT_PX * HIT_PX;
    const v = new THREE.Vector3();
    for (let i = 0; i < this.frames.length; i++) {
      v.set(this.world[3 * i], this.world[3 * i + 1], this.world[3 * i + 2]).project(cam);
      if (v.z > 1) continue;
      const x = r.left + ((v.x + 1) / 2) * r.width, y = r.top + ((1 - v.y) / 2) * r.height;
      const d = (x - ev.clientX) ** 2 + (y - ev.clientY) ** 2;
      if (d < bd) { bd = d; best = i; }
    }
    return best;
  }

  pagePos(frame) {
    const i = this.frames.indexOf(frame);
    if (i < 0) return null;
    const r = this.pv.canvas.getBoundingClientRect();
    const v = this.point(i).project(this.pv.activeCamera());
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
  }

  // -- dragging ----------------------------------------------------------------------------------
  tryStartDrag(ev) {
    const i = this.hit(ev);
    if (i < 0) return false;
    const e = this.entry();
    const axes = [0, 1, 2].filter((k) => e.desc.translate[k]);
    if (!axes.length) {
      this.app.emit("status", `${e.desc.name} has no translation channel: its path cannot be dragged`);
      return false;
    }
    const locked = axes.map((k) => e.desc.translate[k].channel).filter((n) => !this.app.channel(n)?.editable || this.app.isLocked?.(n));
    if (locked.length) {
      this.app.emit("status", `${locked[0]} is ${this.app.channel(locked[0])?.editable ? "locked" : "not editable"}: the path cannot be dragged`);
      return false;
    }
    const frame = this.frames[i], t = frame / this.app.fpu;
    const P = this.point(i);
    const parent = new THREE.Matrix4();
    if (e.node.parent) this.worldAt(e.node.parent, t, parent);
    const dirs = axes.map((k) => new THREE.Vector3().setComponent(k, 1).transformDirection(parent));
    const base = new Map();
    for (const k of axes) { const n = e.desc.translate[k].channel; base.set(n, this.app.channel(n)); }
    this.dragging = { e, frame, t, P, dirs, base, x0: ev.clientX, y0: ev.clientY, moved: false, target: P.clone(),
      inflight: false, pending: null, edit: null };
    this.pv.canvas.setPointerCapture?.(ev.pointerId);
    return true;
  }

  targetFor(ev) {
    const g = this.dragging, pv = this.pv;
    const ray = new THREE.Raycaster();
    ray.setFromCamera(pv.ndc(ev), pv.activeCamera());
    const view = new THREE.Vector3();
    pv.activeCamera().getWorldDirection(view);
    if (g.dirs.length === 1) {
      const a = g.dirs[0], far = pv.size * 1e4;
      const out = new THREE.Vector3();
      ray.ray.distanceSqToSegment(g.P.clone().addScaledVector(a, -far), g.P.clone().addScaledVector(a, far), null, out);
      return out;
    }
    let normal = view.clone();
    if (g.dirs.length === 2) {
      const n = new THREE.Vector3().crossVectors(g.dirs[0], g.dirs[1]).normalize();
      if (Math.abs(n.dot(view)) > 0.15) normal = n;
    }
    const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, g.P);
    return ray.ray.intersectPlane(plane, new THREE.Vector3());
  }

  onMove(ev) {
    const g = this.dragging;
    if (!g) {
      const i = this.hit(ev);
      if (i !== this.hover) { this.hover = i; this.drawnPlayhead = NaN; this.pv.canvas.style.cursor = i >= 0 ? "move" : ""; this.pv.requestRender(); }
      return;
    }
    if (!g.moved && Math.hypot(ev.clientX - g.x0, ev.clientY - g.y0) < 3) return;
    g.moved = true;
    const p = this.targetFor(ev);
    if (!p) return;
    g.target = p;
    g.edit = { type: "path", object: g.e.desc.name, t: g.t, to: [p.x, p.y, p.z] };
    this.sendPreview();
    this.drawnPlayhead = NaN;
    this.pv.requestRender();
  }

  sendPreview() {
    const g = this.dragging;
    if (!g || !g.edit) return;
    if (g.inflight) { g.pending = true; return; }
    g.inflight = true; g.pending = false;
    const edit = g.edit;
    this.app.wire.request("preview", { edit, base: this.app.version, client: this.app.tabId }).then((msg) => {
      g.inflight = false;
      if (this.dragging !== g) return;
      const h = msg.header;
      if (h.ok) {
        for (const d of h.channels || []) this.app.byName.set(d.name, new Channel(d, msg.data, this.app.tables));
        this.app.touch();
      } else this.app.emit("error", h.error);
      if (g.pending) this.sendPreview();
    }).catch(() => { g.inflight = false; });
  }

  endDrag() {
    const g = this.dragging;
    this.dragging = null;
    if (!g) return;
    if (!g.moved || !g.edit) { this.restore(g); return; }
    this.app.commit(g.edit).then((h) => { if (!h || !h.ok) this.restore(g); this.invalidate(); this.pv.requestRender(); });
  }

  cancelDrag() {
    const g = this.dragging;
    this.dragging = null;
    if (g) this.restore(g);
  }

  restore(g) {
    for (const [n, ch] of g.base) if (ch) this.app.byName.set(n, ch);
    this.app.touch();
    this.invalidate();
    this.pv.requestRender();
  }
}
