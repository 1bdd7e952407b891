// The page's layout in a narrow editor (narrow.css asks the editor's own width with @container
// rules; this module only does what CSS cannot): the toolbar's "More" button opens the row of the
// groups that the toolbar has no room for, and, at most 480 px wide, the tabs under the graph
// choose the one panel shown there (the channel list, the key properties, the 3-D preview).

const $ = (id) => document.getElementById(id);

export class Layout {
  // ui: the page's UI (ui.js), told when the channel list is shown again (its rows' values)
  constructor(ui) {
    this.ui = ui;
    this.toolbar = $("toolbar");
    this.more = $("btn-more");
    this.app = $("app");
    this.more.onclick = (e) => { e.stopPropagation(); this.setOpen(!this.open); };
    // a click outside the toolbar (a menu of one of its buttons included: it is its own) closes it,
    // as Esc does; a click on one of its buttons leaves it open (toggles are often set together)
    window.addEventListener("pointerdown", (e) => {
      if (this.open && !(e.target.closest && e.target.closest("#toolbar, #menu"))) this.setOpen(false);
    });
    window.addEventListener("keydown", (e) => { if (e.key === "Escape" && this.open) this.setOpen(false); });
    // a new width lays the toolbar out anew: the More row closes (what it holds changes with the width)
    let width = document.body.clientWidth;
    new ResizeObserver(() => {
      if (document.body.clientWidth !== width && this.open) this.setOpen(false);
      width = document.body.clientWidth;
    }).observe(document.body);
    for (const b of document.querySelectorAll("#panes [data-pane]")) b.onclick = () => this.setPane(b.dataset.pane);
    // the 3-D preview turned on with its toolbar button: its tab is chosen (the preview toggles on
    // the same click, in its own listener); hidden while chosen: back to the channel list
    $("tg-preview").addEventListener("click", () => requestAnimationFrame(() => {
      if (this.app.classList.contains("with-preview")) this.setPane("preview");
    }));
    new MutationObserver(() => {
      if (this.pane === "preview" && !this.app.classList.contains("with-preview")) this.setPane("channels");
    }).observe(this.app, { attributes: true, attributeFilter: ["class"] });
    this.setPane("channels");
  }

  // a key newly selected (a click in the graph or the dope sheet) while the tabs show: its properties'
  // tab is chosen, as turning the 3-D preview on chooses its own
  keySelected(key) {
    const id = key ? `${key.name}\u0000${key.i}` : null, fresh = id !== null && id !== this.lastKey;
    this.lastKey = id;
    if (fresh && getComputedStyle($("panes")).display !== "none") this.setPane("props");
  }

  get open() { return this.toolbar.classList.contains("open"); }

  setOpen(on) {
    // the file's box keeps the width it had on one line (a wrapping line would give it its basis)
    const file = this.toolbar.querySelector(".file");
    file.style.flex = on ? `0 0 ${file.getBoundingClientRect().width}px` : "";
    this.toolbar.classList.toggle("open", on);
    this.more.classList.toggle("on", on);
    this.more.setAttribute("aria-expanded", String(on));
  }

  get pane() { return this.app.dataset.pane; }

  setPane(pane) {
    this.app.dataset.pane = pane;
    for (const b of document.querySelectorAll("#panes [data-pane]")) b.setAttribute("aria-selected", String(b.dataset.pane === pane));
    if (pane === "channels" && this.ui) { this.ui.listDirty = true; requestAnimationFrame(() => this.ui.updateValues()); }
  }
}
