"""Switching to the dope sheet keeps the graph's time view: every key the graph showed is drawn
right of the dope sheet's channel names (not under them), and a click where the page says a key
is selects that key, at 953 x 700 (a notebook's output) and 1280 x 800, for the page's first view
and for a view the user panned and zoomed; and back in the graph the same keys are in view."""

from __future__ import annotations

from typing import Any

import pytest

NAMES_W = 184  # the dope sheet's channel names column (dopesheet.js NAMES_W)
GUTTER_W = 58  # the graph's value labels band (view.js GUTTER_W)
MARGIN = 6     # a key's mark is drawn this far either side of its time

_KEYS = """() => { const e = window.mcEditor, out = [];
  for (const ch of e.app.byName.values()) {
    if (ch.kind === "keys") for (let i = 0; i < ch.nkeys; i++) out.push([ch.name, i, ch.t(i) * e.app.fpu]);
  }
  return out; }"""


def _graph_frames(ed: Any) -> tuple[float, float]:
    """The frames the graph shows right of its value labels."""
    v = ed.js("(g) => { const v = window.mcEditor.app.view; return [v.xf(g), v.xf(v.w)]; }", GUTTER_W)
    return v[0], v[1]


def _dope_area(ed: Any) -> tuple[float, float, float]:
    r = ed.js("() => { const r = document.getElementById('dope-canvas').getBoundingClientRect();"
              " return [r.left, r.right, r.top]; }")
    return r[0] + NAMES_W, r[1], r[2]


@pytest.mark.parametrize("width,height", [(953, 700), (1280, 800)])
def test_the_dope_sheet_shows_every_key_the_graph_showed(open_editor: Any, width: int, height: int) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    page.set_viewport_size({"width": width, "height": height})
    # the graph has taken the window's new size (its resize framed the clip anew)
    ed.wait("""(w) => innerWidth === w && window.mcEditor.app.view.w
      === Math.floor(document.getElementById('canvas').parentElement.getBoundingClientRect().width)""", width)
    ed.idle()
    for moved in (False, True):
        if moved:  # a view the user chose: frames 10..40 or so, panned and zoomed
            ed.js("() => window.mcEditor.setLayout('graph')")
            ed.idle()
            v = ed.js("() => { const v = window.mcEditor.app.view; return [v.vy0, v.sy, v.w]; }")
            sx = (v[2] - GUTTER_W) / 34.0
            ed.set_view(8.0 - GUTTER_W / sx, sx, v[0], v[1])
            ed.idle()
        f0, f1 = _graph_frames(ed)
        shown = [(n, i, f) for n, i, f in ed.js(_KEYS) if f0 + 1e-6 < f < f1 - 1e-6]
        assert len(shown) >= 6, (f0, f1, shown)
        page.mouse.move(width * 0.6, height * 0.5)
        page.keyboard.press("Control+Tab")
        ed.wait("() => document.getElementById('views').dataset.layout === 'dope'")
        ed.idle()
        left, right, _ = _dope_area(ed)
        for name, i, f in shown:
            x, _ = ed.pos("dopeKeyPos", name, i)
            assert left + MARGIN <= x <= right - MARGIN, (moved, name, i, f, x, left, right)
        # a click on the first key in view selects that key (not the row under the names)
        name, i, _ = min(shown, key=lambda k: k[2])
        name = "ball.ty" if any(n == "ball.ty" and j == i for n, j, _ in shown) else name
        x, y = ed.pos("dopeKeyPos", name, i)
        page.mouse.click(x, y)
        ed.idle()
        assert ed.js("() => window.mcEditor.selection()") == {name: [i]}, (moved, name, i, x)
        # and back in the graph the same keys are in view
        page.keyboard.press("Control+Tab")
        ed.wait("() => document.getElementById('views').dataset.layout === 'graph'")
        ed.idle()
        g0, g1 = _graph_frames(ed)
        assert all(g0 < f < g1 for _, _, f in shown), (moved, g0, g1, f0, f1)
