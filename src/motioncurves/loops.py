"""Inner loops: a prototype interval of keys repeated inside the curve (OpenUSD's inner loops).

An :class:`InnerLoop` on a keyed channel names a prototype interval [proto_start, proto_end)
that must hold a key at ``proto_start``; ``num_pre_loops`` and ``num_post_loops`` whole copies of
it are laid before and after it, each copy r shifted by (r P, r value_offset) with P the
prototype's length. The looped interval is [proto_start - pre P, proto_end + post P]: keys the
animator set inside it, other than the prototype's, are hidden; a last copy of the start key
closes the interval (its value shifted by (post + 1) value_offset). Keys outside it are kept.

The loop is evaluated exactly by writing it out as explicit keys (:func:`expand_inner_loop`)
before handles are resolved and segments compiled, as Ts's ``GetKnotsWithInnerLoopsBaked``
does; the file keeps the authored keys and the loop. An authored end key exactly on an end of
the looped interval is hidden like the others, but the extrapolation on that side starts from it
(:func:`hidden_end_keys`), as Ts's ``Eval`` does.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from .errors import FormatError
from .keys import Key

__all__ = ["InnerLoop", "expand_inner_loop", "hidden_end_keys"]

FIELDS = ("proto_start", "proto_end", "num_pre_loops", "num_post_loops", "value_offset")


@dataclass(frozen=True, slots=True)
class InnerLoop:
    r"""A repeated prototype interval of a keyed channel (OpenUSD's inner loop).

    Parameters
    ----------
    proto_start, proto_end : float
        The prototype interval :math:`[s, e)`, :math:`s < e`; the channel must have a key at
        :math:`s`.
    num_pre_loops, num_post_loops : int, default 0
        Whole copies laid before and after the prototype (>= 0).
    value_offset : float, default 0.0
        The value shift of each copy over the previous.

    Raises
    ------
    FormatError
        For a prototype that does not start before it ends, negative counts, or non-finite
        numbers (field named as in the file format).

    Notes
    -----
    Copy :math:`r` (:math:`-a \le r \le b`) is the prototype's keys shifted by
    :math:`(rP, r\,o)`, :math:`P = e - s`. The looped interval is :math:`[s - aP,\ e + bP]`: keys
    set inside it other than the prototype's are hidden; a last copy of the start key, shifted by
    :math:`(b+1)o`, closes it. Evaluated exactly by writing the loop out as keys before handles are
    resolved (:func:`expand_inner_loop`), so automatic handles see the copies as Ts does.

    References
    ----------
    .. [1] OpenUSD, "Ts: Inner Loops" and ``TsSpline::GetKnotsWithInnerLoopsBaked``,
       https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> from motioncurves.loops import InnerLoop
    >>> InnerLoop(0.0, 10.0, num_post_loops=2, value_offset=1.0).num_post_loops
    2
    """

    proto_start: float
    proto_end: float
    num_pre_loops: int = 0
    num_post_loops: int = 0
    value_offset: float = 0.0

    def __post_init__(self) -> None:
        for name in ("proto_start", "proto_end", "value_offset"):
            x = getattr(self, name)
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise FormatError(f"expected a finite number, found {x!r}", field=f"inner_loop.{name}")
            object.__setattr__(self, name, float(x))
        for name in ("num_pre_loops", "num_post_loops"):
            x = getattr(self, name)
            if isinstance(x, bool) or not isinstance(x, (int, float)) or x != int(x) or x < 0:
                raise FormatError(f"expected an integer >= 0, found {x!r}", field=f"inner_loop.{name}")
            object.__setattr__(self, name, int(x))
        if not self.proto_end > self.proto_start:
            raise FormatError(f"proto_end {self.proto_end!r} must be after proto_start {self.proto_start!r}",
                              field="inner_loop.proto_end")

    @property
    def period(self) -> float:
        return self.proto_end - self.proto_start

    @property
    def looped_interval(self) -> tuple[float, float]:
        return (self.proto_start - self.num_pre_loops * self.period,
                self.proto_end + self.num_post_loops * self.period)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def of(cls, spec: InnerLoop | Mapping[str, Any]) -> InnerLoop:
        return spec if isinstance(spec, InnerLoop) else cls(**{k: spec[k] for k in FIELDS if k in spec})


def expand_inner_loop(keys: Sequence[Key], loop: InnerLoop | Mapping[str, Any]) -> list[Key]:
    r"""The inner loop written out as explicit keys, the exact equivalent.

    Parameters
    ----------
    keys : sequence of Key
        The channel's authored keys, sorted by time.
    loop : InnerLoop or mapping
        The loop (a mapping with the file format's field names is accepted).

    Returns
    -------
    list of Key
        The keys outside the looped interval, the prototype's keys copied into every repetition,
        and the closing copy of the start key.

    Raises
    ------
    FormatError
        When no key sits at ``proto_start``, or a field of ``loop`` is invalid.

    Notes
    -----
    See :class:`InnerLoop` for the layout: copy :math:`r` shifts the prototype by
    :math:`(rP, r\,o)`. Handles and tangent modes are copied with their keys; automatic handles
    are resolved afterwards, on the written-out keys.

    References
    ----------
    .. [1] OpenUSD, "Ts: Inner Loops" and ``TsSpline::GetKnotsWithInnerLoopsBaked``,
       https://openusd.org/release/api/ts_page_front.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.loops import InnerLoop, expand_inner_loop
    >>> keys = [mc.Key(0, 0.0), mc.Key(5, 1.0)]
    >>> out = expand_inner_loop(keys, InnerLoop(0.0, 5.0, num_post_loops=1, value_offset=1.0))
    >>> [(k.t, k.v) for k in out]
    [(0.0, 0.0), (5.0, 1.0), (10.0, 2.0)]
    """
    lp = InnerLoop.of(loop)
    ps, pe, period = lp.proto_start, lp.proto_end, lp.period
    proto = [k for k in keys if ps <= k.t < pe]
    if not proto or proto[0].t != ps:
        raise FormatError(f"inner loop: no key at the proto start {ps!r}", field="inner_loop.proto_start")
    lo, hi = lp.looped_interval
    off = lp.value_offset
    out = [k for k in keys if k.t < lo]
    for r in range(-lp.num_pre_loops, lp.num_post_loops + 1):
        for k in proto:
            vin = None if k.v_in is None else k.v_in + r * off
            out.append(k.replace(t=k.t + r * period, v=k.v + r * off, v_in=vin))
    s = proto[0]
    r = lp.num_post_loops + 1
    out.append(s.replace(t=s.t + r * period, v=s.v + r * off, v_in=None if s.v_in is None else s.v_in + r * off))
    out.extend(k for k in keys if k.t > hi)
    return out


# -------------------------------------------------------------------------------------------------
# Counted repetitions (extrapolation with a count) written out as keys
# -------------------------------------------------------------------------------------------------

#: interpolations whose segment runs backwards as a segment of the same kind (see unroll_repetitions)
_REVERSIBLE = ("constant", "step_next", "linear", "bezier")


def left_limit(keys: Sequence[Key], j: int) -> float:
    """The value key ``j`` (>= 1) is approached with from the left: the held value after a
    ``constant`` segment, the key's own value after ``step_next`` (which holds the next key's
    value), its ``v_in`` (if dual valued) after any other segment."""
    prev = keys[j - 1].interp
    if prev == "constant":
        return keys[j - 1].v
    if prev == "step_next":
        return keys[j].v
    return keys[j].value_in


def right_limit(keys: Sequence[Key], j: int) -> float:
    """The value just after key ``j`` (< n - 1): the next key's value after a ``step_next`` key
    (which passes through its own value only at its instant), else the key's own value."""
    return keys[j + 1].v if keys[j].interp == "step_next" else keys[j].v


def unstep_before(keys: Sequence[Key], j: int) -> list[Key]:
    """``keys`` with the run of ``step_next`` segments that ends at key ``j`` written as held
    (``constant``) segments: each key of the run takes the value its segment holds, and is
    approached with its old left limit (dual valued where they differ). The same curve but at the
    run's key instants, which held their own value; after it key ``j``'s value may change without
    changing what the segment before it holds."""
    out = list(keys)
    i = j - 1
    while i >= 0 and keys[i].interp == "step_next":
        i -= 1
    for r in range(i + 1, j):
        held = keys[r + 1].v
        arrive = left_limit(keys, r) if r > 0 else keys[r].value_in
        out[r] = keys[r].replace(v=held, v_in=arrive if arrive != held else None, interp="constant")
    return out


def set_value(keys: Sequence[Key], j: int, v: float) -> list[Key]:
    """``keys`` with key ``j``'s own value ``v``, the curve before it unchanged: the key is
    approached with its old left limit (dual valued where they differ), and a ``step_next``
    segment that held its value holds it still (:func:`unstep_before`)."""
    if keys[j].v == v:
        return list(keys)
    out = unstep_before(keys, j) if j > 0 and keys[j - 1].interp == "step_next" else list(keys)
    k = out[j]
    arrive = left_limit(out, j) if j > 0 else k.value_in
    out[j] = k.replace(v=v, v_in=arrive if arrive != v else None)
    return out


def _forward(keys: Sequence[Key], r: int, period: float, shift: float) -> list[Key]:
    return [k.replace(t=k.t + r * period, v=k.v + shift, v_in=None if k.v_in is None else k.v_in + shift)
            for k in keys]


def _backward(keys: Sequence[Key], r: int, period: float) -> list[Key]:
    """Repetition ``r`` run backwards in time (oscillate): key j's image at base - (t_j - t_0) is
    right-continuous in time: its value is the left limit of key j, its ``v_in`` the right limit;
    each segment is the mirrored segment (handles mirrored in time; a held segment, ``constant``
    or ``step_next``, becomes ``constant`` holding the same value)."""
    n = len(keys)
    t0 = keys[0].t
    base = t0 + (r + 1) * period
    out: list[Key] = []
    for j in range(n - 1, -1, -1):
        k = keys[j]
        if j < n - 1 and k.interp not in _REVERSIBLE:
            raise ValueError(f"a {k.interp} segment has no reversed segment of the same kind")
        hin, hout = k.in_handle or (0.0, 0.0), k.out_handle or (0.0, 0.0)
        v = left_limit(keys, j) if j > 0 else k.v
        vin = right_limit(keys, j) if j < n - 1 else k.v
        seg = keys[j - 1].interp if j > 0 else k.interp  # the segment that now starts here
        interp = "constant" if seg in ("constant", "step_next") else seg
        tan = (k.tangent[1], k.tangent[0])
        out.append(k.replace(t=base - (k.t - t0), v=v, v_in=vin if vin != v else None, interp=interp, tangent=tan,
                             in_handle=(-hout[0], hout[1]), out_handle=(-hin[0], hin[1])))
    return out


def unroll_repetitions(keys: Sequence[Key], pre: Any, post: Any, *, pre_delta: float, post_delta: float,
                       pre_slope: float = 0.0, post_slope: float = 0.0) -> list[Key]:
    """The counted repetitions of ``pre`` and ``post`` (:class:`motioncurves.Extrapolation` with a
    ``count``) written out as explicit keys, then each side's ``beyond`` from the original end key.

    Repetition r (r = 1..N after the keys, -1..-N before them) of the keyed range [t_0, t_n],
    P = t_n - t_0, is the keyed curve moved by r P in time and, for ``cycle_offset``, by
    r ``post_delta`` (after) or r ``pre_delta`` (before; the caller passes the channel's own
    offsets, :attr:`Piecewise.cycle_delta` and ``pre_cycle_delta``) in value; ``oscillate`` runs
    every odd repetition backwards (:func:`_backward`). Neighbouring repetitions share their
    boundary key, dual valued where they jump: its ``v_in`` is the left limit of the repetition
    ending there, its value the start of the one beginning there (every repetition owns its start,
    as USD's seam rule ``start``; other seams differ only at those instants). Past the last
    repetition the curve continues from the original end key: after the keys a last key at
    t_n + N P holds v_n (+ ``post_slope`` N P when ``beyond`` is linear), before them the first
    key is approached with v_in_0 (- ``pre_slope`` N P).

    The keys must be plain (constant, step_next, linear or bezier segments) when a side
    oscillates. The caller replaces a counted side's extrapolation by its ``beyond`` (with the
    end slope for ``linear``).
    """
    keys = list(keys)
    if len(keys) < 2:
        return keys
    t0, tn = keys[0].t, keys[-1].t
    period = tn - t0

    def copy(r: int, mode: str) -> list[Key]:
        if mode == "oscillate" and r % 2:
            return _backward(keys, r, period)
        shift = r * (post_delta if r > 0 else pre_delta) if mode == "cycle_offset" else 0.0
        return _forward(keys, r, period, shift)

    copies: list[list[Key]] = [copy(r, pre.mode) for r in range(-(pre.count or 0), 0)]
    copies.append(list(keys))
    copies += [copy(r, post.mode) for r in range(1, (post.count or 0) + 1)]
    out: list[Key] = list(copies[0])
    for c in copies[1:]:
        first = c[0]
        out = set_value(out, len(out) - 1, first.v)
        last = out[-1]
        out[-1] = first.replace(t=last.t, v_in=last.v_in, in_handle=last.in_handle,
                                tangent=(last.tangent[0], first.tangent[1]))
        out.extend(c[1:])
    if post.count:
        target = keys[-1].v + (post_slope * post.count * period if post.beyond == "linear" else 0.0)
        out = set_value(out, len(out) - 1, target)
    if pre.count:
        target = keys[0].value_in - (pre_slope * pre.count * period if pre.beyond == "linear" else 0.0)
        out[0] = out[0].replace(v_in=target if target != out[0].v else None)
    return out


def hidden_end_keys(keys: Sequence[Key], loop: InnerLoop | Mapping[str, Any]) -> tuple[Key | None, Key | None]:
    r"""The authored end keys that sit exactly on the looped interval's ends, hidden by the loop.

    Parameters
    ----------
    keys : sequence of Key
        The channel's authored keys, sorted by time.
    loop : InnerLoop or mapping
        The loop.

    Returns
    -------
    (Key or None, Key or None)
        The first authored key when it lies at :math:`s - aP` with :math:`a > 0` (a pre-loop
        copy takes its place), and the last authored key when it lies at :math:`e + bP` (the
        closing copy of the start key takes its place); ``None`` for a side without one.

    Notes
    -----
    Ts's ``Eval`` extrapolates from such a key, not from the written-out copy in its place: past
    :math:`e + bP` a held side holds the hidden key's value and a sloped or linear side starts
    from it (the copy's value at :math:`e + bP` itself), and a repeating side
    (``loopRepeat``) offsets each repetition by the two end keys' values, the hidden ones where
    there are (measured on usd-core 26.11; ``tests/test_usd_inner_loop_ends.py``). A key
    strictly inside the looped interval is hidden for extrapolation too.

    References
    ----------
    .. [1] OpenUSD, ``pxr/base/ts/eval.cpp`` (the loop resolver's first and last times: looped
       only where the interval reaches strictly beyond the authored knots),
       https://github.com/PixarAnimationStudios/OpenUSD/blob/dev/pxr/base/ts/eval.cpp

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.loops import InnerLoop, hidden_end_keys
    >>> keys = [mc.Key(0, 0.0), mc.Key(2, 5.0), mc.Key(4, 1.0), mc.Key(8, 9.0)]
    >>> first, last = hidden_end_keys(keys, InnerLoop(2.0, 4.0, 1, 2))
    >>> (first.t, first.v), (last.t, last.v)
    ((0.0, 0.0), (8.0, 9.0))
    """
    lp = InnerLoop.of(loop)
    lo, hi = lp.looped_interval
    if not keys:
        return None, None
    first = keys[0] if lp.num_pre_loops > 0 and keys[0].t == lo else None
    last = keys[-1] if keys[-1].t == hi else None
    return first, last
