"""Rotation (quaternion) channels as Euler angles: the library split, USD and Maya targets, the CLI.

Every figure is checked against an independent measurement: the rotation of the three angle
curves (or of the file read back with our reader and with ``pxr.Ts``) against the source on a grid
of 64 points per interval of every key, which the reported figure must not undercut.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.cli import main
from motioncurves.euler import (
    ORDERS,
    euler_branch,
    euler_quaternions,
    quaternion_to_euler,
    split_rotations,
    unit_rotation,
)
from motioncurves.measure import NOISE  # below it the dense measure does not refine a peak (rounding)
from motioncurves.quaternion import QuaternionCurve, QuaternionKey, euler_to_quaternion, rotation_angle

DATA = Path(__file__).parent / "data" / "gltf"
CESIUM = DATA / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
INTERP = DATA / "InterpolationTest" / "glTF" / "InterpolationTest.gltf"
EXAMPLES = Path(mc.__file__).parent / "examples"


def _fine(times: np.ndarray, per: int = 64) -> np.ndarray:
    u = np.linspace(0.0, 1.0, per + 1)[:-1]
    return np.concatenate([(times[:-1, None] + u * np.diff(times)[:, None]).ravel(), times[-1:]])


def _angles_between(ref: QuaternionCurve, q: np.ndarray, t: np.ndarray) -> np.ndarray:
    return np.asarray(rotation_angle(unit_rotation(ref)(t), q))


def _random_rotation(rng: np.random.Generator, interp: str, n: int = 7, gimbal: bool = False) -> QuaternionCurve:
    t = np.cumsum(rng.uniform(0.5, 6.0, n))
    if gimbal:  # through the middle axis' 90 degrees (order xyz: Y) between keys
        e = np.column_stack([rng.uniform(-40, 40, n), np.where(np.arange(n) % 2, 120.0, 60.0) + rng.uniform(-3, 3, n),
                             rng.uniform(-40, 40, n)])
        q = euler_quaternions(e, "xyz")
    else:
        q = rng.normal(size=(n, 4))
        q /= np.linalg.norm(q, axis=1, keepdims=True)
    keys = []
    for i in range(n):
        tin = tuple(rng.normal(scale=0.3, size=4)) if interp == "cubic" else None
        tout = tuple(rng.normal(scale=0.3, size=4)) if interp == "cubic" else None
        keys.append(QuaternionKey(t[i], tuple(q[i]), interp, tin, tout))
    return QuaternionCurve(keys)


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("interp", ["linear", "cubic", "constant"])
def test_random_rotations_split_within_the_measured_tolerance(seed: int, interp: str) -> None:
    rng = np.random.default_rng(100 + seed)
    rot = _random_rotation(rng, interp, gimbal=seed == 3 and interp == "linear")
    order = ORDERS[seed % len(ORDERS)] if seed != 3 else "xyz"
    tol = 1e-3
    e = quaternion_to_euler(rot, order, max_angle=tol)
    if np.degrees(e.max_error) > tol:  # only where the rotation passes (nearly) through gimbal lock: said so
        assert len(e.notes) == 1 and "from gimbal lock" in e.notes[0]
        middle = euler_branch(rot, [e.at], order)[0, "xyz".index(order[1])]
        assert abs(middle % 180 - 90) < 0.1
    else:
        assert e.notes == ()
    keys = np.asarray([k.t for k in e.x.keys])
    assert set(rot.times) <= set(keys.tolist())  # keys at the source keys, plus what the tolerance needs
    assert len(keys) == e.source_keys + e.extra_keys and e.source_keys == len(rot.keys)
    t = _fine(keys)
    err = _angles_between(rot, e.quaternions(t), t)
    assert err.max() <= e.max_error * (1 + 1e-9) + NOISE  # the reported figure is not undercut
    # one continuous sequence: no whole-turn or flip jump between neighbouring fine samples
    ang = np.stack([c(t) for c in e.curves], axis=1)
    if interp != "constant":
        assert np.abs(np.diff(ang, axis=0)).max() < 90.0
    if interp == "constant":
        assert e.extra_keys == 0 and all(k.interp == "constant" for k in e.x.keys[:-1])


def test_turns_past_180_degrees_and_gimbal_lock_stay_continuous() -> None:
    """Z turns 0 -> 170 -> 340 -> 510 (the angles keep turning, no wrap to -20); a slerp through the
    middle axis' 90 degrees takes the other solution past it instead of flipping X and Z by 180."""
    z = np.array([[0.0], [170.0], [340.0], [510.0]])
    q = euler_to_quaternion(z, "Z")
    rot = QuaternionCurve([QuaternionKey(t, tuple(x)) for t, x in zip([0, 10, 20, 30], q, strict=True)])
    e = quaternion_to_euler(rot)
    np.testing.assert_allclose(e.z([0, 10, 20, 30]), [0, 170, 340, 510], atol=1e-9)
    np.testing.assert_allclose(euler_branch(rot, [0, 10, 20, 30])[:, 2], [0, 170, 340, 510], atol=1e-9)
    assert np.degrees(e.max_error) <= 1e-4
    through = euler_quaternions([[10.0, 80.0, 5.0], [10.0, 100.0, 5.0]], "xyz")  # Y 80 -> 100 (other side: 80)
    rot = QuaternionCurve([QuaternionKey(t, tuple(x)) for t, x in zip([0, 24], through, strict=True)])
    e = quaternion_to_euler(rot)
    t = np.linspace(0, 24, 481)
    ang = np.stack([c(t) for c in e.curves], axis=1)
    assert np.abs(np.diff(ang, axis=0)).max() < 1.0
    np.testing.assert_allclose(ang[-1], [10.0, 100.0, 5.0], atol=1e-9)
    assert np.degrees(e.max_error) <= 1e-4


def _euler_back(clip: mc.Clip, names: list[str], order: str = "xyz"):
    def q(t: np.ndarray) -> np.ndarray:
        return euler_quaternions(np.stack([clip[n](t) for n in names], axis=1), order)

    return q


@pytest.mark.parametrize("ext", ["usda", "usdc", "ma", "anim"])
def test_usd_and_maya_write_rotations_as_euler_measured_read_back(ext: str, tmp_path: Path) -> None:
    if ext.startswith("usd"):
        pytest.importorskip("pxr")
    rng = np.random.default_rng(7)
    rots = {f"j{i}.rotation": _random_rotation(rng, interp) for i, interp in enumerate(["linear", "cubic", "constant"])}
    clip = mc.Clip({**rots, "j0.tx": mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])}, fps=24)
    out = tmp_path / f"r.{ext}"
    report = mc.io.write_any(clip, out)
    back = mc.io.read_any(out)
    stage = None
    if ext.startswith("usd"):
        from pxr import Usd

        stage = Usd.Stage.Open(str(out))
    for name, rot in rots.items():
        entry = report[name]
        names = entry["name_in_file"]
        assert len(names) == 3 and set(names) <= set(back.names)
        assert any("written as Euler angles" in n for n in entry["notes"])
        assert entry["max_error"] <= math.radians(1e-4)
        assert entry["euler"]["order"] == "xyz" and entry["euler"]["source_keys"] == len(rot.keys)
        t = _fine(np.unique(np.concatenate([back[n].times for n in names])))
        assert _angles_between(rot, _euler_back(back, names)(t), t).max() <= entry["max_error"] * (1 + 1e-9) + NOISE
        if stage is not None:
            assert set(entry["readers"]) == {"motioncurves", "pxr.Ts"}
            splines = [stage.GetPrimAtPath(n.partition(".")[0]).GetAttribute(n.partition(".")[2]).GetSpline()
                       for n in names]
            ts = euler_quaternions(np.array([[s.Eval(float(x)) for s in splines] for x in t]))
            assert _angles_between(rot, ts, t).max() <= entry["max_error"] * (1 + 1e-9) + NOISE
    assert report["j0.tx"]["max_error"] <= 1e-12


def test_a_promise_the_measurement_breaks_is_refused_and_the_file_kept(tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "prop.anim"
    out.write_text("keep me")
    code = main(["convert", str(EXAMPLES / "rotating_prop.json"), str(out), "--max-error", "1e-12"])
    err = capsys.readouterr().err
    assert code == 1 and "cannot hold rotation 'prop.rotation' as Euler angles within 1e-12 degrees" in err
    assert err.count("\n") == 1 and out.read_text() == "keep me"
    assert [p.name for p in tmp_path.iterdir()] == ["prop.anim"]  # no temporary left
    with pytest.raises(SystemExit) as usage:  # a usage error: --max-error is for USD and Maya targets
        main(["convert", str(EXAMPLES / "rotating_prop.json"), str(tmp_path / "p.csv"), "--max-error", "1"])
    assert usage.value.code == 2


def test_cesium_man_converts_to_usd_with_the_rotation_error_measured(tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture[str]) -> None:
    """(Maya's path is the same code: InterpolationTest below and the random clips above.)"""
    pytest.importorskip("pxr")
    out = tmp_path / "cesium.usda"
    assert main(["convert", str(CESIUM), str(out), "--report"]) == 0
    report = json.loads(capsys.readouterr().out)
    src = mc.io.read_any(CESIUM)
    rots = [n for n, ch in src.channels.items() if isinstance(ch, QuaternionCurve)]
    assert len(rots) == 19
    back = mc.io.read_any(out)
    fps = src.fps  # the glTF clip counts seconds, the file frames
    worst = 0.0
    for name in rots:
        entry = report[name]
        assert entry["max_error"] <= math.radians(1e-4)
        names = entry["name_in_file"]
        t = _fine(np.unique(np.concatenate([back[n].times for n in names])) / fps, per=16)
        q = euler_quaternions(np.stack([back[n](t * fps) for n in names], axis=1))
        assert _angles_between(src.channels[name], q, t).max() <= entry["max_error"] * (1 + 1e-9) + NOISE
        worst = max(worst, entry["max_error"])
    assert worst > 0.0  # a measurement, not a claim of exactness


def test_interpolation_test_rotations_every_interpolation(tmp_path: Path) -> None:
    clips = mc.io.read_clips(INTERP)
    for clip_name in ("Step Rotation", "Linear Rotation", "CubicSpline Rotation"):
        clip = clips[clip_name]
        (name,) = clip.channels
        report = mc.io.write_any(clip, tmp_path / "it.ma")
        assert report[name]["max_error"] <= math.radians(1e-4)
        back = mc.io.read_any(tmp_path / "it.ma")
        names = report[name]["name_in_file"]
        t = _fine(np.unique(np.concatenate([back[n].times for n in names])) / clip.fps)
        q = euler_quaternions(np.stack([back[n](t * clip.fps) for n in names], axis=1))
        assert _angles_between(clip.channels[name], q, t).max() <= report[name]["max_error"] * (1 + 1e-9) + NOISE
        if clip_name == "CubicSpline Rotation":
            assert report[name]["fitted"] and report[name]["euler"]["extra_keys"] > 0


def test_to_euler_verb_and_split_rotations(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "prop.json"
    assert main(["to-euler", str(EXAMPLES / "rotating_prop.json"), str(out), "--order", "zxy"]) == 0
    err = capsys.readouterr().err
    assert "1 rotation channel as Euler angles (order zxy)" in err and "largest rotation error" in err
    clip = mc.load(out)
    src = mc.load(EXAMPLES / "rotating_prop.json")
    assert clip.names[:3] == ("prop.rx", "prop.ry", "prop.rz") and "prop.rotation" not in clip.names
    rot = src.channels["prop.rotation"]
    t = _fine(np.unique(np.concatenate([clip[n].times for n in ("prop.rx", "prop.ry", "prop.rz")])))
    q = euler_quaternions(np.stack([clip[n](t) for n in ("prop.rx", "prop.ry", "prop.rz")], axis=1), "zxy")
    worst = float(err.split("largest rotation error ")[1].split(" ")[0])
    assert np.degrees(_angles_between(rot, q, t).max()) <= worst * 1.001 + 1e-12 and worst <= 1e-4
    # the 3-D scene reads the split channels as the same rotation (rotation_order in its convention)
    assert clip.channels["prop.rx"].rotation_order == "YXZ"
    scene = euler_to_quaternion(np.stack([clip[f"prop.r{a}"](t) for a in "yxz"], axis=1), "YXZ")
    assert rotation_angle(scene, q).max() < 1e-9
    assert main(["to-euler", str(EXAMPLES / "rotating_prop.json"), str(out), "--channel", "prop.spin"]) == 1
    assert "'prop.spin' is not a rotation (quaternion) channel" in capsys.readouterr().err
    with pytest.raises(ValueError, match="not a rotation"):
        split_rotations(src, ["prop.spin"])
    assert os.path.exists(out)


def test_the_numpy_euler_path_is_scipys(monkeypatch: pytest.MonkeyPatch) -> None:
    """Blender's Python has numpy but no scipy: euler.py's numpy path (the angles of a rotation
    and the rotation of angles) agrees with scipy's on random rotations of every order and at
    gimbal lock (the angles compose back to the rotation there)."""
    import sys

    from scipy.spatial.transform import Rotation

    from motioncurves import euler

    rng = np.random.default_rng(23)
    q = rng.normal(size=(500, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    for order in euler.ORDERS:
        got = euler._primary_numpy(q, order)
        assert np.max(np.abs(got - Rotation.from_quat(q).as_euler(order, degrees=True))) < 1e-9, order
        locked = Rotation.from_euler(order, [[30.0, 90.0, 0.0], [10.0, -90.0, 40.0]], degrees=True)
        back = Rotation.from_euler(order, euler._primary_numpy(locked.as_quat(), order), degrees=True)
        assert np.max((back * locked.inv()).magnitude()) < 1e-12, order
    angles = rng.uniform(-180, 180, (50, 3))
    with_scipy = {o: euler.euler_quaternions(angles, o) for o in euler.ORDERS}
    monkeypatch.setitem(sys.modules, "scipy.spatial.transform", None)  # (import fails: the numpy path)
    for order in euler.ORDERS:
        numpy_only = euler.euler_quaternions(angles, order)
        assert np.allclose(np.abs(np.sum(numpy_only * with_scipy[order], axis=1)), 1.0, atol=1e-12), order
        assert np.max(np.abs(euler._primary(q, order) - euler._primary_numpy(q, order))) == 0.0


def test_cli_says_the_rotations_as_euler_in_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # CesiumMan has 19 rotation channels: one stderr line for them all (count, first names, the
    # largest error), not one per channel; the report keeps every channel's note
    out = tmp_path / "cesium.anim"
    assert main(["convert", str(CESIUM), str(out), "--report"]) == 0
    captured = capsys.readouterr()
    report = json.loads(captured.out)
    rotations = [n for n, e in report.items() if isinstance(e, dict) and "euler" in e]
    assert len(rotations) == 19
    lines = [ln for ln in captured.err.splitlines() if "Euler angles" in ln]
    assert len(lines) == 1, captured.err
    worst = max(rotations, key=lambda n: report[n]["euler"]["max_error_deg"])
    assert "19 rotation (quaternion) channels" in lines[0] and ", and 16 more" in lines[0]
    assert all(n in lines[0] for n in rotations[:3]) and f"({worst};" in lines[0]
    assert f"{report[worst]['euler']['max_error_deg']:.3g} degrees" in lines[0]
    assert all(any("written as Euler angles" in n for n in report[r]["notes"]) for r in rotations)
