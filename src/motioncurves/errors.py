"""The error every user-facing check raises: :class:`FormatError`, a ValueError that knows where;
and :class:`MissingExtra`, the ImportError of a feature whose optional dependency is not installed.

Its message reads ``FILE: channel NAME, key I, field F: what was found and what was expected``,
with the parts that are known. Lower layers (keys, curves) raise it with the key index and field;
the loader adds the file and channel with :meth:`FormatError.within`. :class:`UserError` and
:class:`UsageError` are the command-line verbs' own mistakes (exit 1 and exit 2); they live here, not
in the command line, so that library modules (``batch``, ``io``) can raise them without importing it.
"""

from __future__ import annotations

import errno
import os
from types import ModuleType

__all__ = ["FormatError", "MissingExtra", "MissingFile", "UsageError", "UserError", "require", "shown"]


class FormatError(ValueError):
    """Invalid motion-curve data, with its place: file, channel, key index and field.

    Parameters
    ----------
    message : str
        What was found and what was expected.
    file : str, optional
        The file the data came from.
    channel : str, optional
        The channel's name.
    key : int, optional
        The key's index in its channel (0-based).
    field : str, optional
        The field's name as the file format spells it (``"in"``, ``"interp"``, ``"t"``).

    Notes
    -----
    ``str(error)`` reads ``FILE: channel NAME, key I, field F: message``, with the parts that are
    known; the command line prints exactly that line and exits 1. A ``ValueError``, so code that
    catches bad values keeps working. Lower layers raise it knowing the key and field; the layer
    that knows the file or channel adds it with :meth:`within`.

    References
    ----------
    .. [1] The motioncurves file format, ``docs/format.md`` (the field names used here).

    Examples
    --------
    >>> from motioncurves.errors import FormatError
    >>> e = FormatError("times must increase", key=3, field="t")
    >>> str(e.within(file="shot.json", channel="cam.tx"))
    'shot.json: channel cam.tx, key 3, field t: times must increase'
    """

    def __init__(self, message: str, *, file: str | None = None, channel: str | None = None,
                 key: int | None = None, field: str | None = None) -> None:
        self.message = message
        self.file = file
        self.channel = channel
        self.key = key
        self.field = field
        super().__init__(str(self))

    def __str__(self) -> str:
        where = []
        if self.channel is not None:
            where.append(f"channel {self.channel}")
        if self.key is not None:
            where.append(f"key {self.key}")
        if self.field is not None:
            where.append(f"field {self.field}")
        text = ", ".join(where)
        text = f"{text}: {self.message}" if text else self.message
        return f"{self.file}: {text}" if self.file else text

    def within(self, *, file: str | None = None, channel: str | None = None) -> FormatError:
        """The same error with the file and/or channel filled in where still unknown.

        Parameters
        ----------
        file, channel : str, optional
            The place to add; a place the error already names is kept.

        Returns
        -------
        FormatError
            A new error (this one is unchanged).
        """
        return FormatError(self.message, file=self.file or file,
                           channel=self.channel if self.channel is not None else channel,
                           key=self.key, field=self.field)


class MissingFile(FormatError, FileNotFoundError):
    """An input file that does not exist: a :class:`FormatError` and a ``FileNotFoundError``.

    Parameters
    ----------
    message : str, optional
        What was found (default ``"no such file"``).
    file : str, optional
        The file that was asked for.
    channel : str, optional
        The channel's name, where one is known.
    key : int, optional
        The key's index, where one is known.
    field : str, optional
        The field's name, where one is known.

    Notes
    -----
    ``str(error)`` reads ``FILE: no such file``, as every :class:`FormatError`, and the command
    line prints that line and exits 1. Both a ``ValueError`` (through :class:`FormatError`) and an
    ``OSError`` (``errno`` is ``ENOENT``, ``filename`` the file), so ``except FileNotFoundError``
    catches a missing input as it catches ``open``'s, and ``except ValueError`` keeps working.

    References
    ----------
    .. [1] Python documentation, "Built-in Exceptions: OSError, FileNotFoundError",
       https://docs.python.org/3/library/exceptions.html#FileNotFoundError

    Examples
    --------
    >>> import motioncurves as mc
    >>> try:
    ...     mc.load("no-such-take.json")
    ... except FileNotFoundError as e:
    ...     print(e)
    no-such-take.json: no such file
    """

    def __init__(self, message: str = "no such file", *, file: str | None = None, channel: str | None = None,
                 key: int | None = None, field: str | None = None) -> None:
        super().__init__(message, file=file, channel=channel, key=key, field=field)
        self.errno = errno.ENOENT
        self.strerror = os.strerror(errno.ENOENT)
        self.filename = file

    def within(self, *, file: str | None = None, channel: str | None = None) -> MissingFile:
        """The same error with the file and/or channel filled in where still unknown.

        Parameters
        ----------
        file, channel : str, optional
            The place to add; a place the error already names is kept.

        Returns
        -------
        MissingFile
            A new error (this one is unchanged), still a ``FileNotFoundError``.
        """
        return MissingFile(self.message, file=self.file or file,
                           channel=self.channel if self.channel is not None else channel,
                           key=self.key, field=self.field)


class MissingExtra(ImportError):
    """A feature needs an optional dependency that is not installed.

    The message is one line naming the command that installs it, e.g. ``plotting needs
    matplotlib, which is not installed: pip install 'motioncurves[plot]'``; the CLI prints it and
    exits 1.

    Parameters
    ----------
    feature : str
        What the user asked for ("plotting", "the graph editor", "reading glTF").
    module : str
        The module that could not be imported.
    extra : str
        The extra of ``motioncurves`` that installs it (``plot``, ``editor``, ``gltf``...).

    Notes
    -----
    A subclass of ``ImportError`` (with ``name`` the missing module), so ``except ImportError``
    catches it. The extras are listed in ``pyproject.toml``; ``[all]`` installs every feature.

    References
    ----------
    .. [1] Python Packaging User Guide, "Dependency specifiers: extras",
       https://packaging.python.org/en/latest/specifications/dependency-specifiers/

    Examples
    --------
    >>> from motioncurves.errors import MissingExtra
    >>> print(MissingExtra("plotting", "matplotlib", "plot"))
    plotting needs matplotlib, which is not installed: pip install 'motioncurves[plot]'
    """

    def __init__(self, feature: str, module: str, extra: str | None) -> None:
        self.feature = feature
        self.extra = extra
        if extra is None:  # a dependency of the core that an embedded Python (Blender's) may lack
            top = module.split(".")[0]
            text = (f"{feature} needs {top}, which is not installed: pip install {top} (Blender's Python has no "
                    f"{top}: run it outside Blender)")
        else:
            text = f"{feature} needs {module}, which is not installed: pip install 'motioncurves[{extra}]'"
        super().__init__(text, name=module)


class UserError(Exception):
    """A mistake of the user's that is not in a file's data (a bad option value, a missing channel).

    Notes
    -----
    The command line prints ``str(error)`` as one line on stderr and exits 1. Raised by the verbs'
    library code (:mod:`motioncurves.batch`, the io verbs) as well as by the command line itself,
    which is why it is defined here and not in :mod:`motioncurves.cli` (which re-exports it).

    References
    ----------
    .. [1] The GNU C Library manual, "Exit Status",
       https://www.gnu.org/software/libc/manual/html_node/Exit-Status.html

    Examples
    --------
    >>> from motioncurves.errors import UserError
    >>> str(UserError("--workers must be >= 1"))
    '--workers must be >= 1'
    """


class UsageError(UserError):
    """A mistake in how a verb was called (a missing OUT, options that exclude each other).

    Notes
    -----
    The command line prints the verb's usage and this one line and exits 2, as argparse does for
    its own usage errors. A :class:`UserError`, so code that catches user errors catches it too.

    References
    ----------
    .. [1] Python documentation, ``argparse.ArgumentParser.error``,
       https://docs.python.org/3/library/argparse.html#argparse.ArgumentParser.error

    Examples
    --------
    >>> from motioncurves.errors import UsageError, UserError
    >>> issubclass(UsageError, UserError)
    True
    """


def require(module: str, extra: str | None, feature: str) -> ModuleType:
    """Import an optional dependency, or raise :class:`MissingExtra` naming its extra.

    Parameters
    ----------
    module : str
        The module to import (``"matplotlib"``, ``"pxr.Ts"``).
    extra : str or None
        The extra that installs it; None for a dependency of the core (scipy) that an embedded
        Python such as Blender's lacks.
    feature : str
        What needs it, for the message.

    Returns
    -------
    module
        The imported module.

    Raises
    ------
    MissingExtra
        When the module (or something it needs) cannot be imported.

    Notes
    -----
    Every optional import of the library goes through here, so a missing dependency is always
    the same one line, never a traceback from deep inside a feature.

    References
    ----------
    .. [1] :mod:`importlib` (``import_module``), the Python standard library.

    Examples
    --------
    >>> from motioncurves.errors import require
    >>> require("numpy", "core", "arrays").__name__
    'numpy'
    >>> try:
    ...     require("no_such_module", "plot", "drawing")
    ... except ImportError as error:
    ...     print(error)
    drawing needs no_such_module, which is not installed: pip install 'motioncurves[plot]'
    """
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError as e:  # (also: installed, but something it needs is not: the extra mends it)
        raise MissingExtra(feature, module, extra) from e


def shown(x: object) -> str:
    """``repr(x)`` as a Python user reads it: numpy scalars as the Python numbers they hold.

    Parameters
    ----------
    x : object
        A value to name in a message.

    Returns
    -------
    str
        ``repr(x.item())`` for a numpy scalar (``1.5``, not ``np.float64(1.5)``, numpy 2's repr),
        ``repr(x)`` otherwise.

    Notes
    -----
    Error messages name the value the caller gave; numpy 2 spells its scalars with their type
    (``np.float64(nan)``), which reads as noise in a one-line message.

    References
    ----------
    .. [1] NEP 51, "Changing the representation of NumPy scalars", https://numpy.org/neps/nep-0051-scalar-representation.html

    Examples
    --------
    >>> from motioncurves.errors import shown
    >>> import numpy as np
    >>> shown(np.float64(2.5)), shown(np.int64(3)), shown("a")
    ('2.5', '3', "'a'")
    """
    import numpy as np

    return repr(x.item()) if isinstance(x, np.generic) else repr(x)
