"""Maya's automatic tangent types: ``maya_spline``, ``maya_clamped`` and ``maya_auto``.

Maya computes these tangents from the neighbouring keys whenever a key changes; the handles they
give reach a third of the adjacent interval in time (AnimX: the Bezier control points are the key
plus or minus a third of the tangent vector, whose time extent for an automatic tangent is the
interval), so every segment between two such keys is a cubic Hermite polynomial in t, in weighted
and non-weighted curves alike. Both sides of a key get the same slope m (the tangents are
collinear); with ``P_{i-1}``, ``P_i``, ``P_{i+1}`` the neighbouring keys (the previous key ends its
segment at its ``v``, the key and the next key are approached at their ``v_in``):

* ``maya_spline`` (Maya's *spline*): m = (v_{i+1} - v_{i-1}) / (t_{i+1} - t_{i-1}); at an end key
  the chord slope to its only neighbour.
* ``maya_clamped`` (Maya's *clamped*): the spline slope, except that the key is flat when its value
  is within ``CLAMP_THRESHOLD`` (0.05, Maya's threshold, the value ufbx uses to reproduce Maya) of
  a neighbour's, so that two nearly equal keys do not overshoot between them.
* ``maya_auto`` (Maya's *auto*, the default since Maya 2012; AnimX ``autoTangent``): the spline
  slope s = (v_{i+1} - v_{i-1}) / (t_{i+1} - t_{i-1}) limited so that the control points stay in
  the value range of the neighbouring keys: with p3 = 3 (v_i - v_{i-1}) / (t_i - t_{i-1}) and
  n3 = 3 (v_{i+1} - v_i) / (t_{i+1} - t_i), m = 0 when p3 and n3, or s and n3, differ in sign
  (a local extremum; zero counts as positive), else m = min(s, n3, p3) when n3 >= 0 and
  max(s, n3, p3) otherwise. End keys are flat.

Maya's *plateau* is the classic ``plateau`` mode, *linear* is ``vector``, *flat* is ``flat``,
*fixed* is ``free`` (or ``aligned`` when Maya locks the tangents), *step*/*stepnext* are the
``constant``/``step_next`` interpolations.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..keys import Key

__all__ = ["resolve_maya", "maya_slopes", "MAYA_MODES", "CLAMP_THRESHOLD"]

MAYA_MODES = ("maya_spline", "maya_clamped", "maya_auto")
CLAMP_THRESHOLD = 0.05


def _sign(x: float) -> float:
    return -1.0 if x < 0 else 1.0


def maya_slopes(mode: str, t: np.ndarray, v: np.ndarray, vin: np.ndarray | None = None) -> np.ndarray:
    r"""The slope of every key under one of Maya's automatic tangent types.

    Parameters
    ----------
    mode : {"maya_spline", "maya_clamped", "maya_auto"}
        The tangent type.
    t, v : numpy.ndarray
        Key times (strictly increasing) and values.
    vin : numpy.ndarray, optional
        The values arriving at the keys (dual-valued keys); default ``v``.

    Returns
    -------
    numpy.ndarray
        One slope per key (both sides of a key get it: Maya's automatic tangents are collinear).

    Notes
    -----
    ``maya_spline``: :math:`m_i = (v_{i+1} - v_{i-1})/(t_{i+1} - t_{i-1})`, the chord slope at an
    end key. ``maya_clamped``: the same, but flat where the key is within ``CLAMP_THRESHOLD``
    (0.05) of a neighbour's value. ``maya_auto`` (AnimX ``autoTangent``): with
    :math:`p_3 = 3(v_i - v_{i-1})/(t_i - t_{i-1})` and :math:`n_3 = 3(v_{i+1} - v_i)/(t_{i+1} - t_i)`,
    flat where :math:`p_3, n_3` or :math:`s, n_3` differ in sign, else
    :math:`\min(s, n_3, p_3)` for :math:`n_3 \ge 0` and :math:`\max(s, n_3, p_3)` otherwise, so
    the control points stay within the neighbours' values; flat end keys. The handles reach a
    third of the interval, so segments are Hermite cubics, :math:`C^1` at every key.

    References
    ----------
    .. [1] Autodesk Maya help, "Tangent types" (spline, clamped, auto, plateau).
    .. [2] Autodesk AnimX, ``autoTangent`` and the clamped and spline tangents,
       https://github.com/Autodesk/animx

    Examples
    --------
    >>> import numpy as np
    >>> from motioncurves.tangents.maya import maya_slopes
    >>> t, v = np.array([0.0, 1, 3, 4]), np.array([0.0, 2, 1, 3])
    >>> maya_slopes("maya_spline", t, v)
    array([2.        , 0.33333333, 0.33333333, 2.        ])
    >>> maya_slopes("maya_auto", t, v)  # extrema and ends: flat
    array([0., 0., 0., 0.])
    """
    t = np.asarray(t, float)
    v = np.asarray(v, float)
    vin = v if vin is None else np.asarray(vin, float)
    n = len(t)
    m = np.zeros(n)
    if n < 2:
        return m
    for i in range(n):
        if i == 0 or i == n - 1:
            if mode == "maya_auto":
                continue
            if i == 0:
                s = (vin[1] - v[0]) / (t[1] - t[0])
                near = abs(vin[1] - v[0]) <= CLAMP_THRESHOLD
            else:
                s = (vin[i] - v[i - 1]) / (t[i] - t[i - 1])
                near = abs(vin[i] - v[i - 1]) <= CLAMP_THRESHOLD
            m[i] = 0.0 if (mode == "maya_clamped" and near) else s
            continue
        py, y, ny = v[i - 1], vin[i], vin[i + 1]
        px, x, nx = t[i - 1], t[i], t[i + 1]
        s = (ny - py) / (nx - px)
        if mode == "maya_spline":
            m[i] = s
        elif mode == "maya_clamped":
            near = abs(y - py) <= CLAMP_THRESHOLD or abs(ny - y) <= CLAMP_THRESHOLD
            m[i] = 0.0 if near else s
        else:
            p3 = 3.0 * (y - py) / (x - px)
            n3 = 3.0 * (ny - y) / (nx - x)
            if _sign(p3) != _sign(n3) or _sign(s) != _sign(n3):
                m[i] = 0.0
            elif n3 >= 0:
                m[i] = min(s, n3, p3)
            else:
                m[i] = max(s, n3, p3)
    return m


def resolve_maya(keys: Sequence[Key], t: np.ndarray, v: np.ndarray, vin: np.ndarray, hin: np.ndarray,
                 hout: np.ndarray) -> None:
    r"""Fill the handles of every side whose mode is one of Maya's, in place.

    Parameters
    ----------
    keys : sequence of Key
        The curve's keys.
    t, v, vin : numpy.ndarray
        Their times, values and arriving values (:func:`~motioncurves.keys.key_columns`).
    hin, hout : numpy.ndarray
        The (n, 2) in and out handle offsets, written in place.

    Notes
    -----
    The slopes of :func:`maya_slopes`, with handles a third of the adjacent interval in time
    (AnimX: the control points are the key plus or minus a third of the tangent vector), in
    weighted and non-weighted curves alike: :math:`out_i = (h_i/3,\ m_i h_i/3)`,
    :math:`in_i = (-h_{i-1}/3,\ -m_i h_{i-1}/3)`.

    References
    ----------
    .. [1] Autodesk Maya help, "Tangent types" (spline, clamped, auto, plateau).
    .. [2] Autodesk AnimX, ``autoTangent`` and the clamped and spline tangents,
       https://github.com/Autodesk/animx

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> from motioncurves.keys import key_columns
    >>> from motioncurves.tangents.maya import resolve_maya
    >>> keys = [mc.Key(0, 0.0, tangent="maya_spline"), mc.Key(1, 2.0, tangent="maya_spline"),
    ...         mc.Key(3, 1.0, tangent="maya_spline")]
    >>> c = key_columns(keys)
    >>> hin, hout = np.full((3, 2), np.nan), np.full((3, 2), np.nan)
    >>> resolve_maya(keys, c.t, c.v, c.vin, hin, hout)
    >>> hin[1], hout[1]
    (array([-0.33333333, -0.11111111]), array([0.66666667, 0.22222222]))
    """
    n = len(keys)
    cache: dict[str, np.ndarray] = {}
    for i, k in enumerate(keys):
        for side, mode in (("in", k.tangent[0]), ("out", k.tangent[1])):
            if mode not in MAYA_MODES:
                continue
            if mode not in cache:
                cache[mode] = maya_slopes(mode, t, v, vin)
            m = float(cache[mode][i])
            if n == 1:
                h = 1.0
            elif side == "in":
                h = t[i] - t[i - 1] if i > 0 else t[1] - t[0]
            else:
                h = t[i + 1] - t[i] if i + 1 < n else t[i] - t[i - 1]
            if side == "in":
                hin[i] = (-h / 3.0, -m * h / 3.0)
            else:
                hout[i] = (h / 3.0, m * h / 3.0)
