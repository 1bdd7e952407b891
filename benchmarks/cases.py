"""The curves and clips the benchmarks evaluate (deterministic: fixed seeds)."""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

import motioncurves as mc
from motioncurves.piecewise import Piecewise


def breaks(n: int, span: float = 1000.0, seed: int = 0) -> np.ndarray:
    """n segments over [0, span], non-uniform (gaps between 0.25 and 1.75 of the mean)."""
    rng = np.random.default_rng(seed)
    gaps = rng.uniform(0.25, 1.75, n)
    b = np.concatenate([[0.0], np.cumsum(gaps)])
    return b * (span / b[-1])


def cubic(n: int = 1000, seed: int = 0) -> tuple[CubicSpline, Piecewise]:
    """A natural-ish cubic spline of n segments, as scipy's CubicSpline and as an engine channel."""
    b = breaks(n, seed=seed)
    y = np.random.default_rng(seed + 1).normal(size=n + 1)
    cs = CubicSpline(b, y)
    return cs, Piecewise.from_ppoly(cs)


def weighted_keys(times: np.ndarray, values: np.ndarray, rng: np.random.Generator) -> list[mc.Key]:
    """Keys with free 2-D handles whose time extents are 10..60 % of the neighbouring intervals
    (so that the segments are weighted Bezier, solved for y(x), not polynomials)."""
    keys = []
    n = len(times)
    for i in range(n):
        h_in = times[i] - times[i - 1] if i > 0 else 1.0
        h_out = times[i + 1] - times[i] if i < n - 1 else 1.0
        slope = rng.normal()
        a = rng.uniform(0.1, 0.6) * h_in
        b = rng.uniform(0.1, 0.6) * h_out
        keys.append(mc.Key(float(times[i]), float(values[i]), tangent="free",
                           in_handle=(-a, -a * slope), out_handle=(b, b * slope)))
    return keys


def bezier(n: int = 1000, seed: int = 0) -> Piecewise:
    """A weighted Bezier channel of n segments over [0, 1000]."""
    rng = np.random.default_rng(seed + 2)
    b = breaks(n, seed=seed)
    curve = mc.Curve(weighted_keys(b, rng.normal(size=n + 1), rng))
    return curve.piecewise


def clip(n_channels: int, frames: int, seed: int = 0, bezier_every: int = 0,
         keys: tuple[int, int] = (4, 16)) -> tuple[mc.Clip, list[CubicSpline]]:
    """A clip of n_channels keyed curves over frames 0..frames with per-channel key times.

    Channels use the default key modes (bezier, auto_clamped) except every ``bezier_every``-th,
    which has free weighted handles. Also returns, per channel, scipy's CubicSpline through the
    same keys (the comparison loop).
    """
    rng = np.random.default_rng(seed)
    chans: dict[str, mc.Curve] = {}
    splines = []
    for c in range(n_channels):
        n = int(rng.integers(keys[0], keys[1]))
        t = np.sort(rng.choice(np.arange(0, frames + 1), n, replace=False)).astype(float)
        v = rng.normal(size=n)
        if bezier_every and c % bezier_every == 0:
            ks = weighted_keys(t, v, rng)
        else:
            ks = [mc.Key(float(a), float(b)) for a, b in zip(t, v, strict=True)]
        chans[f"node{c}.ch{c % 10}"] = mc.Curve(ks)
        splines.append(CubicSpline(t, v))
    return mc.Clip(chans, fps=24.0), splines


def easing_clip(n_channels: int, keys: int, seed: int = 0) -> mc.Clip:
    """A clip whose keys take easing presets (every family and direction, Blender's parameters)."""
    from motioncurves.keys import EASING_INTERPS

    rng = np.random.default_rng(seed)
    chans = {}
    for c in range(n_channels):
        t = np.cumsum(rng.uniform(1.0, 3.0, keys))
        chans[f"ease{c}"] = mc.Curve([mc.Key(float(x), float(rng.normal() * 3), str(rng.choice(EASING_INTERPS)),
                                             easing=str(rng.choice(["in", "out", "in_out"])))
                                      for x in t], post="cycle")
    return mc.Clip(chans)
