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
