"""Random Blender F-curves: a seeded differential test against the real Blender (bpy 4.5.15).

Run (needs the real Blender Python module; CI only reads the JSON):

    /tmp/refenv/bin/python tests/reference/make_blender_random_fixtures.py [--cases 300] [--seed 2026]

Produces ``tests/data/reference/blender_random.json`` in the format of ``blender_fcurves.json``
(see README.md): each case is a random F-curve built in Blender (2-9 keys at random spacing;
per key a random interpolation among constant, linear, Bézier and the ten easing families with
random easing modes and parameters; per side a random handle type among free, aligned, vector,
auto and auto-clamped with random handles; random auto-smoothing; constant or linear
extrapolation; sometimes a Cycles modifier with random modes and counts), its channel in
motioncurves' format, Blender's resolved handles and ``fcurve.evaluate`` at a few hundred times.
Where the hand-made cases (``make_blender_fixtures.py``) pin one behaviour each, these mix them.
Nothing is selected (Blender's aligned-handle rule then does not depend on selection).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import make_blender_fixtures as mbf  # noqa: E402  (builds, converts and samples F-curves; imports bpy)

OUT = Path(__file__).resolve().parents[1] / "data" / "reference" / "blender_random.json"
HANDLES = ["free", "aligned", "vector", "auto", "auto_clamped"]
INTERPS = ["constant", "linear"] + ["bezier"] * 6 + mbf.EASING_FAMILIES


def random_case(rng: np.random.Generator, i: int) -> dict:
    n = int(rng.integers(2, 10))
    gaps = rng.choice([0.5, 1, 2, 3, 5, 8, 13], size=n - 1) * rng.uniform(0.7, 1.3, n - 1)
    times = np.concatenate(([rng.uniform(-10, 10)], rng.uniform(-10, 10) + np.cumsum(gaps)))
    times = np.round(times * 4) / 4  # quarter frames
    times = np.unique(times)
    values = np.round(rng.normal(0, rng.choice([0.5, 3, 20])) + rng.normal(0, 4, len(times)), 3)
    keys = []
    for t, v in zip(times.tolist(), values.tolist(), strict=True):
        interp = str(rng.choice(INTERPS))
        hl, hr = str(rng.choice(HANDLES)), str(rng.choice(HANDLES))
        if rng.random() < 0.5:
            hr = hl  # same type on both sides, as most keys have
        in_ = (float(-rng.uniform(0.1, 4)), float(rng.normal(0, 3))) if hl in ("free", "aligned") else None
        out = (float(rng.uniform(0.1, 4)), float(rng.normal(0, 3))) if hr in ("free", "aligned") else None
        keys.append(mbf.K(t, v, interp=interp, tangent=(hl, hr), in_=in_, out=out,
                          easing=str(rng.choice(["auto", "in", "out", "in_out"])),
                          back=float(rng.choice([mbf.DEFAULT_BACK, rng.uniform(0, 4)])),
                          amplitude=float(rng.choice([mbf.DEFAULT_AMPLITUDE, rng.uniform(0, 6)])),
                          period=float(rng.choice([mbf.DEFAULT_PERIOD, rng.uniform(0.5, 8)]))))
    cycles = None
    if rng.random() < 0.3:
        modes = [None, "REPEAT", "REPEAT_OFFSET", "MIRROR"]
        before, after = rng.choice(modes), rng.choice(modes)
        if before is None and after is None:
            after = "REPEAT"
        cycles = {"before": before, "after": after,
                  "count_before": int(rng.choice([0, 0, 1, 2])), "count_after": int(rng.choice([0, 0, 1, 3]))}
    return dict(name=f"random_{i:03d}", description="random F-curve (see the script's docstring)", keys=keys,
                extrap=str(rng.choice(["constant", "linear"])),
                smoothing=str(rng.choice(["none", "continuous_acceleration"])), cycles=cycles,
                select_left=False, channel_handles="input")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=300)
    ap.add_argument("--seed", type=int, default=2026)
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    mbf.CASES.clear()
    mbf.CASES.extend(random_case(rng, i) for i in range(a.cases))
    cases = []
    for spec in mbf.CASES:
        fc = mbf.build_fcurve(spec)
        times = mbf.sample_times(spec, fc, n_grid=120, n_random=60)
        values = [float(fc.evaluate(t)) for t in times]
        case = {"name": spec["name"], "description": spec["description"],
                "blender": {"extrapolation": fc.extrapolation, "auto_smoothing": fc.auto_smoothing,
                            "cycles": None if spec["cycles"] is None else {
                                "mode_before": fc.modifiers[0].mode_before, "mode_after": fc.modifiers[0].mode_after,
                                "cycles_before": fc.modifiers[0].cycles_before,
                                "cycles_after": fc.modifiers[0].cycles_after},
                            "left_handles_selected": False},
                "channel": mbf.our_channel(spec, fc), "resolved": mbf.resolved(fc),
                "times": [mbf.r9(t) for t in times], "values": [mbf.r9(v) for v in values],
                "value_range": mbf.r9(max(values) - min(values))}
        case["rtol"] = mbf.suggested_rtol(case)
        cases.append(case)
    doc = {"generator": "tests/reference/make_blender_random_fixtures.py", "seed": a.seed,
           "blender_version": mbf.bpy.app.version_string,
           "precision": "as blender_fcurves.json: float32 values rounded to 9 significant digits",
           "time_unit": "frame", "fps": 24, "cases": cases}
    OUT.write_text(json.dumps(doc, separators=(",", ":")) + "\n")
    print(f"wrote {OUT} with {len(cases)} cases, {OUT.stat().st_size / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
