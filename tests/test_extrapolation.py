"""Extrapolation: the data model, and the seam rules of Blender, Maya and USD at repetition boundaries."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.extrapolation import (
    SEAM_FAR,
    SEAM_NEAR,
    SEAM_START,
    Extrapolation,
    repetition_index,
    seam_note,
    seams_agree,
)


def ramp(mode: str, seam: str, **extra: Any) -> mc.Curve:
    """0 at frame 0 to 5 at frame 10, linear: a cycle of it jumps at every boundary."""
    side = Extrapolation(mode, seam=seam, **extra)
    return mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(10, 5.0, interp="linear")], pre=side, post=side)


SEAM_TIMES = np.array([-20.0, -10.0, 0.0, 10.0, 20.0, 30.0])


@pytest.mark.parametrize("seam, expected", [
    ("near", [0, 0, 0, 5, 5, 5]),  # Blender: the repetition nearer the keys
    ("far", [5, 5, 0, 5, 0, 0]),  # Maya: the farther one; the keys keep their ends
    # USD Ts (pxr.Ts 26.11, loopReset, evaluated on this spline): every repetition owns its start
    ("start", [0, 0, 0, 0, 0, 0]),
])
def test_cycle_seam_values(seam: str, expected: list[float]) -> None:
    c = ramp("cycle", seam)
    np.testing.assert_array_equal(c(SEAM_TIMES), expected)
    # off the seams every rule is the same curve
    off = SEAM_TIMES + 2.5
    np.testing.assert_array_equal(c(off), ramp("cycle", "near")(off))
    np.testing.assert_allclose(c(SEAM_TIMES - 1e-9), [5, 5, 5, 5, 5, 5], atol=1e-8)


def test_offset_and_oscillating_cycles_are_continuous_under_every_rule() -> None:
    t = np.linspace(-35, 45, 321)
    for mode in ("cycle_offset", "oscillate"):
        ref = ramp(mode, "near")(t)
        for seam in ("far", "start"):
            np.testing.assert_array_equal(ramp(mode, seam)(t), ref)


def test_repetition_index_rules() -> None:
    q = np.array([0.0, 0.5, 1.0, 1.5, 2.0])
    period = 1.0
    np.testing.assert_array_equal(repetition_index(q, period, SEAM_NEAR, True), [0, 1, 1, 2, 2])
    np.testing.assert_array_equal(repetition_index(q, period, SEAM_FAR, True), [0, 1, 2, 2, 3])
    np.testing.assert_array_equal(repetition_index(q, period, SEAM_START, True), [1, 1, 2, 2, 3])
    pre = q[1:]  # before the keys a time is strictly before the first key
    np.testing.assert_array_equal(repetition_index(pre, period, SEAM_NEAR, False), [1, 1, 2, 2])
    np.testing.assert_array_equal(repetition_index(pre, period, SEAM_START, False), [1, 1, 2, 2])
    np.testing.assert_array_equal(repetition_index(pre, period, SEAM_FAR, False), [1, 2, 2, 3])


def test_counted_cycles_and_the_beyond_rule_meet_the_seam() -> None:
    # post: 2 repetitions, then constant from the original end key (5)
    c = {s: ramp("cycle", s, count=2) for s in ("near", "far", "start")}
    t = np.array([10.0, 20.0, 30.0, 40.0])
    np.testing.assert_array_equal(c["near"](t), [5, 5, 5, 5])
    np.testing.assert_array_equal(c["far"](t), [5, 0, 5, 5])  # 30 is past the second repetition
    np.testing.assert_array_equal(c["start"](t), [0, 0, 5, 5])


def test_start_reflects_onto_the_left_limit_of_the_last_key() -> None:
    """A reflected repetition that owns its start begins with the curve's left limit at the last
    key (Ts: a held last segment's value, a dual-valued last key's v_in)."""
    keys = [mc.Key(0, 0.0, interp="linear"), mc.Key(4, 2.0, interp="constant"), mc.Key(10, 5.0)]
    for seam, expected in (("near", [5, 5, 0, 5]), ("start", [2, 2, 0, 2])):
        side = Extrapolation("oscillate", seam=seam)
        c = mc.Curve(keys, pre=side, post=side)
        # (pxr.Ts 26.11 gives 2, 2, 0, 2 at these times for this spline under loopOscillate)
        np.testing.assert_array_equal(c(np.array([-10.0, 10.0, 20.0, 30.0])), expected)


def test_kernels_follow_the_seams() -> None:
    from motioncurves.piecewise import evaluate

    clip = mc.Clip({f"c.{s}": ramp("cycle", s) for s in ("near", "far", "start")}
                   | {f"o.{s}": mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(4, 2.0, interp="constant"),
                                          mc.Key(10, 5.0)], pre=Extrapolation("oscillate", seam=s),
                                         post=Extrapolation("oscillate", seam=s)) for s in ("near", "far", "start")})
    t = np.concatenate([SEAM_TIMES, SEAM_TIMES[::-1], np.linspace(-40, 50, 97)])
    for d in (0, 1, 2):
        np.testing.assert_array_equal(evaluate(clip.table, t, d, fast=True), evaluate(clip.table, t, d, fast=False))


def test_validation() -> None:
    with pytest.raises(ValueError, match="unknown seam"):
        Extrapolation("cycle", seam="later")
    with pytest.raises(ValueError, match="only applies to cycling"):
        Extrapolation("constant", seam="far")
    assert seams_agree("pre", "near", "start") and not seams_agree("post", "near", "start")
    assert not seams_agree("pre", "near", "far")


def test_the_file_format_keeps_the_seam(tmp_path: Path) -> None:
    clip = mc.Clip({"a.x": ramp("cycle", "far")})
    mc.save(clip, tmp_path / "a.json")
    text = (tmp_path / "a.json").read_text()
    assert '"seam": "far"' in text
    again = mc.load(tmp_path / "a.json")
    assert again["a.x"].post.seam == "far"
    np.testing.assert_array_equal(again["a.x"](SEAM_TIMES), clip["a.x"](SEAM_TIMES))
    assert '"seam"' not in mc.format.dumps(mc.Clip({"a.x": ramp("cycle", "near")}))  # the default is not written


@pytest.mark.parametrize("side, message", [
    ({"mode": "linear", "seam": "far"}, "only applies to cycling modes"),
    ({"mode": "cycle", "seam": "later"}, "seam"),
    ({"mode": "cycle", "seam": 1}, "seam"),
])
def test_bad_seams_name_the_field(tmp_path: Path, side: dict[str, Any], message: str) -> None:
    import json

    p = tmp_path / "bad.json"
    p.write_text(json.dumps({"motioncurves": 1, "channels": {"a.x": {"keys": [{"t": 0, "v": 0}, {"t": 1, "v": 1}],
                                                                       "post": side}}}))
    with pytest.raises(mc.FormatError) as e:
        mc.load(p)
    msg = str(e.value)
    assert "bad.json" in msg and "a.x" in msg and "post.seam" in msg and message in msg


def animx_infinity(times: np.ndarray, keys: list[tuple[float, float]], pre: str, post: str) -> np.ndarray:
    """An independent re-statement of how Autodesk's AnimX maps a time outside the keys: the distance
    past the end in periods split into whole cycles and a remainder (modf); cycle and
    cycleRelative restart from the first key (post) or count back from the last (pre), oscillate
    alternates; cycleRelative adds the value change per whole cycle, plus one."""
    kt = np.array([k[0] for k in keys])
    kv = np.array([k[1] for k in keys])
    t0, t1 = kt[0], kt[-1]
    rng = t1 - t0

    def plain(t: float) -> float:
        return float(np.interp(t, kt, kv))

    out = []
    for t in times:
        if not (t < t0 or t > t1):
            out.append(plain(t))
            continue
        is_pre = t < t0
        ratio = ((t - t1) if not is_pre else (t - t0)) / rng
        frac, whole = math.modf(ratio)
        remainder, cycles = abs(frac), abs(whole) + 1
        ft = rng * remainder
        mode = pre if is_pre else post
        if mode == "oscillate":
            odd = math.modf(cycles / 2)[0] != 0
            if is_pre:
                ft = t0 + ft if odd else t1 - ft
            else:
                ft = t1 - ft if odd else t0 + ft
        else:
            ft = (t1 - ft) if is_pre else (t0 + ft)
        v = plain(ft)
        if mode == "cycleRelative":
            v += (-cycles if is_pre else cycles) * (kv[-1] - kv[0])
        out.append(v)
    return np.array(out)


@pytest.mark.parametrize("maya, ours", [("cycle", "cycle"), ("cycleRelative", "cycle_offset"),
                                         ("oscillate", "oscillate")])
def test_maya_infinity_is_read_with_the_far_seam(tmp_path: Path, maya: str, ours: str) -> None:
    from motioncurves.io.maya import read_maya, write_maya

    keys = [(0.0, 0.0), (6.0, 1.5), (10.0, 5.0)]
    lines = ["animVersion 1.1;", "mayaVersion 2024;", "timeUnit film;", "linearUnit cm;", "angularUnit deg;",
             "startTime 0;", "endTime 10;", "anim translate.translateX translateX cube 0 0 0;", "animData {",
             "  input time;", "  output linear;", "  weighted 0;", f"  preInfinity {maya};",
             f"  postInfinity {maya};", "  keys {"]
    lines += [f"    {t:g} {v:g} linear linear 1 1 0;" for t, v in keys]
    lines += ["  }", "}"]
    (tmp_path / "c.anim").write_text("\n".join(lines) + "\n")
    clip = read_maya(tmp_path / "c.anim")
    ch = clip[clip.names[0]]
    assert ch.pre == Extrapolation(ours, seam="far") and ch.post == Extrapolation(ours, seam="far")
    t = np.concatenate([10.0 * np.arange(-4, 5), np.linspace(-40, 50, 361)])
    np.testing.assert_allclose(ch(t), animx_infinity(t, keys, maya, maya), rtol=0, atol=1e-12)
    # written back as Maya infinity without a note; another seam is noted
    assert write_maya(clip, tmp_path / "back.ma")[clip.names[0]]["notes"] == []
    near = clip.replace(channels={clip.names[0]: ch.replace(pre=Extrapolation(ours), post=Extrapolation(ours))})
    notes = write_maya(near, tmp_path / "near.ma")[clip.names[0]]["notes"]
    assert (ours == "cycle") == any("seam" in n for n in notes)  # only a jumping cycle changes


def test_writers_note_a_seam_they_cannot_hold() -> None:
    assert seam_note(ramp("cycle", "start"), "start", "USD") is None
    assert "seam 'start'" in (seam_note(ramp("cycle", "near"), "start", "USD") or "")
    assert seam_note(ramp("cycle_offset", "near"), "start", "USD") is None  # no jump, nothing changes
    assert "Blender" in (seam_note(ramp("cycle", "far"), "near", "Blender") or "")
