"""``motioncurves convert IN OUT``: every format pair, options, one-line errors, atomic output."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.cli import main
from motioncurves.io.bvh import read_bvh
from motioncurves.io.csv import read_csv
from motioncurves.io.gltf import read_gltf

DATA = Path(__file__).parent / "data"
EXAMPLES = Path(mc.__file__).parent / "examples"
INTERP = DATA / "gltf" / "InterpolationTest" / "glTF" / "InterpolationTest.gltf"
INTERP_GLB = DATA / "gltf" / "InterpolationTest" / "glTF-Binary" / "InterpolationTest.glb"
BOX = DATA / "gltf" / "BoxAnimated" / "glTF-Embedded" / "BoxAnimated.gltf"
CMU = DATA / "bvh" / "npybvh_example_cmu.bvh"
BALL = Path(mc.__file__).parent / "examples" / "bouncing_ball.json"


def run(capsys: pytest.CaptureFixture[str], *argv: str | Path) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_gltf_to_json_to_glb(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    j = tmp_path / "cubic.json"
    code, out, err = run(capsys, "convert", INTERP, j, "--clip", "CubicSpline Rotation")
    assert (code, out, err) == (0, "", "")
    src = read_gltf(INTERP)["CubicSpline Rotation"]
    clip = mc.load(j)
    assert clip.channels["Cube.004.rotation"].keys == src.channels["Cube.004.rotation"].keys
    g = tmp_path / "back.glb"
    code, out, err = run(capsys, "convert", j, g, "--report")
    # the only note: what of the source document a write without --base does not carry
    assert code == 0 and err == ("motioncurves convert: note: not carried from InterpolationTest.gltf: 10 meshes, "
                                 "10 materials (written without a base model, the file holds the node tree and the "
                                 "animation only; --base InterpolationTest.gltf, base= in Python, writes into the "
                                 "source model and keeps them)\n")
    report = json.loads(out)
    assert report["animations"]["CubicSpline Rotation"]["channels"]["Cube.004.rotation"]["method"] == "exact"
    again = read_gltf(g)
    assert list(again) == ["CubicSpline Rotation"]
    assert (
        again["CubicSpline Rotation"].channels["Cube.004.rotation"].keys
        == src.channels["Cube.004.rotation"].keys
    )
    # the default clip is the first animation
    code, _, _ = run(capsys, "convert", INTERP_GLB, j)
    assert code == 0 and list(mc.load(j).channels) == ["Cube.scale.x", "Cube.scale.y", "Cube.scale.z"]


def test_gltf_into_a_base_model(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    j = tmp_path / "box.json"
    assert run(capsys, "convert", BOX, j)[0] == 0
    out = tmp_path / "box.gltf"
    code, _, err = run(capsys, "convert", j, out, "--base", BOX, "--tolerance", "1e-4")
    assert code == 0 and err == ""
    doc = json.loads(out.read_text())
    assert len(doc["meshes"]) == len(json.loads(BOX.read_text())["meshes"])


def test_bvh_json_bvh_and_csv(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    j, b, c = tmp_path / "cmu.json", tmp_path / "cmu.bvh", tmp_path / "cmu.csv"
    assert run(capsys, "convert", CMU, j)[0] == 0
    assert run(capsys, "convert", j, b)[0] == 0  # the hierarchy travels in the clip's meta
    src, back = read_bvh(CMU), read_bvh(b)
    for n in src.channels:
        assert back.channels[n].keys == src.channels[n].keys
    assert run(capsys, "convert", CMU, c)[0] == 0
    assert (
        run(capsys, "convert", c, tmp_path / "fromcsv.json", "--fps", "120", "--interp", "constant")[0] == 0
    )
    clip = mc.load(tmp_path / "fromcsv.json")
    assert clip.fps == 120 and {k.interp for k in clip.channels["Hips.Xposition"].keys} == {"constant"}
    np.testing.assert_array_equal(
        clip.channels["Hips.Xposition"].values, src.channels["Hips.Xposition"].values
    )
    code, _, _ = run(capsys, "convert", CMU, tmp_path / "cm.json", "--length-unit", "inch")
    assert code == 0 and mc.load(tmp_path / "cm.json").channels["Hips.Xposition"].unit == "inch"


def test_formats_named_explicitly(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    src = tmp_path / "table.txt"
    src.write_text("time,a\n0,1\n10,2\n")
    out = tmp_path / "clip.data"
    code, _, err = run(capsys, "convert", src, out, "--from", "csv", "--to", "json")
    assert (code, err) == (0, "")
    assert mc.load(out).channels["a"].values.tolist() == [1.0, 2.0]
    g = tmp_path / "x.bin"
    ok = tmp_path / "ok.csv"
    ok.write_text("time,A.translation.x\n0,1\n1,2\n")
    assert run(capsys, "convert", ok, g, "--to", "glb")[0] == 0
    assert g.read_bytes()[:4] == b"glTF"


def test_resampling_is_noted(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    clip = mc.Clip({"A.translation.x": mc.Curve([mc.Key(0, 0, "cubic"), mc.Key(10, 1, "linear")])}, fps=24)
    j = tmp_path / "ease.json"
    clip.save(j)
    code, out, err = run(capsys, "convert", j, tmp_path / "ease.gltf")
    assert code == 0 and out == ""
    assert err.startswith("motioncurves convert: note: animation/A.translation.x resampled to ")


def test_other_verbs_take_clip(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "sample", INTERP, "--clip", "Linear Translation", "--times", "0,1")
    assert code == 0 and list(json.loads(out)["channels"]) == [f"Cube.009.translation.{c}" for c in "xyz"]
    code, out, _ = run(capsys, "check", CMU)
    assert code == 0 and out == "ok\n"


def _bad_inputs(tmp: Path) -> list[tuple[str, list[str], str]]:
    cut = tmp / "cut.gltf"
    cut.write_bytes(INTERP.read_bytes()[:5000])
    glb = tmp / "cut.glb"
    glb.write_bytes(INTERP_GLB.read_bytes()[:3000])
    bvh = tmp / "bad.bvh"
    bvh.write_text(CMU.read_text().replace("JOINT LeftLeg\n", "JOINT LeftLeg\n}\n", 1))
    short = tmp / "short.bvh"
    short.write_text(CMU.read_text()[:-3000])
    csv = tmp / "ragged.csv"
    csv.write_text("time,a,b\n0,1,2\n1,2\n")
    noext = tmp / "clip.xyz"
    noext.write_text("{}")
    return [
        ("truncated gltf", [str(cut)], "cut.gltf: not valid JSON"),
        ("truncated glb", [str(glb)], "cut.glb: truncated GLB: its header declares"),
        ("bad bvh hierarchy", [str(bvh)], "bad.bvh: line"),
        ("truncated bvh", [str(short)], "short.bvh: line"),
        ("ragged csv", [str(csv)], "ragged.csv: line 3: row has 2 values, expected 3"),
        ("unknown extension", [str(noext)], "cannot tell the format from the extension '.xyz'"),
        ("clip on a single clip", [str(CMU), "--clip", "x"], "--clip does not apply"),
        ("no such clip", [str(INTERP), "--clip", "x"], "no clip named 'x'"),
        ("missing input", [str(tmp / "nope.bvh")], "nope.bvh: no such file"),
    ]


@pytest.mark.parametrize("index", range(9))
def test_bad_input_exits_1_and_keeps_out(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, index: int
) -> None:
    name, args, message = _bad_inputs(tmp_path)[index]
    out = tmp_path / "existing.json"
    out.write_text('{"precious": true}\n')
    before = sorted(p.name for p in tmp_path.iterdir())
    code, stdout, err = run(capsys, "convert", args[0], out, *args[1:])
    assert code == 1, name
    assert stdout == ""
    assert err.count("\n") == 1 and message in err and "Traceback" not in err, err
    assert out.read_text() == '{"precious": true}\n'  # byte-identical
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # no temporary file left


def test_unwritable_targets_keep_out(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "existing.glb"
    out.write_bytes(b"precious")
    code, _, err = run(capsys, "convert", EXAMPLES / "blinking_light.json", out)  # nothing glTF animates
    assert code == 1 and "has no channel that targets a glTF node" in err and err.count("\n") == 1, err
    assert out.read_bytes() == b"precious"
    bvh = tmp_path / "existing.bvh"
    bvh.write_bytes(b"precious")
    code, _, err = run(capsys, "convert", BALL, bvh)
    assert code == 1 and "no BVH hierarchy" in err
    assert bvh.read_bytes() == b"precious"
    with pytest.raises(SystemExit) as e:  # an option for another format: a usage error
        main(["convert", str(BALL), str(tmp_path / "x.csv"), "--base", str(BOX)])
    assert e.value.code == 2 and "applies to a glTF or Lottie target" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        main(["convert", str(BALL), str(tmp_path / "x.gltf"), "--tolerance", "-1"])
    assert e.value.code == 2 and "--tolerance must be a positive number" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["existing.bvh", "existing.glb"]


def test_subprocess_one_line_no_traceback(tmp_path: Path) -> None:
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT A\n{\n OFFSET 0 0\n}\n")
    out = tmp_path / "o.json"
    out.write_text("keep")
    env = dict(os.environ, PYTHONPATH=str(Path(mc.__file__).parents[1]))
    r = subprocess.run(
        [sys.executable, "-m", "motioncurves.cli", "convert", str(bad), str(out)],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert r.returncode == 1 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert r.stderr.startswith(f"{bad}: line 5: expected an OFFSET value (a number), found '}}'")
    assert out.read_text() == "keep"


def test_csv_read_options_are_applied(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    src = tmp_path / "s.csv"
    src.write_text("time,a\n0,0\n0.5,1\n")
    j = tmp_path / "s.json"
    assert run(capsys, "convert", src, j, "--time-unit", "second", "--fps", "50")[0] == 0
    clip = mc.load(j)
    assert clip.time_unit == "second" and clip.fps == 50
    direct = read_csv(src, time_unit="second", fps=50).channels["a"]
    assert direct.times.tolist() == clip.channels["a"].times.tolist() == [0, 0.5]
    assert direct.values.tolist() == clip.channels["a"].values.tolist() == [0, 1]


def test_a_renaming_the_target_forces_is_reported_and_matches_the_file(tmp_path: Path,
                                                                      capsys: pytest.CaptureFixture[str]) -> None:
    """USD reads `ball.tx` back as `/ball.tx`: the report names each channel's name in the file
    (``name_in_file``) with a note, the name is the one our reader gives, and `convert` says so on
    stderr in one line; Maya writes `ball.tx` as `ball.translateX` (``maya_name``), read back by
    our reader as `ball.tx` (the file records it)."""
    c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    clips = [mc.load(p) for p in sorted(EXAMPLES.glob("*.json"))]
    clips.append(mc.Clip({"grp|ob.fl": c, "ob.rotation.x": c, "cam.focal_length": c}))
    for ext in ("usda", "usdc", "ma", "anim", "csv"):
        written = 0
        for k, clip in enumerate(clips):
            out = tmp_path / f"c{k}.{ext}"
            try:
                report = mc.io.write_any(clip, out)
            except mc.FormatError as e:  # what the format cannot hold (USD: quaternion channels)
                assert "cannot hold" in str(e) or "not a valid USD prim path" in str(e)
                continue
            written += 1
            back = mc.io.read_any(out).names
            for name, entry in report.items():
                there = entry.get("name_in_file", name)
                assert set([there] if isinstance(there, str) else there) <= set(back), (ext, name, there, back)
                assert (there != name) == any(n.startswith("read back as ") for n in entry["notes"]), (ext, entry)
                if ext in ("usda", "usdc") and isinstance(clip.channels[name], mc.QuaternionCurve):
                    from motioncurves.io.rotations import euler_names

                    assert there == list(euler_names("usd", name))  # as Euler angles, xformOp:rotateX/Y/Z
                elif ext in ("usda", "usdc"):
                    assert there == "{}.{}".format(*mc.io.usd.usd_name(name))  # the writer's naming rule
        assert written >= len(clips) - 2, ext
    src = EXAMPLES / "bouncing_ball.json"
    assert main(["convert", str(src), str(tmp_path / "b.ma"), "--report"]) == 0
    out, err = capsys.readouterr()
    doc = json.loads(out)  # Maya's attribute is translateX; our reader gives the channel's own name back
    assert "name_in_file" not in doc["ball.tx"] and doc["ball.tx"]["maya_name"] == "ball.translateX"
    assert "3 channels written as Maya attributes (ball.tx -> ball.translateX" in err, err
    assert mc.io.read_any(tmp_path / "b.ma").names == mc.load(src).names
    assert main(["convert", str(src), str(tmp_path / "b.anim"), "--report"]) == 0
    out, err = capsys.readouterr()
    assert "renames" not in err and all("name_in_file" not in e for e in json.loads(out).values())


def test_unknown_output_extension_is_a_usage_error(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    from motioncurves import io as mcio

    for name, message in (("x.xyz", "cannot tell the output format from the extension '.xyz'"),
                          ("x.fbx", "motioncurves cannot write fbx files")):
        with pytest.raises(SystemExit) as e:
            main(["convert", str(BALL), str(tmp_path / name)])
        err = capsys.readouterr().err
        assert e.value.code == 2 and message in err, err
        assert all(ext in err for ext in mcio.extensions(writable=True))
        assert not (tmp_path / name).exists()
    with pytest.raises(SystemExit) as e:
        main(["convert", "--help"])
    helptext = " ".join(capsys.readouterr().out.split())
    for ext in mcio.extensions():  # every registered extension, and Lottie, in the help
        assert ext in helptext, ext
    assert "Lottie" in helptext and "lottie" in helptext


def test_convert_bvh_to_maya_says_the_skeleton_is_not_written(tmp_path: Path) -> None:
    src = Path(__file__).parent / "data" / "bvh" / "npybvh_example_cmu.bvh"
    proc = subprocess.run([sys.executable, "-m", "motioncurves", "convert", str(src), str(tmp_path / "t.ma")],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.count("the BVH skeleton (joints, OFFSETs, hierarchy) is not written") == 1
