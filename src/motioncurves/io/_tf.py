"""usd-core's own diagnostics, kept from the user: only motioncurves' one-line messages reach them.

usd-core reports through Tf: warnings and status messages printed on stderr by its C++ diagnostic
manager ("TsSpline inner looping is deprecated", "Upgrading crate file </tmp/.x.usdc.abc.usdc> ...",
which names our temporary files), Python ``FutureWarning``s from its bindings, and errors raised as
``pxr.Tf.ErrorException`` whose text is a chain of ``Error in 'pxrInternal_v0_26_11__pxrReserved__::
...' at line N in file /opt/USD/...`` locations. :func:`quiet` runs a reader or writer with all of
them captured (``Tf.DiagnosticTrap`` where usd-core has it, else the process's stderr redirected
for the call) and discarded; :func:`message` turns a Tf error into the commentary alone.
"""

from __future__ import annotations

import contextlib
import functools
import os
import re
import sys
import tempfile
import warnings
from collections.abc import Callable, Iterator
from typing import Any, TypeVar

__all__ = ["quiet", "quieted", "message"]

F = TypeVar("F", bound=Callable[..., Any])

#: a Tf diagnostic's source location, as ErrorException's text spells it
_LOCATION = re.compile(r"(Error|Warning|Status|Coding Error|Runtime Error) in '[^']*' at line \d+ in file \S+ : ")


def message(error: BaseException) -> str:
    """The commentary of a Tf error (its messages joined, no ``pxrInternal_...`` locations)."""
    parts = [str(getattr(a, "commentary", "") or "").strip() for a in getattr(error, "args", ())]
    parts = [p for p in parts if p]
    if not parts:
        parts = [_LOCATION.sub("", str(error)).strip()]
    # the first is the cause; later ones ("Failed to open layer @x@") repeat what the caller says
    text = " ".join(parts[0].split()).strip("'")
    text = re.sub(r"pxrInternal_v\d+_\d+(_\d+)?__pxrReserved__::", "", text)
    return text[:300]


@contextlib.contextmanager
def quiet() -> Iterator[None]:
    """Capture and drop usd-core's warnings, statuses and unraised errors for the block."""
    try:
        from pxr import Tf
    except ImportError:  # pragma: no cover - no usd-core: nothing to quieten
        yield
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        trap_type = getattr(Tf, "DiagnosticTrap", None)
        if trap_type is not None:
            with trap_type() as trap:
                try:
                    yield
                finally:
                    trap.Clear()
            return
        with _stderr_dropped():  # pragma: no cover - usd-core without Tf.DiagnosticTrap
            yield


@contextlib.contextmanager
def _stderr_dropped() -> Iterator[None]:  # pragma: no cover - older usd-core only
    """The process's stderr (file descriptor 2, where Tf prints) sent to a scratch file."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as scratch:
        os.dup2(scratch.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def quieted(file_arg: int) -> Callable[[F], F]:
    """``func`` run under :func:`quiet`; a Tf error it lets through becomes a one-line
    :class:`~motioncurves.errors.FormatError` naming the file (positional argument ``file_arg``)."""

    def wrap(func: F) -> F:
        @functools.wraps(func)
        def run(*args: Any, **kw: Any) -> Any:
            with quiet():
                try:
                    return func(*args, **kw)
                except Exception as e:
                    if type(e).__name__ != "ErrorException" or not type(e).__module__.startswith("pxr"):
                        raise
                    from ..errors import FormatError

                    file = args[file_arg] if len(args) > file_arg else kw.get("path")
                    raise FormatError(f"USD: {message(e)}", file=None if file is None else str(file)) from None

        return run  # type: ignore[return-value]

    return wrap
