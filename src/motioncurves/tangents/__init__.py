"""Handle resolution: from each key's tangent modes to concrete handle offsets.

:func:`resolve` returns the resolved ``in`` and ``out`` handles of every key as two (n, 2) arrays
of offsets (dt, dv) from the key point. Each family of modes lives in its own module:

* :mod:`.explicit`: ``free``, ``aligned``, ``vector``, ``flat``;
* :mod:`.classic`: ``catmull_rom``, ``cardinal``, ``tcb``, ``monotone``, ``natural``, ``plateau``
  (handles a third of the adjacent interval, so segments are polynomials in t);
* :mod:`.blender`: Blender's ``auto`` and ``auto_clamped`` with both auto-smoothing modes and
  cycle-aware end keys.

They run in that order: automatic handles may depend on the neighbours' resolved handles.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..extrapolation import Extrapolation
from ..keys import BLENDER_TANGENTS, CLASSIC_TANGENTS, MAYA_TANGENTS, Key, KeyColumns, key_columns
from . import explicit

__all__ = ["resolve"]

_HOLD = Extrapolation()


def resolve(
    keys: Sequence[Key],
    *,
    pre: Extrapolation = _HOLD,
    post: Extrapolation = _HOLD,
    auto_smoothing: str = "continuous_acceleration",
    columns: KeyColumns | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    r"""The resolved in and out handle offsets of every key of a curve, whatever the tangent modes.

    Parameters
    ----------
    keys : sequence of Key
        The curve's keys, strictly increasing in time.
    pre, post : Extrapolation, default Extrapolation()
        The curve's extrapolation (end-key rules and cycle-aware handles depend on it).
    auto_smoothing : {"continuous_acceleration", "none"}, default "continuous_acceleration"
        Blender's auto handle smoothing for ``auto``/``auto_clamped`` keys.
    columns : KeyColumns, optional
        The keys' columns, if the caller has them (:func:`~motioncurves.keys.key_columns`).

    Returns
    -------
    hin, hout : numpy.ndarray
        Shape (n, 2) each: the offsets :math:`(\Delta t, \Delta v)` of the in handles
        (:math:`\Delta t \le 0`) and out handles (:math:`\Delta t \ge 0`) from the key points.

    Notes
    -----
    The families run in order, since automatic handles may depend on their neighbours' resolved
    handles: explicit modes (:mod:`.explicit`), the classic spline modes (:mod:`.classic`),
    Maya's (:mod:`.maya`), Blender's automatic handles (:mod:`.blender`), then aligned pairs are
    made collinear (:func:`.explicit.align`). The continuity each mode guarantees at a key is
    stated in its module: :math:`C^1` for every automatic mode, :math:`C^2` for ``natural`` and
    for Blender's continuous acceleration where no clamp acts, :math:`C^0` for ``tcb`` with
    :math:`C \ne 0`, ``vector`` and ``flat``.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011
       (tangents of interpolating splines).
    .. [2] Blender manual, "F-Curves: Handle Types",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/properties.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.tangents import resolve
    >>> hin, hout = resolve([mc.Key(0, 0.0, tangent="vector"), mc.Key(3, 3.0, tangent="vector")])
    >>> hin, hout
    (array([[-1., -1.],
           [-1., -1.]]), array([[1., 1.],
           [1., 1.]]))
    """
    n = len(keys)
    cols = key_columns(keys) if columns is None else columns
    t, v, vin = cols.t, cols.v, cols.vin
    hin = np.full((n, 2), np.nan)
    hout = np.full((n, 2), np.nan)
    modes = set(cols.m_in.tolist()) | set(cols.m_out.tolist())
    explicit.resolve_explicit(keys, t, v, vin, hin, hout, cols.m_in, cols.m_out)
    if modes & set(CLASSIC_TANGENTS):
        from . import classic

        classic.resolve_classic(keys, t, v, vin, hin, hout, pre=pre, post=post)
    if modes & set(MAYA_TANGENTS):
        from . import maya

        maya.resolve_maya(keys, t, v, vin, hin, hout)
    # Blender's handle pass also touches vector sides (re-solved where they bound a smoothing run,
    # mirrored at curve ends) and aligned sides next to vector ones; it returns early otherwise.
    if modes & set(BLENDER_TANGENTS) or "vector" in modes:
        from . import blender

        blender.resolve_auto(keys, t, v, vin, hin, hout, pre=pre, post=post, smoothing=auto_smoothing,
                             modes=(cols.m_in, cols.m_out))
    explicit.align(keys, hin, hout, cols.m_in, cols.m_out)
    return hin, hout
