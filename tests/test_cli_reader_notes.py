"""What a reader does not keep is said by every command that reads the file, once.

``convert``, ``check`` and ``info`` print the notes of :func:`motioncurves.io.read_clips` (glTF
channels not read, USD attributes not read, Lottie properties baked or not read, Maya attributes
not read) on stderr, one line each, and a note shared by more than three channels once with the
count; ``--strict`` makes the first note the error (exit 1, one line) for every source. A writer's
note many channels share is said once for every target (USD, Maya, glTF ...). And the smaller
things: ``.ktx`` for ``.ktv`` named, both spellings of the time units, the usage line, ``info DIR``.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import motioncurves as mc
from motioncurves.cli import main
from motioncurves.io import read_clips

DATA = Path(__file__).parent / "data"
BOX = DATA / "gltf" / "BoxAnimated" / "glTF-Embedded" / "BoxAnimated.gltf"
LOTTIE = DATA / "lottie" / "lottie-docs_auto_orient.json"
ENV = {**os.environ, "PYTHONPATH": str(Path(mc.__file__).parents[1])}


def run(capsys: pytest.CaptureFixture[str], *argv: object) -> tuple[int, str, str]:
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:  # (argparse's usage errors)
        code = int(e.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def cli(*argv: object) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "motioncurves", *map(str, argv)], capture_output=True, text=True,
                          env=ENV, timeout=300)


def _pointer_gltf(tmp_path: Path) -> Path:
    """BoxAnimated with one more channel, a KHR_animation_pointer target (a material colour)."""
    doc = json.loads(BOX.read_text())
    doc["animations"][0]["channels"].append({"sampler": 0, "target": {
        "path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": "/materials/0/emissiveFactor"}}}})
    doc.setdefault("extensionsUsed", []).append("KHR_animation_pointer")
    f = tmp_path / "pointer.gltf"
    f.write_text(json.dumps(doc))
    return f


USDA = """#usda 1.0
(
    timeCodesPerSecond = 24
)
""" + "".join(f"""
def Xform "Ball{i}"
{{
    double3 xformOp:translate.timeSamples = {{ 0: (0, 0, 0), 10: ({i}, 2, 3) }}
    uniform token[] xformOpOrder = ["xformOp:translate"]
    double ty.timeSamples = {{ 0: 0, 10: {i + 1} }}
}}
""" for i in range(5))


def _usda(tmp_path: Path) -> Path:
    pytest.importorskip("pxr")
    f = tmp_path / "balls.usda"
    f.write_text(USDA)
    return f


def _three(f: Path, tmp_path: Path) -> list[tuple[str, list[object]]]:
    """The three commands that read ``f``: convert (to JSON), check and info."""
    return [("convert", ["convert", f, tmp_path / "o.json"]), ("check", ["check", f]), ("info", ["info", f])]


def _warnings(err: str, verb: str) -> list[str]:
    return [ln for ln in err.splitlines() if ln.startswith(f"motioncurves {verb}: warning: ")]


# -- notes from the readers, in convert, check and info ------------------------------------------------------


def test_the_gltf_readers_channel_not_read_is_said_by_convert_check_and_info(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    f = _pointer_gltf(tmp_path)
    clips = read_clips(f)
    assert [str(n) for n in clips.notes] == [
        f"{f}: field animations[0].channels[2].target: animation 'animation0' channel 2 not read: it targets no "
        "node (an extension's target, KHR_animation_pointer's: a material, camera or light property), which "
        "motioncurves does not read"]
    for verb, argv in _three(f, tmp_path):
        code, out, err = run(capsys, *argv)
        assert code == 0, err
        assert _warnings(err, verb) == [f"motioncurves {verb}: warning: {clips.notes[0]}"], err
    code, out, err = run(capsys, "info", f, "--format", "json")
    assert code == 0 and json.loads(out) and _warnings(err, "info")  # (stdout stays JSON)


def test_usd_attributes_not_read_are_said_once_for_many_prims(capsys: pytest.CaptureFixture[str],
                                                              tmp_path: Path) -> None:
    f = _usda(tmp_path)
    clips = read_clips(f)
    assert clips[""].names == tuple(f"/Ball{i}.ty" for i in range(5))
    assert sorted(n.channel for n in clips.notes) == sorted(f"/Ball{i}.xformOp:translate" for i in range(5))
    assert all("time samples of type double3 not read" in n.message for n in clips.notes)
    for verb, argv in _three(f, tmp_path):
        code, _, err = run(capsys, *argv)
        assert code == 0, err
        lines = _warnings(err, verb)
        assert lines == [f"motioncurves {verb}: warning: {f}: 5 channels (/Ball0.xformOp:translate, "
                         "/Ball1.xformOp:translate, /Ball2.xformOp:translate, and 2 more): time samples of type "
                         "double3 not read: motioncurves reads spline-valued attributes and time-sampled double, "
                         "float, half ones"], err


def test_lottie_notes_are_said_by_convert_check_and_info(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    notes = [str(n) for n in read_clips(LOTTIE).notes]
    assert notes and all(n.startswith(f"{LOTTIE}: ") for n in notes)
    assert any("baked into keys" in n for n in notes) and any("precompositions" in n for n in notes)
    for verb, argv in _three(LOTTIE, tmp_path):
        code, _, err = run(capsys, *argv)
        assert code == 0, err
        assert _warnings(err, verb) == [f"motioncurves {verb}: warning: {n}" for n in notes], err


MISSPELT = '''//Maya ASCII 2020 scene
createNode animCurveTL -n "ball_translateY";
\tsetAttr ".tan" 18;
\tsetAttr ".tnn" 2;
\tsetAttr -s 2 ".ktv[0:1]"  1 0 10 5;
// End of misspelt.ma
'''


def test_a_misspelt_maya_attribute_is_warned_by_check_and_info_too(capsys: pytest.CaptureFixture[str],
                                                                   tmp_path: Path) -> None:
    f = tmp_path / "misspelt.ma"
    f.write_text(MISSPELT)
    for verb, argv in _three(f, tmp_path):
        code, _, err = run(capsys, *argv)
        assert code == 0, err
        lines = _warnings(err, verb)
        assert len(lines) == 1 and f"{f}: channel ball_translateY: line 4: unknown attribute '.tnn'" in lines[0], err


# -- --strict, for every source --------------------------------------------------------------------------------


def test_strict_makes_the_note_the_error_for_a_gltf_source(tmp_path: Path) -> None:
    f = _pointer_gltf(tmp_path)
    out = tmp_path / "o.json"
    for argv in (["convert", f, out, "--strict"], ["check", f, "--strict"], ["info", f, "--strict"]):
        r = cli(*argv)
        assert r.returncode == 1, (argv, r.stderr)
        assert "Traceback" not in r.stderr and r.stderr.strip().count("\n") == 0, r.stderr
        assert r.stderr.startswith(f"{f}: field animations[0].channels[2].target: animation 'animation0' channel 2 "
                                   "not read: it targets no node"), r.stderr
    assert not out.exists()
    assert cli("convert", BOX, out, "--strict").returncode == 0  # nothing to note: strict reads it


def test_strict_usd_and_lottie_sources_and_the_count_of_the_others(tmp_path: Path) -> None:
    r = cli("convert", LOTTIE, tmp_path / "o.json", "--strict")
    assert r.returncode == 1 and "Traceback" not in r.stderr and r.stderr.strip().count("\n") == 0
    n = len(read_clips(LOTTIE).notes)
    assert r.stderr.startswith(f"{LOTTIE}: ") and f"(and {n - 1} more notes)" in r.stderr, r.stderr
    f = _usda(tmp_path)
    r = cli("check", f, "--strict")
    assert r.returncode == 1 and r.stderr.strip().count("\n") == 0 and "Traceback" not in r.stderr
    assert r.stderr.startswith(f"{f}: channel /Ball0.xformOp:translate: time samples of type double3 not read")
    assert "(and 4 more notes)" in r.stderr
    with pytest.raises(mc.FormatError, match=r"channel /Ball0\.xformOp:translate: time samples"):
        read_clips(f, strict=True)


# -- a writer's note many channels share: once, for every target -------------------------------------------------


def _many(tmp_path: Path, n: int = 60) -> Path:
    """``n`` nodes, each a counted cycle (tx) and a step_next key (ty): notes every channel shares."""
    chs: dict[str, mc.Curve] = {}
    for i in range(n):
        chs[f"n{i}.tx"] = mc.Curve([mc.Key(0, 0.0), mc.Key(10, float(i + 1)), mc.Key(20, 0.5)],
                                   post=mc.Extrapolation("cycle", count=2))
        chs[f"n{i}.ty"] = mc.Curve([mc.Key(0, 0.0, interp="step_next"), mc.Key(10, float(i + 1)), mc.Key(20, 0.0)])
    f = tmp_path / "many.json"
    mc.save(mc.Clip(chs), f)
    return f


@pytest.mark.parametrize("target", ["usda", "ma", "anim"])
def test_a_writers_note_shared_by_many_channels_is_said_once(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                                             target: str) -> None:
    if target == "usda":
        pytest.importorskip("pxr")
    src = _many(tmp_path)
    code, out, err = run(capsys, "convert", src, tmp_path / f"o.{target}", "--report")
    assert code == 0, err
    report = json.loads(out)
    lines = err.splitlines()
    note = "counted cycles written out as keys"
    tx = [f"n{i}.tx" for i in range(60)]
    assert all(note in report[n]["notes"] for n in tx)  # the report keeps each channel's
    said = [ln for ln in lines if note in ln]
    assert said == [f"motioncurves convert: note: 60 channels (n0.tx, n1.tx, n2.tx, and 57 more): {note} "
                    "(--report lists each)"], said
    # every note of the report is said: on its channel's own line or in a line counting 60 (or 120) channels
    per_channel = [ln for ln in lines if re.match(r"motioncurves convert: note: n\d+\.t[xy]: ", ln)]
    assert not per_channel, per_channel[:3]
    counts = [int(m.group(1)) for ln in lines if (m := re.match(r"motioncurves convert: note: (\d+) channels \(", ln))]
    assert counts and all(c in (60, 120) for c in counts)
    assert len(lines) < 12, lines


def test_many_rotate_orders_to_maya_are_said_once(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """A 31-joint BVH take to .ma: the rotateOrder of each node (its name in the note) in one line."""
    bvh = DATA / "bvh" / "npybvh_example_cmu.bvh"
    code, out, err = run(capsys, "convert", bvh, tmp_path / "take.ma", "--report")
    assert code == 0
    report = json.loads(out)
    rot = [n for n, e in report.items() if any(".rotateOrder xyz" in x for x in e["notes"])]
    assert len(rot) == 31
    said = [ln for ln in err.splitlines() if "rotateOrder" in ln]
    assert said == [f"motioncurves convert: note: 31 channels ({', '.join(rot[:3])}, and 28 more): <node>.rotateOrder "
                    "xyz (from the channels' rotation_order ZYX) (--report lists each)"], said
    assert len(err.splitlines()) < 10, err  # (was 36)


def test_many_resampled_gltf_channels_are_said_once(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    src = _many(tmp_path, 5)
    code, out, err = run(capsys, "convert", src, tmp_path / "o.glb", "--report")
    assert code == 0, err
    chans = json.loads(out)["animations"]["animation"]["channels"]
    resampled = [n for n, c in chans.items() if c["method"] == "resampled"]
    assert len(resampled) == 10
    keys = [chans[n]["keys"] for n in resampled]
    worst = max(resampled, key=lambda n: chans[n]["max_error"])
    lines = [ln for ln in err.splitlines() if "resampled" in ln]
    assert lines == [f"motioncurves convert: note: 10 channels (animation/n0.tx, animation/n0.ty, animation/n1.tx, "
                     f"and 7 more) resampled to {min(keys)}{'' if min(keys) == max(keys) else f'-{max(keys)}'} "
                     f"CUBICSPLINE keys, largest error {chans[worst]['max_error']:.3g} (animation/{worst}) "
                     "(--report lists each)"], lines


# -- the smaller things -----------------------------------------------------------------------------------------


def test_ktx_for_ktv_is_named_with_its_line(tmp_path: Path) -> None:
    f = tmp_path / "ktx.ma"
    f.write_text(MISSPELT.replace('".tnn" 2', '".tan" 18').replace('".ktv[0:1]"', '".ktx[0:1]"'))
    r = cli("check", f)
    assert r.returncode == 1 and "Traceback" not in r.stderr and r.stderr.strip().count("\n") == 0, r.stderr
    assert r.stderr.strip() == (f"{f}: channel ball.translateY: the curve has no keys (.ktv); its node sets '.ktx' "
                                "(line 5), which the reader does not know (.ktv misspelt?)")


def test_both_spellings_of_the_time_units(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    csv = tmp_path / "ball.csv"
    csv.write_text("time,ball.tx\n0,0.0\n0.5,1.0\n1,0.0\n")
    for spelling, unit in (("second", "second"), ("seconds", "second"), ("frame", "frame"), ("frames", "frame")):
        out = tmp_path / f"{spelling}.json"
        code, _, err = run(capsys, "convert", csv, out, "--time-unit", spelling)
        assert code == 0, err
        assert mc.load(out).time_unit == unit
    src = tmp_path / "seconds.json"
    for spelling, unit in (("frame", "frame"), ("frames", "frame"), ("second", "second"), ("seconds", "second")):
        out = tmp_path / f"retimed_{spelling}.json"
        code, _, err = run(capsys, "retime", src if unit == "frame" else tmp_path / "frame.json", out, "--unit",
                           spelling)
        assert code == 0, err
        assert mc.load(out).time_unit == unit
    code, _, err = run(capsys, "convert", csv, tmp_path / "x.json", "--time-unit", "hours")
    assert code == 2 and "invalid choice: 'hours'" in err


def test_the_usage_line_says_in_out_or_many_inputs(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    for verb in ("convert", "retime", "to-euler"):
        code, _, err = run(capsys, verb, tmp_path / "a.json")
        assert code == 2
        usage = " ".join(err.split())
        assert "IN OUT | --out-dir DIR IN [IN ...]" in usage and "IN [OUT]" not in usage, usage


def test_info_on_a_directory_says_what_to_do(tmp_path: Path) -> None:
    r = cli("info", tmp_path)
    assert r.returncode == 1 and "Traceback" not in r.stderr and r.stderr.strip().count("\n") == 0
    assert r.stderr.startswith(f"motioncurves info: {tmp_path} is a directory: info describes one file")
    assert f"check {tmp_path}" in r.stderr and "--from" not in r.stderr
