// The notebook widget's module (anywidget): the curve editor in the cell's output. The page
// (index.html's body, the editor's style sheets and its modules bundled by js/build.mjs from
// js/widget-frame.js) runs in a frame of its own, so that its styles, ids and keyboard stay out
// of the notebook's; it talks to the kernel through the widget's comm: model.send out,
// msg:custom back (the kernel's motioncurves.editor.notebook answers with the server's
// operations). The playhead and the selection are synced as the widget's traits "time" (in
// the clip's time unit) and "_selection".

import FRAME_JS from "widget:frame";
import { BODY, CSS } from "widget:page";

let scriptUrl = null;  // one Blob URL for the page's module, shared by every view of the page

function frameDocument() {
  if (!scriptUrl) scriptUrl = URL.createObjectURL(new Blob([FRAME_JS], { type: "text/javascript" }));
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><style>${CSS}</style></head>`
    + `<body>${BODY}<script type="module" src="${scriptUrl}"></script></body></html>`;
}

// A comm buffer (a DataView, or an ArrayBuffer) as an ArrayBuffer of its own (8-byte aligned).
function ownBuffer(b) {
  if (!b) return null;
  if (b instanceof ArrayBuffer) return b;
  if (b.byteOffset === 0 && b.byteLength === b.buffer.byteLength) return b.buffer;
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
}

// Calls fn at most every `ms` milliseconds, the last call always delivered.
function throttle(fn, ms) {
  let timer = null, last = 0, args = null;
  return (...a) => {
    args = a;
    if (timer) return;
    const wait = Math.max(0, last + ms - performance.now());
    timer = setTimeout(() => { timer = null; last = performance.now(); fn(...args); }, wait);
  };
}

function render({ model, el }) {
  const view = `v${Math.random().toString(36).slice(2, 10)}${Date.now().toString(36)}`;
  const listeners = new Set();
  // The page's first requests are made as soon as the output shows the widget, before its frame
  // starts, so that their answers travel while it starts: the greeting ("connect"; what comes
  // for this page before it listens is kept and handed to its first listener, in order) and the
  // document (the page's HostWire.get("/document") takes it).
  const EARLY = "early-document";
  let earlyResolve = null;
  let early = new Promise((resolve) => { earlyResolve = resolve; });
  let queue = [];
  const onMessage = (content, buffers) => {
    const buffer = ownBuffer(buffers && buffers[0]);
    if (earlyResolve && content && content.view === view && content.id === EARLY && content.status != null) {
      earlyResolve({ buffer, status: content.status, type: content.type });
      earlyResolve = null;
      return;
    }
    if (queue) queue.push([content, buffer]);
    for (const fn of listeners) fn(content, buffer);
  };
  model.on("msg:custom", onMessage);
  model.send({ op: "get", id: EARLY, path: "/document", view });
  model.send({ op: "connect", view });

  const offs = [];
  const host = {
    view,
    preview: model.get("_preview"),
    post: (content) => model.send(content),
    // the document asked for early (once): a promise of {buffer, status, type}, or null
    early: (path) => { if (path !== "/document" || !early) return null; const e = early; early = null; return e; },
    connected: true,  // (the greeting is asked for: the page does not ask again)
    listen: (fn) => {
      const kept = queue || [];
      queue = null;
      for (const [content, buffer] of kept) fn(content, buffer);
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
    setup: (app) => {
      const fpu = () => model.get("_fpu") || 1;
      let applying = false;
      const applyTime = () => {
        applying = true;
        try { app.setPlayhead(model.get("time") * fpu()); } finally { applying = false; }
      };
      const sendTime = throttle((t) => { model.set("time", t); model.save_changes(); }, 100);
      const sendSelection = throttle(() => {
        model.set("_selection", Object.entries(app.selectedItems(false)));
        model.save_changes();
      }, 100);
      offs.push(app.timeline.subscribe((what) => {
        if (what === "playhead" && !applying) sendTime(app.playhead / fpu());
      }));
      app.on((what) => {
        if (what === "ready") {
          applyTime();
          if (model.get("_layout")) app.setLayout(model.get("_layout"));
        }
        else if (what === "selection") sendSelection();
      });
      model.on("change:time", applyTime);
      offs.push(() => model.off("change:time", applyTime));
    },
  };

  const frame = document.createElement("iframe");
  frame.className = "motioncurves-editor";
  frame.title = "motioncurves curve editor";
  const size = () => { frame.style.height = `${model.get("height")}px`; };
  frame.style.cssText = "display:block;width:100%;border:0;border-radius:4px;background:#18191c";
  size();
  model.on("change:height", size);
  frame.addEventListener("load", () => {
    const w = frame.contentWindow;
    if (!w) return;
    w.mcHost = host;
    if (w.mcBoot) w.mcBoot(host);
  }, { once: true });
  frame.srcdoc = frameDocument();
  el.appendChild(frame);

  return () => {
    model.off("msg:custom", onMessage);
    model.off("change:height", size);
    for (const off of offs) off();
    listeners.clear();
    early = null; earlyResolve = null; queue = null;
    try { frame.contentWindow?.mcEditor?.app?.wire?.close?.(); } catch { /* the frame is gone */ }
    frame.remove();
  };
}

export default { render };
