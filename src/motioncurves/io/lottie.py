"""Lottie (Bodymovin) animations: keyframed properties in and out.

:func:`read_lottie` makes one channel per dimension of every animated property of every top-level
layer (layer transforms and the properties inside shape groups), named after the layer, the path
to the property and the dimension: ``Ball.transform.position.x``, ``Ball.Ellipse.transform.scale.y``,
``Ball.Fill.c.r``. Layer names repeat in practice; a repeated one is told apart by its index
(``Layer[2]``). Time is the composition's, in frames at the file's ``fr`` (a layer's keyframes are
shifted by its start time ``st`` and stretched by ``sr``).

A Lottie keyframe eases each dimension from its value ``s`` to the next keyframe's with a CSS-style
cubic Bezier in normalised time and value, ``o = (x1, y1)`` leaving, ``i = (x2, y2)`` arriving
(per dimension, or one pair for all): exactly a weighted Bezier segment of motioncurves with
handles ``out = (x1 dt, y1 dv)`` and ``in = ((x2 - 1) dt, (y2 - 1) dv)``. Hold keyframes
(``h: 1``) become ``constant`` keys; two keyframes at the same time are a jump (one dual-valued
key: it arrives at the first's value and leaves from the second's). Old files (Bodymovin 4)
give the end value ``e`` on the keyframe instead of the next one's ``s``; both forms are read, as
are scalar and per-dimension easing.

A spatial position path (keyframes with ``to``/``ti`` tangents) travels along the 2-D or 3-D
Bezier from ``s`` through ``s + to`` and ``s' + ti`` to ``s'``, the easing giving the fraction of
its arc length, as lottie-web does. That cannot be split into independent dimensions: it is baked
into keys at every frame with their exact velocities (cubic Hermite between frames), noted in
``meta["lottie"]["notes"]``.

:func:`write_lottie` writes the channels back into a Lottie document: the one the clip was read
from (kept in ``meta["lottie"]``) or a ``base`` file, with the other layers, shapes and assets as
they were. Bezier, linear and constant keys map exactly onto keyframes (a property's dimensions
must share their key times and holds); anything else (easing presets, step-next, dimensions keyed
at different times) is fitted with cubic keyframes within 1e-6 of each dimension's range over its
keys, and said so in the returned notes.
Files are written atomically; malformed documents raise :class:`~motioncurves.errors.FormatError`
naming the layer and the property.
"""

from __future__ import annotations

import copy
import json
import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any, cast

import numpy as np

from ..clip import Clip
from ..curve import Curve
from ..errors import FormatError
from ..keys import Key
from ..piecewise import BEZIER, POLY
from ._notes import Note, record

__all__ = ["read_lottie", "write_lottie", "looks_like_lottie"]

#: Names of transform properties (layer ``ks`` and shape-group ``tr``).
TRANSFORM_NAMES = {"a": "anchor", "p": "position", "s": "scale", "r": "rotation", "o": "opacity",
                   "sk": "skew", "sa": "skew_axis", "px": "position_x", "py": "position_y",
                   "pz": "position_z", "rx": "rotation_x", "ry": "rotation_y", "rz": "rotation_z",
                   "or": "orientation"}
_AXES = ("x", "y", "z")
_RGBA = ("r", "g", "b", "a")
#: Arc-length samples per spatial segment (lottie-web uses about 150).
ARC_SAMPLES = 512


def looks_like_lottie(head: bytes) -> bool:
    r"""Whether the start of a JSON file looks like a Lottie document (not a motioncurves one).

    Parameters
    ----------
    head : bytes
        The file's first bytes (64 KiB are enough).

    Returns
    -------
    bool
        True when the text names Lottie's frame rate and in and out points (``fr``, ``ip``,
        ``op``) and ``layers`` or ``assets``, and not motioncurves' ``motioncurves`` field.

    Notes
    -----
    Both formats are ``.json``: :func:`motioncurves.io.format_of` tells them apart by content.

    References
    ----------
    .. [1] Lottie Animation Community, *Lottie Specification*, https://lottie.github.io/lottie-spec/
    .. [2] LottieFiles, "Lottie docs: keyframes and easing", https://lottiefiles.github.io/lottie-docs/

    Examples
    --------
    >>> from motioncurves.io.lottie import looks_like_lottie
    >>> looks_like_lottie(b'{"v": "5.7.0", "fr": 30, "ip": 0, "op": 60, "layers": []}')
    True
    >>> looks_like_lottie(b'{"motioncurves": 1}')
    False
    """
    if b'"motioncurves"' in head:
        return False
    return all(k in head for k in (b'"fr"', b'"ip"', b'"op"')) and (b'"layers"' in head or b'"assets"' in head)


# -------------------------------------------------------------------------------------------------
# reading
# -------------------------------------------------------------------------------------------------


class _Ctx:
    def __init__(self, file: str) -> None:
        self.file = file
        self.notes: list[Note] = []

    def note(self, kind: str, text: str) -> None:
        """Record what the reader baked or did not read (``meta["lottie"]["notes"]`` and the read's notes)."""
        self.notes.append(Note(kind, text, file=self.file))

    def error(self, where: str, message: str) -> FormatError:
        return FormatError(f"{where}: {message}", file=self.file)


def _label(items: list[Any], i: int, fallback: str) -> str:
    """The name of list item i (its ``nm``; repeated names get their index)."""
    nm = items[i].get("nm") if isinstance(items[i], Mapping) else None
    name = nm if isinstance(nm, str) and nm else f"{fallback}{i}"
    same = sum(1 for it in items if isinstance(it, Mapping) and it.get("nm") == nm)
    return f"{name}[{i}]" if isinstance(nm, str) and nm and same > 1 else name


def _count_animated(x: Any) -> int:
    """How many animated properties (``"a": 1`` with keyframes) a JSON value holds, at any depth."""
    if isinstance(x, Mapping):
        return int(_animated(x)) + sum(_count_animated(v) for v in x.values())
    if isinstance(x, list):
        return sum(_count_animated(v) for v in x)
    return 0


def _animated(x: Any) -> bool:
    return isinstance(x, Mapping) and x.get("a") == 1 and isinstance(x.get("k"), list) and bool(x["k"]) \
        and all(isinstance(k, Mapping) and "t" in k for k in x["k"])


def _find_properties(node: Any, path: list[Any], names: list[str], transform: bool,
                     out: list[tuple[list[Any], list[str]]]) -> None:
    """Every animated property under ``node``: (JSON path, name parts)."""
    if isinstance(node, Mapping):
        for key, val in node.items():
            if key in ("nm", "mn", "ty", "hd", "ix", "cix", "np", "bm", "d", "ind", "parent"):
                continue
            part = str(TRANSFORM_NAMES.get(key, key) if transform else key)
            if _animated(val):
                out.append(([*path, key], [*names, part]))
            elif isinstance(val, (Mapping, list)):
                _find_properties(val, [*path, key], [*names, part] if key not in ("it", "shapes") else names,
                                 False, out)
    elif isinstance(node, list):
        for i, item in enumerate(node):
            if not isinstance(item, Mapping):
                continue
            if item.get("ty") == "tr":  # a shape group's transform
                _find_properties(item, [*path, i], [*names, "transform"], True, out)
            else:
                _find_properties(item, [*path, i], [*names, _label(node, i, "item")], False, out)


def _numbers(x: Any, where: str, ctx: _Ctx) -> list[float]:
    vals = x if isinstance(x, list) else [x]
    if not vals or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                           for v in vals):
        raise ctx.error(where, f"expected a number or a list of numbers, found {json.dumps(x)[:60]}")
    return [float(v) for v in vals]


def _ease(e: Any, dims: int, where: str, ctx: _Ctx, default: float) -> tuple[np.ndarray, np.ndarray]:
    """An easing handle {x, y} (numbers or per-dimension lists) as (x, y) arrays of ``dims``."""
    if e is None:
        return np.full(dims, default), np.full(dims, default)
    if not isinstance(e, Mapping) or "x" not in e or "y" not in e:
        raise ctx.error(where, "an easing handle needs x and y")
    out = []
    for c in ("x", "y"):
        v = np.asarray(_numbers(e[c], f"{where}.{c}", ctx))
        if len(v) == 1:
            v = np.full(dims, v[0])
        elif len(v) < dims:
            raise ctx.error(where, f"{c} has {len(v)} values for {dims} dimensions")
        out.append(v[:dims])
    return out[0], out[1]


def _dim_names(code: str, dims: int) -> list[str]:
    if dims == 1:
        return [""]
    if code in ("c", "sc", "fc") and dims in (3, 4):
        return [f".{c}" for c in _RGBA[:dims]]
    if dims <= 3:
        return [f".{a}" for a in _AXES[:dims]]
    return [f".{j}" for j in range(dims)]


def _bezier(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray, p3: np.ndarray, u: np.ndarray) -> np.ndarray:
    m = 1 - u
    return cast(np.ndarray, (m**3)[:, None] * p0 + (3 * m * m * u)[:, None] * p1
                + (3 * m * u * u)[:, None] * p2 + (u**3)[:, None] * p3)


def _ease_progress(x1: float, y1: float, x2: float, y2: float, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The CSS cubic-bezier easing (0,0),(x1,y1),(x2,y2),(1,1) at normalised times: progress and
    its derivative d progress / d tau."""
    from ..piecewise import solve_bezier_x

    xs = np.tile([0.0, x1, x2, 1.0], (len(tau), 1))
    u = solve_bezier_x(xs, tau)
    ys = np.array([0.0, y1, y2, 1.0])
    xx = np.array([0.0, x1, x2, 1.0])
    m = 1 - u

    def d(c: np.ndarray) -> np.ndarray:
        return cast(np.ndarray, 3 * (m * m * (c[1] - c[0]) + 2 * m * u * (c[2] - c[1]) + u * u * (c[3] - c[2])))

    y = m**3 * ys[0] + 3 * m * m * u * ys[1] + 3 * m * u * u * ys[2] + u**3 * ys[3]
    with np.errstate(divide="ignore", invalid="ignore"):
        dy = np.where(d(xx) > 0, d(ys) / d(xx), 0.0)
    return y, dy


def _spatial_segment(s0: np.ndarray, s1: np.ndarray, to: np.ndarray, ti: np.ndarray,
                     ease: tuple[float, float, float, float],
                     t0: float, t1: float, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Positions and velocities (per frame) along one spatial segment at ``times`` in [t0, t1]."""
    p0, p1, p2, p3 = s0, s0 + to, s1 + ti, s1
    u = np.linspace(0.0, 1.0, ARC_SAMPLES + 1)
    pts = _bezier(p0, p1, p2, p3, u)
    arc = np.concatenate(([0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))))
    total = arc[-1]
    h = t1 - t0
    tau = (times - t0) / h
    prog, dprog = _ease_progress(ease[0], ease[1], ease[2], ease[3], tau)
    if total <= 0:
        return np.tile(p0, (len(times), 1)), np.zeros((len(times), len(p0)))
    uu = np.interp(prog * total, arc, u)
    pos = _bezier(p0, p1, p2, p3, uu)
    m = 1 - uu
    dpdu = 3 * ((m * m)[:, None] * (p1 - p0) + (2 * m * uu)[:, None] * (p2 - p1) + (uu * uu)[:, None] * (p3 - p2))
    speed = np.linalg.norm(dpdu, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        dudt = np.where(speed > 0, total * dprog / (h * speed), 0.0)
    return pos, dpdu * dudt[:, None]


def _keyed(keys: list[tuple[Any, ...]], per_key: bool, weighted: bool = True) -> Curve | dict[str, Any]:
    """One dimension's keys, each ``(t, v, interp, in_handle, out_handle, v_in)`` with free
    tangents: a Curve of Key objects (the per-key reference) or the same keys as columns for
    :func:`motioncurves.columns.curves`."""
    if per_key:
        return Curve([Key(t, v, interp, ("free", "free"), hin, hout, v_in=vin)
                      for t, v, interp, hin, hout, vin in keys], weighted=weighted)
    t, v, interp, hin, hout, vin = zip(*keys, strict=True)
    dual = any(x is not None for x in vin)
    return {"t": np.array(t, dtype=float), "v": np.array(v, dtype=float), "interp": list(interp), "tangent": "free",
            "in": np.array(hin, dtype=float).reshape(-1, 2), "out": np.array(hout, dtype=float).reshape(-1, 2),
            "v_in": np.array([math.nan if x is None else x for x in vin], dtype=float) if dual else None,
            "weighted": weighted}


def _property_curves(prop: Mapping[str, Any], where: str, st: float, sr: float, fps: float,
                     ctx: _Ctx, per_key: bool = True) -> list[Curve | dict[str, Any]]:
    frames = prop["k"]
    n = len(frames)
    times = []
    values: list[list[float] | None] = []
    for k, kf in enumerate(frames):
        t = kf.get("t")
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not math.isfinite(t):
            raise ctx.error(f"{where} keyframe {k}", f"t must be a number, found {json.dumps(t)}")
        times.append(float(t) * sr + st)
        values.append(_numbers(kf["s"], f"{where} keyframe {k}.s", ctx) if "s" in kf else None)
        if k and times[k] < times[k - 1]:
            raise ctx.error(f"{where} keyframe {k}", f"time {t!r} is before the previous keyframe's")
    # Bodymovin 4: the end value on the keyframe, the last keyframe without one
    for k in range(n):
        if values[k] is None:
            prev = frames[k - 1] if k else None
            if prev is not None and "e" in prev:
                values[k] = _numbers(prev["e"], f"{where} keyframe {k - 1}.e", ctx)
            elif k:
                values[k] = values[k - 1]
            else:
                raise ctx.error(f"{where} keyframe 0", "a keyframe needs a value s")
    dims = len(values[0] or [])
    if any(len(v or []) != dims for v in values):
        raise ctx.error(where, "keyframes give different numbers of dimensions")
    v = np.array(values, dtype=float)
    ends = v.copy()  # the value each segment arrives at
    for k in range(n - 1):
        e = frames[k].get("e")
        ends[k + 1] = _numbers(e, f"{where} keyframe {k}.e", ctx) if e is not None else v[k + 1]
    # keyframes at the same time: a jump; the later one keeps its value and easing, the value
    # arriving there becomes its v_in
    same = [k for k in range(1, n) if times[k] == times[k - 1]]
    if same:
        keep = [k for k in range(n) if k + 1 not in same]
        arriving = ends.copy()
        for k in same:
            arriving[k] = ends[k - 1]
        frames = [frames[k] for k in keep]
        times = [times[k] for k in keep]
        v, ends = v[keep], arriving[keep]
        n = len(frames)
    spatial = any(isinstance(kf.get("to"), list) and any(x != 0 for x in kf["to"]) or
                  isinstance(kf.get("ti"), list) and any(x != 0 for x in kf["ti"]) for kf in frames[:-1])
    if spatial and dims >= 2:
        return _baked_spatial(frames, times, v, ends, dims, where, fps, ctx, per_key)
    keys: list[list[tuple[Any, ...]]] = [[] for _ in range(dims)]
    for k in range(n):
        kf = frames[k]
        hold = bool(kf.get("h")) and k < n - 1
        ox, oy = _ease(kf.get("o"), dims, f"{where} keyframe {k}.o", ctx, 1 / 3) if k < n - 1 else (None, None)
        prev_i = _ease(frames[k - 1].get("i"), dims, f"{where} keyframe {k - 1}.i", ctx, 2 / 3) if k else None
        dt_out = times[k + 1] - times[k] if k < n - 1 else 0.0
        dt_in = times[k] - times[k - 1] if k else 0.0
        for j in range(dims):
            out_h = in_h = None
            if k < n - 1 and not hold:
                dv = ends[k + 1, j] - v[k, j]
                assert ox is not None and oy is not None
                out_h = (float(min(max(ox[j], 0.0), 1.0) * dt_out), float(oy[j] * dv))
            if k and prev_i is not None and not (bool(frames[k - 1].get("h"))):
                dv = ends[k, j] - v[k - 1, j]
                ix, iy = prev_i
                in_h = (float((min(max(ix[j], 0.0), 1.0) - 1.0) * dt_in), float((iy[j] - 1.0) * dv))
            vin = float(ends[k, j]) if k and ends[k, j] != v[k, j] else None
            keys[j].append((times[k], float(v[k, j]), "constant" if hold else "bezier",
                            in_h or (-dt_in / 3 if k else -1.0, 0.0), out_h or (dt_out / 3 if dt_out else 1.0, 0.0),
                            vin))
    return [_keyed(ks, per_key) for ks in keys]


def _baked_spatial(frames: list[Any], times: list[float], v: np.ndarray, ends: np.ndarray, dims: int,
                   where: str, fps: float, ctx: _Ctx, per_key: bool = True) -> list[Curve | dict[str, Any]]:
    n = len(frames)
    ts: list[float] = []
    pos: list[np.ndarray] = []
    vel: list[np.ndarray] = []
    holds: list[bool] = []
    for k in range(n - 1):
        kf = frames[k]
        t0, t1 = times[k], times[k + 1]
        grid = np.arange(math.ceil(t0), math.floor(t1) + 1, dtype=float)
        grid = np.unique(np.concatenate(([t0], grid[(grid > t0) & (grid < t1)])))
        if kf.get("h"):
            ts.extend(grid.tolist())
            pos.extend([v[k]] * len(grid))
            vel.extend([np.zeros(dims)] * len(grid))
            holds.extend([True] * len(grid))
            continue
        to = np.asarray(_numbers(kf.get("to", [0.0] * dims), f"{where} keyframe {k}.to", ctx)[:dims])
        ti = np.asarray(_numbers(kf.get("ti", [0.0] * dims), f"{where} keyframe {k}.ti", ctx)[:dims])
        if len(to) != dims or len(ti) != dims:
            raise ctx.error(f"{where} keyframe {k}", "to/ti must have one value per dimension")
        ox, oy = _ease(kf.get("o"), 1, f"{where} keyframe {k}.o", ctx, 1 / 3)
        ix, iy = _ease(kf.get("i"), 1, f"{where} keyframe {k}.i", ctx, 2 / 3)
        ease = (float(np.clip(ox[0], 0, 1)), float(oy[0]), float(np.clip(ix[0], 0, 1)), float(iy[0]))
        p, dp = _spatial_segment(v[k], ends[k + 1], to, ti, ease, t0, t1, grid)
        ts.extend(grid.tolist())
        pos.extend(p)
        vel.extend(dp)
        holds.extend([False] * len(grid))
    ts.append(times[-1])
    pos.append(v[-1])
    vel.append(vel[-1] if vel else np.zeros(dims))
    holds.append(False)
    ctx.note("lottie.baked", f"{where}: a spatial path (to/ti tangents), baked into keys at every frame with their "
             "velocities")
    tt = np.asarray(ts)
    out = []
    for j in range(dims):
        keys = []
        for i, t in enumerate(ts):
            h_in = tt[i] - tt[i - 1] if i else 1.0
            h_out = tt[i + 1] - tt[i] if i < len(ts) - 1 else 1.0
            s = float(vel[i][j])
            keys.append((t, float(pos[i][j]), "constant" if holds[i] else "bezier", (-h_in / 3, -s * h_in / 3),
                         (h_out / 3, s * h_out / 3), None))
        out.append(_keyed(keys, per_key, weighted=False))
    return out


def read_lottie(path: str | os.PathLike[str]) -> Clip:
    r"""The animated properties of a Lottie JSON file as a clip.

    Parameters
    ----------
    path : str or os.PathLike
        The Lottie ``.json`` file.

    Returns
    -------
    Clip
        One channel per animated component, ``LAYER.transform.position.x`` ..., in frames at the
        document's frame rate; the document in ``meta`` for writing back.

    Raises
    ------
    FormatError
        For a document that is not valid Lottie (naming the file and place).

    Notes
    -----
    Lottie keyframes hold a cubic Bézier easing per segment with handles normalised to the
    segment (``o`` and ``i``, :math:`x, y \in [0, 1]`): a weighted Bézier key in motioncurves terms,
    exact; hold keyframes become ``constant`` keys.

    References
    ----------
    .. [1] Lottie Animation Community, *Lottie Specification*, https://lottie.github.io/lottie-spec/
    .. [2] LottieFiles, "Lottie docs: keyframes and easing", https://lottiefiles.github.io/lottie-docs/

    Examples
    --------
    >>> import json
    >>> doc = {"v": "5.7.0", "fr": 30, "ip": 0, "op": 30, "w": 100, "h": 100, "layers": [
    ...     {"ty": 4, "nm": "ball", "ip": 0, "op": 30, "st": 0, "shapes": [], "ks": {
    ...         "o": {"a": 0, "k": 100}, "r": {"a": 0, "k": 0}, "s": {"a": 0, "k": [100, 100]},
    ...         "a": {"a": 0, "k": [0, 0]},
    ...         "p": {"a": 1, "k": [{"t": 0, "s": [50, 0], "o": {"x": [0.3], "y": [0]},
    ...                              "i": {"x": [0.7], "y": [1]}}, {"t": 30, "s": [50, 100]}]}}}]}
    >>> _ = open("ball.json", "w").write(json.dumps(doc))
    >>> from motioncurves.io.lottie import read_lottie
    >>> clip = read_lottie("ball.json")
    >>> clip.names, clip["ball.transform.position.y"](15.0)
    (('ball.transform.position.x', 'ball.transform.position.y'), 50.0)
    """
    from ..format import read_file_bytes

    file = str(path)
    raw = read_file_bytes(path)
    try:
        doc = json.loads(raw)
    except (ValueError, RecursionError) as e:
        raise FormatError(f"not valid JSON: {e}", file=file) from None
    return _read_doc(doc, file)


def _read_doc(doc: Any, file: str, per_key: bool = False) -> Clip:
    ctx = _Ctx(file)
    if not isinstance(doc, Mapping) or not isinstance(doc.get("layers"), list):
        raise FormatError("not a Lottie document: no layers", file=file)
    fps = doc.get("fr")
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not math.isfinite(fps) or fps <= 0:
        raise FormatError(f"fr (the frame rate) must be a positive number, found {json.dumps(fps)}", file=file)
    channels: dict[str, Any] = {}
    mapping: dict[str, Any] = {}
    layers = doc["layers"]
    for li, layer in enumerate(layers):
        if not isinstance(layer, Mapping):
            raise ctx.error(f"layers[{li}]", "a layer must be an object")
        lname = _label(layers, li, "layer")
        st = layer.get("st", 0.0)
        sr = layer.get("sr", 1.0)
        if not all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in (st, sr)) \
                or sr <= 0:
            raise ctx.error(f"layer {lname!r}", "st and sr must be numbers (sr > 0)")
        props: list[tuple[list[Any], list[str]]] = []
        if isinstance(layer.get("ks"), Mapping):
            _find_properties(layer["ks"], ["layers", li, "ks"], [lname, "transform"], True, props)
        for key in ("shapes", "ef", "masksProperties", "t"):
            if isinstance(layer.get(key), (list, Mapping)):
                _find_properties(layer[key], ["layers", li, key], [lname], False, props)
        for jpath, parts in props:
            node: Any = doc
            for p in jpath:
                node = node[p]
            where = f"layer {lname!r} property {'.'.join(parts[1:])}"
            first = node["k"][0].get("s", node["k"][0].get("e"))
            if isinstance(first, list) and first and not all(isinstance(x, (int, float)) for x in first):
                ctx.note("lottie.not-read", f"{where}: not numbers (an animated shape path), not read")
                continue
            curves = _property_curves(node, where, float(st), float(sr), float(fps), ctx, per_key)
            base = ".".join(parts)
            for j, (cv, suffix) in enumerate(zip(curves, _dim_names(str(jpath[-1]), len(curves)), strict=True)):
                name = base + suffix
                if name in channels:
                    name = f"{name}[{'.'.join(map(str, jpath))}]"
                channels[name] = cv
                mapping[name] = {"path": jpath, "dim": j, "dims": len(curves), "st": float(st), "sr": float(sr)}
    inner = [lay for a in doc.get("assets") or [] if isinstance(a, Mapping) and isinstance(a.get("layers"), list)
             for lay in a["layers"]]
    skipped = [_count_animated(lay) for lay in inner]
    if sum(skipped):  # (layers whose properties are all static lose nothing animated)
        n, m = sum(skipped), sum(1 for k in skipped if k)
        ctx.note("lottie.not-read", f"layers inside precompositions (assets) are not read: {n} animated propert"
                 f"{'ies' if n != 1 else 'y'} in {m} asset layer{'s' if m != 1 else ''} skipped")
    names = [name for name, ch in channels.items() if isinstance(ch, dict)]
    if names:  # every property's keys in one key table
        from .. import columns

        channels.update(zip(names, columns.curves([channels[n] for n in names], names, file), strict=True))
    meta = {"source": {"format": "lottie", "file": Path(file).name},
            "lottie": {"document": doc, "channels": mapping, "notes": [n.text for n in ctx.notes]}}
    clip = Clip(channels, fps=float(fps), time_unit="frame", meta=meta)
    record(ctx.notes)
    return clip


# -------------------------------------------------------------------------------------------------
# writing
# -------------------------------------------------------------------------------------------------


def _segment_ease(c: Curve, k: int) -> tuple[float, float, float, float] | None:
    """Segment k of a curve as a normalised cubic-bezier easing (x1, y1, x2, y2), or None when it
    is not one (easing presets, step-next, polynomials above cubic)."""
    pw = c.piecewise
    kind = int(pw.kinds[k])
    row = pw.coef[k]
    t0, t1 = float(pw.breaks[k]), float(pw.breaks[k + 1])
    h = t1 - t0
    if kind == BEZIER:
        x0, x1, x2, x3, y0, y1, y2, y3 = (float(x) for x in row[:8])
        dv = y3 - y0
        a, b = (x1 - x0) / h, (x2 - x0) / h
        if dv == 0:  # no value change: any y works (the caller fills it in from a moving dimension)
            return (a, math.nan, b, math.nan) if abs(y1 - y0) < 1e-12 and abs(y2 - y0) < 1e-12 else None
        return a, (y1 - y0) / dv, b, (y2 - y0) / dv
    if kind != POLY or (len(row) > 4 and np.any(row[4:] != 0)):
        return None
    c0, c1, c2, c3 = (float(x) for x in row[:4])
    y0, y3 = c0, c0 + h * (c1 + h * (c2 + h * c3))
    # Bernstein control values of the cubic on the segment (x at thirds)
    y1 = c0 + c1 * h / 3
    y2 = c0 + 2 * c1 * h / 3 + c2 * h * h / 3
    dv = y3 - y0
    if dv == 0:
        return (1 / 3, math.nan, 2 / 3, math.nan) if abs(y1 - y0) < 1e-12 and abs(y2 - y0) < 1e-12 else None
    return 1 / 3, (y1 - y0) / dv, 2 / 3, (y2 - y0) / dv


def _fill_still(eases: list[tuple[float, float, float, float]]) -> list[tuple[float, float, float, float]]:
    """Dimensions that do not move (y undefined) take the easing y of one that does, as Lottie
    exporters write one easing for all dimensions; with none moving, y = x (linear)."""
    moving = next((e for e in eases if not math.isnan(e[1])), None)
    out = []
    for e in eases:
        if math.isnan(e[1]):
            e = (e[0], moving[1], e[2], moving[3]) if moving is not None else (e[0], e[0], e[2], e[2])
        out.append(e)
    return out


def _tidy(x: float) -> float:
    """An easing coordinate without the last-bit noise of the round trip through handles
    (0.6670000000000001 -> 0.667) and without a negative zero."""
    return float(f"{x:.15g}") + 0.0


def _exact_keyframes(curves: list[Curve]) -> list[dict[str, Any]] | None:
    """Keyframes for a property whose dimensions share key times, holds and value jumps."""
    times = curves[0].times
    if not all(len(c.keys) == len(times) and np.array_equal(c.times, times) for c in curves[1:]):
        return None
    if any(k.v_in is not None for c in curves for k in c.keys):
        return None
    holds = [[k.interp == "constant" for k in c.keys[:-1]] for c in curves]
    if any(h != holds[0] for h in holds[1:]):
        return None
    out: list[dict[str, Any]] = []
    n = len(times)
    for k in range(n):
        kf: dict[str, Any] = {"t": float(times[k]), "s": [float(c.keys[k].v) for c in curves]}
        if k < n - 1:
            if holds[0][k]:
                kf["h"] = 1
            else:
                found = [_segment_ease(c, k) for c in curves]
                if any(e is None for e in found):
                    return None
                eases = _fill_still(found)  # type: ignore[arg-type]
                kf["o"] = {"x": [_tidy(e[0]) for e in eases if e], "y": [_tidy(e[1]) for e in eases if e]}
                kf["i"] = {"x": [_tidy(e[2]) for e in eases if e], "y": [_tidy(e[3]) for e in eases if e]}
        out.append(kf)
    return out


#: the share of a dimension's tolerance (1e-6 of its range) its fitted keyframes aim at
FIT_SHARE = 0.5
#: the deepest bisection of one interval between the dimensions' breakpoints
FIT_DEPTH = 40


def _dim_function(c: Curve, lo: float, hi: float) -> Any:
    """``f(t, d)`` of ``c`` on [lo, hi] (inside one of its segments or beyond its keys) whose values
    at lo and hi are the one-sided limits from inside the interval."""
    from .usd import _raw_segment

    pw = c.piecewise
    b = np.asarray(pw.breaks, dtype=float)
    mid = 0.5 * (lo + hi)
    if b[0] <= mid <= b[-1] and len(b) > 1:
        s = int(np.searchsorted(b, mid, side="right")) - 1
        return _raw_segment(pw, min(max(s, 0), len(b) - 2))
    # beyond the keys, [lo, hi] lies inside one piece of a repetition (the breaks' images are
    # breakpoints): its ends are the limits from inside
    edge = 8 * np.spacing(max(abs(lo), abs(hi), 1.0))
    a, e = (lo + edge, hi - edge) if hi - lo > 4 * edge else (mid, mid)
    return lambda t, d=0: np.asarray(pw(np.clip(np.asarray(t, dtype=float), a, e), d), dtype=float)


def _fitted_keyframes(curves: list[Curve], tol: list[float]) -> list[dict[str, Any]]:
    r"""Keyframes for dimensions Lottie has no exact keyframes for (easing presets, step-next,
    dimensions keyed at different times): on every interval between the dimensions' breakpoints,
    cubic Hermite pieces in time (a keyframe's Bezier with time handles at a third and two
    thirds, value handles :math:`m h / 3` normalised by the piece's change :math:`\Delta v`),
    bisected until each dimension is within ``tol`` at the piece's check points
    (:func:`motioncurves.io.usd.hermite_pieces`' rule), and where a piece's :math:`\Delta v` is 0 in
    a dimension that moves. A jump at a breakpoint (a dual value, a held segment's end) is two
    keyframes at its time, the first arriving and the second leaving (a value held for a single
    instant has no keyframe); a held dimension is flat."""
    from .readback import images
    from .usd import _piece

    own = [np.asarray(c.piecewise.breaks, dtype=float) for c in curves]
    span = float(min(b[0] for b in own)), float(max(b[-1] for b in own))
    # each dimension's breakpoints, and their images in its repetitions inside the others' keys
    breaks = np.unique(np.concatenate([images(c, b, *span) for c, b in zip(curves, own, strict=True)]))
    breaks = breaks[(breaks >= span[0]) & (breaks <= span[1])]
    nd = len(curves)
    pieces: list[tuple[float, float, list[Any]]] = []
    for a, e in zip(breaks[:-1].tolist(), breaks[1:].tolist(), strict=True):
        fns = [_dim_function(c, a, e) for c in curves]
        todo = [(a, e, FIT_DEPTH)]
        while todo:
            lo, hi, depth = todo.pop()
            found = [_piece(f, lo, hi) for f in fns]
            bad = any(err > tol[d] for d, (_, err) in enumerate(found))
            # a piece that moves but returns to its start value has no normalised easing
            flat = any(p.v0 == p.v1 and (abs(p.m0) + abs(p.m1)) * (hi - lo) > tol[d]
                       for d, (p, _) in enumerate(found))
            if (bad or flat) and depth > 0 and hi - lo > 64 * np.spacing(max(abs(lo), abs(hi), 1.0)):
                mid = 0.5 * (lo + hi)
                todo += [(mid, hi, depth - 1), (lo, mid, depth - 1)]
                continue
            pieces.append((lo, hi, [p for p, _ in found]))
    out: list[dict[str, Any]] = []
    for j, (lo, hi, ps) in enumerate(pieces):
        start = [p.v0 for p in ps]
        if j and any(x != y for x, y in zip(out[-1]["s"], start, strict=True)):
            out[-1].pop("o", None)  # the keyframe that arrives: a zero-length segment to the one leaving
            out[-1].pop("i", None)
            out[-1]["o"] = {"x": [0.0] * nd, "y": [0.0] * nd}
            out[-1]["i"] = {"x": [1.0] * nd, "y": [1.0] * nd}
            out.append({"t": lo, "s": start})
        h = hi - lo
        eases = []
        for p in ps:
            dv = p.v1 - p.v0
            if dv == 0:
                eases.append((1 / 3, math.nan, 2 / 3, math.nan))
            else:
                eases.append((1 / 3, p.m0 * h / 3 / dv, 2 / 3, 1 - p.m1 * h / 3 / dv))
        eases = _fill_still(eases)
        kf = out[-1] if out and out[-1]["t"] == lo and "o" not in out[-1] else None
        if kf is None:
            kf = {"t": lo, "s": start}
            out.append(kf)
        kf["o"] = {"x": [e[0] for e in eases], "y": [e[1] for e in eases]}
        kf["i"] = {"x": [e[2] for e in eases], "y": [e[3] for e in eases]}
        out.append({"t": hi, "s": [p.v1 for p in ps]})
    return out


def write_lottie(clip: Clip, path: str | os.PathLike[str],
                 base: str | os.PathLike[str] | None = None) -> dict[str, dict[str, Any]]:
    r"""Write a clip's channels into a Lottie document, atomically; report what a reader sees.

    Parameters
    ----------
    clip : Clip
        The clip (read from a Lottie file, or naming properties of ``base``).
    path : str or os.PathLike
        The file to write.
    base : str or os.PathLike, optional
        The document the channels belong to (default the one the clip was read from).

    Returns
    -------
    dict
        Per channel: ``keys`` written, ``max_error`` measured on the file read back on the grid of
        :func:`motioncurves.measure.dense_times`, ``at`` (its time), ``readers`` (the error per
        reader), ``fitted`` (whether segments had to be fitted) and ``notes`` (what changed).

    Raises
    ------
    FormatError
        Without a document to write into, for channels that cannot be written, or a file that cannot
        be written.

    Notes
    -----
    Lottie's handles are normalised to each segment and its time is in frames; what it cannot hold
    (extrapolation, dual values) is baked or reported.

    References
    ----------
    .. [1] Lottie Animation Community, *Lottie Specification*, https://lottie.github.io/lottie-spec/
    .. [2] LottieFiles, "Lottie docs: keyframes and easing", https://lottiefiles.github.io/lottie-docs/

    Examples
    --------
    >>> import json
    >>> doc = {"v": "5.7.0", "fr": 30, "ip": 0, "op": 30, "w": 100, "h": 100, "layers": [
    ...     {"ty": 4, "nm": "ball", "ip": 0, "op": 30, "st": 0, "shapes": [], "ks": {
    ...         "o": {"a": 0, "k": 100}, "r": {"a": 0, "k": 0}, "s": {"a": 0, "k": [100, 100]},
    ...         "a": {"a": 0, "k": [0, 0]},
    ...         "p": {"a": 1, "k": [{"t": 0, "s": [50, 0], "o": {"x": [0.3], "y": [0]},
    ...                              "i": {"x": [0.7], "y": [1]}}, {"t": 30, "s": [50, 100]}]}}}]}
    >>> _ = open("ball.json", "w").write(json.dumps(doc))
    >>> from motioncurves.io.lottie import read_lottie, write_lottie
    >>> report = write_lottie(read_lottie("ball.json"), "out.json", base="ball.json")
    >>> report["ball.transform.position.y"]["max_error"]
    0.0
    """
    from ..format import write_atomic

    file = str(path)
    meta = clip.meta if isinstance(clip.meta, Mapping) else {}
    lot = meta.get("lottie") if isinstance(meta.get("lottie"), Mapping) else None
    if base is not None:
        src = read_lottie(base)
        lot = src.meta["lottie"] if isinstance(src.meta, Mapping) else None
    if lot is None or not isinstance(lot.get("document"), Mapping):
        raise FormatError("writing Lottie needs the document the channels belong to: read the clip from a "
                          "Lottie file, or give the document (--base DOC.json; write_lottie's base=)", file=file)
    doc = copy.deepcopy(dict(lot["document"]))
    mapping = lot.get("channels") or {}
    groups: dict[tuple[Any, ...], dict[int, tuple[str, Curve]]] = {}
    for name, ch in clip.channels.items():
        m = mapping.get(name)
        if m is None:
            continue
        if not isinstance(ch, Curve):
            raise FormatError(f"channel {name!r} is not a keyed scalar channel", file=file, channel=name)
        groups.setdefault(tuple(m["path"]), {})[int(m["dim"])] = (name, ch)
    if not groups:
        raise FormatError("no channel of the clip names a property of the Lottie document", file=file)
    notes: dict[str, list[str]] = {name: [] for name in clip.channels}
    per = clip.fps if clip.time_unit == "second" else 1.0
    for jpath, dims in groups.items():
        first = mapping[next(iter(dims.values()))[0]]
        n_dims = int(first["dims"])
        node: Any = doc
        for p in jpath:
            node = node[p]
        if set(dims) != set(range(n_dims)):
            missing = sorted(set(range(n_dims)) - set(dims))
            raise FormatError(f"property {'.'.join(map(str, jpath))}: dimension {missing[0]} has no channel",
                              file=file)
        curves = [dims[j][1] for j in range(n_dims)]
        if per != 1.0:
            curves = [c.with_keys([k.replace(t=k.t * per) for k in c.keys]) for c in curves]
        kfs = _exact_keyframes(curves)
        if kfs is None:
            from .readback import tolerance_of

            kfs = _fitted_keyframes(curves, [FIT_SHARE * tolerance_of(c, 1e-6) for c in curves])
            for nm, _ in dims.values():
                notes[nm].append(f"{dims[0][0].rsplit('.', 1)[0]}: fitted with {len(kfs)} cubic keyframes (its "
                                 "dimensions' keys or interpolations have no exact Lottie keyframes)")
        st, sr = float(first["st"]), float(first["sr"])
        for kf in kfs:
            kf["t"] = (kf["t"] - st) / sr
            if node.get("k") and isinstance(node["k"][0], Mapping) and not isinstance(node["k"][0].get("s"), list) \
                    and n_dims == 1:
                kf["s"] = kf["s"][0]
        node["a"] = 1
        node["k"] = kfs
    try:
        write_atomic(path, json.dumps(doc, separators=(",", ":"), allow_nan=False))
    except (OSError, ValueError) as e:
        raise FormatError(f"cannot write: {getattr(e, 'strerror', None) or e}", file=file) from None
    from .readback import report_of_file

    written = {nm for dims in groups.values() for nm, _ in dims.values()}
    part = clip.replace(channels={n: ch for n, ch in clip.channels.items() if n in written})
    report = report_of_file(part, read_lottie(path), target="Lottie",
                            holds="cubic-bezier keyframes, held beyond the first and last")
    for n in clip.channels:
        if n in report:
            report[n]["notes"][:0] = notes[n]
        else:
            report[n] = {"keys": 0, "max_error": math.inf, "at": None, "readers": {}, "fitted": False,
                         "notes": ["not written: the channel names no property of the Lottie document"]}
    return report
