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

__all__ = ["quiet", "quieted", "message", "import_pxr"]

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
    text = _readable_parse_error(text)
    text = re.sub(r"pxrInternal_v\d+_\d+(_\d+)?__pxrReserved__::", "", text)
    return text[:300]


#: a text-format parse error: ``FILE:LINE:COL: parse error matching GRAMMAR at 'TOKEN' in <PATH>``
_PARSE = re.compile(r"^(?P<file>.*?):(?P<line>\d+):(?P<col>\d+): (?:parse error matching (?P<grammar>.*?)|"
                    r"(?P<reason>Expected .*?)) at '(?P<token>.*?)' in <(?P<path>[^<>]*)>$", re.S)
#: parser rules that only glue others together (the rule the user's text breaks is inside them)
_GLUE = re.compile(r"Sequence|Padding|Separator|Assignment|Space|Newline|Comment|Seq$|List|^Utf8|Eol")


def _rule_words(grammar: str) -> str:
    """A pegtl grammar type (``seq<pad<StatementSequenceOf<SplineKnotParam>, ...>>``) as the words
    of the first rule of usd's text-format parser that is not glue: "a spline knot param"."""
    rules = [r for r in re.findall(r"Sdf_TextFileFormatParser::(\w+)", grammar) if not _GLUE.search(r)]
    if rules:
        name = re.sub(r"^Keyword", "", rules[0])
        words = " ".join(w.lower() for w in re.findall(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|\d+", name))
        return words if words.endswith("s") else "a " + words
    if "eof" in grammar:
        return "the end of the file"
    if "one<'\"'>" in grammar or "one<'\\\"'>" in grammar:
        return "a closing quote"
    if "Digit" in grammar or "digit" in grammar:
        return "a digit"
    return "valid .usda text"


def _ends_open(file: str, line: int) -> bool:
    """Whether a text file's error on ``line`` is where it ends, inside an open ``{``/``(``/``[``
    (a truncated file: the parser met the end before the closing bracket)."""
    try:
        with open(file, encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError:
        return False
    last = len(text.rstrip().splitlines())
    opened = sum(text.count(c) for c in "{([") - sum(text.count(c) for c in "})]")
    return line >= last and opened > 0


def _readable_parse_error(text: str) -> str:
    """usd-core's text-format parse error as one readable line: the line and column, whether the
    file ends there (truncated), what the parser expected in plain words (not pegtl's template
    names) and the prim path it was in; other messages are returned as they are."""
    m = _PARSE.match(text)
    if m is None:
        return text
    path = m["path"]
    line, col = int(m["line"]), int(m["col"])
    expected = _rule_words(m["grammar"]) if m["grammar"] is not None else m["reason"][len("Expected "):]
    where = f"line {line}, column {col}"
    if not m["token"] or _ends_open(m["file"], line):  # the file stops inside a statement
        return f"{where}: truncated: the file ends inside <{path}> (expected {expected})"
    return f"{where}: parse error in <{path}>: expected {expected} at {m['token'][:20]!r}"


_IMPORTED = False


def import_pxr() -> None:
    """Import the usd-core modules motioncurves uses (``Tf``, ``Sdf``, ``Usd``, ``Ts``), once.

    The first import waits while the evaluation kernels' background load imports numba
    (:data:`motioncurves._kernels.NATIVE_IMPORT_LOCK`): the two native imports at once, in two
    threads, deadlock. Raises ImportError where usd-core is not installed.
    """
    global _IMPORTED
    if _IMPORTED:
        return
    from .._kernels import NATIVE_IMPORT_LOCK

    with NATIVE_IMPORT_LOCK:
        from pxr import Sdf, Tf, Ts, Usd  # type: ignore[import-untyped]  # noqa: F401
    _IMPORTED = True


@contextlib.contextmanager
def quiet() -> Iterator[None]:
    """Capture and drop usd-core's warnings, statuses and unraised errors for the block."""
    try:
        import_pxr()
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
