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

from ..keys import Key, key_columns

__all__ = ["resolve_explicit", "align"]


def _modes(keys: Sequence[Key], m_in: np.ndarray | None, m_out: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    if m_in is not None and m_out is not None:
        return m_in, m_out
    cols = key_columns(keys)
    return cols.m_in, cols.m_out


def resolve_explicit(
    keys: Sequence[Key], t: np.ndarray, v: np.ndarray, vin: np.ndarray, hin: np.ndarray, hout: np.ndarray,
    m_in: np.ndarray | None = None, m_out: np.ndarray | None = None,
) -> None:
    """Fill the handles of every side whose mode is explicit, in place, all keys at once.

    Parameters
    ----------
    keys : sequence of Key
        The curve's keys.
    t, v, vin : numpy.ndarray
        Their times, values and arriving values (:func:`~motioncurves.keys.key_columns`).
    hin, hout : numpy.ndarray
        The (n, 2) in and out handle offsets, written in place.
    m_in, m_out : numpy.ndarray, optional
        The keys' in and out tangent mode columns, if the caller has them.

    Notes
    -----
    ``free`` and ``aligned`` sides take their handle as given. ``vector`` points a third of the
    way to the neighbouring key, :math:`out_i = (P_{i+1} - P_i)/3` (Blender's vector handle,
    Maya's linear tangent; an end key's outer handle mirrors the inner one). ``flat`` is
    horizontal, a third of the adjacent interval. Vector and flat handles join :math:`C^0` in
    general; flat on both sides is :math:`C^1` (zero slope).

    References
    ----------
    .. [1] Blender manual, "F-Curves: Handle Types" (Free, Aligned, Vector),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/properties.html
    .. [2] Autodesk Maya help, "Tangent types" (linear, flat, fixed).

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.keys import key_columns
    >>> from motioncurves.tangents.explicit import resolve_explicit
    >>> keys = [mc.Key(0, 0.0, tangent="vector"), mc.Key(3, 3.0, tangent="flat")]
    >>> c = key_columns(keys)
    >>> hin, hout = np.full((2, 2), np.nan), np.full((2, 2), np.nan)
    >>> resolve_explicit(keys, c.t, c.v, c.vin, hin, hout)
    >>> hout[0], hin[1]
    (array([1., 1.]), array([-1.,  0.]))
    """
    n = len(keys)
    m_in, m_out = _modes(keys, m_in, m_out)
    for modes, attr, h in ((m_in, "in_handle", hin), (m_out, "out_handle", hout)):
        given = np.flatnonzero((modes == "free") | (modes == "aligned"))
        if len(given):
            rows = [(i, getattr(keys[i], attr)) for i in given.tolist()]
            rows = [(i, x) for i, x in rows if x is not None]
            if rows:
                h[[i for i, _ in rows]] = [x for _, x in rows]
    vec_in, vec_out = m_in == "vector", m_out == "vector"
    flat_in, flat_out = m_in == "flat", m_out == "flat"
    if not (vec_in.any() or vec_out.any() or flat_in.any() or flat_out.any()):
        return
    if n == 1:
        hin[vec_in | flat_in] = 0.0
        hout[vec_out | flat_out] = 0.0
        return
    # Vectors to the next key point (the segment leaves a key at v and arrives at the next one's
    # v_in); an end key mirrors its one neighbour through itself.
    dt = t[1:] - t[:-1]
    dv = vin[1:] - v[:-1]
    nxt = np.empty((n, 2))  # to the next key; the last key: away from the previous one
    nxt[:-1, 0], nxt[:-1, 1] = dt, dv
    nxt[-1] = (dt[-1], dv[-1])
    prv = np.empty((n, 2))  # to the previous key; the first key: away from the next one
    prv[1:, 0], prv[1:, 1] = -dt, -dv
    prv[0] = (-dt[0], -dv[0])
    hout[vec_out] = nxt[vec_out] / 3.0
    hin[vec_in] = prv[vec_in] / 3.0
    w_out = np.append(dt, dt[-1])  # the interval after a key (before it, at the last key)
    w_in = np.insert(dt, 0, dt[0])  # the interval before a key (after it, at the first key)
    hout[flat_out, 0] = w_out[flat_out] / 3.0
    hout[flat_out, 1] = 0.0
    hin[flat_in, 0] = -w_in[flat_in] / 3.0
    hin[flat_in, 1] = 0.0


def align(keys: Sequence[Key], hin: np.ndarray, hout: np.ndarray,
          m_in: np.ndarray | None = None, m_out: np.ndarray | None = None) -> None:
    r"""Turn the ``in`` handle of every key aligned on both sides to line up with its ``out`` handle.

    Parameters
    ----------
    keys : sequence of Key
        The curve's keys.
    hin, hout : numpy.ndarray
        The (n, 2) resolved handle offsets; ``hin`` is changed in place.
    m_in, m_out : numpy.ndarray, optional
        The keys' in and out tangent mode columns, if the caller has them.

    Notes
    -----
    Where the two handles are not collinear and opposite, the in handle becomes
    :math:`-\,out\,\lVert in\rVert / \lVert out\rVert`: the out handle's direction, the in
    handle's length (Blender's rule when neither handle is selected). Handles collinear within
    :math:`10^{-12}` keep their exact values. The join is then :math:`G^1` (collinear handles),
    and :math:`C^1` in time when both handles' slopes agree, which collinearity gives.

    References
    ----------
    .. [1] Blender manual, "F-Curves: Handle Types" (Free, Aligned, Vector),
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/properties.html
    .. [2] Autodesk Maya help, "Tangent types" (linear, flat, fixed).

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.tangents.explicit import align
    >>> keys = [mc.Key(0, 0.0, tangent="aligned", in_handle=(-1, 0), out_handle=(2, 2))]
    >>> hin, hout = np.array([[-1.0, 0.0]]), np.array([[2.0, 2.0]])
    >>> align(keys, hin, hout)
    >>> hin.round(6)  # the out handle's direction, the in handle's length 1
    array([[-0.707107, -0.707107]])
    """
    m_in, m_out = _modes(keys, m_in, m_out)
    idx = np.flatnonzero((m_in == "aligned") & (m_out == "aligned"))
    if not len(idx):
        return
    ox, oy = hout[idx, 0], hout[idx, 1]
    ix, iy = hin[idx, 0], hin[idx, 1]
    lo = np.hypot(ox, oy)
    li = np.hypot(ix, iy)
    # Already collinear (pointing opposite ways) within rounding: keep the exact values.
    keep = (lo == 0.0) | (li == 0.0) | ((np.abs(ix * oy - iy * ox) <= 1e-12 * lo * li) & (ix * ox + iy * oy < 0))
    turn = idx[~keep]
    if len(turn):
        li, lo = li[~keep], lo[~keep]
        hin[turn, 0] = -ox[~keep] * li / lo
        hin[turn, 1] = -oy[~keep] * li / lo
