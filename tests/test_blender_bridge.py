"""Blender bridge: the pure mapping on committed fixtures made with bpy 4.5.15
(tests/reference/make_blender_bridge_fixtures.py), and the bpy round trip where bpy installs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import blender

DATA = json.loads((Path(__file__).parent / "data" / "blender" / "bridge_actions.json").read_text())
CASES = DATA["cases"]


KEYED = [c for c in CASES if not c.get("baked")]
BAKED = [c for c in CASES if c.get("baked")]


@pytest.mark.parametrize("case", KEYED, ids=lambda c: c["name"])
def test_fcurve_mapping_evaluates_as_blender(case: dict) -> None:
    clip = blender.clip_from_fcurves({case["channel_name"]: case["fcurve"]}, fps=DATA["fps"])
    got = np.asarray(clip[case["channel_name"]](np.asarray(case["times"])))
    ref = np.asarray(case["values"])
    scale = max(float(np.ptp(ref)), 1e-3)
    assert np.max(np.abs(got - ref)) / scale < 5e-5  # Blender evaluates in float32


@pytest.mark.parametrize("case", CASES, ids=lambda c: c["name"])
def test_mapping_round_trip_is_lossless(case: dict) -> None:
    clip = blender.clip_from_fcurves({"c": case["fcurve"]})
    data, _ = blender.channel_to_fcurve(clip["c"], "c")
    again = blender.clip_from_fcurves({"c": data})
    a, b = again["c"], clip["c"]
    assert [(k.t, k.v, k.interp, k.tangent, k.easing) for k in a.keys] == \
        [(k.t, k.v, k.interp, k.tangent, k.easing) for k in b.keys]
    assert (a.pre, a.post, a.auto_smoothing, a.weighted) == (b.pre, b.post, b.auto_smoothing, b.weighted)
    t = np.asarray(case["times"])
    # aligned handles authored in float32 are re-aligned once: equal to rounding
    assert np.max(np.abs(a(t) - b(t))) <= 1e-9 * max(1.0, float(np.ptp(b(t))))


@pytest.mark.parametrize("case", BAKED, ids=lambda c: c["name"])
def test_modifiers_are_baked_as_blender_evaluates_them(case: dict) -> None:
    clip = blender.clip_from_fcurves({case["channel_name"]: case["fcurve"]}, fps=DATA["fps"])
    ch = clip[case["channel_name"]]
    mods = case["fcurve"]["modifiers"]
    assert ch.meta == {"blender": {"baked_modifiers": mods, "frame_range": [0.0, 24.0]}}
    assert [k.t for k in ch.keys] == [float(f) for f in range(0, 25)]
    t, ref = np.asarray(case["times"]), np.asarray(case["values"])
    inside = (t >= 0) & (t <= 24)
    at_frames = inside & (t == np.round(t))
    got = np.asarray(ch(t))
    assert np.array_equal(got[at_frames], ref[at_frames]), "exactly Blender's values at every frame"
    if mods == ["STEPPED"]:
        assert np.array_equal(got[inside], ref[inside]), "a stepped curve holds between frames, as in Blender"


def test_enum_tables_are_inverse() -> None:
    for table, inverse in ((blender.HANDLE_TO_OURS, blender.HANDLE_FROM_OURS),
                           (blender.INTERP_TO_OURS, blender.INTERP_FROM_OURS),
                           (blender.EASING_TO_OURS, blender.EASING_FROM_OURS),
                           (blender.CYCLE_TO_OURS, blender.CYCLE_FROM_OURS)):
        assert {v: k for k, v in table.items()} == inverse


def test_what_blender_cannot_hold_is_refused() -> None:
    k = [mc.Key(0, 0), mc.Key(10, 1)]
    with pytest.raises(mc.FormatError, match="one extrapolation"):
        blender.channel_to_fcurve(mc.Curve(k, pre="linear", post="constant"), "c")
    with pytest.raises(mc.FormatError, match="dual-valued"):
        blender.channel_to_fcurve(mc.Curve([mc.Key(0, 0), mc.Key(10, 1, v_in=2)]), "c")
    with pytest.raises(mc.FormatError, match="merges"):
        blender.channel_to_fcurve(mc.Curve([mc.Key(0, 0), mc.Key(0.005, 1)]), "c")
    with pytest.raises(mc.FormatError, match="slope"):
        blender.channel_to_fcurve(mc.Curve(k, pre=mc.Extrapolation("linear", slope=3.0),
                                           post=mc.Extrapolation("linear", slope=3.0)), "c")
    with pytest.raises(mc.FormatError, match="step_next"):
        blender.channel_to_fcurve(mc.Curve([mc.Key(0, 0, interp="step_next"), mc.Key(10, 1)]), "c")


def test_layered_fixture_names_carry_the_slot() -> None:
    names = [c["channel_name"] for c in CASES if c["action"] == "layered"]
    assert names and all("/" in n for n in names)


def test_with_bpy_round_trip() -> None:
    bpy = pytest.importorskip("bpy")
    clip = blender.clip_from_fcurves({c["channel_name"].replace("/", "_"): c["fcurve"] for c in CASES
                                      if c["action"] == "legacy"})
    action, _ = blender.clip_to_action(clip, bpy.data.actions.new("rt"))
    back = blender.action_to_clip(action, fps=24)
    for name in clip.names:
        t = np.linspace(-30, 60, 181)
        assert np.max(np.abs(back[name](t) - clip[name](t))) < 1e-4
