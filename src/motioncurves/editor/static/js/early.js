// The editor server's page makes its first requests from here: a classic script (no imports) at
// the top of <head>, put inline in the page by the server (server._inline_early; the page's
// Content-Security-Policy allows it by its hash), so that it runs as soon as the page has
// arrived, long before the editor's module has been fetched and compiled. It takes the session
// token, starts fetching /document (its body read as it arrives) and /scene.json, and opens the
// WebSocket, whose first messages it keeps. main.js hands all of it to the editor (boot.js;
// wire.js Wire adopts the socket). Without it (another page, a failed load) the editor makes
// the same requests itself.
//
// The token is taken as wire.js takeToken takes it (the same session storage key): from the
// address's fragment "#token=..." (or "?token="), then removed from the address bar; after a
// reload, from this tab's session storage. It is presented as "Authorization: Bearer" on HTTP and
// as the WebSocket subprotocol "motioncurves.token.<token>", never in a cookie.

(() => {
  if (window.mcEditor || window.__mcEarly) return;
  const TOKEN_KEY = "motioncurves.editor.token";
  const hash = location.hash;  // (before the token is dropped from it: it may carry other options)
  let token = new URLSearchParams(hash.slice(1)).get("token") || new URLSearchParams(location.search).get("token");
  if (token) {
    try { sessionStorage.setItem(TOKEN_KEY, token); } catch { /* storage disabled: this load only */ }
    history.replaceState(null, "", location.pathname);
  } else {
    try { token = sessionStorage.getItem(TOKEN_KEY); } catch { token = null; }
  }
  const early = { hash, token, document: null, scene: null, socket: null };
  window.__mcEarly = early;
  if (!token) return;
  const get = (path) => fetch(path, { headers: { Authorization: `Bearer ${token}` }, credentials: "omit",
    cache: "no-store", referrerPolicy: "no-referrer" });
  // the document's body as a buffer, in what the editor reads of a Response (ok, status, arrayBuffer)
  early.document = get("/document").then((r) => r.arrayBuffer().then((buffer) => ({
    ok: r.ok, status: r.status, arrayBuffer: async () => buffer, text: async () => new TextDecoder().decode(buffer),
  })));
  early.scene = get("/scene.json");
  // (rejections are the editor's to report, once it has taken these; none is left unhandled meanwhile)
  early.document.catch(() => null);
  early.scene.catch(() => null);
  performance.mark("mc: document requested");
  try {
    const ws = new WebSocket(`ws://${location.host}/ws`, ["motioncurves", `motioncurves.token.${token}`]);
    ws.binaryType = "arraybuffer";
    const kept = [];
    ws.onmessage = (ev) => { kept.push(ev); };
    // Wire.connect takes the socket once: its handlers replace these, and what came before is replayed
    early.socket = {
      ws,
      kept,
      take() { ws.onmessage = null; early.socket = null; return kept; },
    };
  } catch { /* the editor connects itself */ }
})();
