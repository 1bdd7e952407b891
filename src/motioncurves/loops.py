"""Inner loops: a prototype interval of keys repeated inside the curve (OpenUSD's inner loops).

An :class:`InnerLoop` on a keyed channel names a prototype interval [proto_start, proto_end)
that must hold a key at ``proto_start``; ``num_pre_loops`` and ``num_post_loops`` whole copies of
it are laid before and after it, each copy r shifted by (r P, r value_offset) with P the
prototype's length. The looped interval is [proto_start - pre P, proto_end + post P]: keys the
animator set inside it, other than the prototype's, are hidden; a last copy of the start key
closes the interval (its value shifted by (post + 1) value_offset). Keys outside it are kept.

The loop is evaluated exactly by writing it out as explicit keys (:func:`expand_inner_loop`)
before handles are resolved and segments compiled, as Ts's ``GetKnotsWithInnerLoopsBaked``
does; the file keeps the authored keys and the loop.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from .errors import FormatError
from .keys import Key

FIELDS = ("proto_start", "proto_end", "num_pre_loops", "num_post_loops", "value_offset")


@dataclass(frozen=True, slots=True)
class InnerLoop:
    """A repeated prototype interval of a keyed channel (see the module docstring)."""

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
    """The inner loop written out as explicit keys (the exact equivalent; see the module docstring)."""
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
