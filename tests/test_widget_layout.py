"""The editor's page in narrow windows (the widget's frame beside JupyterLab's file browser, at
1200 px and 953 px, and a 600 px output): every toolbar button lies inside the window and is the
element the mouse reaches at its centre (on the toolbar's line, or in its More row), Help opens
with a click, and the graph keeps most of the width, with and without the 3-D preview. The
widget's frame is this very page (static/index.html's body and style sheets,
tests/test_js_bundle.py), so the server's page in a window of that size is tested.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from editor_support import SHOTS, Editor, browser  # noqa: F401 - the browser fixture

import motioncurves as mc

EXAMPLES = Path(mc.__file__).parent / "examples"

REACHABLE = """() => [...document.querySelectorAll('#toolbar button')].filter((b) => b.offsetParent !== null)
  .map((b) => { const r = b.getBoundingClientRect(); const x = r.left + r.width / 2, y = r.top + r.height / 2;
    const hit = document.elementFromPoint(x, y);
    return { id: b.id, left: r.left, right: r.right, top: r.top, bottom: r.bottom,
             reached: !!hit && hit.closest('button') === b }; })"""
SIZES = """() => { const r = (id) => document.getElementById(id).getBoundingClientRect();
  return { graph: r('canvas').width, graphH: r('canvas').height, preview: r('preview').width,
           previewH: r('preview').height, w: innerWidth, h: innerHeight }; }"""


def test_narrow_windows_keep_every_toolbar_button_reachable_and_the_graph_wide(
        browser: Any, tmp_path: Path) -> None:  # noqa: F811
    path = tmp_path / "ball.json"
    path.write_bytes((EXAMPLES / "bouncing_ball.json").read_bytes())
    ed = Editor(browser, path)
    try:
        for width in (1200, 953, 600):
            _check(ed, width)
        assert not ed.errors, ed.errors
    finally:
        ed.close()


def _check(ed: Editor, width: int) -> None:
    """The page at ``width`` px by 560 (the widget's default height), with and without the 3-D view."""
    ed.page.set_viewport_size({"width": width, "height": 560})  # the widget's default height
    ed.js("() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))")
    # the preview module mounts after the page's first paint: a show() before it was a no-op
    # (CI of a59712c: the 1200 px page measured with no 3-D view, preview 0 px wide)
    ed.wait("() => !!window.__mcPreview")
    for preview in (False, True):
        ed.js("(v) => window.__mcPreview.show(v)", preview)
        ed.wait("(v) => window.__mcPreview.visible === v && "
                "(document.getElementById('preview').getBoundingClientRect().width > 0) === v", preview)
        ed.js("() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))")
        if SHOTS:
            ed.shot(f"narrow-{width}{'-preview' if preview else ''}")
        buttons = ed.js(REACHABLE)
        ids = {b["id"] for b in buttons}
        assert {"btn-save", "btn-help", "btn-undo"} <= ids, ids
        for b in buttons:
            assert b["left"] >= 0 and b["right"] <= width and b["top"] >= 0 and b["bottom"] <= 560, b
            assert b["reached"], b  # nothing covers it
        # what the toolbar's one line has no room for is in its More row (narrow.css)
        missing = {"tg-preview", "btn-play", "btn-interp"} - ids
        if missing:
            assert "btn-more" in ids, ids
            ed.page.click("#btn-more")
            ed.wait("() => document.getElementById('toolbar').classList.contains('open')")
            more = ed.js(REACHABLE)
            assert missing <= {b["id"] for b in more}, more
            for b in more:
                assert b["left"] >= 0 and b["right"] <= width and b["top"] >= 0 and b["bottom"] <= 560, b
                assert b["reached"], b
            ed.page.keyboard.press("Escape")
            ed.wait("() => !document.getElementById('toolbar').classList.contains('open')")
        s = ed.js(SIZES)
        # (953 px: 173 px before the narrow layout; 1200 px with the 3-D view: 180 px)
        assert s["graph"] >= (0.6 if width <= 1100 or preview else 0.5) * width, s
        assert s["graphH"] >= 200, s
        if preview:
            assert s["previewH"] >= 150 and s["preview"] >= 0.3 * width, s  # beside the key panel
    # a real click on Help (the last button of the toolbar) opens it
    ed.js("() => window.__mcPreview && window.__mcPreview.show(false)")
    box = ed.page.locator("#btn-help").bounding_box()
    ed.page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    ed.wait("() => !document.getElementById('help').hidden")
    ed.page.keyboard.press("Escape")
    ed.wait("() => document.getElementById('help').hidden")
