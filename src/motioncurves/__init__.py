"""motioncurves: animation motion curves — keys, tangents, splines, one engine, interchange.

>>> import motioncurves as mc
>>> clip = mc.load_example("bouncing_ball")     # or mc.load(path) for a file of yours
>>> clip.sample([0, 12, 24]).shape
(3, 3)
"""

from __future__ import annotations

from . import examples, io
from .clip import Clip
from .curve import Curve
from .errors import FormatError
from .examples import load as load_example
from .extrapolation import Extrapolation
from .format import load, loads, save
from .keys import Key
from .piecewise import Piecewise, SegmentTable, evaluate
from .quaternion import QuaternionCurve, QuaternionKey

__version__ = "0.2.0"

__all__ = [
    "Clip", "Curve", "Extrapolation", "FormatError", "Key", "Piecewise", "QuaternionCurve", "QuaternionKey",
    "SegmentTable", "evaluate", "examples", "io", "load", "load_example", "loads", "save", "__version__",
]
