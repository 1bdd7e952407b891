"""motioncurves: animation motion curves — keys, tangents, splines, one engine, interchange.

>>> import motioncurves as mc
>>> clip = mc.load("examples/bouncing_ball.json")      # doctest: +SKIP
>>> clip.sample([0, 12, 24]).shape                     # doctest: +SKIP
(3, 3)
"""

from __future__ import annotations

from . import io
from .clip import Clip
from .curve import Curve
from .errors import FormatError
from .extrapolation import Extrapolation
from .format import load, loads, save
from .keys import Key
from .piecewise import Piecewise, SegmentTable, evaluate
from .quaternion import QuaternionCurve, QuaternionKey

__version__ = "0.2.0"

__all__ = [
    "Clip", "Curve", "Extrapolation", "FormatError", "Key", "Piecewise", "QuaternionCurve", "QuaternionKey",
    "SegmentTable", "evaluate", "io", "load", "loads", "save", "__version__",
]
