"""``motioncurves.warmup``: the public in-program warm-up of the compiled kernels (docs/performance.md)."""

from __future__ import annotations

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import _kernels, museum
from motioncurves.piecewise import evaluate


def test_warmup_loads_the_kernels_and_is_idempotent() -> None:
    assert "warmup" in mc.__all__
    ok = mc.warmup()
    assert ok is _kernels.stats()["loaded"]
    if not _kernels.enabled():
        pytest.skip("kernels disabled in this environment (MOTIONCURVES_NO_NUMBA)")
    assert ok is True
    assert _kernels.stats()["phase"] == "ready"
    assert mc.warmup(wait=False) is True      # already loaded: no second load, same answer
    c = museum.get("bouncing_ball")
    t = np.linspace(-5.0, 60.0, 1001)
    np.testing.assert_allclose(evaluate(c.piecewise.table, t, fast=True),
                               evaluate(c.piecewise.table, t, fast=False), rtol=0, atol=1e-10)


def test_a_process_waiting_for_another_compile_says_so(tmp_path, caplog) -> None:
    """Two processes compiling into one cache: the second waits for the first's lock, says so on
    the kernels' logger (the CLI shows it on a terminal), and knows that it waited."""
    import logging
    import subprocess
    import sys
    import threading

    holder = subprocess.Popen(
        [sys.executable, "-c",
         "import fcntl, os, sys; fd = os.open(sys.argv[1], os.O_RDWR | os.O_CREAT, 0o600); "
         "fcntl.flock(fd, fcntl.LOCK_EX); print('held', flush=True); sys.stdin.read()",
         str(tmp_path / "motioncurves-kernels.lock")],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
        result: list[bool] = []
        before = _kernels._State.waited
        with caplog.at_level(logging.INFO, logger="motioncurves.kernels"):
            def enter() -> None:
                with _kernels._compile_lock(str(tmp_path)) as waited:
                    result.append(waited)

            th = threading.Thread(target=enter)
            th.start()
            th.join(0.5)
            assert th.is_alive() and not result  # blocked on the other process's lock
            assert holder.stdin is not None
            holder.stdin.close()  # the other process ends: its lock goes with it
            th.join(30)
        assert result == [True]
        assert any("waiting for another process" in r.getMessage() and str(tmp_path) in r.getMessage()
                   for r in caplog.records)
        assert _kernels.stats()["waited"] is True
        with _kernels._compile_lock(str(tmp_path)) as again:  # free now: no wait, nothing said
            assert again is False
    finally:
        holder.kill()
        holder.wait()
        _kernels._State.waited = before


def test_warmup_says_when_another_process_did_the_compiling(monkeypatch, capsys) -> None:
    from motioncurves.cli import main

    if not _kernels.enabled():
        pytest.skip("kernels disabled in this environment")
    stats = dict(_kernels.stats(), loaded=True, compiled=False, waited=True, cache="/some/cache", failed=None)
    monkeypatch.setattr(_kernels, "load", lambda timeout=None: True)
    monkeypatch.setattr(_kernels, "stats", lambda: stats)
    assert main(["warmup"]) == 0
    out = capsys.readouterr().out
    assert "compiled by another process" in out and "/some/cache" in out and "kernels compiled in" not in out
