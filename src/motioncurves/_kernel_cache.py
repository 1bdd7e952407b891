"""Where the compiled kernels of :mod:`motioncurves._kernels` are cached (imports numba).

numba's own rule (``cache=True``) takes the first of: ``NUMBA_CACHE_DIR``, the ``__pycache__``
beside the source if it is writable, the user's cache directory (``~/.cache/numba``) if it is
writable, and raises "no locator available" when none is. This module keeps that order and adds
two places, so that the kernels compile once and load from then on wherever that is possible:

* after the writable ``__pycache__``: the same ``__pycache__`` **read-only**, when it already holds
  this function's index (a package pre-compiled by ``motioncurves warmup`` at image build time,
  installed read-only): loaded, never written;
* last: a private directory in the temporary directory, ``$TMPDIR/motioncurves-UID/numba``
  (created mode 0700, refused unless it is a directory owned by this user that no one else may
  write: a cache file is code).

With none of them :func:`function_cache` raises, and the kernels compile in memory, once per
process. A failed write to the cache (a read-only location whose index was stale) is not an
error: the compiled code is then kept in memory only.
"""

from __future__ import annotations

import glob
import os
import stat
import tempfile
from typing import Any

from numba.core import caching


class _ReadOnlyInTree(caching.InTreeCacheLocator):
    """The ``__pycache__`` beside the source, read-only, holding this function's index."""

    @classmethod
    def from_function(cls, py_func: Any, py_file: str) -> Any:
        if not os.path.exists(py_file):
            return None
        self = cls(py_func, py_file)
        mod = os.path.splitext(os.path.basename(py_file))[0]
        qual = getattr(py_func, "__qualname__", py_func.__name__).replace("<locals>", "").replace(".", "_")
        pattern = os.path.join(glob.escape(self.get_cache_path()), f"{mod}.{qual}-*.nbi")
        return self if glob.glob(pattern) else None

    def ensure_cache_path(self) -> None:  # read-only: nothing to create
        return None


def private_root() -> str:
    """``$TMPDIR/motioncurves-UID``: this user's own directory (see the module docstring)."""
    uid = os.getuid() if hasattr(os, "getuid") else 0
    return os.path.join(tempfile.gettempdir(), f"motioncurves-{uid}")


class _PrivateTemp(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):  # type: ignore[misc]
    """A cache directory of this user's in the temporary directory (mode 0700, checked)."""

    def __init__(self, py_func: Any, py_file: str) -> None:
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._root = private_root()
        self._cache_path = os.path.join(self._root, "numba", self.get_suitable_cache_subpath(py_file))

    def get_cache_path(self) -> str:
        return self._cache_path

    def ensure_cache_path(self) -> None:
        try:
            os.mkdir(self._root, 0o700)
        except FileExistsError:
            pass
        st = os.lstat(self._root)
        if not stat.S_ISDIR(st.st_mode) or st.st_mode & 0o022 or (hasattr(os, "getuid")
                                                                   and st.st_uid != os.getuid()):
            raise OSError(f"{self._root} is not a private directory of this user")
        super().ensure_cache_path()


def _locators() -> list[Any]:
    order = list(caching.CacheImpl._locator_classes)
    at = order.index(caching.InTreeCacheLocator) + 1 if caching.InTreeCacheLocator in order else len(order)
    return [*order[:at], _ReadOnlyInTree, *order[at:], _PrivateTemp]


class _Impl(caching.CompileResultCacheImpl):  # type: ignore[misc]
    _locator_classes = _locators()


class _FunctionCache(caching.FunctionCache):  # type: ignore[misc]
    _impl_class = _Impl

    def save_overload(self, sig: Any, data: Any) -> None:
        try:
            super().save_overload(sig, data)
        except OSError:  # a read-only location: the compiled code stays in memory
            pass


def function_cache(py_func: Any) -> Any:
    """numba's on-disk cache for ``py_func`` at the first usable location (see above); raises
    RuntimeError ("no locator available") when there is none."""
    return _FunctionCache(py_func)
