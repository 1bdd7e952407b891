"""Nothing dropped or accepted silently (issue 15 §3): several clips in one file, junk Maya files,
the bake's end keys and its measured error, strict JSON output, CSV row limits and sampling,
batch failures on stderr, usd-core's own diagnostics, usage errors and option validation."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import Clip, Curve, Key, measure
from motioncurves.cli import main
from motioncurves.errors import FormatError
from motioncurves.io.csv import MAX_ROWS, read_csv, write_csv
from motioncurves.io.gltf import read_gltf
from motioncurves.io.maya import read_maya, write_maya

DATA = Path(__file__).parent / "data"
EXAMPLES = Path(mc.__file__).parent / "examples"
INTERP = DATA / "gltf" / "InterpolationTest" / "glTF" / "InterpolationTest.gltf"
BOX = DATA / "gltf" / "BoxAnimated" / "glTF-Embedded" / "BoxAnimated.gltf"
CMU = DATA / "bvh" / "npybvh_example_cmu.bvh"
MAYA = DATA / "maya" / "studiolibrary_anim.ma"
USD_CASES = DATA / "usd" / "io_cases.usda"
NAMES = ["Step Scale", "Linear Scale", "CubicSpline Scale", "Step Rotation", "CubicSpline Rotation",
         "Linear Rotation", "Step Translation", "CubicSpline Translation", "Linear Translation"]


def run(capsys: pytest.CaptureFixture[str], *argv: object) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def usage_error(capsys: pytest.CaptureFixture[str], *argv: object) -> str:
    with pytest.raises(SystemExit) as e:
        main([str(a) for a in argv])
    assert e.value.code == 2
    return capsys.readouterr().err


def strict_json(text: str) -> object:
    def refuse(name: str) -> None:
        raise AssertionError(f"{name} is not JSON")

    return json.loads(text, parse_constant=refuse)


def same_clip(a: Clip, b: Clip) -> None:
    assert list(a.channels) == list(b.channels)
    lo, hi = b.time_range
    t = np.linspace(lo - 1, hi + 1, 401)
    np.testing.assert_allclose(a.sample(t), b.sample(t), rtol=0, atol=1e-12)


# -------------------------------------------------------------------------------------------------
# several clips in one file
# -------------------------------------------------------------------------------------------------


def test_info_lists_every_animation(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "info", INTERP)
    assert code == 0 and err == ""
    assert out.splitlines()[0] == f"{INTERP}: 9 clips: " + ", ".join(repr(n) for n in NAMES)
    for n in NAMES:
        assert f"clip {n!r}: " in out
    code, out, _ = run(capsys, "info", INTERP, "--format", "json")
    doc = strict_json(out)
    assert isinstance(doc, dict) and list(doc["clips"]) == NAMES
    assert list(doc["clips"]["Linear Rotation"]["channels"]) == list(read_gltf(INTERP)["Linear Rotation"].channels)
    code, out, _ = run(capsys, "info", INTERP, "--clip", "Step Rotation", "--format", "json")
    assert list(json.loads(out)["channels"]) == list(read_gltf(INTERP)["Step Rotation"].channels)


def test_gltf_to_gltf_keeps_every_animation(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "all.glb"
    code, _, err = run(capsys, "convert", INTERP, out)
    assert code == 0 and "kept the first" not in err
    src, back = read_gltf(INTERP), read_gltf(out)
    assert list(back) == NAMES
    for n in NAMES:
        assert sorted(back[n].channels) == sorted(src[n].channels)
        t = np.linspace(-0.5, 2.5, 301)
        np.testing.assert_allclose(back[n].sample(t), src[n].sample(t), atol=1e-6)


def test_a_one_clip_target_takes_the_first_and_says_so(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "first.json"
    code, stdout, err = run(capsys, "convert", INTERP, out)
    assert code == 0 and stdout == ""
    assert err.count("\n") == 1
    assert "holds 9 clips" in err and "kept the first, 'Step Scale'" in err and "--clip NAME" in err
    assert all(repr(n) in err for n in NAMES)
    same_clip(mc.load(out), read_gltf(INTERP)["Step Scale"])
    # --clip picks one, quietly
    code, _, err = run(capsys, "convert", INTERP, out, "--clip", "CubicSpline Translation")
    assert (code, err) == (0, "")
    same_clip(mc.load(out), read_gltf(INTERP)["CubicSpline Translation"])
    # other verbs taking the first say so too
    code, _, err = run(capsys, "sample", INTERP, "--times", "0.5")
    assert code == 0 and "kept the first, 'Step Scale'" in err and err.count("\n") == 1


def test_all_writes_one_file_per_clip(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    d = tmp_path / "clips"
    code, _, err = run(capsys, "convert", INTERP, "--all", "--out-dir", d)
    assert code == 0, err
    src = read_gltf(INTERP)
    for n in NAMES:
        same_clip(mc.load(d / f"InterpolationTest_{n.replace(' ', '_')}.json"), src[n])
    code, _, err = run(capsys, "convert", INTERP, "--all", "--out-dir", d, "--name", "{clip}{ext}", "--to", "glb")
    assert code == 0, err
    assert list(read_gltf(d / "Linear_Scale.glb")) == ["Linear Scale"]
    assert "--out-dir" in usage_error(capsys, "convert", INTERP, "--all")
    assert "not both" in usage_error(capsys, "convert", INTERP, "--all", "--clip", "Linear Scale", "--out-dir", d)
    assert "{clip}" in usage_error(capsys, "convert", INTERP, "--all", "--out-dir", d, "--name", "x{ext}")


# -------------------------------------------------------------------------------------------------
# junk Maya files
# -------------------------------------------------------------------------------------------------


def _junk(tmp_path: Path) -> dict[str, tuple[bytes, str]]:
    rng = np.random.default_rng(15)
    text = MAYA.read_bytes()
    cut = text.index(b'"CURVE5"') + 4
    printable = "".join(rng.choice(list("abc;{} \n0123."), 4000))
    return {
        "random.anim": (rng.integers(0, 256, 4096, dtype=np.uint8).tobytes(), "binary data"),
        "random.ma": (rng.integers(0, 256, 4096, dtype=np.uint8).tobytes(), "binary data"),
        "text.anim": (b"Shopping list:\neggs\nmilk\n", "line 1: expected an .anim statement"),
        "doc.anim": (json.dumps({"motioncurves": 1, "channels": {}}).encode(), "line 1: expected an .anim"),
        "printable.anim": (printable.encode(), "line 1: expected an .anim statement"),
        "header.anim": (b"animVersion 1.1;\ntimeUnit film;\nstartTime 1;\n", "no animation curves"),
        "open.anim": (b"animVersion 1.1;\nanim translate.translateX translateX a 0 0 0;\nanimData {\n  keys {\n"
                      b"    1 0 linear linear 1 1 0;\n", "ends inside the animData block begun at line 3"),
        "cut.ma": (text[:cut], "line 30: a string is not closed"),
        "statement.ma": (text[:text.index(b"1 1 10 1;")], "the file ends inside the statement"),
        "plain.ma": (b"hello world\n", "not a Maya ASCII file"),
        "empty_scene.ma": (b'//Maya ASCII 2020 scene\nrequires maya "2020";\ncurrentUnit -t film;\n',
                           "no animation curves (animCurveT* nodes): parsing reached the end of the file, line 3"),
    }


def test_check_refuses_junk_maya_files_with_the_place(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    for name, (data, message) in _junk(tmp_path).items():
        f = tmp_path / name
        f.write_bytes(data)
        code, out, err = run(capsys, "check", f)
        assert code == 1 and out == "", name
        assert err.count("\n") == 1 and err.startswith(f"{f}: ") and message in err, (name, err)
        with pytest.raises(FormatError):
            read_maya(f)
    # what Maya writes still reads
    clip = read_maya(MAYA)
    assert len(clip.names) == 17
    for ext in (".ma", ".anim"):
        out = tmp_path / f"back{ext}"
        write_maya(clip, out)
        back = read_maya(out)
        t = np.linspace(0, 12, 97)
        np.testing.assert_allclose(back.sample(t), clip.sample(t), atol=1e-9)


# -------------------------------------------------------------------------------------------------
# bake
# -------------------------------------------------------------------------------------------------


def test_bake_keeps_each_end_and_reports_its_measured_error(capsys: pytest.CaptureFixture[str],
                                                            tmp_path: Path) -> None:
    src = EXAMPLES / "rotating_prop.json"
    out = tmp_path / "baked.json"
    code, _, err = run(capsys, "bake", src, out)
    assert code == 0, err
    clip, baked = mc.load(src), mc.load(out)
    spin = baked["prop.spin"]
    assert spin.keys[-1].t == 1.15 and spin.keys[-1].v == 360.0
    frames = spin.times * 24
    np.testing.assert_allclose(frames[:-1], np.arange(28), atol=1e-9)  # whole frames, then the end at 27.6
    for n in ("prop.rotation", "prop.blur"):
        assert baked.channels[n].keys[-1].t == 1.15
    # the line printed is the dense measurement of the written clip against the original
    devs = {n: measure.deviation(clip[n], baked[n]) for n in ("prop.spin", "prop.blur")}
    worst = max(devs, key=lambda n: devs[n].value)
    assert f"largest deviation {devs[worst].value:.4g} ({worst} at t=" in err
    rot = measure.angle_deviation(clip.channels["prop.rotation"], baked.channels["prop.rotation"])
    assert f"rotations within {math.degrees(rot.value):.4g} degrees" in err
    assert f"measured on the continuous curves (of {out} read back)" in err
    # the extrapolation continues as the original's
    t = np.linspace(1.2, 3.0, 7)
    np.testing.assert_allclose(baked["prop.spin"](t), clip["prop.spin"](t), rtol=1e-12)


@pytest.mark.parametrize("interp", ["bezier", "linear", "constant", "quad"])
def test_bake_keys_every_channel_end(interp: str) -> None:
    rng = np.random.default_rng(len(interp))
    chans = {}
    for i, post in enumerate(["constant", "linear", "cycle", "oscillate"]):
        t = np.sort(rng.uniform(0.3, 40.0, 5)) + i
        chans[f"c{i}"] = Curve([Key(float(a), float(rng.normal()), interp=interp) for a in t], post=post,
                               pre=post)
    clip = Clip(chans, fps=24)
    baked = mc.edit.bake(clip)
    lo, hi = clip.time_range
    for n, ch in clip.channels.items():
        b = baked.channels[n]
        a0, a1 = ch.times[0], ch.times[-1]
        assert a0 in b.times and a1 in b.times
        inner = b.times[(b.times > max(lo, a0) + 1e-9) & (b.times < min(hi, a1) - 1e-9)]
        np.testing.assert_array_equal(inner, np.round(inner))  # whole frames between the ends
        if ch.post.cyclic:  # a cycling side: baked up to its own end, so it cycles the same
            assert b.times[-1] == a1
            d = measure.deviation(ch, b)
            inside = measure.deviation(ch, b, measure.dense_times(ch, b)[
                (measure.dense_times(ch, b) >= a0) & (measure.dense_times(ch, b) <= a1)])
            assert d.value <= inside.value * (1 + 1e-9) + 1e-12


# -------------------------------------------------------------------------------------------------
# JSON output
# -------------------------------------------------------------------------------------------------


def test_json_output_is_valid_and_agrees_with_the_exit_code(capsys: pytest.CaptureFixture[str],
                                                             tmp_path: Path) -> None:
    out = tmp_path / "s.json"
    code, stdout, err = run(capsys, "simplify", EXAMPLES / "walk_cycle.json", out, "--keys", "3", "--format", "json")
    assert code == 0, err
    doc = strict_json(stdout)
    assert isinstance(doc, dict) and len(doc["channels"]) == len(mc.load(EXAMPLES / "walk_cycle.json").channels)
    assert out.exists()
    glb = tmp_path / "box.glb"
    assert run(capsys, "convert", BOX, glb)[0] == 0
    code, stdout, err = run(capsys, "fit", glb, tmp_path / "fit.glb", "--max-error", "1%", "--format", "json")
    assert code == 0, err
    assert strict_json(stdout) and (tmp_path / "fit.glb").exists()
    # a failure prints no JSON
    code, stdout, err = run(capsys, "simplify", EXAMPLES / "walk_cycle.json", tmp_path / "no" / "dir" / "s.json",
                            "--keys", "3", "--format", "json")
    assert code == 1 and stdout == "" and err.count("\n") == 1


# -------------------------------------------------------------------------------------------------
# CSV
# -------------------------------------------------------------------------------------------------


def test_csv_refuses_too_many_rows_unless_asked(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    long = Clip({"a": Curve([Key(0, 0, "linear"), Key(1e7, 1, "linear")])}, fps=24)
    src = tmp_path / "long.json"
    mc.save(long, src)
    out = tmp_path / "long.csv"
    code, _, err = run(capsys, "convert", src, out)
    assert code == 1 and err.count("\n") == 1 and not out.exists()
    assert "10,000,001 rows, more than the limit of 1,000,000" in err and "--max-rows N" in err
    with pytest.raises(FormatError, match="more than the limit"):
        write_csv(long, out)
    # a window, a coarser step, or a raised limit
    code, _, err = run(capsys, "convert", src, out, "--frames", "100:200")
    assert code == 0, err
    np.testing.assert_array_equal(read_csv(out).channels["a"].times, np.arange(100, 201))
    code, _, err = run(capsys, "convert", src, out, "--step", "20")
    assert code == 0, err
    t = read_csv(out).channels["a"].times
    assert len(t) == 500_001 and t[-1] == 1e7
    code, _, err = run(capsys, "convert", src, out, "--frames", "0:30", "--step", "7.5")
    assert code == 0, err
    np.testing.assert_array_equal(read_csv(out).channels["a"].times, [0, 7.5, 15, 22.5, 30])
    write_csv(long, out, frame_range=(0, 2_000_000), step=2, max_rows=MAX_ROWS + 1)
    with pytest.raises(FormatError, match="more than the limit of 10"):
        write_csv(long, out, frame_range=(0, 100), max_rows=10)
    for argv, message in ((["--frames", "5:1"], "before the first"), (["--step", "0"], "--step must be"),
                          (["--frames", "a:b"], "--frames must be A:B"), (["--max-rows", "0"], "--max-rows")):
        err = usage_error(capsys, "convert", src, out, *argv)
        assert message in err.splitlines()[-1]
    err = usage_error(capsys, "convert", src, tmp_path / "x.json", "--frames", "0:10")
    assert "--frames applies to a CSV target, not motioncurves" in err


# -------------------------------------------------------------------------------------------------
# batch
# -------------------------------------------------------------------------------------------------


def test_batch_names_each_failed_input_on_stderr(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    ins = tmp_path / "in"
    ins.mkdir()
    mc.save(mc.load(EXAMPLES / "walk_cycle.json"), ins / "good.json")
    (ins / "bad.json").write_text('{"motioncurves": 1, "channels": {"a": {"keys": [{"t": "x", "v": 0}]}}}')
    (ins / "worse.bvh").write_text("HIERARCHY\n")
    code = main(["convert", str(ins), "--out-dir", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 1
    failed = [ln for ln in err.splitlines() if ": failed: " in ln]
    assert len(failed) == 2
    assert failed[0].startswith(f"motioncurves convert: failed: {ins / 'bad.json'}: channel a, key 0, field t")
    assert failed[1].startswith(f"motioncurves convert: failed: {ins / 'worse.bvh'}: ")
    assert (tmp_path / "out" / "good.json").exists()


def test_batch_summary_keeps_the_notes(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = main(["convert", str(INTERP), "--out-dir", str(tmp_path / "out")])
    assert code == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    (note,) = summary["files"][0]["notes"]
    assert note.startswith("motioncurves convert: note: ") and "kept the first, 'Step Scale'" in note
    assert f"    {note}\n" in (tmp_path / "out" / "summary.txt").read_text()


# -------------------------------------------------------------------------------------------------
# usd-core's diagnostics
# -------------------------------------------------------------------------------------------------


def _cli(*argv: object) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PYTHONPATH=str(Path(mc.__file__).parents[1]))
    return subprocess.run([sys.executable, "-m", "motioncurves", *map(str, argv)], capture_output=True, text=True,
                          env=env, timeout=300, check=False)


def test_usd_core_diagnostics_do_not_reach_the_user(tmp_path: Path) -> None:
    pytest.importorskip("pxr", reason="usd-core is not installed")
    out = tmp_path / "cases.usdc"  # inner loops (deprecated in Ts) and a crate version upgrade
    r = _cli("convert", USD_CASES, out)
    assert (r.returncode, r.stdout, r.stderr) == (0, "", "")
    r = _cli("convert", out, tmp_path / "cases.usda")
    assert (r.returncode, r.stderr) == (0, "")
    bad = tmp_path / "bad.usda"
    bad.write_text('#usda 1.0\ndef Xform "a" { double x.spline = { 1: 2, 3 }\n')
    r = _cli("info", bad)
    assert r.returncode == 1 and r.stderr.count("\n") == 1
    assert "pxrInternal" not in r.stderr and "Error in" not in r.stderr
    assert r.stderr.startswith(f"{bad}: not a readable USD file: ") and "expected }" in r.stderr


# -------------------------------------------------------------------------------------------------
# usage errors and validation
# -------------------------------------------------------------------------------------------------


def test_a_missing_out_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    for verb in ("convert", "bake", "fit", "simplify", "retime"):
        extra = {"fit": ["--max-error", "1"], "simplify": ["--keys", "2"], "retime": ["--offset", "1"]}
        err = usage_error(capsys, verb, EXAMPLES / "walk_cycle.json", *extra.get(verb, []))
        assert "OUT is missing" in err and err.startswith(f"usage: motioncurves {verb}")


@pytest.mark.parametrize("argv, message", [
    (["retime", "WALK", "OUT", "--fps", "0"], "--fps must be a positive number"),
    (["retime", "WALK", "OUT", "--fps", "nan"], "--fps must be a positive number"),
    (["retime", "WALK", "OUT", "--offset", "inf"], "--offset must be a finite number"),
    (["retime", "WALK", "OUT", "--scale", "-1"], "--scale must be > 0"),
    (["retime", "WALK", "OUT"], "nothing to do"),
    (["euler-filter", "WALK", "OUT", "--period", "0"], "--period must be a positive number"),
    (["euler-filter", "WALK", "OUT", "--period", "-360"], "--period must be a positive number"),
    (["convert", "CMU", "OUT", "--length-unit", "furlong"], "unknown --length-unit 'furlong'"),
    (["convert", "WALK", "OUT", "--to", "nosuch"], "unknown --to format 'nosuch'"),
    (["convert", "WALK", "OUT", "--from", "fbx2"], "unknown --from format 'fbx2'"),
    (["convert", "WALK", "OUT", "--fps", "30"], "--fps applies to a CSV source"),
    (["convert", "WALK", "OUT", "--frames", "x"], "--frames"),
    (["convert", "WALK", "OUT", "--tolerance", "1e-3"], "--tolerance applies to a glTF target"),
    (["sample", "WALK", "--range", "0:x"], "--range must be START:STOP[:STEP] with numbers"),
    (["sample", "WALK", "--times", "a,b"], "--times must be comma-separated numbers"),
    (["sample", "WALK", "--derivative", "-1"], "--derivative must be >= 0"),
    (["museum", "--fps", "0"], "--fps must be a positive number"),
    (["fit", "WALK", "OUT", "--max-error", "lots"], "a tolerance must be a number or a percentage"),
    (["fit", "WALK", "OUT", "--max-error", "1", "--step", "0"], "--step must be > 0"),
    (["simplify", "WALK", "OUT", "--keys", "0"], "--keys must be >= 1"),
    (["simplify", "WALK", "OUT", "--max-error", "1", "--max-angle", "-1"], "--max-angle must be"),
    (["bake", "WALK", "OUT", "--step", "0"], "--step must be > 0"),
    (["bake", "WALK", "OUT", "--frames", "9:1"], "the last frame must not be before the first"),
    (["insert", "WALK", "OUT"], "one of the arguments --times --frames is required"),
    (["delete", "WALK", "OUT"], "say which keys"),
    (["smooth", "WALK", "OUT", "--step", "0"], "--step must be > 0"),
    (["smooth", "WALK", "OUT", "--cutoff", "-2"], "--cutoff must be a positive number"),
    (["plot", "WALK", "-o", "OUT.gif"], "the plot is written as .png, .svg or .pdf"),
    (["plot", "WALK", "-o", "OUT.png", "--derivatives", "7"], "--derivatives are 1"),
])
def test_bad_option_values_are_usage_errors(capsys: pytest.CaptureFixture[str], tmp_path: Path, argv: list[str],
                                            message: str) -> None:
    """A mistake in how a verb was called exits 2 with argparse's usage and one error line, as
    argparse's own mistakes do; the output is not written."""
    out = tmp_path / "out.json"
    subst = {"WALK": str(EXAMPLES / "walk_cycle.json"), "CMU": str(CMU), "OUT": str(out),
             "OUT.gif": str(tmp_path / "p.gif"), "OUT.png": str(tmp_path / "p.png")}
    err = usage_error(capsys, *[subst.get(a, a) for a in argv])
    assert err.startswith(f"usage: motioncurves {argv[0]}"), err
    last = err.strip().splitlines()[-1]
    assert last.startswith(f"motioncurves {argv[0]}: error: ") and message in last, err
    assert "Traceback" not in err
    assert not out.exists() and not (tmp_path / "p.png").exists()


def test_a_length_unit_is_kept(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    out = tmp_path / "out.json"
    code, _, err = run(capsys, "convert", CMU, out, "--length-unit", "cm")
    assert code == 0, err
    assert mc.load(out).channels["Hips.Xposition"].unit == "cm"


def test_simplify_headline_is_in_tolerances_and_constant_channels_say_so(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """simplify's summary gives the largest error in units of the tolerance with the absolute figure
    beside it; channels that are constant (tolerance 0, differences at float rounding) are named as
    constant, never as 'inf of its tolerance'."""
    t = np.arange(0.0, 48.0)
    clip = Clip({
        "a.flat": Curve([Key(float(x), 12.5, interp="bezier", tangent="auto_clamped") for x in t]),
        "a.noisy": Curve([Key(float(x), 3.7 + 1e-15 * (i % 3), tangent="auto") for i, x in enumerate(t)]),
        "a.wave": Curve([Key(float(x), float(np.sin(x / 5)), tangent="auto") for x in t]),
    })
    src, out = tmp_path / "in.json", tmp_path / "out.json"
    mc.save(clip, src)
    code, _, err = run(capsys, "simplify", src, out, "--max-error", "1%")
    assert code == 0, err
    head, *rest = err.strip().splitlines()
    assert "inf" not in err and "of its tolerance" not in err, err
    _, stats = __import__("motioncurves.fit", fromlist=["simplify_clip"]).simplify_clip(clip, "1%")
    wave = next(s for s in stats if s.name == "a.wave")
    assert f"largest error {wave.max_error / wave.tolerance:.3f} of the tolerance (a.wave at t=" in head, head
    assert f"{wave.max_error:.4g} absolute" in head, head
    assert any("2 constant channels stayed constant (a.flat, a.noisy" in r for r in rest), rest
    # --keys N has no tolerance: the absolute deviation it reached
    code, _, err = run(capsys, "simplify", src, out, "--keys", "4")
    assert code == 0 and "largest deviation" in err and "of the tolerance" not in err, err
