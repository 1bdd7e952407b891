"""Independent re-evaluation of the reference fixtures (numpy only; no bpy, no pxr).

    /tmp/refenv/bin/python tests/reference/check_blender_usd_fixtures.py        # or any python with numpy

This is a spot check of the fixtures and of the semantics written in tests/reference/README.md:
it re-implements, from the written rules only, Blender's F-curve evaluation (parametric cubic
Bezier solved in float64 with numpy.roots, the 'contain' handle correction, the end-key
extrapolation rules, the Cycles modifier time mapping, Blender's easing equations) and USD Ts
evaluation (Bezier/Hermite, held/linear, dual values, extrapolation and loop modes), using each
case's *resolved* handles (Blender) or *resolved* knots (USD), and reports the worst error per
case relative to the case's value_range.  It does not resolve automatic handles: that part of
the fixtures is only checked by our own library's tests.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parents[1] / "data" / "reference"


# =============================================================================================
# Bezier helpers
# =============================================================================================


def solve_bezier_u(x0, x1, x2, x3, t):
    """Parameter u in [0, 1] with x(u) = t for a cubic Bezier with control x0..x3."""
    c3 = -x0 + 3 * x1 - 3 * x2 + x3
    c2 = 3 * x0 - 6 * x1 + 3 * x2
    c1 = -3 * x0 + 3 * x1
    c0 = x0 - t
    coeffs = [c3, c2, c1, c0]
    while coeffs and abs(coeffs[0]) < 1e-14 * max(1.0, abs(x3 - x0)):
        coeffs = coeffs[1:]
    roots = np.roots(coeffs) if len(coeffs) > 1 else np.array([0.0])
    best = None
    for r in roots:
        if abs(r.imag) < 1e-7 and -1e-6 <= r.real <= 1 + 1e-6:
            u = min(max(r.real, 0.0), 1.0)
            if best is None or abs(bez(x0, x1, x2, x3, u) - t) < abs(bez(x0, x1, x2, x3, best) - t):
                best = u
    if best is None:  # numerical corner: closest real root
        best = float(min(max(roots[np.argmin(abs(roots.imag))].real, 0.0), 1.0))
    return best


def bez(p0, p1, p2, p3, u):
    w = 1 - u
    return w * w * w * p0 + 3 * w * w * u * p1 + 3 * w * u * u * p2 + u * u * u * p3


# =============================================================================================
# Blender model
# =============================================================================================


def _elastic_blend(time, change, duration, amplitude, s, f):
    if change:
        tt = abs(s)
        f = f * amplitude / abs(change) if amplitude else 0.0
        if abs(time * duration) < tt:
            l = abs(time * duration) / tt
            f = f * l + (1.0 - l)
    return f


def blender_easing(fam, easing, time, begin, change, duration, back, amplitude, period):
    if easing == "auto":
        easing = "out" if fam in ("back", "bounce", "elastic") else "in"
    T, b, c, d = time, begin, change, duration
    pi = math.pi
    if fam == "sine":
        if easing == "in":
            return -c * math.cos(T / d * pi / 2) + c + b
        if easing == "out":
            return c * math.sin(T / d * pi / 2) + b
        return -c / 2 * (math.cos(pi * T / d) - 1) + b
    if fam in ("quad", "cubic", "quart", "quint"):
        n = {"quad": 2, "cubic": 3, "quart": 4, "quint": 5}[fam]
        x = T / d
        if easing == "in":
            return c * x**n + b
        if easing == "out":
            return c * (1 - (1 - x) ** n) + b
        x *= 2
        if x < 1:
            return c / 2 * x**n + b
        return c * (1 - (2 - x) ** n / 2) + b
    if fam == "expo":
        pmin, pscale = 2.0**-10, 1.0 / (1.0 - 2.0**-10)

        def e_in(T, b, c, d):
            return b if T == 0 else c * (2 ** (10 * (T / d - 1)) - pmin) * pscale + b

        def e_out(T, b, c, d):
            return b if T == 0 else c * (1 - (2 ** (-10 * T / d) - pmin) * pscale) + b

        if easing == "in":
            return e_in(T, b, c, d)
        if easing == "out":
            return e_out(T, b, c, d)
        if T <= d / 2:
            return e_in(T, b, c / 2, d / 2)
        return e_out(T - d / 2, b + c / 2, c / 2, d / 2)
    if fam == "circ":
        x = T / d
        if easing == "in":
            return -c * (math.sqrt(max(0.0, 1 - x * x)) - 1) + b
        if easing == "out":
            x -= 1
            return c * math.sqrt(max(0.0, 1 - x * x)) + b
        x = T / (d / 2)
        if x < 1:
            return -c / 2 * (math.sqrt(max(0.0, 1 - x * x)) - 1) + b
        x -= 2
        return c / 2 * (math.sqrt(max(0.0, 1 - x * x)) + 1) + b
    if fam == "back":
        s = back
        if easing == "in":
            x = T / d
            return c * x * x * ((s + 1) * x - s) + b
        if easing == "out":
            x = T / d - 1
            return c * (x * x * ((s + 1) * x + s) + 1) + b
        s *= 1.525
        x = T / (d / 2)
        if x < 1:
            return c / 2 * (x * x * ((s + 1) * x - s)) + b
        x -= 2
        return c / 2 * (x * x * ((s + 1) * x + s) + 2) + b
    if fam == "bounce":

        def b_out(T, b, c, d):
            x = T / d
            if x < 1 / 2.75:
                return c * (7.5625 * x * x) + b
            if x < 2 / 2.75:
                x -= 1.5 / 2.75
                return c * (7.5625 * x * x + 0.75) + b
            if x < 2.5 / 2.75:
                x -= 2.25 / 2.75
                return c * (7.5625 * x * x + 0.9375) + b
            x -= 2.625 / 2.75
            return c * (7.5625 * x * x + 0.984375) + b

        def b_in(T, b, c, d):
            return c - b_out(d - T, 0, c, d) + b

        if easing == "in":
            return b_in(T, b, c, d)
        if easing == "out":
            return b_out(T, b, c, d)
        if T < d / 2:
            return b_in(T * 2, 0, c, d) * 0.5 + b
        return b_out(T * 2 - d, 0, c, d) * 0.5 + c * 0.5 + b
    if fam == "elastic":
        a, p, f = amplitude, period, 1.0
        if T == 0:
            return b
        if easing in ("in", "out"):
            x = T / d
            if x == 1:
                return b + c
            x = x - 1 if easing == "in" else -x
            if not p:
                p = d * 0.3
            if not a or a < abs(c):
                s = p / 4
                f = _elastic_blend(x, c, d, a, s, f)
                a = c
            else:
                s = p / (2 * pi) * math.asin(c / a)
            osc = a * 2 ** (10 * x) * math.sin((x * d - s) * 2 * pi / p)
            return -f * osc + b if easing == "in" else f * osc + c + b
        x = T / (d / 2)
        if x == 2:
            return b + c
        x -= 1
        if not p:
            p = d * 0.3 * 1.5
        if not a or a < abs(c):
            s = p / 4
            f = _elastic_blend(x, c, d, a, s, f)
            a = c
        else:
            s = p / (2 * pi) * math.asin(c / a)
        if x < 0:
            f *= -0.5
            return f * (a * 2 ** (10 * x) * math.sin((x * d - s) * 2 * pi / p)) + b
        x = -x
        f *= 0.5
        return f * (a * 2 ** (10 * x) * math.sin((x * d - s) * 2 * pi / p)) + c + b
    raise ValueError(fam)


def blender_curve(keys, res, extrap, t):
    """Evaluate the keyframes (no modifiers) at t; keys = channel keys, res = resolved handles."""
    n = len(res)
    T = [r["t"] for r in res]
    V = [r["v"] for r in res]

    def extrapolate(i, nb, handle):
        if keys[i]["interp"] == "constant" or extrap == "constant":
            return V[i]
        if keys[i]["interp"] == "linear":
            if n == 1 or T[nb] == T[i]:
                return V[i]
            return V[i] + (V[nb] - V[i]) / (T[nb] - T[i]) * (t - T[i])
        dt, dv = res[i][handle]
        if dt == 0:
            return V[i]
        return V[i] + dv / dt * (t - T[i])

    if t <= T[0]:
        return extrapolate(0, 1, "in")
    if t >= T[-1]:
        return extrapolate(n - 1, n - 2, "out")
    j = int(np.searchsorted(T, t, side="right"))  # T[j-1] <= t < T[j]
    i = j - 1
    for kk in (i, j):
        if abs(T[kk] - t) < 1e-4:
            return V[kk]
    k = keys[i]
    interp = k["interp"]
    if interp == "constant":
        return V[i]
    if interp == "linear":
        return V[i] + (V[j] - V[i]) * (t - T[i]) / (T[j] - T[i])
    if interp == "bezier":
        p0 = np.array([T[i], V[i]])
        p1 = p0 + np.array(res[i]["out"])
        p3 = np.array([T[j], V[j]])
        p2 = p3 + np.array(res[j]["in"])
        if abs(p0[1] - p3[1]) < 1.2e-7 and abs(p1[1] - p2[1]) < 1.2e-7 and abs(p2[1] - p3[1]) < 1.2e-7:
            return p0[1]
        L = p3[0] - p0[0]
        h1 = p0 - p1
        h2 = p3 - p2
        if abs(h1[0]) > L:  # Blender's 'contain' correction, at evaluation time
            p1 = p0 - (L / abs(h1[0])) * h1
        if abs(h2[0]) > L:
            p2 = p3 - (L / abs(h2[0])) * h2
        u = solve_bezier_u(p0[0], p1[0], p2[0], p3[0], t)
        return bez(p0[1], p1[1], p2[1], p3[1], u)
    return blender_easing(
        interp, k["easing"], t - T[i], V[i], V[j] - V[i], T[j] - T[i], k["back"], k["amplitude"], k["period"]
    )


def blender_cycles(case, t):
    """Cycles modifier time mapping: returns (time to evaluate the keys at, value offset)."""
    cyc = case["blender"]["cycles"]
    res = case["resolved"]
    if cyc is None:
        return t, 0.0
    t0, v0, t1, v1 = res[0]["t"], res[0]["v"], res[-1]["t"], res[-1]["v"]
    side = mode = 0
    if t < t0 and cyc["mode_before"] != "NONE":
        side, mode, cycles, ofs = -1, cyc["mode_before"], cyc["cycles_before"], t0
    elif t > t1 and cyc["mode_after"] != "NONE":
        side, mode, cycles, ofs = 1, cyc["mode_after"], cyc["cycles_after"], t1
    if side == 0:
        return t, 0.0
    dx, dy = t1 - t0, v1 - v0
    if dx == 0:
        return t, 0.0
    cycle = side * (t - ofs) / dx
    cyct = math.fmod(t - ofs, dx)
    if cycles and cycle > cycles:
        return t, 0.0  # beyond the counted cycles: the plain curve (base extrapolation)
    yofs = 0.0
    if mode == "REPEAT_OFFSET":
        yofs = (math.floor((t - ofs) / dx) if side < 0 else math.ceil((t - ofs) / dx)) * dy
    if cyct == 0.0:
        te = t1 if side == 1 else t0
        if mode == "MIRROR" and int(cycle) % 2:
            te = t0 if side == 1 else t1
    elif mode == "MIRROR" and int(cycle + 1) % 2:
        te = (t0 - cyct) if side < 0 else (t1 - cyct)
    else:
        te = t0 + cyct
    if te < t0:
        te += dx
    return te, yofs


def blender_eval(case, t):
    te, yofs = blender_cycles(case, t)
    return (
        blender_curve(case["channel"]["keys"], case["resolved"], case["blender"]["extrapolation"].lower(), te)
        + yofs
    )


# =============================================================================================
# USD Ts model
# =============================================================================================


def _pv(k):
    return k["preValue"] if k.get("preValue") is not None else k["value"]


def usd_segment(k0, k1, t):
    """Value between two knots (Ts stores Hermite widths as 1/3 of the segment, so Hermite and
    Bezier segments are both the parametric cubic of the stored tangents)."""
    if k0["interp"] == "held":
        return k0["value"]
    v1 = _pv(k1)
    if k0["interp"] == "linear":
        return k0["value"] + (v1 - k0["value"]) * (t - k0["time"]) / (k1["time"] - k0["time"])
    L = k1["time"] - k0["time"]
    w0, w1 = k0["postTanWidth"], k1["preTanWidth"]
    a, b = w0 / L, w1 / L
    # Ts' evaluation-time de-regression: Keep Ratio with its padding (only for regressive widths)
    if not (a <= 1 and b <= 1):
        r1, r2 = a + 1e-6, b + 1e-6
        if r1 * r1 + r2 * r2 - 2 * (r1 + r2) + r1 * r2 + 1 > 0:
            if a < 1e-6:
                b = 1 - 1e-5
            elif b < 1e-6:
                a = 1 - 1e-5
            else:
                r = a / b
                ob = (math.sqrt(r) + r + 1) / (r * r + r + 1)
                a, b = r * ob - 1e-5, ob - 1e-5
            w0, w1 = a * L, b * L
    x = (k0["time"], k0["time"] + w0, k1["time"] - w1, k1["time"])
    y = (k0["value"], k0["value"] + k0["postTanSlope"] * w0, v1 - k1["preTanSlope"] * w1, v1)
    return bez(*y, solve_bezier_u(*x, t))


def usd_extrap_slope(knots, ex, pre):
    mode = ex["mode"]
    if mode == "sloped":
        return ex["slope"]
    if mode == "held" or len(knots) == 1:
        return 0.0
    if pre:
        k, nb = knots[0], knots[1]
        if k.get("preValue") is not None or k["interp"] == "held":
            return 0.0
        if k["interp"] == "linear":
            return (_pv(nb) - k["value"]) / (nb["time"] - k["time"])
        return k["postTanSlope"]
    k, pv = knots[-1], knots[-2]
    if k.get("preValue") is not None or pv["interp"] == "held":
        return 0.0
    if pv["interp"] == "linear":
        return (_pv(k) - pv["value"]) / (k["time"] - pv["time"])
    return k["preTanSlope"]


LOOPS = ("loopRepeat", "loopReset", "loopOscillate")


def ts_hop(t, t0, t1, pre_mode, post_mode):
    """Ts's extrapolating-loop hop into [t0, t1), in plain float64 as Ts does it (right-continuous
    at every boundary): (mapped time, hop in periods, loop mode), or (t, 0, None) without a loop."""
    is_pre = t < t0 and pre_mode in LOOPS
    is_post = t >= t1 and post_mode in LOOPS
    if t1 <= t0 or not (is_pre or is_post):
        return t, 0, None
    P = t1 - t0
    frac = ((t0 - t) if is_pre else (t - t1)) / P
    n = int(frac)
    if not (is_pre and n == frac):
        n += 1
    hop = n if is_pre else -n
    mode = pre_mode if is_pre else post_mode
    t = t + hop * P
    if mode == "loopOscillate" and hop % 2:
        t = t0 + (P - (t - t0))
    return t, hop, mode


def usd_eval(case, t):
    u = case["usd"]
    knots = case["resolved"]
    pre_ex, post_ex = u["preExtrapolation"], u["postExtrapolation"]
    t0, t1 = knots[0]["time"], knots[-1]["time"]
    location_pre = False
    off = 0.0
    if len(knots) > 1 and not (t0 <= t < t1):
        t, hop, mode = ts_hop(t, t0, t1, pre_ex["mode"], post_ex["mode"])
        if mode == "loopRepeat":
            # per-iteration offset: right-side values after, left-side (pre) values before
            step = (_pv(knots[-1]) - _pv(knots[0])) if hop > 0 else (knots[-1]["value"] - knots[0]["value"])
            off = -hop * step
        elif mode == "loopOscillate" and hop % 2:
            location_pre = True  # a reflected iteration reads the other side of a knot
    times = [k["time"] for k in knots]
    j = int(np.searchsorted(times, t, side="left"))
    if j < len(times) and times[j] == t:  # at a knot
        if location_pre:
            if j > 0 and knots[j - 1]["interp"] == "held":
                return knots[j - 1]["value"] + off
            return _pv(knots[j]) + off
        return knots[j]["value"] + off
    if t < t0:
        return _pv(knots[0]) - usd_extrap_slope(knots, pre_ex, True) * (t0 - t) + off
    if t > t1:
        return knots[-1]["value"] + usd_extrap_slope(knots, post_ex, False) * (t - t1) + off
    return usd_segment(knots[j - 1], knots[j], t) + off


# =============================================================================================


def check(path, fn, label, limit):
    """Fail a case whose worst error relative to value_range exceeds limit."""
    doc = json.loads(path.read_text())
    worst_all = 0.0
    bad = []
    for case in doc["cases"]:
        scale = max(case["value_range"], 1e-3)
        err = 0.0
        for t, v in zip(case["times"], case["values"], strict=True):
            e = abs(fn(case, t) - v) / scale
            err = max(err, e)
        worst_all = max(worst_all, err)
        if err > limit:
            bad.append((case["name"], err))
    print(
        f"{label}: {len(doc['cases'])} cases re-evaluated independently; worst relative error "
        f"{worst_all:.2e}; {len(bad)} above tolerance"
    )
    for name, err in bad:
        print(f"   {name}: {err:.3e}")
    return not bad


def main():
    ok = True
    b = DATA / "blender_fcurves.json"
    if b.exists():
        ok &= check(b, blender_eval, "blender", 5e-4)
    u = DATA / "usd_ts.json"
    if u.exists():
        ok &= check(u, usd_eval, "usd", 2e-4)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
