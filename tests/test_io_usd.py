"""OpenUSD splines: read_usd/write_usd against pxr.Ts (skipped without usd-core), on the USD
conformance knots and on committed .usda fixtures (tests/reference/make_usd_io_fixtures.py)."""

from __future__ import annotations

import json
import sys
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import load_reference

import motioncurves as mc

pxr = pytest.importorskip("pxr", reason="usd-core is not installed (pip install usd-core)")
from pxr import Sdf, Ts, Usd  # noqa: E402

from motioncurves.io.usd import expand_inner_loop, read_usd, write_usd  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent / "reference"))
import make_usd_fixtures as M  # noqa: E402
from test_conformance_usd import APPROXIMATE, LOOSE, hop_rounds_outside  # noqa: E402

DATA = Path(__file__).parent / "data" / "usd"
CASES = load_reference("usd_ts.json")["cases"]
warnings.filterwarnings("ignore", category=FutureWarning)


def _spline(case: dict[str, Any]) -> Any:
    spec: dict[str, Any] = {"knots": [], "curve": case["usd"]["curveType"],
                            "anti": case["usd"]["antiRegressionAuthoringMode"]}
    for k in case["usd"]["knots"]:
        spec["knots"].append(M.N(k["time"], k["value"], k["interp"],
                                 pre=None if k["preTanSlope"] is None else (k["preTanSlope"], k["preTanWidth"]),
                                 post=None if k["postTanSlope"] is None else (k["postTanSlope"], k["postTanWidth"]),
                                 pre_value=k["preValue"]))
    for side in ("pre", "post"):
        e = case["usd"][side + "Extrapolation"]
        spec[side] = (e["mode"], e["slope"]) if e["mode"] == "sloped" else e["mode"]
    return M.build(spec)


def _write_spline(path: Path, spline: Any) -> None:
    stage = Usd.Stage.CreateInMemory()
    stage.DefinePrim("/A").CreateAttribute("x", Sdf.ValueTypeNames.Double).SetSpline(spline)
    path.write_text(stage.GetRootLayer().ExportToString())


def _ts(path: Path, prim: str, attr: str) -> Any:
    layer = Sdf.Layer.Find(str(path))
    if layer is not None:
        layer.Reload(True)
    stage = Usd.Stage.Open(str(path))
    return stage, stage.GetPrimAtPath(prim).GetAttribute(attr).GetSpline()


def _tol(name: str) -> float:
    return 1e-4 if any(w in name for w in APPROXIMATE) else LOOSE.get(name, 1e-9)


@pytest.mark.parametrize("case", CASES, ids=lambda c: str(c["name"]))
def test_read_evaluates_as_ts_and_round_trips(case: dict[str, Any], tmp_path: Path) -> None:
    spline = _spline(case)
    src = tmp_path / "in.usda"
    _write_spline(src, spline)
    clip = read_usd(src)
    ch = clip["/A.x"]
    t = np.asarray(case["times"], float)
    keep = ~hop_rounds_outside(case, t)
    t = t[keep]
    ref = np.array([spline.Eval(float(x)) for x in t])
    scale = max(float(np.ptp(ref)), 1e-12)
    assert np.max(np.abs(np.asarray(ch(t)) - ref)) / scale <= _tol(case["name"])
    # export -> Ts evaluates the written spline as the original
    out = tmp_path / "out.usdc"
    report = write_usd(clip, out)["/A.x"]
    # (measured on the file, Ts included: where Ts's own root finder is approximate, so is the figure)
    assert report["max_error"] <= _tol(case["name"]) * scale
    if report["readers"]["pxr.Ts"] > 1e-6 * scale:
        assert any("Ts's own" in n for n in report["notes"]), report
    stage, written = _ts(out, "/A", "x")
    again = np.array([written.Eval(float(x)) for x in t])
    assert np.max(np.abs(again - ref)) / scale <= _tol(case["name"])
    # import -> export -> import: same channel (stored-regressive widths are repaired once)
    back = read_usd(out)["/A.x"]
    assert np.max(np.abs(np.asarray(back(t)) - np.asarray(ch(t)))) / scale <= _tol(case["name"])
    if not case["usd"]["antiRegressionAuthoringMode"] == "none":
        assert [(k.t, k.v, k.v_in, k.interp) for k in back.keys] == [(k.t, k.v, k.v_in, k.interp) for k in ch.keys]
        assert (back.pre, back.post, back.weighted) == (ch.pre, ch.post, ch.weighted)


def test_committed_fixture_evaluates_as_ts() -> None:
    expected = json.loads((DATA / "io_cases_expected.json").read_text())["channels"]
    clip = read_usd(DATA / "io_cases.usda")
    assert set(expected) <= set(clip.names) and "/World/Thing.sampled" in clip.names
    for name, e in expected.items():
        t, ref = np.asarray(e["times"]), np.asarray(e["values"])
        got = np.asarray(clip[name](t))
        if name.endswith("inner_loop"):
            # Ts's Eval before a first knot hidden by the inner pre-loop holds the hidden knot: documented
            keep = t >= clip[name].keys[0].t
            t, ref, got = t[keep], ref[keep], got[keep]
        assert np.max(np.abs(got - ref)) <= 1e-9 * max(1.0, float(np.ptp(ref))), name
    assert clip["/World/Thing.inner_loop"].inner_loop.num_post_loops == 2
    ease = clip["/World/Thing.auto_ease"]
    assert ease.keys[0].meta["usd"]["post_algorithm"] == "autoEase"


def test_inner_loop_and_auto_ease_are_written_back(tmp_path: Path) -> None:
    clip = read_usd(DATA / "io_cases.usda")
    out = tmp_path / "o.usda"
    write_usd(clip, out)
    text = out.read_text()
    assert "loop: (10, 20, 1, 2, 1.5)" in text and "autoEase" in text
    again = read_usd(out)
    t = np.linspace(0, 60, 301)
    for n in clip.names:
        assert np.max(np.abs(again[n](t) - clip[n](t))) <= 1e-12


def test_expand_inner_loop_matches_ts_bake() -> None:
    stage = Usd.Stage.Open(str(DATA / "io_cases.usda"))
    spline = stage.GetPrimAtPath("/World/Thing").GetAttribute("inner_loop").GetSpline()
    baked = list(spline.GetKnotsWithInnerLoopsBaked().values())
    keys = [mc.Key(k.GetTime(), k.GetValue(), tangent="free", in_handle=(-1, 0), out_handle=(1, 0))
            for k in spline.GetKnots().values()]
    lp = spline.GetInnerLoopParams()
    ours = expand_inner_loop(keys, {"proto_start": lp.protoStart, "proto_end": lp.protoEnd,
                                    "num_pre_loops": lp.numPreLoops, "num_post_loops": lp.numPostLoops,
                                    "value_offset": lp.valueOffset})
    np.testing.assert_allclose([(k.t, k.v) for k in ours], [(k.GetTime(), k.GetValue()) for k in baked],
                               rtol=1e-12, atol=1e-12)


def test_export_of_what_usd_lacks(tmp_path: Path) -> None:
    clip = mc.load(Path(mc.__file__).parent / "examples" / "camera_move.json")
    report = write_usd(clip, tmp_path / "cam.usda")
    fitted = [n for n, r in report.items() if r["fitted"]]
    assert fitted and all(report[n]["max_error"] > 0 for n in fitted)
    stage = Usd.Stage.Open(str(tmp_path / "cam.usda"))
    t = np.linspace(-20, 130, 601)
    for name, ch in clip.channels.items():
        prim, _, attr = name.rpartition(".")
        sp = stage.GetPrimAtPath("/" + prim).GetAttribute(attr).GetSpline()
        err = np.max(np.abs(np.array([sp.Eval(float(x)) for x in t]) - ch(t)))
        assert err <= max(1.5 * report[name]["max_error"], 1e-9)
    counted = mc.Clip({"a.x": mc.Curve([mc.Key(0, 0), mc.Key(10, 2)],
                                       post=mc.Extrapolation("cycle_offset", count=2))})
    rep = write_usd(counted, tmp_path / "c.usda")
    assert "counted cycles" in rep["a.x"]["notes"][0]
    back = read_usd(tmp_path / "c.usda")["/a.x"]
    t = np.linspace(-5, 50, 221) + 0.01
    assert np.max(np.abs(back(t) - counted["a.x"](t))) <= 1e-12
    rot = mc.load(Path(mc.__file__).parent / "examples" / "rotating_prop.json")
    entry = write_usd(rot, tmp_path / "r.usda")["prop.rotation"]  # as Euler angles (tests/test_convert_euler.py)
    assert entry["name_in_file"] == [f"/prop.xformOp:rotate{c}" for c in "XYZ"] and entry["max_error"] < 2e-6


def test_errors_name_the_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.usda"
    bad.write_text("#usda 1.0\ndef \"A\" {\n  double x.spline = { 1: oops }\n")
    with pytest.raises(mc.FormatError) as e:
        read_usd(bad)
    assert str(bad) in str(e.value)
    with pytest.raises(mc.FormatError, match="no such file"):
        read_usd(tmp_path / "none.usda")
    vb = Ts.Spline()
    k = Ts.Knot()
    k.SetTime(0)
    k.SetValue(1.0)
    k.SetNextInterpolation(Ts.InterpValueBlock)
    vb.SetKnot(k)
    k2 = Ts.Knot()
    k2.SetTime(5)
    k2.SetValue(2.0)
    vb.SetKnot(k2)
    p = tmp_path / "vb.usda"
    _write_spline(p, vb)
    with pytest.raises(mc.FormatError, match="value block") as e:
        read_usd(p)
    assert "/A.x" in str(e.value) and "key 0" in str(e.value)
    with pytest.raises(mc.FormatError, match="no prim"):
        read_usd(DATA / "io_cases.usda", prims=["/Nope"])
    assert read_usd(DATA / "io_cases.usda", prims=["/World"]).names


def test_usd_files_get_the_usual_permissions_not_mkstemps_private_ones(tmp_path: Path) -> None:
    """A new .usda/.usdc is 0666 less the umask (readable by the farm), as every other writer's;
    an existing file keeps its own mode."""
    import os

    from motioncurves.io import write_any

    clip = mc.load_example("bouncing_ball")
    umask = os.umask(0o022)
    try:
        for suffix in (".usda", ".usdc"):
            out = tmp_path / f"ball{suffix}"
            write_any(clip, out)
            assert out.stat().st_mode & 0o777 == 0o644, suffix
            out.chmod(0o640)
            write_any(clip, out)
            assert out.stat().st_mode & 0o777 == 0o640, suffix
    finally:
        os.umask(umask)


def test_truncated_usda_says_where_in_one_readable_line(tmp_path: Path) -> None:
    # usd-core's parse errors name pegtl's template types ("parse error matching
    # pxrInternal_..._pegtl::seq<...>"): reduced to the line, column and a reason in words
    clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0), mc.Key(20, 0.5)]),
                    "ball.ty": mc.Curve([mc.Key(0, 1.0), mc.Key(24, 2.0)])}, fps=24)
    full = tmp_path / "full.usda"
    write_usd(clip, full)
    text = full.read_text()
    cut = tmp_path / "cut.usda"
    seen_grammar = False
    for n in range(40, len(text) - 2, 11):
        cut.write_text(text[:n])
        with pytest.raises(mc.FormatError) as e:
            read_usd(cut)
        msg = str(e.value)
        assert "pegtl" not in msg and "pxrInternal" not in msg and "\n" not in msg, msg
        assert len(msg) < 200 + len(str(cut)), msg
        assert msg.startswith(f"{cut}: not a readable USD file: line "), msg
        assert "truncated: the file ends inside <" in msg or "parse error in <" in msg, msg
        seen_grammar |= "expected a spline" in msg or "expected a time" in msg
    assert seen_grammar  # some cut met a rule of the grammar, told in words
    bad = tmp_path / "bad.usda"
    bad.write_text(text.replace("0: 0", "0: 0x", 1) if "0: 0" in text else text.replace("}", "} junk", 1))
    with pytest.raises(mc.FormatError, match=r"line \d+, column \d+: parse error in <") as e:
        read_usd(bad)
    assert "truncated:" not in str(e.value).partition("not a readable USD file:")[2]
