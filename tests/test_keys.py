"""Keys as values, their columns, and the fast constructors the loader uses."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import motioncurves as mc
from motioncurves.keys import EXPLICIT_TANGENTS, Key, key_columns
from motioncurves.tangents import explicit


def test_plain_keys_equal_keys_built_in_full() -> None:
    a = Key.plain(1.0, 2.0, "linear", ("free", "free"), (-0.5, 0.1), (0.5, -0.1))
    b = Key(1.0, 2.0, "linear", "free", (-0.5, 0.1), (0.5, -0.1))
    assert a == b and hash(a) == hash(b)
    assert (a.v_in, a.easing, a.back, a.amplitude, a.period, a.tension, a.meta) == (
        None, "auto", 1.70158, 0.8, 4.1, 0.0, None)
    assert pickle.loads(pickle.dumps(a)) == a
    assert a.replace(v=3.0) == Key(1.0, 3.0, "linear", "free", (-0.5, 0.1), (0.5, -0.1))
    assert a.replace(back=2.0).back == 2.0 and a.back == 1.70158


def test_key_columns() -> None:
    keys = [Key(0, 1.0), Key(1, 2.0, "linear", ("flat", "vector"), v_in=1.5), Key(3, -1.0, "constant")]
    c = key_columns(keys)
    assert c.t.tolist() == [0, 1, 3] and c.v.tolist() == [1, 2, -1] and c.vin.tolist() == [1, 1.5, -1]
    assert c.m_in.tolist() == ["auto_clamped", "flat", "auto_clamped"]
    assert c.m_out.tolist() == ["auto_clamped", "vector", "auto_clamped"]
    assert c.interp.tolist() == ["bezier", "linear", "constant"]
    with pytest.raises(ValueError):
        c.t[0] = 5.0  # read-only: shared by everything compiled from the curve


def test_checked_keys_make_the_same_curve() -> None:
    keys = tuple(Key(float(i), math.sin(i)) for i in range(20))
    a = mc.Curve(keys, post="cycle")
    b = mc.Curve.of_checked_keys(keys, post="cycle")
    assert a == b
    t = np.linspace(-5, 25, 301)
    assert np.array_equal(a(t, fast=False), b(t, fast=False))  # one evaluation path (the kernels may load between)
    with pytest.raises(mc.FormatError, match="auto_smoothing"):
        mc.Curve.of_checked_keys(keys, auto_smoothing="wobbly")  # the curve's own fields are still checked


def _explicit_reference(keys: list[Key]) -> tuple[np.ndarray, np.ndarray]:
    """The explicit modes key by key, straight from their definitions (docs of tangents.explicit)."""
    n = len(keys)
    hin, hout = np.full((n, 2), np.nan), np.full((n, 2), np.nan)
    pts = [(k.t, k.v, k.value_in) for k in keys]
    for i, k in enumerate(keys):
        mi, mo = k.tangent
        if mi in ("free", "aligned"):
            hin[i] = k.in_handle
        if mo in ("free", "aligned"):
            hout[i] = k.out_handle
        if n == 1:
            for m, h in ((mi, hin), (mo, hout)):
                if m in ("vector", "flat"):
                    h[i] = 0.0
            continue
        nxt = (pts[i + 1][0] - pts[i][0], pts[i + 1][2] - pts[i][1]) if i < n - 1 else \
            (pts[i][0] - pts[i - 1][0], pts[i][2] - pts[i - 1][1])
        prv = (pts[i - 1][0] - pts[i][0], pts[i - 1][1] - pts[i][2]) if i > 0 else \
            (-(pts[1][0] - pts[0][0]), -(pts[1][2] - pts[0][1]))
        if mo == "vector":
            hout[i] = (nxt[0] / 3, nxt[1] / 3)
        if mi == "vector":
            hin[i] = (prv[0] / 3, prv[1] / 3)
        if mo == "flat":
            hout[i] = (nxt[0] / 3, 0.0)
        if mi == "flat":
            hin[i] = (prv[0] / 3, 0.0)
    for i, k in enumerate(keys):
        if k.tangent == ("aligned", "aligned"):
            (ox, oy), (ix, iy) = hout[i], hin[i]
            lo, li = float(np.hypot(ox, oy)), float(np.hypot(ix, iy))
            if lo and li and not (abs(ix * oy - iy * ox) <= 1e-12 * lo * li and ix * ox + iy * oy < 0):
                hin[i] = (-ox * li / lo, -oy * li / lo)
    return hin, hout


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(EXPLICIT_TANGENTS), st.sampled_from(EXPLICIT_TANGENTS),
                          st.floats(-5, 5), st.floats(0.1, 3), st.floats(-2, 2), st.floats(-2, 2),
                          st.booleans()), min_size=1, max_size=12))
def test_explicit_modes_all_at_once_equal_key_by_key(rows: list[tuple]) -> None:
    keys, t = [], 0.0
    for mi, mo, v, dt, a, b, dual in rows:
        t += dt
        keys.append(Key(t, v, tangent=(mi, mo), in_handle=(-0.3, a), out_handle=(0.4, b),
                        v_in=v + 0.5 if dual else None))
    cols = key_columns(keys)
    hin, hout = np.full((len(keys), 2), np.nan), np.full((len(keys), 2), np.nan)
    explicit.resolve_explicit(keys, cols.t, cols.v, cols.vin, hin, hout)
    explicit.align(keys, hin, hout)
    rin, rout = _explicit_reference(keys)
    np.testing.assert_array_equal(hin, rin)
    np.testing.assert_array_equal(hout, rout)
