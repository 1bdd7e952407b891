// The 3-D preview: what the curves drive, moving with the playhead, beside the graph.
//
// The server describes the scene (motioncurves.scene.describe, fetched from /scene.json): objects,
// their hierarchy and rest transforms, and for each property the channel that drives it as
// `offset + scale * channel(t)`. This view only draws: at the playhead it evaluates those
// channels with the very models the graph draws (Channel.evaluate), puts the values on three.js
// nodes (Euler angles composed in the listed order, quaternions normalised) and renders. glTF
// scenes are the file itself (GLTFLoader: meshes, skins, morph targets), BVH and glTF without
// its file are joints and bones, other clips the shapes of shapes.js. Motion paths: motionpath.js.

import * as THREE from "../vendor/three.bundle.js";
import { makeShape, makeBone, boneMaterial, setFrustum, outline, COLORS } from "./shapes.js";
import { MotionPath } from "./motionpath.js";
import { PREF_KEY, layOutPreview, previewWidth } from "./pvlayout.js";

const AXIS = { X: new THREE.Vector3(1, 0, 0), Y: new THREE.Vector3(0, 1, 0), Z: new THREE.Vector3(0, 0, 1) };
const MAX_GAUGES = 12;
const _q = new THREE.Quaternion();

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

function niceStep(x) {
  const p = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

export class Preview {
  constructor(app, host, toggleButton, options = {}) {
    this.app = app;
    this.forced = options.visible ?? null;  // from the URL (#...&preview=0): this load only
    this.host = host;
    this.button = toggleButton;
    this.desc = null;
    this.descKey = "";
    this.entries = [];
    this.byName = new Map();
    this.root = null;
    this.selected = null;
    this.dirty = true;
    this.lastT = NaN;
    this.models = [];
    this.drawnCount = 0;
    this.drawnT = NaN;
    this.lookThrough = false;
    this.showPath = true;
    this.loading = null;
    this.signature = "";
    this.userChoice = null;
    this.firstScene = options.scene || null;  // a Promise of /scene.json's Response
    try { const p = JSON.parse(localStorage.getItem(PREF_KEY) || "{}"); this.width = p.width; this.showPath = p.path ?? true; } catch { /* private mode */ }
    this.buildDom();
    this.initThree();
    this.path = new MotionPath(this);
    // time and channel changes from the timeline (timeline.js); the document and the selection from the app
    this.timeline = app.timeline;
    this.timeline.subscribe((ev) => {
      // while playing, the pose is drawn in the animation frame that chose the frame (the
      // timeline's tick, like the graph: App.drawNow), so the view and its "frame N" never
      // trail the frame counter (drawn at the next animation frame, they showed the frame before)
      if (ev === "playhead" && this.timeline.playing) this.drawNow();
      else if (ev === "playhead" || ev === "clip" || ev === "range") this.onTime(ev);
      else if (ev === "play") this.requestRender();  // stopped: drawn again at full resolution
    });
    app.on((what) => this.onEvent(what));
    if (app.ready) this.refresh();
  }

  // -- DOM ---------------------------------------------------------------------------------------
  buildDom() {
    const h = this.host;
    h.textContent = "";
    const head = el("div", "pv-head");
    this.title = el("span", "pv-title", "3-D preview");
    this.sub = el("span", "pv-sub", "");
    head.append(this.title, this.sub, el("span", "spacer"));
    const btn = (cls, title, svg, fn) => {
      const b = el("button", `icon pv-btn ${cls}`);
      b.title = title;
      b.innerHTML = svg;
      b.onclick = fn;
      head.appendChild(b);
      return b;
    };
    this.btnCamera = btn("pv-cam", "Look through the clip's camera (its focal length)",
      '<svg viewBox="0 0 24 24"><rect x="3" y="7" width="13" height="10" rx="2"/><path d="m16 11 5-3v8l-5-3"/></svg>',
      () => this.setLookThrough(!this.lookThrough));
    this.btnPath = btn("pv-path", "Motion path of the selected object",
      '<svg viewBox="0 0 24 24"><path d="M4 18c3-9 6-12 9-9s4 4 7-3"/><circle cx="4" cy="18" r="1.6"/><circle cx="11.5" cy="9" r="1.6"/><circle cx="20" cy="6" r="1.6"/></svg>',
      () => { this.showPath = !this.showPath; this.savePrefs(); this.updateButtons(); this.path.invalidate(); this.requestRender(); });
    btn("pv-frame", "Frame the selected object (F)",
      '<svg viewBox="0 0 24 24"><path d="M4 9V4h5M20 9V4h-5M4 15v5h5M20 15v5h-5"/><circle cx="12" cy="12" r="2.5"/></svg>',
      () => this.frameSelected());
    btn("pv-close", "Hide the 3-D preview",
      '<svg viewBox="0 0 24 24"><path d="M6 6l12 12M18 6 6 18"/></svg>', () => this.setVisible(false, true));
    const body = el("div", "pv-body");
    this.canvas = el("canvas", "pv-canvas");
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute("aria-label", "3-D preview");
    this.gauges = el("div", "pv-gauges");
    this.hud = el("div", "pv-hud");
    this.notes = el("div", "pv-notes");
    body.append(this.canvas, this.gauges, this.hud, this.notes);
    const split = el("div", "pv-split");
    split.title = "Drag to resize";
    h.append(split, head, body);
    this.body = body;
    split.addEventListener("pointerdown", (e) => this.startResize(e));
    if (this.button) this.button.onclick = () => this.setVisible(this.host.hidden, true);
  }

  startResize(e) {
    e.preventDefault();
    const x0 = e.clientX, w0 = this.host.getBoundingClientRect().width;
    const move = (ev) => this.setWidth(previewWidth(w0 - (ev.clientX - x0)));
    const up = () => { window.removeEventListener("pointermove", move); window.removeEventListener("pointerup", up); this.savePrefs(); };
    window.addEventListener("pointermove", move);
    window.addEventListener("pointerup", up);
  }

  // w: the user's width (dragged; undefined: never), laid out within what the editor's width allows
  // now (pvlayout.js), and again whenever the editor's width changes (a notebook's output widened)
  setWidth(w) {
    this.width = w;
    document.getElementById("app").style.setProperty("--preview-w", `${previewWidth(w)}px`);
    if (!this.widthObserver) {
      let last = document.body.clientWidth;
      this.widthObserver = new ResizeObserver(() => {
        if (document.body.clientWidth !== last && this.visible) this.setWidth(this.width);
        last = document.body.clientWidth;
      });
      this.widthObserver.observe(document.body);
    }
  }

  // the width and the path toggle are the user's; shown or hidden is remembered per file
  fileKey() { return `${PREF_KEY}:${this.app.state.path || ""}`; }
  savePrefs() {
    try {
      localStorage.setItem(PREF_KEY, JSON.stringify({ width: this.width, path: this.showPath }));
      if (this.userChoice !== null) localStorage.setItem(this.fileKey(), JSON.stringify(this.userChoice));
    } catch { /* private mode */ }
  }
  loadFileChoice() {
    try { const v = localStorage.getItem(this.fileKey()); this.userChoice = v === null ? null : JSON.parse(v); } catch { this.userChoice = null; }
  }

  // Shown by default whenever the clip drives something; the toggle (toolbar, header) overrides.
  setVisible(on, byUser = false) {
    if (byUser) { this.userChoice = on; this.savePrefs(); }
    const was = !this.host.hidden;
    layOutPreview(this.host, on, previewWidth(this.width));
    if (on) this.setWidth(this.width);
    if (this.button) this.button.classList.toggle("on", on);
    if (on !== was) {
      this.resize();
      this.requestRender();
      // the graph lost or gained room: frame it again while the user has not moved it yet
      if (!byUser && !this.app.view.moved) requestAnimationFrame(() => { if (!this.app.view.moved) this.app.frameAll(); });
    }
  }

  get visible() { return !this.host.hidden; }

  updateButtons() {
    this.btnCamera.classList.toggle("on", this.lookThrough);
    this.btnCamera.hidden = !this.cameraEntry();
    this.btnPath.classList.toggle("on", this.showPath);
  }

  // -- three.js --------------------------------------------------------------------------------
  initThree() {
    // Software WebGL (SwiftShader, llvmpipe: machines without a GPU) pays dearly for multisampling:
    // there the view is drawn without it, and supersampled once the picture is still.
    this.software = softwareWebGL();
    const r = new THREE.WebGLRenderer({ canvas: this.canvas, antialias: !this.software, powerPreference: "high-performance" });
    r.setPixelRatio(this.software ? Math.min(2 * (window.devicePixelRatio || 1), 3) : window.devicePixelRatio || 1);
    r.setClearColor(0x1b1c20, 1);
    this.renderer = r;
    this.scene = new THREE.Scene();
    this.scene.fog = new THREE.Fog(0x1b1c20, 10, 100);  // the ground fades out (distances follow the view)
    this.camera = new THREE.PerspectiveCamera(38, 1.5, 0.01, 1000);
    this.controls = new THREE.OrbitControls(this.camera, this.canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener("change", () => this.requestRender());
    this.controls.addEventListener("start", () => { this.interacting = true; this.cameraMoved = true; });
    this.controls.addEventListener("end", () => { this.interacting = false; this.requestRender(); });
    this.scene.add(new THREE.HemisphereLight(0xdfe6ff, 0x2a2b30, 1.6));
    this.sun = new THREE.DirectionalLight(0xffffff, 2.2);
    this.scene.add(this.sun, this.sun.target);
    new ResizeObserver(() => { this.resize(); this.requestRender(); }).observe(this.body);
    this.bindPointer();
  }

  // With software WebGL the view is drawn at the screen's resolution while playing or orbiting,
  // and at twice that (supersampled: smooth edges) when it stops.
  pixelRatio() {
    const dpr = window.devicePixelRatio || 1;
    if (!this.software) return dpr;
    return (this.timeline.playing || this.interacting) ? dpr : Math.min(2 * dpr, 3);
  }

  resize() {
    const w = this.body.clientWidth, h = this.body.clientHeight;
    if (!(w > 0 && h > 0)) return;
    this.renderer.setPixelRatio(this.pixelRatio());
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    // the objects were framed for the shape the view had then (none while it was hidden): until
    // the user moves the camera, they are framed again for its new shape
    if (this.root && this.framedAspect !== undefined && Math.abs(this.framedAspect - w / h) > 1e-3 * (w / h)
        && !this.cameraMoved && !this.lookThrough) this.frameAll();
  }

  // pose and draw now (within an animation frame's callback) when a draw is due, not at the next one
  drawNow() {
    this.sync();
    if (this._raf) { cancelAnimationFrame(this._raf); this._raf = 0; this.draw(); }
  }

  requestRender() {
    if (this._raf || !this.visible) return;
    this._raf = requestAnimationFrame(() => { this._raf = 0; this.draw(); });
  }

  // -- the description ---------------------------------------------------------------------------
  onEvent(what) {
    if (what === "ready" || what === "channels") {
      const sig = this.channelSignature();
      if (sig !== this.signature) { this.signature = sig; this.refresh(); }
      this.syncSelection();
      this.dirty = true;
    } else if (what === "selection") this.syncSelection();
  }

  onTime(ev) {
    if (ev === "range") this.path.invalidate();
    this.sync();
  }

  channelSignature() {
    const app = this.app;
    return app.order.map((n) => { const c = app.channel(n); return c ? `${n}|${c.kind}|${c.desc.unit}|${c.desc.rotation_order}` : n; }).join("\n");
  }

  async refresh() {
    // the first description is the one boot.js fetched to lay the page out (options.scene)
    const fetched = this.firstScene || this.app.wire.get("/scene.json");
    this.firstScene = null;
    const mine = (this.loading = fetched
      .then((r) => (r.ok ? r.json() : Promise.reject(new Error(`the editor server refused the scene (${r.status})`)))));
    let desc;
    try { desc = await mine; } catch (e) { this.app.emit("error", e.message); return; }
    if (this.loading !== mine) return;  // a newer request is on its way
    const key = JSON.stringify({ ...desc, size: 0 });
    if (key === this.descKey) return;
    const first = !this.desc;
    this.descKey = key;
    this.desc = desc;
    const hasObjects = desc.objects.length > 0;
    if (first) this.loadFileChoice();
    this.setVisible(first && this.forced !== null ? this.forced : (this.userChoice ?? hasObjects));
    await this.build(desc, first);
  }

  async build(desc, first) {
    if (this.root) { this.scene.remove(this.root); disposeTree(this.root); }
    this.root = new THREE.Group();
    this.root.name = "motioncurves";
    this.scene.add(this.root);
    this.entries = [];
    this.byName = new Map();
    this.byObject = new Map();
    this.pickables = [];
    const size = desc.size > 0 ? desc.size : 1;
    this.size = size;
    const src = desc.source === "gltf" ? (desc.file ? "glTF scene" : "glTF nodes") : desc.source === "bvh" ? "BVH skeleton" : "channels";
    // what the view shows and its length unit, in words ("channels · m" read as a cut-off text)
    this.sub.textContent = `${src}${desc.unit ? ` · lengths in ${desc.unit}` : ""}`;
    this.sub.title = `The 3-D preview shows the ${src}${desc.unit ? `; lengths are in ${desc.unit}` : ""}`;
    this.notes.textContent = (desc.notes || []).join("\n");
    this.notes.hidden = !(desc.notes || []).length;
    if (desc.source === "gltf" && desc.file) await this.buildGltf(desc);
    else this.buildNodes(desc);
    this.buildGauges(desc);
    this.buildGround(desc, first);
    this.path.reset();
    this.updateButtons();
    this.syncSelection();
    this.dirty = true;
    this.models = [];
    this.sync();
    this.ready = true;
  }

  entryFor(d, node, shape) {
    const e = { desc: d, node, shape, rest: { p: node.position.clone(), q: node.quaternion.clone(), s: node.scale.clone() },
      drivers: driverChannels(d), materials: shape ? shape.materials : [] };
    this.entries.push(e);
    this.byName.set(d.name, e);
    this.byObject.set(node, e);
    return e;
  }

  // BVH joints, glTF nodes without their file, and the objects of the naming convention.
  buildNodes(desc) {
    const size = this.size, joints = desc.source !== "channels";
    const nodes = new Map();
    // a joint's sphere and bones scale with the skeleton: the median bone length
    const lens = desc.objects.filter((d) => d.parent).map((d) => Math.hypot(...d.t)).filter((x) => x > 0).sort((a, b) => a - b);
    const jointR = joints ? Math.max((lens[Math.floor(lens.length / 2)] || size * 0.05) * 0.08, size * 1e-3) : 0;
    const unit = desc.source === "channels" ? Math.min(Math.max(niceStep(size / 6), 0.5), 2) : jointR;
    for (const d of desc.objects) {
      const node = new THREE.Object3D();
      node.name = d.name;
      node.position.fromArray(d.t);
      node.quaternion.fromArray(d.r);
      node.scale.fromArray(d.s);
      if (d.matrix) new THREE.Matrix4().fromArray(d.matrix).decompose(node.position, node.quaternion, node.scale);
      const parent = d.parent ? nodes.get(d.parent) : null;
      (parent || this.root).add(node);
      nodes.set(d.name, node);
      const shape = makeShape(d, unit);
      node.add(shape.group);
      const e = this.entryFor(d, node, shape);
      for (const m of shape.pickables) { m.userData.entry = e; this.pickables.push(m); }
      if (shape.camera) e.camera = shape.camera;
      if (shape.light) { e.light = shape.light; e.bulb = shape.bulb; e.glow = shape.glow; }
      if (shape.gizmo) e.gizmo = shape.gizmo;
      if (joints && parent) {
        const pe = this.byObject.get(parent);
        if (!pe.boneMaterial) { pe.boneMaterial = boneMaterial(); pe.materials = [...pe.materials, pe.boneMaterial]; }
        const b = makeBone(new THREE.Vector3().fromArray(d.t), pe.boneMaterial);
        if (b) { parent.add(b); b.userData.entry = pe; this.pickables.push(b); }
      }
    }
    // a camera with nothing in front of it: a stand-in subject at the origin
    if (desc.source === "channels" && desc.objects.every((d) => d.shape === "camera" || d.shape === "light")
      && desc.objects.some((d) => d.shape === "camera")) {
      const s = makeShape({ name: "stand-in", shape: "figure" }, 1);
      s.group.name = "stand-in subject";
      this.root.add(s.group);
    }
  }

  async buildGltf(desc) {
    const manager = new THREE.LoadingManager();
    const loader = new THREE.GLTFLoader(manager);
    if (this.app.wire.token) loader.setRequestHeader({ Authorization: `Bearer ${this.app.wire.token}` });
    let gltf;
    try {
      // a transport without HTTP (the notebook widget) hands the scene's files over as blobs
      if (this.app.wire.urlModifier && desc.files) manager.setURLModifier(await this.app.wire.urlModifier(desc.files));
      gltf = await loader.loadAsync(desc.file);
    } catch (e) {
      this.notes.hidden = false;
      this.notes.textContent = `The scene ${desc.file} could not be loaded (${e.message || e}); drawn as nodes.`;
      this.buildNodes(desc);
      return;
    }
    const scene = gltf.scene || gltf.scenes[0];
    this.root.add(scene);
    const byIndex = new Map();
    scene.traverse((o) => {
      const a = gltf.parser.associations.get(o);
      if (a && a.nodes !== undefined && !byIndex.has(a.nodes)) byIndex.set(a.nodes, o);
      if (o.isSkinnedMesh || o.isMesh) o.frustumCulled = false;
      if (o.isMesh) this.pickables.push(o);
    });
    const missing = [];
    for (const d of desc.objects) {
      const node = byIndex.get(d.node);
      if (!node) { if (d.drivers?.length || d.channels.length) missing.push(d.name); continue; }
      const e = this.entryFor(d, node, null);
      const meshes = [];
      node.traverse((o) => { if (o.isMesh && o.material) meshes.push(o); });
      e.meshes = meshes.filter((m) => m === node || m.parent === node);
      e.materials = [...new Set(meshes.map((m) => m.material).flat())].filter((m) => m && m.emissive);
    }
    if (missing.length) {
      this.notes.hidden = false;
      this.notes.textContent += `${this.notes.textContent ? "\n" : ""}Not in the scene file: ${missing.join(", ")}`;
    }
    for (const m of this.pickables) {
      let o = m;
      while (o && !this.byObject.has(o)) o = o.parent;
      m.userData.entry = o ? this.byObject.get(o) : null;
    }
    this.gltf = gltf;
  }

  buildGauges(desc) {
    this.gauges.textContent = "";
    this.gaugeRows = [];
    const list = desc.gauges || [];
    this.gauges.hidden = !list.length;
    for (const g of list.slice(0, MAX_GAUGES)) {
      const row = el("div", "pv-gauge");
      row.title = g.channel;
      const label = el("span", "pv-glabel", g.label);
      const bar = el("span", "pv-gbar");
      const fill = el("span", "pv-gfill");
      bar.appendChild(fill);
      const value = el("span", "pv-gvalue", "");
      row.append(label, bar, value);
      row.onclick = () => this.selectChannels([g.channel]);
      this.gauges.appendChild(row);
      this.gaugeRows.push({ g, fill, value, row });
    }
    if (list.length > MAX_GAUGES) this.gauges.appendChild(el("div", "pv-gmore", `+ ${list.length - MAX_GAUGES} more channels`));
  }

  buildGround(desc, first) {
    const box = new THREE.Box3();
    if (this.root) box.setFromObject(this.root, true);
    const size = Math.max(this.size, box.isEmpty() ? 0 : box.getSize(new THREE.Vector3()).length(), 1e-6);
    const step = niceStep(size / 8);
    const half = Math.ceil((size * 1.2) / step) * step;
    const n = Math.round((2 * half) / step);
    const grid = new THREE.GridHelper(2 * half, n, 0x4a4d57, 0x2e3036);
    grid.material.transparent = true;
    grid.material.opacity = 0.9;
    grid.name = "ground grid";
    const floor = new THREE.Mesh(new THREE.CircleGeometry(half * 6, 64),
      new THREE.MeshStandardMaterial({ color: COLORS.ground, roughness: 0.95, metalness: 0 }));
    floor.rotation.x = -Math.PI / 2;
    floor.position.y = -size * 1e-4;
    floor.name = "ground";
    this.root.add(grid);
    this.grid = grid; this.floor = floor;
    // a floor to catch the clip's lights (drawn only then: it is most of the pixels to shade)
    if (this.entries.some((e) => e.light)) this.root.add(floor);
    this.sun.position.set(size * 0.8, size * 1.6, size * 1.1);
    this.camera.near = size * 1e-3;
    this.camera.far = size * 200;
    this.camera.updateProjectionMatrix();
    if (first) this.frameAll();
  }

  // the box the objects' origins sweep over the clip, with the drawn content at the playhead
  motionBox(box) {
    const b = box.clone();
    const r = this.app.keyRange();
    if (!r || !this.entries.length) return b;
    const p = new THREE.Vector3(), n = 24;
    for (let k = 0; k <= n; k++) {
      this.applyPose((r[0] + ((r[1] - r[0]) * k) / n) / this.app.fpu);
      for (const e of this.entries) if (e.drivers.length) b.expandByPoint(e.node.getWorldPosition(p));
    }
    this.lastT = NaN;
    return b;
  }

  frame(box) {
    const c = box.getCenter(new THREE.Vector3());
    const r = Math.max(box.getSize(new THREE.Vector3()).length() / 2, this.size * 0.05, 1e-6);
    const vfov = (this.camera.fov * Math.PI) / 180;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.camera.aspect);
    const dist = (r / Math.sin(Math.min(vfov, hfov) / 2)) * 1.02;
    const dir = new THREE.Vector3(0.6, 0.62, 1).normalize();
    this.camera.position.copy(c).addScaledVector(dir, dist);
    this.controls.target.copy(c);
    this.controls.update();
    this.framedAspect = this.camera.aspect;
    this.requestRender();
  }

  // every object over the whole clip (not the ground: its grid reaches far beyond them)
  frameAll() {
    const box = new THREE.Box3();
    for (const c of this.root.children) if (c !== this.grid && c !== this.floor) box.expandByObject(c, true);
    this.frame(box.isEmpty() ? new THREE.Box3(new THREE.Vector3(-1, 0, -1), new THREE.Vector3(1, 1, 1)) : this.motionBox(box));
  }

  frameSelected() {
    const e = this.selected;
    if (!e) { this.frameAll(); return; }
    const box = new THREE.Box3().setFromObject(e.node, true);
    if (box.isEmpty()) box.expandByPoint(e.node.getWorldPosition(new THREE.Vector3()));
    const pts = this.showPath ? this.path.points() : [];
    for (const p of pts) box.expandByPoint(p);
    const s = box.getSize(new THREE.Vector3()).length();
    if (s < this.size * 0.05) box.expandByScalar(this.size * 0.05);
    this.frame(box);
  }

  // -- evaluation --------------------------------------------------------------------------------
  value(drv, t) {
    if (!drv) return null;
    const ch = this.app.channel(drv.channel);
    if (!ch) return null;
    return drv.offset + drv.scale * ch.evaluate(t);
  }

  // The local transform of an entry at time t (rest values where nothing drives it).
  evalLocal(e, t, p, q, s) {
    const d = e.desc;
    p.copy(e.rest.p); q.copy(e.rest.q); s.copy(e.rest.s);
    for (let k = 0; k < 3; k++) {
      const v = this.value(d.translate[k], t);
      if (v !== null) p.setComponent(k, v);
      const w = this.value(d.resize[k], t);
      if (w !== null) s.setComponent(k, w);
    }
    const r = d.rotate;
    if (r && r.kind === "quaternion") {
      const c = r.channels.map((n) => this.app.channel(n));
      if (c.every(Boolean)) q.set(c[0].evaluate(t), c[1].evaluate(t), c[2].evaluate(t), c[3].evaluate(t)).normalize();
    } else if (r) {
      q.identity();
      for (let k = 0; k < r.axes.length; k++) {
        const a = this.value(r.drivers[k], t);
        if (a !== null) q.multiply(_q.setFromAxisAngle(AXIS[r.axes[k]], a));
      }
    }
  }

  applyPose(t) {
    for (const e of this.entries) {
      const n = e.node;
      if (e.drivers.length) this.evalLocal(e, t, n.position, n.quaternion, n.scale);
      const d = e.desc;
      if (e.light) {
        const inten = this.value(d.light.intensity, t) ?? 1;
        const rgb = d.light.color.map((c, k) => this.value(c, t) ?? d.light.rest_color[k]);
        e.light.color.setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
        e.light.intensity = Math.max(inten, 0) * this.size * this.size * 1.5;
        e.lightValues = { intensity: inten, color: rgb };
        const k = Math.min(Math.max(inten, 0), 1);
        e.bulb.material.color.setRGB(0.13 + (rgb[0] - 0.13) * k, 0.13 + (rgb[1] - 0.13) * k, 0.13 + (rgb[2] - 0.13) * k, THREE.SRGBColorSpace);
        e.glow.material.color.setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
        e.glow.material.opacity = 0.9 * k;
      }
      if (e.camera) {
        const f = this.value(d.camera.focal_length, t) ?? d.camera.rest_focal_length;
        e.focal = f;
        e.camera.filmGauge = d.camera.sensor_width;
        e.camera.aspect = this.camera.aspect;
        e.camera.setFocalLength(Math.max(f, 1e-3));
        if (e.gizmo) setFrustum(e.gizmo, Math.max(f, 1e-3), d.camera.sensor_width, 1.5);
      }
      if (d.weights && e.meshes) {
        const w = d.weights.map((x) => this.value(x, t));
        for (const m of e.meshes) {
          if (!m.morphTargetInfluences) continue;
          for (let k = 0; k < w.length; k++) if (w[k] !== null && k < m.morphTargetInfluences.length) m.morphTargetInfluences[k] = w[k];
        }
        e.weightValues = w;
      }
    }
    this.root.updateMatrixWorld(true);
    this.lastT = t;
  }

  // Called after each graph frame: redraw when the playhead or a driving channel changed.
  sync() {
    if (!this.desc || !this.visible) return;
    const t = this.timeline.time;
    const models = [];
    for (const e of this.entries) for (const n of e.drivers) models.push(this.app.channel(n));
    for (const r of this.gaugeRows || []) models.push(this.app.channel(r.g.channel));
    let changed = this.dirty || t !== this.lastT || models.length !== this.models.length;
    if (!changed) for (let i = 0; i < models.length; i++) if (models[i] !== this.models[i]) { changed = true; break; }
    if (!changed) return;
    const modelsChanged = this.dirty || models.length !== this.models.length || models.some((m, i) => m !== this.models[i]);
    this.models = models;
    this.dirty = false;
    this.applyPose(t);
    this.updateGauges(t);
    if (modelsChanged) this.path.invalidate();
    this.requestRender();
  }

  updateGauges(t) {
    for (const r of this.gaugeRows || []) {
      const ch = this.app.channel(r.g.channel);
      if (!ch) continue;
      const v = ch.evaluate(t);
      const [lo, hi] = ch.range || [0, 1];
      const f = hi > lo ? Math.min(Math.max((v - lo) / (hi - lo), 0), 1) : 0.5;
      r.fill.style.width = `${(f * 100).toFixed(1)}%`;
      r.value.textContent = `${Number(v.toPrecision(4))}${r.g.unit ? ` ${shortUnit(r.g.unit)}` : ""}`;
    }
  }

  draw() {
    if (!this.desc) return;
    if (this.renderer.getPixelRatio() !== this.pixelRatio()) this.resize();
    if (this.showPath) this.path.update();
    let cam = this.camera;
    const ce = this.lookThrough ? this.cameraEntry() : null;
    if (ce) {
      cam = ce.camera;
      cam.aspect = this.camera.aspect;
      cam.updateProjectionMatrix();
      if (ce.gizmo) ce.gizmo.visible = false;
    }
    const dist = cam.getWorldPosition(new THREE.Vector3()).distanceTo(this.controls.target);
    this.scene.fog.near = Math.max(dist * 1.1, this.size * 0.5);
    this.scene.fog.far = this.scene.fog.near + Math.max(dist * 2.2, this.size * 2);
    this.hud.textContent = `frame ${formatFrame(this.app.playhead)}${this.selected ? `  ·  ${this.selected.desc.name}` : ""}${ce ? `  ·  ${ce.desc.name} ${Number(ce.focal.toPrecision(4))} mm` : ""}`;
    this.renderer.render(this.scene, cam);
    if (ce && ce.gizmo) ce.gizmo.visible = true;
    this.drawnCount++;
    this.drawnT = this.lastT;
    this.drawnFrame = this.app.playhead;
  }

  cameraEntry() { return this.entries.find((e) => e.camera) || null; }

  setLookThrough(on) {
    this.lookThrough = on && !!this.cameraEntry();
    this.controls.enabled = !this.lookThrough;
    this.updateButtons();
    this.requestRender();
  }

  // -- selection -----------------------------------------------------------------------------
  ownerOf(channel) {
    for (const e of this.entries) if (e.desc.channels.includes(channel)) return e;
    return null;
  }

  syncSelection() {
    const app = this.app;
    let e = null;
    const names = Object.keys(app.selectedItems ? app.selectedItems(false) : {});
    if (app.activeChannel) e = this.ownerOf(app.activeChannel);
    if (!e) for (const n of names) { e = this.ownerOf(n); if (e) break; }
    if (e !== this.selected) {
      this.highlight(this.selected, false);
      this.selected = e;
      this.highlight(e, true);
      this.path.invalidate();
      this.requestRender();
    }
    for (const r of this.gaugeRows || []) r.row.classList.toggle("on", app.activeChannel === r.g.channel);
  }

  // the selected object: an accent outline round its shape; joints and glTF nodes turn accent
  // (a glTF node's meshes may be shared or skinned: they get a marker at the node instead)
  highlight(e, on) {
    if (!e) return;
    if (e.shape && this.desc.source === "channels") {
      if (on) e.outline = outline(e.shape.group, this.size * 0.004 + 0.006);
      else for (const m of e.outline || []) m.removeFromParent();
      return;
    }
    if (e.shape) {
      for (const m of e.materials) if (m.color) { m.userData.color = m.userData.color ?? m.color.getHex(); m.color.setHex(on ? COLORS.accent : m.userData.color); }
      return;
    }
    if (on) {
      const r = this.size * 0.012;
      const mk = new THREE.Mesh(new THREE.OctahedronGeometry(r), new THREE.MeshBasicMaterial({ color: COLORS.accent, depthTest: false, transparent: true }));
      mk.renderOrder = 12;
      mk.raycast = () => {};
      e.node.add(mk);
      e.marker = mk;
    } else if (e.marker) { e.marker.removeFromParent(); e.marker.geometry.dispose(); e.marker = null; }
  }

  // select every key of an object's channels (as clicking the channels in the list does)
  selectChannels(names) {
    const app = this.app;
    app.sel.clear(); app.hsel.clear();
    for (const n of names) {
      const ch = app.channel(n);
      if (!ch || !ch.editable || (app.isLocked && app.isLocked(n))) continue;
      const s = new Set();
      for (let i = 0; i < ch.nkeys; i++) s.add(i);
      app.sel.set(n, s);
    }
    app.activeChannel = names.find((n) => app.channel(n)) || null;
    app.activeKey = null;
    app.selectionChanged();
  }

  selectEntry(e) {
    if (!e) return;
    if (!e.desc.channels.length) {  // an undriven node (a bone between driven ones): select it alone
      this.highlight(this.selected, false);
      this.selected = e;
      this.highlight(e, true);
      this.path.invalidate();
      this.requestRender();
      return;
    }
    this.selectChannels(e.desc.channels);
  }

  // -- pointer ---------------------------------------------------------------------------------
  bindPointer() {
    const c = this.canvas;
    this.ray = new THREE.Raycaster();
    c.addEventListener("pointerdown", (ev) => {
      this.down = { x: ev.clientX, y: ev.clientY, button: ev.button };
      if (ev.button === 0 && this.path.tryStartDrag(ev)) { ev.stopImmediatePropagation(); this.controls.enabled = false; }
    }, { capture: true });
    c.addEventListener("pointermove", (ev) => this.path.onMove(ev));
    c.addEventListener("pointerup", (ev) => {
      if (this.path.dragging) { this.path.endDrag(ev); this.controls.enabled = !this.lookThrough; return; }
      const d = this.down;
      this.down = null;
      if (d && d.button === 0 && Math.hypot(ev.clientX - d.x, ev.clientY - d.y) < 4) this.pick(ev);
    });
    c.addEventListener("contextmenu", (ev) => { ev.preventDefault(); if (this.path.dragging) { this.path.cancelDrag(); this.controls.enabled = !this.lookThrough; } });
    c.addEventListener("keydown", (ev) => {
      const k = ev.key;
      if (k === "f" || k === "F" || ev.code === "NumpadDecimal") { ev.preventDefault(); ev.stopPropagation(); this.cameraMoved = true; this.frameSelected(); }
      else if (k === "Home") { ev.preventDefault(); ev.stopPropagation(); this.cameraMoved = false; this.frameAll(); }
      else if (k === "Escape" && this.path.dragging) { ev.stopPropagation(); this.path.cancelDrag(); this.controls.enabled = !this.lookThrough; }
    });
  }

  ndc(ev) {
    const r = this.canvas.getBoundingClientRect();
    return new THREE.Vector2(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
  }

  activeCamera() { const ce = this.lookThrough ? this.cameraEntry() : null; return ce ? ce.camera : this.camera; }

  pick(ev) {
    this.ray.setFromCamera(this.ndc(ev), this.activeCamera());
    const hits = this.ray.intersectObjects(this.pickables, false);
    if (!hits.length) return;
    const hit = hits[0];
    let e = hit.object.userData.entry;
    if (hit.object.isSkinnedMesh || !e || !e.drivers.length) {
      // a skinned mesh: the driven joint nearest to the point hit
      let best = null, bd = Infinity;
      const p = new THREE.Vector3();
      for (const x of this.entries) {
        if (!x.drivers.length) continue;
        const dd = x.node.getWorldPosition(p).distanceTo(hit.point);
        if (dd < bd) { bd = dd; best = x; }
      }
      if (best && (hit.object.isSkinnedMesh || !e)) e = best;
    }
    this.selectEntry(e);
  }

  // -- for tests -----------------------------------------------------------------------------
  // Every described object as drawn: its three.js node's local transform and world matrix.
  snapshot() {
    return this.entries.map((e) => ({
      name: e.desc.name,
      position: e.node.position.toArray(), quaternion: e.node.quaternion.toArray(), scale: e.node.scale.toArray(),
      world: e.node.matrixWorld.toArray(),
      light: e.light ? { ...e.lightValues, threeIntensity: e.light.intensity, threeColor: e.light.color.toArray() } : null,
      focal: e.camera ? e.camera.getFocalLength() : null,
      weights: e.meshes ? e.meshes.map((m) => (m.morphTargetInfluences ? Array.from(m.morphTargetInfluences) : null)) : null,
    }));
  }

  // The same evaluation at other times (the nodes are set, read and put back): per time, per
  // object (snapshot order) position 3, quaternion 4, scale 3, world matrix 16 (column-major), and
  // light intensity, colour 3, focal length (NaN where the object has none): 31 numbers.
  poseAt(times, base64 = false) {
    const n = this.entries.length, out = new Float64Array(times.length * n * 31);
    const saved = this.lastT;
    let o = 0;
    for (const t of times) {
      this.applyPose(t);
      for (const e of this.entries) {
        const nd = e.node;
        nd.position.toArray(out, o); nd.quaternion.toArray(out, o + 3); nd.scale.toArray(out, o + 7);
        nd.matrixWorld.toArray(out, o + 10);
        const lv = e.lightValues;
        out[o + 26] = lv ? lv.intensity : NaN;
        for (let k = 0; k < 3; k++) out[o + 27 + k] = lv ? lv.color[k] : NaN;
        out[o + 30] = e.camera ? e.camera.getFocalLength() : NaN;
        o += 31;
      }
    }
    this.applyPose(saved);
    if (!base64) return Array.from(out);
    const bytes = new Uint8Array(out.buffer);
    let bin = "";
    for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(bin);
  }
}

function softwareWebGL() {
  try {
    const gl = document.createElement("canvas").getContext("webgl2");
    if (!gl) return true;
    const ext = gl.getExtension("WEBGL_debug_renderer_info");
    const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    return /swiftshader|llvmpipe|software|softpipe/i.test(name);
  } catch { return true; }
}

function driverChannels(d) {
  const out = [];
  const add = (x) => { if (x && x.channel) out.push(x.channel); };
  d.translate.forEach(add); d.resize.forEach(add);
  if (d.rotate) { if (d.rotate.kind === "quaternion") out.push(...d.rotate.channels); else d.rotate.drivers.forEach(add); }
  if (d.light) { add(d.light.intensity); d.light.color.forEach(add); }
  if (d.camera) add(d.camera.focal_length);
  if (d.weights) d.weights.forEach(add);
  return out;
}

function disposeTree(root) {
  root.traverse((o) => {
    if (o.geometry && o.geometry.dispose) o.geometry.dispose();
    const m = o.material;
    if (m) for (const x of Array.isArray(m) ? m : [m]) { if (x.map) x.map.dispose(); x.dispose(); }
  });
}

function shortUnit(u) {
  return { degree: "°", degrees: "°", radian: "rad", meter: "m", metre: "m", millimeter: "mm", centimeter: "cm" }[u] || u;
}

function formatFrame(f) { return Number.isInteger(f) ? String(f) : f.toFixed(2); }

// Start the preview in the page; window.__mcPreview is what the browser tests read.
export function mount(app, host, button, options = {}) {
  const pv = new Preview(app, host, button, options);
  window.__mcPreview = {
    pv,
    get ready() { return !!pv.ready; },
    get visible() { return pv.visible; },
    description: () => pv.desc,
    snapshot: () => pv.snapshot(),
    poseAt: (times, base64) => pv.poseAt(times, base64),
    drawn: () => ({ count: pv.drawnCount, t: pv.drawnT, frame: pv.drawnFrame, hud: pv.hud.textContent }),
    show: (on) => pv.setVisible(on, true),
    select: (name) => pv.selectEntry(pv.byName.get(name)),
    selected: () => (pv.selected ? pv.selected.desc.name : null),
    lookThrough: (on) => pv.setLookThrough(on),
    frameSelected: () => pv.frameSelected(),
    path: () => ({ frames: pv.path.frames.slice(), world: pv.path.world.slice(), keys: pv.path.keyFrames.map((k) => k.frame) }),
    pathPoint: (frame) => { pv.path.update(); return pv.path.pagePos(frame); },
    dragging: () => !!pv.path.dragging,
    objectAt: (name) => { const e = pv.byName.get(name); if (!e) return null; const p = e.node.getWorldPosition(new THREE.Vector3()).project(pv.activeCamera()); const r = pv.canvas.getBoundingClientRect(); return { x: r.left + ((p.x + 1) / 2) * r.width, y: r.top + ((1 - p.y) / 2) * r.height }; },
    render: () => { pv.sync(); pv.draw(); return pv.drawnCount; },
  };
  return pv;
}

