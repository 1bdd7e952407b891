"""Inner loops whose authored end knots sit on the looped interval's ends, against ``pxr.Ts``.

Ts hides such a knot inside the loop (a copy of the prototype takes its place) but extrapolates
from it: a held or sloped/linear side starts from its value and slope, and a repeating side
(``loopRepeat``) offsets each repetition by the end knots' values (Ts's ``_firstTimeLooped`` /
``_lastTimeLooped`` are false when a knot is authored exactly at the interval's end). The reference
is Ts's own evaluation of tests/data/usd/inner_loop_ends.usda on the dense grid, recorded by
tests/reference/make_usd_inner_loop_ends.py (every pair of extrapolations over seven loops).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves.loops import InnerLoop, hidden_end_keys

DATA = Path(__file__).parent / "data" / "usd"
CYCLIC = ("loopRepeat", "loopReset", "loopOscillate")


@pytest.fixture(scope="module")
def reference() -> tuple[list[dict], np.lib.npyio.NpzFile, mc.Clip]:
    pytest.importorskip("pxr")
    doc = json.loads((DATA / "inner_loop_ends.json").read_text())
    return doc["cases"], np.load(DATA / "inner_loop_ends.npz"), mc.io.read_usd(DATA / "inner_loop_ends.usda")


def test_every_extrapolation_beside_a_hidden_end_knot_evaluates_as_ts(reference) -> None:  # type: ignore[no-untyped-def]
    cases, arr, clip = reference
    off = arr["offsets"]
    hidden_post = 0
    for i, case in enumerate(cases):
        t, ref = arr["times"][off[i]:off[i + 1]], arr["ts"][off[i]:off[i + 1]]
        ch = clip[f"/Cases.{case['name']}"]
        assert ch.inner_loop == InnerLoop(*case["loop"])
        got = ch(t, fast=False)
        err = np.abs(got - ref)
        scale = max(1.0, float(np.max(np.abs(ref))))
        bad = err > 1e-9 * scale
        first, last = hidden_end_keys(ch.keys, ch.inner_loop)
        if last is not None and case["pre"] in CYCLIC and case["post"] not in CYCLIC:
            # the one instant not matched (docs/interchange.md): exactly at the looped interval's end
            # Ts gives the loop's closing copy its value and the hidden knot the times after it;
            # motioncurves' side starts at the end itself (a cycling pre side keeps the domain)
            hi = ch.inner_loop.looped_interval[1]
            assert set(t[bad].tolist()) <= {hi}, (case, t[bad][:5])
            hidden_post += 1
            continue
        assert not bad.any(), (case, t[bad][:5], got[bad][:5], ref[bad][:5])
    assert hidden_post == 6 * 3 * 3  # six loops end on an authored knot; 3 cycling pre x 3 other post sides


def test_the_hidden_end_knots_are_found_only_on_the_interval_ends() -> None:
    K = mc.Key
    keys = [K(0, 0.0), K(2, 5.0), K(4, 1.0), K(8, 9.0)]
    assert [k and k.t for k in hidden_end_keys(keys, InnerLoop(2, 4, 1, 2))] == [0.0, 8.0]
    assert hidden_end_keys(keys, InnerLoop(2, 4, 0, 2))[0] is None  # no pre-loop: the key at 0 is before it
    assert hidden_end_keys(keys, InnerLoop(2, 4, 1, 1)) == (keys[0], None)  # 8 lies after the interval [0, 6]
    assert hidden_end_keys([K(0.5, 0.0), *keys[1:]], InnerLoop(2, 4, 1, 2))[0] is None  # inside: hidden for all


def test_writing_usd_keeps_the_hidden_end_knots(tmp_path: Path, reference) -> None:  # type: ignore[no-untyped-def]
    cases, arr, clip = reference
    # the first loop, every pair of extrapolations but the unmatched instant's (see above)
    names = [f"/Cases.{c['name']}" for c in cases[:36] if not (c["pre"] in CYCLIC and c["post"] not in CYCLIC)]
    sub = mc.Clip({n: clip[n] for n in names}, fps=clip.fps, time_unit=clip.time_unit)
    reports = mc.io.write_usd(sub, tmp_path / "again.usda")
    back = mc.io.read_usd(tmp_path / "again.usda")
    off = arr["offsets"]
    for i, n in enumerate(names):
        assert back[n].inner_loop == clip[n].inner_loop, reports[n]["notes"]
        t = arr["times"][off[i]:off[i + 1]]
        np.testing.assert_array_equal(back[n](t, fast=False), clip[n](t, fast=False))
        assert reports[n]["max_error"] <= 1e-9, reports[n]
