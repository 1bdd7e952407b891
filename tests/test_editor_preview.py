"""The editor's 3-D preview in real headless Chromium (WebGL2 through SwiftShader): what it draws at
the playhead is the clip's motioncurves.scene pose from Clip.sample, read back from the three.js
scene graph (window.__mcPreview), for every bundled example, a glTF scene (skinned, with its
file) and a BVH skeleton; dragging a motion-path point keys exactly the expected keys; selecting
in the view selects the object's channels; the toggle hides the view.

Skipped when Playwright or /usr/bin/chromium is missing (tests/editor_support.py). Set
MC_EDITOR_SHOTS to a folder to save screenshots.
"""

from __future__ import annotations

import base64
import json
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from editor_support import EXAMPLES, SHOTS, Editor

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


class PreviewEditor(Editor):
    """An editor page that is ready when the graph and the 3-D view are (it does not wait for
    the motion report, which these tests do not use)."""

    def open(self) -> None:
        self.page.goto(self.url)
        self.wait("() => !!(window.mcEditor?.ready && window.__mcPreview?.ready)")


@pytest.fixture
def opened(browser: Any) -> Any:
    eds: list[Editor] = []

    def open_(path: Path) -> Editor:
        ed = PreviewEditor(browser, path, preview=True)
        eds.append(ed)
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
    if name == "bvh":  # a MocapBank take (rotations Z X Y), its first 40 frames
        clip = read_bvh(DATA / "bvh" / "bvh-python_test_mocapbank.bvh", length_unit="cm")
        short = {n: c.with_keys(c.keys[:40]) for n, c in clip.channels.items()}
        fmt.save(clip.replace(channels=short), tmp / "mocap.json")
        return tmp / "mocap.json"
    shutil.copy(EXAMPLES / name, tmp / name)
    return tmp / name


def _times(clip: Any, name: str) -> np.ndarray:
    """measure.dense_times, and as many times between them off any regular grid (the draw
    models' approximated pieces split intervals in halves: their nodes are exact)."""
    t = measure.dense_times(*clip.channels.values())
    t = np.union1d(t, t[:-1] + 0.381966 * np.diff(t))
    if name in ("bvh", "CesiumMan"):  # many joints: a few key intervals at each end, into the extrapolation
        keys = np.unique(np.concatenate([c.times for c in clip.channels.values()]))
        lo, hi = keys[min(3, len(keys) - 1)], keys[max(len(keys) - 3, 0)]
        span = keys[-1] - keys[0]
        t = t[((t <= lo) | (t >= hi)) & (t >= keys[0] - span / 10) & (t <= keys[-1] + span / 10)]
    return t


def _snapshot_array(objs: list[dict]) -> np.ndarray:
    """A snapshot as poseAt's rows (position, quaternion, scale, world, intensity, colour, focal)."""
    rows = []
    for o in objs:
        light = o["light"] or {}
        rows.append([*o["position"], *o["quaternion"], *o["scale"], *o["world"], light.get("intensity", np.nan),
                     *light.get("color", [np.nan] * 3), np.nan if o["focal"] is None else o["focal"]])
    return np.array(rows, dtype=float)


def _compare(clip: Any, desc: dict[str, Any], names: list[str], times: np.ndarray, drawn: np.ndarray,
             weights: list[list[dict]] | None = None) -> dict[str, float]:
    """Worst differences between what the page drew (``drawn``: times x objects x 31, in the
    order of ``names``) and the scene's pose from Clip.sample."""
    s = scene.describe(clip, nodes=desc.get("_nodes"))
    p = scene.pose(s, clip, times)
    w = scene.world(s, p)
    idx = np.array([s.by_name[n] for n in names])
    size = desc["size"]
    # undriven glTF nodes keep the file's rest pose (three.js decomposes it; the world matrix is compared)
    local = np.array([bool(s.objects[i].channels) or desc["source"] != "gltf" for i in idx])
    pos, quat, scl = drawn[..., 0:3], drawn[..., 3:7], drawn[..., 7:10]
    wm = drawn[..., 10:26].reshape(len(times), len(names), 4, 4).transpose(0, 1, 3, 2)
    ref_t = p.translation[idx].transpose(1, 0, 2)
    ref_q = p.rotation[idx].transpose(1, 0, 2)
    ref_s = p.scale[idx].transpose(1, 0, 2)
    ref_w = w[idx].transpose(1, 0, 2, 3)
    ang = rotation_angle(quat.reshape(-1, 4), ref_q.reshape(-1, 4)).reshape(len(times), len(names))
    worst = {
        "position": float(np.abs(pos - ref_t)[:, local].max() / size),
        "world_position": float(np.abs(wm[..., :3, 3] - ref_w[..., :3, 3]).max() / size),
        "rotation": float(ang[:, local].max()),
        "world_matrix": float(np.abs(wm[..., :3, :3] - ref_w[..., :3, :3]).max()),
        "other": float(np.abs(scl - ref_s)[:, local].max()),
    }
    lights = ~np.isnan(drawn[0, :, 26])
    if lights.any():
        ref_i = p.intensity[idx].T[:, lights]
        ref_c = p.color[idx].transpose(1, 0, 2)[:, lights]
        worst["other"] = max(worst["other"], float(np.abs(drawn[:, lights, 26] - ref_i).max()),
                             float(np.abs(drawn[:, lights, 27:30] - ref_c).max()))
    cams = ~np.isnan(drawn[0, :, 30])
    if cams.any():
        ref_f = p.focal_length[idx].T[:, cams]
        worst["other"] = max(worst["other"], float((np.abs(drawn[:, cams, 30] - ref_f) / ref_f).max()))
    for k, objs in enumerate(weights or []):  # morph weights, read from the meshes
        for o in objs:
            if o["name"] not in p.weights:
                continue
            for mw in o["weights"] or []:
                if mw is not None:
                    worst["other"] = max(worst["other"], float(np.abs(np.array(mw) - p.weights[o["name"]][:, k]).max()))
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
        ed.wait("([n, t]) => { const d = window.__mcPreview.drawn(); return d.count > n && d.t === t }",
                [before, f / per])
        drawn.append(ed.js("() => window.__mcPreview.snapshot()"))
        times.append(f / per)
    names = [o["name"] for o in drawn[0]]
    worst = _compare(clip, desc, names, np.array(times), np.stack([_snapshot_array(d) for d in drawn]), drawn)
    # and densely: every break, 8 points per interval, both sides of each, into the extrapolation
    t = _times(clip, name)
    raw = base64.b64decode(ed.js("(t) => window.__mcPreview.poseAt(t, true)", [float(x) for x in t]))
    dense = np.frombuffer(raw, dtype="<f8").reshape(len(t), len(names), 31)
    for k, v in _compare(clip, desc, names, t, dense).items():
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
    want = {n: len(clip.channels[n].keys) for n in ("ball.tx", "ball.ty", "ball.sy")}
    assert {n: len(v) for n, v in sel.items()} == want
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
    ed.page.reload()
    ed.wait("() => !!(window.mcEditor && window.mcEditor.ready && window.__mcPreview && window.__mcPreview.ready)")
    ed.idle()
    assert not ed.js("() => window.__mcPreview.visible")
    ed.page.click("#tg-preview")
    assert ed.js("() => window.__mcPreview.visible")
    # a clip that drives nothing (only gauges) opens with the view hidden unless asked
    other = tmp_path / "plain.json"
    other.write_text(json.dumps({"motioncurves": 1, "channels": {"weight": {"keys": [{"t": 0, "v": 1}]}}}))
    ed2 = opened(other)
    assert not ed2.js("() => window.__mcPreview.visible")
    assert ed2.js("() => window.__mcPreview.description().gauges[0].channel") == "weight"


_PATH_ON_SCREEN = """() => {
  const pv = window.__mcPreview, r = pv.pv.canvas.getBoundingClientRect();
  const pts = pv.path().frames.map((f) => pv.pathPoint(f));
  const xs = pts.map((q) => q.x), ys = pts.map((q) => q.y);
  return { box: [r.left, r.top, r.right, r.bottom], x: [Math.min(...xs), Math.max(...xs)],
           y: [Math.min(...ys), Math.max(...ys)] };
}"""


def test_the_view_frames_its_objects_when_it_opens_and_on_home(browser: Any, tmp_path: Path) -> None:
    """Opened hidden and shown later (framed while it had no size), the view frames the ball's
    whole motion for its shape, until the user moves the camera; Home frames the objects over
    the clip, not the ground grid around them."""
    shutil.copy(EXAMPLES / "bouncing_ball.json", tmp_path / "ball.json")
    ed = Editor(browser, tmp_path / "ball.json", preview=False)
    try:
        ed.wait("() => window.__mcPreview && window.__mcPreview.ready")
        ed.page.click("#tg-preview")
        ed.wait("() => window.__mcPreview.visible")
        ed.js("() => window.__mcPreview.select('ball')")
        ed.wait("() => window.__mcPreview.path().frames.length > 60")

        def framed(how: str) -> None:
            got = ed.js(_PATH_ON_SCREEN)
            (x0, y0, x1, y1), (a, b), (c, d) = got["box"], got["x"], got["y"]
            assert x0 <= a and b <= x1 and y0 <= c and d <= y1, (how, got)  # every frame of the path in view
            assert b - a > 0.5 * (x1 - x0), (how, got)  # and not lost in the middle of the view

        framed("shown")
        ed.js("() => window.__mcPreview.pv.setWidth(520)")  # a wider view: framed again
        ed.wait("() => Math.abs(window.__mcPreview.pv.camera.aspect - window.__mcPreview.pv.framedAspect) < 1e-6")
        framed("resized")
        box = ed.page.locator(".pv-canvas").bounding_box()
        assert box is not None
        ed.page.mouse.click(box["x"] + 8, box["y"] + box["height"] - 8)
        ed.page.keyboard.press("Home")
        framed("Home")
        assert not ed.errors, ed.errors
    finally:
        ed.close()


def test_the_3d_view_shows_the_counters_frame_at_every_step_of_playback(opened: Any, tmp_path: Path) -> None:
    """While playing, the 3-D view poses and draws the frame the timeline chose in the same
    animation frame as the frame counter's text is set (App.drawNow's frame): at every step its
    "frame N" label, the time it posed and the frame it drew equal the counter's (it was drawn at
    the next animation frame, so under load it showed frame 43 beside the counter's 48)."""
    ed = opened(_case("bouncing_ball.json", tmp_path))
    page = ed.page
    ed.js("""() => {
      const tl = window.mcEditor.timeline, pv = window.__mcPreview;
      window.__steps = [];
      tl.subscribe((ev) => {
        if (ev === "playhead" && tl.playing) {
          const d = pv.drawn();
          window.__steps.push([tl.frame, tl.time, d.t, d.hud || pv.pv.hud.textContent,
                               document.getElementById("fc-frame").textContent]);
        }
      });
    }""")
    page.mouse.move(600, 400)
    page.keyboard.press("Space")
    page.wait_for_function("() => window.__steps.length >= 12", timeout=60_000)
    page.keyboard.press("Space")
    steps = ed.js("() => window.__steps")
    assert len({s[0] for s in steps}) >= 6  # it played
    for frame, time_, drawn_t, hud, counter in steps:
        assert counter == str(frame), (frame, counter)
        assert hud.split("·")[0].strip() == f"frame {frame}", (frame, hud)
        assert drawn_t == time_, (frame, drawn_t, time_)
