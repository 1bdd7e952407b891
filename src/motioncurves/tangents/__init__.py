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
    """Resolved (in, out) handle offsets, each of shape (n, 2), for every key of a curve.

    ``columns`` are the keys' columns if the caller has them (:func:`~motioncurves.keys.key_columns`).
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
