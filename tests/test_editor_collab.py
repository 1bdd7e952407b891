"""One file, two tabs, one server, in real Chromium: concurrent edits land on the keys they name,
every tab sees the other's edits live, undo is per tab; and the page tells the truth about the
server (restarted: reopen from the new URL) and about the file on disk (the banner goes once the
conflict is resolved)."""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from editor_support import EXAMPLES, assert_model_matches

import motioncurves as mc
from motioncurves import edit as mc_edit
from motioncurves import format as fmt


def _keys(ed: Any, name: str) -> list[tuple[float, float]]:
    return [(k["t"], k["v"]) for k in ed.js("(n) => window.mcEditor.keys(n)", name)]


def test_two_tabs_edit_concurrently_and_the_file_has_every_key_right(open_editor: Any) -> None:
    one = open_editor("bouncing_ball.json")
    two = open_editor("bouncing_ball.json", same_server=one)
    original = mc.load(one.path)
    rev0 = one.js("() => window.mcEditor.state().version")
    for ed in (one, two):
        ed.set_view(-5.0, 10.0, 2.5, 100.0)
        ed.idle()
    # tab 1 starts dragging ball.ty's key at frame 50 (index 6) ...
    x, y = one.pos("keyPos", "ball.ty", 6)
    one.page.mouse.move(x, y)
    one.page.mouse.down()
    one.page.mouse.move(x + 10, y - 10, steps=3)
    # ... while tab 2 deletes the key at frame 46 (index 5)
    two.js("() => window.mcEditor.app.selectKey('ball.ty', 5, 'set')")
    two.page.mouse.move(700, 300)
    two.page.keyboard.press("Delete")
    two.idle()
    one.wait("(r) => window.mcEditor.app.chRev.get('ball.ty') > r", rev0)  # tab 1 got the update mid-drag
    one.page.mouse.move(x + 20, y - 25, steps=4)
    one.page.mouse.up()
    one.idle()
    move = one.log()[-1]
    assert move["sent"]["by"] == "id" and move["base"] == rev0, "made on the revision before tab 2's delete"
    dt = move["edit"]["channels"]["ball.ty"]["dt"]
    dv = move["edit"]["channels"]["ball.ty"]["dv"]
    assert dt == 2.0 and dv != 0
    deleted, _ = mc_edit.delete_keys(original["ball.ty"], [5], refit=False)
    expected = original.with_channel("ball.ty", mc_edit.move_keys(deleted, [5], dt, dv))
    # both tabs show both edits, live, and tab 1 still has the key it dragged selected
    two.wait("() => window.mcEditor.keys('ball.ty')[5].t === 52")
    for ed in (one, two):
        assert _keys(ed, "ball.ty") == [(k.t, k.v) for k in expected["ball.ty"].keys]
    assert one.js("() => window.mcEditor.selection()") == {"ball.ty": [5]}
    # tab 2 edits another channel; tab 1's undo undoes tab 1's own move, not tab 2's edit
    two.js("() => window.mcEditor.app.selectKey('ball.sy', 2, 'set')")
    two.page.fill("#key-value", "1.25")
    two.page.press("#key-value", "Enter")
    two.idle()
    expected = expected.with_channel("ball.sy", expected["ball.sy"].with_keys(
        [k.replace(v=1.25) if i == 2 else k for i, k in enumerate(expected["ball.sy"].keys)]))
    one.wait("() => window.mcEditor.keys('ball.sy')[2].v === 1.25")
    assert "this tab" in one.page.get_attribute("#btn-undo", "title")
    one.page.keyboard.press("Control+z")
    one.idle()
    two.wait("() => window.mcEditor.keys('ball.ty')[5].t === 50")
    assert one.js("() => window.mcEditor.keys('ball.sy')[2].v") == 1.25
    # tab 2 cannot undo its delete under tab 1's redo-able move? It can: tab 1's move is undone;
    # tab 1 redoes it, and then tab 2's undo of the delete is refused with the reason
    one.page.keyboard.press("Control+Shift+z")
    one.idle()
    two.wait("() => window.mcEditor.keys('ball.ty')[5].t === 52")
    two.page.keyboard.press("Control+z")  # undoes tab 2's ball.sy edit
    two.idle()
    two.page.keyboard.press("Control+z")  # the delete: ball.ty was changed by tab 1 since
    two.idle()
    status = two.page.inner_text("#status-msg")
    assert "ball.ty changed since, in another tab" in status, status
    expected = expected.with_channel("ball.sy", original["ball.sy"])
    # save from tab 2: the file holds exactly the expected keys, key by key
    two.page.keyboard.press("Control+s")
    two.idle()
    one.wait("() => window.mcEditor.state().dirty === false")
    saved = mc.load(one.path)
    got_doc, want_doc = fmt.clip_to_dict(saved)["channels"], fmt.clip_to_dict(expected)["channels"]
    assert list(got_doc) == list(want_doc)
    for name in want_doc:  # key by key: time, value, interpolation, modes, resolved handles
        got, want = got_doc[name]["keys"], want_doc[name]["keys"]
        assert len(got) == len(want), name
        for i, (a, b) in enumerate(zip(got, want, strict=True)):
            assert a == b, (name, i, a, b)
    assert fmt.clip_to_dict(saved) == fmt.clip_to_dict(expected)
    t = np.linspace(-10, 70, 321)
    for ed in (one, two):
        assert_model_matches(ed, saved, t)
    one.shot("collab-tab-1")


def test_a_restarted_server_tells_the_old_tab_to_reopen_from_the_new_url(open_editor: Any) -> None:
    from motioncurves.editor.server import ServerThread, bind, create_app

    ed = open_editor("camera_move.json")
    ed.server.stop()
    ed.wait("() => !!document.querySelector('[data-banner=conn]')", timeout=10)
    assert "Reconnecting" in ed.page.inner_text("[data-banner=conn]")
    assert not ed.js("() => !!window.mcEditor.app.restarted")
    # the editor is started again: same port, a new token
    new = ServerThread(create_app(ed.path, "a-new-token", port=ed.port), bind(ed.port)).start()
    try:
        ed.wait("() => !!window.mcEditor.app.restarted", timeout=15)
        text = ed.page.inner_text("[data-banner=conn]")
        assert "restarted" in text and "new URL" in text, text
        time.sleep(1.5)
        assert not ed.js("() => window.mcEditor.app.wire.connected")
        ed.shot("server-restarted")
    finally:
        new.stop()
    ed.errors.clear()  # the failed reconnections are logged by the browser itself


def test_the_disk_banner_goes_once_the_conflict_is_resolved(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    x, y = ed.pos("keyPos", "ball.ty", 2)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x, y - 40, steps=4)
    page.mouse.up()
    ed.idle()
    mine = ed.js("() => window.mcEditor.keys('ball.ty')[2].v")
    # another program changes the file: the banner; saving asks first (the conflict banner)
    time.sleep(0.02)
    mc.load(ed.path).without_channel("ball.sy").save(ed.path)
    ed.wait("() => !!document.querySelector('[data-banner=disk]')", timeout=10)
    page.keyboard.press("Control+s")
    ed.wait("() => !!document.querySelector('[data-banner=conflict]')")
    # reloading from disk resolves both
    page.click("[data-banner=disk] button:has-text('Reload from disk')")
    ed.idle()
    ed.wait("() => !document.querySelector('[data-banner=disk]') && !document.querySelector('[data-banner=conflict]')")
    assert "ball.sy" not in ed.js("() => window.mcEditor.channels()")
    time.sleep(1.2)  # the disk watcher looks again: still resolved
    assert not page.query_selector("[data-banner=disk]")
    # changed again, and this time the user keeps their version: the banner goes, saving overwrites
    page.mouse.move(x, y)
    x, y = ed.pos("keyPos", "ball.ty", 2)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x, y - 30, steps=3)
    page.mouse.up()
    ed.idle()
    mine = ed.js("() => window.mcEditor.keys('ball.ty')[2].v")
    time.sleep(0.02)
    mc.load(EXAMPLES / "bouncing_ball.json").save(ed.path)
    ed.wait("() => !!document.querySelector('[data-banner=disk]')", timeout=10)
    page.click("[data-banner=disk] button:has-text('Keep my version')")
    assert not page.query_selector("[data-banner=disk]")
    page.keyboard.press("Control+s")
    ed.idle()
    ed.wait("() => window.mcEditor.state().dirty === false && window.mcEditor.state().disk === 'ok'")
    assert not page.query_selector("[data-banner=conflict]") and not page.query_selector("[data-banner=disk]")
    assert mc.load(ed.path)["ball.ty"].keys[2].v == mine


def test_rotation_keys_say_why_they_cannot_be_dragged(open_editor: Any, tmp_path: Any) -> None:
    clip = mc.Clip({"prop.rotation": mc.QuaternionCurve([mc.QuaternionKey(0, (0, 0, 0, 1)),
                                                         mc.QuaternionKey(24, (0, 0.7071067811865476, 0,
                                                                               0.7071067811865476))])})
    clip.save(tmp_path / "rot.json")
    ed = open_editor("rot.json")
    ed.set_view(-5.0, 20.0, 1.5, 200.0)
    ed.idle()
    x, y = ed.pos("keyPos", "prop.rotation.w", 1)
    ed.page.mouse.move(x, y)
    ed.page.mouse.down()
    ed.page.mouse.move(x + 20, y - 20, steps=3)
    ed.page.mouse.up()
    ed.idle()
    status = ed.page.inner_text("#status-msg")
    assert "prop.rotation is a rotation (quaternion)" in status and "cannot be dragged" in status, status
    assert ed.log() == []
