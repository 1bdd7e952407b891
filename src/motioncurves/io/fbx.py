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
single component that is not X/Y/Z (``d|Visibility``) gives ``NODE.PROPERTY``.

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
from pathlib import Path
from typing import Any

from ..clip import Clip
from ..curve import Curve
from ..errors import FormatError
from ..extrapolation import Extrapolation
from ..format import require_file
from ..keys import Key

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


def _items(seq: Any) -> list[Any]:
    """The elements of a ufbx list (indexed access: iterating the binding's lists is unsafe)."""
    return [seq[i] for i in range(len(seq))]


def _slope(h: tuple[float, float]) -> float:
    return h[1] / h[0] if h[0] > 0 or h[0] < 0 else 0.0


def _extrapolation(e: Sequence[int], keys: list[Key], file: str, channel: str, side: str) -> Extrapolation:
    mode = int(e[0])
    if mode not in _EXTRAP:
        raise FormatError(f"unknown FBX extrapolation mode {mode}", file=file, channel=channel, field=side)
    name = _EXTRAP[mode]
    count = int(e[1])
    if name == "linear":
        # ufbx's keep-slope continues the end key's inward handle (its outward one has no extent)
        h = keys[0].out_handle if side == "pre" else keys[-1].in_handle
        return Extrapolation("linear", slope=_slope(h) if h is not None and len(keys) > 1 else 0.0)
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


def _curve(c: Mapping[str, Any], file: str, channel: str, meta: dict[str, Any]) -> Curve:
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
            meta["fbx"]["note"] = ("past the counted repetitions motioncurves holds the end key's value, ufbx "
                                   "the value reached after the last repetition (the other side cycles forever, "
                                   "so the repetitions cannot be written out as keys)")
    try:
        return Curve(keys, weighted=True, anti_regression="contain", pre=pre, post=post, meta=meta)
    except FormatError as e:
        raise e.within(file=file, channel=channel) from None


def _components(labels: list[str]) -> list[str | None]:
    """Component names of the three curve slots of an anim value (None where not a vector)."""
    comps = [lab[2:] for lab in labels if lab.startswith("d|")]
    if not comps or all(cn.upper() in ("X", "Y", "Z") for cn in comps):
        return ["x", "y", "z"]
    names: list[str | None] = [None, None, None]
    for i, cn in enumerate(comps[:3]):
        names[i] = cn.lower() if cn.upper() in ("X", "Y", "Z") else None
    return names


def _extract(file: str) -> dict[str, Any]:
    """Everything read_fbx needs from ufbx, as plain data (runs in a child process, see read_fbx)."""
    import ufbx

    scene = ufbx.load_file(file)
    out: dict[str, Any] = {"fps": float(scene.settings.frames_per_second), "stacks": []}
    for st in _items(scene.anim_stacks):
        layers = []
        for ly in _items(st.layers):
            props = []
            for ap in _items(ly.anim_props):
                av = ap.anim_value
                if av is None:
                    continue
                try:
                    pl = av.props.props
                    labels = [str(pl[i].name) for i in range(len(pl))]
                except Exception:
                    labels = []
                curves: list[dict[str, object] | None] = []
                cs = av.curves
                for ci in range(3):
                    c = cs[ci]
                    if c is None:
                        curves.append(None)
                        continue
                    kf = c.keyframes
                    keys = []
                    for i in range(len(kf)):
                        k = kf[i]
                        keys.append([float(k.time), float(k.value), int(k.interpolation), float(k.left.dx),
                                     float(k.left.dy), float(k.right.dx), float(k.right.dy)])
                    curves.append({"keys": keys,
                                   "pre": [int(c.pre_extrapolation.mode), int(c.pre_extrapolation.repeat_count)],
                                   "post": [int(c.post_extrapolation.mode),
                                            int(c.post_extrapolation.repeat_count)]})
                element = ap.element
                props.append({"node": str(element.name) if element is not None else "", "prop": str(ap.prop_name),
                              "labels": labels, "curves": curves})
            layers.append({"name": str(ly.name), "props": props})
        out["stacks"].append({"name": str(st.name), "time_begin": float(st.time_begin),
                              "time_end": float(st.time_end), "layers": layers})
    return out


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


def read_fbx(path: str | os.PathLike[str], layer: int | str | None = None) -> dict[str, Clip]:
    r"""The animation stacks of an FBX file (binary or ASCII) as clips, keyed by stack name.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.fbx`` file.
    layer : int or str, optional
        The animation layer to read, by full name (``"Take 001:AnimLayer1"``), the part after the
        colon, or number (default the stack's first, base, layer).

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
    _ufbx(file)
    root = str(Path(__file__).resolve().parents[2])  # the folder holding the motioncurves package
    env = dict(os.environ)
    env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    proc = subprocess.run([sys.executable, "-c", _CHILD, os.fspath(p)], capture_output=True, text=True,
                          timeout=600, check=False, env=env)
    if proc.returncode != 0:
        lines = [ln for ln in proc.stderr.strip().splitlines() if ln.strip()]
        msg = lines[-1] if lines else f"the ufbx loader stopped (exit code {proc.returncode})"
        raise FormatError(f"not a readable FBX file: {msg}", file=file)
    data = json.loads(proc.stdout)
    fps = data["fps"] if data["fps"] and math.isfinite(data["fps"]) and data["fps"] > 0 else 24.0
    clips: dict[str, Clip] = {}
    for st in data["stacks"]:
        sname = st["name"]
        ly = _pick_layer(st["layers"], layer, file, sname)
        channels: dict[str, Curve] = {}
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
                    channels[name] = _curve(c, file, name, meta)
        cmeta = {"fbx": {"stack": sname, "layer": None if ly is None else ly["name"],
                         "time_begin": st["time_begin"], "time_end": st["time_end"]}}
        key = sname if sname not in clips else f"{sname}#{len(clips)}"
        clips[key] = Clip(channels, fps=fps, time_unit="second", meta=cmeta)
    return clips


_CHILD = (
    "import json, sys\n"
    "from motioncurves.io.fbx import _extract\n"
    "try:\n"
    "    data = _extract(sys.argv[1])\n"
    "except Exception as e:\n"
    "    msg = ' '.join(str(e).split()) or type(e).__name__\n"
    "    sys.exit(msg[:400])\n"
    "sys.stdout.write(json.dumps(data))\n"
)
