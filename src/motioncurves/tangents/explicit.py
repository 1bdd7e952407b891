"""Explicit tangent modes: ``free``, ``aligned``, ``vector`` and ``flat``.

* ``free``: the handles as given.
* ``aligned``: as given, and kept collinear when both sides are aligned: if they are not, the
  ``in`` handle is turned to line up with ``out``, keeping its length (Blender's rule with nothing
  selected). A key with a ``free`` side is left as given.
* ``vector``: pointing at the neighbouring key, a third of the way (Blender's vector handle,
  Maya's linear tangent): ``out_i = (P_{i+1} - P_i) / 3``. At an end key the outer handle mirrors
  the inner one: ``in_0 = -(P_1 - P_0) / 3`` (Blender mirrors the missing neighbour through the key).
* ``flat``: horizontal, a third of the adjacent interval (the other side's interval at an end).

Continuity: vector and flat handles give C0 joins in general; flat on both sides of a key gives
C1 (zero slope on both sides); aligned handles give G1 (collinear) joins.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..keys import EXPLICIT_TANGENTS, Key

_EXPLICIT = frozenset(EXPLICIT_TANGENTS)


def resolve_explicit(
    keys: Sequence[Key], t: np.ndarray, v: np.ndarray, vin: np.ndarray, hin: np.ndarray, hout: np.ndarray
) -> None:
    """Fill ``hin``/``hout`` in place for every side whose mode is explicit."""
    n = len(keys)
    for i, k in enumerate(keys):
        m_in, m_out = k.tangent
        if m_in not in _EXPLICIT and m_out not in _EXPLICIT:
            continue  # automatic on both sides: resolved elsewhere
        if m_in in ("free", "aligned") and k.in_handle is not None:
            hin[i] = k.in_handle
        if m_out in ("free", "aligned") and k.out_handle is not None:
            hout[i] = k.out_handle
        if n == 1:
            if m_in in ("vector", "flat"):
                hin[i] = (0.0, 0.0)
            if m_out in ("vector", "flat"):
                hout[i] = (0.0, 0.0)
            continue
        # Vectors to the neighbouring key points (the previous key ends its segment at v, the
        # next key is approached at its v_in).
        to_next = (t[i + 1] - t[i], vin[i + 1] - v[i]) if i + 1 < n else None
        to_prev = (t[i - 1] - t[i], v[i - 1] - vin[i]) if i > 0 else None
        if m_out == "vector":
            d = to_next if to_next is not None else (-to_prev[0], -to_prev[1])  # type: ignore[index]
            hout[i] = (d[0] / 3.0, d[1] / 3.0)
        if m_in == "vector":
            d = to_prev if to_prev is not None else (-to_next[0], -to_next[1])  # type: ignore[index]
            hin[i] = (d[0] / 3.0, d[1] / 3.0)
        if m_out == "flat":
            h = t[i + 1] - t[i] if i + 1 < n else t[i] - t[i - 1]
            hout[i] = (h / 3.0, 0.0)
        if m_in == "flat":
            h = t[i] - t[i - 1] if i > 0 else t[i + 1] - t[i]
            hin[i] = (-h / 3.0, 0.0)


def align(keys: Sequence[Key], hin: np.ndarray, hout: np.ndarray) -> None:
    """Turn ``in`` handles of keys aligned on both sides to line up with their ``out`` handle."""
    for i, k in enumerate(keys):
        if k.tangent != ("aligned", "aligned"):
            continue
        ox, oy = hout[i]
        ix, iy = hin[i]
        lo = float(np.hypot(ox, oy))
        li = float(np.hypot(ix, iy))
        if lo == 0.0 or li == 0.0:
            continue
        # Already collinear (pointing opposite ways) within rounding: keep the exact values.
        if abs(ix * oy - iy * ox) <= 1e-12 * lo * li and ix * ox + iy * oy < 0:
            continue
        hin[i] = (-ox * li / lo, -oy * li / lo)
