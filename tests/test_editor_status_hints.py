"""The status bar after a modal transform, in real headless Chromium.

While G/S/R runs, the status bar shows what it does and how to confirm or cancel it; once it is
confirmed or cancelled, that hint must go (a new user reads it as a transform still running).

Skipped when Playwright or /usr/bin/chromium is missing (tests/editor_support.py).
"""

from __future__ import annotations

from typing import Any

STATUS = "() => document.getElementById('status-msg').textContent"


def _select(ed: Any, name: str, idx: list[int]) -> None:
    ed.js("([n, idx]) => { const a = window.mcEditor.app; a.clearSelection(); "
          "for (const i of idx) a.selectKey(n, i, 'add'); }", [name, idx])


def test_the_transform_hint_leaves_the_status_bar_on_confirm_and_cancel(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    ed.set_view(-5.0, 10.0, 2.5, 100.0)
    ed.idle()
    _select(ed, "ball.ty", [2, 3])
    page.mouse.move(500, 400)
    page.focus("#canvas")
    commits = 0
    # G 1 Enter, R 30 Enter, S Y 2 Enter (values only: the keys keep their frames)
    for keys, typed, label in ((["g"], "1", "Move"), (["r"], "30", "Rotate handles"), (["s", "y"], "2", "Scale")):
        for key in keys:
            page.keyboard.press(key)
        page.keyboard.type(typed)
        running = ed.js(STATUS)
        assert running.startswith(label) and "to confirm" in running, running
        page.keyboard.press("Enter")
        ed.idle()
        commits += 1
        ed.wait(f"() => window.mcEditor.log().length === {commits}")
        done = ed.js(STATUS)
        assert done.startswith(label) and "done" in done, done
        assert "confirm" not in done and "typed" not in done and "constrain" not in done, done

    for key, label in (("g", "Move"), ("r", "Rotate handles")):
        page.keyboard.press(key)
        page.mouse.move(540, 380, steps=3)
        assert "to confirm" in ed.js(STATUS)
        page.keyboard.press("Escape")
        ed.idle()
        cancelled = ed.js(STATUS)
        assert cancelled.startswith(label) and "cancelled" in cancelled and "confirm" not in cancelled, cancelled
    assert len(ed.log()) == commits


READOUT = "() => document.getElementById('status-cursor').textContent"


def test_the_cursor_readout_follows_the_pointer_and_clears_when_it_leaves_the_graph(open_editor: Any) -> None:
    """The status bar's "frame F  value V" is the point under the pointer in the graph: it follows
    each move, and is cleared when the pointer leaves the graph (it kept the last position's
    numbers after the mouse left, read as the current frame's value)."""
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    box = ed.js("() => { const r = window.mcEditor.app.canvas.getBoundingClientRect(); "
                "return [r.left, r.top, r.width, r.height]; }")
    left, top, width, height = box

    def expected(px: float, py: float) -> list[float]:
        return ed.js("([x, y]) => { const a = window.mcEditor.app, r = a.canvas.getBoundingClientRect(); "
                     "return [a.view.xf(x - r.left), a.view.yv(y - r.top)]; }", [px, py])

    def shown() -> tuple[float, float]:
        words = ed.js(READOUT).split()
        assert words[0] == "frame" and words[2] == "value", words
        return float(words[1]), float(words[3])

    for fx, fy in ((0.3, 0.4), (0.7, 0.6)):
        px, py = left + fx * width, top + fy * height
        page.mouse.move(px, py)
        f, v = expected(px, py)
        ed.wait("([f]) => { const t = document.getElementById('status-cursor').textContent.split(/\\s+/); "
                "return t[0] === 'frame' && t[1] === f; }", [f"{f:.1f}"])
        sf, sv = shown()
        assert abs(sf - f) <= 0.05 + 1e-9
        assert abs(sv - v) <= 1e-3 * max(1.0, abs(v)), (sv, v)
    # out of the graph (to the channel list, left of it): the readout goes
    page.mouse.move(max(2.0, left - 40), top + 0.5 * height)
    ed.wait(f"() => ({READOUT})() === ''", timeout=10.0)
    # back in: it shows the point again
    px, py = left + 0.5 * width, top + 0.5 * height
    page.mouse.move(px, py)
    ed.wait(f"() => ({READOUT})().startsWith('frame ')")
