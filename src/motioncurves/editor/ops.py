"""The edits the browser asks for, applied to immutable clips.

Every request is a JSON object ``{"type": ..., ...}`` from the browser; :func:`apply` validates it
completely (channel names, key indices, finite numbers) and returns the new clip, or raises
:class:`EditError` with a message for the status bar. Nothing here mutates: clips, curves and keys
are immutable values, so an undo step is just the previous clip.

The shape-changing operations (inserting a key without changing the shape, deleting keys with a
least-squares refit, moving keys, baking, changing interpolation and tangent modes) are
:mod:`motioncurves.edit`'s; this module only maps requests onto them. What is specific to direct
manipulation lives here: the Blender rules for dragging a handle (automatic handles become
aligned, vector handles free, aligned handles mirror, broken ones move alone) with live
anti-regression on the exact monotonicity condition, and pasting keys.

Every document the browser sends (key objects, channel settings, pasted keys, new channels) goes
through :func:`motioncurves.format.clip_from_dict`, the loader files go through.

The work one request may cause is bounded before it is done: key indices are plain integers
(JSON numbers, or plain ASCII decimals as object keys), each at most once; channel names at most
once; an edit makes at most :data:`MAX_EDIT_KEYS` keys (baked, pasted, typed, or written out by an
inner loop's repetitions). Beyond that the request is refused with a message saying so.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from .. import format as fmt
from ..bspline import BSplineCurve
from ..clip import Clip
from ..curve import Curve
from ..errors import FormatError
from ..keys import BLENDER_TANGENTS, CLASSIC_TANGENTS, EASINGS, INTERPS, TANGENTS, Key

#: How far inside the monotonicity limit a dragged handle is kept (as a fraction of the segment).
HANDLE_PAD = 1e-5
#: Modes that become ``aligned`` when their handle is dragged (Blender: auto and auto-clamped).
SMOOTH_MODES = (*BLENDER_TANGENTS, *CLASSIC_TANGENTS, "flat")
MAX_NAME = 200
#: The most keys one edit may make (baked, pasted, typed, or written out by an inner loop).
MAX_EDIT_KEYS = 250_000


class EditError(ValueError):
    """A request that cannot be applied; the message is shown to the user."""


class Result:
    """The outcome of an edit: the new clip, an undo label and the selection to show.

    ``origins[name]`` says where each key of a channel the edit changed came from: the index of
    the old key it is (moved, retimed, re-moded), or -1 for a new key (inserted, pasted, baked);
    left out, a channel with as many keys as before keeps them in order. ``renamed`` maps a new
    channel name to its old one. The session carries each key's stable id across with them.
    """

    def __init__(self, clip: Clip, label: str, select: dict[str, list[int]] | None = None,
                 origins: dict[str, np.ndarray] | None = None) -> None:
        self.clip = clip
        self.label = label
        self.select = select
        self.info: dict[str, Any] = {}
        self.origins: dict[str, np.ndarray] = origins or {}
        self.renamed: dict[str, str] = {}


def origins_by_time(old: Any, new: Any, fresh: set[float] | frozenset[float] = frozenset()) -> np.ndarray:
    """For each key of ``new``, the index of the key of ``old`` at exactly the same time (-1 where
    there is none, or where the time is in ``fresh``: a key replaced by a pasted one is new)."""
    ot = np.array([k.t for k in old.keys], dtype=float)
    nt = np.array([k.t for k in new.keys], dtype=float)
    pos = np.clip(np.searchsorted(ot, nt), 0, max(len(ot) - 1, 0))
    hit = (len(ot) > 0) & (ot[pos] == nt) if len(ot) else np.zeros(len(nt), bool)
    if fresh:
        hit &= ~np.isin(nt, np.array(sorted(fresh), dtype=float))
    return np.where(hit, pos, -1).astype(np.int64)


# -------------------------------------------------------------------------------------------------
# keys named by stable id (what the page sends) -> indices of the current document
# -------------------------------------------------------------------------------------------------

#: How each edit names keys: "move" (channels: {name: {idx | ids, ...}}), "handle" (key | key_id),
#: "keys" (keys: {index: doc} | key_ids: {id: doc}) or "lists" (channels: {name: [keys]}).
KEY_REFS = {"move": "move", "handle": "handle", "keys": "keys", "delete": "lists", "interp": "lists",
            "tangent": "lists", "scale": "lists", "set_keys": "lists", "rotate": "lists", "duplicate": "lists"}


def names_keys_by_index(req: Any) -> bool:
    """Whether an edit names keys by their position (meaningful on one revision only)."""
    return isinstance(req, dict) and req.get("type") in KEY_REFS and req.get("by") != "id"


def _ids_list(x: Any, what: str) -> list[int]:
    if not isinstance(x, list) or not x or not all(isinstance(i, int) and not isinstance(i, bool) for i in x):
        raise EditError(f"{what} must be a non-empty list of key ids")
    return x


def resolve_ids(clip: Clip, req: Any, key_ids: Callable[[Any], np.ndarray | None]) -> Any:
    """``req`` with every key it names by stable id (``"by": "id"``) replaced by that key's
    index in ``clip``; an :class:`EditError` when a key or a channel it names is gone."""
    if not isinstance(req, dict) or req.get("by") != "id" or req.get("type") not in KEY_REFS:
        return req

    def index(name: Any, ids: list[int]) -> list[int]:
        n = _str(name, "channel")
        ch = clip.channels.get(n)
        if ch is None:
            raise EditError(f"there is no channel {n!r} any more (removed or renamed in another tab?)")
        have = key_ids(ch)
        if have is None:
            raise EditError(f"{n}: this channel's keys cannot be edited here")
        order = np.argsort(have, kind="stable")
        sorted_ids = have[order]
        q = np.asarray(ids, dtype=np.int64)
        pos = np.clip(np.searchsorted(sorted_ids, q), 0, len(sorted_ids) - 1)
        found = sorted_ids[pos] == q
        if not np.all(found):
            missing = int(np.sum(~found))
            raise EditError(f"{n}: {missing} of the keys this edit names {'is' if missing == 1 else 'are'} gone "
                            "(deleted in another tab?)")
        return [int(i) for i in order[pos]]

    kind = KEY_REFS[req["type"]]
    out = dict(req)
    out.pop("by")
    if kind == "move":
        spec = _obj(req.get("channels"), "channels")
        out["channels"] = {}
        for name, m in spec.items():
            m = dict(_obj(m, f"channels[{name}]"))
            m["idx"] = index(name, _ids_list(m.pop("ids", None), f"channels[{name}].ids"))
            out["channels"][name] = m
    elif kind == "handle":
        kid = req.get("key_id")
        if not isinstance(kid, int) or isinstance(kid, bool):
            raise EditError("key_id must be a key id")
        out.pop("key_id")
        out["key"] = index(req.get("channel"), [kid])[0]
    elif kind == "keys":
        docs = _obj(req.get("key_ids"), "key_ids")
        out.pop("key_ids")
        ids: list[int] = []
        for k in docs:
            try:
                ids.append(int(k))
            except (TypeError, ValueError):
                raise EditError(f"{k!r} is not a key id") from None
        if not ids:
            raise EditError("no keys given")
        idx = index(req.get("channel"), ids)
        out["keys"] = {str(i): d for i, d in zip(idx, docs.values(), strict=True)}
    else:
        spec = _obj(req.get("channels"), "channels")
        out["channels"] = {name: index(name, _ids_list(v, f"channels[{name}]")) for name, v in spec.items()}
    return out


# -------------------------------------------------------------------------------------------------
# request validation
# -------------------------------------------------------------------------------------------------


def _obj(x: Any, what: str) -> Mapping[str, Any]:
    if not isinstance(x, dict):
        raise EditError(f"{what} must be an object")
    return x


def _num(x: Any, what: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise EditError(f"{what} must be a number")
    f = float(x)
    if not math.isfinite(f):
        raise EditError(f"{what} must be a finite number")
    return f


def _str(x: Any, what: str, choices: tuple[str, ...] | None = None) -> str:
    if not isinstance(x, str) or not x or len(x) > MAX_NAME:
        raise EditError(f"{what} must be a non-empty string")
    if choices is not None and x not in choices:
        raise EditError(f"unknown {what} {x!r}; expected one of {', '.join(choices)}")
    return x


_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f]")


def _new_name(x: Any, what: str) -> str:
    """A name a channel is given: a non-empty string without control characters (NUL, newline,
    tab, DEL, the C1 range), which would corrupt a one-line message or another tool's file."""
    name = _str(x, what)
    bad = _CONTROL.search(name)
    if bad is not None:
        raise EditError(f"{what} has a control character (U+{ord(bad.group()):04X} at position {bad.start()})")
    return name


def _index(x: Any, n: int, what: str) -> int:
    if isinstance(x, bool) or not isinstance(x, int) or not 0 <= x < n:
        raise EditError(f"{what} must be a key index in 0..{n - 1}")
    return x


def _indices(x: Any, n: int, what: str) -> list[int]:
    """Sorted key indices: integers in 0..n-1, each at most once."""
    if not isinstance(x, list) or not x:
        raise EditError(f"{what} must be a non-empty list of key indices")
    if len(x) > n:
        raise EditError(f"{what}: {len(x)} key indices for {n} keys")
    out = sorted(_index(i, n, what) for i in x)
    for a, b in zip(out, out[1:], strict=False):
        if a == b:
            raise EditError(f"{what}: key index {a} is given twice")
    return out


def _names(x: Any, what: str) -> list[str]:
    """A non-empty list of channel names, each at most once."""
    if not isinstance(x, list) or not x:
        raise EditError(f"{what} must be a non-empty list")
    names = [_str(n, "channel") for n in x]
    if len(set(names)) != len(names):
        raise EditError(f"{what}: a channel is named twice")
    return names


def _index_key(x: Any, n: int) -> int:
    """A key index written as an object key: a plain ASCII decimal ("0", "12"; not " 1", "01",
    "1_0" or other digits that ``int`` would accept)."""
    if not isinstance(x, str) or not (x.isascii() and x.isdigit()) or (len(x) > 1 and x[0] == "0") or len(x) > 18:
        raise EditError(f"{str(x)[:24]!r} is not a key index (a plain decimal number)")
    return _index(int(x), n, "key")


def _budget(count: int, what: str) -> None:
    if count > MAX_EDIT_KEYS:
        raise EditError(f"{what} would make {count:,} keys; one edit makes at most {MAX_EDIT_KEYS:,}")


def keyed(clip: Clip, name: Any) -> Curve:
    """The keyed channel ``name`` (only keyed channels can be edited key by key)."""
    n = _str(name, "channel")
    ch = clip.channels.get(n)
    if ch is None:
        raise EditError(f"no channel {n!r}")
    if not isinstance(ch, Curve):
        kind = "B-spline" if isinstance(ch, BSplineCurve) else "rotation"
        raise EditError(f"{n} is a {kind} channel: its keys cannot be edited here")
    return ch


def _per_channel(clip: Clip, spec: Any, what: str) -> dict[str, list[int]]:
    """{channel: [key indices]} from the request, validated."""
    obj = _obj(spec, what)
    if not obj:
        raise EditError(f"{what}: nothing selected")
    return {name: _indices(idx, len(keyed(clip, name).keys), f"{what}[{name}]") for name, idx in obj.items()}


# -------------------------------------------------------------------------------------------------
# documents from the browser: the file loader validates them
# -------------------------------------------------------------------------------------------------


def _doc_budget(doc: Any) -> None:
    """Refuse a channel document that would make too many keys (its keys, its inner loop's)."""
    if not isinstance(doc, dict):
        return
    keys = doc.get("keys")
    n = len(keys) if isinstance(keys, list) else 0
    _budget(n, "this channel")
    bs = doc.get("bspline")
    if isinstance(bs, dict):
        _budget(max((len(v) for v in bs.values() if isinstance(v, list)), default=0), "this channel")
    loop = doc.get("inner_loop")
    if isinstance(loop, dict):
        reps = 1
        for f in ("num_pre_loops", "num_post_loops"):
            c = loop.get(f, 0)
            if isinstance(c, (int, float)) and not isinstance(c, bool) and math.isfinite(c) and c > 0:
                reps += int(min(c, 1e18))
        _budget(reps * max(n, 1), f"an inner loop of {reps:,} repetitions of up to {n:,} keys")


def load_channel(clip: Clip, name: str, doc: Any) -> Any:
    """Validate one channel document (file format) with the file loader; return the channel."""
    _doc_budget(doc)
    d = {"motioncurves": fmt.VERSION, "fps": clip.fps, "time_unit": clip.time_unit, "channels": {name: doc}}
    try:
        return fmt.clip_from_dict(d).channels[name]
    except FormatError as e:
        raise EditError(str(e)) from None


def channel_doc(clip: Clip, name: str) -> dict[str, Any]:
    """The file-format document of one channel (resolved handles included)."""
    one = Clip({name: clip.channels[name]}, fps=clip.fps, time_unit=clip.time_unit)
    doc: dict[str, Any] = fmt.clip_to_dict(one)["channels"][name]
    return doc


def _keys_from_docs(clip: Clip, name: str, docs: Any, template: Curve | None) -> tuple[Key, ...]:
    """Keys from a list of key documents, validated by the loader inside a channel like ``template``."""
    if not isinstance(docs, list) or not docs:
        raise EditError("keys must be a non-empty list of key objects")
    chdoc: dict[str, Any] = {"keys": docs}
    if template is not None:
        if not template.weighted:
            chdoc["weighted"] = False
    ch = load_channel(clip, name, chdoc)
    return tuple(ch.keys)


def _with_keys(curve: Curve, keys: Any) -> Curve:
    try:
        c = curve.replace(keys=tuple(keys))
        c.piecewise  # noqa: B018 - compile now: every error surfaces here
    except FormatError as e:
        raise EditError(str(e)) from None
    return c


# -------------------------------------------------------------------------------------------------
# motioncurves.edit
# -------------------------------------------------------------------------------------------------


def edit_module() -> Any:
    """:mod:`motioncurves.edit`, or an :class:`EditError` naming what is missing."""
    try:
        from .. import edit
    except ImportError:
        raise EditError("this edit needs motioncurves.edit, which this installation does not have") from None
    return edit


def _call_edit(func: Callable[..., Any], *args: Any, **kw: Any) -> Any:
    try:
        return func(*args, **kw)
    except FormatError as e:
        raise EditError(str(e)) from None
    except (ValueError, IndexError, KeyError) as e:
        raise EditError(str(e)) from None


# -------------------------------------------------------------------------------------------------
# handle dragging
# -------------------------------------------------------------------------------------------------


def monotone_extent_limits(b: float) -> tuple[float, float]:
    """The time extents a in [lo, hi] that keep a weighted segment monotone, for the other handle's
    extent b (both as fractions of the segment): a + b <= 1 or (1 - a - b)^2 <= a b, i.e.
    a <= ((2 - b) + sqrt(b (4 - 3 b))) / 2, and, when b > 1, a >= ((2 - b) - sqrt(b (4 - 3 b))) / 2.
    """
    b = max(b, 0.0)
    disc = b * (4 - 3 * b)
    if disc < 0:  # b > 4/3: no extent helps; keep the handle as short as allowed
        return 0.0, 0.0
    root = math.sqrt(disc)
    hi = ((2 - b) + root) / 2
    lo = ((2 - b) - root) / 2 if b > 1 else 0.0
    return lo, hi


def constrain_handle(h: tuple[float, float], side: str, seg: float | None, other_extent: float,
                     weighted: bool) -> tuple[float, float]:
    """A dragged handle offset made valid: pointing its own way in time and, for weighted
    channels, inside the exact monotonicity region of its segment (scaled along its direction,
    ``HANDLE_PAD`` inside the limit), never clamped to the segment's length."""
    dt, dv = h
    sign = 1.0 if side == "out" else -1.0
    if dt * sign < 0:
        dt = 0.0
    if seg is None or seg <= 0:
        return dt, dv
    if not weighted:
        if dt == 0.0 and dv != 0.0:
            dt = sign * seg * 1e-3
        return dt, dv
    a = abs(dt) / seg
    lo, hi = monotone_extent_limits(other_extent / seg)
    hi = max(hi - HANDLE_PAD, 0.0)
    lo = lo + HANDLE_PAD if lo > 0 else 0.0
    target = min(max(a, lo), hi)
    if target == a:
        return dt, dv
    if a > 0:
        lam = target / a
        return dt * lam, dv * lam
    return sign * target * seg, dv


def drag_handle(curve: Curve, i: int, side: str, dt: float, dv: float) -> Curve:
    """Key ``i``'s ``side`` handle moved to the offset (dt, dv), as Blender's graph editor does:
    automatic (and other computed smooth) handles become aligned, a vector handle becomes free;
    when both sides are aligned the other handle turns to stay collinear (keeping its length);
    a free (broken) pair moves alone. Both handles are kept monotone in their segments."""
    keys = list(curve.keys)
    k = keys[i]
    hin, hout = curve.handles
    modes = {"in": k.tangent[0], "out": k.tangent[1]}
    other = "out" if side == "in" else "in"
    mine = modes[side]
    if mine in SMOOTH_MODES:
        modes[side] = "aligned"
        if modes[other] in SMOOTH_MODES:
            modes[other] = "aligned"
    elif mine == "vector":
        modes[side] = "free"
    handles = {"in": (float(hin[i, 0]), float(hin[i, 1])), "out": (float(hout[i, 0]), float(hout[i, 1]))}
    n = len(keys)

    def segment(s: str) -> tuple[float | None, float]:
        if s == "out":
            if i + 1 >= n:
                return None, 0.0
            return keys[i + 1].t - k.t, -float(hin[i + 1, 0])
        if i == 0:
            return None, 0.0
        return k.t - keys[i - 1].t, float(hout[i - 1, 0])

    seg, other_ext = segment(side)
    new = constrain_handle((dt, dv), side, seg, other_ext, curve.weighted)
    handles[side] = new
    if modes[side] == "aligned" and modes[other] == "aligned":
        length = math.hypot(*handles[other])
        norm = math.hypot(*new)
        if norm > 0 and length > 0:
            mirrored = (-new[0] / norm * length, -new[1] / norm * length)
            oseg, oext = segment(other)
            handles[other] = constrain_handle(mirrored, other, oseg, oext, curve.weighted)
    keys[i] = k.replace(tangent=(modes["in"], modes["out"]),
                        in_handle=handles["in"] if modes["in"] in ("free", "aligned") else k.in_handle,
                        out_handle=handles["out"] if modes["out"] in ("free", "aligned") else k.out_handle)
    return _with_keys(curve, keys)


# -------------------------------------------------------------------------------------------------
# the requests
# -------------------------------------------------------------------------------------------------


def _replace_channels(clip: Clip, changes: Mapping[str, Any]) -> Clip:
    chans = dict(clip.channels)
    for name, ch in changes.items():
        if ch is None:
            chans.pop(name, None)
        else:
            chans[name] = ch
    return clip.replace(channels=chans)


def op_move(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": {name: {"idx": [...], "dt": dt, "dv": dv}}}: keys moved by (dt, dv) with
    :func:`motioncurves.edit.move_keys` (the browser computes snapping and axis constraints; the
    value offset may differ per channel, as in the normalised view)."""
    edit = edit_module()
    spec = _obj(req.get("channels"), "channels")
    if not spec:
        raise EditError("nothing to move")
    changes: dict[str, Any] = {}
    select: dict[str, list[int]] = {}
    for name, m in spec.items():
        curve = keyed(clip, name)
        m = _obj(m, f"channels[{name}]")
        idx = _indices(m.get("idx"), len(curve.keys), f"channels[{name}].idx")
        dt, dv = _num(m.get("dt", 0.0), "dt"), _num(m.get("dv", 0.0), "dv")
        changes[name] = _call_edit(edit.move_keys, curve, idx, dt, dv)
        select[name] = idx
    return Result(_replace_channels(clip, changes), "Move keys", select)


def _pivot_of(x: Any, name: str, what: str) -> float:
    """A pivot: one number, or {channel: number} (the normalised view's per-channel pivots)."""
    if isinstance(x, dict):
        if name not in x:
            raise EditError(f"{what}: no pivot for {name}")
        return _num(x[name], f"{what}[{name}]")
    return _num(x if x is not None else 0.0, what)


def op_scale(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": {name: [indices]}, "time_scale", "time_pivot", "value_scale", "value_pivot"}:
    the keys scaled with :func:`motioncurves.edit.scale_keys` (S in the graph and the dope sheet;
    the time pivot is the playhead, in the clip's time unit; a value pivot may be given per
    channel)."""
    edit = edit_module()
    spec = _per_channel(clip, req.get("channels"), "channels")
    ts = _num(req.get("time_scale", 1.0), "time_scale")
    vs = _num(req.get("value_scale", 1.0), "value_scale")
    tp = _num(req.get("time_pivot", 0.0), "time_pivot")
    changes = {name: _call_edit(edit.scale_keys, keyed(clip, name), idx, time_scale=ts, time_pivot=tp,
                                value_scale=vs, value_pivot=_pivot_of(req.get("value_pivot"), name, "value_pivot"))
               for name, idx in spec.items()}
    return Result(_replace_channels(clip, changes), "Scale keys", spec)


SET_MODES = ("set", "add", "mul", "div")


def op_set_keys(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": {name: [indices]}, "field": "frame" | "value", "mode": "set" | "add" | "mul" |
    "div", "value"}: a typed number for every selected key (the selection panel), with
    :func:`motioncurves.edit.set_keys`: ``set`` puts every key at the number, ``add`` adds it to
    each key's own frame or value, ``mul`` / ``div`` multiply / divide it. Frames are the clip's
    frames (a clip in seconds: t = frame / fps)."""
    edit = edit_module()
    spec = _per_channel(clip, req.get("channels"), "channels")
    f = _str(req.get("field"), "field", ("frame", "value"))
    mode = _str(req.get("mode", "set"), "mode", SET_MODES)
    x = _num(req.get("value"), "value")
    if mode == "div" and x == 0:
        raise EditError("cannot divide by 0")
    per = clip.fps if clip.time_unit == "second" else 1.0
    changes: dict[str, Any] = {}
    for name, idx in spec.items():
        curve = keyed(clip, name)
        old = np.array([curve.keys[i].t if f == "frame" else curve.keys[i].v for i in idx], dtype=float)
        y = x / per if f == "frame" and mode in ("set", "add") else x
        new = {"set": np.full(len(idx), y), "add": old + y, "mul": old * y, "div": old / y}[mode]
        if not np.all(np.isfinite(new)):
            raise EditError(f"{name}: the result is not a finite number")
        kw = {"times": new} if f == "frame" else {"values": new}
        changes[name] = _call_edit(edit.set_keys, curve, idx, **kw)
    return Result(_replace_channels(clip, changes), "Set key frames" if f == "frame" else "Set key values", spec)


def rotate_handles(curve: Curve, idx: list[int], angle: float, aspect: float) -> Curve:
    """The handles of keys ``idx`` turned by ``angle`` (radians) about their key, as seen on a
    screen where a value unit is ``aspect`` times as long as a time unit (R in the graph).

    Notes
    -----
    With ``k = aspect`` a handle (dt, dv) is the screen vector (dt, k dv); turned by the angle it
    is (dt cos a - k dv sin a, dt sin a + k dv cos a), i.e. the handle
    ``(dt cos a - k dv sin a, (dt sin a + k dv cos a) / k)``. As for a drag, automatic handles
    become aligned and vector handles free; each handle is then kept pointing its own way in time
    and inside its segment's monotonicity region (:func:`constrain_handle`).
    """
    keys = list(curve.keys)
    hin, hout = curve.handles
    n = len(keys)
    c, sn = math.cos(angle), math.sin(angle)

    def turn(h: Any) -> tuple[float, float]:
        dt, dv = float(h[0]), float(h[1])
        return dt * c - aspect * dv * sn, (dt * sn + aspect * dv * c) / aspect

    for i in idx:
        k = keys[i]
        modes = list(k.tangent)
        for j in (0, 1):
            if modes[j] in SMOOTH_MODES:
                modes[j] = "aligned"
            elif modes[j] == "vector":
                modes[j] = "free"
        seg_in = (k.t - keys[i - 1].t, float(hout[i - 1, 0])) if i > 0 else (None, 0.0)
        seg_out = (keys[i + 1].t - k.t, -float(hin[i + 1, 0])) if i + 1 < n else (None, 0.0)
        new_in = constrain_handle(turn(hin[i]), "in", seg_in[0], seg_in[1], curve.weighted)
        new_out = constrain_handle(turn(hout[i]), "out", seg_out[0], seg_out[1], curve.weighted)
        keys[i] = k.replace(tangent=(modes[0], modes[1]), in_handle=new_in, out_handle=new_out)
    return _with_keys(curve, keys)


def op_rotate(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": {name: [indices]}, "angle": radians, "aspect": value px per time px (sign
    included)}: the selected keys' handles turned about their keys (:func:`rotate_handles`)."""
    spec = _per_channel(clip, req.get("channels"), "channels")
    angle = _num(req.get("angle"), "angle")
    changes = {}
    for name, idx in spec.items():
        a = _pivot_of(req.get("aspect", 1.0), name, "aspect")
        if a == 0:
            raise EditError("aspect must not be 0")
        changes[name] = rotate_handles(keyed(clip, name), idx, angle, a)
    return Result(_replace_channels(clip, changes), "Rotate handles", spec)


def op_duplicate(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": {name: [indices]}, "dt": time}: copies of the keys ``dt`` later, with
    :func:`motioncurves.edit.duplicate_keys` (Shift+D, then moved: one step); the copies are
    selected."""
    edit = edit_module()
    spec = _per_channel(clip, req.get("channels"), "channels")
    dt = _num(req.get("dt"), "dt")
    changes: dict[str, Any] = {}
    select: dict[str, list[int]] = {}
    origins: dict[str, np.ndarray] = {}
    for name, idx in spec.items():
        curve = keyed(clip, name)
        c = _call_edit(edit.duplicate_keys, curve, idx, dt)
        times = {curve.keys[i].t + dt for i in idx}
        changes[name] = c
        select[name] = [j for j, k in enumerate(c.keys) if k.t in times]
        origins[name] = origins_by_time(curve, c, times)
    return Result(_replace_channels(clip, changes), "Duplicate keys", select, origins)


def op_handle(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channel", "key", "side": "in"|"out", "dt", "dv"}: drag (or type) one handle."""
    name = _str(req.get("channel"), "channel")
    curve = keyed(clip, name)
    i = _index(req.get("key"), len(curve.keys), "key")
    side = _str(req.get("side"), "side", ("in", "out"))
    dt, dv = _num(req.get("dt"), "dt"), _num(req.get("dv"), "dv")
    c = drag_handle(curve, i, side, dt, dv)
    return Result(_replace_channels(clip, {name: c}), "Move handle", {name: [i]})


def op_keys(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channel", "keys": {index: key document}}: keys replaced by typed documents (the side
    panel); the documents are validated together by the file loader in the channel's context."""
    name = _str(req.get("channel"), "channel")
    curve = keyed(clip, name)
    docs = _obj(req.get("keys"), "keys")
    if not docs:
        raise EditError("no keys given")
    n = len(curve.keys)
    if len(docs) > n:
        raise EditError(f"{len(docs)} keys given for a channel of {n}")
    items = sorted((_index_key(si, n), kd) for si, kd in docs.items())
    times: list[Any] = [kd.get("t") if isinstance(kd, dict) else None for _, kd in items]
    if all(isinstance(t, (int, float)) and not isinstance(t, bool) for t in times):
        try:
            if any(not float(b) > float(a) for a, b in zip(times, times[1:], strict=False)):
                raise EditError("a key cannot be moved past its neighbours here; drag it instead")
        except OverflowError:
            pass  # the loader names the number
    chdoc: dict[str, Any] = {"keys": [kd for _, kd in items]}
    if not curve.weighted:
        chdoc["weighted"] = False
    d = {"motioncurves": fmt.VERSION, "fps": clip.fps, "time_unit": clip.time_unit, "channels": {name: chdoc}}
    try:
        typed = fmt.clip_from_dict(d).channels[name].keys
    except FormatError as e:  # name the channel's own key index, not the position in the request
        at = items[e.key][0] if e.key is not None and 0 <= e.key < len(items) else None
        raise EditError(str(FormatError(e.message, channel=name, key=at, field=e.field))) from None
    keys = list(curve.keys)
    for (i, _), k in zip(items, typed, strict=True):
        keys[i] = k
    order = sorted(range(len(keys)), key=lambda j: keys[j].t)
    if order != list(range(len(keys))):
        raise EditError("a key cannot be moved past its neighbours here; drag it instead")
    c = _with_keys(curve, keys)
    return Result(_replace_channels(clip, {name: c}), "Edit keys", {name: [i for i, _ in items]})


def op_insert(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": [names], "t": time}: a key inserted without changing the curve's shape."""
    edit = edit_module()
    names = _names(req.get("channels"), "channels")
    t = _num(req.get("t"), "t")
    changes: dict[str, Any] = {}
    select: dict[str, list[int]] = {}
    for name in names:
        curve = keyed(clip, name)
        c = _call_edit(edit.insert_key, curve, t)
        changes[name] = c
        select[name] = [j for j, k in enumerate(c.keys) if k.t == t]
    origins = {n: origins_by_time(clip.channels[n], c) for n, c in changes.items()}
    return Result(_replace_channels(clip, changes), "Insert key", select, origins)


def op_delete(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": {name: [indices]}, "refit"?: bool}: keys deleted with
    :func:`motioncurves.edit.delete_keys`: ``refit`` true (the default) refits the surviving
    neighbours by least squares to keep the shape; false removes the keys and nothing else (every
    other key keeps its tangent modes). A channel that loses all its keys is removed (as Blender
    does)."""
    edit = edit_module()
    spec = _per_channel(clip, req.get("channels"), "channels")
    refit = req.get("refit", True)
    if not isinstance(refit, bool):
        raise EditError("refit must be true or false")
    changes: dict[str, Any] = {}
    deviation = 0.0
    for name, idx in spec.items():
        curve = keyed(clip, name)
        if len(idx) == len(curve.keys):
            changes[name] = None
            continue
        new, dev = _call_edit(edit.delete_keys, curve, idx, refit=refit)
        changes[name] = new
        deviation = max(deviation, float(dev))
    origins = {n: origins_by_time(clip.channels[n], c) for n, c in changes.items() if c is not None}
    res = Result(_replace_channels(clip, changes), "Delete keys" if not refit else "Delete keys (refit)", {},
                 origins)
    res.info["deviation"] = deviation
    return res


def op_interp(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": {name: [indices]}, "interp": name, "easing"?: direction}."""
    edit = edit_module()
    spec = _per_channel(clip, req.get("channels"), "channels")
    interp = _str(req.get("interp"), "interpolation", INTERPS)
    easing = req.get("easing")
    kw: dict[str, Any] = {}
    if easing is not None:
        kw["easing"] = _str(easing, "easing", EASINGS)
    changes = {name: _call_edit(edit.set_interpolation, keyed(clip, name), idx, interp, **kw)
               for name, idx in spec.items()}
    return Result(_replace_channels(clip, changes), "Set interpolation", spec)


def op_tangent(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": {name: [indices]}, "mode": name, "side": "both"|"in"|"out" or
    "sides": {name: [side per index]}}."""
    edit = edit_module()
    spec = _per_channel(clip, req.get("channels"), "channels")
    mode = _str(req.get("mode"), "tangent mode", TANGENTS)
    side = req.get("side", "both")
    side = _str(side, "side", ("both", "in", "out"))
    changes = {name: _call_edit(edit.set_tangents, keyed(clip, name), idx, mode, side=side)
               for name, idx in spec.items()}
    return Result(_replace_channels(clip, changes), "Set tangents", spec)


def op_bake(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"channels": [names], "step"?: frames}: channels baked to a linear key per step (default
    every frame) over their keyed range, with :func:`motioncurves.edit.bake`."""
    edit = edit_module()
    names = _names(req.get("channels"), "channels")
    step = _num(req.get("step", 1.0), "step")
    if step <= 0:
        raise EditError("step must be > 0")
    per_unit = clip.fps if clip.time_unit == "second" else 1.0
    curves = {name: keyed(clip, name) for name in names}
    made = 0
    for curve in curves.values():  # the keys the bake makes, counted before it is done
        span = float(curve.keys[-1].t - curve.keys[0].t) * per_unit if curve.keys else 0.0
        made += int(min(span / step, 1e18)) + 2
    _budget(made, f"baking every {step:g} frames")
    changes = {name: _call_edit(edit.bake, curve, step=step / per_unit) for name, curve in curves.items()}
    origins = {n: np.full(len(c.keys), -1, dtype=np.int64) for n, c in changes.items()}
    return Result(_replace_channels(clip, changes), "Bake", {}, origins)


def op_paste(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"at": time, "channels": {name: [key documents, times relative to the copied block]}}:
    keys pasted at the playhead; a pasted key replaces an existing key at the same time."""
    at = _num(req.get("at"), "at")
    spec = _obj(req.get("channels"), "channels")
    if not spec:
        raise EditError("nothing to paste")
    _budget(sum(len(d) for d in spec.values() if isinstance(d, list)), "this paste")
    changes: dict[str, Any] = {}
    select: dict[str, list[int]] = {}
    pasted: dict[str, set[float]] = {}
    for name, docs in spec.items():
        curve = keyed(clip, name)
        if not isinstance(docs, list) or not docs:
            raise EditError(f"channels[{name}] must be a non-empty list of keys")
        shifted = []
        for d in docs:
            d = dict(_obj(d, "a pasted key"))
            d["t"] = _num(d.get("t"), "t") + at
            shifted.append(d)
        new_keys = _keys_from_docs(clip, name, shifted, curve)
        times = {k.t for k in new_keys}
        merged = sorted([k for k in curve.keys if k.t not in times] + list(new_keys), key=lambda k: k.t)
        c = _with_keys(curve, merged)
        changes[name] = c
        select[name] = [j for j, k in enumerate(c.keys) if k.t in times]
        pasted[name] = times
    origins = {n: origins_by_time(clip.channels[n], c, pasted[n]) for n, c in changes.items()}
    return Result(_replace_channels(clip, changes), "Paste keys", select, origins)


MAX_MARKERS = 10_000


def markers_of(clip: Clip) -> list[dict[str, Any]]:
    """The clip's timeline markers, ``meta["markers"]``: ``[{"frame": number, "name": str}]``
    sorted by frame (entries that are not such objects are left out)."""
    raw = (clip.meta or {}).get("markers")
    out: list[dict[str, Any]] = []
    if isinstance(raw, list):
        for m in raw:
            if not isinstance(m, dict):
                continue
            f, name = m.get("frame"), m.get("name", "")
            if isinstance(f, (int, float)) and not isinstance(f, bool) and math.isfinite(f) and isinstance(name, str):
                out.append({"frame": f, "name": name})
    out.sort(key=lambda m: m["frame"])
    return out


def op_marker(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"action": "add" | "remove" | "rename" | "move", "frame", "name", "to"?}: a timeline
    marker (saved in the clip's ``meta["markers"]``), named by its frame and name: a marker
    another tab has changed meanwhile is not found, and the edit is refused."""
    action = _str(req.get("action"), "marker action", ("add", "remove", "rename", "move"))
    frame = _num(req.get("frame"), "frame")
    name = req.get("name", "")
    if not isinstance(name, str) or len(name) > MAX_NAME:
        raise EditError(f"a marker name must be a string of at most {MAX_NAME} characters")
    raw = (clip.meta or {}).get("markers")
    if raw is not None and (not isinstance(raw, list) or len(markers_of(clip)) != len(raw)):
        raise EditError("the file's meta.markers is not a list of {frame, name} objects; fix it in the file first")
    ms = markers_of(clip)
    found = next((j for j, m in enumerate(ms) if m["frame"] == frame and m["name"] == name), None)
    if action == "add":
        if len(ms) >= MAX_MARKERS:
            raise EditError(f"at most {MAX_MARKERS} markers")
        ms.append({"frame": frame, "name": name})
        label = "Add marker"
    else:
        if found is None:
            raise EditError(f"no marker {name!r} at frame {frame:g} (another tab may have changed it)")
        if action == "remove":
            del ms[found]
            label = "Delete marker"
        elif action == "rename":
            to = req.get("to")
            if not isinstance(to, str) or len(to) > MAX_NAME:
                raise EditError(f"a marker name must be a string of at most {MAX_NAME} characters")
            ms[found] = {"frame": frame, "name": to}
            label = "Rename marker"
        else:
            ms[found] = {"frame": _num(req.get("to"), "to"), "name": name}
            label = "Move marker"
    ms.sort(key=lambda m: m["frame"])
    meta = dict(clip.meta or {})
    if ms:
        meta["markers"] = ms
    else:
        meta.pop("markers", None)
    return Result(clip.replace(meta=meta or None), label)


SETTINGS = ("weighted", "auto_smoothing", "anti_regression", "pre", "post", "unit", "rotation_order")


def op_channel(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"name", "settings": {field: value or null}}: channel settings (file-format fields)."""
    name = _str(req.get("name"), "name")
    if name not in clip.channels:
        raise EditError(f"no channel {name!r}")
    settings = _obj(req.get("settings"), "settings")
    doc = channel_doc(clip, name)
    for f, v in settings.items():
        if f not in SETTINGS:
            raise EditError(f"{f!r} is not a channel setting")
        if v is None:
            doc.pop(f, None)
        else:
            doc[f] = v
    ch = load_channel(clip, name, doc)
    return Result(_replace_channels(clip, {name: ch}), "Channel settings")


def op_add_channel(clip: Clip, req: Mapping[str, Any]) -> Result:
    """{"name", "doc": channel document}: a new channel, validated by the loader."""
    name = _new_name(req.get("name"), "name")
    if name in clip.channels:
        raise EditError(f"there is already a channel {name!r}")
    ch = load_channel(clip, name, req.get("doc"))
    origins = {name: np.full(len(ch.keys), -1, dtype=np.int64)} if hasattr(ch, "keys") else {}
    return Result(_replace_channels(clip, {name: ch}), "Add channel", {}, origins)


def op_remove_channel(clip: Clip, req: Mapping[str, Any]) -> Result:
    name = _str(req.get("name"), "name")
    if name not in clip.channels:
        raise EditError(f"no channel {name!r}")
    return Result(_replace_channels(clip, {name: None}), "Remove channel", {})


def op_rename_channel(clip: Clip, req: Mapping[str, Any]) -> Result:
    name = _str(req.get("name"), "name")
    to = _new_name(req.get("to"), "new name")
    if name not in clip.channels:
        raise EditError(f"no channel {name!r}")
    if to in clip.channels:
        raise EditError(f"there is already a channel {to!r}")
    chans = {(to if n == name else n): ch for n, ch in clip.channels.items()}
    load_channel(clip, to, channel_doc(clip, name))  # the new name must be a valid name
    res = Result(clip.replace(channels=chans), "Rename channel", {})
    res.renamed[to] = name
    return res


def op_path(clip: Clip, req: Mapping[str, Any], nodes: Mapping[str, Any] | None = None) -> Result:
    """{"object", "t", "to": [x, y, z]}: a point of an object's motion path dragged to the world
    position ``to`` at time ``t`` (Maya's editable motion trails). The values its translation
    channels need there come from :func:`motioncurves.scene.translation_targets` (the scene of
    the clip, with the glTF node tree ``nodes`` of the session's scene file); each channel whose
    value changes gets a key at ``t`` (:func:`motioncurves.edit.insert_key`, which keeps the
    shape, when there is none) moved to that value (:func:`motioncurves.edit.move_keys`)."""
    from ..scene import describe, translation_targets

    edit = edit_module()
    name = _str(req.get("object"), "object")
    t = _num(req.get("t"), "t")
    to = req.get("to")
    if not isinstance(to, list) or len(to) != 3:
        raise EditError("to must be a world position [x, y, z]")
    target = [_num(x, "to") for x in to]
    scene = describe(clip, nodes=nodes, measure=False)
    if name not in scene.by_name:
        raise EditError(f"the scene has no object {name!r}")
    try:
        values = translation_targets(scene, clip, name, t, target)
    except (ValueError, np.linalg.LinAlgError) as e:
        raise EditError(str(e)) from None
    per = clip.fps if clip.time_unit == "second" else 1.0
    changes: dict[str, Any] = {}
    select: dict[str, list[int]] = {}
    for ch, v in values.items():
        curve = keyed(clip, ch)
        if not math.isfinite(v):
            raise EditError(f"{ch}: no finite value puts {name} there")
        at = [j for j, k in enumerate(curve.keys) if abs(k.t - t) * per <= 1e-9]
        if not at and abs(float(curve(t)) - v) <= 1e-12 * max(1.0, abs(v)):
            continue  # this axis does not move: no key
        if not at:
            curve = _call_edit(edit.insert_key, curve, t)
            at = [j for j, k in enumerate(curve.keys) if abs(k.t - t) * per <= 1e-9]
        i = at[0]
        curve = _call_edit(edit.move_keys, curve, [i], 0.0, v - curve.keys[i].v)
        changes[ch] = curve
        select[ch] = [i]
    if not changes:
        raise EditError(f"{name} is already there")
    return Result(_replace_channels(clip, changes), "Move motion path", select)


OPS: dict[str, Callable[[Clip, Mapping[str, Any]], Result]] = {
    "move": op_move, "handle": op_handle, "keys": op_keys, "insert": op_insert, "delete": op_delete,
    "interp": op_interp, "tangent": op_tangent, "bake": op_bake, "paste": op_paste, "channel": op_channel,
    "add_channel": op_add_channel, "remove_channel": op_remove_channel, "rename_channel": op_rename_channel,
    "marker": op_marker, "scale": op_scale, "set_keys": op_set_keys, "rotate": op_rotate,
    "duplicate": op_duplicate,
}


def apply(clip: Clip, req: Any, *, nodes: Mapping[str, Any] | None = None) -> Result:
    """Apply one edit request to ``clip`` (validated; raises :class:`EditError`). ``nodes``: the
    glTF node tree of the session's scene file (motion-path edits of glTF nodes need it)."""
    r = _obj(req, "an edit")
    kind = r.get("type")
    if kind == "path":
        return op_path(clip, r, nodes)
    if not isinstance(kind, str) or kind not in OPS:
        raise EditError(f"unknown edit {kind!r}")
    return OPS[kind](clip, r)
