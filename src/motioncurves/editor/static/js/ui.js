// The DOM around the graph: toolbar, channel list, properties panel, menus, help, banners, status.
// Channel names come from the file: they are only ever set as text, never as markup.

import { formatValue, formatDigits, PIVOT_NAMES } from "./view.js";
import { HANDLE_COLORS } from "./render.js";
import { parseTyped, applyTyped } from "./expr.js";
import { Layout } from "./layout.js";

const $ = (id) => document.getElementById(id);
const ICON = {
  eye: '<svg viewBox="0 0 24 24"><path d="M2 12s3.5-6.5 10-6.5S22 12 22 12s-3.5 6.5-10 6.5S2 12 2 12Z"/><circle cx="12" cy="12" r="2.8"/></svg>',
  eyeOff: '<svg viewBox="0 0 24 24"><path d="M3 3l18 18M10.6 6.1A10 10 0 0 1 12 6c6.5 0 10 6 10 6a17 17 0 0 1-3.2 3.9M6.5 7.6C3.8 9.3 2 12 2 12s3.5 6.5 10 6.5c1.6 0 3-.4 4.2-1"/></svg>',
  lock: '<svg viewBox="0 0 24 24"><rect x="5" y="11" width="14" height="9" rx="2"/><path d="M8 11V8a4 4 0 0 1 8 0v3"/></svg>',
  unlock: '<svg viewBox="0 0 24 24"><rect x="5" y="11" width="14" height="9" rx="2"/><path d="M8 11V8a4 4 0 0 1 7.5-2"/></svg>',
  solo: '<svg viewBox="0 0 24 24"><circle cx="12" cy="12" r="7"/><circle cx="12" cy="12" r="2.5" fill="currentColor"/></svg>',
};

const INTERP_MENU = [
  ["constant", "Constant", ""], ["linear", "Linear", ""], ["bezier", "Bézier", ""], ["step_next", "Step next", ""], "-",
  ["sine", "Sine", ""], ["quad", "Quadratic", ""], ["cubic", "Cubic", ""], ["quart", "Quartic", ""], ["quint", "Quintic", ""],
  ["expo", "Exponential", ""], ["circ", "Circular", ""], ["back", "Back", ""], ["bounce", "Bounce", ""], ["elastic", "Elastic", ""],
];
const TANGENT_MENU = [
  ["auto_clamped", "Auto clamped"], ["auto", "Automatic"], ["vector", "Vector"], ["aligned", "Aligned"], ["free", "Free"], ["flat", "Flat"], "-",
  ["catmull_rom", "Catmull-Rom"], ["cardinal", "Cardinal"], ["tcb", "TCB"], ["monotone", "Monotone"], ["natural", "Natural"], ["plateau", "Plateau"],
];
const EXTRAP = ["constant", "linear", "cycle", "cycle_offset", "oscillate"];
const SEAMS = ["near", "far", "start"];

export const SHORTCUTS = [
  ["View", [
    ["Zoom around the cursor", "Wheel"], ["Zoom time only / values only", "Shift+Wheel / Ctrl+Wheel"],
    ["Pan", "Middle drag / Space+drag"], ["Zoom by dragging", "Ctrl+Middle drag"],
    ["Maya navigation (option below): pan / zoom", "Alt+middle drag / Alt+right drag"],
    ["Frame all", "Home"], ["Frame selected", "F / Numpad ."], ["Normalised view (-1..1)", "N"],
    ["Velocity overlay", "Shift+V"], ["Acceleration overlay", "Shift+A"], ["Report shading", "Shift+R"],
    ["Hide selected / unselected channels", "H / Shift+H"], ["Reveal all channels", "Alt+H"],
  ]],
  ["Views and the dope sheet", [
    ["Graph editor / dope sheet", "Ctrl+Tab"], ["Graph, dope sheet or both (split)", "Toolbar: the three view buttons"],
    ["Resize the split", "Drag the bar between the views"], ["Show / hide the 3-D view", "Toolbar: 3-D"],
    ["Dope sheet: select keys (a group's or summary row's: all of them)", "Click / Shift+Click a diamond"],
    ["Dope sheet: box select", "Drag on empty space"], ["Dope sheet: move keys in time (snaps to frames)", "Drag / G"],
    ["Dope sheet: scale times about the playhead", "S"], ["Dope sheet: duplicate, delete, copy / paste", "Shift+D, X, Ctrl+C / Ctrl+V"],
  ]],
  ["Select", [
    ["Select a key or handle", "Click"], ["Add / remove from the selection", "Shift+Click"],
    ["Select a curve's keys", "Click the curve"], ["Box select (add, remove)", "Drag (Shift, Alt)"],
    ["Select all", "A / Ctrl+A"], ["Deselect all", "Alt+A / click empty"], ["Invert selection", "Ctrl+I"],
  ]],
  ["Transform (as Blender)", [
    ["Move the selected keys", "G"], ["Scale: about the selection's bounding-box centre (or the 2-D cursor); dope sheet: times about the playhead", "S"],
    ["Rotate the selected keys' handles", "R"], ["Duplicate and move the copies in time", "Shift+D"],
    ["…time only / value only", "X / Y"], ["…by a typed amount (frames, factor, degrees)", "a number, Backspace"],
    ["…confirm / cancel", "Enter or click / Esc or right click"],
    ["Place the 2-D cursor (playhead and value)", "Shift+right click"],
    ["Scale pivot: bounding-box centre / 2-D cursor", "."],
  ]],
  ["Edit", [
    ["Move keys (snaps to frames)", "Drag"], ["Constrain to one axis", "Shift while dragging"],
    ["Toggle snapping while dragging", "Ctrl while dragging"], ["Snapping on/off", "Shift+Tab"],
    ["Move a handle", "Drag a handle"], ["Cancel the drag", "Esc / right click (also with the left button held)"],
    ["Typed values for every selected key (absolute or offset, arithmetic: 1.5+0.25, *2)", "Selection panel"],
    ["Next / previous field; out of the panel to the graph", "Tab / Shift+Tab"],
    ["Insert a key on a curve (shape kept)", "Ctrl+Click"], ["Insert keys at the playhead", "I"],
    ["Delete keys (the others keep their tangent modes)", "X / Delete"],
    ["Delete keys and refit the neighbours (shape kept)", "Ctrl+X / Ctrl+Delete"], ["Interpolation menu", "T"], ["Tangent mode menu", "V"],
    ["Copy / paste keys at the playhead", "Ctrl+C / Ctrl+V"],
    ["Undo / redo", "Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y"], ["Save", "Ctrl+S"],
  ]],
  ["Time", [
    ["Play / pause", "Space (tap)"], ["Play backwards / stop / forwards (again: faster)", "J / K / L"],
    ["Stop and go back to where playback started", "Esc"],
    ["Move the playhead", "Click or drag the ruler"], ["Previous / next frame", "← / →"],
    ["Start / end of the range", "Shift+← / Shift+→"], ["Previous / next key", "↓ / ↑"],
    ["Set the preview range", "Ctrl+drag or Alt+drag the ruler / P, then drag"], ["Clear the preview range", "Alt+P"],
    ["Add a marker at the playhead / delete it", "M / Alt+M"], ["Rename / move a marker", "Double-click / drag it"],
    ["This help", "? / F1"], ["Close menus and dialogs", "Esc"],
  ]],
  // listed from the start (not when three.js arrives) so the help panel is whole at once
  ["3-D preview", [
    ["Orbit / pan / zoom", "Left drag / Right drag / Wheel"],
    ["Select an object (its channels)", "Click"], ["Frame the selected object", "F (in the view)"],
    ["Frame everything", "Home (in the view)"], ["Look through the camera", "Camera button"],
    ["Move a motion-path point (keys its translation)", "Drag a path point"], ["Cancel the drag", "Esc / right click"],
  ]],
];

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

export class UI {
  constructor(app) {
    this.app = app;
    this.mouse = [200, 200];
    this.statusTimer = 0;
    this.propsQueued = false;
    this.banners = new Map();
    this.bindToolbar();
    this.layout = new Layout(this);
    this.buildHelp();
    app.on((what, arg) => this.onEvent(what, arg));
    window.addEventListener("mousemove", (e) => { this.mouse = [e.clientX, e.clientY]; });
    window.addEventListener("pointerdown", (e) => { if (!e.target.closest || !e.target.closest("#menu")) this.closeMenu(); });
    // Tab never traps the focus in a text field: it goes to the next (Shift: previous) field of
    // the panel, and past the panel's last field back to the graph (where the shortcuts work);
    // Enter and Esc leave a field for the graph too
    for (const id of ["props", "channels"]) {
      const host = $(id);
      host.addEventListener("keydown", (e) => {
        const t = e.target;
        if (!(t.tagName === "INPUT" || t.tagName === "SELECT")) return;
        if (e.key === "Tab") {
          e.preventDefault();
          const fields = [...host.querySelectorAll("input:not([disabled]):not([type=color]), select:not([disabled])")];
          const j = fields.indexOf(t) + (e.shiftKey ? -1 : 1);
          if (j >= 0 && j < fields.length) { fields[j].focus(); if (fields[j].select) fields[j].select(); }
          else this.app.focusGraph();
        } else if ((e.key === "Enter" || e.key === "Escape") && t.tagName === "INPUT") {
          setTimeout(() => { if (!host.contains(document.activeElement) || document.activeElement === document.body) this.app.focusGraph(); }, 0);
        }
      }, true);
      // a panel left with fields showing old numbers (edits made while one had the focus) is redrawn
      host.addEventListener("focusout", () => setTimeout(() => { if (!host.contains(document.activeElement)) this.queueProps(); }, 0));
    }
    window.addEventListener("beforeunload", (e) => {
      if (this.app.state.dirty) { e.preventDefault(); e.returnValue = ""; }
    });
  }

  onEvent(what, arg) {
    const app = this.app;
    switch (what) {
      case "state": this.updateState(); break;
      case "channels": this.renderChannels(); this.queueProps(); this.updateSelStatus(); break;
      case "selection": this.updateRows(); this.queueProps(); this.updateSelStatus(); if (this.layout) this.layout.keySelected(app.activeKey); break;
      case "playhead": this.updateValues(); this.updateCounter(); break;
      case "play": this.updateCounter(); break;
      case "range": this.updateCounter(); break;
      case "renamemarker": this.promptRenameMarker(arg); break;
      case "layout": this.updateLayout(); break;
      case "drag": this.queueLiveValues(); break;
      case "cursor": this.cursor = arg; if (!arg) { $("status-cursor").textContent = ""; break; }
        this.throttled("cursor", () => {
          if (this.cursor) $("status-cursor").textContent = `frame ${this.cursor[0].toFixed(1)}  value ${formatValue(this.cursor[1])}`;
        }); break;
      case "error": this.status(arg, true); break;
      case "status": this.status(arg); break;
      case "menu": this.openMenu(arg, this.mouse[0], this.mouse[1]); break;
      case "contextmenu": this.openMenu("context", arg.clientX, arg.clientY); break;
      case "closemenus": this.closeMenu(); break;
      case "help": this.toggleHelp(); break;
      case "escape": this.closeMenu(); $("help").hidden = true; break;
      case "connection": this.connection(arg); break;
      case "restarted": this.banner("conn", { kind: "error", text: "The editor server was restarted, so this tab's session is over and it cannot reconnect: open the new URL that motioncurves edit printed. Edits that were not saved are in the recovery copy beside the file, which the new session offers to restore.", buttons: [] }); break;
      case "diskconflict": this.diskConflict(arg); break;
      case "settings": this.updateToggles(); break;
      case "report": this.queueProps(); break;
      case "ready": this.status(`Opened ${app.state.file}`); this.updateToggles(); this.updateCounter(); this.updateLayout(); break;
      default: break;
    }
  }

  // -- toolbar --------------------------------------------------------------------------------
  bindToolbar() {
    const app = this.app;
    $("btn-undo").onclick = () => app.undo();
    $("btn-redo").onclick = () => app.redo();
    $("btn-save").onclick = () => app.save();
    $("btn-help").onclick = () => this.toggleHelp();
    $("help-close").onclick = () => { $("help").hidden = true; };
    $("help").addEventListener("pointerdown", (e) => { if (e.target.id === "help") $("help").hidden = true; });
    $("btn-frame-all").onclick = () => app.frameAll();
    $("btn-frame-sel").onclick = () => app.frameSelected();
    for (const b of document.querySelectorAll("button.toggle")) b.onclick = () => app.toggle(b.dataset.setting);
    for (const [id, kind] of [["btn-interp", "interp"], ["btn-tangent", "tangent"], ["btn-key", "key"]]) {
      $(id).onclick = (e) => {
        e.stopPropagation();
        const r = $(id).getBoundingClientRect();
        this.openMenu(kind, r.left, r.bottom + 4);
      };
    }
    $("channel-list").addEventListener("scroll", () => this.updateValues(), { passive: true });
    window.addEventListener("resize", () => { this.listDirty = true; });
    $("filter").addEventListener("input", (e) => {
      app.prefs.filter = e.target.value;
      app.touch();
      this.renderChannels();
    });
    $("btn-add-channel").onclick = () => this.promptAddChannel();
    for (const b of document.querySelectorAll(".layout button.seg")) b.onclick = () => app.setLayout(b.dataset.layout);
    // the split's divider: drag to share the height
    $("splitter").addEventListener("pointerdown", (e) => {
      const sp = $("splitter"), host = $("views");
      sp.setPointerCapture(e.pointerId);
      const move = (ev) => { const r = host.getBoundingClientRect(); app.setSplit(((ev.clientY - r.top) / r.height) * 100, false); };
      const up = () => { sp.removeEventListener("pointermove", move); sp.removeEventListener("pointerup", up); app.savePrefs(); };
      sp.addEventListener("pointermove", move);
      sp.addEventListener("pointerup", up);
    });
    const tl = app.timeline;
    $("btn-play").onclick = () => tl.toggle();
    $("btn-play-back").onclick = () => tl.shuttle(-1);
    $("btn-start").onclick = () => app.setPlayhead(tl.range()[0]);
    $("btn-end").onclick = () => app.setPlayhead(tl.range()[1]);
    // a clicked toolbar button gives the focus back (Space then plays, instead of clicking it)
    document.addEventListener("click", (e) => {
      const b = e.target.closest && e.target.closest("button");
      if (b && e.detail > 0) b.blur();
    });
  }

  // the transport's frame counter: playhead frame, the range playback loops over, and while
  // playing the frames shown per second (amber when drawing cannot keep up and frames are dropped)
  updateCounter() {
    const app = this.app, tl = app.timeline;
    const f = tl.frame;
    $("fc-frame").textContent = Number.isInteger(f) ? String(f) : f.toFixed(2);
    const [a, b] = tl.range();
    $("fc-range").textContent = `${a}–${b}${tl.preview ? " preview" : ""}`;
    const rate = $("fc-rate");
    $("btn-play").classList.toggle("playing", !!tl.playing);
    if (!tl.playing) {
      rate.textContent = app.timeLabel();
      rate.classList.remove("dropping");
      rate.title = "The clip's frame rate";
      return;
    }
    const now = performance.now();
    if (this._rateAt && now - this._rateAt < 250) return;
    this._rateAt = now;
    const shown = tl.displayRate(now);
    const speed = tl.playing === 1 ? "" : ` ${tl.playing > 0 ? "" : "−"}${Math.abs(tl.playing)}×`;
    const dropping = tl.dropped > 0 && shown !== null && shown < app.fps * Math.abs(tl.playing) * 0.97;
    rate.classList.toggle("dropping", dropping);
    rate.textContent = `▶${speed} ${shown === null ? app.timeLabel() : `${shown.toFixed(1)} fps`}${tl.dropped ? ` · ${tl.dropped} dropped` : ""}`;
    rate.title = `${rate.textContent.trim()}: ${dropping ? `drawing cannot keep up with ${app.timeLabel()}, frames are skipped to stay in real time` : "playing in real time"}`;
  }

  updateLayout() {
    for (const b of document.querySelectorAll(".layout button.seg")) b.classList.toggle("on", b.dataset.layout === this.app.layout);
  }

  promptRenameMarker(m) {
    const to = window.prompt(`Rename the marker at frame ${m.frame}:`, m.name);
    if (to !== null && to !== m.name) this.app.renameMarker(m, to.trim());
  }

  updateToggles() {
    for (const b of document.querySelectorAll("button.toggle")) b.classList.toggle("on", !!this.app.settings[b.dataset.setting]);
    const rep = $("tg-report");
    rep.disabled = this.app.reportAvailable === false;
    if (this.app.reportAvailable === false) rep.title = "The motion report is not available in this installation";
  }

  updateState() {
    const s = this.app.state;
    $("file-name").textContent = s.file || "";
    $("file-name").title = s.path || s.file || "";  // (a narrow toolbar cuts the name: the title has it)
    $("dirty").hidden = !s.dirty;
    $("btn-save").classList.toggle("attention", !!s.dirty);
    $("file-note").textContent = s.new ? "new file" : "";
    document.title = `${s.dirty ? "● " : ""}${s.file || "motioncurves"} — motioncurves editor`;
    // undo is per tab: this tab undoes its own edits (other tabs' edits show here live)
    const hst = this.app.history;
    $("btn-undo").disabled = !hst.can_undo;
    $("btn-redo").disabled = !hst.can_redo;
    $("btn-undo").title = hst.can_undo ? `Undo ${hst.undo_label}: this tab's last edit (Ctrl+Z). Each tab undoes its own edits.`
      : "Nothing to undo in this tab (each tab undoes its own edits)";
    $("btn-redo").title = hst.can_redo ? `Redo ${hst.redo_label} in this tab (Ctrl+Shift+Z)` : "Nothing to redo in this tab";
    $("status-clip").textContent = `${s.fps} fps · ${s.time_unit}`;
    this.banner("recovery", s.recovery ? this.recoveryBanner(s.recovery) : null);
    // a conflict is resolved once the file on disk is ours again (saved, reloaded, put back)
    if (s.disk !== "changed") this.banner("conflict", null);
    if (s.disk === "changed" && !this.app.forceSave) { if (!this.banners.has("disk") || this.bannerKind.disk !== "changed") this.banner("disk", this.diskBanner()); }
    else if (s.disk === "deleted") this.banner("disk", { kind: "warn", text: `${s.file} was deleted on disk; saving creates it again.`, buttons: [["Dismiss", () => this.banner("disk", null)]] });
    else this.banner("disk", null);
  }

  recoveryBanner(r) {
    const when = r.written ? new Date(r.written * 1000).toLocaleString() : "an earlier session";
    const note = r.matches_file ? "" : " (the file has changed since)";
    return {
      kind: "warn",
      text: `Unsaved edits from ${when} were recovered${note}.`,
      buttons: [
        ["Restore", () => this.app.commit(undefined, "restore_recovery").then(() => this.banner("recovery", null)), true],
        ["Discard", () => this.app.wire.request("discard_recovery").then((m) => this.app.setState(m.header.state))],
      ],
    };
  }

  diskBanner() {
    const app = this.app;
    return {
      kind: "warn",
      text: `${app.state.file} changed on disk since it was opened.`,
      buttons: [
        ["Reload from disk", () => app.wire.request("reload").then((m) => {
          if (!m.header.ok) { this.status(m.header.error, true); return; }
          this.banner("disk", null); this.banner("conflict", null);
          app.setState(m.header.state);
          this.status("Reloaded from disk");
        }), true],
        ["Keep my version", () => { app.forceSave = true; this.banner("disk", null); this.banner("conflict", null); this.status("Saving will overwrite the file on disk"); }],
      ],
    };
  }

  diskConflict(message) {
    const app = this.app;
    this.banner("conflict", {
      kind: "error", text: message,
      buttons: [
        ["Overwrite", () => { app.forceSave = true; this.banner("conflict", null); app.save(); }, true],
        ["Cancel", () => this.banner("conflict", null)],
      ],
    });
  }

  connection(up) {
    if (this.app.restarted) return;
    $("status-conn").classList.toggle("off", !up);
    $("status-conn").textContent = up ? "connected" : "offline";
    const refused = !up && this.app.wire && this.app.wire.refused;
    $("btn-save").disabled = !up;
    this.banner("conn", up ? null : { kind: "error", text: refused ? `The editor server refused this tab: ${refused}.` : "Lost the connection to the editor server. Edits made so far are kept in the recovery copy beside the file. Reconnecting…", buttons: [] });
  }

  banner(key, spec) {
    const host = $("banners");
    const old = this.banners.get(key);
    if (old) { old.remove(); this.banners.delete(key); }
    if (!spec) return;
    const b = el("div", `banner ${spec.kind || ""}`);
    b.dataset.banner = key;
    this.bannerKind = this.bannerKind || {};
    this.bannerKind[key] = key === "disk" ? this.app.state.disk : spec.kind;
    b.appendChild(el("span", "msg", spec.text));
    for (const [label, fn, primary] of spec.buttons) {
      const btn = el("button", primary ? "primary" : "", label);
      btn.onclick = fn;
      b.appendChild(btn);
    }
    host.appendChild(b);
    this.banners.set(key, b);
  }

  status(text, error = false) {
    const m = $("status-msg");
    m.textContent = m.title = text;  // (whole in the title where a narrow status bar cuts it)
    m.classList.toggle("error", error);
    clearTimeout(this.statusTimer);
    this.statusTimer = setTimeout(() => { m.textContent = m.title = "Ready"; m.classList.remove("error"); }, error ? 9000 : 4000);
  }

  updateSelStatus() {
    const n = this.app.selectionCount();
    $("status-sel").textContent = n ? `${n} key${n === 1 ? "" : "s"} selected` : "";
  }

  // -- channel list --------------------------------------------------------------------------
  renderChannels() {
    const app = this.app, list = $("channel-list");
    list.textContent = "";
    const chans = app.channels().filter((c) => app.matchesFilter(c));
    if (!chans.length) {
      list.appendChild(el("div", "empty", app.order.length ? "No channel matches the filter." : "No channels yet. Add one with +."));
      return;
    }
    const groups = new Map();
    for (const ch of chans) {
      if (!groups.has(ch.group)) groups.set(ch.group, []);
      groups.get(ch.group).push(ch);
    }
    this.rows = new Map();
    for (const [g, members] of groups) {
      const gk = "group:" + g;
      if (g) {
        const row = el("div", "row group");
        row.classList.toggle("collapsed", app.prefs.collapsed.has(gk));
        row.appendChild(el("span", "caret", "▼"));
        row.appendChild(el("span", "name", g));
        row.appendChild(this.flags(gk));
        row.onclick = (e) => {
          if (e.target.closest(".flag")) return;
          if (app.prefs.collapsed.has(gk)) app.prefs.collapsed.delete(gk); else app.prefs.collapsed.add(gk);
          app.savePrefs();
          this.renderChannels();
        };
        list.appendChild(row);
        if (app.prefs.collapsed.has(gk)) continue;
      }
      for (const ch of members) {
        const row = el("div", "row channel");
        if (!g) row.style.paddingLeft = "10px";
        row.dataset.name = ch.name;
        const sw = el("span", "swatch");
        sw.style.background = app.colorOf(ch.name);
        sw.title = "Curve colour";
        sw.onclick = (e) => { e.stopPropagation(); this.pickColor(ch.name, sw); };
        row.appendChild(sw);
        const name = el("span", `name${ch.editable ? "" : " readonly"}`, ch.label);
        name.title = ch.name + (ch.editable ? "" : ` (${ch.kind}, read only)`);
        row.appendChild(name);
        row.appendChild(el("span", "value", ""));
        row.appendChild(this.flags(ch.name));
        row.onclick = (e) => {
          if (e.target.closest(".flag") || e.target.closest(".swatch")) return;
          this.selectChannel(ch.name, e.shiftKey);
        };
        row.ondblclick = (e) => { if (!e.target.closest(".flag") && ch.kind !== "quaternion") this.promptRename(ch.channel); };
        list.appendChild(row);
        this.rows.set(ch.name, row);
      }
    }
    this.listDirty = true;
    this.updateRows();
    this.updateValues();
  }

  // a colour picker for one channel (made on demand: a hundred colour inputs slow the list down)
  pickColor(name, swatch) {
    const app = this.app, pick = document.createElement("input");
    pick.type = "color";
    pick.value = app.colorOf(name);
    pick.className = "color-picker";
    pick.oninput = () => { app.prefs.colors[name] = pick.value; swatch.style.background = pick.value; app.savePrefs(); app.touch(); };
    pick.onchange = () => pick.remove();
    pick.onblur = () => pick.remove();
    const r = swatch.getBoundingClientRect();
    pick.style.left = `${r.left}px`;
    pick.style.top = `${r.bottom}px`;
    document.body.appendChild(pick);
    pick.click();
  }

  icon(svg) {
    this.iconCache = this.iconCache || new Map();
    let t = this.iconCache.get(svg);
    if (!t) { t = document.createElement("template"); t.innerHTML = svg; this.iconCache.set(svg, t); }
    return t.content.firstChild.cloneNode(true);
  }

  flags(key) {
    const app = this.app, box = el("span", "flags");
    const make = (cls, on, icon, title, fn) => {
      const b = el("button", `flag ${cls}${on ? " on" : ""}`);
      b.appendChild(this.icon(icon));
      b.title = title;
      b.onclick = (e) => { e.stopPropagation(); fn(); app.savePrefs(); app.touch(); this.renderChannels(); };
      box.appendChild(b);
    };
    const hidden = app.prefs.hidden.has(key);
    make("eye", !hidden, hidden ? ICON.eyeOff : ICON.eye, hidden ? "Show" : "Hide", () => toggleSet(app.prefs.hidden, key));
    make("solo", app.prefs.solo.has(key), ICON.solo, "Solo: show only soloed channels", () => toggleSet(app.prefs.solo, key));
    const locked = app.prefs.locked.has(key);
    make("lock", locked, locked ? ICON.lock : ICON.unlock, locked ? "Unlock" : "Lock: no selection or edits", () => toggleSet(app.prefs.locked, key));
    return box;
  }

  selectChannel(name, add) {
    const app = this.app, ch = app.channel(name);
    if (!add) { app.sel.clear(); app.hsel.clear(); }
    if (ch.editable && !app.isLocked(name)) {
      const s = app.sel.get(name) || new Set();
      for (let i = 0; i < ch.nkeys; i++) s.add(i);
      app.sel.set(name, s);
    }
    app.activeChannel = name;
    app.activeKey = null;
    app.selectionChanged();
  }

  updateRows() {
    if (!this.rows) return;
    const app = this.app, vis = new Set(app.visibleChannels().map((c) => c.name));
    for (const [name, row] of this.rows) {
      row.classList.toggle("active", app.activeChannel === name);
      row.classList.toggle("has-sel", app.hasSelection(name));
      row.classList.toggle("dim", !vis.has(name));
    }
  }

  // each channel's value at the playhead (every shown frame while playing): the rows in view
  // (the others when they are scrolled into view)
  updateValues() {
    if (!this.rows) return;
    const app = this.app, t = app.playhead / app.fpu;
    const list = $("channel-list");
    if (this.listH === undefined || this.listDirty) { this.listH = list.clientHeight; this.listDirty = false; for (const r of this.rows.values()) r.top = r.offsetTop; }
    const top = list.scrollTop - 48, bottom = list.scrollTop + this.listH + 48;
    for (const [name, row] of this.rows) {
      const ch = app.channel(name);
      if (!ch) continue;
      if (row.top === undefined) row.top = row.offsetTop;  // read once (rows do not move until the list is redrawn)
      if (row.top < top || row.top > bottom) continue;
      const text = formatValue(ch.evaluate(t));
      const cell = row.valueCell || (row.valueCell = row.querySelector(".value"));
      if (cell.textContent !== text) cell.textContent = text;
    }
  }

  promptAddChannel() {
    const name = window.prompt("Name of the new channel (object.property, e.g. cube.tx):", "");
    if (!name) return;
    this.app.addChannel(name.trim()).then((h) => { if (h && h.ok) this.selectChannel(name.trim(), false); });
  }

  promptRename(name) {
    const to = window.prompt(`Rename channel ${name} to:`, name);
    if (to && to.trim() && to.trim() !== name) this.app.renameChannel(name, to.trim());
  }

  // -- properties ------------------------------------------------------------------------------
  // run fn at most every 100 ms (DOM updates during a drag cost frames)
  throttled(key, fn) {
    this.timers = this.timers || {};
    if (this.timers[key]) return;
    this.timers[key] = setTimeout(() => { this.timers[key] = 0; fn(); }, 100);
  }

  // during a drag only the active key's numbers change: update them in place (no rebuild). The
  // update runs up to 100 ms later: once the drag is over the panel is rebuilt instead, and a
  // field the user is typing into is never overwritten.
  queueLiveValues() {
    this.throttled("live", () => {
      const app = this.app, a = app.activeKey, ch = a && app.channel(a.name);
      if (!app.gesture || !ch || a.i >= ch.nkeys) return;
      const set = (id, x) => {
        const e = document.getElementById(id);
        if (e && e !== document.activeElement) { e.value = formatField(x); e.dataset.shown = e.value; }
      };
      set("key-frame", ch.t(a.i) * app.fpu);
      set("key-value", ch.v(a.i));
      for (const side of ["in", "out"]) {
        const [dt, dv] = side === "in" ? ch.hin(a.i) : ch.hout(a.i);
        const v0 = side === "in" ? ch.vin(a.i) : ch.v(a.i);
        set(`key-${side}-frame`, (ch.t(a.i) + dt) * app.fpu);
        set(`key-${side}-value`, v0 + dv);
      }
    });
  }

  queueProps() {
    if (this.propsQueued) return;
    this.propsQueued = true;
    requestAnimationFrame(() => { this.propsQueued = false; this.renderProps(); });
  }

  renderProps() {
    const app = this.app, host = $("props");
    const focus = document.activeElement;
    if (focus && host.contains(focus) && (focus.tagName === "INPUT" || focus.tagName === "SELECT") && !app.gesture) return;
    host.textContent = "";
    const act = app.activeKey && app.channel(app.activeKey.name);
    if (act && app.activeKey.i < act.nkeys) host.appendChild(this.keySection(act, app.activeKey.i));
    else {
      const s = el("div", "section");
      s.appendChild(el("h3", "", "Key"));
      s.appendChild(el("div", "hint", "Click a key to edit its time, value, interpolation and handles exactly."));
      host.appendChild(s);
    }
    host.appendChild(this.selectionSection());
    const chName = app.activeChannel || (act ? act.name : null);
    const ch = chName && app.channel(chName);
    if (ch) host.appendChild(this.channelSection(ch));
    host.appendChild(this.reportSection());
  }

  keySection(ch, i) {
    const app = this.app, s = el("div", "section");
    const h = el("h3", "", "Active key");
    h.appendChild(el("span", "sub", `${ch.name} #${i}`));
    s.appendChild(h);
    const ro = !app.editableVisible(ch) || !!app.gesture;
    const frame = ch.t(i) * app.fpu;
    s.appendChild(this.numField("Frame", frame, ro, (f) => app.updateKey(ch.name, i, { t: f / app.fpu }), "key-frame"));
    s.appendChild(this.numField("Value", ch.v(i), ro, (v) => app.updateKey(ch.name, i, { v }), "key-value"));
    if (ch.dual(i)) {
      s.appendChild(this.numField("Value in", ch.vin(i), ro, (v) => app.updateKey(ch.name, i, { v_in: v }), "key-vin"));
    }
    s.appendChild(this.selectField("Interpolation", ch.tables.interps, ch.interp(i), ro || i === ch.nkeys - 1 && false,
      (v) => app.commit({ type: "interp", channels: { [ch.name]: [i] }, interp: v }), "key-interp"));
    if (ch.tables.interps.indexOf(ch.interp(i)) >= 4) {
      s.appendChild(this.selectField("Easing", ch.tables.easings, ch.easing(i), ro,
        (v) => app.updateKey(ch.name, i, { easing: v }), "key-easing"));
    }
    for (const side of ["in", "out"]) {
      const label = side === "in" ? "Left" : "Right";
      const mode = side === "in" ? ch.inMode(i) : ch.outMode(i);
      const sel = this.selectField(label, ch.tables.tangents, mode, ro,
        (m) => app.commit({ type: "tangent", channels: { [ch.name]: [i] }, mode: m, side }), `key-${side}-mode`);
      const dot = el("span", "mode-dot");
      dot.style.background = HANDLE_COLORS[mode] || "#ccc";
      sel.querySelector("label").prepend(dot);
      s.appendChild(sel);
      const [dt, dv] = side === "in" ? ch.hin(i) : ch.hout(i);
      const v0 = side === "in" ? ch.vin(i) : ch.v(i);
      const pair = el("div", "field pair");
      pair.appendChild(el("label", "hint-label", "frame, value"));
      const fIn = this.input((ch.t(i) + dt) * app.fpu, ro, `key-${side}-frame`);
      const vIn = this.input(v0 + dv, ro, `key-${side}-value`);
      const apply = () => {
        // a field left as shown keeps its exact value (the display is rounded)
        const fChanged = fIn.value !== fIn.dataset.shown, vChanged = vIn.value !== vIn.dataset.shown;
        const f = Number(fIn.value), v = Number(vIn.value);
        if (!Number.isFinite(f) || !Number.isFinite(v)) { this.status("Handles need numbers", true); return; }
        app.setHandle(ch.name, i, side, fChanged ? f / app.fpu - ch.t(i) : dt, vChanged ? v - v0 : dv);
      };
      fIn.onchange = apply; vIn.onchange = apply;
      pair.appendChild(fIn); pair.appendChild(vIn);
      s.appendChild(pair);
    }
    if (!ch.weighted) s.appendChild(el("div", "hint", "Unweighted channel: only the handles' slopes count."));
    return s;
  }

  selectionSection() {
    const app = this.app, s = el("div", "section");
    const items = app.selectedItems(false);
    const names = Object.keys(items);
    const n = names.reduce((a, k) => a + items[k].length, 0);
    const h = el("h3", "", "Selection");
    h.appendChild(el("span", "sub", n ? `${n} key${n === 1 ? "" : "s"} in ${names.length} channel${names.length === 1 ? "" : "s"}` : "nothing"));
    s.appendChild(h);
    if (n) s.appendChild(this.typedForSelection(items));
    const b = el("div", "buttons");
    const btn = (label, fn, cls = "") => { const x = el("button", cls, label); x.onclick = fn; b.appendChild(x); };
    btn("Insert at playhead", () => app.insertAtPlayhead());
    btn("Copy", () => app.copy());
    btn("Paste", () => app.paste());
    btn("Delete", () => app.deleteSelected(false), "danger");
    btn("Interpolation…", (e) => { const r = e.target.getBoundingClientRect(); this.openMenu("interp", r.left, r.bottom + 2); });
    btn("Tangents…", (e) => { const r = e.target.getBoundingClientRect(); this.openMenu("tangent", r.left, r.bottom + 2); });
    s.appendChild(b);
    return s;
  }

  // Frame and value typed for every selected key at once: absolute (every key gets the number) or
  // as an offset (added to each key's own), with arithmetic; "*2", "/2", "+1" change each key's own
  typedForSelection(items) {
    const app = this.app, box = el("div", "typed-all");
    const common = (get) => {
      let v = null;
      for (const [n, idx] of Object.entries(items)) {
        const ch = app.channel(n);
        for (const i of idx) { const x = get(ch, i); if (v === null) v = x; else if (v !== x) return null; }
      }
      return v;
    };
    const mode = el("select");
    mode.id = "sel-mode";
    for (const [val, label] of [["set", "absolute"], ["add", "offset"]]) { const o = el("option", "", label); o.value = val; mode.appendChild(o); }
    mode.value = this.typedMode || "set";
    mode.title = "Absolute: every selected key gets the number; offset: it is added to each key's own";
    mode.onchange = () => { this.typedMode = mode.value; };
    const field = (label, id, value, what) => {
      const f = el("div", "field");
      f.appendChild(el("label", "", label));
      const i = el("input");
      i.type = "text"; i.id = id; i.spellcheck = false; i.inputMode = "decimal";
      i.value = value === null ? "" : formatField(value);
      i.placeholder = value === null ? "mixed" : "";
      i.dataset.shown = i.value;
      i.title = "A number or arithmetic (1.5+0.25); *2, /2, +1 change each key's own";
      const editable = Object.keys(items).every((n) => app.editableVisible(app.channel(n)));
      i.disabled = !editable;
      i.onkeydown = (e) => { if (e.key === "Enter") i.blur(); if (e.key === "Escape") { i.value = i.dataset.shown; i.blur(); } };
      i.onchange = () => {
        if (i.value === i.dataset.shown || !i.value.trim()) return;
        let p;
        try { p = parseTyped(i.value); } catch (err) { this.status(`${label}: ${err.message}`, true); i.value = i.dataset.shown; return; }
        if (p.mode === "set" && mode.value === "add") p = { mode: "add", value: p.value };
        app.setKeys(what, p.mode, p.value);
      };
      f.appendChild(i);
      return f;
    };
    const head = el("div", "field");
    head.appendChild(el("label", "", "Typed as"));
    head.appendChild(mode);
    box.appendChild(head);
    box.appendChild(field("Frame", "sel-frame", common((ch, i) => ch.t(i) * app.fpu), "frame"));
    box.appendChild(field("Value", "sel-value", common((ch, i) => ch.v(i)), "value"));
    return box;
  }

  channelSection(ch) {
    const app = this.app, s = el("div", "section");
    const h = el("h3", "", "Channel");
    h.appendChild(el("span", "sub", ch.name));
    s.appendChild(h);
    const d = ch.desc;
    const ro = !app.editableVisible(ch) && ch.kind === "keys";
    const settings = (obj) => app.setChannelSettings(ch.channel, obj);
    const modeOf = (x) => (typeof x === "string" ? x : (x && x.mode) || "constant");
    // a change between cycling modes keeps the side's count, beyond rule and seam
    const cyclic = (m) => m === "cycle" || m === "cycle_offset" || m === "oscillate";
    const withMode = (x, m) => (x && typeof x === "object" && cyclic(x.mode) && cyclic(m) ? { ...x, mode: m } : m);
    const f = el("div", "field");
    f.appendChild(el("label", "", "Kind"));
    f.appendChild(el("span", "", ch.kind === "keys" ? `keyed, ${ch.nkeys} keys` : ch.kind === "bspline" ? `B-spline, degree ${d.degree}` : "rotation (quaternion)"));
    s.appendChild(f);
    if (ch.kind !== "quaternion") {
      // a cycling side also shows which repetition owns an exact boundary (Blender near, Maya far, USD start)
      const seamField = (side, label) => {
        const x = d[side];
        if (!cyclic(modeOf(x))) return;
        const obj = typeof x === "string" ? { mode: x } : x;
        const fn = (m) => { const o = { ...obj, seam: m }; if (m === "near") delete o.seam; settings({ [side]: o }); };
        const f = this.selectField(label, SEAMS, obj.seam || "near", ro, fn, `ch-${side}-seam`);
        f.title = "Which repetition owns an exact boundary where the cycle jumps: near (Blender), far (Maya, FBX), start (USD)";
        s.appendChild(f);
      };
      s.appendChild(this.selectField("Before", EXTRAP, modeOf(d.pre), ro, (m) => settings({ pre: withMode(d.pre, m) }), "ch-pre"));
      seamField("pre", "Before seam");
      s.appendChild(this.selectField("After", EXTRAP, modeOf(d.post), ro, (m) => settings({ post: withMode(d.post, m) }), "ch-post"));
      seamField("post", "After seam");
    }
    if (ch.kind === "keys") {
      const w = el("div", "field");
      w.appendChild(el("label", "", "Weighted"));
      const cb = el("input");
      cb.type = "checkbox"; cb.checked = ch.weighted; cb.disabled = ro; cb.id = "ch-weighted";
      cb.onchange = () => settings({ weighted: cb.checked });
      w.appendChild(cb);
      s.appendChild(w);
      s.appendChild(this.selectField("Regression", ["contain", "keep_ratio", "keep_start"], d.anti_regression, ro || !ch.weighted, (m) => settings({ anti_regression: m }), "ch-ar"));
      // its value is long ("continuous acceleration"): the field takes the panel's width under its label
      const smooth = this.selectField("Smoothing", ["none", "continuous_acceleration"], d.auto_smoothing, ro, (m) => settings({ auto_smoothing: m }), "ch-smooth");
      smooth.classList.add("wide");
      s.appendChild(smooth);
    }
    const u = el("div", "field");
    u.appendChild(el("label", "", "Unit"));
    const ui = this.textInput(d.unit || "", ro || ch.kind === "quaternion", "ch-unit");
    ui.onchange = () => settings({ unit: ui.value.trim() || null });
    u.appendChild(ui);
    s.appendChild(u);
    if (ch.kind !== "keys") s.appendChild(el("div", "hint", "This channel is shown read only: its keys cannot be dragged."));
    const b = el("div", "buttons");
    if (ch.kind === "keys") {
      const bake = el("button", "", "Bake to frames");
      bake.title = "Replace the keys by one key per frame with the same values";
      bake.onclick = () => app.bake([ch.name]);
      b.appendChild(bake);
    }
    if (ch.kind !== "quaternion") {
      const ren = el("button", "", "Rename…");
      ren.onclick = () => this.promptRename(ch.channel);
      b.appendChild(ren);
    }
    const del = el("button", "danger", "Delete channel");
    del.onclick = () => { if (window.confirm(`Delete channel ${ch.channel}?`)) app.removeChannel(ch.channel); };
    b.appendChild(del);
    s.appendChild(b);
    return s;
  }

  reportSection() {
    const app = this.app, s = el("div", "section");
    const h = el("h3", "", "Motion report");
    s.appendChild(h);
    if (app.reportAvailable === false) { s.appendChild(el("div", "hint", "Not available in this installation.")); return s; }
    if (!app.report) { s.appendChild(el("div", "hint", "…")); return s; }
    h.appendChild(el("span", "sub", app.report.length ? `${app.report.length} flagged` : "nothing flagged"));
    for (const r of app.report.slice(0, 60)) {
      const b = el("button", `report-item ${r.severity}`);
      b.appendChild(el("div", "what", `${r.kind}${r.message ? ": " + r.message : ""}`));
      b.appendChild(el("div", "where", `${r.channel || "clip"} · frames ${formatValue(r.f0)}–${formatValue(r.f1)}`));
      b.onclick = () => {
        const v = app.view, pad = Math.max((r.f1 - r.f0) * 0.5, 5);
        const [v0, v1] = v.valueRange();
        v.fit(r.f0 - pad, r.f1 + pad, v0, v1);
        v.moved = true;
        app.setPlayhead(Math.round(r.f0));
        app.touch();
      };
      s.appendChild(b);
    }
    return s;
  }

  input(value, ro, id) {
    const i = el("input");
    i.type = "text";
    i.inputMode = "decimal";
    i.value = formatField(value);
    i.dataset.shown = i.value;
    i.title = String(value);
    i.disabled = ro;
    if (id) i.id = id;
    i.spellcheck = false;
    i.onkeydown = (e) => { if (e.key === "Enter") i.blur(); if (e.key === "Escape") { i.value = formatField(value); i.blur(); } };
    return i;
  }
  textInput(value, ro, id) {
    const i = el("input");
    i.type = "text"; i.value = value; i.disabled = ro; if (id) i.id = id; i.spellcheck = false;
    i.onkeydown = (e) => { if (e.key === "Enter") i.blur(); };
    return i;
  }
  numField(label, value, ro, fn, id) {
    const f = el("div", "field");
    f.appendChild(el("label", "", label));
    const i = this.input(value, ro, id);
    i.onchange = () => {
      if (i.value === i.dataset.shown) return;
      // arithmetic is welcome: "1.5+0.25", and "*2", "+0.25", "/2" change the shown value
      let x;
      try { x = applyTyped(parseTyped(i.value), value); } catch (err) { this.status(`${label}: ${err.message}`, true); i.value = formatField(value); return; }
      if (!Number.isFinite(x)) { this.status(`${label} needs a number`, true); i.value = formatField(value); return; }
      fn(x);
    };
    f.appendChild(i);
    return f;
  }
  selectField(label, options, value, ro, fn, id) {
    const f = el("div", "field");
    f.appendChild(el("label", "", label));
    const sel = el("select");
    for (const o of options) { const opt = el("option", "", o.replace(/_/g, " ")); opt.value = o; sel.appendChild(opt); }
    sel.value = value;
    sel.title = `${label}: ${String(value ?? "").replace(/_/g, " ")}`;
    sel.disabled = ro;
    if (id) sel.id = id;
    sel.onchange = () => fn(sel.value);
    f.appendChild(sel);
    return f;
  }

  // -- menus ------------------------------------------------------------------------------------
  openMenu(kind, x, y) {
    const app = this.app, m = $("menu");
    m.textContent = "";
    const add = (label, fn, kbd) => {
      const b = el("button");
      b.appendChild(el("span", "", label));
      if (kbd) b.appendChild(el("span", "kbd", kbd));
      b.onclick = () => { this.closeMenu(); fn(); };
      m.appendChild(b);
    };
    const sep = () => m.appendChild(el("hr"));
    const title = (t) => m.appendChild(el("div", "title", t));
    if (kind === "interp" || kind === "context") {
      title("Interpolation");
      for (const it of INTERP_MENU) {
        if (it === "-") { if (kind === "interp") sep(); continue; }
        if (kind === "context" && !["constant", "linear", "bezier"].includes(it[0])) continue;
        add(it[1], () => app.setInterpolation(it[0]));
      }
      if (kind === "context") add("Easing…", () => this.openMenu("interp", x, y));
    }
    if (kind === "context") sep();
    if (kind === "tangent" || kind === "context") {
      title("Tangents");
      for (const it of TANGENT_MENU) {
        if (it === "-") { if (kind === "tangent") sep(); continue; }
        if (kind === "context" && !["auto_clamped", "auto", "vector", "aligned", "free", "flat"].includes(it[0])) continue;
        add(it[1], () => app.setTangent(it[0]));
      }
    }
    if (kind === "context") sep();
    if (kind === "key" || kind === "context") {
      title("Keys");
      add("Insert at playhead", () => app.insertAtPlayhead(), "I");
      add("Delete", () => app.deleteSelected(false), "X");
      add("Delete and refit (keep the shape)", () => app.deleteSelected(true), "Ctrl+X");
      add("Copy", () => app.copy(), "Ctrl+C");
      add("Paste at playhead", () => app.paste(), "Ctrl+V");
      sep();
      add("Select all", () => app.selectAll(), "A");
      add("Deselect all", () => app.clearSelection(), "Alt+A");
      add("Invert selection", () => app.invertSelection(), "Ctrl+I");
      add("Frame selected", () => app.frameSelected(), "F");
      sep();
      title("Scale pivot (S)");
      for (const pv of ["bbox", "cursor"]) {
        add(`${app.settings.pivot === pv ? "✓ " : ""}${PIVOT_NAMES[pv][0].toUpperCase()}${PIVOT_NAMES[pv].slice(1)}`,
          () => app.setPivot(pv), ".");
      }
      if (kind === "key") {
        sep();
        add("Bake selected channels", () => {
          const names = Object.keys(app.selectedItems(true));
          if (!names.length && app.activeChannel) names.push(app.activeChannel);
          if (names.length) app.bake(names); else this.status("Select a channel to bake");
        });
      }
    }
    m.hidden = false;
    const r = m.getBoundingClientRect();
    m.style.left = `${Math.min(x, window.innerWidth - r.width - 6)}px`;
    m.style.top = `${Math.max(4, Math.min(y, window.innerHeight - r.height - 6))}px`;
  }
  closeMenu() { $("menu").hidden = true; }

  // -- help ----------------------------------------------------------------------------------
  buildHelp() {
    const body = $("help-body");
    const opt = el("label", "help-option");
    const cb = el("input");
    cb.type = "checkbox"; cb.id = "opt-maya";
    cb.checked = !!this.app.settings.mayaNav;
    cb.onchange = () => { this.app.settings.mayaNav = cb.checked; this.app.savePrefs(); };
    opt.appendChild(cb);
    opt.appendChild(document.createTextNode(" Maya navigation: Alt+middle (or left) drag pans, Alt+right drag zooms (Shift: one axis)"));
    body.appendChild(opt);
    for (const [section, rows] of SHORTCUTS) {
      body.appendChild(el("h4", "", section));
      for (const [what, keys] of rows) {
        const r = el("div", "help-row");
        r.appendChild(el("span", "what", what));
        const k = el("span", "keys");
        keys.split(" / ").forEach((part, j) => {
          if (j) k.appendChild(document.createTextNode(" / "));
          k.appendChild(el("kbd", "", part));
        });
        r.appendChild(k);
        body.appendChild(r);
      }
    }
  }
  toggleHelp() { $("opt-maya").checked = !!this.app.settings.mayaNav; $("help").hidden = !$("help").hidden; }
}

function toggleSet(s, k) { if (s.has(k)) s.delete(k); else s.add(k); }

function formatField(x) {
  return formatDigits(x, 9);
}

