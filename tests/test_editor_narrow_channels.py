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


FILTER = """() => { const f = document.getElementById("filter"), s = getComputedStyle(f);
  const ctx = document.createElement("canvas").getContext("2d");
  const ps = getComputedStyle(f, "::placeholder");
  ctx.font = `${ps.fontStyle} ${ps.fontWeight} ${ps.fontSize} ${ps.fontFamily}`;
  const box = f.getBoundingClientRect(), list = document.getElementById("channels").getBoundingClientRect();
  const add = document.getElementById("btn-add-channel").getBoundingClientRect();
  return { placeholder: f.placeholder, label: f.getAttribute("aria-label"), text: ctx.measureText(f.placeholder).width,
           room: f.clientWidth - parseFloat(s.paddingLeft) - parseFloat(s.paddingRight),
           left: box.left, right: box.right, width: box.width, list_left: list.left, list_right: list.right,
           add_right: add.right, add_width: add.width }; }"""


@pytest.mark.parametrize("width", [1400, 953, 600, 480])
def test_the_channel_filter_shows_its_whole_placeholder_in_narrow_windows(open_editor: Any, width: int) -> None:
    """The filter box above the channel list says what it is in full at every width (it read
    "Filter chann" in a 600 px notebook output): its placeholder fits the room the box leaves
    for text, the box keeps a width to type in, and it and the add button stay inside the list."""
    ed = open_editor("walk_cycle.json")
    ed.page.set_viewport_size({"width": width, "height": 700})
    ed.wait(f"() => window.innerWidth === {width}")
    ed.idle()
    f = ed.js(FILTER)
    assert f["placeholder"] and f["text"] <= f["room"], (width, f)  # the placeholder is not cut
    assert f["label"] == "Filter channels", f  # (what a screen reader says, and the title)
    assert f["width"] >= 60, (width, f)
    assert f["list_left"] <= f["left"] and f["add_right"] <= f["list_right"] + 0.5 and f["add_width"] > 10, (width, f)
    # it still filters: what is typed shows the matching channels only
    ed.page.fill("#filter", "hips")
    ed.wait("() => { const rows = [...document.querySelectorAll('#channel-list .row.channel')];"
            " return rows.length > 0 && rows.every((r) => r.dataset.name.includes('hips')); }")
