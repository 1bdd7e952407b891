"""The curve editor end to end, in real headless Chromium driven by Playwright (sync API).

Each test copies an example clip to tmp_path, serves it with the editor's app in a uvicorn thread
on a free 127.0.0.1 port, and drives the page with the mouse and keyboard. Expected results are
computed with the engine's own edit functions (motioncurves.edit) from the exact parameters the
page sent, and compared with the saved file and its sampled values.

Skipped when Playwright or /usr/bin/chromium is missing. Set MC_EDITOR_SHOTS to a folder to save
screenshots of the steps.
"""

from __future__ import annotations

import json
import math
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from editor_support import EXAMPLES, Editor, _span, assert_model_matches, cli_sample

import motioncurves as mc
from motioncurves import format as fmt

# -------------------------------------------------------------------------------------------------
# what the page draws is what the engine computes
# -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("example", sorted(p.name for p in EXAMPLES.glob("*.json")))
def test_drawn_curves_equal_motioncurves_sample(open_editor: Any, example: str) -> None:
    ed = open_editor(example)
    clip = mc.load(ed.path)
    lo, hi = clip.time_range
    span = hi - lo
    times = np.unique(np.concatenate([np.linspace(lo - 1.7 * span, hi + 1.7 * span, 700),
                                      clip.frames_to_times(np.arange(math.floor(lo * 1) - 20, hi + 20, 0.5))]))
    expected = cli_sample(ed.path, times)
    assert set(expected) == set(ed.js("() => window.mcEditor.channels()"))
    for name, vals in expected.items():
        got = ed.model(name, times)
        err = float(np.max(np.abs(got - vals)))
        assert err <= 1e-6 * _span(vals), (name, err)
    ed.shot(f"open-{example.removesuffix('.json')}")


def test_drawn_museum_equals_motioncurves_sample(open_editor: Any, tmp_path: Path) -> None:
    """Every museum exhibit (cusps, near-vertical handles, tiny spacing, huge times, easing, dual
    values, a jumping cycle) as the page draws it."""
    from motioncurves import museum

    mc.save(museum.clip(), tmp_path / "museum.json")
    ed = open_editor("museum.json")
    clip = mc.load(ed.path)
    for name in clip.names:
        c = clip[name]
        kt = np.asarray(c.piecewise.breaks, dtype=float)  # key times (a B-spline's breakpoints)
        lo, hi = float(kt[0]), float(kt[-1])
        span = hi - lo
        grid = np.linspace(lo - span, hi + span, 301)
        times = np.unique(np.concatenate([kt, lo + span * np.arange(-2, 4), grid]))
        expected = np.asarray(c(times))
        err = float(np.max(np.abs(ed.model(name, times) - expected)))
        assert err <= 1e-6 * _span(expected), (name, err)


def test_drawn_cycles_follow_each_seam_rule(open_editor: Any, tmp_path: Path) -> None:
    """At exact repetition boundaries of jumping cycles (unequal ends, a dual-valued first key, a
    held last segment) the page draws what the engine evaluates, for every seam rule."""
    keys = [{"t": 0, "v": 0.0, "v_in": 3.0, "interp": "bezier"}, {"t": 4, "v": 2.0, "interp": "constant"},
            {"t": 10, "v": 5.0}]
    channels = {f"{mode}.{seam}": {"keys": keys, "pre": {"mode": mode, "seam": seam},
                                   "post": {"mode": mode, "seam": seam}}
                for mode in ("cycle", "cycle_offset", "oscillate") for seam in ("near", "far", "start")}
    (tmp_path / "seams.json").write_text(json.dumps({"motioncurves": 1, "fps": 24, "channels": channels}))
    ed = open_editor("seams.json")
    times = np.concatenate([10.0 * np.arange(-4, 6), 10.0 * np.arange(-4, 6) + 0.25, np.linspace(-40, 50, 181)])
    expected = cli_sample(ed.path, times)
    at_seams = {name: vals[:10] for name, vals in expected.items()}
    assert not np.array_equal(at_seams["cycle.near"], at_seams["cycle.start"])  # the rules differ here
    assert not np.array_equal(at_seams["cycle.near"], at_seams["cycle.far"])
    assert not np.array_equal(at_seams["oscillate.near"], at_seams["oscillate.start"])
    for name, vals in expected.items():
        got = ed.model(name, times)
        err = float(np.max(np.abs(got - vals)))
        assert err <= 1e-6 * _span(vals), (name, err)


# -------------------------------------------------------------------------------------------------
# the editing session of the issue: drag, handle, box select + delete, insert, interpolation,
# undo, save
# -------------------------------------------------------------------------------------------------


def test_edit_session_end_to_end(open_editor: Any) -> None:
    from motioncurves import edit as mc_edit
    from motioncurves.editor import ops

    ed = open_editor("bouncing_ball.json")
    page = ed.page
    original = mc.load(ed.path)
    ed.set_view(-5.0, 10.0, 2.5, 100.0)  # 10 px per frame, 100 px per value unit
    ed.idle()
    view0 = ed.js("() => window.mcEditor.view()")
    expected = original

    # 1. drag key 2 of ball.ty (frame 22, value 1.2) two frames right and 0.37 up
    x, y = ed.pos("keyPos", "ball.ty", 2)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 9, y - 20, steps=4)
    page.mouse.move(x + 21, y - 37, steps=6)
    assert ed.js("() => window.mcEditor.view()") == view0, "the view does not move while dragging"
    page.mouse.up()
    ed.idle()
    (entry,) = ed.log()
    move = entry["edit"]["channels"]["ball.ty"]
    assert move["idx"] == [2] and move["dt"] == 2.0 and move["dv"] == pytest.approx(0.37, abs=1e-12)
    expected = expected.with_channel("ball.ty", mc_edit.move_keys(expected["ball.ty"], [2], move["dt"], move["dv"]))
    assert ed.js("() => window.mcEditor.selection()") == {"ball.ty": [2]}
    assert ed.js("() => window.mcEditor.state().dirty") is True
    assert page.is_visible("#dirty")
    ed.shot("1-moved-key")

    # 2. drag its out handle (auto clamped: both sides become aligned, the in handle mirrors)
    hx, hy = ed.pos("handlePos", "ball.ty", 2, "out")
    page.mouse.move(hx, hy)
    page.mouse.down()
    page.mouse.move(hx + 12, hy + 20, steps=5)
    page.mouse.up()
    ed.idle()
    entry = ed.log()[-1]["edit"]
    assert entry["type"] == "handle" and entry["key"] == 2 and entry["side"] == "out"
    expected = expected.with_channel("ball.ty", ops.drag_handle(expected["ball.ty"], 2, "out", entry["dt"],
                                                                entry["dv"]))
    keys = ed.js("() => window.mcEditor.keys('ball.ty')")
    assert keys[2]["tangent"] == ["aligned", "aligned"]
    ed.shot("2-dragged-handle")

    # 3. box-select keys 5 and 6 (frames 46 and 50) and delete them (least-squares refit)
    x0, y0 = ed.pos("toPage", 52.5, 0.4)
    x1, y1 = ed.pos("toPage", 44.5, -0.1)
    page.mouse.move(x0, y0)
    page.mouse.down()
    page.mouse.move(x1, y1, steps=6)
    page.mouse.up()
    assert ed.js("() => window.mcEditor.selection()") == {"ball.ty": [5, 6]}
    page.keyboard.press("x")
    ed.idle()
    assert ed.log()[-1]["edit"] == {"type": "delete", "channels": {"ball.ty": [5, 6]}, "refit": False}
    new, _ = mc_edit.delete_keys(expected["ball.ty"], [5, 6], refit=False)
    expected = expected.with_channel("ball.ty", new)
    assert len(ed.js("() => window.mcEditor.keys('ball.ty')")) == 7

    # 4. ctrl-click on the ball.ty curve to insert a key without changing its shape
    frame = _clear_frame(expected, "ball.ty", range(13, 21))
    cx, cy = ed.pos("curvePos", "ball.ty", float(frame))
    page.keyboard.down("Control")
    page.mouse.click(cx, cy)
    page.keyboard.up("Control")
    ed.idle()
    assert ed.log()[-1]["edit"] == {"type": "insert", "channels": ["ball.ty"], "t": float(frame)}
    before = expected
    expected = expected.with_channel("ball.ty", mc_edit.insert_key(expected["ball.ty"], float(frame)))
    t = np.linspace(0, 60, 601)
    assert np.allclose(expected.sample(t), before.sample(t), rtol=0, atol=1e-12)
    (new_index,) = ed.js("() => window.mcEditor.selection()")["ball.ty"]
    assert ed.js("() => window.mcEditor.keys('ball.ty')")[new_index]["t"] == frame

    # 5. interpolation from the toolbar menu, then undo it
    page.click("#btn-interp")
    page.click("#menu button:has-text('Linear')")
    ed.idle()
    assert ed.log()[-1]["edit"] == {"type": "interp", "channels": {"ball.ty": [new_index]}, "interp": "linear"}
    assert ed.js("(i) => window.mcEditor.keys('ball.ty')[i].interp", new_index) == "linear"
    page.keyboard.press("Control+z")
    ed.idle()
    assert ed.js("(i) => window.mcEditor.keys('ball.ty')[i].interp", new_index) == "bezier"

    # 6. interpolation and tangents from the hotkeys (T, V) with the mouse over the graph
    page.mouse.move(500, 400)
    page.keyboard.press("t")
    page.click("#menu button:has-text('Constant')")
    ed.idle()
    expected = expected.with_channel("ball.ty", mc_edit.set_interpolation(expected["ball.ty"], [new_index],
                                                                          "constant"))
    page.keyboard.press("v")
    page.click("#menu button:has-text('Vector')")
    ed.idle()
    expected = expected.with_channel("ball.ty", mc_edit.set_tangents(expected["ball.ty"], [new_index], "vector"))
    assert_model_matches(ed, expected, np.linspace(-20, 80, 401))
    ed.shot("6-before-save")

    # 7. save with ctrl-s: the file is exactly the expected clip
    page.keyboard.press("Control+s")
    ed.idle()
    ed.wait("() => window.mcEditor.state().dirty === false")
    assert not page.is_visible("#dirty")
    saved = mc.load(ed.path)
    assert fmt.clip_to_dict(saved) == fmt.clip_to_dict(expected)
    times = np.linspace(-10, 70, 801)
    # bit for bit through the same (reference) evaluation path: the compiled kernels may load in
    # between two calls, and they agree with the reference to 1e-12, not to the last bit
    assert np.array_equal(mc.evaluate(saved.table, times, fast=False), mc.evaluate(expected.table, times, fast=False))
    assert_model_matches(ed, saved, times)
    assert [e["op"] for e in ed.log()] == ["commit"] * 5 + ["undo", "commit", "commit"]


def _clear_frame(clip: Any, name: str, frames: range) -> int:
    """A frame where ``name``'s curve is far (in value) from the other channels' curves."""
    t = np.array(list(frames), dtype=float)
    v = clip.sample(t)
    j = clip.names.index(name)
    others = np.delete(v, j, axis=0)
    gap = np.min(np.abs(others - v[j]), axis=0)
    return int(t[int(np.argmax(gap))])


# -------------------------------------------------------------------------------------------------
# dragging: the view follows the server (automatic neighbours), one undo step, cancel, limits
# -------------------------------------------------------------------------------------------------


def test_drag_follows_recomputed_automatic_tangents(open_editor: Any) -> None:
    from motioncurves import edit as mc_edit

    ed = open_editor("bouncing_ball.json")
    page = ed.page
    original = mc.load(ed.path)
    ed.set_view(-5.0, 10.0, 2.5, 100.0)
    ed.idle()
    x, y = ed.pos("keyPos", "ball.ty", 4)  # frame 39, between auto-clamped neighbours
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x - 30, y - 40, steps=8)
    # wait until the server's preview for the last position arrived
    ed.wait("() => { const g = window.mcEditor.gesture(); return g && g.targets && !g.inflight && !g.dirty; }")
    g = ed.js("() => window.mcEditor.gesture()")["targets"]["ball.ty"]
    assert g["dt"] == -3.0
    live = original.with_channel("ball.ty", mc_edit.move_keys(original["ball.ty"], [4], g["dt"], g["dv"]))
    t = np.linspace(20, 60, 401)
    assert_model_matches(ed, live.replace(channels={"ball.ty": live["ball.ty"]}), t)
    # the neighbours' computed handles (vector handles pointing at the moved key) moved with it
    assert not np.allclose(live["ball.ty"].handles[1][3], original["ball.ty"].handles[1][3])
    assert not np.allclose(live["ball.ty"].handles[0][5], original["ball.ty"].handles[0][5])
    ed.shot("drag-live")
    # escape cancels: nothing committed, the curve is back
    page.keyboard.press("Escape")
    page.mouse.up()
    ed.idle()
    assert ed.log() == []
    assert ed.js("() => window.mcEditor.state().can_undo") is False
    assert_model_matches(ed, original, t)


def test_one_undo_step_per_gesture(open_editor: Any) -> None:
    ed = open_editor("camera_move.json")
    page = ed.page
    original = mc.load(ed.path)
    ed.idle()
    x, y = ed.pos("keyPos", "camera.tz", 1)
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 25):
        page.mouse.move(x + 3 * k, y - 2 * k)
    page.mouse.up()
    ed.idle()
    assert len(ed.log()) == 1
    st = ed.js("() => window.mcEditor.state()")
    assert st["can_undo"] and st["undo_label"] == "Move keys"
    page.keyboard.press("Control+z")
    ed.idle()
    st = ed.js("() => window.mcEditor.state()")
    assert not st["can_undo"] and not st["dirty"]
    assert_model_matches(ed, original, np.linspace(-10, 110, 241))
    page.keyboard.press("Control+Shift+z")
    ed.idle()
    assert ed.js("() => window.mcEditor.state().dirty") is True


def test_handles_cannot_make_time_run_backwards(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    ed.set_view(-5.0, 10.0, 2.5, 100.0)
    ed.idle()
    x, y = ed.pos("keyPos", "ball.ty", 2)
    page.mouse.click(x, y)
    ed.idle()
    hx, hy = ed.pos("handlePos", "ball.ty", 2, "out")
    page.mouse.move(hx, hy)
    page.mouse.down()
    page.mouse.move(hx + 400, hy - 60, steps=10)  # far past the next key at frame 32
    page.mouse.up()
    ed.idle()
    page.keyboard.press("Control+s")
    ed.idle()
    c = mc.load(ed.path)["ball.ty"]
    hin, hout = c.handles
    h = c.keys[3].t - c.keys[2].t
    a, b = hout[2, 0] / h, -hin[3, 0] / h
    assert a + b <= 1 or (1 - a - b) ** 2 <= a * b, (a, b)
    assert a > 1, "a handle may reach past its segment as long as time runs forward"


def test_snapping_shift_constraint_and_typed_values(open_editor: Any) -> None:
    ed = open_editor("walk_cycle.json")
    page = ed.page
    ed.set_view(-3.0, 20.0, 1.2, 200.0)
    ed.idle()
    x, y = ed.pos("keyPos", "hips.ty", 1)
    t1 = ed.js("() => window.mcEditor.keys('hips.ty')[1].t")
    page.mouse.move(x, y)
    page.mouse.down()
    page.keyboard.down("Shift")
    page.mouse.move(x + 47, y + 9, steps=5)  # mostly horizontal: the value is kept
    page.keyboard.up("Shift")
    page.mouse.up()
    ed.idle()
    k = ed.js("() => window.mcEditor.keys('hips.ty')[1]")
    assert k["t"] == t1 + 2.0 and k["t"] == round(k["t"]), "snapped to whole frames"
    assert ed.log()[-1]["edit"]["channels"]["hips.ty"]["dv"] == 0
    # typed values in the side panel are exact
    page.fill("#key-value", "0.0625")
    page.press("#key-value", "Enter")
    ed.idle()
    page.fill("#key-frame", "7.5")
    page.press("#key-frame", "Enter")
    ed.idle()
    k = ed.js("() => window.mcEditor.keys('hips.ty')[1]")
    status = ed.js("() => document.getElementById('status-msg').textContent")
    assert (k["t"], k["v"]) == (7.5, 0.0625), (json.dumps(ed.log()[-3:]), status)
    page.select_option("#key-out-mode", "free")
    ed.idle()
    page.fill("#key-out-frame", "9")
    page.fill("#key-out-value", "0.25")
    page.press("#key-out-value", "Enter")
    ed.idle()
    k = ed.js("() => window.mcEditor.keys('hips.ty')[1]")
    assert k["tangent"][1] == "free" and k["out"] == [1.5, 0.1875]
    page.keyboard.press("Control+s")
    ed.idle()
    saved = mc.load(ed.path)["hips.ty"].keys[1]
    assert (saved.t, saved.v, saved.out_handle) == (7.5, 0.0625, (1.5, 0.1875))


def test_a_late_drag_update_never_overwrites_a_typed_value(open_editor: Any) -> None:
    """The side panel's numbers follow a drag up to 100 ms late; a value the user types right after
    the drag (or while a field has focus) must survive that update (it once did not: the first
    typed value after a drag was lost about one time in five)."""
    ed = open_editor("walk_cycle.json")
    page = ed.page
    ed.set_view(-3.0, 20.0, 1.2, 200.0)
    ed.idle()
    x, y = ed.pos("keyPos", "hips.ty", 1)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 40, y, steps=4)
    page.mouse.up()
    ed.idle()
    page.fill("#key-value", "0.0625")
    ed.js("() => window.mcEditor.ui.queueLiveValues()")  # the update still pending from the drag
    # until that update has run (its 100 ms timer fired: a condition, not a fixed 200 ms, which a
    # loaded machine can overrun, so that the update came after the check below)
    page.wait_for_function("() => !window.mcEditor.ui.timers.live", timeout=30_000)
    assert page.input_value("#key-value") == "0.0625"
    page.press("#key-value", "Enter")
    ed.idle()
    assert ed.js("() => window.mcEditor.keys('hips.ty')[1].v") == 0.0625


def test_copy_paste_at_playhead_and_channel_list(open_editor: Any) -> None:
    ed = open_editor("camera_move.json")
    page = ed.page
    ed.set_view(-5.0, 6.0, 30.0, 10.0)
    ed.idle()
    # select the channel's keys from the list, copy, move the playhead with the ruler, paste
    page.click("#channel-list .row.channel[data-name='camera.tx'] .name")
    assert ed.js("() => window.mcEditor.selection()") == {"camera.tx": [0, 1]}
    page.keyboard.press("Control+c")
    keys = ed.js("() => window.mcEditor.keys('camera.tx')")
    last = keys[-1]["t"]
    fx, fy = ed.pos("framePos", last + 10)
    page.mouse.click(fx, fy)
    ph = ed.js("() => window.mcEditor.app.playhead")
    assert ph == last + 10
    page.keyboard.press("Control+v")
    ed.idle()
    after = ed.js("() => window.mcEditor.keys('camera.tx')")
    assert len(after) == 4 and after[2]["t"] == ph and after[3]["t"] == ph + (keys[1]["t"] - keys[0]["t"])
    # hide, solo and lock from the list
    page.click("#channel-list .row.channel[data-name='camera.tz'] .flag.eye")
    assert "camera.tz" not in [c["name"] for c in ed.js(
        "() => window.mcEditor.app.visibleChannels().map(c => ({name: c.name}))")]
    page.click("#channel-list .row.channel[data-name='camera.ry'] .flag.solo")
    vis = ed.js("() => window.mcEditor.app.visibleChannels().map(c => c.name)")
    assert vis == ["camera.ry"]
    page.fill("#filter", "focal")
    assert page.locator("#channel-list .row.channel").count() == 1


def test_seam_rule_of_a_cycling_side_is_edited_in_the_channel_panel(open_editor: Any) -> None:
    ed = open_editor("walk_cycle.json")
    page = ed.page
    page.click("#channel-list .row.channel[data-name='hips.ty'] .name")
    ed.idle()
    assert page.input_value("#ch-post-seam") == "near"
    page.select_option("#ch-post-seam", "start")
    ed.idle()
    ed.shot("channel-seam")
    page.select_option("#ch-post", "oscillate")  # between cycling modes the seam stays
    ed.idle()
    page.keyboard.press("Control+s")
    ed.idle()
    ed.wait("() => window.mcEditor.state().dirty === false")
    saved = mc.load(ed.path)["hips.ty"]
    assert saved.post == mc.Extrapolation("oscillate", seam="start") and saved.pre == mc.Extrapolation("cycle")
    page.select_option("#ch-post", "constant")  # a side that does not cycle has no seam
    ed.idle()
    assert page.locator("#ch-post-seam").count() == 0 and page.locator("#ch-pre-seam").count() == 1


def test_help_normalize_and_unsaved_warning(open_editor: Any) -> None:
    ed = open_editor("camera_move.json")
    page = ed.page
    page.keyboard.press("?")
    assert page.is_visible("#help")
    text = page.inner_text("#help")
    for shortcut in ("Ctrl+Z", "Ctrl+S", "Home", "Ctrl+Click", "Shift+Tab", "Space+drag", "Box select"):
        assert shortcut in text, shortcut
    ed.shot("help")
    page.keyboard.press("Escape")
    assert not page.is_visible("#help")
    page.keyboard.press("n")
    lo, hi = ed.js("() => { const v = window.mcEditor.app.view; return v.valueRange(); }")
    assert -1.6 < lo < -1 and 1 < hi < 1.6, "normalised: every curve in -1..1"
    ed.shot("normalized")
    page.keyboard.press("Shift+V")
    ed.shot("velocity")
    # closing the page asks first when there are unsaved changes (the handler cancels the
    # beforeunload event; headless Chromium does not show the dialog itself)
    probe = ("() => { const e = new Event('beforeunload', {cancelable: true}); window.dispatchEvent(e); "
             "return e.defaultPrevented; }")
    assert ed.js(probe) is False
    x, y = ed.pos("keyPos", "camera.tz", 1)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x, y - 30, steps=3)
    page.mouse.up()
    ed.idle()
    assert ed.js("() => window.mcEditor.state().dirty") is True
    assert ed.js(probe) is True
    assert ed.js("() => document.title").startswith("● ")


def test_disk_change_and_recovery_after_a_crash(browser: Any, tmp_path: Path) -> None:
    path = tmp_path / "ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", path)
    ed = Editor(browser, path)
    try:
        page = ed.page
        x, y = ed.pos("keyPos", "ball.ty", 2)
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x, y - 40, steps=4)
        page.mouse.up()
        ed.idle()
        edited = ed.js("() => window.mcEditor.keys('ball.ty')[2].v")
        # someone else changes the file: the page says so
        time.sleep(0.02)
        mc.load(path).without_channel("ball.sy").save(path)
        ed.wait("() => !!document.querySelector('[data-banner=disk]')", timeout=10)
        ed.shot("disk-changed")
        # the server dies before a save
        ed.server.stop()
        ed.wait("() => !!document.querySelector('[data-banner=conn]')", timeout=10)
    finally:
        ed.close()
    assert (tmp_path / ".ball.json.recovery.json").exists()
    ed2 = Editor(browser, path)
    try:
        page = ed2.page
        ed2.wait("() => !!document.querySelector('[data-banner=recovery]')")
        ed2.shot("recovery-offered")
        page.click("[data-banner=recovery] button:has-text('Restore')")
        ed2.idle()
        assert ed2.js("() => window.mcEditor.state().dirty") is True
        assert ed2.js("() => window.mcEditor.keys('ball.ty')[2].v") == edited
        assert "ball.sy" in ed2.js("() => window.mcEditor.channels()")
        page.keyboard.press("Control+s")
        ed2.idle()
        assert not (tmp_path / ".ball.json.recovery.json").exists()
        assert mc.load(path)["ball.ty"].keys[2].v == edited
    finally:
        ed2.close()
    assert not ed2.errors, ed2.errors


def test_high_dpi_canvas_is_crisp(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json", dpr=2.0)
    w, h, cw, ch = ed.js("() => { const c = document.getElementById('canvas'); "
                         "return [c.width, c.height, c.clientWidth, c.clientHeight]; }")
    assert (w, h) == (2 * cw, 2 * ch), "the canvas has a device pixel per pixel"
    ed.shot("hidpi")


def test_a_new_file_is_created_on_first_save(browser: Any, tmp_path: Path) -> None:
    path = tmp_path / "fresh.json"
    ed = Editor(browser, path)
    try:
        page = ed.page
        assert "No channels yet" in page.inner_text("#channel-list")
        page.once("dialog", lambda d: d.accept("cube.tx"))
        page.click("#btn-add-channel")
        ed.idle()
        assert ed.js("() => window.mcEditor.channels()") == ["cube.tx"]
        assert not path.exists()
        page.keyboard.press("Control+s")
        ed.idle()
        assert list(mc.load(path).channels) == ["cube.tx"]
    finally:
        ed.close()
    assert not ed.errors, ed.errors
