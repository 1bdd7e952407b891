"""Texts of the editor that a new user found cut off, in real headless Chromium, at the widths of
a wide window, a notebook output (1086 px: Notebook 7's), a small window and a narrow output:
the channel panel's Smoothing value ("continuous acceleratio"), the 3-D preview header's title and
description ("channels · m"), and the channel list's flags (its lock icons were clipped).

Skipped when Playwright or /usr/bin/chromium is missing (tests/editor_support.py).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from editor_support import EXAMPLES, Editor

_TEXTS = """() => {
  const ctx = document.createElement('canvas').getContext('2d');
  const fit = (e, text) => { const s = getComputedStyle(e);
    ctx.font = `${s.fontStyle} ${s.fontWeight} ${s.fontSize} ${s.fontFamily}`;
    return { text, need: ctx.measureText(text).width,
             room: e.clientWidth - parseFloat(s.paddingLeft) - parseFloat(s.paddingRight) }; };
  const sel = document.getElementById('ch-smooth');
  const title = document.querySelector('#preview .pv-title'), sub = document.querySelector('#preview .pv-sub');
  const list = document.getElementById('channel-list').getBoundingClientRect();
  const flags = [...document.querySelectorAll('#channel-list .row .flag')].filter((f) => f.getClientRects().length)
    .map((f) => { const b = f.getBoundingClientRect(); return { l: b.left, r: b.right, cls: f.className }; });
  return { smooth: sel ? fit(sel, sel.options[sel.selectedIndex].textContent) : null,
           title: { scroll: title.scrollWidth, client: title.clientWidth, text: title.textContent },
           sub: { text: sub.textContent, title: sub.title, scroll: sub.scrollWidth, client: sub.clientWidth },
           list: { l: list.left, r: list.right }, flags }; }"""

#: room a select keeps for its drop-down arrow (Chromium draws it inside the padding box)
ARROW = 18


@pytest.mark.parametrize("width", [1400, 1086, 953, 600])
def test_field_values_titles_and_flags_are_not_cut(browser: Any, tmp_path: Path, width: int) -> None:
    path = tmp_path / "bouncing_ball.json"
    path.write_bytes((EXAMPLES / "bouncing_ball.json").read_bytes())
    ed = Editor(browser, path, preview=True)
    try:
        ed.page.set_viewport_size({"width": width, "height": 800})
        ed.wait("() => !!(window.__mcPreview && window.__mcPreview.ready)")
        ed.wait("(w) => innerWidth === w && !document.getElementById('preview').hidden", width)
        ed.js("() => window.mcEditor.app.clearSelection()")
        ed.page.click('#channel-list .row.channel[data-name="ball.ty"] .name')
        ed.wait("() => { const s = document.getElementById('ch-smooth');"
                " return !!s && s.getClientRects().length > 0; }")
        ed.js("() => { const s = document.getElementById('ch-smooth'); s.value = 'continuous_acceleration'; }")
        ed.js("() => document.getElementById('ch-smooth').scrollIntoView()")
        s = ed.js(_TEXTS)
        smooth = s["smooth"]
        assert smooth["text"] == "continuous acceleration"
        assert smooth["need"] <= smooth["room"] - ARROW, (width, smooth)  # the value reads whole
        assert s["title"]["scroll"] <= s["title"]["client"], (width, s["title"])  # "3-D preview" whole
        assert s["sub"]["title"] and "m" in s["sub"]["title"], s["sub"]  # the description in full, on hover
        if width >= 1400:
            assert s["sub"]["scroll"] <= s["sub"]["client"], s["sub"]
            assert s["sub"]["text"] == "channels · lengths in m", s["sub"]
        assert s["flags"], s
        for f in s["flags"]:  # every flag shown lies inside the list (none clipped by its edge)
            assert s["list"]["l"] <= f["l"] and f["r"] <= s["list"]["r"] + 0.5, (width, f, s["list"])
        assert not ed.errors, ed.errors
    finally:
        ed.close()
