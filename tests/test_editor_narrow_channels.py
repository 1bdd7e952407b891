"""The channel list in narrow windows (953 px, a notebook output of 600 px), in real headless Chromium.

Every channel's name keeps a readable width beside its swatch, value and flags (too long a name is
cut with an ellipsis; its element's title carries the full name).

Skipped when Playwright or /usr/bin/chromium is missing (tests/editor_support.py).
"""

from __future__ import annotations

from typing import Any

import pytest

NAMES = """() => [...document.querySelectorAll("#channel-list .row .name")].map((n) => ({
  text: n.textContent, title: n.title, w: n.getBoundingClientRect().width,
  row: n.parentElement.getBoundingClientRect().right, right: n.getBoundingClientRect().right,
  list: document.getElementById("channel-list").getBoundingClientRect().right,
  channel: n.parentElement.classList.contains("channel"), name: n.parentElement.dataset.name || null }))"""


@pytest.mark.parametrize("width", [953, 600])
@pytest.mark.parametrize("example", ["bouncing_ball.json", "walk_cycle.json"])
def test_channel_names_keep_a_readable_width_in_narrow_windows(open_editor: Any, example: str, width: int) -> None:
    ed = open_editor(example)
    ed.page.set_viewport_size({"width": width, "height": 700})
    ed.wait(f"() => window.innerWidth === {width}")
    ed.idle()
    names = ed.js(NAMES)
    channels = [n for n in names if n["channel"]]
    assert len(channels) == len(ed.js("() => window.mcEditor.channels()")) > 0
    for n in names:
        assert n["w"] > 30, (width, n)
        assert n["right"] <= n["list"] + 0.5, (width, n)  # inside the list, not cut off by it
    for n in channels:
        assert n["title"].startswith(n["name"]), n
    # a hovered row shows all of its flags inside the list, its name still readable
    first = channels[0]["name"]
    ed.page.hover(f'#channel-list .row.channel[data-name="{first}"] .name')
    got = ed.js("""(n) => { const row = document.querySelector(`#channel-list .row.channel[data-name="${n}"]`);
      const list = document.getElementById("channel-list").getBoundingClientRect().right;
      return { name: row.querySelector(".name").getBoundingClientRect().width, list,
               flags: [...row.querySelectorAll(".flag")].map((f) => f.getBoundingClientRect().right) }; }""", first)
    assert got["name"] > 30 and len(got["flags"]) == 3, got
    assert all(0 < r <= got["list"] + 0.5 for r in got["flags"]), got
