"""An edit the model refuses is told from the moved key's side in the status bar: ball.ty key 6
(t=50) moved by G X 10 Enter would pass key 7 (t=54); the keys and the file stay as they were."""

from __future__ import annotations

from typing import Any

import motioncurves as mc


def test_g_x_10_past_a_neighbour_says_which_key_would_pass_which(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    before = ed.path.read_bytes()
    assert [k.t for k in mc.load(ed.path)["ball.ty"].keys][6:8] == [50.0, 54.0]
    ed.js("() => { const a = window.mcEditor.app; a.clearSelection(); a.selectKey('ball.ty', 6, 'add'); }")
    ed.idle()
    assert ed.js("() => window.mcEditor.selection()") == {"ball.ty": [6]}
    page.mouse.move(600, 400)
    page.keyboard.press("g")
    page.keyboard.press("x")
    page.keyboard.type("10")
    page.keyboard.press("Enter")
    ed.wait("() => document.getElementById('status-msg').textContent.includes('would pass')")
    ed.idle()
    status = page.inner_text("#status-msg")
    assert "key 6 (t=50 \u2192 60) would pass key 7 (t=54), which is not selected" in status, status
    assert "keys cannot pass their unselected neighbours" in status, status
    assert ed.js("() => window.mcEditor.keys('ball.ty')[6].t") == 50
    assert ed.path.read_bytes() == before
