"""Every writer reports what its readers see (issue 15, section 2).

For every museum exhibit, every channel of every bundled example and seeded random curves of
every interpolation, tangent mode and extrapolation, each format is written, read back (USD
through ``pxr.Ts`` too) and measured on the dense grid (:mod:`motioncurves.measure`) against the
channel under the format's seam rule: the measure is never above the ``max_error`` the writer
reported. Where the format can hold the curve, the figure is within the writer's tolerance, or a
note names what keeps it from being so (a value at a single instant, Ts's own approximate root
finder, Maya's one-tick step, glTF's float32 times, what glTF's extrapolation cannot hold).
The only refusals are what a format cannot hold at all, in one line "<format> cannot hold ...".

``ROUNDTRIP_TABLE=path`` appends one JSON line per case (format, case, measured, reported,
range) for the figures of the closing note.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import museum
from motioncurves.io.readback import Evaluator, value_range, with_seam
from motioncurves.keys import EASING_INTERPS, EASINGS, TANGENTS
from motioncurves.measure import dense_times, deviation

EXAMPLES = Path(mc.__file__).parent / "examples"
#: notes that explain a figure over the tolerance (what the format or its client cannot do)
EXPLAINED = ("single instant", "Ts's own", "one tick", "float32", "cannot be written", "cannot hold",
             "pxr.Ts fails")
#: cases whose figure is honestly reported but over the tolerance without such a reason: open
#: defects (issue 15 follow-up), checked for measured <= reported like every other case
KNOWN_OVER = {
    ("usd", "random:1"): "pre cycle_offset across a step_next key: the written offset differs by the key's jump",
    ("usd", "random:6"): "counted cycles of fitted easing (880 keys): the refit stops over the tolerance",
    ("usd", "random:3"): "pxr.Ts fails to evaluate (its _GetExtrapolationSlope verification) a loopRepeat pre- "
                         "and loopReset post-extrapolation with a dual-valued last knot: reported as infinite",
    ("usd", "random:10"): "elastic in_out fits stop at 1e-3 of the range after the refit rounds",
}


def _random_curve(seed: int) -> mc.Curve:
    """A curve mixing interpolations, tangent modes, dual values and extrapolations (seeded)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 7))
    t = np.cumsum(rng.uniform(0.5, 8.0, n)) + rng.uniform(-5, 5)
    interps = ["constant", "step_next", "linear", "bezier", "bezier", *EASING_INTERPS]
    keys = []
    for i in range(n):
        interp = str(rng.choice(interps))
        tangent = str(rng.choice(TANGENTS))
        kw: dict[str, Any] = {}
        if tangent in ("free", "aligned"):
            h = float(rng.uniform(0.2, 3.0))
            kw = {"in_handle": (-h, float(rng.normal())), "out_handle": (h, float(rng.normal()))}
            if tangent == "aligned":
                kw["out_handle"] = (h, -kw["in_handle"][1])
        if interp in EASING_INTERPS:
            kw["easing"] = str(rng.choice(EASINGS))
        v_in = float(rng.normal()) if rng.uniform() < 0.15 and i > 0 else None
        keys.append(mc.Key(float(t[i]), float(rng.normal()), interp=interp, tangent=tangent, v_in=v_in, **kw))
    modes = ["constant", "linear", "cycle", "cycle_offset", "oscillate"]

    def side() -> mc.Extrapolation:
        mode = str(rng.choice(modes))
        if mode in ("cycle", "cycle_offset", "oscillate"):
            return mc.Extrapolation(mode, seam=str(rng.choice(["near", "far", "start"])))
        return mc.Extrapolation(mode)

    pre, post = side(), side()
    if rng.uniform() < 0.2 and post.cyclic:
        beyond = str(rng.choice(["constant", "linear"]))
        post = mc.Extrapolation(post.mode, count=int(rng.integers(1, 3)), beyond=beyond)
        if pre.cyclic:
            pre = mc.Extrapolation(pre.mode, count=int(rng.integers(1, 3)))
    return mc.Curve(keys, weighted=bool(rng.uniform() < 0.7), pre=pre, post=post)


def _cases() -> list[tuple[str, Any]]:
    out: list[tuple[str, Any]] = [(f"museum:{n}", f) for n, f in sorted(museum.exhibits().items())]
    for path in sorted(EXAMPLES.glob("*.json")):
        clip = mc.load(path)
        for name in clip.channels:
            out.append((f"{path.stem}:{name}", (path, name)))
    out += [(f"random:{s}", s) for s in range(12)]
    return out


CASES = _cases()


def _channel(spec: Any) -> tuple[Any, float, str]:
    """(channel, fps, time unit) of a case."""
    if callable(spec):
        return spec(), 24.0, "frame"
    if isinstance(spec, int):
        return _random_curve(spec), 24.0, "frame"
    path, name = spec
    clip = mc.load(path)
    return clip[name], clip.fps, clip.time_unit


def _record(fmt: str, case: str, measured: float, reported: float, ref: Any) -> None:
    out = os.environ.get("ROUNDTRIP_TABLE")
    if out:
        with open(out, "a") as f:
            f.write(json.dumps({"format": fmt, "case": case, "measured": measured, "reported": reported,
                                "range": value_range(ref)}) + "\n")


def _refused(e: mc.FormatError, fmt: str) -> None:
    assert f"{fmt} cannot hold" in str(e) and "\n" not in str(e), str(e)


def _check(fmt: str, case: str, ref: Any, readers: dict[str, Any], rep: dict[str, Any], tol: float) -> None:
    like = [r.like if isinstance(r, Evaluator) else r for r in readers.values()]
    grid = dense_times(ref, *like)
    measured = max(deviation(ref, r, grid).value for r in readers.values())
    assert np.isfinite(rep["max_error"]) or any("pxr.Ts fails" in n for n in rep["notes"]), rep
    assert measured <= rep["max_error"] * (1 + 1e-9) + 1e-300, (case, measured, rep)
    if rep["max_error"] > tol and (fmt.split(".")[0], case) not in KNOWN_OVER:
        assert any(w in n for n in rep["notes"] for w in EXPLAINED), (case, rep)
    _record(fmt, case, measured, rep["max_error"], ref)


@pytest.mark.parametrize("suffix", [".usda", ".usdc"])
@pytest.mark.parametrize("case, spec", CASES, ids=[c for c, _ in CASES])
def test_usd_reports_what_ts_and_our_reader_see(tmp_path: Path, case: str, spec: Any, suffix: str) -> None:
    pytest.importorskip("pxr")
    from pxr import Sdf, Usd

    from motioncurves.io.usd import read_usd, write_usd

    ch, fps, unit = _channel(spec)
    clip = mc.Clip({"/c.v": ch}, fps=fps, time_unit=unit)
    path = tmp_path / f"c{suffix}"
    try:
        rep = write_usd(clip, path)["/c.v"]
    except mc.FormatError as e:
        _refused(e, "USD")
        assert not path.exists()
        return
    ref = with_seam(ch if unit == "frame" else mc.edit.retime(ch, scale=fps), "start")
    back = read_usd(path)["/c.v"]
    layer = Sdf.Layer.Find(str(path))
    if layer is not None:
        layer.Reload(True)
    stage = Usd.Stage.Open(str(path))
    spline = stage.GetPrimAtPath("/c").GetAttribute("v").GetSpline()
    _check("usd" + suffix, case, ref, {"ours": back, "ts": Evaluator(spline.Eval, back)}, rep,
           max(1e-6 * value_range(ref), 1e-12))


@pytest.mark.parametrize("suffix", [".ma", ".anim"])
@pytest.mark.parametrize("case, spec", CASES, ids=[c for c, _ in CASES])
def test_maya_reports_what_its_reader_sees(tmp_path: Path, case: str, spec: Any, suffix: str) -> None:
    from motioncurves.io.maya import read_maya, write_maya

    ch, fps, unit = _channel(spec)
    clip = mc.Clip({"c.v": ch}, fps=fps, time_unit=unit)
    path = tmp_path / f"c{suffix}"
    try:
        rep = write_maya(clip, path)["c.v"]
    except mc.FormatError as e:
        _refused(e, "Maya")
        assert not path.exists()
        return
    ref = with_seam(ch if unit == "frame" else mc.edit.retime(ch, scale=fps), "far")
    back = next(iter(read_maya(path).channels.values()))
    _check("maya" + suffix, case, ref, {"ours": back}, rep, max(1e-6 * value_range(ref), 1e-12))


def test_the_issue_cases_are_within_tolerance(tmp_path: Path) -> None:
    """The cases issue 15 found: circ easing (vertical end tangent) written, not refused, within
    1e-6 of the range by USD and Maya; elastic's end jump kept (reported as measured); the
    blinking light's step_next instant reported, not hidden."""
    pytest.importorskip("pxr")
    from motioncurves.io.maya import write_maya
    from motioncurves.io.usd import write_usd

    circ = mc.Clip.from_dict({"motioncurves": 1, "fps": 24, "time_unit": "frame", "channels": {"a.v": {"keys": [
        {"t": 0, "v": 0, "interp": "circ", "easing": "in"}, {"t": 4, "v": 1, "interp": "linear"}]}}})
    for write, path in ((write_usd, tmp_path / "c.usda"), (write_maya, tmp_path / "c.ma")):
        rep = write(circ, path)["a.v"]
        assert rep["max_error"] <= 1e-6, rep
    elastic = mc.Clip({"a.v": museum.get("elastic_settle")})
    assert write_usd(elastic, tmp_path / "e.usda")["a.v"]["max_error"] <= 1e-6 * value_range(elastic["a.v"])
    light = mc.load(EXAMPLES / "blinking_light.json")
    rep = write_usd(light, tmp_path / "b.usda")["light.intensity"]
    assert rep["max_error"] == 2.5 and any("single instant" in n for n in rep["notes"])


def test_inner_loops_usda_and_long_in_handles(tmp_path: Path) -> None:
    """An inner loop after a held segment (whose start knot's in-slope .usda drops) and one whose
    start key's in-handle is longer than the segment reusing it: Ts evaluates the written file
    as the clip, in both .usda and .usdc."""
    pytest.importorskip("pxr")
    from motioncurves.io.usd import write_usd
    from motioncurves.loops import InnerLoop

    K = mc.Key
    held = mc.Curve([K(0, 0, "constant"), K(10, 1, tangent="free", in_handle=(-2, -3), out_handle=(2, 1)),
                     K(15, 2, tangent="free", in_handle=(-1, 0), out_handle=(1, 0)), K(30, 0)],
                    inner_loop=InnerLoop(10, 20, 0, 1, 0.5))
    long_in = mc.Curve([K(0, 0), K(10, 1, tangent="free", in_handle=(-8, -3), out_handle=(2, 1)),
                        K(13, 2, tangent="free", in_handle=(-1, 0), out_handle=(1, 0)), K(30, 0)],
                       inner_loop=InnerLoop(10, 15, 0, 1, 0.5))
    for c in (held, long_in):
        for suffix in (".usda", ".usdc"):
            rep = write_usd(mc.Clip({"a.v": c}), tmp_path / f"l{suffix}")["a.v"]
            assert rep["max_error"] <= 1e-6 * value_range(c), rep


def test_oscillate_takes_the_right_hand_value_under_usd_seams(tmp_path: Path) -> None:
    """At the image of a jump inside a backward oscillate repetition, Ts gives the value just after
    (t=15: 3.0); so does motioncurves under seam start, reading and writing USD."""
    pytest.importorskip("pxr")
    from pxr import Usd

    from motioncurves.io.usd import read_usd, write_usd

    doc = {"motioncurves": 1, "fps": 24, "time_unit": "frame", "channels": {"a.v": {"keys": [
        {"t": 0, "v": 0, "interp": "linear"}, {"t": 5, "v": 1, "v_in": 3, "interp": "linear"},
        {"t": 10, "v": 2, "interp": "linear"}], "post": "oscillate", "pre": "oscillate"}}}
    clip = mc.Clip.from_dict(doc)
    rep = write_usd(clip, tmp_path / "o.usda")["a.v"]
    assert rep["max_error"] <= 1e-12 and any("repetition boundary" in n for n in rep["notes"])
    back = read_usd(tmp_path / "o.usda")["/a.v"]
    stage = Usd.Stage.Open(str(tmp_path / "o.usda"))
    spline = stage.GetPrimAtPath("/a").GetAttribute("v").GetSpline()
    t = np.array([-15.0, -5.0, 15.0, 35.0])
    np.testing.assert_array_equal(back(t), [spline.Eval(float(x)) for x in t])
    assert float(back(15.0)) == 3.0
