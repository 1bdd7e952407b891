// The editor server's page asks for its document as soon as it can: this module (loaded async,
// needing only wire.js) takes the session token and starts fetching /document while the editor's
// own modules are still loading; main.js hands the response to the editor (boot.js).

import { takeToken, Wire } from "./wire.js";

if (!window.mcEditor && !window.__mcEarly) {
  const hash = location.hash;  // (before takeToken clears it: it may carry other options)
  const token = takeToken();
  window.__mcEarly = { hash, token, document: token ? new Wire(token, {}).get("/document") : null };
  performance.mark("mc: document requested");
}
