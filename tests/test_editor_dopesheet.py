"""The dope sheet in real Chromium: Ctrl+Tab and the split, rows per channel and group, the shared
selection (click, Shift+click, group keys, box), moving keys in time by drag and G, S about the
playhead, Shift+D, delete, copy and paste; each edit gives the same saved keys as the matching
motioncurves.edit call, and moving or scaling every key gives what `motioncurves retime` writes."""

from __future__ import annotations

import contextlib
import io
from pathlib import Path
from typing import Any

import numpy as np
from editor_support import EXAMPLES, assert_model_matches

import motioncurves as mc
from motioncurves import edit as mc_edit
from motioncurves import format as fmt


def _sel(ed: Any) -> dict[str, list[int]]:
    return ed.js("() => window.mcEditor.selection()")


def _retime(src: Path, dst: Path, *args: str) -> mc.Clip:
    from motioncurves.cli import main

    with contextlib.redirect_stderr(io.StringIO()):
        assert main(["retime", str(src), str(dst), *args]) == 0
    return mc.load(dst)


def test_views_selection_and_time_edits_in_the_dope_sheet(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    original = mc.load(ed.path)
    # Ctrl+Tab switches the graph and the dope sheet; the split shows both
    page.mouse.move(600, 400)
    page.keyboard.press("Control+Tab")
    assert ed.js("() => document.getElementById('views').dataset.layout") == "dope"
    page.keyboard.press("Control+Tab")
    assert ed.js("() => document.getElementById('views').dataset.layout") == "graph"
    page.click("#lay-split")
    sizes = ed.js("() => ['canvas', 'dope-canvas'].map((id) => document.getElementById(id).clientHeight)")
    assert min(sizes) > 150, sizes
    ed.js("() => { const v = window.mcEditor.app.view; "
          "window.mcEditor.setView({fx0: -25, sx: 12, vy0: v.vy0, sy: v.sy}); }")
    ed.idle()
    rows = ed.js("() => window.mcEditor.dope.rows.map((r) => [r.kind, r.label])")
    assert rows == [["summary", "Summary"], ["group", "ball"], ["channel", "tx"], ["channel", "ty"], ["channel", "sy"]]

    # click, Shift+click: the graph's selection
    x, y = ed.pos("dopeKeyPos", "ball.ty", 2)
    page.mouse.click(x, y)
    assert _sel(ed) == {"ball.ty": [2]}
    x, y = ed.pos("dopeKeyPos", "ball.ty", 3)
    page.keyboard.down("Shift")
    page.mouse.click(x, y)
    page.keyboard.up("Shift")
    assert _sel(ed) == {"ball.ty": [2, 3]}
    # a group row's key selects its channels' keys at that time (ty and sy have keys at frame 12)
    x, y = ed.pos("dopeRowPos", "ball", 12)
    page.mouse.click(x, y)
    assert _sel(ed) == {"ball.ty": [1], "ball.sy": [1]}
    # box select over the ty and sy rows, frames 28..40
    _, ay = ed.pos("dopeKeyPos", "ball.ty", 3)
    _, by = ed.pos("dopeKeyPos", "ball.sy", 4)
    ax, _ = ed.pos("framePos", 31)
    bx, _ = ed.pos("framePos", 40)
    f = ed.js("() => window.mcEditor.app.view.sx")
    page.mouse.move(ax, ay - 8)
    page.mouse.down()
    page.mouse.move(bx, by + 8, steps=5)
    page.mouse.up()
    assert _sel(ed) == {"ball.ty": [3, 4], "ball.sy": [4, 5]}, _sel(ed)
    ed.shot("dopesheet-split")

    clip = original
    commits = 0
    # a drag moves them in time only, snapped to frames
    x, y = ed.pos("dopeKeyPos", "ball.ty", 3)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 1.2 * f, y - 30, steps=3)
    page.mouse.move(x + 2.2 * f, y - 40, steps=3)
    page.mouse.up()
    ed.idle()
    commits += 1
    e = ed.log()[-1]["edit"]
    assert e["type"] == "move" and {n: (m["dt"], m["dv"]) for n, m in e["channels"].items()} == {
        "ball.ty": (2, 0), "ball.sy": (2, 0)}
    for n, idx in (("ball.ty", [3, 4]), ("ball.sy", [4, 5])):
        clip = clip.with_channel(n, mc_edit.move_keys(clip[n], idx, 2.0, 0.0))
    # G 1 Enter (the pointer over the dope sheet: time only, Y is ignored)
    page.mouse.move(x, y + 20)
    page.keyboard.press("g")
    page.keyboard.press("y")
    page.keyboard.type("1")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    e = ed.log()[-1]["edit"]
    assert {n: (m["dt"], m["dv"]) for n, m in e["channels"].items()} == {"ball.ty": (1, 0), "ball.sy": (1, 0)}
    for n, idx in (("ball.ty", [3, 4]), ("ball.sy", [4, 5])):
        clip = clip.with_channel(n, mc_edit.move_keys(clip[n], idx, 1.0, 0.0))
    # S 0.5 Enter: times scaled about the playhead
    ed.js("() => window.mcEditor.app.setPlayhead(30)")
    page.keyboard.press("s")
    page.keyboard.type("0.5")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    e = ed.log()[-1]["edit"]
    assert (e["type"], e["time_scale"], e["value_scale"], e["time_pivot"]) == ("scale", 0.5, 1, 30)
    for n, idx in (("ball.ty", [3, 4]), ("ball.sy", [4, 5])):
        clip = clip.with_channel(n, mc_edit.scale_keys(clip[n], idx, time_scale=0.5, time_pivot=30.0,
                                                       value_pivot=e["value_pivot"][n]))
    # Shift+D 3 Enter: copies of ty's key at frame 22, three frames later
    x, y = ed.pos("dopeKeyPos", "ball.ty", 2)
    page.mouse.click(x, y)
    page.keyboard.press("Shift+D")
    page.keyboard.type("3")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    assert ed.log()[-1]["edit"]["dt"] == 3
    clip = clip.with_channel("ball.ty", mc_edit.duplicate_keys(clip["ball.ty"], [2], 3.0))
    # copy, paste at the playhead, delete
    page.keyboard.press("Control+c")
    ed.js("() => window.mcEditor.app.setPlayhead(42)")
    page.mouse.move(x, y + 60)
    page.keyboard.press("Control+v")
    ed.idle()
    commits += 1
    assert ed.log()[-1]["edit"]["type"] == "paste"
    sel = _sel(ed)
    assert list(sel) == ["ball.ty"] and ed.js("(i) => window.mcEditor.keys('ball.ty')[i].t", sel["ball.ty"][0]) == 42
    key = clip["ball.ty"].keys[3]  # the copy at frame 25, the active key
    clip = clip.with_channel("ball.ty", clip["ball.ty"].with_keys(
        sorted([k for k in clip["ball.ty"].keys if k.t != 42] + [key.replace(t=42.0)], key=lambda k: k.t)))
    page.keyboard.press("x")
    ed.idle()
    commits += 1
    idx = [i for i, k in enumerate(clip["ball.ty"].keys) if k.t == 42]
    clip = clip.with_channel("ball.ty", mc_edit.delete_keys(clip["ball.ty"], idx, refit=False)[0])
    ed.shot("dopesheet-edited")

    assert_model_matches(ed, clip, np.linspace(-10, 70, 321))
    page.keyboard.press("Control+s")
    ed.idle()
    assert fmt.clip_to_dict(mc.load(ed.path)) == fmt.clip_to_dict(clip)
    assert len(ed.log()) == commits
    for _ in range(commits):  # one undo step each
        page.keyboard.press("Control+z")
        ed.idle()
    assert_model_matches(ed, original, np.linspace(-10, 70, 321))
    assert not ed.js("() => window.mcEditor.state().can_undo")


def test_moving_and_scaling_every_key_is_motioncurves_retime(open_editor: Any, tmp_path: Path) -> None:
    ed = open_editor("walk_cycle.json")
    page = ed.page
    before = tmp_path / "before.json"
    before.write_bytes(ed.path.read_bytes())
    ed.js("() => window.mcEditor.setLayout('dope')")
    ed.idle()
    page.mouse.move(700, 300)
    page.keyboard.press("a")
    ed.js("() => window.mcEditor.app.setPlayhead(8)")
    page.keyboard.press("s")
    page.keyboard.type("2")
    page.keyboard.press("Enter")
    ed.idle()
    page.keyboard.press("g")
    page.keyboard.type("5")
    page.keyboard.press("Enter")
    ed.idle()
    page.keyboard.press("Control+s")
    ed.idle()
    scaled = _retime(before, tmp_path / "scaled.json", "--scale", "2", "--pivot", "8")
    want = _retime(tmp_path / "scaled.json", tmp_path / "moved.json", "--offset", "5")
    assert fmt.clip_to_dict(mc.load(ed.path)) == fmt.clip_to_dict(want)
    assert fmt.clip_to_dict(scaled) != fmt.clip_to_dict(want)
    ed.shot("dopesheet")


def test_holds_are_where_the_channel_keeps_its_value(open_editor: Any, tmp_path: Path) -> None:
    """The dope sheet's hold bars, for every example: a bar between keys i and i+1 exactly where
    the engine's curve is constant on [t_i, t_i+1) (64 points of the segment and its left limit)."""
    clips = {p.name: mc.load(p) for p in sorted(EXAMPLES.glob("*.json"))}
    merged = {f"{stem}.{n}": ch for stem, c in ((k.removesuffix(".json"), v) for k, v in clips.items())
              for n, ch in c.channels.items() if isinstance(ch, mc.Curve)}
    mc.Clip(merged).save(tmp_path / "all.json")
    ed = open_editor("all.json")
    got = ed.js("() => Object.fromEntries(window.mcEditor.channels().map((n) => { "
                "const ch = window.mcEditor.app.channel(n); "
                "return [n, ch.kind === 'keys' ? Array.from(window.mcEditor.dope.holds(ch)) : null]; }))")
    count = 0
    for name, ch in merged.items():
        t = ch.times
        want = []
        for a, b in zip(t[:-1], t[1:], strict=True):
            v = np.asarray(ch(np.append(np.linspace(a, b, 65)[:-1], b - 1e-9 * (b - a))))  # [a, b)
            want.append(int(np.all(v == v[0])))
        assert got[name] == want, name
        count += sum(want)
    assert count >= 3
