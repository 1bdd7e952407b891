"""The editor's first view and a plain click on a selected key, in real headless Chromium.

A file opens framed whole even though the 3-D view opens beside the graph after the first frame
(the graph shrinks; while the user has not moved the view, it is fitted again), and Home frames
the whole clip at the graph's current size at once. A plain click on a key of a selection selects
only that key (Blender, Maya); a drag starting on it still moves the whole selection.

Skipped when Playwright or /usr/bin/chromium is missing (tests/editor_support.py).
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pytest
from editor_support import EXAMPLES, Editor

import motioncurves as mc

RIGHT_MARGIN = 24  # View.fit's right margin (CSS px): the clip's last frame sits there


class PreviewEditor(Editor):
    """A page opened with the 3-D preview, ready as soon as the graph's first frame is drawn."""

    def open(self) -> None:
        self.page.goto(self.url)
        self.wait("() => !!(window.mcEditor && window.mcEditor.ready)")


FRAMED = """(f1) => {
  const r = document.getElementById("canvas").getBoundingClientRect();
  return { right: window.mcEditor.framePos(f1).x - r.left, w: Math.floor(r.width) };
}"""


@pytest.fixture
def ball(browser: Any, tmp_path: Path) -> Any:
    dst = tmp_path / "bouncing_ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", dst)
    eds: list[Editor] = []

    def open_(preview: bool) -> Editor:
        ed = PreviewEditor(browser, dst, preview=preview) if preview else Editor(browser, dst)
        eds.append(ed)
        return ed

    yield open_
    for ed in eds:
        ed.close()
        errors = [e for e in ed.errors if "GPU stall" not in e]
        assert not errors, errors


def test_the_first_view_is_refitted_when_the_3d_view_takes_room(ball: Any) -> None:
    ed = ball(True)
    f0, f1 = mc.load(ed.path).time_range
    ed.wait("() => window.__mcPreview?.ready && !document.getElementById('preview').hidden")
    # the graph lost room to the 3-D view: the whole clip is framed at the graph's new width
    fitted = f"Math.abs(r.right - (r.w - {RIGHT_MARGIN})) < 1.5"
    ed.wait(f"() => {{ const r = ({FRAMED})({f1}); return r.w < 1000 && {fitted}; }}", timeout=10)
    ed.idle()
    got = ed.js(FRAMED, f1)
    assert got["right"] == pytest.approx(got["w"] - RIGHT_MARGIN, abs=1.5)
    left = "document.getElementById('canvas').getBoundingClientRect().left"
    x0 = ed.js(f"(f) => window.mcEditor.framePos(f).x - {left}", f0)
    assert 0 < x0 < got["right"]

    # once the user moved the view, a resize keeps it; Home frames the clip again at once
    ed.set_view(-40.0, 3.0, 2.0, 100.0)
    ed.page.set_viewport_size({"width": 1300, "height": 800})
    ed.wait("() => document.getElementById('canvas').getBoundingClientRect().width < 560")
    ed.idle()
    assert ed.js("() => window.mcEditor.view()")["fx0"] == -40.0
    ed.page.focus("#canvas")
    ed.page.keyboard.press("Home")
    got = ed.js(FRAMED, f1)
    assert got["right"] == pytest.approx(got["w"] - RIGHT_MARGIN, abs=1.5)


def test_the_graph_keeps_its_size_and_view_when_the_3d_view_arrives(ball: Any) -> None:
    # the page lays out the 3-D view's space from the first frame: three.js arriving later
    # changes neither the graph's size nor what it shows (a first click lands where it aimed)
    ed = ball(True)
    at_ready = ed.js("""() => ({ w: document.getElementById("canvas").getBoundingClientRect().width,
      view: window.mcEditor.view(), preview: !!window.__mcPreview })""")
    ed.wait("() => window.__mcPreview?.ready && !document.getElementById('preview').hidden")
    ed.idle()
    ed.js("() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)))")
    ed.idle()
    after = ed.js("""() => ({ w: document.getElementById("canvas").getBoundingClientRect().width,
      view: window.mcEditor.view() })""")
    assert after["w"] < 1000  # the 3-D view took its room
    assert at_ready["w"] == after["w"]
    assert at_ready["view"] == after["view"]


def test_home_right_after_open_frames_the_clip_at_the_current_size(ball: Any) -> None:
    ed = ball(True)
    f1 = mc.load(ed.path).time_range[1]
    # the width changes in the same task as the key press: Home measures the graph itself
    got = ed.js("""(f1) => {
      window.mcEditor.setView({ fx0: -40, sx: 3, vy0: 2, sy: 100 });
      document.getElementById("app").style.width = "1200px";  // the 3-D view keeps its width
      const c = document.getElementById("canvas");
      c.focus();
      c.dispatchEvent(new KeyboardEvent("keydown", { key: "Home", code: "Home", bubbles: true }));
      const r = c.parentElement.getBoundingClientRect();
      return { right: window.mcEditor.framePos(f1).x - c.getBoundingClientRect().left, w: Math.floor(r.width) };
    }""", f1)
    assert got["right"] == pytest.approx(got["w"] - RIGHT_MARGIN, abs=1.5)


def test_a_plain_click_on_a_selected_key_selects_only_it_a_drag_moves_all(ball: Any) -> None:
    ed = ball(False)
    page = ed.page
    ed.set_view(-5.0, 10.0, 2.5, 100.0)
    ed.idle()
    page.focus("#canvas")
    page.keyboard.press("a")
    everything = ed.js("() => window.mcEditor.selection()")
    assert len(everything["ball.ty"]) > 3

    # a drag that starts on a selected key moves the whole selection
    x, y = ed.pos("keyPos", "ball.ty", 2)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 10, y, steps=4)
    page.mouse.move(x + 20, y, steps=4)
    page.mouse.up()
    ed.idle()
    (entry,) = ed.log()
    assert set(entry["edit"]["channels"]) == set(everything)
    assert {k: v["idx"] for k, v in entry["edit"]["channels"].items()} == everything
    assert ed.js("() => window.mcEditor.selection()") == everything

    # a plain click (no drag) on a selected key leaves it the only selected key, and moves nothing
    x, y = ed.pos("keyPos", "ball.ty", 4)
    page.mouse.click(x, y)
    ed.idle()
    assert ed.js("() => window.mcEditor.selection()") == {"ball.ty": [4]}
    assert len(ed.log()) == 1

    # Shift+click still toggles
    x, y = ed.pos("keyPos", "ball.ty", 1)
    page.keyboard.down("Shift")
    page.mouse.click(x, y)
    ed.idle()
    assert ed.js("() => window.mcEditor.selection()") == {"ball.ty": [1, 4]}
    page.mouse.click(x, y)
    page.keyboard.up("Shift")
    ed.idle()
    assert ed.js("() => window.mcEditor.selection()") == {"ball.ty": [4]}
