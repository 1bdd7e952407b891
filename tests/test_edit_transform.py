"""The editing operations the editor's transforms call (motioncurves.edit): plain delete, and
(below) scaling and typed values of a selection of keys, duplicating keys."""

from __future__ import annotations

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import edit as E


def _flat_ended() -> mc.Curve:
    keys = [mc.Key(0, 0.0, tangent="flat"), mc.Key(10, 2.0), mc.Key(20, 1.0, tangent=("free", "free"),
                                                                     in_handle=(-3, 0.5), out_handle=(2, -0.25)),
            mc.Key(30, 3.0, tangent="vector"), mc.Key(40, 1.5, tangent="flat")]
    return mc.Curve(keys)


@pytest.mark.parametrize("drop", [[1], [3], [1, 3], [0], [4]])
def test_plain_delete_keeps_every_other_keys_modes(drop: list[int]) -> None:
    c = _flat_ended()
    new, dev = E.delete_keys(c, drop, refit=False)
    kept = [i for i in range(len(c.keys)) if i not in drop]
    assert [k.tangent for k in new.keys] == [c.keys[i].tangent for i in kept], "flat ends stay flat"
    assert [(k.t, k.v) for k in new.keys] == [(c.keys[i].t, c.keys[i].v) for i in kept]
    hin, hout = new.handles
    for j, i in enumerate(kept):  # explicit handles are kept as they are
        if c.keys[i].tangent == ("free", "free"):
            assert tuple(hin[j]) == c.keys[i].in_handle and tuple(hout[j]) == c.keys[i].out_handle
        if c.keys[i].tangent == ("flat", "flat"):
            assert hin[j][1] == 0 and hout[j][1] == 0
    ts = np.linspace(0, 40, 401)
    assert dev == pytest.approx(float(np.max(np.abs(np.asarray(c(ts)) - np.asarray(new(ts))))), rel=0.2)
    # the refitting delete is another operation: it pins the neighbours to explicit handles
    refit, _ = E.delete_keys(c, drop)
    if drop == [1]:
        assert refit.keys[0].tangent != ("flat", "flat")
