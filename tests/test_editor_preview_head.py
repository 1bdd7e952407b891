"""The 3-D preview's header at narrow sizes (a notebook output, a small window): its buttons, the
close "x" last, stay inside the preview and cover nothing of the key panel beside it (the trial
saw the "x" over the panel's "ACTIVE KEY"), and a click on the "x" hides the preview."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from editor_support import EXAMPLES, Editor

_BOXES = """() => { const r = (e) => { const b = e.getBoundingClientRect();
    return {l: b.left, r: b.right, t: b.top, b: b.bottom}; };
  const pv = document.getElementById('preview'), props = document.getElementById('props');
  const buttons = [...pv.querySelectorAll('.pv-head button')].filter((b) => b.getClientRects().length).map((b) => {
    const q = r(b), hit = document.elementFromPoint((q.l + q.r) / 2, (q.t + q.b) / 2);
    return {cls: b.className, ...q, reached: !!hit && b.contains(hit)}; });
  const heads = [...props.querySelectorAll('*')].filter((e) => e.children.length === 0 && e.textContent.trim())
    .slice(0, 4).map((e) => ({text: e.textContent.trim(), ...r(e)}));
  return {pv: r(pv), props: r(props), buttons, heads}; }"""


@pytest.mark.parametrize("width,height", [(953, 700), (800, 600), (500, 600)])
def test_the_preview_header_stays_inside_the_preview(browser: Any, tmp_path: Path, width: int,
                                                    height: int) -> None:
    path = tmp_path / "bouncing_ball.json"
    path.write_bytes((EXAMPLES / "bouncing_ball.json").read_bytes())
    ed = Editor(browser, path, preview=True)
    try:
        ed.page.set_viewport_size({"width": width, "height": height})
        ed.wait("() => !!(window.__mcPreview && window.__mcPreview.ready)")
        ed.wait("(w) => innerWidth === w && !document.getElementById('preview').hidden", width)
        ed.js("() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))")
        s = ed.js(_BOXES)
        assert s["buttons"] and any("pv-close" in b["cls"] for b in s["buttons"]), s
        for b in s["buttons"]:
            assert s["pv"]["l"] <= b["l"] and b["r"] <= s["pv"]["r"] + 0.5, (b, s["pv"])
            assert b["reached"], b
            for h in s["heads"]:  # the key panel's first texts: no button over them
                over = b["l"] < h["r"] and h["l"] < b["r"] and b["t"] < h["b"] and h["t"] < b["b"]
                assert not over, (b, h)
        close = next(b for b in s["buttons"] if "pv-close" in b["cls"])
        ed.page.mouse.click((close["l"] + close["r"]) / 2, (close["t"] + close["b"]) / 2)
        ed.wait("() => document.getElementById('preview').hidden")
        assert not ed.errors, ed.errors
    finally:
        ed.close()
