"""The per-channel ``describe_clip`` that ``motioncurves info`` used up to 2026-12 (src/motioncurves/cli.py,
commit af3eac3), kept verbatim as the reference for :func:`motioncurves.analysis.describe_clip`, which
computes the same facts for every channel at once (tests/test_describe.py compares the two;
benchmarks/bench_load.py times them side by side).

It loops over channels in Python and asks each channel's engine segments for its value range
(extrema found twice), continuity and overshoots one call at a time.
"""

from __future__ import annotations

from typing import Any


def describe_clip(clip: Any) -> dict[str, Any]:
    """The facts ``info`` prints: per channel keys, ranges, continuity, overshoot."""
    from motioncurves.analysis import continuity_name, overshoots
    from motioncurves.curve import Curve
    from motioncurves.format import extrapolation_to_json
    from motioncurves.quaternion import QuaternionCurve

    chans: dict[str, Any] = {}
    for name, ch in clip.channels.items():
        if isinstance(ch, QuaternionCurve):
            chans[name] = {"kind": "quaternion", "keys": len(ch.keys),
                           "time_range": [ch.keys[0].t, ch.keys[-1].t]}
            continue
        pw = ch.piecewise
        d: dict[str, Any] = {"kind": "keys" if isinstance(ch, Curve) else "bspline"}
        if isinstance(ch, Curve):
            d["keys"] = len(ch.keys)
            d["time_range"] = [ch.keys[0].t, ch.keys[-1].t]
            d["interps"] = sorted({k.interp for k in ch.keys[:-1]}) if len(ch.keys) > 1 else []
        else:
            d["control_points"] = len(ch.control)
            d["time_range"] = list(pw.domain)
        lo, hi = pw.value_range()
        d["value_range"] = [lo, hi]
        d["pre"], d["post"] = ch.pre.mode, ch.post.mode
        d["extrapolation"] = {"pre": extrapolation_to_json(ch.pre), "post": extrapolation_to_json(ch.post)}
        if getattr(ch, "unit", None):
            d["unit"] = ch.unit
        cont = pw.continuity(max_order=2)
        d["continuity"] = [{"t": float(t), "class": continuity_name(int(o))}
                           for t, o in zip(pw.breaks[1:-1], cont, strict=True)]
        d["overshoot"] = [o.to_dict() for o in overshoots(pw)]
        chans[name] = d
    return {"fps": clip.fps, "time_unit": clip.time_unit, "channels": chans}
