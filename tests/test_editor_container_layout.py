"""The editor's layout follows its own width (narrow.css's @container rules), measured at editor
widths of 204 (JupyterLab's output in a 320 px window), 265, 320, 441, 600, 841, 1000 and 1400 px
by 560 px (the widget's default height), with and
without the 3-D preview, a key selected. Twice: in the server's page, whose window is the editor
(``motioncurves edit`` in a narrow window), and in the notebook widget's module (js/widget.js, the
built bundle) rendered into a div of that width in a wider page, as a notebook's output is, its
comm answered by the kernel's CurveEditorWidget.

"Usable" is, at every one of those widths:

- the toolbar is one line (38 px tall, nothing overflowing it), and every button on it lies inside
  the editor and is what the mouse reaches at its centre; the buttons that line has no room for
  are in the More row, which opens with a click over the graph, every one of them reachable there,
  the first line unmoved;
- no two of the page's regions (toolbar, channel list, graph, key panel, 3-D preview, the panel
  tabs, status bar) overlap, and each lies inside the editor;
- no text is cut off: the key panel's labels and number fields, its section titles, the channel
  list's names and values, the frame counter's frame and range, the file's name, the status bar,
  the 3-D preview's title and the panel tabs (scrollWidth <= clientWidth);
- the graph is at least 60 % of the width (with the 3-D preview beside it in the wide layout,
  over 1250 px, which gives the preview 46 % of what the side panels leave: 30 %, the two
  together 60 %) and 200 px tall;
- the key panel and the 3-D preview are reachable: shown beside or under the graph, at least
  150 px tall; at most 480 px wide, one at a time under the graph, each shown by a click on its
  tab, the whole width.

The old layout (media queries on the window; the toolbar wrapping) fails each width: a toolbar of
2 to 6 rows, a 125 px graph at 265 px, handle numbers cut at 441 px.
"""

from __future__ import annotations

import base64
import collections
import json
import shutil
import threading
from pathlib import Path
from typing import Any

import pytest
from editor_support import EXAMPLES, SHOTS, Editor, browser  # noqa: F401 - the browser fixture

WIDTHS = [204, 265, 320, 441, 600, 841, 1000, 1400]
HEIGHT = 560
DOC_SHOTS = {265, 441, 841}

#: What the page shows, measured in its own document (the server's page, or the widget's frame).
MEASURE = """() => {
  const r = (e) => e.getBoundingClientRect();
  const shown = (e) => !!e && e.getClientRects().length > 0 && r(e).width > 0 && r(e).height > 0;
  const box = (e) => { const b = r(e);
    return { l: b.left, t: b.top, r: b.right, b: b.bottom, w: b.width, h: b.height }; };
  const W = document.body.clientWidth, H = document.body.clientHeight;
  const tb = document.getElementById('toolbar');
  const buttons = [...tb.querySelectorAll('button')].filter(shown).map((b) => {
    const q = r(b), hit = document.elementFromPoint(q.left + q.width / 2, q.top + q.height / 2);
    return { id: b.id || b.className, ...box(b), reached: !!hit && hit.closest('button') === b };
  });
  const regions = ['toolbar', 'channels', 'views', 'props', 'preview', 'panes', 'status']
    .map((id) => document.getElementById(id)).filter(shown).map((e) => ({ id: e.id, ...box(e) }));
  const texts = [...document.querySelectorAll(
      '#props label, #props input:not([type=checkbox]), #props select, #props h3, #props h3 .sub,'
      + '#props .report-item .where, #channel-list .row .name, #channel-list .row .value, #fc-frame, #fc-range,'
      + '#fc-rate, #file-name, #status-msg, #status-sel, #status-cursor, #panes button, .pv-title,'
      + '#toolbar button.menu-btn, #toolbar button.toggle, #tg-preview, #btn-save')]
    .filter(shown).filter((e) => e.scrollWidth > e.clientWidth + 0.5)
    // a file's name, or a status notice, longer than the room: cut with an ellipsis, whole in its title, and
    // still a readable start (60 px)
    .filter((e) => !((e.id === 'file-name' || e.id === 'status-msg') && e.clientWidth >= 60 && e.title === e.textContent
                     && getComputedStyle(e).textOverflow === 'ellipsis'))
    .map((e) => ({ el: e.id || e.className, text: (e.value ?? e.textContent).slice(0, 40), scroll: e.scrollWidth,
                   client: e.clientWidth }));
  // the channel rows' lock buttons: whole inside their row and the list's visible width
  const list = document.getElementById('channels');
  if (shown(list)) {
    const lr = r(list), right = lr.left + list.clientLeft + list.clientWidth;
    for (const b of list.querySelectorAll('.row .flag.lock')) {
      if (!shown(b)) continue;
      const q = r(b), row = r(b.closest('.row'));
      if (q.left < Math.max(lr.left, row.left) - 0.5 || q.right > Math.min(right, row.right) + 0.5)
        texts.push({ el: 'lock', text: b.closest('.row').querySelector('.name').textContent.slice(0, 40),
                     scroll: q.right, client: Math.min(right, row.right) });
    }
  }
  const graph = r(document.getElementById('canvas'));
  return { W, H, toolbar: { h: r(tb).height, scroll: tb.scrollWidth, client: tb.clientWidth }, buttons, regions,
    cut: texts, graph: { w: graph.width, h: graph.height }, all: tb.querySelectorAll('button').length,
    panes: shown(document.getElementById('panes')),
    preview: document.getElementById('app').classList.contains('with-preview') };
}"""

FRAMES = "() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))"


def _overlap(a: dict[str, float], b: dict[str, float]) -> float:
    return min(max(0.0, min(a["r"], b["r"]) - max(a["l"], b["l"])), max(0.0, min(a["b"], b["b"]) - max(a["t"], b["t"])))


def check_usable(doc: Any, width: int, preview: bool, shot: Any = None) -> dict[str, Any]:
    """The checks of the module's docstring on one document (``doc.evaluate``), ``width`` px wide."""
    doc.evaluate(FRAMES)
    m = doc.evaluate(MEASURE)
    where = (width, preview)
    assert abs(m["W"] - width) <= 1, (where, m["W"])
    # the toolbar: one line, every button on it inside and reached
    assert m["toolbar"]["h"] <= 38.5 and m["toolbar"]["scroll"] <= m["toolbar"]["client"], (where, m["toolbar"])
    for b in m["buttons"]:
        assert b["l"] >= -0.5 and b["r"] <= width + 0.5 and b["t"] >= -0.5 and b["b"] <= 38.5, (where, b)
        assert b["reached"], (where, b)
    ids = {b["id"] for b in m["buttons"]}
    # under 260 px Save is in the More row (and Ctrl+S)
    assert ({"btn-save"} if width >= 260 else {"btn-more"}) | {"btn-undo", "btn-redo"} <= ids, (where, ids)
    # the regions: inside the editor, none over another
    for g in m["regions"]:
        assert g["l"] >= -0.5 and g["r"] <= width + 0.5 and g["t"] >= -0.5 and g["b"] <= m["H"] + 0.5, (where, g)
    for i, a in enumerate(m["regions"]):
        for b in m["regions"][i + 1:]:
            assert _overlap(a, b) <= 1, (where, "overlap", a, b)
    assert not m["cut"], (where, "cut off", m["cut"])
    # the graph
    wide_preview = preview and width > 1250
    assert m["graph"]["w"] >= (0.3 if wide_preview else 0.6) * width, (where, m["graph"])
    assert m["graph"]["h"] >= 200, (where, m["graph"])
    if shot:
        shot(f"layout-{width}{'-preview' if preview else ''}")
    # the key panel and the 3-D preview: reachable
    if m["panes"]:
        assert width <= 480, where
        panes = ["channels", "props"] + (["preview"] if preview else [])
        for pane in panes:
            doc.click(f'#panes [data-pane="{pane}"]')
            doc.wait_for_function("(p) => document.getElementById('app').dataset.pane === p", arg=pane)
            p = doc.evaluate(MEASURE)
            assert not p["cut"], (where, pane, "cut off", p["cut"])
            shown = {g["id"]: g for g in p["regions"]}
            target = shown.get(pane)
            assert target and target["h"] >= 150 and target["w"] >= width - 1, (where, pane, p["regions"])
            others = {"channels", "props", "preview"} - {pane}
            assert not (others & set(shown)), (where, pane, "shows more than one panel", sorted(shown))
            for i, a in enumerate(p["regions"]):
                for b in p["regions"][i + 1:]:
                    assert _overlap(a, b) <= 1, (where, pane, "overlap", a, b)
            if shot and pane != "channels":
                shot(f"layout-{width}{'-preview' if preview else ''}-{pane}")
        doc.click('#panes [data-pane="channels"]')
    else:
        assert width > 480, where
        shown = {g["id"]: g for g in m["regions"]}
        assert "props" in shown and shown["props"]["h"] >= 140, (where, m["regions"])
        if preview:
            assert "preview" in shown and shown["preview"]["h"] >= 150 and shown["preview"]["w"] >= 0.2 * width, \
                (where, m["regions"])
            assert shown["preview"]["w"] + m["graph"]["w"] >= 0.6 * width or not wide_preview, (where, m["regions"])
    # the More row: every toolbar button reachable there, the first line unmoved
    first = {b["id"]: b for b in m["buttons"]}
    if "btn-more" in first:
        doc.click("#btn-more")
        doc.wait_for_function("() => document.getElementById('toolbar').classList.contains('open')")
        o = doc.evaluate(MEASURE)
        if shot and width in DOC_SHOTS and not preview:
            shot(f"layout-{width}-more")
        assert len(o["buttons"]) == o["all"], (where, "not every toolbar button shows in the More row",
                                               sorted(b["id"] for b in o["buttons"]))
        for b in o["buttons"]:
            assert b["l"] >= -0.5 and b["r"] <= width + 0.5 and b["b"] <= m["H"], (where, "more", b)
            assert b["reached"], (where, "more", b)
            if b["id"] in first:
                f = first[b["id"]]
                assert abs(f["l"] - b["l"]) < 0.5 and abs(f["t"] - b["t"]) < 0.5, (where, "moved", f, b)
        doc.keyboard_escape()
        doc.wait_for_function("() => !document.getElementById('toolbar').classList.contains('open')")
    else:
        assert len(m["buttons"]) == m["all"] - 1, (where, "a toolbar button is missing and there is no More button")
    return m


class Doc:
    """The few calls check_usable makes, on a page or on a frame of it."""

    def __init__(self, page: Any, frame: Any = None) -> None:
        self.page, self.frame = page, frame or page.main_frame

    def evaluate(self, expr: str, arg: Any = None) -> Any:
        return self.frame.evaluate(expr, arg)

    def wait_for_function(self, expr: str, arg: Any = None) -> None:
        self.frame.wait_for_function(expr, arg=arg, timeout=20000)

    def click(self, selector: str) -> None:
        self.frame.locator(selector).click()

    def keyboard_escape(self) -> None:
        self.page.keyboard.press("Escape")


_SELECTED = ("() => (window.mcEditor.selection()['ball.ty'] || []).length === 1"
             " && !!document.getElementById('key-out-value')")
#: the key's place once the layout has settled (hiding the preview resizes the graph a frame or
#: more later): the same over two animation frames
_SETTLED_KEY = """async () => {
  const frame = () => new Promise(r => requestAnimationFrame(r));
  let a = window.mcEditor.keyPos('ball.ty', 3);
  for (let i = 0; i < 120; i++) {
    await frame(); await frame();
    const b = window.mcEditor.keyPos('ball.ty', 3);
    if (Math.abs(a.x - b.x) < 0.5 && Math.abs(a.y - b.y) < 0.5) return b;
    a = b;
  }
  return a;
}"""


def _select_a_key(doc: Any) -> None:
    """Key 3 of ball.ty selected (clicked), so that the key panel shows its numbers."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    for _ in range(4):  # a click that raced a late relayout missed the key: click where it is now
        p = doc.evaluate(_SETTLED_KEY)
        box = doc.evaluate("() => { const f = window.frameElement; if (!f) return [0, 0];"
                           " const r = f.getBoundingClientRect(); return [r.left, r.top]; }")
        doc.page.mouse.click(p["x"] + box[0], p["y"] + box[1])
        try:
            doc.frame.wait_for_function(_SELECTED, timeout=4000)
            return
        except PlaywrightTimeout:
            continue
    doc.wait_for_function(_SELECTED)


def _shots(page: Any, prefix: str) -> Any:
    if not SHOTS:
        return None

    def shot(name: str) -> None:
        Path(SHOTS).mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(Path(SHOTS) / f"{prefix}{name}.png"))
    return shot


# -- the server's page: the window is the editor ------------------------------------------------------

@pytest.fixture(scope="module")
def server_page(browser: Any, tmp_path_factory: pytest.TempPathFactory) -> Any:  # noqa: F811
    path = tmp_path_factory.mktemp("layout") / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", path)
    ed = Editor(browser, path, preview=True)
    ed.wait("() => !!(window.__mcPreview && window.__mcPreview.ready)")
    ed.js("() => window.__mcPreview.show(false)")
    _select_a_key(Doc(ed.page))
    yield ed
    errors = [e for e in ed.errors if "GPU stall" not in e]
    ed.close()
    assert not errors, errors


@pytest.mark.parametrize("width", WIDTHS)
def test_the_server_page_is_usable_at_this_width(server_page: Any, width: int) -> None:
    ed = server_page
    for preview in (False, True):
        ed.page.set_viewport_size({"width": width, "height": HEIGHT})
        ed.wait("(w) => document.body.clientWidth === w", width)
        ed.js("(v) => window.__mcPreview.show(v)", preview)
        ed.wait("(v) => document.getElementById('app').classList.contains('with-preview') === v", preview)
        check_usable(Doc(ed.page), width, preview, _shots(ed.page, "server-"))


def test_the_toolbar_is_one_line_at_every_width(server_page: Any) -> None:
    """From 180 to 1960 px by 10 px, and on both sides of every width where narrow.css changes the
    toolbar: one line, nothing cut off at its end."""
    ed = server_page
    ed.js("() => window.__mcPreview.show(false)")
    edges = [w + d for w in (399, 479, 480, 699, 700, 714, 829, 899, 1100, 1139, 1209, 1250, 1349, 1449, 1599, 1860)
             for d in (0, 1)]
    bad = []
    for width in sorted(set(range(180, 1961, 10)) | set(edges)):
        ed.page.set_viewport_size({"width": width, "height": HEIGHT})
        ed.wait("(w) => document.body.clientWidth === w", width)
        tb = ed.js("""() => { const t = document.getElementById('toolbar');
          const s = document.getElementById('btn-save').getBoundingClientRect();
          const f = document.getElementById('file-name');
          return { h: t.getBoundingClientRect().height, over: t.scrollWidth - t.clientWidth, save: s.right,
                   file: f.scrollWidth - f.clientWidth }; }""")
        if tb["h"] > 38.5 or tb["over"] > 0 or tb["save"] > width or tb["file"] > 0:
            bad.append((width, tb))
    assert not bad, bad


@pytest.mark.parametrize("width", [1101, 1220, 1250])
def test_channel_rows_lock_is_whole_beside_the_preview(server_page: Any, width: int) -> None:
    """1101-1250 px with the 3-D preview (a 220 px channel list; JupyterLab's 1,220 px output): the
    channel rows' lock buttons lie whole in the list (they were cut 8 px)."""
    ed = server_page
    ed.page.set_viewport_size({"width": width, "height": HEIGHT})
    ed.wait("(w) => document.body.clientWidth === w", width)
    ed.js("() => window.__mcPreview.show(true)")
    ed.wait("() => document.getElementById('app').classList.contains('with-preview')")
    ed.js(FRAMES)
    m = ed.js(MEASURE)
    assert ed.js("() => document.querySelectorAll('#channels .row.channel .flag.lock').length") > 0
    assert not m["cut"], (width, m["cut"])
    ed.js("() => window.__mcPreview.show(false)")


def test_a_new_key_selection_chooses_the_properties_tab(server_page: Any) -> None:
    """400 px (one panel, by tabs): a click on a key in the graph, with the Channels tab showing,
    shows that key's properties; a click on the same key again leaves the tab the user chose."""
    ed = server_page
    ed.js("() => window.__mcPreview.show(false)")
    ed.page.set_viewport_size({"width": 400, "height": HEIGHT})
    ed.wait("(w) => document.body.clientWidth === w", 400)
    doc = Doc(ed.page)
    doc.click('#panes [data-pane="channels"]')
    ed.wait("() => document.getElementById('app').dataset.pane === 'channels'")
    for i in (2, 3):
        p = ed.js(f"() => window.mcEditor.keyPos('ball.ty', {i})")
        ed.page.mouse.click(p["x"], p["y"])
        ed.wait(f"() => (window.mcEditor.selection()['ball.ty'] || []).includes({i})")
        ed.wait("() => document.getElementById('app').dataset.pane === 'props'"
                " && document.querySelector('#panes [data-pane=props]').getAttribute('aria-selected') === 'true'")
        ed.wait("() => !!document.getElementById('key-out-value')"
                " && getComputedStyle(document.getElementById('props')).display !== 'none'")
        doc.click('#panes [data-pane="channels"]')
        ed.wait("() => document.getElementById('app').dataset.pane === 'channels'")
    # the same key clicked again: the user's tab stays
    p = ed.js("() => window.mcEditor.keyPos('ball.ty', 3)")
    ed.page.mouse.click(p["x"], p["y"])
    ed.js(FRAMES)
    assert ed.js("() => document.getElementById('app').dataset.pane") == "channels"


# -- the widget's module in a notebook-like output: a div narrower than the page ------------------------

HOST = """<!doctype html><html><head><meta charset="utf-8"></head>
<body style="margin:0;background:#fff;font:13px sans-serif"><p>a notebook's output, narrower than the window:</p>
<div id="out" style="width:%dpx"></div>
<script type="module">
import widget from "/widget.js";
const traits = { height: %d, time: 0, _fpu: 1, _preview: true, _layout: null, _selection: [] };
const handlers = {};
const deliver = (msgs) => {
  for (const [content, b64] of msgs) {
    const s = atob(b64), bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
    for (const fn of handlers["msg:custom"] || []) fn(content, [new DataView(bytes.buffer)]);
  }
};
const model = {
  get: (k) => traits[k], set: (k, v) => { traits[k] = v; }, save_changes: () => {},
  on: (ev, fn) => { (handlers[ev] ||= []).push(fn); },
  off: (ev, fn) => { handlers[ev] = (handlers[ev] || []).filter((f) => f !== fn); },
  send: (content) => { window.pySend(content).then(deliver); },
};
// what the kernel sends aside (the motion report, from its thread) is fetched as it comes
const poll = () => window.pyPoll().then((m) => { deliver(m); setTimeout(poll, 30); });
poll();
widget.render({ model, el: document.getElementById("out") });
</script></body></html>"""


@pytest.fixture(scope="module")
def widget_page(browser: Any) -> Any:  # noqa: F811
    pytest.importorskip("anywidget", reason="anywidget is not installed (pip install 'motioncurves[widget]')")
    import motioncurves as mc
    from motioncurves.editor.notebook import BUNDLE, CurveEditorWidget

    w = CurveEditorWidget(mc.load(EXAMPLES / "bouncing_ball.json"), height=HEIGHT, preview=True)
    outbox: collections.deque[Any] = collections.deque()
    lock = threading.Lock()

    def send(content: Any, buffers: Any = None) -> None:
        outbox.append([content, base64.b64encode(bytes(buffers[0]) if buffers else b"").decode()])
    w.send = send

    def drain() -> list[Any]:
        out = []
        while outbox:
            out.append(outbox.popleft())
        return out

    def py_send(content: Any) -> list[Any]:
        with lock:
            w._handle_custom_msg(json.loads(json.dumps(content)), [])
        return drain()

    page = browser.new_page(viewport={"width": 1600, "height": 800})
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.expose_function("pySend", py_send)
    page.expose_function("pyPoll", drain)
    state = {"width": WIDTHS[0]}
    page.route("http://widget.test/", lambda route: route.fulfill(
        content_type="text/html", body=HOST % (state["width"], HEIGHT)))
    page.route("http://widget.test/widget.js", lambda route: route.fulfill(
        content_type="text/javascript", body=Path(BUNDLE).read_text(encoding="utf-8")))
    page.goto("http://widget.test/")
    page.wait_for_function("() => { const f = document.querySelector('iframe.motioncurves-editor');"
                           " const w = f && f.contentWindow; return !!(w && w.mcEditor && w.mcEditor.ready"
                           " && w.__mcPreview && w.__mcPreview.ready); }", timeout=30000)
    frame = next(f for f in page.frames if f != page.main_frame)
    doc = Doc(page, frame)
    doc.evaluate("() => window.__mcPreview.show(false)")
    _select_a_key(doc)
    yield page, doc
    page.close()
    w.close()
    errors = [e for e in errors if "GPU stall" not in e]
    assert not errors, errors


@pytest.mark.parametrize("width", WIDTHS)
def test_the_widget_is_usable_in_an_output_of_this_width(widget_page: Any, width: int) -> None:
    page, doc = widget_page
    page.evaluate("(w) => { document.getElementById('out').style.width = `${w}px`; }", width)
    doc.wait_for_function("(w) => document.body.clientWidth === w", arg=width)
    assert page.evaluate("() => innerWidth") == 1600  # the window is wider: the editor's own width counts
    for preview in (False, True):
        doc.evaluate("(v) => window.__mcPreview.show(v)", preview)
        doc.wait_for_function("(v) => document.getElementById('app').classList.contains('with-preview') === v", preview)
        check_usable(doc, width, preview, _shots(page, "widget-"))


HELP = """() => { const d = document.querySelector('#help .dialog'), b = d.getBoundingClientRect();
  const rows = [...d.querySelectorAll('.help-row')];
  const out = rows.filter((r) => { const q = r.getBoundingClientRect();
    return q.left < b.left - 0.5 || q.right > b.right + 0.5; });
  const over = (a, q) => q.left < a.right - 0.5 && a.left < q.right - 0.5
    && q.top < a.bottom - 0.5 && a.top < q.bottom - 0.5;
  const overlapping = rows.filter((r) => { const w = r.querySelector('.what').getBoundingClientRect();
    return [...r.querySelectorAll('kbd')].some((k) => over(w, k.getBoundingClientRect())); });
  return { l: b.left, r: b.right, t: b.top, bottom: b.bottom, scroll: d.scrollWidth, client: d.clientWidth,
           out: out.length, overlapping: overlapping.map((r) => r.textContent.slice(0, 40)) }; }"""


@pytest.mark.parametrize("width", [265, 441])
def test_the_shortcuts_help_reads_whole_in_a_narrow_editor(server_page: Any, width: int) -> None:
    """The help (?, or Help in the More row) in a narrow editor: inside it, nothing to scroll
    sideways, no key drawn over what it does (two columns at 265 px pushed the keys out of it)."""
    ed = server_page
    ed.js("() => window.__mcPreview.show(false)")
    ed.page.set_viewport_size({"width": width, "height": HEIGHT})
    ed.wait("(w) => document.body.clientWidth === w", width)
    ed.page.locator("#canvas").focus()
    ed.page.keyboard.press("?")
    ed.wait("() => !document.getElementById('help').hidden")
    h = ed.js(HELP)
    try:
        assert h["l"] >= 0 and h["r"] <= width and h["t"] >= 0 and h["bottom"] <= HEIGHT, h
        assert h["scroll"] <= h["client"] and h["out"] == 0 and not h["overlapping"], h
    finally:
        ed.page.keyboard.press("Escape")
        ed.wait("() => document.getElementById('help').hidden")


def test_the_more_row_closes_when_the_editor_changes_width(server_page: Any) -> None:
    """What the More row holds depends on the width: a new width closes it (it stayed open, over the
    graph, with a row for nothing, once the editor was wide enough for the whole toolbar)."""
    ed = server_page
    ed.page.set_viewport_size({"width": 600, "height": HEIGHT})
    ed.wait("() => document.body.clientWidth === 600")
    ed.page.click("#btn-more")
    ed.wait("() => document.getElementById('toolbar').classList.contains('open')")
    ed.page.set_viewport_size({"width": 1600, "height": HEIGHT})
    ed.wait("() => document.body.clientWidth === 1600"
            " && !document.getElementById('toolbar').classList.contains('open')")
    assert ed.js("() => document.getElementById('toolbar').getBoundingClientRect().height") <= 38.5
