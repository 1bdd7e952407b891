"""Where ``convert`` and the library's atomic saves write: an existing device, pipe or folder is
refused (the rename would turn it into a plain file), ``-`` is a usage error, and a conversion that
writes nothing animated, or drops parts of the scene, says so; a missing input is a
FileNotFoundError as well as a FormatError."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

import motioncurves as mc
from motioncurves.cli import main
from motioncurves.errors import FormatError

DATA = Path(__file__).parent / "data"
CMU = DATA / "bvh" / "npybvh_example_cmu.bvh"
BALL = Path(mc.__file__).parent / "examples" / "bouncing_ball.json"


def run(capsys: pytest.CaptureFixture[str], *argv: str | Path) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes")
@pytest.mark.parametrize("to", ["json", "csv", "bvh"])
def test_convert_refuses_a_named_pipe_as_output(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                                to: str) -> None:
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    code, out, err = run(capsys, "convert", BALL, fifo, "--to", to)
    assert code == 1 and out == ""
    assert err.strip().splitlines() == [err.strip()]  # one line
    assert err.startswith(f"{fifo}: is not a regular file (a device or pipe)")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)  # still a pipe, not replaced by a file
    assert os.listdir(tmp_path) == ["pipe"]  # no temporary left


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes")
def test_library_saves_refuse_a_pipe_or_a_folder(tmp_path: Path) -> None:
    clip = mc.load(BALL)
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    folder = tmp_path / "folder.json"
    folder.mkdir()
    for target in (fifo, folder):
        with pytest.raises(FormatError, match="is not a regular file|is a folder") as e:
            mc.save(clip, target)
        assert str(target) in str(e.value)
        with pytest.raises(FormatError, match="is not a regular file|is a folder"):
            mc.io.write_any(clip, target, fmt="csv")
        with pytest.raises(FormatError, match="is not a regular file|is a folder"):
            mc.format.write_atomic(target, "x")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode) and folder.is_dir()
    assert sorted(os.listdir(tmp_path)) == ["folder.json", "pipe"]


def test_convert_to_dash_is_a_usage_error(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                          monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as e:
        main(["convert", str(BALL), "-", "--to", "csv"])
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert "OUT '-': the output goes to a file" in err
    assert os.listdir(tmp_path) == []  # no file named "-"


INTERP_GLB = DATA / "gltf" / "InterpolationTest" / "glTF-Binary" / "InterpolationTest.glb"


def test_gltf_to_bvh_with_nothing_animated_is_refused(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "it.bvh"
    code, _, err = run(capsys, "convert", INTERP_GLB, out)  # the first clip, 'Step Scale': scale channels only
    assert code == 1
    last = err.strip().splitlines()[-1]
    assert last.startswith(f"{out}: BVH cannot hold any of the clip's 3 channels")
    assert "nothing animated would be written (scale: Cube.scale.x, Cube.scale.y, Cube.scale.z)" in last
    assert not out.exists() and os.listdir(tmp_path) == []
    clip = mc.io.read_gltf(INTERP_GLB)["Step Scale"]
    with pytest.raises(FormatError, match="nothing animated would be written"):
        mc.io.write_any(clip, out)
    with pytest.raises(FormatError, match="nothing animated would be written"):
        mc.io.write_bvh(clip, out)
    assert not out.exists()
    # a clip with a rotation is written as before
    code, _, err = run(capsys, "convert", INTERP_GLB, out, "--clip", "Step Rotation")
    assert code == 0 and out.exists()


@pytest.mark.parametrize("ext", ["json", "bvh", "csv", "glb", "gltf", "usda", "ma", "anim", "fbx"])
def test_a_missing_input_is_a_file_not_found_error(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                                   ext: str) -> None:
    from motioncurves.errors import MissingFile

    missing = tmp_path / f"nope.{ext}"
    for read in (mc.io.read_any, mc.io.read_clips) + ((mc.load,) if ext == "json" else ()):
        with pytest.raises(FileNotFoundError) as e:
            read(missing)
        assert isinstance(e.value, FormatError) and isinstance(e.value, MissingFile)
        assert str(e.value) == f"{missing}: no such file"
        assert e.value.errno == 2 and e.value.filename == str(missing)
    code, out, err = run(capsys, "convert", missing, tmp_path / "out.json")
    assert (code, out, err) == (1, "", f"{missing}: no such file\n")


CESIUM = DATA / "gltf" / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
TRIANGLE = DATA / "gltf" / "AnimatedTriangle" / "glTF-Embedded" / "AnimatedTriangle.gltf"
MOCAPBANK = DATA / "bvh" / "bvh-python_test_mocapbank.bvh"


def _notes(err: str) -> list[str]:
    return [ln for ln in err.splitlines() if ln.startswith("motioncurves convert: note: ")]


def test_gltf_without_base_says_what_of_the_scene_is_not_carried(capsys: pytest.CaptureFixture[str],
                                                                 tmp_path: Path) -> None:
    code, _, err = run(capsys, "convert", CESIUM, tmp_path / "cm.glb")
    assert code == 0
    said = [n for n in _notes(err) if "not carried" in n]
    assert said == ["motioncurves convert: note: not carried from CesiumMan.gltf: 1 mesh, 1 skin, 1 material, "
                    "1 texture, 1 image (written without a base model, the file holds the node tree and the animation "
                    "only; --base CesiumMan.gltf, base= in Python, writes into the source model and keeps them)"]
    code, _, err = run(capsys, "convert", CESIUM, tmp_path / "cm2.glb", "--base", CESIUM)
    assert code == 0 and not [n for n in _notes(err) if "not carried" in n]
    report = mc.io.write_any(mc.io.read_any(CESIUM), tmp_path / "cm3.glb")
    assert any("not carried from CesiumMan.gltf" in n for n in report["notes"])


@pytest.mark.parametrize("src, ext, said", [
    (MOCAPBANK, "csv", "the BVH skeleton is not written: the hierarchy and OFFSETs of its 19 joints; CSV holds the "
                       "curves only"),
    (MOCAPBANK, "usda", "the BVH skeleton is not written: the hierarchy and OFFSETs of its 19 joints and the length "
                        "unit (cm); USD holds the curves only"),
    (TRIANGLE, "usda", "the glTF node tree is not written: the hierarchy and rest transforms of its 1 node and the "
                       "length unit (metres, glTF's); USD holds the curves only"),
])
def test_curves_only_targets_say_the_skeleton_is_not_written(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                                            src: Path, ext: str, said: str) -> None:
    if ext == "usda":
        pytest.importorskip("pxr")
    extra = ["--length-unit", "cm"] if ext == "usda" and src.suffix == ".bvh" else []
    code, _, err = run(capsys, "convert", src, tmp_path / f"out.{ext}", *extra)
    assert code == 0
    lines = [n for n in _notes(err) if said in n]
    assert len(lines) == 1, err  # once, not per channel


def test_advice_names_the_command_line_flags(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    clip = mc.load(BALL)
    with pytest.raises(FormatError) as e:
        mc.io.write_any(clip, tmp_path / "x.fbx")
    assert "cannot write fbx files (writable: .json" in str(e.value)
    assert ".fbx" not in str(e.value).split("(writable:")[1]
    code, _, err = run(capsys, "convert", BALL, tmp_path / "x.csv")
    assert code == 0 and "sample more finely (convert --step, --frames; write_csv's step=" in err
    with pytest.raises(FormatError, match=r"give the document \(--base DOC.json; write_lottie's base=\)"):
        mc.io.write_lottie(clip, tmp_path / "x.json")
