"""The command line: output contracts, exit codes, one-line errors."""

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

EXAMPLES = Path(mc.__file__).parent / "examples"
BALL = str(EXAMPLES / "bouncing_ball.json")


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_sample_json_all_channels(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "sample", BALL, "--frames", "0:24")
    assert code == 0 and err == ""
    doc = json.loads(out)
    assert doc["times"] == list(range(25))  # B included
    clip = mc.load(BALL)
    assert list(doc["channels"]) == list(clip.names)
    np.testing.assert_array_equal(doc["channels"]["ball.ty"], clip["ball.ty"](np.arange(25.0)))


def test_sample_range_inclusive_and_derivative(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "sample", BALL, "--channel", "ball.ty", "--range", "0:1:0.25", "--derivative", "1")
    doc = json.loads(out)
    assert doc["times"] == [0, 0.25, 0.5, 0.75, 1.0]
    np.testing.assert_allclose(doc["channels"]["ball.ty"], mc.load(BALL)["ball.ty"](np.array(doc["times"]), 1))
    code, out, _ = run(capsys, "sample", BALL, "--range", "0:1:0.3")
    assert json.loads(out)["times"] == pytest.approx([0, 0.3, 0.6, 0.9])


def test_sample_csv(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "sample", BALL, "--times", "0,6.5,12", "--format", "csv", "--channel", "ball.tx",
                       "--channel", "ball.ty")
    lines = out.strip().splitlines()
    assert lines[0] == "time,ball.tx,ball.ty"
    assert len(lines) == 4
    row = [float(x) for x in lines[2].split(",")]
    clip = mc.load(BALL)
    assert row == [6.5, clip["ball.tx"](6.5), clip["ball.ty"](6.5)]


def test_sample_csv_is_what_csv_writer_writes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The CSV rows (now written a line per time from one array, not a value at a time) are
    csv.writer's rows of the values' reprs: tiny and huge numbers, a comma in a channel's name."""
    import csv
    import io

    keys = [mc.Key(0, -0.0, "linear"), mc.Key(1, 1e-300, "linear"), mc.Key(2, 1.5e300, "constant"), mc.Key(3, -2.5)]
    clip = mc.Clip({"a,b": mc.Curve(keys), "c": mc.Curve([mc.Key(0, 1 / 3), mc.Key(3, 7.0, tangent="vector")])})
    path = tmp_path / "odd.json"
    clip.save(path)
    assert main(["sample", str(path), "--format", "csv", "--range", "-1:4:0.25", "--derivative", "1"]) == 0
    times = -1 + np.arange(21) * 0.25
    values = clip.sample(times, 1)
    want = io.StringIO()
    w = csv.writer(want, lineterminator="\n")
    w.writerow(["time", *clip.names])
    for i, t in enumerate(times):
        w.writerow([repr(float(t)), *(repr(float(values[j, i])) for j in range(len(clip.names)))])
    assert capsys.readouterr().out == want.getvalue()
    assert main(["sample", str(path), "--format", "csv", "--times", "0,1,2"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == 'time,"a,b",c' and lines[2].startswith("1.0,1e-300,") and lines[3].startswith("2.0,1.5e+300,")


def test_sample_a_quaternion_channel_by_name_gives_its_four_rows(capsys: pytest.CaptureFixture[str]) -> None:
    prop = str(EXAMPLES / "rotating_prop.json")
    clip = mc.load(prop)
    times = np.array([0.0, 0.3, 0.7])
    want = np.asarray(clip["prop.rotation"](times))  # (3 times, 4): x, y, z, w
    code, out, _ = run(capsys, "sample", prop, "--channel", "prop.rotation", "--times", "0,0.3,0.7")
    doc = json.loads(out)
    assert code == 0 and list(doc["channels"]) == [f"prop.rotation.{c}" for c in "xyzw"]
    np.testing.assert_array_equal(np.array(list(doc["channels"].values())), want.T)
    code, out, _ = run(capsys, "sample", prop, "--channel", "prop.rotation", "--times", "0,0.3,0.7", "--format", "csv")
    lines = out.strip().splitlines()
    assert lines[0] == "time,prop.rotation.x,prop.rotation.y,prop.rotation.z,prop.rotation.w"
    np.testing.assert_array_equal(np.array([[float(x) for x in r.split(",")[1:]] for r in lines[1:]]), want)


def test_sample_seconds_clip_frames(capsys: pytest.CaptureFixture[str]) -> None:
    prop = str(EXAMPLES / "rotating_prop.json")
    code, out, _ = run(capsys, "sample", prop, "--frames", "0:24:12", "--channel", "prop.rotation.w")
    doc = json.loads(out)
    assert doc["times"] == [0.0, 0.5, 1.0]  # frames converted with fps into the clip's seconds
    assert doc["channels"]["prop.rotation.w"][1] == pytest.approx(np.sqrt(0.5))


def test_info_text_and_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "info", str(EXAMPLES / "camera_move.json"))
    assert code == 0
    assert "camera.ry" in out and "continuity" in out
    assert "overshoot" in out  # the aligned handles at frame 60 overshoot the keys
    code, out, _ = run(capsys, "info", BALL, "--format", "json")
    facts = json.loads(out)
    ty = facts["channels"]["ball.ty"]
    assert ty["keys"] == 9 and ty["time_range"] == [0, 60]
    assert {c["class"] for c in ty["continuity"]} >= {"C0"}


def test_info_states_extrapolation_parameters(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = {"motioncurves": 1, "channels": {"a.x": {
        "keys": [{"t": 0, "v": 0, "interp": "linear"}, {"t": 10, "v": 5}],
        "pre": {"mode": "cycle", "count": 2, "beyond": "linear", "seam": "far"},
        "post": {"mode": "linear", "slope": 0.5}}}}
    path = tmp_path / "a.json"
    path.write_text(json.dumps(doc))
    code, out, _ = run(capsys, "info", str(path))
    assert code == 0
    assert "pre cycle x2 then linear (seam far), post linear slope 0.5" in out
    code, out, _ = run(capsys, "info", str(path), "--format", "json")
    ex = json.loads(out)["channels"]["a.x"]["extrapolation"]
    assert ex == {"pre": doc["channels"]["a.x"]["pre"], "post": doc["channels"]["a.x"]["post"]}


def test_check_ok_and_error_line(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, out, err = run(capsys, "check", BALL)
    assert (code, out.strip(), err) == (0, "ok", "")
    bad = tmp_path / "bad.json"
    d = json.loads(Path(BALL).read_text())
    d["channels"]["ball.ty"]["keys"][3]["interp"] = "bezeir"
    bad.write_text(json.dumps(d))
    code, out, err = run(capsys, "check", str(bad))
    assert code == 1 and out == ""
    assert err.count("\n") == 1
    assert err.startswith(f"{bad}: channel ball.ty, key 3, field interp: unknown interp 'bezeir'")


@pytest.mark.parametrize("argv, message", [
    (["sample", "nope.json", "--times", "0"], "nope.json: no such file"),
    (["sample", BALL, "--channel", "ball.tz", "--times", "0"], "no channel 'ball.tz'"),
    (["sample", "x.xyz", "--times", "0"], "cannot tell the format"),
])
def test_user_errors_exit_1_with_one_line(capsys: pytest.CaptureFixture[str], argv: list[str], message: str) -> None:
    code, out, err = run(capsys, *argv)
    assert code == 1 and out == ""
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


@pytest.mark.parametrize("argv, message", [
    (["sample", BALL, "--range", "5:1"], "STOP (1) is before START (5)"),
    (["sample", BALL, "--range", "0:1:0"], "STEP must be > 0"),
    (["sample", BALL, "--times", "a,b"], "--times must be comma-separated numbers"),
    (["sample", BALL, "--times", "nan"], "finite"),
])
def test_bad_option_values_exit_2_with_the_usage(capsys: pytest.CaptureFixture[str], argv: list[str],
                                                 message: str) -> None:
    with pytest.raises(SystemExit) as e:
        main(argv)
    out, err = capsys.readouterr()
    assert e.value.code == 2 and out == ""
    assert err.startswith("usage: motioncurves sample") and message in err.splitlines()[-1]


def test_usage_errors_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as e:
        main(["sample"])
    assert e.value.code == 2
    with pytest.raises(SystemExit) as e:
        main(["frobnicate"])
    assert e.value.code == 2
    with pytest.raises(SystemExit) as e:
        main(["sample", BALL, "--times", "0", "--frames", "0:1"])
    assert e.value.code == 2


def test_demo(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "demo")
    assert code == 0
    for name in ("bouncing_ball.json", "camera_move.json", "blinking_light.json", "walk_cycle.json",
                 "rotating_prop.json"):
        assert name in out
    assert "ball.ty" in out and "peak speed" in out


def test_module_entry_point_real_process() -> None:
    env = dict(os.environ, PYTHONPATH=str(Path(mc.__file__).parents[1]))
    p = subprocess.run([sys.executable, "-m", "motioncurves", "check", "missing.json"], capture_output=True,
                       text=True, env=env)
    assert p.returncode == 1 and p.stdout == "" and p.stderr.strip() == "missing.json: no such file"
    p = subprocess.run([sys.executable, "-m", "motioncurves", "sample", BALL, "--times", "1"], capture_output=True,
                       text=True, env=env)
    assert p.returncode == 0 and json.loads(p.stdout)["times"] == [1.0]


def test_time_options_take_values_before_zero(capsys: pytest.CaptureFixture[str]) -> None:
    """``--range -10:2:0.5`` samples before the first key (argparse alone took it for an option)."""
    code, out, _ = run(capsys, "sample", BALL, "--channel", "ball.ty", "--range", "-10:2:0.5")
    assert code == 0 and json.loads(out)["times"][:2] == [-10.0, -9.5]
    code, out, _ = run(capsys, "sample", BALL, "--channel", "ball.ty", "--times", "-1.5,3")
    assert code == 0 and json.loads(out)["times"] == [-1.5, 3.0]
