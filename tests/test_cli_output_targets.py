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

