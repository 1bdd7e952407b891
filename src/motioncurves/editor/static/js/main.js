// Bootstrap of the editor server's page: take the session token from the URL (then drop it from
// the address bar; the tab's session storage keeps it for reloads, see wire.js), connect, and
// expose a small API for tests and benchmarks (window.mcEditor, see boot.js).

import { boot } from "./boot.js";
import { takeToken, Wire } from "./wire.js";

performance.mark("mc: editor module running");  // (compiled, its imports evaluated)

// early.js (a classic script at the top of the page) has usually taken the token, started fetching
// the document and the scene's description and opened the WebSocket already
const early = window.__mcEarly || null;
// "#token=...&preview=0" (or 1) opens this page with the 3-D preview hidden (shown), whatever was chosen before
const previewParam = new URLSearchParams((early ? early.hash : location.hash).slice(1)).get("preview");
const token = early ? early.token : takeToken();
const mine = early && early.token === token ? early : null;

window.mcEditor = boot((handlers) => new Wire(token, handlers, mine ? mine.socket : null), {
  preview: previewParam === null ? null : previewParam !== "0",
  document: mine ? mine.document : null, scene: mine ? mine.scene : null });
performance.mark("mc: editor started");
