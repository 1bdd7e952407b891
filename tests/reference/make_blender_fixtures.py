"""Generate Blender F-curve reference fixtures for motioncurves.

Run (needs the real Blender Python module; CI does not have it and only reads the JSON):

    python3.11 -m venv /tmp/refenv
    /tmp/refenv/bin/pip install bpy==4.5.15 usd-core numpy
    /tmp/refenv/bin/python tests/reference/make_blender_fixtures.py

Produces ``tests/data/reference/blender_fcurves.json``: for every case, the curve in our channel
format (the INPUT as authored in Blender), Blender's resolved handles after ``fcurve.update()``
and ``fcurve.evaluate(t)`` at a few hundred times spanning well before the first key to well
after the last.  See ``tests/reference/README.md`` for the file format and the Blender
behaviours the cases expose.

The script is deterministic (fixed seeds) and can be rerun at will; it overwrites the JSON.
"""

from __future__ import annotations

import json
import math
import sys
import zlib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import check_blender_usd_fixtures as check_fixtures  # noqa: E402  (independent numpy re-evaluation, used for the suggested rtol)

try:
    import bpy
except ImportError:  # pragma: no cover - only for humans running it with the wrong python
    sys.exit("make_blender_fixtures.py needs the bpy module (pip install bpy==4.5.15)")

DEFAULT_RTOL = 2e-5


def suggested_rtol(case):
    """max(DEFAULT_RTOL, 4 x the deviation of an independent float64 re-evaluation), 1 digit."""
    scale = max(case["value_range"], 1e-3)
    dev = max(
        abs(check_fixtures.blender_eval(case, t) - v) / scale
        for t, v in zip(case["times"], case["values"], strict=True)
    )
    r = max(DEFAULT_RTOL, 4 * dev)
    return float(f"{r:.0e}") if float(f"{r:.0e}") >= r else float(f"{r * 1.5:.0e}")


OUT = Path(__file__).resolve().parents[1] / "data" / "reference" / "blender_fcurves.json"

# Blender's defaults for a keyframe created in the UI (keyframe_points.insert); note that
# keyframe_points.add() leaves back/amplitude/period at 0.0, so every case sets them explicitly.
DEFAULT_BACK = 1.70158
DEFAULT_AMPLITUDE = 0.8
DEFAULT_PERIOD = 4.1

HANDLE_TO_OURS = {
    "FREE": "free",
    "ALIGNED": "aligned",
    "VECTOR": "vector",
    "AUTO": "auto",
    "AUTO_CLAMPED": "auto_clamped",
}
OURS_TO_HANDLE = {v: k for k, v in HANDLE_TO_OURS.items()}
INTERP_FROM_OURS = {
    "constant": "CONSTANT",
    "linear": "LINEAR",
    "bezier": "BEZIER",
    "sine": "SINE",
    "quad": "QUAD",
    "cubic": "CUBIC",
    "quart": "QUART",
    "quint": "QUINT",
    "expo": "EXPO",
    "circ": "CIRC",
    "back": "BACK",
    "bounce": "BOUNCE",
    "elastic": "ELASTIC",
}
EASING_FROM_OURS = {"auto": "AUTO", "in": "EASE_IN", "out": "EASE_OUT", "in_out": "EASE_IN_OUT"}
SMOOTHING_FROM_OURS = {"none": "NONE", "continuous_acceleration": "CONT_ACCEL"}
CYCLE_TO_OURS = {"REPEAT": "cycle", "REPEAT_OFFSET": "cycle_offset", "MIRROR": "oscillate"}
EASING_FAMILIES = ["sine", "quad", "cubic", "quart", "quint", "expo", "circ", "back", "bounce", "elastic"]

# Blender treats an evaluation time within 1e-4 frame of a key as exactly at the key
# (BKE_fcurve_bezt_binarysearch_index_ex threshold); random times keep clear of that.
SNAP_GUARD = 2.5e-4


def f32(x: float) -> float:
    """The float32 value Blender stores for x, as a Python float."""
    return float(np.float32(x))


def r9(x: float) -> float:
    """Round to 9 significant digits (enough to round-trip a float32)."""
    if x == 0.0 or not math.isfinite(x):
        return float(x)
    return float(f"{x:.9g}")


def K(
    t,
    v,
    interp="bezier",
    tangent="auto_clamped",
    out=None,
    in_=None,
    easing="auto",
    back=DEFAULT_BACK,
    amplitude=DEFAULT_AMPLITUDE,
    period=DEFAULT_PERIOD,
):
    """A key spec in OUR terms (handles as offsets)."""
    if isinstance(tangent, str):
        tangent = (tangent, tangent)
    return {
        "t": t,
        "v": v,
        "interp": interp,
        "tangent": tuple(tangent),
        "in": in_,
        "out": out,
        "easing": easing,
        "back": back,
        "amplitude": amplitude,
        "period": period,
    }


CASES: list[dict] = []


def case(
    name,
    description,
    keys,
    *,
    extrap="constant",
    smoothing="none",
    cycles=None,
    select_left=False,
    channel_handles="input",
):
    """Register a case.

    cycles: None or dict(before=MODE|None, after=MODE|None, count_before=0, count_after=0)
    with MODE in REPEAT / REPEAT_OFFSET / MIRROR.
    select_left: select the left handles (Blender's ALIGNED rule depends on selection).
    channel_handles: "input" (the channel carries the authored free/aligned handles) or
    "resolved" (it carries Blender's handles after update(), for inputs our format cannot hold).
    """
    assert not any(c["name"] == name for c in CASES), name
    CASES.append(
        dict(
            name=name,
            description=description,
            keys=keys,
            extrap=extrap,
            smoothing=smoothing,
            cycles=cycles,
            select_left=select_left,
            channel_handles=channel_handles,
        )
    )


# ---------------------------------------------------------------------------------------------
# Building the F-curve in Blender
# ---------------------------------------------------------------------------------------------

_ACTION = None


def _new_fcurve():
    global _ACTION
    if _ACTION is None or len(_ACTION.fcurves) > 200:
        _ACTION = bpy.data.actions.new("ref")
    return _ACTION.fcurves.new("location", index=len(_ACTION.fcurves))


def build_fcurve(spec):
    fc = _new_fcurve()
    fc.auto_smoothing = SMOOTHING_FROM_OURS[spec["smoothing"]]
    fc.extrapolation = spec["extrap"].upper()
    keys = spec["keys"]
    kp = fc.keyframe_points
    kp.add(len(keys))
    for i, k in enumerate(keys):
        p = kp[i]
        p.co = (k["t"], k["v"])
        p.interpolation = INTERP_FROM_OURS[k["interp"]]
        p.easing = EASING_FROM_OURS[k["easing"]]
        p.back = k["back"]
        p.amplitude = k["amplitude"]
        p.period = k["period"]
        hl, hr = k["tangent"]
        p.handle_left_type = OURS_TO_HANDLE[hl]
        p.handle_right_type = OURS_TO_HANDLE[hr]
        # Positions: the authored ones for free/aligned sides; a neutral flat one frame handle
        # otherwise (Blender recomputes automatic/vector handles in update()).
        lin = k["in"] if k["in"] is not None else (-1.0, 0.0)
        lout = k["out"] if k["out"] is not None else (1.0, 0.0)
        p.handle_left = (k["t"] + lin[0], k["v"] + lin[1])
        p.handle_right = (k["t"] + lout[0], k["v"] + lout[1])
        p.select_control_point = False
        p.select_left_handle = bool(spec["select_left"])
        p.select_right_handle = False
    cyc = spec["cycles"]
    if cyc is not None:
        m = fc.modifiers.new("CYCLES")
        m.mode_before = cyc.get("before") or "NONE"
        m.mode_after = cyc.get("after") or "NONE"
        m.cycles_before = cyc.get("count_before", 0)
        m.cycles_after = cyc.get("count_after", 0)
    fc.update()  # sorts keys, recalculates automatic handles (and aligned ones)
    return fc


# ---------------------------------------------------------------------------------------------
# Our channel format
# ---------------------------------------------------------------------------------------------


def our_extrap(spec, side):
    base = spec["extrap"]
    cyc = spec["cycles"]
    if cyc is None or not cyc.get(side):
        return base
    mode = CYCLE_TO_OURS[cyc[side]]
    count = cyc.get("count_" + side, 0)
    if count:
        return {"mode": mode, "count": int(count), "beyond": base}
    if base != "constant":
        # forever cycling: `beyond` never shows in the values, but it is the base extrapolation
        # that decides whether automatic end keys are flattened (Blender's fcurve->extend)
        return {"mode": mode, "beyond": base}
    return mode


def our_channel(spec, fc):
    keys = []
    for i, k in enumerate(spec["keys"]):
        p = fc.keyframe_points[i]
        hl, hr = k["tangent"]
        key = {
            "t": r9(p.co[0]),
            "v": r9(p.co[1]),
            "interp": k["interp"],
            "tangent": hl if hl == hr else [hl, hr],
        }
        if spec["channel_handles"] == "resolved":
            hin = (p.handle_left[0], p.handle_left[1])
            hout = (p.handle_right[0], p.handle_right[1])
        else:
            hin = (f32(k["t"] + k["in"][0]), f32(k["v"] + k["in"][1])) if k["in"] is not None else None
            hout = (f32(k["t"] + k["out"][0]), f32(k["v"] + k["out"][1])) if k["out"] is not None else None
        if hl in ("free", "aligned") and hin is not None:
            key["in"] = [r9(hin[0] - p.co[0]), r9(hin[1] - p.co[1])]
        if hr in ("free", "aligned") and hout is not None:
            key["out"] = [r9(hout[0] - p.co[0]), r9(hout[1] - p.co[1])]
        key["easing"] = k["easing"]
        key["back"] = r9(p.back)
        key["amplitude"] = r9(p.amplitude)
        key["period"] = r9(p.period)
        keys.append(key)
    return {
        "keys": keys,
        "weighted": True,
        "auto_smoothing": spec["smoothing"],
        "anti_regression": "contain",
        "pre": our_extrap(spec, "before"),
        "post": our_extrap(spec, "after"),
        "time_unit": "frame",
        "fps": 24,
    }


def resolved(fc):
    out = []
    for p in fc.keyframe_points:  # fetched anew after update()
        t, v = p.co
        out.append(
            {
                "t": r9(t),
                "v": r9(v),
                "in": [r9(p.handle_left[0] - t), r9(p.handle_left[1] - v)],
                "out": [r9(p.handle_right[0] - t), r9(p.handle_right[1] - v)],
                "handle_left_type": p.handle_left_type,
                "handle_right_type": p.handle_right_type,
            }
        )
    return out


# ---------------------------------------------------------------------------------------------
# Sample times
# ---------------------------------------------------------------------------------------------


def sample_times(spec, fc, n_grid=160, n_random=100):
    kt = np.array([p.co[0] for p in fc.keyframe_points], dtype=np.float64)
    t0, t1 = float(kt[0]), float(kt[-1])
    span = max(t1 - t0, 1e-3)
    cyc = spec["cycles"]
    n_before = n_after = 1.5
    if cyc is not None:
        n_before = 2.5 + (cyc.get("count_before", 0) or 0) if cyc.get("before") else 1.5
        n_after = 2.5 + (cyc.get("count_after", 0) or 0) if cyc.get("after") else 1.5
    lo = t0 - n_before * span - 1.0
    hi = t1 + n_after * span + 1.0

    special = set(kt.tolist())
    special.update([lo, hi])
    # key times shifted by whole periods and exact cycle boundaries
    for k in range(1, int(math.ceil(max(n_before, n_after))) + 1):
        for t in kt:
            for tt in (t - k * span, t + k * span):
                if lo <= tt <= hi:
                    special.add(float(tt))
    # segment midpoints
    for a, b in zip(kt[:-1], kt[1:], strict=True):
        special.add(float(0.5 * (a + b)))
        special.add(float(a + 0.25 * (b - a)))
        special.add(float(a + 0.75 * (b - a)))

    images = sorted(special)
    rng = np.random.default_rng(zlib.crc32(spec["name"].encode()))
    cand = list(np.linspace(lo, hi, n_grid)) + list(rng.uniform(lo, hi, n_random))
    # also dense random times inside the key range (where the detail is)
    cand += list(rng.uniform(t0, t1, n_random // 2))
    img = np.array(images)
    times = set(f32(t) for t in images)
    for t in cand:
        t = f32(t)
        if np.min(np.abs(img - t)) < SNAP_GUARD:
            continue
        times.add(t)
    return sorted(times)


# ---------------------------------------------------------------------------------------------
# Cases
# ---------------------------------------------------------------------------------------------


def define_cases():
    # ---- free / vector / aligned ------------------------------------------------------------
    case(
        "free_two_keys_ease",
        "Two free keys with flat handles of 1/3 the interval (ease in-out).",
        [K(0, 0, tangent="free", in_=(-2, 0), out=(2, 0)), K(6, 4, tangent="free", in_=(-2, 0), out=(2, 0))],
    )
    case(
        "free_asymmetric_broken",
        "Free handles of different lengths; broken (non-collinear) tangents at the middle key.",
        [
            K(0, 0, tangent="free", in_=(-1, -1), out=(1.5, 3)),
            K(5, 2, tangent="free", in_=(-3, 1), out=(0.5, -2)),
            K(9, -1, tangent="free", in_=(-1, 0.5), out=(2, 1)),
        ],
    )
    case(
        "free_multi_6keys",
        "Six free keys with irregular handles and spacing.",
        [
            K(0, 1, tangent="free", in_=(-1, 0), out=(1, 2)),
            K(3, 4, tangent="free", in_=(-0.5, -1), out=(1, 0)),
            K(4, 2, tangent="free", in_=(-0.3, 0.5), out=(2, -1)),
            K(10, 0, tangent="free", in_=(-2, 0), out=(0.25, 1)),
            K(11, 3, tangent="free", in_=(-0.5, 0), out=(1, 0)),
            K(16, -2, tangent="free", in_=(-4, 4), out=(1, -1)),
        ],
    )
    case(
        "free_zero_length_handles",
        "INPUT: free handles of zero length (which would make each segment a straight line). "
        "Blender's update() moves every handle whose time is not strictly on its own side of the key "
        "to key time -/+ 0.001 frame (value kept), so the handles become tiny flat handles and the "
        "curve flattens within ~0.001 frame of each key. The channel carries those resolved handles.",
        [
            K(0, 0, tangent="free", in_=(0, 0), out=(0, 0)),
            K(4, 3, tangent="free", in_=(0, 0), out=(0, 0)),
            K(6, 1, tangent="free", in_=(0, 0), out=(0, 0)),
        ],
        channel_handles="resolved",
    )
    case(
        "free_vertical_handle",
        "INPUT: a free out handle with zero time length and a value offset of 2 (vertical start "
        "tangent). Blender's update() moves it to dt = +0.001 frame (value kept): nearly vertical. "
        "The channel carries the resolved handles.",
        [
            K(0, 0, tangent="free", in_=(-1, 0), out=(0, 2)),
            K(4, 3, tangent="free", in_=(-1.5, 0), out=(1, 0)),
        ],
        channel_handles="resolved",
    )
    case(
        "free_overreach_one",
        "Out handle 2.5x the interval: Blender scales it back (keeping its "
        "direction) to the interval length at EVALUATION time (BKE_fcurve_correct_bezpart); the "
        "stored handle is unchanged (see 'resolved').",
        [K(0, 0, tangent="free", in_=(-1, 0), out=(10, 5)), K(4, 2, tangent="free", in_=(-1, 0), out=(1, 0))],
    )
    case(
        "free_overreach_both",
        "Both handles of the segment longer than the interval; each is "
        "scaled back independently to the interval length (Blender = 'contain').",
        [
            K(0, 0, tangent="free", in_=(-1, 0), out=(6, 6)),
            K(3, 1, tangent="free", in_=(-9, 3), out=(1, 0)),
            K(5, 0, tangent="free", in_=(-1, 1), out=(1, 0)),
        ],
    )
    case(
        "free_overlap_within_interval",
        "Each handle 0.9 of the interval (sum 1.8x): no correction (contained handles are never regressive).",
        [
            K(0, 0, tangent="free", in_=(-1, 0), out=(3.6, 0)),
            K(4, 5, tangent="free", in_=(-3.6, 0), out=(1, 0)),
        ],
    )
    case(
        "free_exact_interval_handles",
        "Both handles exactly the interval length (single vertical at mid-segment, limit of contain).",
        [K(0, 0, tangent="free", in_=(-1, 0), out=(4, 0)), K(4, 2, tangent="free", in_=(-4, 0), out=(1, 0))],
    )
    case(
        "free_backwards_handle_clamped",
        "INPUT had the out handle of key 0 at dt=-0.5 and the in "
        "handle of key 1 at dt=+1 (facing backwards). Blender's update() moves such a handle's time "
        "to key time +-0.001 keeping its value; the channel here carries those clamped handles.",
        [
            K(0, 0, tangent="free", in_=(-1, -1), out=(-0.5, 2)),
            K(5, 3, tangent="free", in_=(1, 1), out=(2, 2)),
        ],
        channel_handles="resolved",
    )
    case(
        "vector_all",
        "Vector handles everywhere (1/3 toward the neighbour key; ends mirror).",
        [
            K(0, 0, tangent="vector"),
            K(3, 2, tangent="vector"),
            K(5, -1, tangent="vector"),
            K(9, 1, tangent="vector"),
        ],
    )
    case(
        "vector_linear_extrap",
        "Vector handles with linear extrapolation (end slope = straight line to the neighbour).",
        [K(0, 0, tangent="vector"), K(3, 2, tangent="vector"), K(7, 1, tangent="vector")],
        extrap="linear",
    )
    case(
        "aligned_unselected_right_wins",
        "Both handles ALIGNED and authored non-collinear, keys "
        "unselected: Blender rotates the LEFT handle to be collinear with the right one, keeping "
        "the left handle's length.",
        [
            K(0, 0, tangent="aligned", in_=(-1, -1), out=(2, 0)),
            K(5, 3, tangent="aligned", in_=(-1, -2), out=(2, 2)),
            K(8, 1, tangent="aligned", in_=(-1, 1), out=(1, 0)),
        ],
    )
    case(
        "aligned_left_selected_left_wins",
        "Same keys as aligned_unselected_right_wins but with the "
        "left handles selected: Blender then rotates the RIGHT handle instead (keeps its length).",
        [
            K(0, 0, tangent="aligned", in_=(-1, -1), out=(2, 0)),
            K(5, 3, tangent="aligned", in_=(-1, -2), out=(2, 2)),
            K(8, 1, tangent="aligned", in_=(-1, 1), out=(1, 0)),
        ],
        select_left=True,
    )
    case(
        "aligned_collinear",
        "Aligned handles authored collinear (unchanged by Blender), unequal lengths.",
        [
            K(0, 0, tangent="aligned", in_=(-1, -0.5), out=(2, 1)),
            K(5, 3, tangent="aligned", in_=(-2, 0), out=(0.5, 0)),
            K(8, 0, tangent="aligned", in_=(-1, 1), out=(1, -1)),
        ],
    )
    case(
        "aligned_one_side_free",
        "Left handle ALIGNED, right FREE (and vice versa): Blender does not "
        "align anything unless both sides are ALIGNED.",
        [
            K(0, 0, tangent=("aligned", "free"), in_=(-1, -1), out=(2, 0)),
            K(5, 3, tangent=("free", "aligned"), in_=(-1, -2), out=(2, 2)),
        ],
    )

    # ---- automatic handles ------------------------------------------------------------------
    rng = np.random.default_rng(1234)
    many = [
        (
            float(i * 3 + (0.7 if i % 3 == 1 else 0)),
            float(round(4 * math.sin(i * 0.8) + rng.normal(0, 0.7), 3)),
        )
        for i in range(12)
    ]
    datasets = {
        "spike": ("an isolated spike", [(0, 0), (5, 0), (6, 10), (7, 0), (12, 0)]),
        "step": ("a step between two holds", [(0, 0), (10, 0), (11, 5), (20, 5)]),
        "plateau": ("a plateau of three equal values", [(0, 0), (5, 3), (10, 3), (15, 3), (20, 0)]),
        "overshoot": (
            "zig-zag data where smooth handles overshoot",
            [(0, 0), (4, 5), (8, 4), (12, 9), (16, 2)],
        ),
        "nonuniform": ("strongly non-uniform spacing", [(0, 0), (1, 2), (9, 3), (10, -1), (30, 4)]),
        "tiny": ("tiny spacing (0.05 frame)", [(0, 0), (0.05, 1), (0.1, 0.5), (1, 2)]),
        "large": ("large frame numbers (1e5)", [(100000, 0), (100010, 5), (100040, 2)]),
        "two": ("two keys", [(0, 0), (10, 5)]),
        "three": ("three keys", [(0, 0), (5, 8), (20, 2)]),
        "many": ("12 keys (noisy sine)", many),
    }
    for dname, (ddesc, pts) in datasets.items():
        for tang in ("auto", "auto_clamped"):
            for sm in ("none", "continuous_acceleration"):
                sm_short = "none" if sm == "none" else "contaccel"
                case(
                    f"{tang}_{sm_short}_{dname}",
                    f"{tang} handles, auto_smoothing={sm}, {ddesc}; constant extrapolation (Blender "
                    f"flattens both handles of auto end keys when extrapolation is constant).",
                    [K(t, v, tangent=tang) for t, v in pts],
                    smoothing=sm,
                )
    for dname, tang, sm in (
        ("overshoot", "auto_clamped", "none"),
        ("overshoot", "auto", "continuous_acceleration"),
        ("three", "auto", "none"),
        ("three", "auto_clamped", "continuous_acceleration"),
        ("two", "auto", "none"),
    ):
        ddesc, pts = datasets[dname]
        sm_short = "none" if sm == "none" else "contaccel"
        case(
            f"{tang}_{sm_short}_{dname}_linear_extrap",
            f"{tang}, auto_smoothing={sm}, {ddesc}, LINEAR extrapolation: end keys are not flattened; "
            f"extrapolation follows the outer handle of the end key.",
            [K(t, v, tangent=tang) for t, v in pts],
            smoothing=sm,
            extrap="linear",
        )

    # ---- mixed handle types -----------------------------------------------------------------
    case(
        "mixed_vector_auto",
        "Per-side handle types [vector, auto] and [auto, vector].",
        [
            K(0, 0, tangent="auto"),
            K(4, 3, tangent=("vector", "auto")),
            K(7, 1, tangent=("auto", "vector")),
            K(12, 4, tangent="auto"),
        ],
    )
    case(
        "mixed_vector_auto_clamped_end",
        "First key [vector, auto_clamped] with constant extrapolation: "
        "not both sides automatic, so Blender does not flatten it.",
        [
            K(0, 0, tangent=("vector", "auto_clamped")),
            K(4, 3, tangent="auto_clamped"),
            K(8, 1, tangent="auto_clamped"),
        ],
    )
    case(
        "mixed_free_auto_clamped",
        "Per-side [free, auto_clamped] and [auto_clamped, free].",
        [
            K(0, 0, tangent="auto_clamped"),
            K(4, 3, tangent=("free", "auto_clamped"), in_=(-1, -2)),
            K(8, 1, tangent=("auto_clamped", "free"), out=(1, 3)),
            K(12, 2, tangent="auto_clamped"),
        ],
    )
    for sm in ("none", "continuous_acceleration"):
        sm_short = "none" if sm == "none" else "contaccel"
        case(
            f"auto_next_to_free_{sm_short}",
            f"Auto keys next to a free key, auto_smoothing={sm}.",
            [
                K(0, 0, tangent="free", in_=(-1, 0), out=(1, 4)),
                K(5, 3, tangent="auto"),
                K(8, 1, tangent="auto"),
                K(12, 2, tangent="auto"),
            ],
            smoothing=sm,
            extrap="linear",
        )
        case(
            f"auto_next_to_aligned_{sm_short}",
            f"Auto clamped keys next to an aligned key, auto_smoothing={sm}.",
            [
                K(0, 0, tangent="auto_clamped"),
                K(4, 2, tangent="aligned", in_=(-1, -1), out=(1.5, 1.5)),
                K(8, 5, tangent="auto_clamped"),
                K(10, 1, tangent="auto_clamped"),
            ],
            smoothing=sm,
        )
        case(
            f"auto_next_to_vector_{sm_short}",
            f"Auto keys next to vector keys, auto_smoothing={sm}.",
            [
                K(0, 0, tangent="auto"),
                K(3, 4, tangent="vector"),
                K(6, 1, tangent="auto"),
                K(9, 3, tangent="auto"),
                K(11, 0, tangent="vector"),
            ],
            smoothing=sm,
        )

    # ---- extrapolation x end-key interpolation ---------------------------------------------
    for ex in ("constant", "linear"):
        for fi in ("constant", "linear", "bezier"):
            for li in ("constant", "linear", "bezier"):
                case(
                    f"extrap_{ex}_first_{fi}_last_{li}",
                    f"{ex} extrapolation; first key interp {fi}, middle key bezier, LAST key interp {li} "
                    f"(Blender uses the last key's own interpolation for post-extrapolation: constant -> "
                    f"flat, linear -> slope of the line from the previous key, otherwise the slope of the "
                    f"last key's OUT handle; pre-extrapolation likewise with the first key's interp and "
                    f"its IN handle). Broken free tangents so in/out slopes differ.",
                    [
                        K(0, 0, interp=fi, tangent="free", in_=(-1, -2), out=(1, 0.5)),
                        K(4, 2, interp="bezier", tangent="free", in_=(-1, 1), out=(1, -1)),
                        K(8, 1, interp=li, tangent="free", in_=(-1, 1), out=(1, 0.25)),
                    ],
                    extrap=ex,
                )
    case(
        "extrap_linear_last_sine",
        "Linear extrapolation where the last key has an easing interp (sine): "
        "Blender extrapolates along the last key's out handle, as for bezier.",
        [
            K(0, 0, interp="sine", tangent="free", in_=(-1, -1), out=(1, 0)),
            K(4, 2, interp="sine", tangent="free", in_=(-1, 0), out=(1, 0.5)),
        ],
        extrap="linear",
    )
    case(
        "extrap_linear_zero_handle",
        "Linear extrapolation, bezier end keys whose OUTER handles were authored with zero time "
        "length and a value offset (in = [0, -1] on the first key, out = [0, 0.5] on the last). "
        "Blender's update() moves them to dt = -/+0.001 frame, so the extrapolation slopes become "
        "1000 and 500. The channel carries the resolved handles.",
        [
            K(0, 0, tangent="free", in_=(0, -1), out=(1, 1)),
            K(4, 2, tangent="free", in_=(-1, 0), out=(0, 0.5)),
        ],
        extrap="linear",
        channel_handles="resolved",
    )
    case(
        "single_key_linear",
        "A single key with linear extrapolation (flat: constant value everywhere).",
        [K(2, 1.5, tangent="auto_clamped")],
        extrap="linear",
    )

    # ---- interpolation ----------------------------------------------------------------------
    case(
        "constant_interp",
        "Constant interpolation on every key (steps; value of the key that starts "
        "the segment, right-continuous).",
        [
            K(0, 0, interp="constant"),
            K(2, 3, interp="constant"),
            K(5, -1, interp="constant"),
            K(6, 2, interp="constant"),
        ],
    )
    case(
        "linear_interp",
        "Linear interpolation on every key, linear extrapolation.",
        [
            K(0, 0, interp="linear"),
            K(2, 3, interp="linear"),
            K(5, -1, interp="linear"),
            K(6, 2, interp="linear"),
        ],
        extrap="linear",
    )
    case(
        "mixed_interp",
        "A different interpolation per segment: constant, linear, bezier, sine, bounce.",
        [
            K(0, 0, interp="constant"),
            K(2, 3, interp="linear"),
            K(5, -1, interp="bezier"),
            K(7, 2, interp="sine", easing="in_out"),
            K(10, 0, interp="bounce"),
            K(14, 3),
        ],
    )

    # ---- cycles -------------------------------------------------------------------------------
    cyc_keys = [K(0, 0), K(3, 2), K(5, 1), K(8, 3)]
    for m in ("REPEAT", "REPEAT_OFFSET", "MIRROR"):
        for ex in ("constant", "linear"):
            case(
                f"cycles_{m.lower()}_both_{ex}",
                f"Cycles modifier {m} before and after, no count, base extrapolation {ex}; auto clamped keys"
                + (
                    " (cycle-aware handles: the end keys see the shifted neighbours)"
                    if m != "MIRROR"
                    else " (MIRROR does not make Blender's handles cycle-aware)"
                )
                + ".",
                cyc_keys,
                extrap=ex,
                cycles=dict(before=m, after=m),
            )
            case(
                f"cycles_{m.lower()}_counts_{ex}",
                f"Cycles {m} with cycles_before=1, cycles_after=2 and base extrapolation {ex}: beyond the "
                f"counted cycles Blender evaluates the ORIGINAL curve's {ex} extrapolation from the real "
                f"end key (discontinuous with the last cycle).",
                cyc_keys,
                extrap=ex,
                cycles=dict(before=m, after=m, count_before=1, count_after=2),
            )
    case(
        "cycles_repeat_before_only_linear",
        "REPEAT before, NONE after (after uses base linear extrapolation).",
        [K(0, 0), K(2, 3), K(6, 1)],
        extrap="linear",
        cycles=dict(before="REPEAT", after=None),
    )
    case(
        "cycles_offset_after_only_constant",
        "NONE before (base constant), REPEAT_OFFSET after.",
        [K(0, 0), K(2, 3), K(6, 1)],
        extrap="constant",
        cycles=dict(before=None, after="REPEAT_OFFSET"),
    )
    case(
        "cycles_mirror_before_offset_after",
        "MIRROR before, REPEAT_OFFSET after, base linear.",
        [K(0, 0), K(2, 3), K(6, 1)],
        extrap="linear",
        cycles=dict(before="MIRROR", after="REPEAT_OFFSET"),
    )
    case(
        "cycles_boundary_linear_jump",
        "REPEAT of a linear ramp whose last value differs from the first: "
        "exposes the value AT exact cycle boundaries. Blender: at t = last + k*P the value is the LAST key's "
        "(end of the previous cycle, left-continuous); at t = first - k*P it is the FIRST key's.",
        [K(0, 0, interp="linear"), K(2, 1, interp="linear"), K(4, 3, interp="linear")],
        extrap="constant",
        cycles=dict(before="REPEAT", after="REPEAT"),
    )
    case(
        "cycles_offset_boundary_linear",
        "REPEAT_OFFSET of a linear ramp (continuous at boundaries).",
        [K(0, 0, interp="linear"), K(2, 1, interp="linear"), K(4, 3, interp="linear")],
        extrap="constant",
        cycles=dict(before="REPEAT_OFFSET", after="REPEAT_OFFSET"),
    )
    case(
        "cycles_mirror_boundary_linear",
        "MIRROR of a linear ramp.",
        [K(0, 0, interp="linear"), K(2, 1, interp="linear"), K(4, 3, interp="linear")],
        extrap="constant",
        cycles=dict(before="MIRROR", after="MIRROR"),
    )
    case(
        "cycles_constant_interp_jump",
        "REPEAT of constant-interpolated keys.",
        [K(0, 0, interp="constant"), K(1, 2, interp="constant"), K(3, 1, interp="constant")],
        extrap="constant",
        cycles=dict(before="REPEAT", after="REPEAT"),
    )
    for m in ("REPEAT", "REPEAT_OFFSET"):
        for tang in ("auto", "auto_clamped"):
            for sm in ("none", "continuous_acceleration"):
                sm_short = "none" if sm == "none" else "contaccel"
                case(
                    f"cyclic_aware_{m.lower()}_{tang}_{sm_short}",
                    f"Cycle-aware automatic handles: {m} both sides, no count, {tang} end keys, "
                    f"auto_smoothing={sm}; first and last values differ so the cycle-shifted neighbours "
                    f"matter.",
                    [
                        K(0, 1, tangent=tang),
                        K(2, 4, tangent=tang),
                        K(5, 0, tangent=tang),
                        K(7, 2, tangent=tang),
                    ],
                    smoothing=sm,
                    cycles=dict(before=m, after=m),
                )
    case(
        "cyclic_not_aware_count",
        "REPEAT both sides with cycles_after=1: not 'cyclic' for Blender's handle "
        "calculation (counts break it), so the end keys are flattened by constant extrapolation.",
        [K(0, 1, tangent="auto"), K(2, 4, tangent="auto"), K(5, 0, tangent="auto"), K(7, 2, tangent="auto")],
        cycles=dict(before="REPEAT", after="REPEAT", count_after=1),
    )
    case(
        "cycles_free_handles",
        "REPEAT_OFFSET after / REPEAT before over free bezier keys.",
        [
            K(0, 0, tangent="free", in_=(-1, -1), out=(1, 2)),
            K(3, 2, tangent="free", in_=(-1, 0), out=(1, 0)),
            K(6, 1, tangent="free", in_=(-1, 1), out=(1, -1)),
        ],
        cycles=dict(before="REPEAT", after="REPEAT_OFFSET"),
    )

    # ---- easing -------------------------------------------------------------------------------
    for fam in EASING_FAMILIES:
        for e in ("auto", "in", "out", "in_out"):
            case(
                f"easing_{fam}_{e}",
                f"{fam} interpolation, easing {e}, default back/amplitude/period (1.70158/0.8/4.1); a rising "
                f"then a falling segment of different durations.",
                [K(0, 0, interp=fam, easing=e), K(10, 5, interp=fam, easing=e), K(16, 1)],
            )
    for b in (0.0, 4.0):
        for e in ("in", "out", "in_out"):
            case(
                f"easing_back_{e}_back{int(b)}",
                f"back easing {e} with back={b}.",
                [
                    K(0, 0, interp="back", easing=e, back=b),
                    K(10, 5, interp="back", easing=e, back=b),
                    K(16, 1),
                ],
            )
    for amp, what in (
        (0.0, "0 (Blender: no oscillation... except the blend near the end)"),
        (8.0, "8 > |change|=5 (uses the asin phase branch)"),
        (1.5, "1.5 < |change|=5 (blend branch)"),
    ):
        for e in ("in", "out", "in_out"):
            case(
                f"easing_elastic_{e}_amp{str(amp).replace('.', 'p')}",
                f"elastic easing {e}, amplitude {what}.",
                [
                    K(0, 0, interp="elastic", easing=e, amplitude=amp),
                    K(10, 5, interp="elastic", easing=e, amplitude=amp),
                    K(16, 1),
                ],
            )
    for per in (0.0, 20.0):
        for e in ("in", "out", "in_out"):
            case(
                f"easing_elastic_{e}_period{int(per)}",
                f"elastic easing {e}, period {per} frames"
                + (" (0 means 0.3 x segment duration)" if per == 0 else "")
                + ".",
                [
                    K(0, 0, interp="elastic", easing=e, period=per),
                    K(10, 5, interp="elastic", easing=e, period=per),
                    K(16, 1),
                ],
            )


def main():
    define_cases()
    out_cases = []
    for spec in CASES:
        fc = build_fcurve(spec)
        channel = our_channel(spec, fc)
        res = resolved(fc)
        times = sample_times(spec, fc)
        values = [float(fc.evaluate(t)) for t in times]
        vals = [r9(v) for v in values]
        cyc = spec["cycles"]
        out_cases.append(
            {
                "name": spec["name"],
                "description": spec["description"],
                "blender": {
                    "extrapolation": fc.extrapolation,
                    "auto_smoothing": fc.auto_smoothing,
                    "cycles": None
                    if cyc is None
                    else {
                        "mode_before": fc.modifiers[0].mode_before,
                        "mode_after": fc.modifiers[0].mode_after,
                        "cycles_before": fc.modifiers[0].cycles_before,
                        "cycles_after": fc.modifiers[0].cycles_after,
                    },
                    "left_handles_selected": spec["select_left"],
                },
                "channel": channel,
                "resolved": res,
                "times": [r9(t) for t in times],
                "values": vals,
                "value_range": r9(max(values) - min(values)),
            }
        )
        out_cases[-1]["rtol"] = suggested_rtol(out_cases[-1])
    doc = {
        "generator": "tests/reference/make_blender_fixtures.py",
        "blender_version": bpy.app.version_string,
        "blender_build_hash": bpy.app.build_hash.decode()
        if isinstance(bpy.app.build_hash, bytes)
        else str(bpy.app.build_hash),
        "precision": "Blender evaluates in float32; times, key data and values are float32 values "
        "rounded to 9 significant digits. Compare with a tolerance relative to value_range: each "
        "case's rtol.",
        "time_unit": "frame",
        "fps": 24,
        "cases": out_cases,
    }
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(doc, indent=None, separators=(",", ":")) + "\n")
    print(f"wrote {OUT} with {len(out_cases)} cases, {OUT.stat().st_size / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
