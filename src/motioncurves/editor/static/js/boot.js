// The page's start, whatever its transport: the editor, the dope sheet, the panels, the 3-D
// preview, and the small API that tests and benchmarks use (returned; main.js and the notebook
// widget put it on window.mcEditor).

import { App } from "./editor.js";
import { UI } from "./ui.js";
import { DopeSheet } from "./dopesheet.js";
import { layOutPreview, previewShown, previewWidth, PREF_KEY } from "./pvlayout.js";

const SCENE_WAIT = 1500;  // ms

// transport: the session token (the editor server's WebSocket) or a function making a transport
// (see wire.js); options.preview: true/false opens the page with the 3-D preview shown/hidden
// (null: as chosen before); options.setup(app): runs before the editor starts; options.document and
// options.scene: fetches of /document and /scene.json already under way (early.js), or null.
export function boot(transport, options = {}) {
  const previewParam = options.preview ?? null;
  const app = new App(document.getElementById("canvas"), transport);
  const dope = new DopeSheet(app, document.getElementById("dope-canvas"));
  const ui = new UI(app);
  options.setup?.(app);
  // The 3-D preview's space is laid out before the first frame when the page will show it, so
  // that the graph keeps its size when three.js arrives: the scene's description is fetched
  // beside the document (waited for at most SCENE_WAIT ms; after that the preview decides alone).
  const host = document.getElementById("preview");
  const scene = options.scene || app.wire.get("/scene.json");
  scene.catch(() => null);
  const sceneDesc = scene.then((r) => (r.ok ? r.clone().json() : null)).catch(() => null);
  app.beforeFirstFrame = async (state) => {
    const desc = await Promise.race([sceneDesc, new Promise((ok) => setTimeout(() => ok(undefined), SCENE_WAIT))]);
    if (desc === undefined && previewParam === null) return;
    if (!previewShown(previewParam, state.path, desc)) return;
    let width;
    try { width = JSON.parse(localStorage.getItem(PREF_KEY) || "{}").width; } catch { /* private mode */ }
    layOutPreview(host, true, previewWidth(width));
  };
  app.start(options.document || null);

  // The test and benchmark surface: evaluation of the drawn model, screen positions, state.
  const api = {
    app,
    ui,
    timeline: app.timeline,
    dope,
    dopeKeyPos: (name, i) => dope.keyPos(name, i),
    dopeRowPos: (label, frame) => dope.rowPos(label, frame),
    setLayout: (mode) => app.setLayout(mode),
    get ready() { return app.ready; },
    get openTime() { return app.openTime; },
    channels: () => app.order.slice(),
    evaluate: (name, times) => {
      const ch = app.channel(name);
      if (!ch) throw new Error(`no channel ${name}`);
      return times.map((t) => ch.evaluate(t));
    },
    derivative: (name, times, d = 1) => times.map((t) => app.channel(name).derivative(t, d)),
    keys: (name) => {
      const ch = app.channel(name);
      const out = [];
      for (let i = 0; i < ch.nkeys; i++) {
        out.push({ t: ch.t(i), v: ch.v(i), interp: ch.interp(i), tangent: [ch.inMode(i), ch.outMode(i)], in: ch.hin(i), out: ch.hout(i) });
      }
      return out;
    },
    // client (page) coordinates of a key, a handle end, or a curve point
    keyPos: (name, i) => toPage(app.keyXY(app.channel(name), i)),
    handlePos: (name, i, side) => toPage(app.handleXY(app.channel(name), i, side)),
    curvePos: (name, t) => {
      const ch = app.channel(name);
      const [ax, bx, ay, by] = app.affine(ch);
      return toPage([ax * t + bx, ay * ch.evaluate(t) + by]);
    },
    framePos: (frame) => toPage([app.view.fx(frame), 12]),
    toPage: (frame, value) => toPage([app.view.fx(frame), app.view.vy(value)]),
    log: () => JSON.parse(JSON.stringify(app.log)),
    gesture: () => {
      const g = app.gesture;
      if (!g) return null;
      return { type: g.type, targets: g.targets ? JSON.parse(JSON.stringify(g.targets)) : null, dt: g.dt, dv: g.dv,
        inflight: !!g.inflight, dirty: !!g.dirty };
    },
    busy: () => app.wire.busy,
    state: () => ({ ...app.state, ...app.history }),
    selection: () => app.selectedItems(false),
    view: () => app.view.snapshot(),
    setView: (v) => { app.view.restore(v); app.touch(); },
    idle: () => app.idle(),
    stats: () => ({ frames: app.stats.frames, previews: app.stats.previews, previewMs: app.stats.previewMs.slice(),
      frameTimes: app.stats.frameTimes.slice() }),
    resetStats: () => { app.stats.frames = 0; app.stats.previews = 0; app.stats.previewMs = []; app.stats.frameTimes = []; },
  };

  // The 3-D preview (js/preview.js, three.js): loaded once the editor has drawn its first frame
  // (compiling three.js would delay it), or after a few seconds whatever happens.
  let mounted = false;
  const mountPreview = () => {
    if (mounted) return;
    mounted = true;
    import("./preview.js").then((m) => m.mount(app, host, document.getElementById("tg-preview"),
      { visible: previewParam, scene }))
      .catch((e) => app.emit("error", `The 3-D preview could not start: ${e.message || e}`));
  };
  app.on((what) => { if (what === "ready") setTimeout(mountPreview, 0); });
  setTimeout(mountPreview, 5000);

  return api;

  function toPage([x, y]) {
    const r = app.canvasRect(true);
    return { x: r.left + x, y: r.top + y };
  }
}
