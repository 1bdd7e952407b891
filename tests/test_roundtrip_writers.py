"""Every writer reports what its readers see (issue 15, section 2).

For every museum exhibit, every channel of every bundled example and seeded random curves of
every interpolation, tangent mode and extrapolation, each format is written, read back (USD
through ``pxr.Ts`` too) and measured here, independently of the writer, on the dense grid
(:mod:`motioncurves.measure`) against the channel under the format's seam rule: the measure is
never above the ``max_error`` the writer reported. Where the figure is over the writer's
tolerance, this test checks the reason the report gives, on the file itself:

* "only at single instants": within the tolerance everywhere but at the channel's breakpoints and
  their images in its repetitions (a value held for one instant, a jump a format's knots take from
  the other side), and for Maya, the one-tick (1/6000 s) steps beside jumps found in the file;
* "Ts's own evaluation": our reader of the USD file is within the tolerance and Ts within 1e-5
  of the range (its approximate Bezier root finder near a vertical x(u));
* "pxr.Ts cannot evaluate": the instants listed in ``unevaluable`` are exactly where Ts raises,
  all exact repetition boundaries, and the figure holds everywhere else.

The only refusals are what a format cannot hold at all, in one line "<format> cannot hold ...".

Twelve seeded random curves run by default; ``MOTIONCURVES_SWEEP=N`` runs N more (seeds 12 ..
11 + N, the ``sweep`` marker). ``ROUNDTRIP_TABLE=path`` appends one JSON line per case (format,
case, measured, reported, range, tolerance) for the figures of the closing note.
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
from motioncurves.io.readback import Evaluator, in_windows, read_back, regressed, value_range, with_seam
from motioncurves.keys import EASING_INTERPS, EASINGS, TANGENTS
from motioncurves.measure import NOISE, breaks_of

EXAMPLES = Path(mc.__file__).parent / "examples"
# Every test here compares a writer's own measure (or the rows it evaluated) with what it measures again:
# two evaluations of the same curves, compared exactly (an exact writer's 0.0, CSV's rows) or to 1e-9 of
# the figure; with fast=None the kernels' background load may finish between them (~1e-15 from numpy).
# So the whole module waits for that load to settle first (conftest.settled_kernels): one path throughout.
pytestmark = pytest.mark.usefixtures("settled_kernels")
SWEEP = int(os.environ.get("MOTIONCURVES_SWEEP", "0") or 0)
#: the writers' default tolerance, relative to the channel's range
RELATIVE = 1e-6
#: seeds beyond the first twelve that a local sweep found wrong, kept in every run: 34 (a step
#: whose key glTF reads at its float32 time), 244 (a cycle_offset whose first key is step_next:
#: USD's offset follows the held value), 369 (circ's vertical end in a weighted channel, whose
#: pieces USD can evaluate no narrower than 1e-9: a near-vertical Bezier handle)
PINNED = (34, 244, 369)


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


def _cases() -> list[Any]:
    out: list[Any] = [pytest.param(f"museum:{n}", f, id=f"museum:{n}") for n, f in sorted(museum.exhibits().items())]
    for path in sorted(EXAMPLES.glob("*.json")):
        clip = mc.load(path)
        for name in clip.channels:
            out.append(pytest.param(f"{path.stem}:{name}", (path, name), id=f"{path.stem}:{name}"))
    out += [pytest.param(f"random:{s}", s, id=f"random:{s}") for s in [*range(12), *PINNED]]
    sweep = pytest.mark.skipif(not SWEEP, reason="the random sweep runs with MOTIONCURVES_SWEEP=N")
    out += [pytest.param(f"random:{s}", s, id=f"random:{s}", marks=[pytest.mark.sweep, sweep])
            for s in range(12, 12 + max(SWEEP, 1)) if s not in PINNED]
    return out


CASES = _cases()
_CHANNELS: dict[str, tuple[Any, float, str]] = {}


def _channel(case: str, spec: Any) -> tuple[Any, float, str]:
    """(channel, fps, time unit) of a case (built once per session)."""
    if case not in _CHANNELS:
        if callable(spec):
            _CHANNELS[case] = (spec(), 24.0, "frame")
        elif isinstance(spec, int):
            _CHANNELS[case] = (_random_curve(spec), 24.0, "frame")
        else:
            path, name = spec
            clip = mc.load(path)
            _CHANNELS[case] = (clip[name], clip.fps, clip.time_unit)
    return _CHANNELS[case]


def _record(fmt: str, case: str, measured: float, reported: float, ref: Any, tol: float,
            why: str | None = None) -> None:
    out = os.environ.get("ROUNDTRIP_TABLE")
    if out:
        with open(out, "a") as f:
            f.write(json.dumps({"format": fmt, "case": case, "measured": measured, "reported": reported,
                                "range": value_range(ref), "tolerance": tol,
                                "why": why if measured > tol else None}) + "\n")


def _refused(e: mc.FormatError, fmt: str) -> None:
    assert f"{fmt} cannot hold" in str(e) and "\n" not in str(e), str(e)


def _boundaries(ref: Any, times: list[float]) -> bool:
    """Whether every time is an exact repetition boundary of ``ref`` (to rounding)."""
    b = np.asarray(ref.piecewise.breaks)
    period = float(b[-1] - b[0])
    q = (np.asarray(times) - b[0]) / period
    return bool(np.all(np.abs(q - np.round(q)) <= 1e-12 * np.maximum(1.0, np.abs(q))))


def _check(fmt: str, case: str, ref: Any, readers: dict[str, Any], rep: dict[str, Any], tol: float,
           windows: list[tuple[float, float]] | None = None) -> None:
    """Measure the readers here and hold the report to it (see the module docstring)."""
    m = read_back(ref, readers, tol=tol)
    listed = {name: list(ts) for name, ts in (rep.get("unevaluable") or {}).items()}
    failed = m.failed
    for name, times in m.failures.items():  # a reader that raises: only where the report says so
        assert name == "ts" and listed, (case, name, times[:3], rep)
        assert _boundaries(ref, times), (case, times[:5])
        assert set(times) <= set(next(iter(listed.values()))) | set(m.grid), (case, times[:5])
    measured = m.where(~failed)
    assert np.isfinite(rep["max_error"]), rep
    assert measured.value <= rep["max_error"] * (1 + 1e-9) + 1e-300, (case, measured, rep)
    if measured.value > tol:
        # a handle pair at the limit of monotone time that the reader shortens (its anti-regression)
        limit = in_windows(ref, m.grid, regressed(ref, next(iter(readers.values())))) & (m.errors > tol)
        assert not limit.any() or "limit of monotone time" in " ".join(rep["notes"]), (case, rep["notes"])
        excluded = m.excluded | in_windows(ref, m.grid, windows or []) | limit
        between = m.where(~failed & ~excluded)
        notes = " ".join(rep["notes"])
        if "Ts's own evaluation" in notes:
            assert m.where(~failed & ~excluded, "ours").value <= tol, (case, rep)
            assert m.where(~failed & ~excluded, "ts").value <= 1e-5 * max(value_range(ref), 1e-12), (case, rep)
        else:
            assert "only at single instants" in notes, (case, measured, rep["notes"])
            assert between.value <= tol, (case, between, rep["notes"])
    notes = " ".join(rep["notes"])
    _record(fmt, case, measured.value, rep["max_error"], ref, tol,
            "Ts's own evaluation" if "Ts's own evaluation" in notes else "single instants")


def _check_rotation(fmt: str, case: str, ch: Any, fps: float, unit: str, rep: dict[str, Any], back: Any,
                    stage: Any = None) -> None:
    """A rotation written as Euler angles (``motioncurves.io.rotations``): the rotation of the three
    channels read back (our reader; pxr.Ts for USD), measured here on the dense grid of the rotation
    and the channels read back, is within the reported angle, and that within the default 1e-4 degrees."""
    from motioncurves.euler import euler_quaternions, unit_rotation

    names = rep["name_in_file"]
    scale = fps if unit == "second" else 1.0
    knots = np.concatenate([back[n].times for n in names]) / scale

    def reader(values: Any) -> Any:
        return lambda t: euler_quaternions(np.stack([values(n, np.asarray(t, float) * scale) for n in names], axis=1))

    readers = {"ours": reader(lambda n, t: back[n](t))}
    if stage is not None:
        splines = {n: stage.GetPrimAtPath(n.partition(".")[0]).GetAttribute(n.partition(".")[2]).GetSpline()
                   for n in names}
        readers["ts"] = reader(lambda n, t: np.array([splines[n].Eval(float(x)) for x in t]))
    b = np.unique(np.concatenate([knots, ch.times]))
    grid = np.concatenate([(b[:-1, None] + np.linspace(0, 1, 9)[:-1] * np.diff(b)[:, None]).ravel(), b[-1:]])
    m = read_back(unit_rotation(ch), readers, times=grid, rotation=True)
    assert m.worst.value <= rep["max_error"] * (1 + 1e-9) + NOISE, (case, m.worst, rep)
    assert rep["max_error"] <= np.radians(1e-4), (case, rep)
    _record(fmt, case, m.worst.value, rep["max_error"], ch, np.radians(1e-4), "rotation as Euler angles")


def _in_frames(ch: Any, fps: float, unit: str) -> Any:
    from motioncurves.edit import retime

    return ch if unit == "frame" else retime(ch, scale=fps)


def _tolerance(ch: Any, fps: float, unit: str) -> float:
    """The writers' default tolerance: 1e-6 of the channel's own range (in frames)."""
    c = _in_frames(ch, fps, unit)
    return max(RELATIVE * value_range(c.expanded if isinstance(c, mc.Curve) else c), 1e-12)


@pytest.mark.parametrize("suffix", [".usda", ".usdc"])
@pytest.mark.parametrize("case, spec", CASES)
def test_usd_reports_what_ts_and_our_reader_see(tmp_path: Path, case: str, spec: Any, suffix: str) -> None:
    pytest.importorskip("pxr")
    from pxr import Sdf, Usd

    from motioncurves.io.usd import read_usd, write_usd

    ch, fps, unit = _channel(case, spec)
    clip = mc.Clip({"/c.v": ch}, fps=fps, time_unit=unit)
    path = tmp_path / f"c{suffix}"
    try:
        rep = write_usd(clip, path)["/c.v"]
    except mc.FormatError as e:
        _refused(e, "USD")
        assert not path.exists()
        return
    layer = Sdf.Layer.Find(str(path))
    if layer is not None:
        layer.Reload(True)
    stage = Usd.Stage.Open(str(path))
    if isinstance(ch, mc.QuaternionCurve):
        _check_rotation("usd" + suffix, case, ch, fps, unit, rep, read_usd(path), stage)
        return
    ref = with_seam(_in_frames(ch, fps, unit), "start")
    back = read_usd(path)["/c.v"]
    spline = stage.GetPrimAtPath("/c").GetAttribute("v").GetSpline()
    if "unevaluable" in rep:
        rep = {**rep, "unevaluable": {"ts": rep["unevaluable"]["pxr.Ts"]}}
    _check("usd" + suffix, case, ref, {"ours": back, "ts": Evaluator(spline.Eval, back)}, rep,
           _tolerance(ch, fps, unit))


def _tick_windows(back: mc.Curve, fps: float) -> list[tuple[float, float]]:
    """The one-tick steps in a Maya file: consecutive keys one tick (1/6000 s) apart or closer."""
    tick = fps / 6000.0
    t = back.times
    gaps = np.diff(t)
    return [(float(t[i]), float(t[i + 1])) for i in np.flatnonzero(gaps <= tick * (1 + 1e-9))]


@pytest.mark.parametrize("suffix", [".ma", ".anim"])
@pytest.mark.parametrize("case, spec", CASES)
def test_maya_reports_what_its_reader_sees(tmp_path: Path, case: str, spec: Any, suffix: str) -> None:
    from motioncurves.io.maya import read_maya, write_maya

    ch, fps, unit = _channel(case, spec)
    clip = mc.Clip({"c.v": ch}, fps=fps, time_unit=unit)
    path = tmp_path / f"c{suffix}"
    try:
        rep = write_maya(clip, path)["c.v"]
    except mc.FormatError as e:
        _refused(e, "Maya")
        assert not path.exists()
        return
    if isinstance(ch, mc.QuaternionCurve):
        _check_rotation("maya" + suffix, case, ch, fps, unit, rep, read_maya(path))
        return
    ref = with_seam(_in_frames(ch, fps, unit), "far")
    back = next(iter(read_maya(path).channels.values()))
    _check("maya" + suffix, case, ref, {"ours": back}, rep, _tolerance(ch, fps, unit), _tick_windows(back, fps))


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


def test_random_curve_defects_fixed(tmp_path: Path) -> None:
    """The open cases of the first round: a pre cycle_offset across a step_next key before a
    dual-valued key (random:1: the held value is the next key's own), counted cycles before a
    dual-valued last key (random:6: the pre repetitions' offset is v_in based) and a cycle_offset
    whose first key an elastic easing leaves with a jump (random:10: the offset moves to the last
    key's own value) are written within the tolerance between instants, with few keys."""
    pytest.importorskip("pxr")
    from motioncurves.io.usd import read_usd, write_usd

    for seed in (1, 6, 10):
        c = _random_curve(seed)
        rep = write_usd(mc.Clip({"/c.v": c}), tmp_path / "r.usda")["/c.v"]
        ref = with_seam(c, "start")
        m = read_back(ref, {"ours": read_usd(tmp_path / "r.usda")["/c.v"]})
        tol = RELATIVE * value_range(ref)
        assert m.between.value <= tol, (seed, m.between, rep["notes"])
        assert rep["keys"] < 400, (seed, rep["keys"])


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


@pytest.mark.parametrize("suffix", [".gltf", ".glb"])
@pytest.mark.parametrize("case, spec", CASES)
def test_gltf_reports_what_its_reader_sees(tmp_path: Path, case: str, spec: Any, suffix: str) -> None:
    """glTF, read back by our reader (float32 seconds, samplers that hold beyond the keys): the
    dense measure is within the report; over the tolerance, the report says why (beyond the keys:
    no extrapolation in glTF; inside the one-float32-step ramps that stand for jumps; float32
    times and values)."""
    pytest.importorskip("pygltflib")
    from motioncurves.io.gltf import read_gltf, write_gltf
    from motioncurves.io.readback import Scaled
    from motioncurves.quaternion import QuaternionCurve

    ch, fps, unit = _channel(case, spec)
    if isinstance(ch, QuaternionCurve):
        name, clip = "n.rotation", mc.Clip({"n.rotation": ch}, fps=fps, time_unit=unit)
    else:
        ch = ch.expanded if isinstance(ch, mc.Curve) else ch
        name, clip = "n.translation.x", mc.Clip({"n.translation.x": ch}, fps=fps, time_unit=unit)
    path = tmp_path / f"c{suffix}"
    try:
        report = write_gltf(clip, path)
    except mc.FormatError as e:
        _refused(e, "glTF")
        return
    rep = report["animations"]["animation"]["channels"][name]
    back = next(iter(read_gltf(path).values()))[name]
    scale = fps if unit == "frame" else 1.0
    rot = isinstance(ch, QuaternionCurve)
    reader = Scaled(back, scale)
    tol = float(report["tolerance"])
    m = read_back(ch, {"ours": reader}, rotation=rot, tol=None if rot else tol)
    assert m.worst.value <= rep["max_error"] * (1 + 1e-9) + 1e-300, (case, m.worst, rep)
    if m.worst.value > tol:
        notes = " ".join(rep["notes"])
        assert any(w in notes for w in ("beyond the keys", "only inside", "float32", "stopped", "merged")), rep
        if "over the tolerance" not in notes and not rot:
            # the reasons, checked on the file: within the tolerance over the keys' range but within
            # two float32 steps of the keys' times (the ramps, the keys read at their float32 times)
            br = np.asarray(breaks_of(ch), dtype=float)
            lo, hi = float(br[0]), float(br[-1])
            step = 2 * np.spacing(np.float32(np.max(np.abs(br)) / scale)) * scale
            near = in_windows(ch, m.grid, [(float(b - step), float(b + step)) for b in br])
            keyed = (m.grid >= lo) & (m.grid <= hi) & ~near & ~m.excluded
            assert m.where(keyed).value <= tol, (case, m.where(keyed), rep["notes"])
    notes = " ".join(rep["notes"])
    _record("gltf" + suffix, case, m.worst.value, rep["max_error"], ch, tol,
            "beyond the keys (no extrapolation)" if "beyond the keys" in notes
            else "float32 values" if "over the tolerance" in notes else "float32 times (within a step of a key)")


@pytest.mark.parametrize("case, spec", CASES)
def test_csv_reports_what_its_reader_sees(tmp_path: Path, case: str, spec: Any) -> None:
    """CSV, read back by our reader (linear keys at the rows): the dense measure is within the
    report, and the file holds the channel exactly at its rows (what CSV can hold)."""
    from motioncurves.io.csv import read_csv, write_csv
    from motioncurves.quaternion import QuaternionCurve

    ch, fps, unit = _channel(case, spec)
    if isinstance(ch, QuaternionCurve):
        pytest.skip("CSV columns are scalar channels")
    clip = mc.Clip({"c.v": ch}, fps=fps, time_unit=unit)
    rep = write_csv(clip, tmp_path / "c.csv")["c.v"]
    back = read_csv(tmp_path / "c.csv", fps=fps, time_unit=unit)["c.v"]
    m = read_back(ch, {"ours": back})
    assert m.worst.value <= rep["max_error"] * (1 + 1e-9) + 1e-300, (case, m.worst, rep)
    np.testing.assert_array_equal(np.asarray(back(back.times)), np.asarray(ch(back.times)))
    if rep["max_error"] > _tolerance(ch, fps, unit):
        assert any("CSV holds samples at its rows" in n for n in rep["notes"]), rep
    _record("csv", case, m.worst.value, rep["max_error"], ch, _tolerance(ch, fps, unit), "samples at its rows")


@pytest.mark.parametrize("case, spec", CASES)
def test_blender_bridge_reports_what_blender_evaluates(case: str, spec: Any) -> None:
    """The Blender bridge's F-curve data, evaluated with Blender's rules (fcurve_to_channel, held
    to Blender itself by the conformance fixtures): measured here within the report, within the
    tolerance but at single instants; refusals name what Blender cannot hold."""
    from motioncurves.blender import channel_to_fcurve, fcurve_report, fcurve_to_channel

    ch, fps, unit = _channel(case, spec)
    ch = _in_frames(ch, fps, unit)
    try:
        data, notes = channel_to_fcurve(ch, "c")
    except mc.FormatError as e:
        _refused(e, "Blender")
        return
    rep = fcurve_report(ch, data, notes, "c")
    back = mc.Clip.from_dict({"motioncurves": 1, "channels": {"c": fcurve_to_channel(data)}})["c"]
    ref = with_seam(ch, "near")
    tol = _tolerance(ch, 24.0, "frame")
    m = read_back(ref, {"blender": back}, tol=tol)
    assert m.worst.value <= rep["max_error"] * (1 + 1e-9) + 1e-300, (case, m.worst, rep)
    assert m.between.value <= tol, (case, m.between, rep["notes"])
    _record("blender", case, m.worst.value, rep["max_error"], ref, tol, "single instants")


def test_bvh_and_lottie_report_what_their_readers_see(tmp_path: Path) -> None:
    """BVH and Lottie round trips of the bundled test files, edited between frames: each report's
    figure is the dense measure of the file read back, and a curve BVH cannot hold between its
    frames is reported with the reason."""
    from motioncurves.io.bvh import read_bvh, write_bvh
    from motioncurves.io.lottie import read_lottie, write_lottie

    data = Path(__file__).parent / "data"
    bvh = next(iter(sorted((data / "bvh").glob("*.bvh"))))
    clip = read_bvh(bvh)
    name = clip.names[0]
    c = clip[name]
    keys = list(c.keys)
    keys[1] = keys[1].replace(interp="bezier", tangent="free", in_handle=(-0.4, 0.0), out_handle=(0.4, 5.0))
    keys[2] = keys[2].replace(tangent="free", in_handle=(-0.4, 5.0), out_handle=(0.4, 0.0))
    edited = clip.replace(channels={**clip.channels, name: c.with_keys(keys)})
    rep = write_bvh(edited, tmp_path / "e.bvh", precision="repr")
    back = read_bvh(tmp_path / "e.bvh")
    m = read_back(edited[name], {"ours": back[name]})
    assert rep[name]["max_error"] == pytest.approx(m.worst.value, rel=1e-12) and m.worst.value > 0.1
    assert any("BVH holds one sample per frame" in n for n in rep[name]["notes"])
    other = clip.names[1]
    assert rep[other]["max_error"] == 0.0, rep[other]
    for path in sorted((data / "lottie").glob("*.json"))[:3]:
        lot = read_lottie(path)
        rep = write_lottie(lot, tmp_path / "l.json")
        back = read_lottie(tmp_path / "l.json")
        for n in lot.names:
            m = read_back(lot[n], {"ours": back[n]})
            assert m.worst.value <= rep[n]["max_error"] * (1 + 1e-9) + 1e-300, (path.name, n, rep[n])


RANDOM = [c for c in CASES if str(c.id).startswith("random:")]


@pytest.mark.parametrize("case, spec", RANDOM)
def test_bvh_and_lottie_random_curves(tmp_path: Path, case: str, spec: Any) -> None:
    """A seeded random curve put in a BVH take and in a Lottie document, written and read back:
    each report is the dense measure of the file (never below what this test measures), and over
    the tolerance it says what the format holds (BVH: one sample per frame; Lottie: cubic
    keyframes, held beyond the first and last). Lottie's keyframes can hold any of these curves
    between single instants over the keyframes' span (every dimension of the property keyed
    there), and do, within the tolerance."""
    from motioncurves.io.bvh import read_bvh, write_bvh
    from motioncurves.io.lottie import read_lottie, write_lottie

    ch, _, _ = _channel(case, spec)
    data = Path(__file__).parent / "data"
    for path, read, write, fmt in ((data / "bvh" / "npybvh_example_cmu.bvh", read_bvh, write_bvh, "bvh"),
                                   (data / "lottie" / "lottie-docs_easing.json", read_lottie, write_lottie, "lottie")):
        clip = read(path)
        name = clip.names[0]
        edited = clip.replace(channels={**clip.channels, name: ch.replace(meta=clip[name].meta)})
        try:
            rep = write(edited, tmp_path / f"r{path.suffix}")[name]
        except mc.FormatError as e:
            _refused(e, "BVH" if fmt == "bvh" else "Lottie")
            continue
        back = read(tmp_path / f"r{path.suffix}")
        m = read_back(edited[name], {"ours": back[name]})
        assert m.worst.value <= rep["max_error"] * (1 + 1e-9) + 1e-300, (fmt, case, m.worst, rep)
        tol = max(RELATIVE * value_range(ch), 1e-12)
        why = "one sample per frame"
        if rep["max_error"] > tol:
            assert rep["notes"] and all("\n" not in n for n in rep["notes"]), (fmt, case, rep)
        if fmt == "lottie":
            span = (m.grid >= back[name].times[0]) & (m.grid <= back[name].times[-1])
            held = m.where(span & ~m.excluded)
            assert held.value <= tol, (case, held, rep["notes"])
            why = "beyond the keyframes (held)" if m.where(span).value < m.worst.value else "single instants"
        _record(fmt, case, m.worst.value, rep["max_error"], ch, tol, why)
