"""FBX import (binary and ASCII) through ufbx: one clip per animation stack.

``read_fbx(path, layer=None)`` loads the file with the ``ufbx`` package from PyPI (``pip install
ufbx==0.0.5``: generated bindings of the ufbx C loader, ufbx v0.x, with prebuilt wheels; the other
bindings tried, ``pyufbx`` 0.0.7 and ``pufbx`` 0.1.0, do not expose key tangents or extrapolation)
and returns ``{stack name: Clip}``. Each clip is in seconds (``time_unit="second"``, ``fps`` from
the file's global settings) and holds the curves of the stack's first (base) layer, or of the layer
``layer`` names (its full name ``"Take 001:AnimLayer1"`` or the part after the colon) or numbers.

Channels are named ``NODE.PROPERTY.COMPONENT``: the node name, the FBX property name as written
(``Lcl Translation``, ``Lcl Rotation``, ``Lcl Scaling``, ``Visibility``, ``FocalLength``, ...) and
the lower-case component of the curve node (``x``, ``y``, ``z``); a property animated through a
single component that is not X/Y/Z (``d|Visibility``) gives ``NODE.PROPERTY``. A node's
``Lcl Translation`` channels have the file's length unit (``UnitScaleFactor``: ``"cm"`` from Maya),
its ``Lcl Rotation`` channels ``"deg"`` and the node's ``RotationOrder`` as ``rotation_order``
(the composition order: eEulerXYZ, X acting first, is ``"ZYX"``).

What ufbx resolves, and so motioncurves imports exactly as ufbx evaluates it
--------------------------------------------------------------------------------
FBX keys carry Maya's and MotionBuilder's tangent modes as attribute flags (``KeyAttrFlags``:
auto with bias, spline, clamped, TCB, user/break, velocity, weighted) plus their data
(``KeyAttrDataFloat``: slopes, weights, velocities, TCB parameters). ufbx turns every key into a
time-parametric cubic Bezier key at load time: a value, the interpolation of the segment leaving
it (constant-previous, constant-next, linear, cubic) and left/right handles ``(dx, dy)``. Those are
imported as ``free`` handles of a weighted channel (``in = (-left.dx, -left.dy)``,
``out = (right.dx, right.dy)``), so every tangent mode, weight and broken tangent evaluates as
ufbx evaluates it; ``ufbx_evaluate_curve`` is itself the parametric Bezier through those handles.
Interpolations: constant-previous -> ``constant``, constant-next -> ``step_next``, linear ->
``linear``, cubic -> ``bezier``. Extrapolation (``Pre-/Post-Extrapolation``): constant ->
``constant``, repeat -> ``cycle``, mirror -> ``oscillate``, keep slope -> ``linear`` (the slope of
the end key's outer handle, as ufbx), relative repeat -> ``cycle_offset``; a repetition count N
becomes ``count`` N with ``beyond: "constant"``. Cycles get ``seam: "far"``: at an exact repetition
boundary where a cycle jumps, ufbx (as Maya) takes the repetition farther from the keys.

Each channel's ``meta`` records ``{"fbx": {"node", "property", "component", "layer"}}``; the
clip's ``meta`` records the stack, its time span and the layer read. motioncurves does not write
FBX.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .. import columns
from ..clip import Clip
from ..curve import Curve
from ..errors import FormatError
from ..extrapolation import Extrapolation
from ..format import require_file
from ..keys import Key
from . import _ufbx_extract
from ._notes import FIGURE, Note, record

__all__ = ["read_fbx", "unroll", "UFBX_PIP"]

#: The pip line that installs the binding this module uses.
UFBX_PIP = "ufbx==0.0.5"

_INTERP = {0: "constant", 1: "step_next", 2: "linear", 3: "bezier"}
_EXTRAP = {0: "constant", 1: "cycle", 2: "oscillate", 3: "linear", 4: "cycle_offset"}


def _ufbx(file: str) -> Any:
    from ..errors import require

    ufbx = require("ufbx", "fbx", "reading FBX")
    if not hasattr(ufbx, "load_file") or not hasattr(ufbx, "ExtrapolationMode"):
        raise FormatError(f"the installed 'ufbx' module is not the ufbx binding this reader uses "
                          f"(pip install {UFBX_PIP})", file=file)
    return ufbx


def _ufbx_folder(ufbx: Any) -> str | None:
    """The folder ufbx is imported from (its package's parent), for a child without site."""
    origin = getattr(ufbx, "__file__", None)
    if not isinstance(origin, str):
        return None
    here = os.path.dirname(os.path.abspath(origin))
    return os.path.dirname(here) if os.path.basename(origin).startswith("__init__.") else here


def _slope(h: tuple[float, float]) -> float:
    return h[1] / h[0] if h[0] > 0 or h[0] < 0 else 0.0


def _extrapolation(e: Sequence[int], keys: list[Key], file: str, channel: str, side: str) -> Extrapolation:
    h = keys[0].out_handle if side == "pre" else keys[-1].in_handle
    return _extrapolation_of(e, h, len(keys), file, channel, side)


def _extrapolation_of(e: Sequence[int], h: tuple[float, float] | None, n: int, file: str, channel: str,
                      side: str) -> Extrapolation:
    """One side's extrapolation; ``h`` is the end key's inward handle (the first key's out handle
    for ``pre``, the last key's in handle for ``post``), ``n`` the number of keys."""
    mode = int(e[0])
    if mode not in _EXTRAP:
        raise FormatError(f"unknown FBX extrapolation mode {mode}", file=file, channel=channel, field=side)
    name = _EXTRAP[mode]
    count = int(e[1])
    if name == "linear":
        # ufbx's keep-slope continues the end key's inward handle (its outward one has no extent)
        return Extrapolation("linear", slope=_slope(h) if h is not None and n > 1 else 0.0)
    if name in ("cycle", "cycle_offset", "oscillate") and count >= 0:
        # Repetition 0 means no repetition at all: the end value is held.
        return Extrapolation(name, count=count, seam="far") if count >= 1 else Extrapolation("constant")
    # ufbx, as Maya, gives an exact repetition boundary to the repetition farther from the keys
    return Extrapolation(name, seam="far") if name in ("cycle", "cycle_offset", "oscillate") else Extrapolation(name)


def _holds_differently(e: Extrapolation) -> bool:
    """Whether ufbx's "hold the value reached after the last repetition" differs from the engine's
    ``beyond: constant`` (which holds the original end key): relative repeats and odd mirrors."""
    if e.count is None:
        return False
    return e.mode == "cycle_offset" or (e.mode == "oscillate" and e.count % 2 == 1)


_MIRROR_INTERP = {"constant": "step_next", "step_next": "constant", "linear": "linear", "bezier": "bezier"}


def _copy(keys: list[Key], r: int, mode: str) -> list[Key]:
    """Repetition ``r`` (0 = the keys themselves) of the keyed range as explicit keys."""
    t0, t1 = keys[0].t, keys[-1].t
    period = t1 - t0
    if mode == "oscillate" and r % 2:
        base = t0 + (r + 1) * period
        n = len(keys)
        out = []
        for j in range(n - 1, -1, -1):
            k = keys[j]
            hin, hout = k.in_handle or (0.0, 0.0), k.out_handle or (0.0, 0.0)
            interp = _MIRROR_INTERP.get(keys[j - 1].interp, "bezier") if j > 0 else k.interp
            out.append(k.replace(t=base - (k.t - t0), interp=interp, in_handle=(-hout[0], hout[1]),
                                 out_handle=(-hin[0], hin[1]), v_in=None))
        return out
    shift = r * (keys[-1].v - keys[0].v) if mode == "cycle_offset" else 0.0
    return [k.replace(t=k.t + r * period, v=k.v + shift, v_in=None) for k in keys]


def unroll(keys: list[Key], pre: Extrapolation, post: Extrapolation) -> list[Key]:
    r"""Keys with the counted repetitions of their extrapolation written out as explicit keys.

    Parameters
    ----------
    keys : list of Key
        The channel's keys.
    pre, post : Extrapolation
        Its extrapolation; a side with ``count`` N is repeated N times.

    Returns
    -------
    list of Key
        The exact equivalent of "repeat N times, then hold the value reached".

    Notes
    -----
    Neighbouring copies share their boundary key, dual valued where the repetitions jump there
    (``v_in`` the value the earlier copy arrives with, ``v`` the one the later starts from). FBX's
    counted pre/post extrapolation (as ufbx evaluates it) holds the value reached after the count.

    References
    ----------
    .. [1] Kuusela, S., ufbx, https://github.com/ufbx/ufbx (FBX curves, pre/post extrapolation
       with repetition counts).

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.extrapolation import Extrapolation
    >>> from motioncurves.io.fbx import unroll
    >>> keys = [mc.Key(0, 0.0, interp="linear"), mc.Key(10, 1.0, interp="linear")]
    >>> [(k.t, k.v, k.v_in) for k in unroll(keys, Extrapolation(), Extrapolation("cycle", count=2))]
    [(0.0, 0.0, None), (10.0, 0.0, 1.0), (20.0, 0.0, 1.0), (30.0, 1.0, None)]
    """
    copies = []
    for r in range(-(pre.count or 0), 0):
        copies.append(_copy(keys, r, pre.mode))
    copies.append(list(keys))
    for r in range(1, (post.count or 0) + 1):
        copies.append(_copy(keys, r, post.mode))
    out: list[Key] = list(copies[0])
    for c in copies[1:]:
        last, first = out[-1], c[0]
        v_in = last.v if last.v != first.v else None
        out[-1] = first.replace(t=last.t, v_in=v_in, in_handle=last.in_handle,
                                tangent=(last.tangent[0], first.tangent[1]))
        out.extend(c[1:])
    return out


def _curve(c: Mapping[str, Any], file: str, channel: str, meta: dict[str, Any],
           notes: list[Note] | None = None) -> Curve:
    kf = c["keys"]
    n = len(kf)
    if n == 0:
        raise FormatError("the animation curve has no keys", file=file, channel=channel)
    keys: list[Key] = []
    prev = -math.inf
    for i, (t, v, code, ldx, ldy, rdx, rdy) in enumerate(kf):
        interp = _INTERP.get(int(code))
        if interp is None:
            raise FormatError(f"unknown interpolation {code}", file=file, channel=channel, key=i, field="interp")
        if not all(math.isfinite(x) for x in (t, v, ldx, ldy, rdx, rdy)):
            raise FormatError(f"key ({t!r}, {v!r}) is not finite", file=file, channel=channel, key=i)
        if t <= prev:
            raise FormatError(f"key time {t!r} s does not follow the previous key ({prev!r} s)", file=file,
                              channel=channel, key=i, field="t")
        prev = t
        hin = (-max(ldx, 0.0), -ldy)
        hout = (max(rdx, 0.0), rdy)
        keys.append(Key(t, v, interp=interp, tangent="free", in_handle=hin, out_handle=hout))
    pre = _extrapolation(c["pre"], keys, file, channel, "pre")
    post = _extrapolation(c["post"], keys, file, channel, "post")
    if n > 1 and (_holds_differently(pre) or _holds_differently(post)):
        if not (pre.forever_cyclic or post.forever_cyclic):
            # exact: write the counted repetitions out as keys, then hold
            keys = unroll(keys, pre if pre.count else Extrapolation(), post if post.count else Extrapolation())
            pre = pre if pre.count is None else Extrapolation("constant")
            post = post if post.count is None else Extrapolation("constant")
            meta["fbx"]["unrolled_repetitions"] = True
        else:
            _hold_note(keys[0].v, keys[-1].v, pre, post, file, channel, meta, notes)
    try:
        return Curve(keys, weighted=True, anti_regression="contain", pre=pre, post=post, meta=meta)
    except FormatError as e:
        raise e.within(file=file, channel=channel) from None


#: FBX interpolation code -> motioncurves interpolation code
_INTERP_CODES = np.array([columns.INTERP_CODE[_INTERP[i]] for i in range(len(_INTERP))], np.int8)


def _columns(c: Mapping[str, Any], file: str, channel: str, meta: dict[str, Any],
             notes: list[Note] | None = None) -> dict[str, Any] | Curve:
    """A curve's keys as columns for :func:`motioncurves.columns.curves`: the keys, handles and
    settings :func:`_curve` makes key by key. :func:`_curve` stays the reference; it also serves a
    curve whose counted repetitions are written out as keys, and one whose keys fail a check (it
    names the first bad key)."""
    kf = c["keys"]
    n = len(kf)
    if n == 0:
        return _curve(c, file, channel, meta, notes)  # raises: no keys
    a = np.array(kf, dtype=float).reshape(n, 7)
    t, v, code, ldx, ldy, rdx, rdy = a.T
    bad = ~np.isin(code, np.arange(len(_INTERP))) | ~np.isfinite(a[:, [0, 1, 3, 4, 5, 6]]).all(axis=1)
    bad[1:] |= ~(t[1:] > t[:-1])
    if bad.any():
        return _curve(c, file, channel, meta, notes)  # raises, naming the first bad key
    hin = np.stack([-np.where(ldx < 0, 0.0, ldx), -ldy], axis=1)  # -max(dx, 0), -dy as _curve
    hout = np.stack([np.where(rdx < 0, 0.0, rdx), rdy], axis=1)
    pre = _extrapolation_of(c["pre"], (float(hout[0, 0]), float(hout[0, 1])), n, file, channel, "pre")
    post = _extrapolation_of(c["post"], (float(hin[-1, 0]), float(hin[-1, 1])), n, file, channel, "post")
    if n > 1 and (_holds_differently(pre) or _holds_differently(post)):
        if not (pre.forever_cyclic or post.forever_cyclic):
            return _curve(c, file, channel, meta, notes)  # the repetitions written out as keys
        _hold_note(float(v[0]), float(v[-1]), pre, post, file, channel, meta, notes)
    return {"t": t, "v": v, "interp": _INTERP_CODES[code.astype(np.int64)], "tangent": "free", "in": hin,
            "out": hout, "weighted": True, "anti_regression": "contain", "pre": pre, "post": post, "meta": meta}


#: the note of a channel whose counted repetitions ufbx holds differently (``meta["fbx"]["note"]``), and
#: with by how much (the read's note, ``fbx.hold-differs``)
_HOLD_NOTE, _HOLD_TEXT = (
    f"past the counted repetitions motioncurves holds the end key's value, ufbx the value reached after the last "
    f"repetition{apart} (the other side cycles forever, so the repetitions cannot be written out as keys)"
    for apart in ("", f", {FIGURE} apart"))


def _hold_note(v0: float, v1: float, pre: Extrapolation, post: Extrapolation, file: str, channel: str,
               meta: dict[str, Any], notes: list[Note] | None) -> None:
    """Note (``fbx.hold-differs``) a channel whose counted repetitions ufbx holds differently past the
    last one (:func:`_holds_differently`), with by how much: a relative repeat's N repetitions reach
    N times the keys' rise past the end key, an odd number of mirrors the other end key's value."""
    rise = abs(v1 - v0)
    by = max(((e.count or 0) * rise if e.mode == "cycle_offset" else rise)
             for e in (pre, post) if _holds_differently(e))
    meta["fbx"]["note"] = _HOLD_NOTE
    if notes is not None:
        notes.append(Note("fbx.hold-differs", _HOLD_TEXT, file=file, channel=channel, figure=by))


def _components(labels: list[str]) -> list[str | None]:
    """Component names of the three curve slots of an anim value (None where not a vector)."""
    comps = [lab[2:] for lab in labels if lab.startswith("d|")]
    if not comps or all(cn.upper() in ("X", "Y", "Z") for cn in comps):
        return ["x", "y", "z"]
    names: list[str | None] = [None, None, None]
    for i, cn in enumerate(comps[:3]):
        names[i] = cn.lower() if cn.upper() in ("X", "Y", "Z") else None
    return names


def _pick_layer(layers: list[dict[str, Any]], layer: int | str | None, file: str, stack: str) -> Any:
    if not layers:
        return None
    if layer is None:
        return layers[0]
    if isinstance(layer, int) and not isinstance(layer, bool):
        if not 0 <= layer < len(layers):
            raise FormatError(f"stack {stack!r} has {len(layers)} layers; no layer {layer}", file=file)
        return layers[layer]
    for ly in layers:
        if ly["name"] == layer or ly["name"].rpartition(":")[2] == layer:
            return ly
    raise FormatError(f"stack {stack!r} has no layer {layer!r}; layers: "
                      f"{', '.join(ly['name'] for ly in layers)}", file=file)


def read_fbx(path: str | os.PathLike[str], layer: int | str | None = None, *,
             per_key: bool = False) -> dict[str, Clip]:
    r"""The animation stacks of an FBX file (binary or ASCII) as clips, keyed by stack name.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.fbx`` file.
    layer : int or str, optional
        The animation layer to read, by full name (``"Take 001:AnimLayer1"``), the part after the
        colon, or number (default the stack's first, base, layer).
    per_key : bool, optional
        Build every curve key object by key object (the reference path, for tests); by default
        the keys of a stack's curves are read into one key table
        (:func:`motioncurves.columns.curves`): the same curves without a Key object per key.

    Returns
    -------
    dict of str to Clip
        One clip per animation stack.

    Raises
    ------
    FormatError
        For a file ufbx cannot read (naming the file).
    ImportError
        When ``ufbx`` (the ``[fbx]`` extra) is not installed.

    Notes
    -----
    ufbx runs in a child Python process that hands back plain data: the binding crashes on some
    accesses (iterating its lists) and is not memory-safe across scenes, so a bad file can never
    take the caller's process down; a failure becomes a FormatError naming the file.

    Curves keep their tangent modes, weights and extrapolation; counted repetitions are written out
    as keys (:func:`unroll`).

    References
    ----------
    .. [1] Kuusela, S., ufbx, https://github.com/ufbx/ufbx (FBX animation curves, as Maya and
       MotionBuilder evaluate them).

    Examples
    --------
    >>> from pathlib import Path
    >>> import motioncurves as mc
    >>> from motioncurves.io.fbx import read_fbx
    >>> data = Path(mc.__file__).parents[2] / "tests" / "data" / "fbx"  # in a checkout
    >>> stacks = read_fbx(data / "maya_tangent_spline_7700_ascii.fbx")
    >>> len(stacks) >= 1
    True
    """
    file = str(path)
    p = require_file(path)
    ufbx = _ufbx(file)
    # the child runs the extraction module as a script (-P: not from its folder), importing ufbx
    # alone, not motioncurves and numpy: its start-up is most of the time a small file takes. It
    # runs without site (-S: no .pth files, 20-60 ms of a start-up), ufbx from the folder this
    # process found it in; where it cannot import it from there, again with site.
    cmd = [sys.executable, "-P", _ufbx_extract.__file__, os.fspath(p)]
    folder = _ufbx_folder(ufbx)
    proc = None
    if folder is not None:
        proc = subprocess.run([sys.executable, "-S", *cmd[1:], folder], capture_output=True, text=True, timeout=600,
                              check=False)
    if proc is None or proc.returncode == _ufbx_extract.NO_UFBX:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, check=False)
    if proc.returncode != 0:
        lines = [ln for ln in proc.stderr.strip().splitlines() if ln.strip()]
        msg = lines[-1] if lines else f"the ufbx loader stopped (exit code {proc.returncode})"
        raise FormatError(f"not a readable FBX file: {msg}", file=file)
    return _clips(json.loads(proc.stdout), file, layer, per_key)


#: FBX's length unit (``UnitScaleFactor`` as metres) as a channel ``unit``
_LENGTH_UNITS = {0.01: "cm", 1.0: "m", 0.001: "mm", 1000.0: "km", 0.0254: "in", 0.3048: "ft"}
#: ufbx's ``UFBX_ROTATION_ORDER_*`` (FBX's ``RotationOrder``: eEulerXYZ = X acts first) as a
#: ``rotation_order`` (the composition order R = R_o0 R_o1 R_o2: the reversed name)
_ROTATION_ORDERS = {0: "ZYX", 1: "YZX", 2: "XZY", 3: "ZXY", 4: "YXZ", 5: "XYZ"}


def _length_unit(unit_meters: float | None) -> str | None:
    """The channel ``unit`` of FBX's length unit in metres (None: no unit motioncurves names)."""
    if not unit_meters:
        return None
    return next((n for m, n in _LENGTH_UNITS.items() if math.isclose(unit_meters, m, rel_tol=1e-9)), None)


def _units(prop: str, order: int | None, unit_meters: float | None) -> dict[str, str]:
    """The ``unit`` and ``rotation_order`` of a channel of FBX property ``prop``: a node's
    ``Lcl Translation`` in the file's length unit, its ``Lcl Rotation`` in degrees, composed in the
    node's ``RotationOrder``."""
    if prop == "Lcl Translation" and unit_meters:
        u = _length_unit(unit_meters)
        return {"unit": u} if u else {}
    if prop == "Lcl Rotation":
        out = {"unit": "deg"}
        if order in _ROTATION_ORDERS:
            out["rotation_order"] = _ROTATION_ORDERS[order]
        return out
    return {}


def _clips(data: Mapping[str, Any], file: str, layer: int | str | None, per_key: bool) -> dict[str, Clip]:
    """The clips of a file's extracted data (:func:`motioncurves.io._ufbx_extract.extract`), and
    their notes recorded (:func:`motioncurves.io._notes.record`)."""
    notes: list[Note] = []
    fps = data["fps"] if data["fps"] and math.isfinite(data["fps"]) and data["fps"] > 0 else 24.0
    if data.get("time_mode_recorded") is False or fps != data["fps"]:  # (ufbx's 24 without TimeMode; ours)
        why = ("no TimeMode in its GlobalSettings" if data.get("time_mode_recorded") is False
               else f"its TimeMode gives {data['fps']!r} fps")
        notes.append(Note("fbx.no-frame-rate", f"the file records no frame rate ({why}): {FIGURE} fps assumed",
                          file=file, field="GlobalSettings.TimeMode", figure=fps))
    translations = 0
    clips: dict[str, Clip] = {}
    for st in data["stacks"]:
        sname = st["name"]
        ly = _pick_layer(st["layers"], layer, file, sname)
        channels: dict[str, Curve | None] = {}
        specs: list[dict[str, Any]] = []
        spec_names: list[str] = []
        if ly is not None:
            for ap in ly["props"]:
                comps = _components(ap["labels"])
                for ci, c in enumerate(ap["curves"]):
                    if c is None:
                        continue
                    comp = comps[ci]
                    node, prop = ap["node"], ap["prop"]
                    name = f"{node}.{prop}.{comp}" if comp is not None else f"{node}.{prop}"
                    if name in channels:
                        name = f"{name}#{len(channels)}"
                    meta = {"fbx": {"node": node, "property": prop, "component": comp, "layer": ly["name"]}}
                    got = (_curve if per_key else _columns)(c, file, name, meta, notes)
                    translations += prop == "Lcl Translation"
                    extra = _units(prop, ap.get("rotation_order"), data.get("unit_meters"))
                    if isinstance(got, Curve):
                        if extra:
                            got = got.replace(**extra)
                    else:
                        got.update(extra)
                    channels[name] = got if isinstance(got, Curve) else None  # (its place in the clip)
                    if not isinstance(got, Curve):
                        specs.append(got)
                        spec_names.append(name)
        if specs:  # every channel of the stack in one key table
            channels.update(zip(spec_names, columns.curves(specs, spec_names, file), strict=True))
        read = None if ly is None else ly["name"]
        holding = [x["name"] for x in st["layers"] if any(any(ap["curves"]) for ap in x["props"])]
        cmeta = {"fbx": {"stack": sname, "layer": read, "layers": holding,
                         "time_begin": st["time_begin"], "time_end": st["time_end"]}}
        rest = [n for n in holding if n != read]
        if rest:
            notes.append(Note("fbx.layers-not-read", f"stack {sname!r}: only the animation layer {read!r} is read, not "
                              f"{', '.join(repr(n) for n in rest)}, which hold{'s' if len(rest) == 1 else ''} curves "
                              "too (read_fbx(path, layer=NAME) reads another)", file=file))
        key = sname if sname not in clips else f"{sname}#{len(clips)}"
        clips[key] = Clip(channels, fps=fps, time_unit="second", meta=cmeta)  # type: ignore[arg-type]
    unit = data.get("unit_meters")
    if translations and unit and _length_unit(unit) is None:
        notes.append(Note("fbx.unknown-unit", f"UnitScaleFactor {FIGURE} (centimetres per unit) is no length unit "
                          f"motioncurves names ({', '.join(_LENGTH_UNITS.values())}): the {translations} Lcl "
                          "Translation channel" + ("s are" if translations > 1 else " is") + " read without a unit",
                          file=file, field="GlobalSettings.UnitScaleFactor", figure=unit * 100.0))
    record(notes)
    return clips

