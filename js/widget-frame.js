// Entry of the notebook widget's page (bundled with three.js into one ES module that js/widget.js
// carries as text and runs inside the widget's frame): the editor server's page, booted on the
// host's transport (wire.js HostWire) instead of the WebSocket.

import { boot } from "../src/motioncurves/editor/static/js/boot.js";
import { HostWire } from "../src/motioncurves/editor/static/js/wire.js";

// host: what js/widget.js hands over (view id, post, listen, setup, preview)
function start(host) {
  if (window.mcEditor) return window.mcEditor;
  window.mcEditor = boot((handlers) => new HostWire(host, handlers), {
    preview: host.preview ?? null,
    // every page of a widget and its Python side share one undo history (the kernel's "notebook")
    setup: (app) => { app.tabId = "notebook"; host.setup?.(app); },
  });
  // the document lives in the kernel, not in this page: leaving the notebook loses nothing, so
  // the editor's "unsaved changes" prompt (ui.js) is not asked (a capturing listener runs first)
  window.addEventListener("beforeunload", (e) => e.stopImmediatePropagation(), true);
  return window.mcEditor;
}

window.mcBoot = start;
if (window.mcHost) start(window.mcHost);
