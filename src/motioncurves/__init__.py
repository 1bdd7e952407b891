"""motioncurves: animation motion curves — keys, tangents, splines, one engine, interchange.

>>> import motioncurves as mc
>>> clip = mc.load_example("bouncing_ball")     # or mc.load(path) for a file of yours
>>> clip.sample([0, 12, 24]).shape
(3, 3)
"""

from __future__ import annotations

from . import examples, io
from .bspline import BSplineCurve
from .clip import Clip
from .curve import Curve
from .errors import FormatError, MissingFile
from .examples import load as load_example
from .extrapolation import Extrapolation
from .format import load, loads, save
from .keys import Key
from .piecewise import Piecewise, SegmentTable, evaluate
from .quaternion import QuaternionCurve, QuaternionKey

__version__ = "0.2.0"


def warmup(wait: bool = True) -> bool:
    """Load the compiled evaluation kernels now, so that the first large evaluation is fast.

    Without this, the first call of at least ~2^18 samples (or once the numpy path has taken a
    while) starts loading the kernels in the background, and calls take the numpy path until
    they are ready. ``warmup()`` at the start of a program makes every later call use them.
    It is the in-program form of the ``motioncurves warmup`` command.

    Parameters
    ----------
    wait : bool, default True
        Wait until the kernels are loaded (compiling them into the cache first if this
        installation has never compiled them: 10-20 s once; loading from the cache takes
        0.3-0.8 s). With False, start loading them in a background thread and return at once.

    Returns
    -------
    bool
        True when the kernels are available now (with ``wait=False``: already loaded), False
        when they are disabled (``MOTIONCURVES_NO_NUMBA``), numba is missing, loading failed or
        (``wait=False``) the load is still under way.

    Notes
    -----
    Idempotent and thread safe: a load already under way is joined, not repeated. Results do
    not depend on it: the kernels and the numpy path agree to 1e-12. Whether they are loaded,
    and what loading cost, is ``motioncurves._kernels.stats()``.

    References
    ----------
    .. [1] Numba, caching compiled functions,
       https://numba.readthedocs.io/en/stable/developer/caching.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> ok = mc.warmup()          # True where numba is installed and the kernels are enabled
    >>> mc.warmup(wait=False) == ok
    True
    """
    from . import _kernels

    if wait:
        return _kernels.load()
    _kernels.start()
    return bool(_kernels.stats()["loaded"])


def widget(clip: Clip | str, **kw: object) -> object:
    """The curve editor in a notebook: a widget showing ``clip`` in the cell's output.

    The same graph editor, dope sheet and 3-D preview as ``motioncurves edit``, with the kernel
    as the server (:class:`motioncurves.editor.notebook.CurveEditorWidget`). Needs the
    ``[widget]`` extra (anywidget).

    Parameters
    ----------
    clip : Clip or str or os.PathLike
        The clip to edit, or a motioncurves JSON file to open (saved as the editor saves).
    **kw
        ``name`` (the title shown for a clip without a file) and ``height`` (CSS pixels).

    Returns
    -------
    CurveEditorWidget
        The widget: ``w.clip`` (the clip given, then each clip its edits make), ``w.time`` (the
        playhead, in the clip's time unit), ``w.selection``, ``w.save(path)``, ``w.undo()``.

    Raises
    ------
    motioncurves.errors.MissingExtra
        When anywidget is not installed.

    Notes
    -----
    Every edit in the widget is answered in the kernel by the editor server's own operations
    (:mod:`motioncurves.editor.service`, :mod:`motioncurves.edit`): the front end only draws.
    Clips are immutable, so ``w.clip`` is never a copy: it is the object given or assigned, or
    the new clip an edit made; observers of ``"clip"`` (``w.observe(fn, "clip")``) hear of each.

    References
    ----------
    .. [1] anywidget, https://anywidget.dev

    Examples
    --------
    >>> import motioncurves as mc
    >>> w = mc.widget(mc.load("examples/bouncing_ball.json"))   # doctest: +SKIP
    >>> w.time = 12.5                                           # doctest: +SKIP
    """
    from .errors import require

    require("anywidget", "widget", "the notebook editor")
    from .editor.notebook import widget as make

    return make(clip, **kw)  # type: ignore[arg-type]


__all__ = [
    "BSplineCurve", "Clip", "Curve", "Extrapolation", "FormatError", "Key", "MissingFile", "Piecewise",
    "QuaternionCurve", "QuaternionKey", "SegmentTable", "evaluate", "examples", "io", "load", "load_example", "loads",
    "save", "warmup", "widget",
    "__version__",
]
