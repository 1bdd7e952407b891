"""The animator's transforms and keys of issue 16 §4, in real Chromium: every hotkey has its test.

Modal G / S / R / Shift+D with the mouse, X / Y constraints, typed amounts, Enter, Esc and right
click; the right click that cancels a drag while the left button is held; Delete that keeps the
neighbours' modes and the refitting delete; numpad period; Shift / Ctrl + wheel; typed values with
arithmetic for every selected key; Tab out of the fields; Maya's Alt navigation. Each edit is
replayed with motioncurves.edit (or the editor's ops) from the parameters the page sent, and the
saved file must equal the result; undo takes one step per gesture back to the original."""

from __future__ import annotations

from typing import Any

import numpy as np
from editor_support import assert_model_matches

import motioncurves as mc
from motioncurves import edit as mc_edit
from motioncurves import format as fmt
from motioncurves.editor import ops


def _last(ed: Any) -> dict[str, Any]:
    return ed.log()[-1]["edit"]


def _select(ed: Any, name: str, idx: list[int]) -> None:
    ed.js("([n, idx]) => { const a = window.mcEditor.app; a.clearSelection(); "
          "for (const i of idx) a.selectKey(n, i, 'add'); }", [name, idx])


def test_modal_move_scale_rotate_duplicate_with_typed_numbers_and_constraints(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    original = mc.load(ed.path)
    ty = original["ball.ty"]
    ed.set_view(-5.0, 10.0, 2.5, 100.0)
    ed.idle()
    _select(ed, "ball.ty", [2, 3])  # frames 22 and 32
    page.mouse.move(500, 400)
    commits = 0

    # G 5 Enter: five frames later, the values kept
    page.keyboard.press("g")
    page.mouse.move(530, 380, steps=3)
    page.keyboard.type("5")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    assert _last(ed)["channels"]["ball.ty"]["dt"] == 5 and _last(ed)["channels"]["ball.ty"]["dv"] == 0
    ty = mc_edit.move_keys(ty, [2, 3], 5.0, 0.0)
    # G Y 0.25 Enter: a quarter up, the frames kept
    page.keyboard.press("g")
    page.keyboard.press("y")
    page.keyboard.type("0.25")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    m = _last(ed)["channels"]["ball.ty"]
    assert (m["dt"], m["dv"]) == (0, 0.25)
    ty = mc_edit.move_keys(ty, [2, 3], 0.0, 0.25)
    # G with the mouse, X: time only, snapped to frames
    page.mouse.move(500, 400)
    page.keyboard.press("g")
    page.mouse.move(479, 350, steps=4)
    page.keyboard.press("x")
    page.mouse.move(478, 340, steps=2)
    page.mouse.down()  # a left click confirms
    page.mouse.up()
    ed.idle()
    commits += 1
    m = _last(ed)["channels"]["ball.ty"]
    assert m["dv"] == 0 and m["dt"] == -2, m
    ty = mc_edit.move_keys(ty, [2, 3], -2.0, 0.0)
    # Esc and right click cancel: nothing sent, the curve as it was
    before = ed.js("() => window.mcEditor.keys('ball.ty')")
    for cancel in ("Escape", "right"):
        page.keyboard.press("g")
        page.mouse.move(560, 300, steps=3)
        if cancel == "Escape":
            page.keyboard.press("Escape")
        else:
            page.mouse.click(560, 300, button="right")
        ed.idle()
        assert len(ed.log()) == commits and ed.js("() => window.mcEditor.keys('ball.ty')") == before

    # S about the playhead (time) and the 2-D cursor (value), the pivot "." chooses (the default
    # is the selection's bounding-box centre): Shift+right click places the cursor
    x, y = ed.pos("toPage", 33.0, 0.4)
    page.keyboard.down("Shift")
    page.mouse.click(x, y, button="right")
    page.keyboard.up("Shift")
    cursor = ed.js("() => window.mcEditor.app.cursorValue")
    assert ed.js("() => window.mcEditor.app.playhead") == 33 and abs(cursor - 0.4) < 0.02
    page.mouse.move(500, 400)
    assert ed.js("() => window.mcEditor.app.settings.pivot") == "bbox"
    page.keyboard.press(".")
    assert ed.js("() => window.mcEditor.app.settings.pivot") == "cursor"
    assert "2-D cursor" in page.inner_text("#status-msg")
    page.keyboard.press("s")
    page.keyboard.press("x")
    page.keyboard.type("0.5")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    e = _last(ed)
    assert (e["time_scale"], e["value_scale"], e["time_pivot"]) == (0.5, 1, 33)
    ty = mc_edit.scale_keys(ty, [2, 3], time_scale=0.5, time_pivot=33.0)
    page.keyboard.press("s")
    page.keyboard.press("y")
    page.keyboard.type("2")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    e = _last(ed)
    assert (e["time_scale"], e["value_scale"], e["value_pivot"]["ball.ty"]) == (1, 2, cursor)
    ty = mc_edit.scale_keys(ty, [2, 3], value_scale=2.0, value_pivot=cursor)
    # S with the mouse: both axes by the same factor
    page.mouse.move(600, 300)
    page.keyboard.press("s")
    page.mouse.move(650, 260, steps=3)
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    e = _last(ed)
    assert e["time_scale"] == e["value_scale"] and e["time_scale"] != 1
    ty = mc_edit.scale_keys(ty, [2, 3], time_scale=e["time_scale"], time_pivot=e["time_pivot"],
                            value_scale=e["value_scale"], value_pivot=e["value_pivot"]["ball.ty"])
    # R 30 Enter: the handles turn 30 degrees (counter-clockwise on screen)
    page.keyboard.press("r")
    page.keyboard.type("30")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    e = _last(ed)
    assert abs(e["angle"] + np.pi / 6) < 1e-15 and e["aspect"]["ball.ty"] == -10.0
    ty = ops.rotate_handles(ty, [2, 3], e["angle"], e["aspect"]["ball.ty"])
    assert ed.js("() => window.mcEditor.keys('ball.ty')[2].tangent") == ["aligned", "aligned"]
    # Shift+D 3 Enter: copies three frames later
    page.keyboard.press("Shift+D")
    page.keyboard.type("3")
    page.keyboard.press("Enter")
    ed.idle()
    commits += 1
    assert _last(ed)["dt"] == 3
    copies = {ty.keys[2].t + 3, ty.keys[3].t + 3}
    ty = mc_edit.duplicate_keys(ty, [2, 3], 3.0)
    assert len(ed.js("() => window.mcEditor.keys('ball.ty')")) == len(ty.keys) == 11
    selected = [i for i, k in enumerate(ty.keys) if k.t in copies]
    assert ed.js("() => window.mcEditor.selection()")["ball.ty"] == selected, "the copies are selected"
    ed.shot("transforms")

    expected = original.with_channel("ball.ty", ty)
    assert_model_matches(ed, expected, np.linspace(-10, 70, 321))
    page.keyboard.press("Control+s")
    ed.idle()
    assert fmt.clip_to_dict(mc.load(ed.path)) == fmt.clip_to_dict(expected)
    # one undo step per transform, back to the file as it was
    assert len(ed.log()) == commits
    for _ in range(commits):
        page.keyboard.press("Control+z")
        ed.idle()
    assert not ed.js("() => window.mcEditor.state().can_undo")
    assert_model_matches(ed, original, np.linspace(-10, 70, 321))


def test_scale_is_about_the_bounding_box_centre_by_default(open_editor: Any) -> None:
    """S in the graph scales about the centre of the selected keys' bounding box (Blender's
    default pivot), over every selected channel, whatever the playhead and the 2-D cursor; the Key
    menu and "." switch to the 2-D cursor and back; the dope sheet's S stays about the playhead."""
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    original = mc.load(ed.path)
    ed.set_view(-5.0, 40.0, -1.0, 6.0)
    ed.idle()
    ed.js("() => { const a = window.mcEditor.app; a.clearSelection(); "
          "a.selectKey('ball.ty', 1, 'add'); a.selectKey('ball.ty', 2, 'add'); a.selectKey('ball.sy', 3, 'add'); }")
    ed.js("() => window.mcEditor.app.setPlayhead(3)")
    sel = ed.js("() => window.mcEditor.selection()")
    keys = [(n, i) for n, idx in sel.items() for i in idx]
    ts = [original[n].keys[i].t for n, i in keys]
    vs = [original[n].keys[i].v for n, i in keys]
    tc, vc = (min(ts) + max(ts)) / 2, (min(vs) + max(vs)) / 2
    assert tc != 3 and vc != 0  # (neither the playhead nor the 2-D cursor)
    page.mouse.move(500, 400)
    page.keyboard.press("s")
    page.keyboard.type("0.5")
    page.keyboard.press("Enter")
    ed.idle()
    e = _last(ed)
    assert (e["time_scale"], e["value_scale"], e["time_pivot"]) == (0.5, 0.5, tc)
    assert e["value_pivot"] == {"ball.ty": vc, "ball.sy": vc}
    expected = original
    for name in sel:
        expected = expected.with_channel(name, mc_edit.scale_keys(expected[name], sel[name], time_scale=0.5,
                                                                  time_pivot=tc, value_scale=0.5, value_pivot=vc))
    page.keyboard.press("Control+s")
    ed.idle()
    assert fmt.clip_to_dict(mc.load(ed.path)) == fmt.clip_to_dict(expected)
    # the Key menu names the pivot in use and switches it
    page.click("#btn-key")
    menu = page.inner_text("#menu")
    assert "✓ Bounding box centre" in menu and "2-D cursor" in menu and "✓ 2-D cursor" not in menu
    page.click("#menu button:has-text('2-D cursor')")
    assert ed.js("() => window.mcEditor.app.settings.pivot") == "cursor"
    page.mouse.move(500, 400)
    page.keyboard.press("s")
    page.keyboard.press("x")
    page.keyboard.type("2")
    page.keyboard.press("Enter")
    ed.idle()
    assert _last(ed)["time_pivot"] == 3  # the playhead
    page.keyboard.press(".")
    assert ed.js("() => window.mcEditor.app.settings.pivot") == "bbox"


def test_cancel_delete_numpad_wheel_typed_values_tab_and_maya_navigation(open_editor: Any) -> None:
    ed = open_editor("walk_cycle.json")
    page = ed.page
    original = mc.load(ed.path)
    ed.set_view(-3.0, 20.0, 1.2, 200.0)
    ed.idle()
    clip = original

    # a right click while the left button drags a key cancels the drag (it used to commit)
    x, y = ed.pos("keyPos", "hips.ty", 1)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 40, y - 30, steps=4)
    page.mouse.down(button="right")
    page.mouse.up(button="right")
    page.mouse.up()
    ed.idle()
    assert ed.log() == [] and not ed.js("() => window.mcEditor.state().can_undo")
    assert_model_matches(ed, original, np.linspace(-5, 30, 141))

    # typed values for every selected key: arithmetic, absolute and offset, frames and values
    name = "foot_l.ty"
    n = len(original[name].keys)
    sel = [1, 2]
    _select(ed, name, sel)
    ed.idle()
    page.fill("#sel-value", "1.5+0.25")
    page.press("#sel-value", "Enter")
    ed.idle()
    assert _last(ed) == {"type": "set_keys", "channels": {name: sel}, "field": "value", "mode": "set", "value": 1.75}
    c = mc_edit.set_keys(clip[name], sel, values=[1.75, 1.75])
    page.fill("#sel-value", "*2")
    page.press("#sel-value", "Enter")
    ed.idle()
    c = mc_edit.set_keys(c, sel, values=[3.5, 3.5])
    page.select_option("#sel-mode", "add")
    page.fill("#sel-frame", "0.5")
    page.press("#sel-frame", "Enter")
    ed.idle()
    assert _last(ed)["mode"] == "add" and _last(ed)["field"] == "frame"
    c = mc_edit.set_keys(c, sel, times=[c.keys[i].t + 0.5 for i in sel])
    clip = clip.with_channel(name, c)
    keys = ed.js("(n) => window.mcEditor.keys(n)", name)
    assert [(keys[i]["t"], keys[i]["v"]) for i in sel] == [(c.keys[i].t, c.keys[i].v) for i in sel]

    # the active key's fields take arithmetic too; Tab goes from field to field, then to the graph
    page.click("#key-value")
    page.fill("#key-value", "/4")
    page.keyboard.press("Tab")
    assert ed.js("() => document.activeElement.id") != "key-value"
    ed.idle()
    act = ed.js("() => window.mcEditor.app.activeKey")
    c = mc_edit.set_keys(c, [act["i"]], values=[c.keys[act["i"]].v / 4])
    clip = clip.with_channel(name, c)
    for _ in range(60):
        if ed.js("() => document.activeElement.id") == "canvas":
            break
        page.keyboard.press("Tab")
    assert ed.js("() => document.activeElement.id") == "canvas", "Tab left the panel for the graph"
    page.keyboard.press("n")  # shortcuts work again
    assert ed.js("() => window.mcEditor.app.settings.normalize") is True
    page.keyboard.press("n")

    # Delete keeps the neighbours' tangent modes; Ctrl+X is the refitting delete
    modes = [k["tangent"] for k in ed.js("(n) => window.mcEditor.keys(n)", "hips.ty")]
    _select(ed, "hips.ty", [2])
    page.mouse.move(700, 400)
    page.keyboard.press("Delete")
    ed.idle()
    assert _last(ed) == {"type": "delete", "channels": {"hips.ty": [2]}, "refit": False}
    assert [k["tangent"] for k in ed.js("(n) => window.mcEditor.keys(n)", "hips.ty")] == modes[:2] + modes[3:]
    hips, _ = mc_edit.delete_keys(clip["hips.ty"], [2], refit=False)
    _select(ed, "hips.ty", [1])
    page.keyboard.press("Control+x")
    ed.idle()
    assert _last(ed) == {"type": "delete", "channels": {"hips.ty": [1]}, "refit": True}
    hips, _ = mc_edit.delete_keys(hips, [1])
    clip = clip.with_channel("hips.ty", hips)

    # numpad period frames the selection, also when NumLock is off (the key then says "Delete")
    _select(ed, name, [n - 1])
    ed.js("() => window.mcEditor.setView({fx0: -300, sx: 0.5, vy0: 50, sy: 2})")
    ed.js("""() => window.dispatchEvent(new KeyboardEvent('keydown', {key: 'Delete', code: 'NumpadDecimal',
      location: 3, bubbles: true}))""")
    ed.idle()
    v = ed.js("() => window.mcEditor.view()")
    f = ed.js("(n) => window.mcEditor.keys(n)", name)[n - 1]["t"]
    x0, x1 = ed.js("() => window.mcEditor.app.view.frameRange()")
    assert x0 < f < x1 and v["sx"] > 5, "framed on the key, not deleted"
    assert len(ed.js("(n) => window.mcEditor.keys(n)", name)) == n

    # Shift+wheel zooms time only, Ctrl+wheel values only
    page.mouse.move(700, 400)
    for mod, moved, kept in (("Shift", "sx", "sy"), ("Control", "sy", "sx")):
        v0 = ed.js("() => window.mcEditor.view()")
        page.keyboard.down(mod)
        page.mouse.wheel(0, -300)
        page.keyboard.up(mod)
        ed.wait(f"(s) => window.mcEditor.view().{moved} !== s", v0[moved])
        v1 = ed.js("() => window.mcEditor.view()")
        assert v1[moved] > v0[moved] and v1[kept] == v0[kept], (mod, v0, v1)

    # Maya navigation, an option: Alt+middle drag pans, Alt+right drag zooms
    page.keyboard.press("?")
    page.click("#opt-maya")
    page.keyboard.press("Escape")
    assert ed.js("() => window.mcEditor.app.settings.mayaNav") is True
    v0 = ed.js("() => window.mcEditor.view()")
    page.keyboard.down("Alt")
    page.mouse.move(600, 400)
    page.mouse.down(button="middle")
    page.mouse.move(660, 380, steps=3)
    page.mouse.up(button="middle")
    v1 = ed.js("() => window.mcEditor.view()")
    page.mouse.down(button="right")
    page.mouse.move(700, 360, steps=3)
    page.mouse.up(button="right")
    page.keyboard.up("Alt")
    v2 = ed.js("() => window.mcEditor.view()")
    assert v1["fx0"] < v0["fx0"] and v1["sx"] == v0["sx"], (v0, v1)
    assert v2["sx"] > v1["sx"] and v2["sy"] > v1["sy"], (v1, v2)
    assert not page.is_visible("#menu"), "no context menu after an Alt+right drag"

    page.keyboard.press("Control+s")
    ed.idle()
    assert fmt.clip_to_dict(mc.load(ed.path)) == fmt.clip_to_dict(clip)
    commits = len(ed.log())
    for _ in range(commits):
        page.keyboard.press("Control+z")
        ed.idle()
    assert not ed.js("() => window.mcEditor.state().can_undo")
    assert ed.js("() => window.mcEditor.state().dirty"), "back to the original: not what was saved"
    assert_model_matches(ed, original, np.linspace(-5, 30, 141))
