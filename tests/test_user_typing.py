"""A library user's script type-checks under ``mypy --strict``: evaluating a curve on a float gives
a ``float``, on an array an ``NDArray[np.float64]`` (so ``.shape`` is known), ``to_ppoly()`` is
scipy's ``PPoly`` (callable), ``clip["name"]`` is a channel, ``to_scipy()`` a scipy ``BSpline``.

The script is written as a user would write it (only the public API, ``typing.assert_type`` where
the type matters) and checked with ``mypy.api`` against this checkout's ``src`` (``MYPYPATH``), its
imports analysed but not reported (``--follow-imports=silent``), as a user's project sees ours.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

mypy_api = pytest.importorskip("mypy.api")

SRC = Path(__file__).resolve().parents[1] / "src"

USER_SCRIPT = textwrap.dedent('''\
    from typing import assert_type

    import numpy as np
    from numpy.typing import NDArray

    import motioncurves as mc
    from motioncurves.quaternion import QuaternionComponent, QuaternionCurve, quaternion_keys

    curve = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0, interp="linear"), mc.Key(20, 0.0)])
    times = np.linspace(0.0, 20.0, 41)

    v = curve(5.0)
    assert_type(v, float)
    assert_type(curve(3), float)
    assert_type(curve(np.float64(2.5)), float)
    values = curve(times)
    assert_type(values, NDArray[np.float64])
    n: int = values.shape[0]
    assert_type(curve([0.0, 1.0, 2.0]), NDArray[np.float64])
    assert_type(curve(times, 1), NDArray[np.float64])
    slopes = curve(times, derivative=1, out=np.empty_like(times))
    assert_type(slopes, NDArray[np.float64])
    peak: float = max(v, curve(15.0)) + 1.0

    pw = curve.piecewise
    assert_type(pw(5.0), float)
    assert_type(pw(times), NDArray[np.float64])
    ppoly_values = pw.to_ppoly(extrapolate=False)(times)
    bpoly_values = pw.to_bpoly(extrapolate=False)(times)
    print(np.max(np.abs(ppoly_values - values)), np.max(np.abs(bpoly_values - values)))

    spline = mc.BSplineCurve.from_scipy(mc.bspline.from_curve(curve).to_scipy())
    assert_type(spline(5.0), float)
    m: int = spline(times).shape[0]
    print(spline.to_scipy()(times))

    q = QuaternionCurve(quaternion_keys([(0, (0, 0, 0, 1)), (10, (0, 0, 1, 0))]))
    assert_type(q(times), NDArray[np.float64])
    assert_type(q.evaluate(times), NDArray[np.float64])
    w = QuaternionComponent(q, 3)
    assert_type(w(5.0), float)
    assert_type(w(times), NDArray[np.float64])

    clip = mc.Clip({"tx": curve, "rot": q})
    channel = clip["tx"]
    assert_type(channel, mc.Curve | mc.BSplineCurve | QuaternionCurve | QuaternionComponent)
    if isinstance(channel, mc.Curve):
        assert_type(channel(5.0), float)
        print(channel.keys[0].t)
    rows = clip.sample(times)
    assert_type(rows, NDArray[np.float64])
    print(n, m, peak, rows.shape)
''')


def test_user_script_type_checks_under_mypy_strict(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    script = tmp_path / "user_script.py"
    script.write_text(USER_SCRIPT, encoding="utf-8")
    monkeypatch.setenv("MYPYPATH", str(SRC))
    monkeypatch.chdir(tmp_path)  # the user's own project: none of our mypy settings apply
    stdout, stderr, status = mypy_api.run(["--strict", "--follow-imports=silent", str(script)])
    assert status == 0, stdout + stderr
    assert "Success: no issues found in 1 source file" in stdout


def test_user_script_runs() -> None:
    """The script the type check reads is a real program: it runs and evaluates what it types."""
    exec(compile(USER_SCRIPT, "user_script.py", "exec"), {})
