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


# -------------------------------------------------------------------------------------------------
# scale_keys: the dope sheet's and the graph's S
# -------------------------------------------------------------------------------------------------


def _keyed_exhibits() -> dict[str, mc.Curve]:
    from motioncurves import museum

    return {n: ch for n, ch in museum.clip().channels.items() if isinstance(ch, mc.Curve)}


@pytest.mark.parametrize("s, p", [(1.7, 13.0), (0.5, 0.0), (2.0, -7.25), (1 / 3, 100.0)])
def test_scaling_every_key_in_time_is_retime(s: float, p: float) -> None:
    for name, ch in _keyed_exhibits().items():
        try:
            want = E.retime(ch, scale=s, pivot=p)
        except ValueError:
            continue
        assert E.scale_keys(ch, None, time_scale=s, time_pivot=p) == want, name


def _explicit(ch: mc.Curve) -> bool:
    return all(m in ("free", "aligned", "vector") or k.interp != "bezier" for k in ch.keys for m in k.tangent)


def test_scaling_explicit_keys_transforms_the_curve_affinely() -> None:
    """With explicit handles the scaled curve is the old one under (t, v) -> (s t + a, k v + b),
    measured on the dense grid of both curves (every break, 8 points per interval, one-sided
    limits, two periods of each extrapolation)."""
    from motioncurves.measure import dense_times

    rng = np.random.default_rng(3)
    checked = 0
    for name, ch in _keyed_exhibits().items():
        if not _explicit(ch) or any(k.interp not in ("bezier", "linear", "constant") for k in ch.keys):
            continue
        s, k = float(rng.uniform(0.3, 3)), float(rng.choice([-1.5, 0.4, 2.5]))
        p, q = float(rng.uniform(-5, 5)), float(rng.uniform(-1, 1))
        new = E.scale_keys(ch, None, time_scale=s, time_pivot=p, value_scale=k, value_pivot=q)
        t = dense_times(ch)
        t = t[(t >= ch.times[0]) & (t <= ch.times[-1])]
        old_v = np.asarray(ch(t))
        new_v = np.asarray(new(t * s + (p - s * p)))
        err = float(np.max(np.abs(new_v - (old_v * k + (q - k * q)))))
        assert err <= 1e-9 * max(1.0, float(np.max(np.abs(old_v)))), (name, err)
        checked += 1
    assert checked >= 3


def test_scaling_a_selection_moves_only_it_and_keeps_order() -> None:
    c = _flat_ended()
    new = E.scale_keys(c, [1, 2], time_scale=0.5, time_pivot=10.0, value_scale=2.0, value_pivot=1.0)
    assert [k.t for k in new.keys] == [0, 10, 15, 30, 40]
    assert [k.v for k in new.keys] == [0.0, 3.0, 1.0, 3.0, 1.5]
    assert new.keys[2].in_handle == (-1.5, 1.0) and new.keys[2].out_handle == (1.0, -0.5)
    assert new.keys[3] == c.keys[3] and new.keys[0] == c.keys[0]
    with pytest.raises(ValueError, match="keys cannot pass their unselected neighbours"):
        E.scale_keys(c, [1, 2], time_scale=3.0, time_pivot=0.0)
    with pytest.raises(ValueError, match="time_scale must be > 0"):
        E.scale_keys(c, [1], time_scale=-1.0)
    # easing periods scale with segments whose two ends scale
    el = mc.Curve([mc.Key(0, 0.0, interp="elastic", period=4.0), mc.Key(10, 1.0, interp="elastic", period=4.0),
                   mc.Key(30, 0.0)])
    both = E.scale_keys(el, [0, 1], time_scale=2.0)
    assert [k.t for k in both.keys] == [0, 20, 30]
    assert [k.period for k in both.keys] == [8.0, 4.0, el.keys[2].period]


# -------------------------------------------------------------------------------------------------
# set_keys (typed values for a selection) and duplicate_keys (Shift+D)
# -------------------------------------------------------------------------------------------------


def test_set_keys_moves_keys_with_their_handles() -> None:
    c = _flat_ended()
    new = E.set_keys(c, [2], times=[22.5], values=[1.75])
    assert (new.keys[2].t, new.keys[2].v) == (22.5, 1.75)
    assert new.keys[2].in_handle == c.keys[2].in_handle and new.keys[2].out_handle == c.keys[2].out_handle
    assert E.set_keys(c, [1, 3], values=[5.0, 6.0]).values.tolist() == [0.0, 5.0, 1.0, 6.0, 1.5]
    dual = mc.Curve([mc.Key(0, 0.0), mc.Key(5, 2.0, v_in=1.0), mc.Key(9, 0.0)])
    assert E.set_keys(dual, [1], values=[3.0]).keys[1].v_in == 2.0
    with pytest.raises(ValueError, match="keys cannot pass their unselected neighbours"):
        E.set_keys(c, [1], times=[25.0])
    with pytest.raises(ValueError, match="one per selected key"):
        E.set_keys(c, [1, 2], values=[1.0])


def test_order_refusals_name_the_moved_key_and_the_neighbour_it_would_pass() -> None:
    c = mc.Curve([mc.Key(t, 0.0) for t in (0, 10, 20, 30, 40, 45, 50, 54, 70)])
    cases = [
        (lambda: E.move_keys(c, 6, dt=10),
         "moving by dt=10: key 6 (t=50 \u2192 60) would pass key 7 (t=54), which is not selected; "
         "keys cannot pass their unselected neighbours"),
        (lambda: E.move_keys(c, [6, 7], dt=-5),
         "moving by dt=-5: key 6 (t=50 \u2192 45) would reach or pass key 5 (t=45), which is not selected; "
         "keys cannot pass their unselected neighbours"),
        (lambda: E.scale_keys(c, [6], time_scale=2.0),
         "scaling by 2 about t=0: key 6 (t=50 \u2192 100) would pass key 7 (t=54), which is not selected; "
         "keys cannot pass their unselected neighbours"),
        (lambda: E.set_keys(c, [6, 7], times=[56.0, 55.0]),
         "these times: key 6 (t=50 \u2192 56) would pass key 7 (t=54 \u2192 55); keys must keep their order"),
    ]
    for make, message in cases:
        with pytest.raises(ValueError) as err:
            make()
        assert str(err.value) == message


def test_duplicate_keys_adds_copies_later_and_replaces_on_collision() -> None:
    c = _flat_ended()
    new = E.duplicate_keys(c, [1, 2], 15.0)
    assert [k.t for k in new.keys] == [0, 10, 20, 25, 30, 35, 40]
    assert new.keys[3] == c.keys[1].replace(t=25.0) and new.keys[5] == c.keys[2].replace(t=35.0)
    hit = E.duplicate_keys(c, [1], 20.0)  # lands on the key at 30: replaces it
    assert [k.t for k in hit.keys] == [0, 10, 20, 30, 40] and hit.keys[3] == c.keys[1].replace(t=30.0)
    with pytest.raises(ValueError, match="non-zero"):
        E.duplicate_keys(c, [1], 0.0)
