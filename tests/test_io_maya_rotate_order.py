"""Euler rotations and Maya's rotateOrder: a node that sets none has Maya's default ``xyz`` (X acts
first: R = Rz Ry Rx, scipy's extrinsic ``"xyz"``), so its rotate curves read as ``rotation_order``
``"ZYX"`` (motioncurves' composition order); channels without a ``rotation_order`` are composed as
the 3-D preview and the glTF writer compose them (``"XYZ"``, R = Rx Ry Rz), which the Maya writer
sets as rotateOrder ``zyx``. Checked against scipy's rotations on the dense grid of the curves, through
a glTF written from the Maya file and read back by our reader."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import motioncurves as mc
from motioncurves.io import read_any, write_any
from motioncurves.io.maya import ROTATE_ORDERS, read_maya, write_maya
from motioncurves.measure import dense_times

RNG = np.random.default_rng(20261221)


def _curve_node(name: str, times: np.ndarray, values: np.ndarray) -> str:
    ktv = " ".join(f"{t:g} {v:.6f}" for t, v in zip(times, values, strict=True))
    return (f'createNode animCurveTA -n "{name}";\n\tsetAttr ".tan" 18;\n\tsetAttr ".wgt" no;\n'
            f'\tsetAttr -s {len(times)} ".ktv[0:{len(times) - 1}]"  {ktv};\n')


def _ma(ro: int | None) -> tuple[str, dict[str, np.ndarray]]:
    """A scene whose pCube1 turns about three axes at once (angles large enough that the order
    matters), its rotateOrder ``ro`` or none."""
    times = np.arange(1.0, 26.0, 4.0)
    vals = {a: RNG.uniform(-120.0, 120.0, times.size) for a in "xyz"}
    text = "//Maya ASCII 2020 scene\nrequires maya \"2020\";\ncurrentUnit -l centimeter -a degree -t film;\n"
    text += "".join(_curve_node(f"pCube1_rotate{a.upper()}", times, vals[a]) for a in "xyz")
    text += "".join(f'connectAttr "pCube1_rotate{a.upper()}.o" "pCube1.r{a}";\n' for a in "xyz")
    if ro is not None:
        text += f'setAttr "pCube1.ro" {ro};\n'
    return text + "// End of scene\n", vals


@pytest.mark.parametrize("ro", [None, 0, 1, 2, 3, 4, 5])
def test_a_maya_rotation_reaches_gltf_as_maya_turns_it(ro: int | None, tmp_path: Path) -> None:
    text, _ = _ma(ro)
    path = tmp_path / "cube.ma"
    path.write_text(text)
    clip = read_maya(path)
    maya_order = ROTATE_ORDERS[0 if ro is None else ro]  # Maya's name: the first axis acts first
    for a in "XYZ":
        assert clip.channels[f"pCube1.rotate{a}"].rotation_order == maya_order[::-1].upper()
    write_any(clip, tmp_path / "cube.gltf")
    back = read_any(tmp_path / "cube.gltf")
    rot = back.channels["pCube1.rotation"]
    grid = dense_times(clip.channels["pCube1.rotateX"])
    angles = np.stack([np.asarray(clip.channels[f"pCube1.rotate{a}"](grid), float) for a in "XYZ"], axis=1)
    # scipy's extrinsic order: the first letter acts first (Maya's rotateOrder names)
    want = Rotation.from_euler(maya_order, angles[:, ["xyz".index(c) for c in maya_order]], degrees=True)
    assert clip.time_unit == "frame" and back.time_unit == "second"  # glTF keeps seconds
    got = Rotation.from_quat(np.asarray(rot(grid / clip.fps), float))
    err = (want.inv() * got).magnitude()
    assert err.max() < 1e-3  # radians: the glTF writer's own tolerance, far below the orders' differences
    if ro is None or ro != 5:  # the wrong order (composition XYZ, Maya's zyx) is far off: the test can fail
        wrong = Rotation.from_euler("zyx", angles[:, ::-1], degrees=True)
        assert (wrong.inv() * got).magnitude().max() > 0.1


def test_channels_without_an_order_are_written_as_the_preview_composes_them(tmp_path: Path) -> None:
    times = np.arange(0.0, 24.0, 6.0)
    chans = {f"box.r{a}": mc.Curve([mc.Key(float(t), float(v)) for t, v in zip(times, RNG.uniform(-90, 90, 4),
                                                                                    strict=True)])
             for a in "xyz"}
    clip = mc.Clip(chans, fps=24.0)
    out = tmp_path / "box.ma"
    report = write_maya(clip, out)
    assert f'setAttr "box.ro" {ROTATE_ORDERS.index("zyx")};' in out.read_text()
    assert any("no rotation_order" in note for n in chans for note in report[n]["notes"])
    back = read_maya(out)
    assert {back.channels[n].rotation_order for n in chans} == {"XYZ"}
    # the glTF written from the JSON clip and from the Maya file turn alike
    write_any(clip, tmp_path / "a.gltf")
    write_any(back, tmp_path / "b.gltf")
    qa, qb = (read_any(tmp_path / f).channels["box.rotation"] for f in ("a.gltf", "b.gltf"))
    grid = dense_times(chans["box.rx"]) / clip.fps  # (glTF keeps seconds)
    err = (Rotation.from_quat(np.asarray(qa(grid), float)).inv() * Rotation.from_quat(np.asarray(qb(grid), float)))
    assert err.magnitude().max() < 2e-3


def test_the_blender_import_turns_channels_without_an_order_as_the_preview_does() -> None:
    """Blender's mode names the axis acting first: channels without a rotation_order (composed
    XYZ, Z first) need rotation_mode ZYX; a new Blender object's default XYZ would turn them
    otherwise. Checked against scipy: Blender's XYZ mode is scipy's extrinsic "xyz"."""
    from motioncurves.blender_addon import mapping

    chans = {f"ob.r{a}": mc.Curve([mc.Key(0.0, float(v0)), mc.Key(10.0, float(v1))])
             for a, (v0, v1) in zip("xyz", RNG.uniform(-90, 90, (3, 2)), strict=True)}
    planned = mapping.plan_import(mc.Clip(chans, fps=24.0), "f")
    mode = planned.rotation_modes["ob"]
    angles = np.array([[float(chans[f"ob.r{a}"](5.0)) for a in "xyz"]])
    # what the 3-D preview and the glTF writer compose: R = Rx Ry Rz
    want = Rotation.from_matrix(Rotation.from_euler("x", angles[:, 0], degrees=True).as_matrix()
                                @ Rotation.from_euler("y", angles[:, 1], degrees=True).as_matrix()
                                @ Rotation.from_euler("z", angles[:, 2], degrees=True).as_matrix())
    got = Rotation.from_euler(mode.lower(), angles[:, ["XYZ".index(c) for c in mode]], degrees=True)
    assert (want.inv() * got).magnitude().max() < 1e-12


def test_the_unknown_length_unit_note_blames_bvh_only_for_a_bvh_source(tmp_path) -> None:
    import motioncurves as mc
    from motioncurves.io import write_any

    clip = mc.Clip({"ball.translateY": mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])})
    notes = write_any(clip, tmp_path / "ball.ma")["ball.translateY"]["notes"]
    assert any("length unit is not known (the channel records none)" in n for n in notes), notes
    assert not any("BVH" in n for n in notes), notes
    bvh = mc.Clip(clip.channels, meta={"bvh": {}})
    notes = write_any(bvh, tmp_path / "take.ma")["ball.translateY"]["notes"]
    assert any("(BVH records none)" in n for n in notes), notes
