"""The editor's 3-D preview in real headless Chromium (WebGL2 through SwiftShader): what it draws at
the playhead is the clip's motioncurves.scene pose from Clip.sample, read back from the three.js
scene graph (window.__mcPreview), for every bundled example, a glTF scene (skinned, with its
file) and a BVH skeleton; dragging a motion-path point keys exactly the expected keys; selecting
in the view selects the object's channels; the toggle hides the view.

Skipped when Playwright or /usr/bin/chromium is missing (see test_editor_browser.py). Set
MC_EDITOR_SHOTS to a folder to save screenshots.
"""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from test_editor_browser import EXAMPLES, SHOTS, Editor, browser  # noqa: F401 - the module's browser fixture

from motioncurves import format as fmt
from motioncurves import measure, scene
from motioncurves.cli import main
from motioncurves.editor import ops
from motioncurves.io.bvh import read_bvh
from motioncurves.quaternion import rotation_angle

DATA = Path(__file__).parent / "data"
#: The view must draw the sampled pose to these (positions relative to the scene's size).
POSITION_TOL = 1e-9
ROTATION_TOL = 1e-9
#: Worst errors seen per source (printed at the end with -s; docs/editor.md quotes them).
WORST: dict[str, dict[str, float]] = {}


@pytest.fixture
def opened(browser: Any) -> Any:  # noqa: F811
    eds: list[Editor] = []

    def open_(path: Path) -> Editor:
        ed = Editor(browser, path)
        eds.append(ed)
        ed.wait("() => !!(window.__mcPreview && window.__mcPreview.ready)")
        return ed

    yield open_
    for ed in eds:
        ed.close()
        errors = [e for e in ed.errors if "GPU stall" not in e]
        assert not errors, errors


def _case(name: str, tmp: Path) -> Path:
    if name == "CesiumMan":  # a clip converted from a glTF file, beside it: the scene is that file
        src = DATA / "gltf" / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
        shutil.copy(src, tmp / src.name)
        assert main(["convert", str(tmp / src.name), str(tmp / "cesium.json")]) == 0
        return tmp / "cesium.json"
    if name == "bvh":
        fmt.save(read_bvh(DATA / "bvh" / "bvh-python_test_freebvh.bvh", length_unit="cm"), tmp / "mocap.json")
        return tmp / "mocap.json"
    shutil.copy(EXAMPLES / name, tmp / name)
    return tmp / name


def _times(clip: Any, name: str) -> np.ndarray:
    """measure.dense_times, and as many times between them off any regular grid (the draw
    models' approximated pieces split intervals in halves: their nodes are exact)."""
    t = measure.dense_times(*clip.channels.values())
    t = np.union1d(t, t[:-1] + 0.381966 * np.diff(t))
    if name == "bvh":  # 69 frames x 70 joints: the first dozen frames densely, and the ends
        lo, hi = clip.time_range
        t = t[(t <= lo + 6) | (t > hi - 1)]
    return t


def _compare(ed: Editor, clip: Any, desc: dict[str, Any], times: np.ndarray, drawn: list[list[dict]]) -> dict[str, float]:
    """Worst differences between what the page drew and the scene's pose from Clip.sample."""
    s = scene.describe(clip, nodes=desc.get("_nodes"))
    p = scene.pose(s, clip, times)
    w = scene.world(s, p)
    size = desc["size"]
    worst = {"position": 0.0, "world_position": 0.0, "rotation": 0.0, "world_matrix": 0.0, "other": 0.0}
    for k, objs in enumerate(drawn):
        for o in objs:
            i = s.by_name[o["name"]]
            ob = s.objects[i]
            js_w = np.array(o["world"]).reshape(4, 4).T
            if ob.channels or desc["source"] != "gltf":  # undriven glTF nodes keep the file's rest pose
                worst["position"] = max(worst["position"], np.abs(np.array(o["position"]) - p.translation[i, k]).max() / size)
                worst["rotation"] = max(worst["rotation"], float(rotation_angle(np.array(o["quaternion"]), p.rotation[i, k])))
                worst["other"] = max(worst["other"], np.abs(np.array(o["scale"]) - p.scale[i, k]).max())
            worst["world_position"] = max(worst["world_position"], np.abs(js_w[:3, 3] - w[i, k, :3, 3]).max() / size)
            worst["world_matrix"] = max(worst["world_matrix"], np.abs(js_w[:3, :3] - w[i, k, :3, :3]).max())
            if o["light"]:
                worst["other"] = max(worst["other"], abs(o["light"]["intensity"] - p.intensity[i, k]),
                                     np.abs(np.array(o["light"]["color"]) - p.color[i, k]).max())
            if o["focal"] is not None:
                worst["other"] = max(worst["other"], abs(o["focal"] - p.focal_length[i, k]) / p.focal_length[i, k])
            if o["weights"]:
                for mw in o["weights"]:
                    if mw is not None:
                        worst["other"] = max(worst["other"], np.abs(np.array(mw) - p.weights[ob.name][:, k]).max())
    return worst


CASES = ["bouncing_ball.json", "camera_move.json", "rotating_prop.json", "walk_cycle.json", "blinking_light.json",
         "CesiumMan", "bvh"]


@pytest.mark.parametrize("name", CASES)
def test_the_view_draws_clip_sample_at_the_playhead(opened: Any, tmp_path: Path, name: str) -> None:
    path = _case(name, tmp_path)
    ed = opened(path)
    clip = fmt.load(path)
    desc = ed.js("() => window.__mcPreview.description()")
    assert ed.js("() => window.__mcPreview.visible"), "the view is shown by default when the clip drives something"
    want_source = {"CesiumMan": "gltf", "bvh": "bvh"}.get(name, "channels")
    assert desc["source"] == want_source and not desc["notes"]
    if name == "CesiumMan":
        assert desc["file"] == "/scene/CesiumMan.gltf"
        assert ed.js("() => window.__mcPreview.pv.gltf.scene.getObjectsByProperty('isSkinnedMesh', true).length") == 1
        desc["_nodes"] = scene.gltf_nodes(tmp_path / "CesiumMan.gltf")
    assert len(ed.js("() => window.__mcPreview.snapshot()")) == len(desc["objects"])
    # the playhead moved as a user moves it: the view redraws at that time (the drawn scene graph)
    per = clip.fps if clip.time_unit == "second" else 1.0
    lo, hi = clip.time_range
    frames = [lo * per + 1.25, (lo + hi) / 2 * per + 0.5, hi * per + 7.25]  # the playhead opens at lo
    drawn, times = [], []
    for f in frames:
        before = ed.js("() => window.__mcPreview.drawn().count")
        ed.js("(f) => window.mcEditor.app.setPlayhead(f)", f)
        ed.wait("([n, t]) => { const d = window.__mcPreview.drawn(); return d.count > n && d.t === t }", [before, f / per])
        drawn.append(ed.js("() => window.__mcPreview.snapshot()"))
        times.append(f / per)
    worst = _compare(ed, clip, desc, np.array(times), drawn)
    # and densely: every break, 8 points per interval, both sides of each, into the extrapolation
    t = _times(clip, name)
    dense = ed.js("(t) => window.__mcPreview.poseAt(t)", [float(x) for x in t])
    for k, v in _compare(ed, clip, desc, t, dense).items():
        worst[k] = max(worst[k], v)
    WORST[name] = worst
    print(f"\n{name}: {len(t) + len(times)} times, worst " + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
    assert worst["position"] <= POSITION_TOL and worst["world_position"] <= POSITION_TOL, worst
    assert worst["rotation"] <= ROTATION_TOL and worst["world_matrix"] <= ROTATION_TOL, worst
    assert worst["other"] <= 1e-9, worst
    if SHOTS:
        ed.js("(f) => window.mcEditor.app.setPlayhead(f)", frames[1])
        time.sleep(0.3)
        ed.shot(f"preview-{Path(name).stem}")


def test_dragging_a_motion_path_point_keys_exactly_that_frame(opened: Any, tmp_path: Path) -> None:
    path = _case("bouncing_ball.json", tmp_path)
    original = path.read_text()
    ed = opened(path)
    ed.js("() => window.__mcPreview.select('ball')")
    ed.wait("() => window.__mcPreview.selected() === 'ball'")
    sel = ed.js("() => window.mcEditor.selection()")
    clip = fmt.load(path)
    assert {n: len(v) for n, v in sel.items()} == {n: len(clip.channels[n].keys) for n in ("ball.tx", "ball.ty", "ball.sy")}
    ed.js("() => window.mcEditor.app.setPlayhead(0)")
    ed.wait("() => window.__mcPreview.path().frames.length > 0")
    p = ed.js("() => window.__mcPreview.path()")
    keys = sorted({k.t for n in ("ball.tx", "ball.ty") for k in clip.channels[n].keys})
    assert p["frames"] == list(range(0, 61)) and sorted(p["keys"]) == keys
    # the drawn path is the ball's positions
    world = np.array(p["world"]).reshape(-1, 3)
    s = scene.describe(clip)
    want = scene.world(s, scene.pose(s, clip, np.arange(61.0)))[0, :, :3, 3]
    assert np.abs(world - want).max() <= 1e-9 * s.size
    frame = 5  # between keys of both channels
    x, y = (round(v) for v in ed.js("(f) => { const q = window.__mcPreview.pathPoint(f); return [q.x, q.y]; }", frame))
    page = ed.page
    page.mouse.move(x, y)
    page.mouse.down()
    assert ed.js("() => window.__mcPreview.dragging()")
    for k in range(1, 9):
        page.mouse.move(x + 4 * k, y - 5 * k)
        time.sleep(0.02)
    mid = ed.js("() => window.mcEditor.evaluate('ball.ty', [5])")[0]
    page.mouse.up()
    ed.idle()
    log = [e for e in ed.log() if e["op"] == "commit"]
    assert len(log) == 1 and log[0]["edit"]["type"] == "path" and log[0]["edit"]["object"] == "ball"
    edit = log[0]["edit"]
    assert edit["t"] == frame and edit["to"][2] == 0.0  # the ball has tx and ty: the drag stays in its plane
    assert mid != float(clip.channels["ball.ty"](5.0)), "the preview moved the curve during the drag"
    assert ed.js("() => window.mcEditor.state().undo_label") == "Move motion path"
    ed.js("() => window.mcEditor.app.save()")
    ed.wait("() => !window.mcEditor.state().dirty")
    saved = fmt.load(path)
    expected = ops.apply(clip, edit).clip
    assert fmt.dumps(saved) == fmt.dumps(expected)
    # exactly the expected keys: one new key at frame 5 on tx and ty at the dragged values; the others
    # keep their times, values and interpolation (insert_key pins the neighbours' automatic handles,
    # so the curve away from the new key does not move)
    for k, name in enumerate(("ball.tx", "ball.ty")):
        before, after = clip.channels[name].keys, saved.channels[name].keys
        new = [x for x in after if x.t == frame]
        assert len(after) == len(before) + 1 and len(new) == 1 and new[0].v == edit["to"][k]
        assert [(x.t, x.v, x.interp) for x in after if x.t != frame] == [(x.t, x.v, x.interp) for x in before]
        i = after.index(new[0])
        tt = measure.dense_times(clip.channels[name])
        away = (tt <= after[i - 1].t) | (tt >= after[i + 1].t)
        np.testing.assert_allclose(saved.channels[name](tt[away]), clip.channels[name](tt[away]), atol=1e-12, rtol=0)
    assert saved.channels["ball.sy"].keys == fmt.loads(fmt.dumps(clip)).channels["ball.sy"].keys  # as saved before
    w = scene.world(s, scene.pose(s, saved, [5.0]))[0, 0, :3, 3]
    np.testing.assert_allclose(w, edit["to"], atol=1e-12)
    # the view and its path follow the new keys
    ed.js("() => window.mcEditor.app.setPlayhead(5)")
    ed.wait("() => window.__mcPreview.drawn().t === 5")
    got = ed.js("() => window.__mcPreview.snapshot()")[0]["world"][12:15]
    np.testing.assert_allclose(got, edit["to"], atol=1e-12)
    # one undo step for the whole drag
    ed.js("() => window.mcEditor.app.undo()")
    ed.idle()
    assert not ed.js("() => window.mcEditor.state().can_undo")
    ed.js("() => window.mcEditor.app.save()")
    ed.wait("() => !window.mcEditor.state().dirty")
    assert fmt.dumps(fmt.load(path)) == fmt.dumps(fmt.loads(original))


def test_selecting_in_the_view_and_the_toggle(opened: Any, tmp_path: Path) -> None:
    path = _case("walk_cycle.json", tmp_path)
    ed = opened(path)
    ed.js("() => window.mcEditor.app.setPlayhead(4)")
    ed.wait("() => window.__mcPreview.drawn().t === 4")
    x, y = (round(v) for v in ed.js("() => { const q = window.__mcPreview.objectAt('hips'); return [q.x, q.y]; }"))
    ed.page.mouse.click(x, y)
    ed.wait("() => window.__mcPreview.selected() === 'hips'")
    assert set(ed.js("() => window.mcEditor.selection()")) == {"hips.ty"}
    # selecting a channel in the list selects its object in the view
    ed.page.click(".row.channel[data-name='arm_l.rx']")
    ed.wait("() => window.__mcPreview.selected() === 'arm_l'")
    # the toggle hides the view (remembered), and shows it again
    ed.page.click("#tg-preview")
    assert not ed.js("() => window.__mcPreview.visible")
    ed.open()
    ed.wait("() => !!(window.__mcPreview && window.__mcPreview.ready)")
    assert not ed.js("() => window.__mcPreview.visible")
    ed.page.click("#tg-preview")
    assert ed.js("() => window.__mcPreview.visible")
    # a clip that drives nothing (only gauges) opens with the view hidden unless asked
    other = tmp_path / "plain.json"
    other.write_text(json.dumps({"motioncurves": 1, "channels": {"weight": {"keys": [{"t": 0, "v": 1}]}}}))
    ed2 = opened(other)
    assert not ed2.js("() => window.__mcPreview.visible")
    assert ed2.js("() => window.__mcPreview.description().gauges[0].channel") == "weight"
