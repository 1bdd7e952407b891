"""glTF as a target for channels in other conventions (the 3-D scene's OBJ.tx/rx/sx, Maya's
translateX/rotateX, BVH's Xposition/Xrotation): mapped to node translation, rotation (Euler angles
-> a quaternion channel) and scale; what has no glTF meaning is reported, not dropped silently;
every figure measured on the file read back with our glTF reader."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.cli import main
from motioncurves.euler import euler_to_rotation
from motioncurves.io.gltf import EULER_MAX_ANGLE, read_gltf, write_gltf
from motioncurves.measure import NOISE
from motioncurves.quaternion import euler_to_quaternion, rotation_angle

EXAMPLES = Path(mc.__file__).parent / "examples"


def _random_curve(rng: np.random.Generator, n: int, scale: float, interp: str) -> mc.Curve:
    t = np.cumsum(rng.uniform(2.0, 9.0, n))
    v = rng.normal(scale=scale, size=n)
    return mc.Curve([mc.Key(float(a), float(b), interp=interp) for a, b in zip(t, v, strict=True)])


def _fine(times: np.ndarray, per: int = 64) -> np.ndarray:
    u = np.linspace(0.0, 1.0, per + 1)[:-1]
    return np.concatenate([(times[:-1, None] + u * np.diff(times)[:, None]).ravel(), times[-1:]])


@pytest.mark.parametrize("seed, order, interp", [(0, "XYZ", "bezier"), (1, "ZXY", "linear"), (2, "YZX", "bezier"),
                                                 (3, "XYZ", "constant")])
def test_scene_convention_channels_become_node_transforms(seed: int, order: str, interp: str, tmp_path: Path) -> None:
    rng = np.random.default_rng(seed)
    rot = {f"ob.r{a}": _random_curve(rng, 6, 120.0, interp).replace(rotation_order=order, unit="deg") for a in "xyz"}
    chans = {"ob.tx": _random_curve(rng, 5, 2.0, interp), "ob.sy": _random_curve(rng, 4, 0.5, interp),
             **rot, "ob.intensity": _random_curve(rng, 3, 1.0, "linear")}
    clip = mc.Clip(chans, fps=24)
    out = tmp_path / "ob.glb"
    report = write_gltf(clip, out)
    ch = report["animations"]["animation"]["channels"]
    assert set(ch) == set(clip.names)  # every channel of the clip has its entry
    assert ch["ob.intensity"]["method"] == "not written" and "no glTF meaning" in ch["ob.intensity"]["notes"][0]
    assert any("'ob.intensity' not written" in n for n in report["notes"])
    back = read_gltf(out)["animation"]
    assert {"ob.translation.x", "ob.scale.y", "ob.rotation"} <= set(back.channels)
    lo, hi = clip.time_range
    t = np.linspace(lo, hi, 2001)
    for name, there in (("ob.tx", "ob.translation.x"), ("ob.sy", "ob.scale.y")):
        err = np.abs(back[there](t / 24) - clip[name](t))
        assert ch[name]["target"] == f"ob/{there.split('.')[1]}"
        assert err.max() <= ch[name]["max_error"] + 1e-6
    # the rotation: measured here against the Euler angles' own rotation, on every key of both
    keys = np.unique(np.concatenate([c.times for c in rot.values()] + [back.channels["ob.rotation"].times * 24]))
    tt = _fine(keys, 32)
    axes = np.stack([clip[f"ob.r{a.lower()}"](tt) for a in order], axis=1)
    err = rotation_angle(euler_to_quaternion(axes, order), back.channels["ob.rotation"](tt / 24))
    reported = ch["ob.rx"]["max_error"]
    assert ch["ob.ry"]["max_error"] == ch["ob.rz"]["max_error"] == reported
    assert err.max() <= reported * (1 + 1e-9) + NOISE
    tol = math.radians(EULER_MAX_ANGLE) + 2e-7  # plus float32 storage of the quaternions
    if reported > tol:  # glTF's float32 times: at and beside the keys' instants, and by the turning speed
        (note,) = [n for n in ch["ob.rx"]["notes"] if "glTF stores times and values as float32" in n]
        dt = 0.5 * float(np.spacing(np.float32(hi / 24)))
        away = tt[np.min(np.abs(tt[:, None] - keys[None, :]), axis=1) > 4 * dt * 24]
        q = euler_to_quaternion(np.stack([clip[f"ob.r{a.lower()}"](away) for a in order], axis=1), order)
        far = rotation_angle(q, back.channels["ob.rotation"](away / 24)).max()
        speed = np.max(rotation_angle(q[1:], q[:-1]) / (np.diff(away) / 24))
        assert far <= tol + 1.05 * speed * dt, (far, speed * dt)
    assert any("written as the node's rotation quaternion" in n for n in ch["ob.rx"]["notes"])


def test_euler_to_rotation_keys_and_turns() -> None:
    """A turn of 270 degrees about Z over one segment: more than 180 degrees between the keys, kept
    (not the short way round), within the tolerance on the dense grid."""
    z = mc.Curve([mc.Key(0, 0.0), mc.Key(24, 270.0)])
    rot, err, _ = euler_to_rotation([None, None, z], "XYZ", max_angle=1e-4)
    assert err <= math.radians(1e-4) and set(z.times) <= set(rot.times)
    t = np.linspace(0, 24, 4801)
    q = euler_to_quaternion(np.stack([0 * t, 0 * t, z(t)], axis=1), "XYZ")
    assert rotation_angle(rot(t), q).max() <= err * (1 + 1e-9) + NOISE
    assert all(k.interp == "cubic" for k in rot.keys)


def test_cli_converts_the_examples_to_glb(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "walk.glb"
    assert main(["convert", str(EXAMPLES / "walk_cycle.json"), str(out), "--report"]) == 0
    captured = capsys.readouterr()
    doc = json.loads(captured.out)
    ch = doc["animations"]["animation"]["channels"]
    assert ch["arm_l.rx"]["target"] == "arm_l/rotation"
    # the walk cycles; glTF holds its end values: said, with the figure over the keys' range
    assert any("beyond the keys glTF holds the end rotation" in n for n in ch["arm_l.rx"]["notes"])
    out = tmp_path / "prop.glb"
    assert main(["convert", str(EXAMPLES / "rotating_prop.json"), str(out)]) == 0
    err = capsys.readouterr().err
    assert "channel 'prop.spin' not written" in err and "channel 'prop.blur' not written" in err
    assert "prop.rotation" in read_gltf(out)["animation"].channels


def _random_bvh(path: Path, seed: int, joints: int = 5, frames: int = 40) -> None:
    """A seeded random BVH take: a chain of joints (ZXY rotations), random-walk angles that wrap
    past +-180 now and then, the root's position too."""
    rng = np.random.default_rng(seed)
    lines, cols = ["HIERARCHY"], 6 + 3 * (joints - 1)
    for j in range(joints):
        pad = "  " * j
        lines += [f"{pad}{'ROOT' if j == 0 else 'JOINT'} J{j}", f"{pad}{{", f"{pad}  OFFSET 0 {2.0 * (j > 0)} 0"]
        pos = "Xposition Yposition Zposition " if j == 0 else ""
        lines.append(f"{pad}  CHANNELS {6 if j == 0 else 3} {pos}Zrotation Xrotation Yrotation")
    lines += ["  " * joints + "End Site", "  " * joints + "{", "  " * joints + "  OFFSET 0 1 0", "  " * joints + "}"]
    lines += ["  " * j + "}" for j in reversed(range(joints))]
    data = np.cumsum(rng.normal(scale=25.0, size=(frames, cols)), axis=0)
    data[:, 3:] = (data[:, 3:] + 180.0) % 360.0 - 180.0  # angles as a BVH file keeps them: wrapped
    lines += ["MOTION", f"Frames: {frames}", "Frame Time: 0.0333333"]
    lines += [" ".join(f"{x:.4f}" for x in row) for row in data]
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("seed", [3, 4])
def test_a_bvh_takes_rotations_are_measured_in_one_search_with_the_same_figures(
        seed: int, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """BVH -> glTF measures every joint's rotation against its Euler angles as read on three grids:
    all their peaks are refined in one search, and the report is the one a search per grid gives."""
    from scipy.optimize import elementwise

    from motioncurves import measure
    from motioncurves.io.bvh import read_bvh

    src = tmp_path / "take.bvh"
    _random_bvh(src, seed)
    clip = read_bvh(src)
    calls: list[int] = []
    real = elementwise.find_minimum
    monkeypatch.setattr(elementwise, "find_minimum", lambda *a, **k: calls.append(len(a[1][0])) or real(*a, **k))
    together = write_gltf(clip, tmp_path / "a.glb")
    n_one = len(calls)
    scalar = [n for n in clip.names if "position" in n]
    assert n_one <= 1 + len(scalar), calls  # the rotations' one search (the positions: one each at most)
    calls.clear()

    def one_search_each(problems: Any, **kw: Any) -> list[tuple[np.ndarray, np.ndarray]]:
        return [measure.refine(f, t, e, keep=keep, floor=floor, noise=noise)
                for f, t, e, keep, floor, noise in problems]

    monkeypatch.setattr(measure, "refine_many", one_search_each)
    alone = write_gltf(clip, tmp_path / "b.glb")
    assert len(calls) >= 5 and len(calls) > n_one, calls  # (a search per joint and grid with peaks)
    assert (tmp_path / "a.glb").read_bytes() == (tmp_path / "b.glb").read_bytes()
    a, b = together["animations"], alone["animations"]
    assert a.keys() == b.keys()
    for anim in a:
        assert a[anim]["channels"].keys() == b[anim]["channels"].keys()
        for name, ca in a[anim]["channels"].items():
            cb = b[anim]["channels"][name]
            assert ca["max_error"] == pytest.approx(cb["max_error"], rel=1e-12, abs=1e-15), name
            assert (ca["at"] is None and cb["at"] is None) or ca["at"] == pytest.approx(cb["at"], rel=1e-12), name
            assert ca["notes"] == cb["notes"], name
    assert together["max_error"] == pytest.approx(alone["max_error"], rel=1e-12)
    assert together["max_error"] > 0
