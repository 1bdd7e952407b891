"""Channels of other formats written as Maya's own attributes: BVH ``Hips.Xposition`` /
``Xrotation`` and glTF ``translation.x`` / ``rotation`` / ``scale.x`` / morph ``weights.K`` become
translateX (animCurveTL, the scene's linear unit), rotateX (animCurveTA, with the node's rotateOrder
from the BVH channel order or the Euler order chosen for a quaternion), scaleX (animCurveTU) and a
blendShape weight; node names are made legal; our reader gives the channels' own names back; the
values read back are measured on the dense grid (every key, 8+ points per interval)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from motioncurves.io import read_any, read_clips
from motioncurves.io.maya import ROTATE_ORDERS, read_maya, write_maya
from motioncurves.measure import dense_times, deviation
from motioncurves.quaternion import QuaternionCurve

DATA = Path(__file__).parent / "data"
BVHS = ["bvh/bvh-python_test_freebvh.bvh", "bvh/npybvh_example_cmu.bvh"]
GLTFS = ["gltf/BoxAnimated/glTF-Embedded/BoxAnimated.gltf", "gltf/SimpleMorph/glTF-Embedded/SimpleMorph.gltf",
         "gltf/InterpolationTest/glTF-Binary/InterpolationTest.glb", "gltf/AnimatedCube/glTF/AnimatedCube.gltf"]
LEGAL = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _curves_of(text: str) -> dict[str, tuple[str, str | None]]:
    """.ma: curve node -> (type, the channel name it records)."""
    out: dict[str, tuple[str, str | None]] = {}
    for m in re.finditer(r'createNode (animCurveT[LAUT]) -n "([^"]+)";\n((?:\t[^\n]*\n)*)', text):
        rec = re.search(r'setAttr "\.motioncurvesChannel" -type "string" "((?:[^"\\]|\\.)*)"', m.group(3))
        out[m.group(2)] = (m.group(1), rec.group(1) if rec else None)
    return out


def _check_values(src: object, back: object, name: str, bound: float) -> None:
    grid = dense_times(src, back)  # every key of both, 8 points per interval, into the extrapolation
    keys = np.asarray(src.times if hasattr(src, "times") else [], float)  # type: ignore[attr-defined]
    assert np.isin(keys, grid).all()
    assert deviation(src, back, grid).value <= bound, name


@pytest.mark.parametrize("rel", BVHS)
@pytest.mark.parametrize("ext", [".ma", ".anim"])
def test_bvh_channels_become_translate_and_rotate(rel: str, ext: str, tmp_path: Path) -> None:
    clip = read_any(DATA / rel)
    out = tmp_path / f"take{ext}"
    report = write_maya(clip, out)
    text = out.read_text()
    back = read_maya(out)
    assert back.names == clip.names  # our reader gives the user's names back
    joints = {j["name"]: j for j in clip.meta["bvh"]["joints"]}
    for name in clip.names:
        joint, _, ch = name.rpartition(".")
        entry = report[name]
        node = entry["maya"]["node"]
        assert LEGAL.fullmatch(node) and LEGAL.fullmatch(entry["maya"]["curve"])
        axis, what = ch[0], ch[1:]
        attr, kind = {"position": (f"translate{axis}", "animCurveTL"),
                      "rotation": (f"rotate{axis}", "animCurveTA")}[what]
        assert (entry["maya"]["attribute"], entry["maya"]["type"]) == (attr, kind)
        assert entry["maya_name"] == f"{node}.{attr}"
        assert any(n.startswith(f"written as Maya's {node}.{attr}") for n in entry["notes"])
        if node != joint:
            assert any(f"{joint!r} is not a legal Maya node name" in n for n in entry["notes"])
        _check_values(clip[name], back[name], name, 0.0)  # linear keys per frame: exact
        assert back[name].unit == ("degree" if what == "rotation" else "centimeter")
        if what == "rotation":
            order = "".join(c[0] for c in joints[joint]["channels"] if c.endswith("rotation"))
            assert back[name].rotation_order == order  # the composition order, as the BVH lists it
            maya_order = ROTATE_ORDERS.index(order[::-1].lower())
            if ext == ".ma":
                assert f'setAttr "{node}.ro" {maya_order};' in text
            else:
                assert f"// motioncurvesRotateOrder {node} {order[::-1].lower()}" in text
                assert any("an .anim file holds no rotateOrder" in n for nm in clip.names
                           if nm.startswith(joint + ".") for n in report[nm]["notes"])
        short = {"translate": "t", "rotate": "r"}[attr[:-1]] + axis.lower()
        if ext == ".ma":
            curves = _curves_of(text)
            cname = entry["maya"]["curve"]
            assert curves[cname] == (kind, name)
            assert f'connectAttr "{cname}.o" "{node}.{short}";' in text
        else:
            block = text[text.index(f"anim {attr} {attr} {node} 0 0 0;"):][:200]
            assert f"output {'linear' if kind == 'animCurveTL' else 'angular'};" in block
    assert "currentUnit -l centimeter -a degree" in text or "linearUnit cm;\nangularUnit deg;" in text
    # every node name in the file is a legal Maya name
    for node in re.findall(r'createNode \w+ -n "([^"]+)"', text) + re.findall(r'connectAttr "[^"]+" "([^".]+)\.', text):
        assert LEGAL.fullmatch(node), node


@pytest.mark.parametrize("rel", GLTFS)
@pytest.mark.parametrize("ext", [".ma", ".anim"])
def test_gltf_channels_become_maya_attributes(rel: str, ext: str, tmp_path: Path) -> None:
    for k, clip in enumerate(read_clips(DATA / rel).values()):
        out = tmp_path / f"g{k}{ext}"
        report = write_maya(clip, out)
        text = out.read_text()
        back = read_maya(out)
        frames = clip.fps if clip.time_unit == "second" else 1.0
        for name, ch in clip.channels.items():
            entry = report[name]
            if isinstance(ch, QuaternionCurve):  # three rotate curves in the order chosen (xyz), set on the node
                node = name.rpartition(".")[0]
                assert entry["name_in_file"] == [f"{node}.rotate{a}" for a in "XYZ"]
                assert entry["euler"]["order"] == "xyz" and entry["max_error"] <= 1e-4 * np.pi / 180
                maya_node = report[name]["euler"]["channels"][0].rpartition(".")[0]
                legal = re.sub(r"[^A-Za-z0-9_]", "_", maya_node)
                if ext == ".ma":
                    assert f'setAttr "{legal}.ro" 0;' in text
                    assert f'connectAttr "{legal}_rotateX.o" "{legal}.rx";' in text
                else:
                    assert f"// motioncurvesRotateOrder {legal} xyz" in text
                for a in "XYZ":
                    assert back[f"{node}.rotate{a}"].rotation_order == "ZYX"
                continue
            node, what, axis = re.fullmatch(r"(.+)\.(translation|scale|weights)\.(\w+)", name).groups()
            legal = re.sub(r"[^A-Za-z0-9_]", "_", node)
            if what == "weights":
                attr, short, kind = f"weight[{axis}]", f"w[{axis}]", "animCurveTU"
                legal += "_blendShape"
                assert any("blendShape" in n and "does not hold" in n for n in entry["notes"])
            else:
                attr = ("translate" if what == "translation" else "scale") + axis.upper()
                short = ("t" if what == "translation" else "s") + axis
                kind = "animCurveTL" if what == "translation" else "animCurveTU"
            assert entry["maya_name"] == f"{legal}.{attr}" and entry["maya"]["type"] == kind
            if ext == ".ma":
                cname = entry["maya"]["curve"]
                assert _curves_of(text)[cname] == (kind, name)
                assert f'connectAttr "{cname}.o" "{legal}.{short}";' in text
                if kind == "animCurveTL":
                    assert "currentUnit -l meter" in text and back[name].unit == "meter"
            else:
                assert f"anim {attr.partition('[')[0] + '.' + attr if '[' in attr else attr} {attr} {legal} 0 0 0;" \
                    in text
                if kind == "animCurveTL":
                    assert "linearUnit m;" in text
            # the values read back, in the file's frames, on the dense grid of the source's keys
            got = back[name]
            times = np.asarray(ch.times, float)
            grid = np.unique(np.concatenate([dense_times(ch), times]))
            assert grid.size >= 8 * (times.size - 1)
            err = np.max(np.abs(np.asarray(ch(grid)) - np.asarray(got(grid * frames))))
            assert err <= max(entry["max_error"] * (1 + 1e-9), 1e-12), (name, err, entry["max_error"])
        assert set(back.names) == {n for name, e in report.items()
                                   for n in (e["name_in_file"] if "name_in_file" in e else [name])}


def test_names_that_collide_once_legal_stay_apart(tmp_path: Path) -> None:
    import motioncurves as mc

    c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    clip = mc.Clip({"a:b.Xposition": c, "a b.Xposition": c, "1st.tx": c})
    for ext in (".ma", ".anim"):
        report = write_maya(clip, tmp_path / f"c{ext}")
        assert [report[n]["maya_name"] for n in clip.names] == ["a_b.translateX", "a_b_2.translateX",
                                                                "_1st.translateX"]
        assert read_maya(tmp_path / f"c{ext}").names == clip.names


@pytest.mark.parametrize("ext", [".ma", ".anim"])
def test_bvh_skeleton_not_written_is_said_once(ext: str, tmp_path: Path) -> None:
    clip = read_any(DATA / BVHS[1])
    report = write_maya(clip, tmp_path / f"take{ext}")
    said = [(n, note) for n, e in report.items() for note in e["notes"] if "BVH skeleton" in note]
    assert len(said) == 1  # once per file
    joints = [j["name"] for j in clip.meta["bvh"]["joints"] if any(n.startswith(j["name"] + ".") for n in clip.names)]
    assert f"the {len(joints)} joints the Maya scene must already have, named {joints[0]}, " in said[0][1]
    assert "not written" in said[0][1]
    plain = clip.replace(meta={})  # not from a BVH: nothing said
    assert not any("BVH skeleton" in note for e in write_maya(plain, tmp_path / f"p{ext}").values()
                   for note in e["notes"])
