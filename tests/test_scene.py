"""motioncurves.scene: what a clip drives (the editor's 3-D preview, the notebook widget and the
Blender add-on draw it). The description and its evaluation are checked against Clip.sample and
against independent compositions (BVH as glTF nodes through io.bvh.skeleton_clip; glTF world
matrices by plain matrix products over the file's node tree)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import edit, measure, scene
from motioncurves import format as fmt
from motioncurves.io.bvh import read_bvh, skeleton_clip
from motioncurves.io.gltf import gltf_skeleton, read_gltf
from motioncurves.quaternion import euler_to_quaternion, rotation_angle

EXAMPLES = Path(mc.__file__).parent / "examples"
DATA = Path(__file__).parent / "data"
CESIUM = DATA / "gltf" / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
BVH = DATA / "bvh" / "bvh-python_test_freebvh.bvh"


def times_of(clip: mc.Clip) -> np.ndarray:
    return measure.dense_times(*clip.channels.values())


def loads(channels: dict, meta: dict | None = None, **top) -> mc.Clip:
    doc = {"motioncurves": 1, "channels": channels, **top}
    if meta is not None:
        doc["meta"] = meta
    return fmt.loads(json.dumps(doc))


def keyed(*pairs: tuple[float, float], **kw) -> dict:
    return {"keys": [{"t": t, "v": v} for t, v in pairs], **kw}


# -------------------------------------------------------------------------------------------------
# the naming convention
# -------------------------------------------------------------------------------------------------


def test_every_bundled_example_drives_objects() -> None:
    got = {}
    for path in sorted(EXAMPLES.glob("*.json")):
        s = scene.describe(fmt.load(path))
        assert s.source == "channels" and not s.notes, (path.name, s.notes)
        got[path.stem] = {o.name: (o.shape, o.parent, o.channels) for o in s.objects}
    assert got["bouncing_ball"] == {"ball": ("sphere", None, ("ball.tx", "ball.ty", "ball.sy"))}
    assert got["camera_move"]["camera"] == ("camera", None, ("camera.tz", "camera.tx", "camera.ry",
                                                             "camera.focal_length"))
    assert got["camera_move"]["subject"] == ("figure", None, ())
    assert got["rotating_prop"] == {"prop": ("propeller", None, tuple(f"prop.rotation.{c}" for c in "xyzw"))}
    assert got["blinking_light"] == {"light": ("light", None, ("light.intensity", "light.r", "light.g", "light.b"))}
    walk = got["walk_cycle"]
    assert walk["hips"][:2] == ("box", "root") and walk["arm_l"][:2] == ("box", "torso")
    assert walk["root"][2] == ("root.tz",) and walk["arm_l"][2] == ("arm_l.rx",)
    # the propeller's spin angle and blur drive nothing: labelled gauges
    prop = scene.describe(fmt.load(EXAMPLES / "rotating_prop.json"))
    assert [(g.channel, g.unit) for g in prop.gauges] == [("prop.spin", "degree"), ("prop.blur", None)]


def test_pose_equals_clip_sample_for_the_examples(numpy_path: None) -> None:
    # (numpy_path: the pose and clip.sample_dict evaluate the clip in two calls, compared bit for bit; with
    # fast=None the kernels' background load may finish between them, ~1e-15 from numpy)
    for path in sorted(EXAMPLES.glob("*.json")):
        clip = fmt.load(path)
        s = scene.describe(clip)
        t = times_of(clip)
        p = scene.pose(s, clip, t)
        vals = clip.sample_dict(t)
        for i, o in enumerate(s.objects):
            for k, d in enumerate(o.translate):
                want = vals[d.channel] * d.scale + d.offset if d else np.full(len(t), o.translation[k])
                np.testing.assert_array_equal(p.translation[i, :, k], want)
            for k, d in enumerate(o.resize):
                want = vals[d.channel] if d else np.full(len(t), o.scale[k])
                np.testing.assert_array_equal(p.scale[i, :, k], want)
    # spot checks of the meaning, by name
    clip = fmt.load(EXAMPLES / "camera_move.json")
    s = scene.describe(clip)
    t = times_of(clip)
    p = scene.pose(s, clip, t)
    v = clip.sample_dict(t)
    i = s.by_name["camera"]
    np.testing.assert_array_equal(p.translation[i], np.stack([v["camera.tx"], np.full(len(t), 1.6), v["camera.tz"]], 1))
    want = euler_to_quaternion(np.stack([np.zeros(len(t)), v["camera.ry"], np.zeros(len(t))], 1), "XYZ")
    assert rotation_angle(p.rotation[i], want).max() < 1e-15
    np.testing.assert_array_equal(p.focal_length[i], v["camera.focal_length"])
    clip = fmt.load(EXAMPLES / "rotating_prop.json")
    s = scene.describe(clip)
    t = times_of(clip)
    q = clip.channels["prop.rotation"].evaluate(t).T
    assert rotation_angle(scene.pose(s, clip, t).rotation[0], q).max() < 1e-15
    clip = fmt.load(EXAMPLES / "blinking_light.json")
    s = scene.describe(clip)
    t = times_of(clip)
    p, v = scene.pose(s, clip, t), clip.sample_dict(t)
    np.testing.assert_array_equal(p.intensity[0], v["light.intensity"])
    np.testing.assert_array_equal(p.color[0], np.stack([v["light.r"], v["light.g"], v["light.b"]], 1))


def test_hierarchy_composes_parent_first() -> None:
    clip = fmt.load(EXAMPLES / "walk_cycle.json")
    s = scene.describe(clip)
    t = times_of(clip)
    w = scene.world(s, scene.pose(s, clip, t))
    v = clip.sample_dict(t)
    hips = w[s.by_name["hips"], :, :3, 3]
    np.testing.assert_allclose(hips, np.stack([np.zeros(len(t)), v["hips.ty"], v["root.tz"]], 1), atol=1e-15)
    # the arm hangs from the torso (0, 0.3, 0) above the hips, at the shoulder (0.21, 0.18, 0)
    arm = w[s.by_name["arm_l"]]
    np.testing.assert_allclose(arm[:, :3, 3], hips + [0.21, 0.48, 0.0], atol=1e-14)
    a = np.radians(v["arm_l.rx"])
    np.testing.assert_allclose(arm[:, 1, 1], np.cos(a), atol=1e-15)
    np.testing.assert_allclose(arm[:, 2, 1], np.sin(a), atol=1e-15)


def test_convention_units_orders_aliases_and_gauges() -> None:
    clip = loads({
        "a.translateX": keyed((0, 100), (10, 200), unit="cm"),
        "a.rotation_euler.z": keyed((0, 0), (10, math.pi), unit="radian"),
        "a.rotateY": keyed((0, 30), (10, 60), rotation_order="ZYX"),
        "a.rotateX": keyed((0, 10), (10, -10), rotation_order="ZYX"),
        "lamp.color.g": keyed((0, 0.5)),
        "cam.focal_length": keyed((0, 35), (10, 85)),
        "weird": keyed((0, 1)),
        "a.opacity": keyed((0, 1)),
    })
    s = scene.describe(clip)
    a = s.object("a")
    assert a.translate[0] == scene.Driver("a.translateX", 0.01)
    assert a.rotate is not None and a.rotate.axes == "ZYX"
    assert [d.channel if d else None for d in a.rotate.drivers] == ["a.rotation_euler.z", "a.rotateY", "a.rotateX"]
    assert a.rotate.drivers[0].scale == 1.0 and a.rotate.drivers[1].scale == pytest.approx(math.pi / 180)
    assert s.object("lamp").shape == "light" and s.object("cam").shape == "camera"
    assert [g.channel for g in s.gauges] == ["weird", "a.opacity"]
    t = np.array([0.0, 2.5, 10.0])
    p = scene.pose(s, clip, t)
    v = clip.sample_dict(t)
    np.testing.assert_allclose(p.translation[s.by_name["a"], :, 0], v["a.translateX"] / 100, rtol=1e-15)
    ang = np.stack([v["a.rotation_euler.z"], np.radians(v["a.rotateY"]), np.radians(v["a.rotateX"])], 1)
    want = euler_to_quaternion(ang, "ZYX", degrees=False)
    assert rotation_angle(p.rotation[s.by_name["a"]], want).max() < 1e-15
    # a light's undriven colour components keep the rest colour (white); intensity 1
    np.testing.assert_array_equal(p.color[s.by_name["lamp"]], [[1.0, 0.5, 1.0]] * 3)
    np.testing.assert_array_equal(p.intensity[s.by_name["lamp"]], [1.0] * 3)


def test_conflicts_and_bad_meta_are_reported_not_dropped() -> None:
    clip = loads({"b.tx": keyed((0, 1)), "b.translateX": keyed((0, 2)), "b.rx": keyed((0, 3), rotation_order="XYZ"),
                  "b.ry": keyed((0, 3), rotation_order="YXZ")},
                 meta={"scene": {"objects": {"b": {"parent": "nobody", "shape": "teapot", "translation": [1, 2]},
                                             "c": {"parent": "d"}, "d": {"parent": "c"}}}})
    s = scene.describe(clip)
    notes = "\n".join(s.notes)
    assert "b.translateX" in notes and "already has" in notes
    assert "rotation_order 'YXZ' differs" in notes
    assert "no object 'nobody'" in notes and "unknown shape 'teapot'" in notes
    assert "expected 3 finite numbers" in notes and "cycle" in notes
    assert [g.channel for g in s.gauges] == ["b.translateX"]
    assert s.object("b").parent is None and s.object("b").shape == "box"
    # a cycle is broken: every object is drawn, parents before children
    order = [o.name for o in s.objects]
    for o in s.objects:
        assert o.parent is None or order.index(o.parent) < order.index(o.name)


# -------------------------------------------------------------------------------------------------
# BVH and glTF
# -------------------------------------------------------------------------------------------------


def test_bvh_joints_follow_the_files_channel_order_and_units() -> None:
    clip = read_bvh(BVH)
    s = scene.describe(clip)
    assert s.source == "bvh" and s.unit is None and not s.notes
    joints = clip.meta["bvh"]["joints"]
    assert [o.name for o in s.objects if not o.name.endswith(("_end", "_end2"))] == [j["name"] for j in joints]
    hips = s.object("mixamorig:Hips")
    # CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
    assert hips.rotate is not None and hips.rotate.axes == "ZYX"
    assert not s.gauges  # every channel drives a joint
    t = np.arange(0.0, 69.0)  # the frames (skeleton_clip slerps between them, BVH angles are linear)
    w = scene.world(s, scene.pose(s, clip, t))
    # independently: the same skeleton as glTF nodes (offsets + positions, quaternions per frame)
    g = skeleton_clip(clip, scale=1.0)
    sg = scene.describe(g)
    assert sg.source == "gltf"
    wg = scene.world(sg, scene.pose(sg, g, t))
    for o in s.objects:
        j = sg.by_name[o.name]
        np.testing.assert_allclose(w[s.by_name[o.name], :, :3, 3], wg[j, :, :3, 3], atol=1e-10 * s.size, rtol=0)
        np.testing.assert_allclose(w[s.by_name[o.name], :, :3, :3], wg[j, :, :3, :3], atol=1e-12, rtol=0)
    assert 150 < s.size < 400  # centimetres (a person walking a few steps)


def _gltf_world(tree: dict, clip: mc.Clip, t: float) -> dict[str, np.ndarray]:
    """World matrices by plain products down the file's node tree (glTF 2.0 section 3.5.3)."""
    vals = clip.sample_dict([t])
    nodes = {n["name"]: n for n in tree["nodes"]}

    def local(n: dict) -> np.ndarray:
        if "matrix" in n:
            return np.array(n["matrix"], float).reshape(4, 4).T
        name = n["name"]
        def comp(path: str, axes: str, rest: list[float]) -> list[float]:
            return [vals.get(f"{name}.{path}.{a}", [v])[0] for a, v in zip(axes, n.get(path, rest), strict=True)]

        tr, sc = comp("translation", "xyz", [0, 0, 0]), comp("scale", "xyz", [1, 1, 1])
        q = comp("rotation", "xyzw", [0, 0, 0, 1])
        x, y, z, w = np.array(q) / np.linalg.norm(q)
        r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        m = np.eye(4)
        m[:3, :3] = r * np.array(sc)
        m[:3, 3] = tr
        return m

    out: dict[str, np.ndarray] = {}

    def walk(name: str, parent: np.ndarray) -> None:
        out[name] = parent @ local(nodes[name])
        for c in nodes[name].get("children", []):
            walk(c, out[name])

    for r in tree["roots"]:
        walk(r, np.eye(4))
    return out


def test_gltf_nodes_drive_the_file_and_compose_as_the_specification_says() -> None:
    (clip,) = read_gltf(CESIUM).values()
    tree = gltf_skeleton(CESIUM)
    assert tree == clip.meta["gltf"]["skeleton"]
    s = scene.describe(clip, nodes=tree, file="/scene/CesiumMan.gltf")
    assert s.source == "gltf" and s.file == "/scene/CesiumMan.gltf" and not s.gauges and not s.notes
    driven = [o for o in s.objects if o.channels]
    assert len(driven) == 19 and all(o.node is not None for o in driven)
    for t in (0.0, 0.37, 1.1, 2.0):
        w = scene.world(s, scene.pose(s, clip, [t]))
        ref = _gltf_world(tree, clip, t)
        for o in s.objects:
            np.testing.assert_allclose(w[s.by_name[o.name], 0], ref[o.name], atol=1e-14, rtol=0)


def test_morph_weights_and_unknown_nodes(numpy_path: None) -> None:  # (bit for bit: one path)
    (clip,) = read_gltf(DATA / "gltf" / "SimpleMorph" / "glTF-Embedded" / "SimpleMorph.gltf").values()
    drawn = scene.describe(clip, file="/scene/SimpleMorph.gltf")
    (mesh,) = [o for o in drawn.objects if o.weights]
    assert [d.channel for d in mesh.weights] == [f"{mesh.name}.weights.0", f"{mesh.name}.weights.1"]
    assert not drawn.gauges
    p = scene.pose(drawn, clip, [0.5, 1.5])
    np.testing.assert_array_equal(p.weights[mesh.name], np.stack([clip.channels[f"{mesh.name}.weights.{k}"]([0.5, 1.5])
                                                                   for k in range(2)]))
    # without the file there is no mesh to morph: the weights are gauges
    bare = scene.describe(clip)
    assert [g.channel for g in bare.gauges] == [f"{mesh.name}.weights.0", f"{mesh.name}.weights.1"]
    # a channel naming a node the scene file does not have is said, and shown as a gauge
    other = mc.Clip({"Ghost.translation.x": clip.channels[f"{mesh.name}.weights.0"]}, meta=clip.meta)
    s = scene.describe(other)
    assert "no node 'Ghost'" in s.notes[0] and [g.channel for g in s.gauges] == ["Ghost.translation.x"]


# -------------------------------------------------------------------------------------------------
# motion paths
# -------------------------------------------------------------------------------------------------


def test_translation_targets_invert_the_parents_transform() -> None:
    clip = fmt.load(EXAMPLES / "walk_cycle.json")
    s = scene.describe(clip)
    for t in (3.0, 17.5, 40.0):  # 40: in the cycles after the keys
        target = np.array([0.4, 1.1, 2.0])
        vals = scene.translation_targets(s, clip, "hips", t, target)
        assert list(vals) == ["hips.ty"]  # hips is driven on Y only: it moves as near as it can
        root = scene.world(s, scene.pose(s, clip, [t]))[s.by_name["root"], 0]
        local = np.linalg.solve(root, np.append(target, 1))
        assert vals["hips.ty"] == pytest.approx(local[1], abs=1e-15)
    # an object turned and scaled by its parent: the keyed values put it exactly at the target
    clip = loads({"p.ry": keyed((0, 0), (10, 90)), "p.sx": keyed((0, 2)), "p.tx": keyed((0, 1)),
                  "c.tx": keyed((0, 0), (10, 1)), "c.ty": keyed((0, 0)), "c.tz": keyed((0, 0), (10, 3))},
                 meta={"scene": {"objects": {"c": {"parent": "p"}}}})
    s = scene.describe(clip)
    target = [0.3, -0.7, 1.9]
    vals = scene.translation_targets(s, clip, "c", 4.0, target)
    chans = dict(clip.channels)
    for n, v in vals.items():
        c = edit.insert_key(chans[n], 4.0)  # then keys 0, 4 (, 10): the new key is key 1
        chans[n] = edit.move_keys(c, [1], 0.0, v - c.keys[1].v)
    moved = clip.replace(channels=chans)
    w = scene.world(s, scene.pose(s, moved, [4.0]))[s.by_name["c"], 0, :3, 3]
    np.testing.assert_allclose(w, target, atol=1e-14)
    walk = fmt.load(EXAMPLES / "walk_cycle.json")
    with pytest.raises(ValueError, match="arm_l has no translation channel"):
        scene.translation_targets(scene.describe(walk), walk, "arm_l", 1.0, target)
