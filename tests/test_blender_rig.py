"""The Blender add-on on armatures (a BVH skeleton, the glTF skin CesiumMan), lights, cameras, a Maya
.anim file, and the editor's live reload, as real Blender evaluates them.

What Blender does is recorded by tests/reference/blender_rig_in_bpy.py running the built extension
inside ``bpy==4.5.15``; the record is checked here against ``motioncurves sample`` (each F-curve on
its channel's dense grid) and :func:`motioncurves.scene.world` (the posed skeleton): the committed
record (tests/data/blender/rig_in_bpy.json.gz, made by that script) always, and a live one where
``MOTIONCURVES_BPY_PYTHON`` names a Python with bpy (``.ci/run`` sets it up).
"""

from __future__ import annotations

import base64
import gzip
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import io as mcio
from motioncurves import scene
from motioncurves.blender_addon import mapping, rig
from motioncurves.measure import dense_times, deviation

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = Path(mc.__file__).parent / "examples"
DATA = Path(__file__).parent / "data"
RECORD = DATA / "blender" / "rig_in_bpy.json.gz"
SCRIPT = Path(__file__).parent / "reference" / "blender_rig_in_bpy.py"
BVH = DATA / "bvh" / "npybvh_example_cmu.bvh"
CESIUM = DATA / "gltf" / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
ANIM = DATA / "blender" / "studiolibrary_anim.anim"
FILES = [BVH, CESIUM, EXAMPLES / "blinking_light.json", EXAMPLES / "camera_move.json", ANIM]
BY_NAME = {p.name: p for p in FILES}
#: Blender evaluates in float32: agreement within this fraction of the channel's range
FLOAT32 = 1e-4


def _cli(*argv: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    return subprocess.run([sys.executable, "-m", "motioncurves", *argv], capture_output=True, text=True, env=env,
                          timeout=300)


def _f32(text: str) -> np.ndarray:
    return np.frombuffer(base64.b64decode(text), np.float32).astype(float)


def _live_record(tmp: Path) -> dict[str, Any]:
    py = os.environ.get("MOTIONCURVES_BPY_PYTHON")
    if not py or not Path(py).exists():
        pytest.skip("no Blender to run (set MOTIONCURVES_BPY_PYTHON to a Python with bpy==4.5.15; .ci/run does): "
                    "the committed record is checked instead")
    out = tmp / "motioncurves_blender.zip"
    assert _cli("blender-addon", "-o", str(out)).returncode == 0
    rec = tmp / "record.json.gz"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["BLENDER_USER_RESOURCES"] = str(tmp / "blender-user")
    p = subprocess.run([py, str(SCRIPT), str(out), str(rec), *map(str, FILES)], capture_output=True, text=True,
                       env=env, timeout=900, cwd=tmp)
    assert p.returncode == 0, (p.stdout[-2000:], p.stderr[-4000:])
    return json.loads(gzip.decompress(rec.read_bytes()))


@pytest.fixture(scope="module", params=["committed", "live"])
def record(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    if request.param == "committed":
        return json.loads(gzip.decompress(RECORD.read_bytes()))
    return _live_record(tmp_path_factory.mktemp("bpy-rig"))


def _rig(path: Path, clip: mc.Clip) -> rig.Rig | None:
    return rig.rig_of(clip, path.stem, rig.skin_joints(path))


# -------------------------------------------------------------------------------------------------
# the pure parts
# -------------------------------------------------------------------------------------------------


def _axis(a: str, angle: float) -> np.ndarray:
    c, s_ = np.cos(angle), np.sin(angle)
    i, j = {"X": (1, 2), "Y": (2, 0), "Z": (0, 1)}[a]
    m = np.eye(3)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s_, s_, c
    return m


def _quat_matrix(q: np.ndarray) -> np.ndarray:
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_blender_euler_modes_are_the_composition_order_reversed() -> None:
    """Blender's Euler mode names the axis acting first (``XYZ``: R = Rz Ry Rx); a clip's
    ``rotation_order`` is the composition order (R = R_o0 R_o1 R_o2, as BVH and the 3-D view
    compose it): the mode is the order reversed, checked on matrices."""
    from motioncurves.quaternion import euler_to_quaternion

    rng = np.random.default_rng(19)
    for order in ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"):
        mode = rig.blender_euler_mode(order)
        assert mode == order[::-1]
        for angles in rng.uniform(-170, 170, (5, 3)):
            ours = _quat_matrix(euler_to_quaternion(angles, order)[0])
            by_axis = {a: np.radians(angles[order.index(a)]) for a in "XYZ"}
            first, second, third = (_axis(a, by_axis[a]) for a in mode)
            theirs = third @ second @ first
            assert np.allclose(ours, theirs, atol=1e-12), (order, mode)
    assert rig.blender_euler_mode("ZX") == "XYZ" and rig.blender_euler_mode("ZXZ") is None


def test_a_bvh_rig_keeps_each_channel_as_the_pose_bones_property() -> None:
    clip = mcio.read_any(BVH)
    r = _rig(BVH, clip)
    assert r is not None and r.source == "bvh" and len(r.bones) == len(clip.meta["bvh"]["joints"])
    planned = mapping.plan_import(clip, BVH.stem, rig=r)
    assert set(planned.fcurves) == {BVH.stem} and planned.object_types == {BVH.stem: "ARMATURE"}
    targets = {t.channel: t for t, _ in planned.fcurves[BVH.stem]}
    assert set(targets) == set(clip.names)
    hips = clip.meta["bvh"]["joints"][0]["name"]
    assert targets[f"{hips}.Xposition"].data_path == f'pose.bones["{hips}"].location'
    assert targets[f"{hips}.Zrotation"].data_path == f'pose.bones["{hips}"].rotation_euler'
    assert targets[f"{hips}.Zrotation"].index == 2 and targets[f"{hips}.Zrotation"].scale == pytest.approx(np.pi / 180)
    assert not [n for n, rep in planned.reports.items() if any("over the tolerance" in x for x in rep["notes"])]


def _blender_pose(r: rig.Rig, clip: mc.Clip, times: np.ndarray) -> dict[str, np.ndarray]:
    r"""Blender's posed bone matrices (armature space) of ``r`` driven by ``clip`` (the channels as
    the F-curves hold them): :math:`P_c = P_p R_p^{-1} R_c B_c`, the rest matrix :math:`R = T(H) A`,
    the basis :math:`B = T(\mathrm{location}) R(\mathrm{rotation}) S(\mathrm{scale})`."""
    from motioncurves.blender_addon import bonespace
    from motioncurves.quaternion import euler_to_quaternion

    n = len(times)
    out: dict[str, np.ndarray] = {}
    rests: dict[str, np.ndarray] = {}
    for b in r.bones:
        rest = np.eye(4)
        w, x, y, z = b.rest
        rest[:3, :3], rest[:3, 3] = _quat_matrix(np.array([x, y, z, w])), b.head
        rests[b.name] = rest
        pos = [clip.channels.get(c) for c in bonespace._position_names(r.source, b.name)]
        loc = np.stack([np.asarray(c(times), float) if c is not None else np.full(n, b.location[i])
                        for i, c in enumerate(pos)], axis=1)
        if r.source == "bvh":
            rot = [clip.channels.get(c) for c in bonespace._rotation_names(b.name)]
            order = b.rotation_mode[::-1]
            if any(c is not None for c in rot):
                by = {a: (np.asarray(c(times), float) if c is not None else np.zeros(n))
                      for a, c in zip("XYZ", rot, strict=True)}
                q = euler_to_quaternion(np.stack([by[a] for a in order], axis=1), order)
            else:
                q = np.tile([0.0, 0.0, 0.0, 1.0], (n, 1))
            sc = np.ones((n, 3))
        else:
            qc = clip.channels.get(f"{b.name}.rotation")
            w, x, y, z = b.rotation
            q = np.asarray(qc(times), float) if qc is not None else np.tile([x, y, z, w], (n, 1))
            scs = [clip.channels.get(f"{b.name}.scale.{a}") for a in "xyz"]
            sc = np.stack([np.asarray(c(times), float) if c is not None else np.full(n, b.scale[i])
                           for i, c in enumerate(scs)], axis=1)
        q = q / np.linalg.norm(q, axis=1, keepdims=True)
        basis = np.tile(np.eye(4), (n, 1, 1))
        basis[:, :3, :3] = np.stack([_quat_matrix(v) for v in q]) * sc[:, None, :]
        basis[:, :3, 3] = loc
        local = rest @ basis
        out[b.name] = local if b.parent is None else out[b.parent] @ np.linalg.inv(rests[b.parent]) @ local
    return out


@pytest.mark.parametrize("path", [BVH, CESIUM], ids=["bvh", "gltf"])
def test_bones_point_at_their_children_and_the_pose_is_the_files_skeleton(path: Path) -> None:
    """The rest pose: every bone's tail at its one child's head (several: their mean; none: along
    its parent). The pose: Blender's posing of those bones by the re-expressed channels
    (bonespace.to_bone_frames, what the F-curves hold) against motioncurves.scene.world of the
    file's own channels, on the dense grid of every channel: each bone is its joint's world
    transform turned by its rest orientation, positions within 1e-6 of the skeleton's extent and
    rotations within the Euler conversions' measured error."""
    from motioncurves.blender_addon import bonespace

    clip = mcio.read_any(path)
    r = _rig(path, clip)
    assert r is not None and not r.notes, r.notes
    kids: dict[str, list[str]] = {}
    for b in r.bones:
        if b.parent:
            kids.setdefault(b.parent, []).append(b.name)
    heads = {b.name: np.asarray(b.head) for b in r.bones}
    least = max(0.02 * float(np.max(np.ptp(np.array(list(heads.values())), axis=0))), 1e-3)  # (nearer: not counted)
    pointed = 0
    for b in r.bones:
        w, x, y, z = b.rest
        axis = _quat_matrix(np.array([x, y, z, w]))[:, 1]
        tail = np.asarray(b.tail)
        assert np.allclose(np.linalg.norm(tail - heads[b.name]) * axis, tail - heads[b.name], atol=1e-9), b.name
        away = [c for c in kids.get(b.name, []) if np.linalg.norm(heads[c] - heads[b.name]) > least]
        if len(away) == 1:
            assert np.allclose(tail, heads[away[0]], atol=1e-9), (b.name, tail, heads[away[0]])
            pointed += 1
    assert pointed >= len(r.bones) // 2
    turned, bones, err = bonespace.to_bone_frames(clip, r)
    assert len(bones) >= len(r.bones) // 2
    times = dense_times(*clip.channels.values(), *turned.channels.values())
    got = _blender_pose(r, turned, times)
    s = scene.describe(clip)
    index = {o.name: i for i, o in enumerate(s.objects)}
    world = scene.world(s, scene.pose(s, clip, times))
    extent = max(float(np.ptp(world[:, :, :3, 3])), 1e-3)
    worst_pos = worst_rot = 0.0
    for b in r.bones:
        w, x, y, z = b.rest
        ref = world[index[b.name]]
        worst_pos = max(worst_pos, float(np.max(np.abs(got[b.name][:, :3, 3] - ref[:, :3, 3]))) / extent)
        want = ref[:, :3, :3] @ _quat_matrix(np.array([x, y, z, w]))
        worst_rot = max(worst_rot, float(np.max(np.abs(got[b.name][:, :3, :3] - want))))
    # a rotation error eps (radians) moves a joint by at most eps times its distance from the root;
    # a scale that is uniform only to within `spread` (glTF's float32 1s) is off by that in a turned frame
    spread = max([float(np.max(np.ptp(np.stack([np.asarray(clip[f"{b.name}.scale.{a}"](times)) for a in "xyz"]),
                                      axis=0))) for b in r.bones if f"{b.name}.scale.x" in clip.channels] + [0.0])
    assert worst_rot <= 1e-9 + 2 * (err + spread) * len(r.bones), (worst_rot, err, spread)
    assert worst_pos <= 1e-9 + 2 * (err + spread) * len(r.bones), (worst_pos, err, spread)
    print(f"{path.name}: {len(bones)} bones turned, rotation {worst_rot:.2g}, position {worst_pos:.2g} of the extent "
          f"(Euler conversions {np.degrees(err):.2g} deg, scale spread {spread:.2g})")
    # and the way back gives the file's channels (the export)
    back, back_err = bonespace.from_bone_frames(turned, bones)
    for name, ch in clip.channels.items():
        if isinstance(ch, mc.QuaternionCurve):
            from motioncurves.measure import angle_deviation

            assert angle_deviation(ch, back[name], dense_times(ch, back[name])).value <= 1e-9, name
        else:
            t = dense_times(ch, back[name])
            span = max(float(np.ptp(np.asarray(ch(t)))), 1e-3)
            assert deviation(ch, back[name], t).value <= 1e-9 * span + np.degrees(err + back_err) * 2, name


def test_light_and_camera_channels_drive_their_data() -> None:
    light = mapping.plan_import(mc.load(EXAMPLES / "blinking_light.json"), "f")
    assert light.object_types == {"light": "LIGHT"}
    assert [(t.id_type, t.data_path, t.index) for t, _ in light.fcurves["light"]] == [
        ("LIGHT", "energy", 0), ("LIGHT", "color", 0), ("LIGHT", "color", 1), ("LIGHT", "color", 2)]
    cam = mapping.plan_import(mc.load(EXAMPLES / "camera_move.json"), "f")
    lens = next(t for t, _ in cam.fcurves["camera"] if t.channel == "camera.focal_length")
    assert (lens.id_type, lens.data_path, lens.scale) == ("CAMERA", "lens", 1.0)
    # an existing object of another type keeps them as custom properties, and says so
    kept = mapping.plan_import(mc.load(EXAMPLES / "camera_move.json"), "f", existing={"camera": "MESH"})
    lens = next(t for t, _ in kept.fcurves["camera"] if t.channel == "camera.focal_length")
    assert (lens.id_type, lens.data_path) == ("OBJECT", '["focal_length"]')
    assert any("is not a camera" in n for n in kept.notes)
    # and the default names read them back
    assert mapping.default_name("L", "energy", 0, "LIGHT") == ("L.intensity", {})
    assert mapping.default_name("C", "lens", 0, "CAMERA") == ("C.focal_length", {"unit": "millimeter"})
    assert mapping.default_name("A", 'pose.bones["Hips"].location', 1) == ("Hips.location.y", {})


def test_euler_fcurves_made_in_blender_export_with_their_rotation_order() -> None:
    """An animator's own F-curves (no import plan): an object's and a pose bone's Euler angles are
    exported with the rotation_order of their rotation_mode, so motioncurves composes them as
    Blender does; a bone's F-curves are named after the bone."""
    key = {"co": [1.0, 0.5], "handle_left": [0.0, 0.5], "handle_right": [2.0, 0.5], "handle_left_type": "AUTO_CLAMPED",
           "handle_right_type": "AUTO_CLAMPED", "interpolation": "BEZIER", "easing": "AUTO", "back": 1.70158,
           "amplitude": 0.8, "period": 4.1}
    data = {"keyframes": [key, {**key, "co": [9.0, 1.5], "handle_left": [8.0, 1.5], "handle_right": [10.0, 1.5]}],
            "extrapolation": "CONSTANT", "auto_smoothing": "NONE", "cycles": None, "modifiers": []}
    clip, _ = mapping.clip_from_objects({
        "Rig": (None, [('pose.bones["Arm"].rotation_euler', 0, data, "OBJECT", "YXZ"),
                       ('pose.bones["Arm"].location', 1, data, "OBJECT", "YXZ")]),
        "Cube": (None, [("rotation_euler", 2, data, "OBJECT", "XYZ"),
                        ("rotation_euler", 1, data, "OBJECT", "QUATERNION")]),
    }, 24.0)
    assert clip["Arm.rotation_euler.x"].rotation_order == "ZXY" and clip["Arm.rotation_euler.x"].unit == "radian"
    assert clip["Arm.location.y"].rotation_order is None
    assert clip["Cube.rotation_euler.z"].rotation_order == "ZYX"
    assert clip["Cube.rotation_euler.y"].rotation_order is None, "no Euler mode: no order claimed"


# -------------------------------------------------------------------------------------------------
# what real Blender does
# -------------------------------------------------------------------------------------------------


def test_blender_installed_the_extension_and_imported_every_file(record: dict[str, Any]) -> None:
    assert record["blender"].startswith("4.5") and not record["scipy"] and not record["scipy_imported"]
    assert record["install"]["result"] == ["FINISHED"] and all(record["install"]["operators"])
    assert set(record["files"]) == set(BY_NAME)
    assert all(r["result"] == ["FINISHED"] for r in record["files"].values())


def _sampled(path: Path, times: np.ndarray, clip: mc.Clip) -> dict[str, np.ndarray]:
    per = clip.fps if clip.time_unit == "second" else 1.0
    p = _cli("sample", str(path), "--times=" + ",".join(repr(float(x)) for x in times / per))
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    return {n: np.asarray([np.nan if v is None else v for v in vals], float) for n, vals in doc["channels"].items()}


@pytest.mark.parametrize("name", sorted(BY_NAME))
def test_blender_evaluates_the_fcurves_as_motioncurves_samples(record: dict[str, Any], name: str,
                                                              tmp_path: Path) -> None:
    """fcurve.evaluate on each channel's whole dense grid (every key, >= 8 points per interval,
    one-sided limits, two periods of extrapolation) against ``motioncurves sample`` of what the
    F-curve holds (a skeleton's channels in its bones' frames: ``mapping.written_channels``,
    saved and sampled)."""
    rec, path = record["files"][name], BY_NAME[name]
    clip = mcio.read_any(path)
    r = _rig(path, clip)
    if r is not None:
        written = tmp_path / "written.json"
        mc.save(mapping.written_channels(clip, r)[0], written)
        path, clip = written, mc.load(written)
    planned = mapping.plan_import(clip, path.stem, rig=r)
    kinds = {o: e["type"] for o, e in rec["objects"].items() if e["fcurves"]}
    assert kinds == {o: t for o, t in planned.object_types.items()}, "objects created as lights, cameras, armatures"
    fcs = [fc for e in rec["objects"].values() for fc in e["fcurves"]]
    want = {(t.id_type, t.data_path, t.index): t for v in planned.fcurves.values() for t, _ in v}
    for fc in fcs:
        t = want[(fc["id_type"], fc["data_path"], fc["index"])]
        assert (fc["channel"], fc["scale"]) == (t.channel, pytest.approx(t.scale, rel=1e-12))
    times = np.unique(np.concatenate([_f32(fc["times"]) for fc in fcs]))
    sampled = _sampled(path, times, clip)
    reports = planned.reports
    worst = 0.0
    for fc in fcs:
        t = _f32(fc["times"])
        ch = fc["channel"]
        assert len(t) >= 9 * (fc["keys"] - 1) if fc["keys"] > 1 else len(t) >= 1
        ref = sampled[ch][np.searchsorted(times, t)]
        got = _f32(fc["values"]) / fc["scale"]
        span = max(float(np.ptp(ref)), 1e-3)
        rep = reports[ch]
        exact = not any("over the tolerance" in n for n in rep["notes"])
        if rep.get("rotation_error") is not None:  # a baked quaternion's component: its measured raw error
            exact = False
        # float32: 1e-4 of the range, and the rounding of the value itself (a flat channel at 2.6)
        rounding = float(np.max(np.abs(ref))) * 2.0 ** -23
        allowed = FLOAT32 * span + rounding + (0.0 if exact else rep["max_error"])
        err = np.abs(got - ref)
        assert np.max(err) <= allowed, (ch, float(np.max(err)), float(t[np.argmax(err)]), rep["notes"])
        if exact:
            worst = max(worst, (float(np.max(err)) - rounding) / span)
    assert worst <= FLOAT32


def test_the_posed_armatures_are_the_files_skeletons(record: dict[str, Any]) -> None:
    """Blender's evaluated pose (every bone's armature-space matrix after frame_set) against
    motioncurves.scene.world of the same clip: the hierarchy, the rest offsets, the rotation modes
    (BVH's order reversed) and the static glTF rest transforms are right."""
    for path in (BVH, CESIUM):
        rec = record["files"][path.name]
        clip = mcio.read_any(path)
        (arm,) = [e for e in rec["objects"].values() if e["type"] == "ARMATURE"]
        pose = arm["pose"]
        frames = np.asarray(pose["frames"])
        per = clip.fps if clip.time_unit == "second" else 1.0
        s = scene.describe(clip)
        index = {o.name: i for i, o in enumerate(s.objects)}
        world = scene.world(s, scene.pose(s, clip, frames.astype(np.float32).astype(float) / per))
        got = _f32(pose["matrices"]).reshape(len(frames), len(pose["bones"]), 3, 4)
        extent = max(float(np.ptp(world[:, :, :3, 3])), 1e-3)
        planned = mapping.plan_import(clip, path.stem, rig=_rig(path, clip))
        # the rotation Blender blends from baked quaternion components is off by what the import reports
        rot_err = max([np.radians(r["rotation_error"]) for r in planned.reports.values()
                       if r.get("rotation_error") is not None] + [0.0])
        r = _rig(path, clip)
        assert r is not None
        rot_err += mapping.written_channels(clip, r)[2]  # (and the Euler re-expression's measured error)
        for b, bone in enumerate(pose["bones"]):
            w, x, y, z = r.bone(bone).rest
            turn = _quat_matrix(np.array([x, y, z, w]))  # (the bone is its joint turned by its rest orientation)
            ref = world[index[bone]][:, :3, :].copy()
            ref[:, :, :3] = ref[:, :, :3] @ turn
            d = np.abs(got[:, b] - ref)
            rot = float(np.max(d[:, :, :3]))
            pos = float(np.max(d[:, :, 3])) / extent
            # a rotation error eps moves a joint by at most eps * (the distance from the root)
            assert rot <= 2e-4 + 2 * rot_err * len(pose["bones"]), (path.name, bone, rot)
            assert pos <= 1e-4 + 2 * rot_err * len(pose["bones"]), (path.name, bone, pos)
        for bone, e in arm["bones"].items():
            rest = np.asarray(e["rest"])
            w, x, y, z = r.bone(bone).rest
            assert np.allclose(rest[:3, :3], _quat_matrix(np.array([x, y, z, w])), atol=1e-6), (
                bone, "Blender's rest orientation is the rig's (the bone points at its child)")
            assert np.allclose(rest[:3, 3], r.bone(bone).head, atol=1e-5 * extent), bone
        if path == BVH:
            for j in clip.meta["bvh"]["joints"]:
                order = "".join(c[0] for c in j["channels"] if c.endswith("rotation"))
                assert arm["bones"][j["name"]]["rotation_mode"] == order[::-1]
        else:
            assert all(e["rotation_mode"] == "QUATERNION" for e in arm["bones"].values())


def test_what_a_bone_cannot_keep_is_reported_in_the_info_area(record: dict[str, Any]) -> None:
    rec = record["files"][CESIUM.name]
    planned = mapping.plan_import(mcio.read_any(CESIUM), CESIUM.stem, rig=_rig(CESIUM, mcio.read_any(CESIUM)))
    over = sorted({n.rpartition(".")[0] for n, r in planned.reports.items() if r.get("rotation_error")
                   and any("over the tolerance" in x for x in r["notes"])})
    assert over, "CesiumMan's slerped rotations are baked: Blender blends components"
    for q in over:
        assert any(line.startswith(f"Warning: {q}: not exact in Blender, rotation off by") for line in rec["report"]), q
    e = record["euler_bone"]
    assert e["result"] == ["FINISHED"] and e["rotation_mode"] == "QUATERNION" and e["armatures"] == ["CesiumMan"]
    assert "Info: bone 'node2': rotation_mode XYZ set to QUATERNION (the clip's quaternion)" in e["report"]


@pytest.mark.parametrize("name", sorted(BY_NAME))
def test_the_export_gives_the_clip_back(record: dict[str, Any], name: str) -> None:
    rec = record["files"][name]
    assert rec["export"]["result"] == ["FINISHED"]
    original = mcio.read_any(BY_NAME[name])
    planned = mapping.plan_import(original, BY_NAME[name].stem, rig=_rig(BY_NAME[name], original))
    doc = rec["export"]["document"]
    back = mc.format.clip_from_dict(doc)
    assert set(rec["export"]["names"]) == set(original.channels)
    assert set(back.channels) <= set(original.channels) and back.channels
    assert back.time_unit == original.time_unit and back.fps == pytest.approx(original.fps, rel=1e-6)
    for ch, b in back.channels.items():
        a = original.channels[ch]
        assert type(a) is type(b), ch
        if isinstance(a, mc.QuaternionCurve):
            from motioncurves.measure import angle_deviation

            rep = planned.reports[f"{ch}.w"]
            d = angle_deviation(a, b, dense_times(a, b))
            assert np.degrees(d.value) <= rep["rotation_error"] * 1.01 + 1e-3, (ch, np.degrees(d.value), rep)
            continue
        rep = planned.reports[ch]
        over = rep["max_error"] if any("over the tolerance" in n for n in rep["notes"]) else 0.0
        if any(k.interp == "step_next" for k in a.keys):
            assert [k.interp for k in b.keys] == [k.interp for k in a.keys], ch
            over = 0.0
        t = dense_times(a, b)
        span = max(float(np.ptp(np.asarray(a(t)))), 1e-3)
        assert deviation(a, b, t).value <= FLOAT32 * span + over, ch
        assert getattr(b, "unit", None) == getattr(a, "unit", None), ch


def test_the_editor_applies_what_it_saves_live(record: dict[str, Any]) -> None:
    """Open in motioncurves editor registers a bpy.app.timers function that applies each save; the
    test runs that function as the timer would (bpy as a module has no event loop to fire timers)."""
    e = record["live"]
    assert e["edit"] == ["FINISHED"] and e["registered"] and e["unregistered"]
    assert e["idle"] == 0.5 and e["reloads_idle"] == 0, "nothing saved: nothing applied"
    assert all(r["ok"] for r in e["replies"]), e["replies"]
    before, after = e["before"], e["after"]
    assert after[1][0] == pytest.approx(before[1][0] + 2.0, abs=1e-5)
    assert after[1][1] == pytest.approx(before[1][1] + 0.25, abs=1e-5)
    assert (e["saved"]["t"], e["saved"]["v"]) == pytest.approx((after[1][0], after[1][1]), abs=1e-5)
    assert [k for i, k in enumerate(after) if i != 1] == [k for i, k in enumerate(before) if i != 1]
    assert e["reloads"] == 1 and e["again"] == 0.5 and e["reloads_again"] == 1, "a save is applied once"
    assert e["report"][-1] == "Info: motioncurves: applied the editor's save to light"


def test_a_maya_anim_file_imports_through_the_operator(record: dict[str, Any]) -> None:
    rec = record["files"][ANIM.name]
    clip = mcio.read_any(ANIM)
    fcs = [fc for e in rec["objects"].values() for fc in e["fcurves"]]
    assert sorted(fc["channel"] for fc in fcs) == sorted(clip.names)
    assert rec["fps"] == pytest.approx(clip.fps)
