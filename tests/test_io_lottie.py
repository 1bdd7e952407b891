"""Lottie (Bodymovin) import and export against the lottie-docs examples.

Expectations come from the Lottie definitions, evaluated here independently of the engine: a
keyframe eases each dimension with a CSS cubic-bezier (0,0),(o.x,o.y),(i.x,i.y),(1,1) in
normalised time and value (solved by bisection below), a spatial position moves along the Bezier
s -> s+to -> s'+ti -> s' by the eased fraction of its arc length.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.cli import main
from motioncurves.errors import FormatError
from motioncurves.io.lottie import read_lottie, write_lottie

DATA = Path(__file__).parent / "data" / "lottie"
EASING = DATA / "lottie-docs_easing.json"
BALL = DATA / "lottie-docs_bouncy_ball.json"
ORIENT = DATA / "lottie-docs_auto_orient.json"


def css_ease(x1: float, y1: float, x2: float, y2: float, s: float) -> float:
    """cubic-bezier(x1, y1, x2, y2) at time fraction s, by bisection on x(u)."""
    def bz(a: float, b: float, u: float) -> float:
        return 3 * (1 - u) ** 2 * u * a + 3 * (1 - u) * u * u * b + u**3
    lo, hi = 0.0, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if bz(x1, x2, mid) < s:
            lo = mid
        else:
            hi = mid
    return bz(y1, y2, 0.5 * (lo + hi))


def expected_value(prop: dict[str, Any], t: float, dim: int) -> float:
    kfs = prop["k"]
    for a, b in zip(kfs, kfs[1:], strict=False):
        if a["t"] <= t <= b["t"]:
            s0, s1 = a["s"][dim], b["s"][dim]
            if a.get("h"):
                return s0 if t < b["t"] else s1
            def pick(v: Any) -> float:
                v = v if isinstance(v, list) else [v]
                return float(v[dim] if len(v) > dim else v[0])
            e = css_ease(pick(a["o"]["x"]), pick(a["o"]["y"]), pick(a["i"]["x"]), pick(a["i"]["y"]),
                         (t - a["t"]) / (b["t"] - a["t"]))
            return s0 + (s1 - s0) * e
    return kfs[0]["s"][dim] if t < kfs[0]["t"] else kfs[-1]["s"][dim]


@pytest.mark.parametrize("path, prop_path, channel", [
    (EASING, ["layers", 0, "ks", "p"], "layer0.transform.position"),
    (BALL, ["layers", 0, "shapes", 0, "it", 2, "p"], "Layer.Ellipse Group.transform.position"),
    (BALL, ["layers", 0, "shapes", 0, "it", 2, "s"], "Layer.Ellipse Group.transform.scale"),
])
def test_temporal_easing_is_the_css_cubic_bezier(path: Path, prop_path: list[Any], channel: str) -> None:
    doc = json.loads(path.read_text())
    prop: Any = doc
    for p in prop_path:
        prop = prop[p]
    clip = read_lottie(path)
    assert clip.fps == doc["fr"] and clip.time_unit == "frame"
    times = np.linspace(doc["ip"], doc["op"], 361)
    for dim, axis in enumerate("xy"):
        got = np.asarray(clip[f"{channel}.{axis}"](times))
        want = np.array([expected_value(prop, float(t), dim) for t in times])
        scale = max(float(np.ptp(want)), 1.0)
        assert np.abs(got - want).max() <= 1e-9 * scale, channel
        for kf in prop["k"]:  # exactly s at the keyframes
            assert float(clip[f"{channel}.{axis}"](float(kf["t"]))) == kf["s"][dim]


def test_spatial_path_follows_the_bezier_by_arc_length() -> None:
    doc = json.loads(ORIENT.read_text())
    kfs = doc["layers"][0]["ks"]["p"]["k"]
    clip = read_lottie(ORIENT)
    assert any("spatial path" in n for n in clip.meta["lottie"]["notes"])
    x, y = clip["Layer[0].transform.position.x"], clip["Layer[0].transform.position.y"]
    for a, b in zip(kfs, kfs[1:], strict=False):
        p0, p3 = np.array(a["s"], float), np.array(b["s"], float)
        p1, p2 = p0 + np.array(a["to"], float), p3 + np.array(a["ti"], float)
        u = np.linspace(0, 1, 200001)[:, None]
        curve = (1 - u) ** 3 * p0 + 3 * (1 - u) ** 2 * u * p1 + 3 * (1 - u) * u**2 * p2 + u**3 * p3
        arc = np.concatenate(([0.0], np.cumsum(np.linalg.norm(np.diff(curve, axis=0), axis=1))))
        for t in np.arange(a["t"], b["t"] + 0.5, 1.0):  # every frame, the keyframes included
            pos = np.array([float(x(t)), float(y(t))])
            d = np.linalg.norm(curve - pos, axis=1)
            i = int(np.argmin(d))
            assert d[i] < 1e-3, f"frame {t}: {pos} is {d[i]} px off the path"
            # linear easing (o = 0,0; i = 1,1): arc length proportional to time
            assert arc[i] / arc[-1] == pytest.approx((t - a["t"]) / (b["t"] - a["t"]), abs=2e-4)
        assert [float(x(b["t"])), float(y(b["t"]))] == b["s"]
    # between frames the keys' velocities keep it on the path too
    t = np.arange(0, 120, 0.25)
    pts = np.stack([np.asarray(x(t)), np.asarray(y(t))], axis=1)
    assert np.all((pts >= 100 - 1e-6) & (pts <= 300 + 1e-6))


def test_both_easing_encodings_parse(tmp_path: Path) -> None:
    doc = json.loads(EASING.read_text())
    for kf in doc["layers"][0]["ks"]["p"]["k"][:-1]:  # the scalar form of the same easing
        kf["o"] = {"x": kf["o"]["x"][0], "y": kf["o"]["y"][0]}
        kf["i"] = {"x": kf["i"]["x"][0], "y": kf["i"]["y"][0]}
    scalar = tmp_path / "scalar.json"
    scalar.write_text(json.dumps(doc))
    t = np.linspace(0, 180, 97)
    a, b = read_lottie(EASING), read_lottie(scalar)
    # the same curves: bit for bit on one evaluation path (fast=None twice could straddle the kernels' load)
    assert np.array_equal(a.sample(t, fast=False), b.sample(t, fast=False))


@pytest.mark.parametrize("path", [EASING, BALL, ORIENT])
def test_export_and_reimport_keeps_values_and_tangents(tmp_path: Path, path: Path) -> None:
    clip = read_lottie(path)
    out = tmp_path / "out.json"
    report = write_lottie(clip, out)
    notes = [n for r in report.values() for n in r["notes"] if "baked" in n]
    back = read_lottie(out)
    assert back.names == clip.names
    t = np.linspace(-10, 130, 561)
    np.testing.assert_allclose(back.sample(t), clip.sample(t), rtol=0, atol=1e-9)
    if path is not ORIENT:
        assert notes == []
        src, dst = json.loads(path.read_text()), json.loads(out.read_text())
        for a, b in ((src["layers"][0], dst["layers"][0]),):
            if path is BALL:
                a, b = a["shapes"][0]["it"][2]["p"], b["shapes"][0]["it"][2]["p"]
            else:
                a, b = a["ks"]["p"], b["ks"]["p"]
            for ka, kb in zip(a["k"][:-1], b["k"][:-1], strict=True):
                for side in ("o", "i"):
                    for c in ("x", "y"):
                        want = np.broadcast_to(np.asarray(ka[side][c], float), (2,))
                        assert np.array_equal(np.asarray(kb[side][c], float), want), (side, c)
    # everything that is not animated is left as it was
    src, dst = json.loads(path.read_text()), json.loads(out.read_text())
    assert dst.get("assets") == src.get("assets") and len(dst["layers"]) == len(src["layers"])


def test_cli_tells_lottie_from_motioncurves_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    lottie = tmp_path / "ball.json"
    shutil.copy(BALL, lottie)
    assert main(["info", str(lottie)]) == 0
    assert "Layer.Ellipse Group.transform.position.y" in capsys.readouterr().out
    mine = tmp_path / "mine.json"
    assert main(["convert", str(lottie), str(mine)]) == 0
    assert mc.load(mine).names == read_lottie(BALL).names  # a motioncurves document, the Lottie one in meta
    again = tmp_path / "again.json"
    assert main(["convert", str(mine), str(again), "--to", "lottie"]) == 0
    assert json.loads(again.read_text())["layers"][0]["shapes"][0]["it"][2]["p"]["a"] == 1
    assert main(["convert", str(tmp_path / "x.csv"), str(again), "--to", "lottie"]) == 1
    # an existing Lottie file as OUT is overwritten with a motioncurves document unless --to lottie
    assert main(["convert", str(mine), str(again)]) == 0
    assert mc.load(again).names == read_lottie(BALL).names


def test_bad_lottie_names_the_layer_and_property(tmp_path: Path) -> None:
    doc = json.loads(BALL.read_text())
    doc["layers"][0]["shapes"][0]["it"][2]["p"]["k"][1]["t"] = "soon"
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(FormatError, match=r"bad.json: layer 'Layer' property Ellipse Group.transform.position "
                                          r"keyframe 1: t must be a number"):
        read_lottie(bad)
    doc["layers"][0]["shapes"][0]["it"][2]["p"]["k"][1]["t"] = -5
    bad.write_text(json.dumps(doc))
    with pytest.raises(FormatError, match="before the previous keyframe"):
        read_lottie(bad)
    with pytest.raises(FormatError, match="needs the document"):
        write_lottie(mc.load(Path(__file__).parents[1] / "examples" / "bouncing_ball.json"), tmp_path / "o.json")


def test_keyframes_at_the_same_time_are_a_jump(tmp_path: Path) -> None:
    doc = json.loads(EASING.read_text())
    k = doc["layers"][0]["ks"]["p"]["k"]
    k.insert(2, {"t": 90, "s": [100, 300], "o": {"x": [0, 0], "y": [0, 0]}, "i": {"x": [1, 1], "y": [1, 1]}})
    path = tmp_path / "jump.json"
    path.write_text(json.dumps(doc))
    x = read_lottie(path)["layer0.transform.position.x"]
    assert [key.t for key in x.keys] == [0, 90, 180]
    assert x.keys[1].v == 100 and x.keys[1].v_in == 447  # arrives at 447, leaves from 100
    assert float(x(89.999999)) == pytest.approx(447, abs=1e-3) and float(x(90)) == 100
    assert float(x(135)) == pytest.approx(100 + (65 - 100) * 0.5)  # linear easing after the jump


def test_precomposition_layers_are_noted_only_when_they_animate(tmp_path: Path) -> None:
    from motioncurves.io import read_clips

    doc = json.loads((Path(__file__).parent / "data" / "lottie" / "lottie-docs_auto_orient.json").read_text())
    assert doc["assets"] and doc["assets"][0]["layers"]
    f = tmp_path / "static.json"
    f.write_text(json.dumps(doc))
    assert not [n for n in read_clips(f).notes if "precompositions" in str(n)]  # static: nothing is lost
    layer = doc["assets"][0]["layers"][0]
    layer["ks"]["r"] = {"a": 1, "k": [{"t": 0, "s": [0], "o": {"x": [0.3], "y": [0]}, "i": {"x": [0.7], "y": [1]}},
                                      {"t": 30, "s": [90]}]}
    layer["ks"]["o"] = {"a": 1, "k": [{"t": 0, "s": [100]}, {"t": 10, "s": [0]}]}
    f.write_text(json.dumps(doc))
    said = [n for n in read_clips(f).notes if "precompositions" in str(n)]
    assert [n.kind for n in said] == ["lottie.not-read"]
    notes = [str(n) for n in said]
    assert notes == [f"{f}: layers inside precompositions (assets) are not read: 2 animated properties in 1 asset "
                     "layer skipped"]
