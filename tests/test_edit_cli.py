"""The editing, fitting and analysis verbs of the command line (in-process, via cli.main)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import Clip, Curve, Key
from motioncurves.cli import main

WALK = Path(__file__).resolve().parent / "data" / "bvh" / "PyMO_AV_8Walk_Meredith_HVHA_Rep1.bvh"


def dense_clip() -> Clip:
    t = np.arange(0, 240.0)
    wrapped = (7.3 * t + 180) % 360 - 180
    chans = {
        "root.tx": Curve([Key(float(a), float(30 * np.sin(a / 25)), interp="linear") for a in t], unit="cm"),
        "root.rz": Curve([Key(float(a), float(b), interp="linear") for a, b in zip(t, wrapped, strict=True)],
                         unit="degree", rotation_order="XYZ"),
        "still": Curve([Key(float(a), 2.5, interp="linear") for a in t]),
    }
    return Clip(chans, fps=30)


def keyed_clip() -> Clip:
    keys = [Key(0, 0, tangent="auto_clamped"), Key(12, 5, tangent="auto_clamped"), Key(24, 2,
                                                                                       tangent="auto_clamped"),
            Key(36, 8, tangent="auto_clamped"), Key(48, 0, tangent="auto_clamped")]
    return Clip({"a": Curve(keys, unit="cm"), "b": Curve([Key(0, 1, interp="linear"), Key(48, 3)])}, fps=24)


@pytest.fixture()
def files(tmp_path: Path) -> dict[str, Path]:
    d = tmp_path / "dense.json"
    k = tmp_path / "keyed.json"
    mc.save(dense_clip(), d)
    mc.save(keyed_clip(), k)
    return {"dense": d, "keyed": k, "dir": tmp_path}


def run(capsys: pytest.CaptureFixture[str], *argv: object) -> tuple[int, str, str]:
    """The exit code (a usage error's 2 too: argparse exits), stdout and stderr of one command."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:
        code = int(e.code) if isinstance(e.code, int) else 2
    out, err = capsys.readouterr()
    return code, out, err


def test_fit_within_tolerance_and_json(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    out = files["dir"] / "fit.json"
    code, stdout, err = run(capsys, "fit", files["dense"], out, "--max-error", "0.5%", "--format", "json")
    assert code == 0, err
    doc = json.loads(stdout)
    by = {c["name"]: c for c in doc["channels"]}
    assert by["still"]["constant"] and by["still"]["keys"] == 1
    assert all(c["max_error"] <= c["tolerance"] * (1 + 1e-9) for c in doc["channels"])
    fitted = mc.load(out)
    src = dense_clip()
    t = np.arange(0, 240.0)
    err_tx = np.abs(np.asarray(fitted["root.tx"](t)) - np.asarray(src["root.tx"](t))).max()
    assert err_tx <= 0.005 * 60 * (1 + 1e-9)
    assert len(fitted["root.tx"].keys) < 24


def test_fit_absolute_and_smooth_and_summary(files: dict[str, Path],
                                             capsys: pytest.CaptureFixture[str]) -> None:
    out = files["dir"] / "fit2.json"
    code, stdout, err = run(capsys, "fit", files["dense"], out, "--max-error", "0.05", "--smooth",
                            "gaussian:1.5",
                            "--channel", "root.tx")
    assert code == 0, err
    assert stdout == "" and "motioncurves fit: 1 channels" in err
    fitted = mc.load(out)
    assert len(fitted["root.rz"].keys) == 240  # not selected: untouched


def test_simplify_contract(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    out = files["dir"] / "simple.json"
    code, _, err = run(capsys, "simplify", files["dense"], out, "--max-error", "0.1")
    assert code == 0, err
    s, src = mc.load(out), dense_clip()
    ts = np.linspace(0, 239, 2000)
    for n in ("root.tx", "still"):
        assert np.abs(np.asarray(s[n](ts)) - np.asarray(src[n](ts))).max() <= 0.1 * (1 + 1e-9)
        assert set(s[n].times.tolist()) <= set(src[n].times.tolist())
    assert len(s["root.tx"].keys) < 40
    code, _, err = run(capsys, "simplify", files["dense"], out, "--keys", "10", "--channel", "root.tx")
    assert code == 0, err
    assert len(mc.load(out)["root.tx"].keys) <= 10
    code, _, err = run(capsys, "simplify", files["dense"], out, "--max-error", "lots")
    assert code == 2 and "tolerance" in err


def test_insert_delete(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    out = files["dir"] / "ins.json"
    code, _, err = run(capsys, "insert", files["keyed"], out, "--frames", "6,30")
    assert code == 0, err
    ins = mc.load(out)
    assert 6.0 in ins["a"].times and 30.0 in ins["b"].times
    ts = np.linspace(0, 48, 500)
    np.testing.assert_allclose(np.asarray(ins["a"](ts)), np.asarray(keyed_clip()["a"](ts)), atol=1e-9)
    out2 = files["dir"] / "del.json"
    code, stdout, err = run(capsys, "delete", out, out2, "--frames", "6", "--channel", "a", "--format",
                            "json")
    assert code == 0, err
    assert json.loads(stdout)["deviation"]["a"] < 1e-6
    code, _, err = run(capsys, "delete", files["keyed"], out2, "--keys", "99", "--channel", "a")
    assert code == 1 and "no key 99" in err
    code, _, err = run(capsys, "delete", files["keyed"], out2, "--range", "13:35")
    assert code == 0, err
    assert mc.load(out2)["a"].times.tolist() == [0.0, 12.0, 36.0, 48.0]


def test_retime_verbs(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    out = files["dir"] / "rt.json"
    src = keyed_clip()
    code, _, err = run(capsys, "retime", files["keyed"], out, "--offset", "10", "--scale", "2")
    assert code == 0, err
    assert mc.load(out)["a"].times.tolist() == [10.0, 34.0, 58.0, 82.0, 106.0]
    code, _, err = run(capsys, "retime", files["keyed"], out, "--reverse", "--pivot", "24")
    assert code == 0, err
    r = mc.load(out)
    ts = np.linspace(0.5, 47.5, 200)
    np.testing.assert_allclose(np.asarray(r["a"](48 - ts)), np.asarray(src["a"](ts)), atol=1e-9)
    code, _, err = run(capsys, "retime", files["keyed"], out, "--fps", "30", "--unit", "seconds")
    assert code == 0, err
    r = mc.load(out)
    assert r.time_unit == "second" and r.fps == 30
    np.testing.assert_allclose(r["a"].times, src["a"].times / 24)
    warp = files["dir"] / "warp.json"
    mc.save(Clip({"w": Curve([Key(0, 0, interp="linear"), Key(100, 50, interp="linear")], pre="linear",
                            post="linear")}, fps=24), warp)
    code, _, err = run(capsys, "retime", files["keyed"], out, "--warp", warp)
    assert code == 0, err
    assert mc.load(out)["a"].times.tolist() == [0.0, 24.0, 48.0, 72.0, 96.0]
    code, _, err = run(capsys, "retime", files["keyed"], out)
    assert code == 2 and "nothing to do" in err


def test_bake_smooth_euler(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    out = files["dir"] / "bake.json"
    code, _, err = run(capsys, "bake", files["keyed"], out, "--step", "0.5", "--interp", "auto")
    assert code == 0, err
    b = mc.load(out)
    assert len(b["a"].keys) == 97 and b["a"].keys[3].tangent == ("auto_clamped", "auto_clamped")
    code, _, err = run(capsys, "smooth", files["dense"], out, "--method", "butterworth", "--cutoff", "3")
    assert code == 0, err
    code, _, err = run(capsys, "smooth", files["dense"], out, "--cutoff", "40")
    assert code == 1 and "Nyquist" in err
    code, _, err = run(capsys, "euler-filter", files["dense"], out)
    assert code == 0, err
    assert "1 rotation channel(s) changed (root.rz)" in err
    f = mc.load(out)
    np.testing.assert_allclose(np.diff(f["root.rz"].values), 7.3, atol=1e-9)


def test_report_and_plot(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    png = files["dir"] / "report.png"
    code, stdout, err = run(capsys, "report", files["dense"], "--plot", png)
    assert code == 0, err
    assert "root.rz" in stdout and "discontinuity" in stdout  # the wraps, before euler-filter
    assert png.read_bytes().startswith(b"\x89PNG")
    code, stdout, err = run(capsys, "report", files["dense"], "--format", "json", "--speed", "off")
    doc = json.loads(stdout)
    assert code == 0 and doc["settings"]["speed"] == "off" and doc["frames"] == 240
    svg = files["dir"] / "p.svg"
    code, _, err = run(capsys, "plot", files["keyed"], "-o", svg, "--channel", "a", "--derivatives", "1,2,3",
                       "--frames", "0:40")
    assert code == 0, err
    assert svg.read_text().lstrip().startswith("<?xml")
    code, _, err = run(capsys, "plot", files["keyed"], "-o", files["dir"] / "p.gif")
    assert code == 2 and ".png" in err
    code, _, err = run(capsys, "plot", files["keyed"], "-o", svg, "--derivatives", "5")
    assert code == 2 and "--derivatives" in err
    code, _, err = run(capsys, "plot", files["keyed"], "-o", svg, "--channel", "zz")
    assert code == 1 and "no channel" in err


def test_failures_leave_the_input_alone(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    before = files["keyed"].read_bytes()
    # OUT = IN, failing: untouched
    code, _, err = run(capsys, "insert", files["keyed"], files["keyed"], "--frames", "5", "--channel", "nope")
    assert code == 1 and files["keyed"].read_bytes() == before
    bad = files["dir"] / "bad.json"
    bad.write_text('{"motioncurves": 1, "fps": 24, "channels": {"a": {"keys": [{"t": 0, "v": "x"}]}}}')
    raw = bad.read_bytes()
    code, _, err = run(capsys, "fit", bad, bad, "--max-error", "1%")
    assert code == 1 and bad.read_bytes() == raw and "bad.json" in err
    # OUT = IN, succeeding: rewritten atomically
    code, _, err = run(capsys, "insert", files["keyed"], files["keyed"], "--frames", "5")
    assert code == 0 and 5.0 in mc.load(files["keyed"])["a"].times
    assert not list(files["dir"].glob(".*.tmp"))
    with pytest.raises(SystemExit):
        main(["fit", str(files["keyed"])])  # usage: exit 2


@pytest.mark.skipif(not WALK.exists(), reason="the BVH walk is not available")
def test_fit_the_bvh_walk(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "walk.json"
    code, _, err = run(capsys, "fit", WALK, out, "--max-error", "0.5%")
    if code != 0 and "format" in err:  # pragma: no cover - the BVH reader is another module's
        pytest.skip(err)
    assert code == 0, err
    fitted = mc.load(out)
    assert len(fitted.names) == 72
    assert "8." in err or "%" in err


def test_euler_flips_and_rotation_tolerance_on_the_command_line(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    from motioncurves.io.gltf import read_gltf

    take = Path(__file__).parent / "data" / "bvh" / "bvh-python_test_mocapbank.bvh"
    plain, flipped = tmp_path / "plain.json", tmp_path / "flipped.json"
    code, _, err = run(capsys, "euler-filter", take, plain)
    assert code == 0 and "LeftKnee.Xrotation" not in err, err
    code, _, err = run(capsys, "euler-filter", take, flipped, "--flips")
    assert code == 0 and "LeftKnee.Xrotation" in err, err
    a, b = mc.load(plain)["LeftKnee.Zrotation"], mc.load(flipped)["LeftKnee.Zrotation"]
    assert np.abs(np.diff(b.values)).max() < np.abs(np.diff(a.values)).max()
    glb, small = tmp_path / "take.glb", tmp_path / "small.glb"
    assert run(capsys, "convert", take, glb, "--length-unit", "cm")[0] == 0
    code, _, err = run(capsys, "simplify", glb, small, "--max-error", "0.1%", "--max-angle", "0.5")
    assert code == 0 and "rotations within" in err, err
    before = sum(len(c.keys) for c in next(iter(read_gltf(glb).values())).channels.values())
    after = sum(len(c.keys) for c in next(iter(read_gltf(small).values())).channels.values())
    assert after < before
    untouched = small.read_bytes()
    code, _, err = run(capsys, "simplify", glb, small, "--max-error", "0.1%", "--max-angle", "-1")
    assert code == 2 and "--max-angle" in err and small.read_bytes() == untouched


def test_fit_refuses_a_zero_tolerance_as_a_usage_error(tmp_path: Path) -> None:
    """--max-error 0 on a curved input would refine without end (it once took 20 GB): exit 2."""
    import subprocess
    import sys

    ball = str(Path(mc.__file__).parent / "examples" / "bouncing_ball.json")
    for e in ("0", "0%"):
        r = subprocess.run([sys.executable, "-m", "motioncurves", "fit", ball, str(tmp_path / "o.json"),
                            "--max-error", e], capture_output=True, text=True, timeout=120)
        assert r.returncode == 2 and "--max-error must be > 0" in r.stderr and "Traceback" not in r.stderr
        assert not (tmp_path / "o.json").exists()
