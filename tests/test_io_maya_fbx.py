"""FBX channels written to Maya: ``NODE.Lcl Translation.x`` / ``Lcl Rotation.x`` / ``Lcl Scaling.x``
go to the node's translateX (animCurveTL, in the FBX's length unit), rotateX (animCurveTA, degrees,
the node's rotateOrder from the FBX RotationOrder) and scaleX (animCurveTU), not to a node named
``NODE_Lcl_Translation``; the values read back are measured on the dense grid; the 3-D scene moves
the object by the same names."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from motioncurves import scene
from motioncurves.curve import Curve
from motioncurves.io.maya import ROTATE_ORDERS, read_maya, write_maya
from motioncurves.io.readback import with_seam
from motioncurves.measure import dense_times

pytest.importorskip("ufbx")

from motioncurves.io.fbx import _clips, read_fbx  # noqa: E402

FBXS = sorted((Path(__file__).parent / "data" / "fbx").glob("*.fbx"))


def _check_values(src: Curve, back: Curve, fps: float, name: str) -> None:
    """``src`` (in seconds) against ``back`` (Maya's frames) on the dense grid of both."""
    grid = dense_times(back, times=np.asarray(src.times) * fps)  # every key, 8+ points per interval, extrapolations
    assert np.isin(np.asarray(back.times), grid).all()
    ref = with_seam(src, "far")  # at a cycle's jump Maya takes the repetition farther from the keys
    span = max(1.0, float(np.ptp(np.asarray(src.values))))
    err = np.abs(np.asarray(ref(grid / fps)) - np.asarray(back(grid)))
    # Maya's keys hold one value: a jump (an FBX counted cycle's end) is kept to within a tick beside it
    h = 1 / 6000
    def step(w: float) -> np.ndarray:
        return np.abs(np.asarray(ref(grid / fps - w)) - np.asarray(ref(grid / fps + w)))

    jump = (step(h) > 1e-3 * span) & (step(h) > 0.9 * step(2 * h))  # a slope's doubles with the width
    assert jump.mean() < 0.2 and np.max(err[~jump]) <= 1e-6 * span, name


@pytest.mark.parametrize("path", FBXS, ids=[p.stem for p in FBXS])
@pytest.mark.parametrize("ext", [".ma", ".anim"])
def test_bundled_fbx_translation_is_maya_translate(path: Path, ext: str, tmp_path: Path) -> None:
    (clip,) = read_fbx(path).values()
    name = "pCube1.Lcl Translation.x"
    assert clip[name].unit == "cm"  # the file's UnitScaleFactor 1 (Maya's centimetres)
    out = tmp_path / f"take{ext}"
    report = write_maya(clip, out)
    text = out.read_text()
    assert "Lcl" not in text.replace(name, "")  # only the record of the channel's own name
    assert report[name]["maya"]["node"] == "pCube1"
    if ext == ".ma":
        assert "currentUnit -l centimeter" in text
        assert re.search(r'createNode animCurveTL -n "pCube1_translateX";', text)
        assert 'connectAttr "pCube1_translateX.o" "pCube1.tx";' in text
    else:
        assert "linearUnit cm;" in text
        assert re.search(r"^anim translateX translateX pCube1 ", text, re.M)
        assert "animData {\n  input time;\n  output linear;" in text
    back = read_maya(out)
    assert back.names == clip.names
    _check_values(clip[name], back[name], clip.fps, name)


def _extracted(unit_meters: float, order: int) -> dict[str, object]:
    """Extracted FBX data (as the ufbx child process gives it) of a node with translation,
    rotation and scale keyed."""
    rng = np.random.default_rng(7)

    def curve() -> dict[str, object]:
        t = np.linspace(0, 2, 5) + rng.uniform(-0.05, 0.05, 5)  # handles (0.1 s) inside the intervals
        keys = [[float(x), float(v), 3, 0.1, float(a), 0.1, float(b)]
                for x, v, a, b in zip(t, rng.normal(0, 30, 5), rng.normal(0, 5, 5), rng.normal(0, 5, 5),
                                      strict=True)]
        return {"keys": keys, "pre": [0, -1], "post": [0, -1]}

    props = [{"node": "arm", "prop": p, "labels": ["X", "Y", "Z"], "curves": [curve(), curve(), curve()],
              "rotation_order": order} for p in ("Lcl Translation", "Lcl Rotation", "Lcl Scaling")]
    return {"fps": 30.0, "unit_meters": unit_meters,
            "stacks": [{"name": "Take 001", "time_begin": 0.0, "time_end": 2.0,
                        "layers": [{"name": "BaseLayer", "props": props}]}]}


# ufbx order -> (rotation_order as composed, Maya's rotateOrder)
ORDERS = {0: ("ZYX", "xyz"), 3: ("ZXY", "yxz"), 5: ("XYZ", "zyx")}


@pytest.mark.parametrize("order", sorted(ORDERS))
@pytest.mark.parametrize("ext", [".ma", ".anim"])
def test_fbx_rotation_and_scale_become_maya_attributes(order: int, ext: str, tmp_path: Path) -> None:
    clip = _clips(_extracted(1.0, order), "x.fbx", None, False)["Take 001"]
    composed, maya = ORDERS[order]
    assert clip["arm.Lcl Rotation.y"].rotation_order == composed and clip["arm.Lcl Rotation.y"].unit == "deg"
    assert clip["arm.Lcl Translation.z"].unit == "m"
    out = tmp_path / f"take{ext}"
    write_maya(clip, out)
    text = out.read_text()
    for a in "XYZ":
        for attr, kind, anim in (("translate", "animCurveTL", "linear"),
                                       ("rotate", "animCurveTA", "angular"),
                                       ("scale", "animCurveTU", "unitless")):
            if ext == ".ma":
                assert f'createNode {kind} -n "arm_{attr}{a}";' in text
                assert f'connectAttr "arm_{attr}{a}.o" "arm.{attr[0]}{a.lower()}";' in text
            else:
                m = re.search(rf"^anim {attr}{a} {attr}{a} arm .*\nanimData {{\n  input time;\n"
                              rf"  output {anim};", text, re.M)
                assert m, (attr, a)
    if ext == ".ma":
        assert "currentUnit -l meter -a degree" in text
        assert f'setAttr "arm.ro" {ROTATE_ORDERS.index(maya)};' in text
    back = read_maya(out)
    assert back.names == clip.names
    for name in clip.names:
        _check_values(clip[name], back[name], clip.fps, name)
        assert back[name].rotation_order == clip[name].rotation_order


def test_scene_moves_fbx_nodes() -> None:
    clip = _clips(_extracted(0.01, 3), "x.fbx", None, False)["Take 001"]
    sc = scene.describe(clip, measure=False)
    (ob,) = sc.objects
    assert ob.name == "arm" and not sc.gauges
    assert [d.channel for d in ob.translate] == [f"arm.Lcl Translation.{a}" for a in "xyz"]  # type: ignore[union-attr]
    assert [d.scale for d in ob.translate] == [0.01] * 3  # type: ignore[union-attr]  # centimetres
    assert ob.rotate is not None and ob.rotate.axes == "ZXY"  # the FBX RotationOrder eEulerYXZ
    assert [d.channel for d in ob.resize] == [f"arm.Lcl Scaling.{a}" for a in "xyz"]  # type: ignore[union-attr]
