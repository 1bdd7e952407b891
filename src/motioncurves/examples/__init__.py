"""The example clips that ship inside the package (``motioncurves/examples/*.json``).

They open from any working directory: :func:`path` gives a file's location in the installed
package and :func:`load` (``motioncurves.load_example``) reads it with the package's own reader.

>>> import motioncurves as mc
>>> mc.examples.names()
('blinking_light', 'bouncing_ball', 'camera_move', 'rotating_prop', 'walk_cycle')
>>> mc.load_example("bouncing_ball").names
('ball.tx', 'ball.ty', 'ball.sy')
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..clip import Clip

__all__ = ["names", "path", "load"]


def _folder() -> Path:
    return Path(str(resources.files(__name__)))


def names() -> tuple[str, ...]:
    """The names of the bundled example clips, sorted.

    Returns
    -------
    tuple of str
        Each name without its ``.json`` suffix, as :func:`path` and :func:`load` take it.

    Notes
    -----
    The examples are the files ``motioncurves/examples/*.json`` of the installed package (package
    data of the wheel and the sdist), found with :mod:`importlib.resources`, so they do not depend
    on the working directory or on a checkout of the repository.

    References
    ----------
    .. [1] The file format: ``docs/format.md``.

    Examples
    --------
    >>> from motioncurves.examples import names
    >>> "walk_cycle" in names()
    True
    """
    return tuple(sorted(p.stem for p in _folder().glob("*.json")))


def path(name: str) -> Path:
    """The file of the bundled example clip ``name`` (``"bouncing_ball"`` or ``"bouncing_ball.json"``).

    Parameters
    ----------
    name : str
        One of :func:`names`, with or without the ``.json`` suffix.

    Returns
    -------
    pathlib.Path
        The example's JSON file inside the installed package.

    Raises
    ------
    ValueError
        ``name`` is not a bundled example (the message lists those there are).
    TypeError
        ``name`` is not a string.

    Notes
    -----
    The path points into the installed package; copy the file before editing it.

    References
    ----------
    .. [1] The file format: ``docs/format.md``.

    Examples
    --------
    >>> from motioncurves.examples import path
    >>> path("bouncing_ball").name
    'bouncing_ball.json'
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {type(name).__name__}")
    stem = name[:-5] if name.endswith(".json") else name
    known = names()
    if stem not in known:
        raise ValueError(f"no bundled example {name!r}; the examples are {', '.join(known)}")
    return _folder() / f"{stem}.json"


def load(name: str) -> Clip:
    """The bundled example clip ``name``, read with :func:`motioncurves.load`.

    Parameters
    ----------
    name : str
        One of :func:`names`, with or without the ``.json`` suffix.

    Returns
    -------
    Clip
        The clip.

    Raises
    ------
    ValueError
        ``name`` is not a bundled example.
    TypeError
        ``name`` is not a string.

    Notes
    -----
    ``motioncurves.load_example(name)`` is this function; it equals
    ``motioncurves.load(motioncurves.examples.path(name))``.

    References
    ----------
    .. [1] The file format: ``docs/format.md``.

    Examples
    --------
    >>> from motioncurves.examples import load
    >>> clip = load("bouncing_ball")
    >>> clip.sample([0, 6, 12]).shape
    (3, 3)
    """
    from ..format import load as load_file

    if not isinstance(name, str):
        raise TypeError(f"name must be a string, got {type(name).__name__}")
    return load_file(path(name))
