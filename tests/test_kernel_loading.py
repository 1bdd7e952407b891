"""When and where the compiled kernels load (motioncurves._kernels, docs/performance.md).

Each test runs a fresh Python process on a private copy of the package, so that its numba cache
(the copy's ``__pycache__``) starts empty, as on a fresh install:

* a cold cache: the first large call takes the numpy path at once, measured, while a child
  process compiles into the cache; then the kernels load and give the in-process kernels'
  results bit for bit; ``motioncurves warmup`` then loads them from that cache;
* that cache read-only (a read-only bind mount over the package, HOME and TMPDIR, as in a
  container image built with ``motioncurves warmup``): the kernels load from it without
  compiling, and give identical results;
* nothing writable at all: they compile in memory, ``fast=True`` works, and the first call does
  not wait for that compile either.

The two cold compiles (10-20 s each here) are the cost of the file. The read-only tests need
``unshare`` (a private mount namespace: we run as root, for whom permission bits do not make a
directory read-only) and skip without it.
"""

from __future__ import annotations

import base64
import io
import json
import logging
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

from motioncurves import _kernels, cli, museum
from motioncurves.piecewise import evaluate

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "motioncurves"

# the script each child runs: the first large call (10^6 sorted times on a 1,000-segment cubic)
# timed with the default policy, the same call on the numpy path, then the kernels (fast=True,
# waiting for them) on every museum exhibit, saved for the parent to compare bit for bit
SCRIPT = r"""
import base64, io, json, sys, time
import numpy as np
t_start = time.perf_counter()
import motioncurves as mc
from motioncurves import _kernels, museum
from motioncurves.piecewise import Piecewise, evaluate
rng = np.random.default_rng(0)
b = np.concatenate([[0.0], np.cumsum(rng.uniform(0.25, 1.75, 1000))])
cubic = Piecewise.from_poly(b, rng.normal(size=(1000, 4)))
t = np.linspace(b[0], b[-1], 10**6)
t0 = time.perf_counter()
evaluate(cubic.table, t)
first = time.perf_counter() - t0
phase = _kernels.stats()["phase"]
t0 = time.perf_counter()
evaluate(cubic.table, t, fast=False)
numpy_s = time.perf_counter() - t0
table = museum.clip().table
tm = np.linspace(-48.0, 96.0, 20_001)
t0 = time.perf_counter()
got = evaluate(table, tm, fast=sys.argv[1] == "fast" or None)
wait_s = time.perf_counter() - t0
if sys.argv[1] != "fast":
    _kernels.load(timeout=600)
    got = evaluate(table, tm)
buf = io.BytesIO()
np.save(buf, got)
print(base64.b64encode(buf.getvalue()).decode())
st = _kernels.stats()
print(json.dumps({"first": first, "numpy": numpy_s, "phase_after_first": phase, "wait": wait_s,
                  "loaded": st["loaded"], "cache": st["cache"], "compiled": st["compiled"],
                  "compile_pid": st["compile_pid"], "file": mc.__file__}))
"""


def _copy_package(dest: Path) -> Path:
    site = dest / "site"
    shutil.copytree(PACKAGE, site / "motioncurves", ignore=shutil.ignore_patterns("__pycache__"))
    return site


def _env(site: Path, home: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "XDG_", "MOTIONCURVES_"))}
    env.update(PYTHONPATH=str(site), HOME=str(home), TMPDIR=str(home / "tmp"), PYTHONDONTWRITEBYTECODE="1")
    (home / "tmp").mkdir(parents=True, exist_ok=True)
    return env


def _run(cmd: list[str], env: dict[str, str], read_only: bool = False) -> subprocess.CompletedProcess[str]:
    """Run ``cmd``; with ``read_only``, in a private mount namespace where the temporary
    directories (holding the package copy, HOME and TMPDIR) are read-only bind mounts."""
    cwd = str(ROOT)
    if read_only:
        if shutil.which("unshare") is None:
            pytest.skip("unshare is not available (needed for a read-only mount)")
        dirs = sorted({os.path.realpath(d) for d in ("/tmp", "/var/tmp", tempfile.gettempdir()) if os.path.isdir(d)})
        assert any(env["PYTHONPATH"].startswith(d + os.sep) for d in dirs), (env["PYTHONPATH"], dirs)
        mounts = " && ".join(f'mount --bind "{d}" "{d}" && mount -o remount,bind,ro "{d}" "{d}"' for d in dirs)
        cmd = ["unshare", "-m", "--propagation", "private", "sh", "-c", f'{{ {mounts}; }} || exit 97; exec "$@"',
               "sh", *cmd]
        cwd = dirs[0]
    res = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900, cwd=cwd)
    if read_only and res.returncode in (97, 1) and ("mount" in res.stderr or "unshare" in res.stderr):
        pytest.skip(f"cannot make a read-only mount here: {res.stderr.strip()[:200]}")
    return res


def _child(site: Path, home: Path, mode: str, read_only: bool = False) -> tuple[dict, np.ndarray]:
    res = _run([sys.executable, "-c", SCRIPT, mode], _env(site, home), read_only)
    assert res.returncode == 0, res.stderr[-3000:]
    lines = res.stdout.strip().splitlines()
    facts = json.loads(lines[-1])
    assert facts["file"].startswith(str(site)), facts
    return facts, np.load(io.BytesIO(base64.b64decode(lines[-2])))


@pytest.fixture(scope="module")
def reference() -> np.ndarray:
    """The museum through this process's kernels (the same source: the same machine code)."""
    if not _kernels.load():
        pytest.skip(f"compiled kernels unavailable: {_kernels.stats()}")
    return evaluate(museum.clip().table, np.linspace(-48.0, 96.0, 20_001), fast=True)


@pytest.fixture(scope="module")
def install(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    tmp = tmp_path_factory.mktemp("install")
    site = _copy_package(tmp)
    home = tmp / "home"
    home.mkdir()
    return site, home


def _wait_for_pid(pid: int | None) -> None:
    """The compile child outlives its parent by design; let it finish before the next step."""
    import time

    while pid is not None:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.2)


def test_cold_cache_first_call_takes_numpy_while_a_child_compiles(install: tuple[Path, Path],
                                                                  reference: np.ndarray) -> None:
    site, home = install
    facts, values = _child(site, home, "auto")
    # the first large call did not wait for the compile: it took about what the numpy path takes
    assert facts["phase_after_first"] in ("probing", "compiling"), facts
    assert facts["first"] <= max(2.0, 2.0 * facts["numpy"] + 0.5), facts
    # a child process compiled into the package's own __pycache__ (the fresh install's cache)
    assert facts["compiled"] and facts["compile_pid"], facts
    assert facts["cache"] == str(site / "motioncurves" / "__pycache__"), facts
    assert facts["loaded"], facts
    np.testing.assert_array_equal(values, reference)
    _wait_for_pid(facts["compile_pid"])
    # warmup now finds them compiled and loads them from the cache
    res = _run([sys.executable, "-m", "motioncurves", "warmup"], _env(site, home))
    assert res.returncode == 0, res.stderr
    assert res.stdout.startswith("kernels already compiled, loaded in"), res.stdout
    assert str(site / "motioncurves" / "__pycache__") in res.stdout


def test_read_only_precompiled_package_loads_without_compiling(install: tuple[Path, Path],
                                                               reference: np.ndarray) -> None:
    site, home = install
    if not list((site / "motioncurves" / "__pycache__").glob("_kernels._drive-*.nbi")):  # run alone
        res = _run([sys.executable, "-m", "motioncurves", "warmup"], _env(site, home))
        assert res.returncode == 0, res.stderr
    facts, values = _child(site, home, "auto", read_only=True)
    assert facts["loaded"] and not facts["compiled"], facts
    assert facts["cache"] == str(site / "motioncurves" / "__pycache__"), facts
    np.testing.assert_array_equal(values, reference)


def test_nothing_writable_compiles_in_memory(tmp_path: Path, reference: np.ndarray) -> None:
    site = _copy_package(tmp_path)
    home = tmp_path / "home"
    home.mkdir()
    facts, values = _child(site, home, "auto", read_only=True)
    assert facts["phase_after_first"] in ("probing", "compiling"), facts
    assert facts["cache"] is None and facts["compiled"] and facts["compile_pid"] is None, facts
    assert facts["first"] <= max(2.0, 2.0 * facts["numpy"] + 0.5), facts
    np.testing.assert_array_equal(values, reference)
    assert not (site / "motioncurves" / "__pycache__").exists()


def test_cli_says_once_on_a_terminal_that_it_compiles(monkeypatch: pytest.MonkeyPatch) -> None:
    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    log = logging.getLogger("motioncurves.kernels")
    monkeypatch.setattr(log, "handlers", [])
    monkeypatch.setattr(log, "level", logging.NOTSET)
    # not a terminal: nothing
    quiet = io.StringIO()
    monkeypatch.setattr(sys, "stderr", quiet)
    monkeypatch.setattr(cli, "_ANNOUNCER", None)
    cli._announce_compiles()
    log.info("compiling the evaluation kernels")
    assert quiet.getvalue() == ""
    # a terminal: one line, once
    term = Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    cli._announce_compiles()
    cli._announce_compiles()
    log.info("compiling the evaluation kernels")
    log.info("compiling the evaluation kernels")
    assert term.getvalue() == "motioncurves: compiling the evaluation kernels\n"


# a large batch of tridiagonal solves (64 systems x 20,000 rows; numpy estimate 1.2 s) as the
# first call of a fresh install: which path served each solve is recorded by wrapping
# tridiagonal._use_numba (the one place the solve decides); then the script waits until the
# background load has started the compile child
SOLVE_SCRIPT = r"""
import json, time
import numpy as np
import motioncurves as mc
from motioncurves import _kernels, tridiagonal
served = []
decide = tridiagonal._use_numba
def recording(seconds):
    kernel = decide(seconds)
    served.append(kernel is not None)
    return kernel
tridiagonal._use_numba = recording
rng = np.random.default_rng(0)
K, m = 64, 20000
N = K * m
off = np.arange(K + 1) * m
a, c = rng.uniform(-1, 1, N), rng.uniform(-1, 1, N)
b, d = rng.uniform(2.1, 4, N), rng.normal(size=N)
t0 = time.perf_counter()
x = tridiagonal.solve(a, b, c, d, off)
first = time.perf_counter() - t0
phase = _kernels.stats()["phase"]
t0 = time.perf_counter()
x2 = tridiagonal.solve(a, b, c, d, off)
second = time.perf_counter() - t0
t0 = time.perf_counter()
while _kernels.stats()["compile_pid"] is None and _kernels.stats()["phase"] in ("probing", "compiling"):
    if time.perf_counter() - t0 > 300:
        break
    time.sleep(0.05)
st = _kernels.stats()
print(json.dumps({"first": first, "second": second, "phase_after_first": phase, "served": served,
                  "same": bool(np.array_equal(x, x2)), "phase": st["phase"], "loaded": st["loaded"],
                  "compiled": st["compiled"], "compile_pid": st["compile_pid"], "cache": st["cache"],
                  "file": mc.__file__}))
"""


def test_a_large_tridiagonal_solve_on_a_cold_cache_is_not_blocked_by_the_compile(tmp_path: Path) -> None:
    """A fresh install (empty cache): the first large solve is served by the numpy path and then
    starts loading the kernels in the background, which finds them uncompiled and compiles them in
    a child process; the next solve is served by numpy too. (It used to compile numba in the
    foreground whenever its estimate was 1 s or more; one first ``simplify`` took 338 s.)"""
    site = _copy_package(tmp_path)
    home = tmp_path / "home"
    home.mkdir()
    res = _run([sys.executable, "-c", SOLVE_SCRIPT], _env(site, home))
    assert res.returncode == 0, res.stderr[-3000:]
    facts = json.loads(res.stdout.strip().splitlines()[-1])
    try:
        assert facts["file"].startswith(str(site)), facts
        # both solves took the numpy path; the first started the load once it was done
        assert facts["served"] == [False, False], facts
        assert facts["phase_after_first"] in ("probing", "compiling"), facts
        # ... which compiles in a child process, into the empty cache
        assert facts["phase"] == "compiling" and facts["compiled"] and facts["compile_pid"], facts
        assert facts["cache"] == str(site / "motioncurves" / "__pycache__"), facts
        assert not facts["loaded"] and facts["same"], facts
        # the first solve cost its numpy path only (the second ran beside numba's import)
        assert facts["first"] <= 2.0 * facts["second"] + 1.0, facts
    finally:
        pid = facts.get("compile_pid")
        if pid:  # the compile child (its own session, started by this test) is not needed further
            import signal

            try:
                os.killpg(pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            _wait_for_pid(pid)


USD_AFTER_LOAD_SCRIPT = r"""
import sys, time
from motioncurves import _kernels
from motioncurves.io import read_any
_kernels.start()                 # what a first large sample call does
time.sleep(float(sys.argv[1]))
clip = read_any(sys.argv[2])     # a first USD read: usd-core's first import
print(len(clip.channels), _kernels._State.phase)
"""


@pytest.mark.parametrize("delay", [0.0, 0.05, 0.1, 0.15, 0.25])
def test_a_first_usd_read_beside_the_background_load_does_not_deadlock(delay: float) -> None:
    """usd-core's first import and the background load's import of numba, in two threads at once,
    deadlocked (8 of 10 fresh processes hung for good: one thread in pxr's C++ initialisers under
    the dynamic loader's lock, the other holding the GIL and opening a library). The two imports
    now take one lock (``_kernels.NATIVE_IMPORT_LOCK``). A fresh process per case, the read
    started at several points of the load's import."""
    pytest.importorskip("pxr")
    usda = ROOT / "tests" / "data" / "usd" / "io_cases.usda"
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    try:
        res = subprocess.run([sys.executable, "-c", USD_AFTER_LOAD_SCRIPT, str(delay), str(usda)],
                             capture_output=True, text=True, env=env, timeout=120, cwd=ROOT)
    except subprocess.TimeoutExpired:
        pytest.fail("the USD read never returned beside the kernels' background load (deadlock)")
    assert res.returncode == 0, res.stderr[-2000:]
    n, phase = res.stdout.split()
    assert int(n) > 0 and phase in ("probing", "loading", "compiling", "ready"), res.stdout


NATIVE_OPENS_SCRIPT = r"""
import sys, threading
from motioncurves import _kernels
opened = []
def hook(event, args):
    if event in ("import", "ctypes.dlopen") and threading.current_thread().name != "MainThread":
        opened.append((event, str(args[0]), _kernels.NATIVE_IMPORT_LOCK._is_owned()))
sys.addaudithook(hook)
_kernels.start()
assert _kernels._State.done.wait(600), "the load never ended"
bad = set()
for event, name, held in opened:
    f = getattr(sys.modules.get(name), "__file__", None) or ""
    if (event == "ctypes.dlopen" or f.endswith((".so", ".pyd"))) and not held:
        bad.add(name)
print(_kernels._State.phase, len(opened), sorted(bad))
"""


def test_every_native_library_the_background_load_opens_is_opened_under_the_import_lock() -> None:
    """The deterministic form of the deadlock test above: every extension module (and ctypes
    library) the load's thread opens is opened holding ``NATIVE_IMPORT_LOCK``, so a first USD
    import in another thread can never run beside one. CI of a59712c hung at a read 0.25 s after
    ``start()``: numba's typing, refreshed while checking the cache and loading it, imported 20
    native modules (scipy.linalg's, cffi's, cmath) after the lock had been let go."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    res = subprocess.run([sys.executable, "-c", NATIVE_OPENS_SCRIPT], capture_output=True, text=True,
                         env=env, timeout=900, cwd=ROOT)
    assert res.returncode == 0, res.stderr[-2000:]
    phase, n, bad = res.stdout.split(maxsplit=2)
    assert phase == "ready" and int(n) > 0, res.stdout
    assert bad.strip() == "[]", f"opened outside the lock: {bad}"
