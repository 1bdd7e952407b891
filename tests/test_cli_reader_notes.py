"""What a reader does not keep is said by every command that reads the file, once.

``convert``, ``check`` and ``info`` print the notes of :func:`motioncurves.io.read_clips` (glTF
channels not read, USD attributes not read, Lottie properties baked or not read, Maya attributes
not read) on stderr, one line each, and a note shared by more than three channels once with the
count; ``--strict`` makes the first note the error (exit 1, one line) for every source. A writer's
note many channels share is said once for every target (USD, Maya, glTF ...). And the smaller
things: ``.ktx`` for ``.ktv`` named, both spellings of the time units, the usage line, ``info DIR``.

The notes are ``mc.io.Note`` values the readers record while they read (kind, place, figure; USD
without opening the stage again), a shared note says the worst figure and whose it is (FBX's
counted repetitions against ufbx's own evaluation), ``to-euler`` and the Blender add-on's import
say them too, ``info --format json`` lists them, and FBX notes the frame rate and unit it assumes.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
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
    assert any("baked into keys" in n for n in notes)
    assert not any("precompositions" in n for n in notes)  # its asset's layers animate nothing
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
    more = f"(and {n - 1} more note{'s' if n != 2 else ''})"
    assert n >= 2 and r.stderr.startswith(f"{LOTTIE}: ") and more in r.stderr, r.stderr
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


# -- structured notes: kind, place and figure, said in one place ------------------------------------------------

FBX = DATA / "fbx" / "motionbuilder_extrapolation_relative_count_7700_ascii.fbx"


def _fbx_many(tmp_path: Path, n: int) -> Path:
    """FBX's relative-count take with ``n`` nodes, each an X translation keyed 0 -> i+1 that cycles for
    ever before its keys and repeats relatively once after them: ufbx then holds, past the repetition,
    the value the repetition reached (2 (i+1)), motioncurves the end key's (i+1)."""
    pytest.importorskip("ufbx")
    text = FBX.read_text()
    model = re.search(r'\tModel: 1709180908784, "Model::pCube1", "Mesh" \{.*?\n\t\}\n', text, re.S)
    curve = re.search(r'\tAnimationCurve: 1707302365072, .*?\n\t\}\n', text, re.S)
    cnode = re.search(r'\tAnimationCurveNode: 1707302364240, .*?\n\t\}\n', text, re.S)
    assert model and curve and cnode
    models, curves, cnodes, conns = [], [], [], []
    for i in range(n):
        mid, cid, nid = 900000000 + i, 910000000 + i, 920000000 + i
        models.append(model.group(0).replace("1709180908784", str(mid)).replace("Model::pCube1", f"Model::n{i}")
                      .replace('"Mesh"', '"Null"'))
        curves.append(curve.group(0).replace("1707302365072", str(cid)).replace("a: 0,10", f"a: 0,{i + 1}")
                      .replace("Pre-Extrapolation:  {\n\t\t\tType: A\n\t\t\tRepetition: 2",
                               "Pre-Extrapolation:  {\n\t\t\tType: R\n\t\t\tRepetition: -1"))
        cnodes.append(cnode.group(0).replace("1707302364240", str(nid)))
        conns.append(f'\tC: "OO",{mid},0\n\tC: "OO",{nid},1708865532688\n\tC: "OP",{nid},{mid}, "Lcl Translation"\n'
                     f'\tC: "OP",{cid},{nid}, "d|X"\n')
    text = text.replace(model.group(0), "".join(models)).replace(curve.group(0), "".join(curves))
    text = text.replace(cnode.group(0), "".join(cnodes))
    text = re.sub(r'\tC: "O[OP]",(1709180908784|1707302364240|1707302365072|1709355441136|1709361666992),[^\n]*\n',
                  "", text)
    text = text.replace("Connections:  {\n", "Connections:  {\n" + "".join(conns))
    f = tmp_path / "many.fbx"
    f.write_text(text)
    return f


UFBX_FAR = """
import json, os, sys
import ufbx
s = ufbx.load_file(sys.argv[1])
out = []
for i in range(len(s.anim_curves)):
    c = s.anim_curves[i]
    kf = c.keyframes
    t0, t1 = kf[0].time, kf[len(kf) - 1].time
    out.append([t1 + 5 * (t1 - t0), c.evaluate(t1 + 5 * (t1 - t0), 0.0)])
sys.stdout.write(json.dumps(out))
sys.stdout.flush()
os._exit(0)  # (the binding is not safe to tear down)
"""


def test_a_note_many_channels_share_says_the_worst_figure_and_the_count(capsys: pytest.CaptureFixture[str],
                                                                        tmp_path: Path) -> None:
    f = _fbx_many(tmp_path, 6)
    clips = read_clips(f)
    clip = clips["Take 001"]
    assert [n.kind for n in clips.notes] == ["fbx.hold-differs"] * 6
    # the figure is how far apart the two holds are: ufbx's own evaluation far past the keys against ours
    far = json.loads(subprocess.run([sys.executable, "-c", UFBX_FAR, str(f)], capture_output=True, text=True,
                                    timeout=120, check=True).stdout)
    by = {n.channel: n.figure for n in clips.notes}
    assert len(far) == 6
    for name, (t, ufbx_value) in zip(clip.names, far, strict=True):
        assert by[name] == pytest.approx(abs(ufbx_value - float(clip[name](t))), rel=1e-9, abs=1e-9)
    worst = max(by, key=lambda n: by[n])  # (n5: 6, the last; the first channel's is 1)
    assert worst == "n5.Lcl Translation.x" and by[worst] == pytest.approx(6.0)
    for verb, argv in _three(f, tmp_path):
        code, _, err = run(capsys, *argv)
        assert code == 0, err
        assert _warnings(err, verb) == [
            f"motioncurves {verb}: warning: {f}: 6 channels (n0.Lcl Translation.x, n1.Lcl Translation.x, "
            "n2.Lcl Translation.x, and 3 more): past the counted repetitions motioncurves holds the end key's value, "
            "ufbx the value reached after the last repetition, 6 apart (the other side cycles forever, so the "
            "repetitions cannot be written out as keys) (the largest, n5.Lcl Translation.x)"], err


def test_note_lines_collapse_by_kind_with_the_worst_figure_whatever_its_place() -> None:
    from motioncurves.io import Note, note_lines

    rng = np.random.default_rng(22)
    for _ in range(20):
        n = int(rng.integers(4, 40))
        figures = rng.normal(0, 10, n)
        notes = [Note("fbx.hold-differs", "held {figure} apart", file="a.fbx", channel=f"c{i}", figure=float(x))
                 for i, x in enumerate(figures)]
        other = Note("fbx.no-frame-rate", "no frame rate: {figure} fps assumed", file="a.fbx", figure=24.0)
        at = int(rng.integers(0, n))
        lines = note_lines([*notes[:at], other, *notes[at:]])
        w = int(np.argmax(np.abs(figures)))
        shared = (f"a.fbx: {n} channels (c0, c1, c2, and {n - 3} more): held {figures[w]:.6g} apart "
                  f"(the largest, c{w})")
        assert lines == ([shared, str(other)] if at > 0 else [str(other), shared]), lines
    # three channels, or a note of another kind between: each said on its own line
    three = [Note("k", "x {figure}", file="a", channel=f"c{i}", figure=float(i)) for i in range(3)]
    assert note_lines(three) == [str(n) for n in three] == ["a: channel c0: x 0", "a: channel c1: x 1",
                                                             "a: channel c2: x 2"]
    kinds = [Note(k, "same text", file="a", channel=f"c{i}") for i, k in enumerate("aabbab")]  # (3 of each)
    assert note_lines(kinds) == [str(n) for n in kinds]


def test_the_readers_notes_are_structured(tmp_path: Path) -> None:
    from motioncurves.io import Note

    f = _pointer_gltf(tmp_path)
    (note,) = read_clips(f).notes
    assert isinstance(note, Note) and note.kind == "gltf.channel-not-read"
    assert (note.file, note.channel, note.key, note.field, note.figure) == (str(f), None, None,
                                                                           "animations[0].channels[2].target", None)
    m = tmp_path / "misspelt.ma"
    m.write_text(MISSPELT)
    (note,) = read_clips(m).notes
    assert (note.kind, note.channel, note.line) == ("maya.unknown-attribute", "ball_translateY", 4)
    assert note.message.startswith("line 4: unknown attribute '.tnn'")
    assert note.as_dict() == {"kind": "maya.unknown-attribute", "text": note.text, "file": str(m),
                              "channel": "ball_translateY", "key": None, "field": None, "figure": None, "line": 4,
                              "message": note.message}
    assert read_clips(m).notes == [note]  # (frozen, compared by value)
    # (its precomposition's layers animate nothing: no "lottie.not-read", test_io_lottie has one that does)
    assert {n.kind for n in read_clips(LOTTIE).notes} == {"lottie.baked"}


def test_usd_notes_are_recorded_while_reading_not_by_opening_the_stage_again(tmp_path: Path,
                                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    f = _usda(tmp_path)
    from pxr import Usd

    opened: list[str] = []
    stage, real = Usd.Stage, Usd.Stage.Open

    class Stage:  # (pxr's Stage.Open cannot be patched on its class: Usd.Stage stands in, with Open counted)
        def __getattr__(self, name: str) -> object:
            return getattr(stage, name)

        @staticmethod
        def Open(path: str, *a: object) -> object:  # noqa: N802 - pxr's name
            opened.append(str(path))
            return real(path, *a)

    monkeypatch.setattr(Usd, "Stage", Stage())
    clips = read_clips(f)
    assert opened == [str(f)]  # (was two: read_usd's, and the notes' own)
    assert [n.channel for n in clips.notes] == [f"/Ball{i}.xformOp:translate" for i in range(5)]
    assert {n.kind for n in clips.notes} == {"usd.samples-not-read"}


# -- to-euler, info --format json and the Blender import say them too ----------------------------------------


def test_to_euler_says_the_readers_notes_as_convert_does(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    f = _pointer_gltf(tmp_path)
    (note,) = read_clips(f).notes
    code, _, err = run(capsys, "to-euler", f, tmp_path / "e.json")
    assert code == 0, err
    assert _warnings(err, "to-euler") == [f"motioncurves to-euler: warning: {note}"], err
    assert mc.load(tmp_path / "e.json").names  # (it still wrote the angles)
    r = cli("to-euler", f, tmp_path / "strict.json", "--strict")
    assert r.returncode == 1 and "Traceback" not in r.stderr and r.stderr.strip().count("\n") == 0, r.stderr
    assert r.stderr.startswith(str(note)), r.stderr
    assert not (tmp_path / "strict.json").exists()


def test_info_json_lists_the_notes_with_their_fields(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    f = _pointer_gltf(tmp_path)
    code, out, _ = run(capsys, "info", f, "--format", "json")
    assert code == 0
    doc = json.loads(out)
    assert doc["notes"] == [{"kind": "gltf.channel-not-read", "file": str(f), "channel": None, "key": None,
                             "field": "animations[0].channels[2].target", "figure": None, "line": None,
                             "message": read_clips(f).notes[0].message,
                             "text": read_clips(f).notes[0].text}]
    assert "channels" in doc  # (the facts beside them)
    code, out, _ = run(capsys, "info", BOX, "--format", "json")
    assert code == 0 and json.loads(out)["notes"] == []
    many = _fbx_many(tmp_path, 4)
    code, out, _ = run(capsys, "info", many, "--format", "json")
    notes = json.loads(out)["notes"]
    assert [(n["channel"], n["figure"]) for n in notes] == [(f"n{i}.Lcl Translation.x", i + 1.0) for i in range(4)]


def test_the_blender_import_shows_the_readers_notes(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The add-on's import (operators.read_clip, what File > Import > motioncurves runs) puts each note
    in Blender's info area as a warning, the line convert prints; bpy stands in with the names the
    module takes from it at import (Blender itself: test_blender_addon's record)."""
    import importlib
    import types

    class _Operator:
        pass

    class _Helper:
        pass

    fake = {name: types.ModuleType(name) for name in ("bpy", "bpy.props", "bpy_extras", "bpy_extras.io_utils")}
    fake["bpy"].types = types.SimpleNamespace(Operator=_Operator)  # type: ignore[attr-defined]
    fake["bpy"].props = fake["bpy.props"]  # type: ignore[attr-defined]
    fake["bpy.props"].BoolProperty = fake["bpy.props"].StringProperty = lambda **kw: None  # type: ignore[attr-defined]
    fake["bpy_extras.io_utils"].ExportHelper = fake["bpy_extras.io_utils"].ImportHelper = _Helper  # type: ignore[attr-defined]
    for name, mod in fake.items():
        monkeypatch.setitem(sys.modules, name, mod)
    monkeypatch.delitem(sys.modules, "motioncurves.blender_addon.operators", raising=False)
    try:
        operators = importlib.import_module("motioncurves.blender_addon.operators")
        f = _pointer_gltf(tmp_path)
        clip, lines = operators.read_clip(str(f))
        (note,) = read_clips(f).notes
        assert lines == [("WARNING", str(note))] and clip.names == read_clips(f)["animation0"].names
        many = _fbx_many(tmp_path, 5)
        _, lines = operators.read_clip(str(many))
        assert [level for level, _ in lines] == ["WARNING"]
        assert lines[0][1].startswith(f"{many}: 5 channels (") and "5 apart" in lines[0][1]
    finally:
        sys.modules.pop("motioncurves.blender_addon.operators", None)


def test_fbx_frame_rate_and_length_unit_assumed_are_noted(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    pytest.importorskip("ufbx")
    text = FBX.read_text()
    assert read_clips(FBX).notes == []  # (TimeMode 6: 30 fps; UnitScaleFactor 1: cm)
    no_rate = tmp_path / "no_rate.fbx"
    no_rate.write_text(re.sub(r'\t*P: "TimeMode",[^\n]*\n', "", text))
    clips = read_clips(no_rate)
    (note,) = clips.notes
    assert clips["Take 001"].fps == 24.0
    assert (note.kind, note.figure, note.field) == ("fbx.no-frame-rate", 24.0, "GlobalSettings.TimeMode")
    assert str(note) == (f"{no_rate}: field GlobalSettings.TimeMode: the file records no frame rate (no TimeMode in "
                         "its GlobalSettings): 24 fps assumed")
    custom = tmp_path / "custom.fbx"
    custom.write_text(re.sub(r'(P: "TimeMode", "enum", "", "",)\d+', r"\g<1>14", text))
    (note,) = read_clips(custom).notes
    assert note.message == "the file records no frame rate (its TimeMode gives -1.0 fps): 24 fps assumed"
    unit = tmp_path / "unit.fbx"
    unit.write_text(re.sub(r'(P: "UnitScaleFactor", "double", "Number", "",)1\n', r"\g<1>2.5\n", text))
    clips = read_clips(unit)
    (note,) = clips.notes
    assert (note.kind, note.figure) == ("fbx.unknown-unit", 2.5)
    assert note.message == ("UnitScaleFactor 2.5 (centimetres per unit) is no length unit motioncurves names "
                            "(cm, m, mm, km, in, ft): the 1 Lcl Translation channel is read without a unit")
    assert clips["Take 001"]["pCube1.Lcl Translation.x"].unit is None
    assert read_clips(FBX)["Take 001"]["pCube1.Lcl Translation.x"].unit == "cm"
    for f, note in ((no_rate, read_clips(no_rate).notes[0]), (unit, read_clips(unit).notes[0])):
        for verb, argv in _three(f, tmp_path):
            code, _, err = run(capsys, *argv)
            assert code == 0 and _warnings(err, verb) == [f"motioncurves {verb}: warning: {note}"], err
        r = cli("convert", f, tmp_path / "strict.json", "--strict")
        assert r.returncode == 1 and r.stderr.strip() == str(note), r.stderr


def test_a_writer_note_many_channels_share_shows_the_largest_figure_first() -> None:
    """convert's collapsed ``note:`` line for a measurement each channel has its own of (an error, a
    distance) shows the largest one and names its channel first; before, the first channel's
    figures were shown, which understated the loss."""
    from motioncurves.cli import DIFFERS, note_groups

    rng = np.random.default_rng(11)
    errors = rng.uniform(0.0, 1.0, 12)
    errors[7] = 4.5
    items = [(f"ch{i}.x", f"error {e:.3g} at t={i} is over the tolerance 1e-06") for i, e in enumerate(errors)]
    items.insert(3, ("other.y", "written as Maya's own tangent types"))
    groups = note_groups(items)
    [(idx, text, how)] = [g for g in groups if len(g[0]) > 1]
    assert how == "figures" and text.startswith("error 4.5 at t=7 ") and items[idx[0]][0] == "ch7.x"
    assert sorted(idx) == [i for i in range(len(items)) if i != 3]
    assert [g[0] for g in groups][0] == idx and groups[1][0] == [3]  # in the order the notes came
    assert "largest" in DIFFERS[how]
