"""Blender bridge: F-curves of an Action <-> a clip (run inside Blender, or with ``bpy==4.5.15``).

* :func:`action_to_clip(action, fps=24, slot=None)` exports every F-curve of an Action (legacy
  ``action.fcurves`` and Blender 4.4+ layered/slotted actions: every layer's keyframe strips,
  the channelbag of ``slot`` or of every slot) into a clip in frame time. Channels are named
  ``DATA_PATH.INDEX`` (``location.0``, ``pose.bones["Hips"].rotation_quaternion.3``), prefixed with
  the slot's identifier (``OBCube/location.0``) when the action has more than one slot.
* :func:`clip_to_action(clip, action=None, name="motioncurves")` imports a clip into F-curves,
  creating the action (and, on a layered action, a layer, a keyframe strip and a slot) as needed.

The mapping between Blender's data and motioncurves' channel format is the pure part of this
module (:func:`fcurve_to_channel`, :func:`channel_to_fcurve`, the ``*_TO_OURS`` tables), so it is
tested without Blender on committed fixtures; the two functions above only move that data in and
out of ``bpy``. Mapping (Blender -> motioncurves):

* ``handle_left_type``/``handle_right_type`` FREE, ALIGNED, VECTOR, AUTO, AUTO_CLAMPED ->
  ``free``, ``aligned``, ``vector``, ``auto``, ``auto_clamped`` (a pair when the sides differ);
  handles as offsets from the key (``in = handle_left - co``, ``out = handle_right - co``);
* ``interpolation`` CONSTANT, LINEAR, BEZIER and the easing families (SINE ... ELASTIC) -> the
  same names in lower case; ``easing`` AUTO/EASE_IN/EASE_OUT/EASE_IN_OUT -> auto/in/out/in_out;
  ``back``, ``amplitude``, ``period`` as stored;
* ``auto_smoothing`` NONE/CONT_ACCEL -> ``none``/``continuous_acceleration``;
  ``weighted: true``, ``anti_regression: "contain"`` (what Blender applies when it evaluates);
* ``extrapolation`` CONSTANT/LINEAR -> both sides' base mode; a Cycles modifier (the first in
  the stack) REPEAT, REPEAT_OFFSET, MIRROR -> ``cycle``, ``cycle_offset``, ``oscillate`` with
  ``count`` = ``cycles_before``/``cycles_after`` when > 0 and ``beyond`` the base mode; NONE keeps
  the base mode. An F-curve with other modifiers (Noise, Stepped, Generator, Envelope, Limits,
  or a Cycles modifier that is not first) is exported as what Blender evaluates: a key at every
  frame of the action's frame range (with the keys' range), sampled with ``fcurve.evaluate``
  (linear keys; constant ones under a Stepped modifier), the modifiers listed in the channel's
  ``meta.blender`` (``bake_modifiers=False`` exports the keys alone instead).

What Blender cannot hold (export to Blender refuses, in one line "Blender cannot hold ...", or
converts, and says so in the report; :func:`fcurves_report` measures what Blender evaluates of the
F-curves written against the clip on the dense grid):

* one extrapolation flag for both sides: pre and post must share their base mode (``constant`` or
  ``linear``; linear with an explicit slope only where it equals Blender's own end slope);
  differing sides are refused;
* no dual values (``v_in``): refused; no ``step_next`` interpolation (refused) and no B-spline or
  quaternion channels (refused); Maya/classic tangent modes: written as FREE handles holding the
  resolved handles (exact); a non-weighted channel: FREE handles a third of each interval (exact);
* keys are merged by Blender when they are less than 0.01 frames apart: refused;
* a cycle count applies per side (Cycles modifier), so counts are kept; ``beyond`` must be the
  base mode.

At an exact cycle boundary where the curve jumps, Blender takes the repetition nearer the keys
(``seam: "near"``, the default); a channel following another seam rule is written with a note.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from .clip import Clip
from .curve import Curve
from .errors import FormatError
from .extrapolation import seam_note
from .format import clip_from_dict, clip_to_dict

__all__ = ["HANDLE_TO_OURS", "INTERP_TO_OURS", "EASING_TO_OURS", "SMOOTHING_TO_OURS", "CYCLE_TO_OURS",
           "fcurve_to_channel", "channel_to_fcurve", "action_to_clip", "clip_to_action", "MERGE_DISTANCE",
           "fcurve_report", "fcurves_report"]

HANDLE_TO_OURS = {"FREE": "free", "ALIGNED": "aligned", "VECTOR": "vector", "AUTO": "auto",
                  "AUTO_CLAMPED": "auto_clamped"}
HANDLE_FROM_OURS = {v: k for k, v in HANDLE_TO_OURS.items()}
INTERP_TO_OURS = {n: n.lower() for n in ("CONSTANT", "LINEAR", "BEZIER", "SINE", "QUAD", "CUBIC", "QUART",
                                           "QUINT", "EXPO", "CIRC", "BACK", "BOUNCE", "ELASTIC")}
INTERP_FROM_OURS = {v: k for k, v in INTERP_TO_OURS.items()}
EASING_TO_OURS = {"AUTO": "auto", "EASE_IN": "in", "EASE_OUT": "out", "EASE_IN_OUT": "in_out"}
EASING_FROM_OURS = {v: k for k, v in EASING_TO_OURS.items()}
SMOOTHING_TO_OURS = {"NONE": "none", "CONT_ACCEL": "continuous_acceleration"}
SMOOTHING_FROM_OURS = {v: k for k, v in SMOOTHING_TO_OURS.items()}
CYCLE_TO_OURS = {"REPEAT": "cycle", "REPEAT_OFFSET": "cycle_offset", "MIRROR": "oscillate"}
CYCLE_FROM_OURS = {v: k for k, v in CYCLE_TO_OURS.items()}
#: Blender merges keys closer than this (frames) when inserting them.
MERGE_DISTANCE = 0.01


# -------------------------------------------------------------------------------------------------
# pure mapping: Blender F-curve data (plain dicts) <-> our channel documents
# -------------------------------------------------------------------------------------------------


def _side(base: str, mode: str | None, count: int) -> Any:
    if not mode or mode == "NONE":
        return base
    if mode not in CYCLE_TO_OURS:
        raise FormatError(f"unknown Cycles mode {mode!r}", field="cycles")
    ours = CYCLE_TO_OURS[mode]
    if count:
        return {"mode": ours, "count": int(count), "beyond": base}
    return ours if base == "constant" else {"mode": ours, "beyond": base}


def fcurve_to_channel(data: Mapping[str, Any]) -> dict[str, Any]:
    r"""A channel document (the file format's channel object) for Blender F-curve data.

    Parameters
    ----------
    data : mapping
        The F-curve as plain data: ``keyframes`` (each ``co``, ``handle_left``, ``handle_right``,
        ``handle_left_type``, ``handle_right_type``, ``interpolation``, ``easing``, ``back``,
        ``amplitude``, ``period``), ``extrapolation``, ``auto_smoothing``, ``cycles`` (None or
        ``mode_before``, ``mode_after``, ``cycles_before``, ``cycles_after``), optional
        ``modifiers``.

    Returns
    -------
    dict
        The channel object: ``keys`` (handles as offsets from their key), ``weighted: true``,
        ``auto_smoothing``, ``anti_regression: "contain"``, ``pre`` and ``post``.

    Notes
    -----
    Blender's handle types FREE, ALIGNED, VECTOR, AUTO, AUTO_CLAMPED become the tangent modes of the
    same names; handles become offsets (``in = handle_left - co``); interpolations and easings keep
    their names; a first Cycles modifier REPEAT, REPEAT_OFFSET, MIRROR becomes ``cycle``,
    ``cycle_offset``, ``oscillate`` with its counts and the base extrapolation beyond. Blender
    evaluates every Bézier as a parametric (weighted) curve and contains its handles in their
    segment, hence ``weighted`` and ``contain``. The pure part of the bridge: tested without Blender
    on fixtures Blender made.

    References
    ----------
    .. [1] Blender manual, "F-Curves" and "F-Curve Modifiers",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/index.html
    .. [2] Blender Python API, ``bpy.types.FCurve`` and ``bpy.types.Keyframe``,
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import blender
    >>> curve = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    >>> data, notes = blender.channel_to_fcurve(curve, "location.0")
    >>> channel = blender.fcurve_to_channel(data)
    >>> channel["weighted"], channel["anti_regression"], channel["keys"][1]["v"]
    (True, 'contain', 1.0)
    """
    baked = data.get("baked")
    if baked:
        return _baked_channel(data, baked)
    keys = []
    for p in data["keyframes"]:
        t, v = float(p["co"][0]), float(p["co"][1])
        hl, hr = HANDLE_TO_OURS[p["handle_left_type"]], HANDLE_TO_OURS[p["handle_right_type"]]
        key: dict[str, Any] = {"t": t, "v": v, "interp": INTERP_TO_OURS[p["interpolation"]],
                               "tangent": hl if hl == hr else [hl, hr],
                               "in": [float(p["handle_left"][0]) - t, float(p["handle_left"][1]) - v],
                               "out": [float(p["handle_right"][0]) - t, float(p["handle_right"][1]) - v],
                               "easing": EASING_TO_OURS[p.get("easing", "AUTO")]}
        for name in ("back", "amplitude", "period"):
            if name in p:
                key[name] = float(p[name])
        keys.append(key)
    base = str(data.get("extrapolation", "CONSTANT")).lower()
    cyc = data.get("cycles")
    pre = post = base
    if cyc:
        pre = _side(base, cyc.get("mode_before"), int(cyc.get("cycles_before", 0)))
        post = _side(base, cyc.get("mode_after"), int(cyc.get("cycles_after", 0)))
    ch: dict[str, Any] = {"keys": keys, "weighted": True,
                          "auto_smoothing": SMOOTHING_TO_OURS[data.get("auto_smoothing", "CONT_ACCEL")],
                          "anti_regression": "contain", "pre": pre, "post": post}
    if data.get("modifiers"):
        ch["meta"] = {"blender": {"modifiers_not_exported": list(data["modifiers"])}}
    return ch


def _baked_channel(data: Mapping[str, Any], baked: Mapping[str, Any]) -> dict[str, Any]:
    """The channel of an F-curve baked with its modifiers (``baked``: ``frames``, ``values``)."""
    frames, values = list(baked["frames"]), list(baked["values"])
    if not frames or len(frames) != len(values):
        raise FormatError("baked F-curve data needs as many values as frames", field="baked")
    mods = list(data.get("modifiers") or [])
    interp = "constant" if "STEPPED" in mods else "linear"
    keys = [{"t": float(t), "v": float(v), "interp": interp, "tangent": "vector"}
            for t, v in zip(frames, values, strict=True)]
    return {"keys": keys, "weighted": True, "anti_regression": "contain", "pre": "constant", "post": "constant",
            "meta": {"blender": {"baked_modifiers": mods, "frame_range": [float(frames[0]), float(frames[-1])]}}}


def _base_and_cycle(e: Any, side: str, name: str) -> tuple[str, str, int]:
    if e.cyclic:
        return e.beyond, CYCLE_FROM_OURS[e.mode], int(e.count or 0)
    return e.mode, "NONE", 0


def channel_to_fcurve(curve: Curve, name: str = "channel") -> tuple[dict[str, Any], list[str]]:
    r"""Blender F-curve data for one channel, and notes on what was converted.

    Parameters
    ----------
    curve : Curve
        A keyed channel.
    name : str, default "channel"
        Its name, for messages.

    Returns
    -------
    data : dict
        The F-curve as plain data (as :func:`fcurve_to_channel` reads it), handles resolved.
    notes : list of str
        What was converted (unweighted channels written as weighted thirds, modes Blender lacks
        written as FREE handles, ...).

    Raises
    ------
    FormatError
        For what Blender cannot hold (``Blender cannot hold ...``): a channel that is not keyed,
        keys closer than Blender keeps apart, pre and post extrapolation of different base modes,
        a linear slope other than Blender's own end slope, dual-valued keys, ``step_next``.

    Notes
    -----
    Tangent modes Blender has are kept; others (the classic and Maya modes) are written as FREE
    handles at their resolved positions, so Blender draws the same curve. Non-weighted channels are
    written exactly as FREE handles a third of each interval (a cubic Bézier with third-length
    handles is the Hermite cubic).

    References
    ----------
    .. [1] Blender manual, "F-Curves" and "F-Curve Modifiers",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/index.html
    .. [2] Blender Python API, ``bpy.types.FCurve`` and ``bpy.types.Keyframe``,
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import blender
    >>> curve = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    >>> data, notes = blender.channel_to_fcurve(curve, "location.0")
    >>> data["keyframes"][0]["handle_right_type"], data["extrapolation"], notes
    ('AUTO_CLAMPED', 'CONSTANT', [])
    """
    if not isinstance(curve, Curve):
        raise FormatError(f"Blender cannot hold a {type(curve).__name__} channel in an F-curve (convert B-splines "
                          "and rotations to keyed channels first)", channel=name)
    notes: list[str] = []
    keys = curve.keys
    for i in range(1, len(keys)):
        # Blender compares in float32: keys written 0.01 frames apart in decimal are kept
        if keys[i].t - keys[i - 1].t < MERGE_DISTANCE * (1 - 1e-6):
            raise FormatError(f"Blender cannot hold keys {i - 1} and {i}, {keys[i].t - keys[i - 1].t:.3g} frames apart "
                              f"(it merges keys closer than {MERGE_DISTANCE} frames)", channel=name, key=i, field="t")
    pre_base, pre_cyc, pre_n = _base_and_cycle(curve.pre, "pre", name)
    post_base, post_cyc, post_n = _base_and_cycle(curve.post, "post", name)
    if pre_base != post_base:
        raise FormatError(f"Blender cannot hold a {pre_base} pre and a {post_base} post extrapolation (one "
                          "extrapolation for both sides)", channel=name, field="pre")
    hin, hout = curve.handles
    if not curve.weighted:
        # a non-weighted segment is the cubic Hermite with its handles' slopes: Blender's 2-D
        # handles give exactly that curve a third of the interval long
        hin, hout = _thirds(keys, hin, hout)
    for side, e in (("pre", curve.pre), ("post", curve.post)):
        if e.slope is not None:
            probe = curve.replace(**{side: type(e)("linear")})
            from .curve import end_slopes

            natural = end_slopes(probe, hin, hout)[0 if side == "pre" else 1]
            if not math.isclose(natural, e.slope, rel_tol=1e-9, abs_tol=1e-12):
                raise FormatError(f"Blender cannot hold the {side} slope {e.slope!r} (its linear extrapolation "
                                  f"follows the end key, which gives {natural!r})", channel=name, field=side)
    kps = []
    freed: dict[str, list[int]] = {}  # tangent modes Blender lacks -> the keys written with FREE handles
    for i, k in enumerate(keys):
        if k.v_in is not None:
            raise FormatError("Blender cannot hold a dual-valued key (v_in): its keys hold one value", channel=name,
                              key=i, field="v_in")
        if k.interp == "step_next":
            raise FormatError("Blender cannot hold step_next interpolation", channel=name, key=i, field="interp")
        sides = []
        for m in k.tangent:
            if m in HANDLE_FROM_OURS:
                sides.append(HANDLE_FROM_OURS[m])
            else:
                sides.append("FREE")
                at = freed.setdefault(m, [])
                if not at or at[-1] != i:
                    at.append(i)
        kps.append({"co": [k.t, k.v],
                    "handle_left": [k.t + float(hin[i, 0]), k.v + float(hin[i, 1])],
                    "handle_right": [k.t + float(hout[i, 0]), k.v + float(hout[i, 1])],
                    "handle_left_type": sides[0], "handle_right_type": sides[1],
                    "interpolation": INTERP_FROM_OURS[k.interp], "easing": EASING_FROM_OURS[k.easing],
                    "back": k.back, "amplitude": k.amplitude, "period": k.period})
    for m, at in freed.items():
        shown = ", ".join(str(i) for i in at[:12]) + (f" and {len(at) - 12} more" if len(at) > 12 else "")
        notes.append(f"tangent mode {m} (key{'s' if len(at) > 1 else ''} {shown}) written as FREE handles "
                     "(the resolved handles)")
    data: dict[str, Any] = {"keyframes": kps, "extrapolation": pre_base.upper(),
                            "auto_smoothing": SMOOTHING_FROM_OURS[curve.auto_smoothing], "cycles": None}
    if not curve.weighted:
        notes.append("non-weighted channel: written with FREE handles a third of each interval long (the same "
                     "curve in Blender's 2-D handles)")
        for kp in kps:
            kp["handle_left_type"] = kp["handle_right_type"] = "FREE"
    if curve.anti_regression != "contain":
        notes.append(f"anti_regression {curve.anti_regression}: Blender applies contain")
    seams = seam_note(curve, "near", "Blender") if len(curve.keys) > 1 else None
    if seams:
        notes.append(seams)
    if pre_cyc != "NONE" or post_cyc != "NONE":
        data["cycles"] = {"mode_before": pre_cyc, "mode_after": post_cyc, "cycles_before": pre_n,
                          "cycles_after": post_n}
    return data, notes


def _thirds(keys: Any, hin: Any, hout: Any) -> tuple[Any, Any]:
    """Handles a third of the adjacent interval long with the resolved handles' slopes."""
    import numpy as np

    t = np.array([k.t for k in keys], float)
    h = np.diff(t)
    with np.errstate(divide="ignore", invalid="ignore"):
        m_in = np.where(hin[:, 0] != 0, hin[:, 1] / hin[:, 0], 0.0)
        m_out = np.where(hout[:, 0] != 0, hout[:, 1] / hout[:, 0], 0.0)
    left = np.concatenate([[h[0] if len(h) else 1.0], h]) / 3.0
    right = np.concatenate([h, [h[-1] if len(h) else 1.0]]) / 3.0
    return (np.stack([-left, -left * m_in], axis=1), np.stack([right, right * m_out], axis=1))


def fcurve_report(curve: Curve, data: Mapping[str, Any], notes: list[str], name: str = "channel",
                  relative: float = 1e-6) -> dict[str, Any]:
    r"""What Blender evaluates of written F-curve data, measured against the channel.

    Parameters
    ----------
    curve : Curve
        The channel that was written.
    data : mapping
        The F-curve data written (:func:`channel_to_fcurve`).
    notes : list of str
        The conversion's notes, carried into the report.
    name : str, default "channel"
        The channel's name.
    relative : float, default 1e-06
        The tolerance, relative to the channel's value range, of ``fitted``.

    Returns
    -------
    dict
        ``keys``, ``max_error`` (on the grid of :func:`motioncurves.measure.dense_times`), ``at``,
        ``readers`` (``blender``), ``fitted`` and ``notes``.

    Notes
    -----
    The data is read back with :func:`fcurve_to_channel`, which evaluates as Blender does (established
    by the conformance fixtures made with Blender itself), and compared with the channel under
    Blender's seam rule (``near``): :func:`motioncurves.io.readback.report_entry`.

    References
    ----------
    .. [1] Blender manual, "F-Curves" and "F-Curve Modifiers",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/index.html
    .. [2] Blender Python API, ``bpy.types.FCurve`` and ``bpy.types.Keyframe``,
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import blender
    >>> curve = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    >>> data, notes = blender.channel_to_fcurve(curve, "location.0")
    >>> blender.fcurve_report(curve, data, notes, "location.0")["max_error"]
    0.0
    """
    from .io.readback import read_back, report_entry, tolerance_of, with_seam

    back = clip_from_fcurves({name: data}).channels[name]
    ref = with_seam(curve, "near")
    tol = tolerance_of(ref, relative)
    m = read_back(ref, {"blender": back}, tol=tol)
    out = list(notes)
    if m.worst.value > tol:
        out.append(f"error {m.worst.value:.3g} at t={m.worst.at:g} is over the tolerance {tol:.3g}"
                   + (f" (only at single instants; elsewhere {m.between.value:.3g})" if m.between.value <= tol else ""))
    return report_entry(m.worst, m.each, keys=len(data["keyframes"]), fitted=False, notes=out)


def clip_from_fcurves(fcurves: Mapping[str, Mapping[str, Any]], fps: float = 24.0) -> Clip:
    """A frame-time clip from named Blender F-curve data (the pure half of :func:`action_to_clip`)."""
    doc = {"motioncurves": 1, "fps": fps, "time_unit": "frame",
           "channels": {name: fcurve_to_channel(d) for name, d in fcurves.items()}}
    return clip_from_dict(doc)


def fcurves_from_clip(clip: Clip) -> tuple[dict[str, dict[str, Any]], dict[str, list[str]]]:
    """Named Blender F-curve data for a clip (frame time), and the notes per channel."""
    if clip.time_unit != "frame":
        raise FormatError("Blender works in frames: convert the clip to frame time first", field="time_unit")
    out, notes = {}, {}
    for name, ch in clip.channels.items():
        out[name], notes[name] = channel_to_fcurve(ch, name)
    return out, notes


def fcurves_report(clip: Clip) -> dict[str, dict[str, Any]]:
    r"""The Blender bridge's report for a clip: per channel, what Blender evaluates of its F-curve.

    Parameters
    ----------
    clip : Clip
        The clip.

    Returns
    -------
    dict of str to dict
        Per channel :func:`fcurve_report` of the data :func:`channel_to_fcurve` writes for it.

    Notes
    -----
    What ``clip_to_action`` would write, measured without Blender, so the report is available on
    any machine (and to ``convert --report``).

    References
    ----------
    .. [1] Blender manual, "F-Curves" and "F-Curve Modifiers",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/index.html
    .. [2] Blender Python API, ``bpy.types.FCurve`` and ``bpy.types.Keyframe``,
       https://docs.blender.org/api/current/bpy.types.FCurve.html

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves import blender
    >>> clip = mc.Clip({"location.0": mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])})
    >>> blender.fcurves_report(clip)["location.0"]["readers"]
    {'blender': 0.0}
    """
    data, notes = fcurves_from_clip(clip)
    return {name: fcurve_report(clip.channels[name], data[name], notes[name], name) for name in data}


# -------------------------------------------------------------------------------------------------
# bpy side
# -------------------------------------------------------------------------------------------------


def _fcurve_data(fc: Any, bake: tuple[float, float] | None = None) -> dict[str, Any]:
    """What the bridge reads of an F-curve; with ``bake`` (a frame range), an F-curve whose
    modifiers the channel format cannot hold is also sampled at every frame of the range and of
    its keys' range."""
    kps = []
    for p in fc.keyframe_points:
        kps.append({"co": list(p.co), "handle_left": list(p.handle_left), "handle_right": list(p.handle_right),
                    "handle_left_type": p.handle_left_type, "handle_right_type": p.handle_right_type,
                    "interpolation": p.interpolation, "easing": p.easing, "back": p.back,
                    "amplitude": p.amplitude, "period": p.period})
    cyc = None
    others = []
    for i, m in enumerate(fc.modifiers):
        if m.type == "CYCLES" and i == 0:
            cyc = {"mode_before": m.mode_before, "mode_after": m.mode_after, "cycles_before": m.cycles_before,
                   "cycles_after": m.cycles_after}
        else:
            others.append(m.type)
    data: dict[str, Any] = {"keyframes": kps, "extrapolation": fc.extrapolation, "auto_smoothing": fc.auto_smoothing,
                            "cycles": cyc, "modifiers": others}
    if others and bake is not None:
        ks = [p.co[0] for p in fc.keyframe_points]
        lo, hi = min([bake[0], *ks]), max([bake[1], *ks])
        if not (math.isfinite(lo) and math.isfinite(hi)):
            lo = hi = 0.0
        frames = [float(f) for f in range(math.floor(lo), math.ceil(hi) + 1)]
        data["baked"] = {"frames": frames, "values": [float(fc.evaluate(f)) for f in frames]}
    return data


def _channelbags(action: Any, slot: Any = None) -> list[tuple[str | None, Any]]:
    """(slot identifier, fcurve collection) pairs of an action, layered or legacy."""
    layers = getattr(action, "layers", None)
    bags: list[tuple[str | None, Any]] = []
    if layers is not None and len(layers):
        slots = [slot] if slot is not None else list(action.slots)
        for layer in layers:
            for strip in layer.strips:
                for s in slots:
                    bag = strip.channelbag(s) if hasattr(strip, "channelbag") else None
                    if bag is not None:
                        bags.append((s.identifier, bag.fcurves))
    if not bags:
        bags.append((None, action.fcurves))
    return bags


def action_to_clip(action: Any, fps: float | None = None, slot: Any = None, bake_modifiers: bool = True) -> Clip:
    r"""Export an Action's F-curves to a clip (inside Blender, or with ``bpy`` installed).

    Parameters
    ----------
    action : bpy.types.Action
        The action: legacy ``action.fcurves``, or a layered (Blender 4.4+) action, every layer's
        keyframe strips.
    fps : float, optional
        The clip's frame rate (default the scene's ``fps / fps_base``, else 24).
    slot : bpy.types.ActionSlot, optional
        The slot whose channelbag to export (default every slot).
    bake_modifiers : bool, default True
        Export an F-curve with modifiers the format cannot hold as what Blender evaluates, a key
        at every frame of the action's range (else its keys alone).

    Returns
    -------
    Clip
        In frame time; channels ``DATA_PATH.INDEX`` (``location.0``,
        ``pose.bones["Hips"].rotation_quaternion.3``), prefixed with the slot's identifier
        (``OBCube/location.0``) when the action has several slots.

    Notes
    -----
    Only moves data out of ``bpy``: the mapping is :func:`fcurve_to_channel` (handle types, handles
    as offsets, interpolations, easings, the first Cycles modifier as cycling extrapolation), tested
    without Blender on fixtures Blender made. The example needs Blender's ``bpy`` (inside Blender,
    or ``pip install bpy``); the doctests skip it where ``bpy`` cannot be imported.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.Action``, ``bpy.types.FCurve``, ``bpy.types.Keyframe``,
       https://docs.blender.org/api/current/bpy.types.Action.html
    .. [2] Blender manual, "F-Curves" and "F-Curve Modifiers",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/index.html

    Examples
    --------
    >>> import bpy
    >>> from motioncurves.blender import action_to_clip
    >>> action = bpy.data.actions.new("hop")
    >>> fc = action.fcurves.new("location", index=2)
    >>> for frame, z in [(1, 0.0), (12, 2.0), (24, 0.0)]:
    ...     key = fc.keyframe_points.insert(frame, z)
    >>> clip = action_to_clip(action, fps=24)
    >>> clip.names, clip["location.2"].times.tolist()
    (('location.2',), [1.0, 12.0, 24.0])
    >>> round(float(clip["location.2"](12.0)), 6) == round(fc.evaluate(12.0), 6)
    True
    """
    if fps is None:
        try:
            import bpy

            r = bpy.context.scene.render
            fps = r.fps / r.fps_base
        except Exception:
            fps = 24.0
    bags = _channelbags(action, slot)
    many = len({s for s, _ in bags}) > 1
    bake = None
    if bake_modifiers:
        fr = getattr(action, "frame_range", None)
        bake = (float(fr[0]), float(fr[1])) if fr is not None else (math.inf, -math.inf)
    fcs: dict[str, dict[str, Any]] = {}
    for ident, fcurves in bags:
        for fc in fcurves:
            name = f"{fc.data_path}.{fc.array_index}"
            if many and ident:
                name = f"{ident}/{name}"
            fcs[name] = _fcurve_data(fc, bake)
    return clip_from_fcurves(fcs, fps=float(fps))


def _split(name: str) -> tuple[str | None, str, int]:
    ident = None
    if "/" in name.split("[")[0]:
        ident, _, name = name.partition("/")
    path, _, idx = name.rpartition(".")
    if not path or not idx.isdigit():
        return ident, name, 0
    return ident, path, int(idx)


def _fcurve_collection(action: Any, ident: str | None = None, id_type: str = "OBJECT", slot_name: str | None = None,
                      ) -> tuple[Any, Any]:
    """The F-curve collection of ``action`` to write into, and its slot (None on a legacy action).

    On a layered action (Blender 4.4+): the slot whose identifier is ``ident`` (else the one named
    ``slot_name``, else the first, else a new ``id_type`` slot named ``slot_name`` or
    "motioncurves"), the first layer's first keyframe strip (created as needed) and its
    channelbag for that slot."""
    if not (hasattr(action, "layers") and hasattr(action, "slots")):
        return action.fcurves, None
    slot = next((s for s in action.slots if s.identifier == ident), None) if ident else None
    if slot is None and slot_name is not None:
        slot = next((s for s in action.slots if s.name_display == slot_name and s.target_id_type == id_type), None)
    if slot is None:
        slot = action.slots[0] if len(action.slots) and slot_name is None else \
            action.slots.new(id_type=id_type, name=slot_name or ident or "motioncurves")
    layer = action.layers[0] if len(action.layers) else action.layers.new("Layer")
    strip = layer.strips[0] if len(layer.strips) else layer.strips.new(type="KEYFRAME")
    return strip.channelbag(slot, ensure=True).fcurves, slot


def _write_fcurve(fcurves: Any, path: str, index: int, d: Mapping[str, Any]) -> Any:
    """Write F-curve data ``d`` (as :func:`channel_to_fcurve` gives it) into the F-curve
    ``path[index]`` of the collection ``fcurves`` (created, or emptied first)."""
    fc = fcurves.find(path, index=index)
    if fc is None:
        fc = fcurves.new(path, index=index)
    fc.keyframe_points.clear()
    fc.extrapolation = d["extrapolation"]
    fc.auto_smoothing = d["auto_smoothing"]
    kp = fc.keyframe_points
    kp.add(len(d["keyframes"]))
    for i, k in enumerate(d["keyframes"]):
        p = kp[i]
        p.co = k["co"]
        p.interpolation = k["interpolation"]
        p.easing = k["easing"]
        p.back, p.amplitude, p.period = k["back"], k["amplitude"], k["period"]
        p.handle_left_type = k["handle_left_type"]
        p.handle_right_type = k["handle_right_type"]
        p.handle_left = k["handle_left"]
        p.handle_right = k["handle_right"]
    for m in list(fc.modifiers):
        if m.type == "CYCLES":
            fc.modifiers.remove(m)
    if d["cycles"]:
        m = fc.modifiers.new("CYCLES")
        c = d["cycles"]
        m.mode_before, m.mode_after = c["mode_before"], c["mode_after"]
        m.cycles_before, m.cycles_after = c["cycles_before"], c["cycles_after"]
    fc.update()
    return fc


def clip_to_action(clip: Clip, action: Any = None, name: str = "motioncurves") -> tuple[Any, dict[str, list[str]]]:
    r"""Import a clip into an Action's F-curves (inside Blender, or with ``bpy`` installed).

    Parameters
    ----------
    clip : Clip
        The clip; channel names as :func:`action_to_clip` gives them.
    action : bpy.types.Action, optional
        The action to write into (default a new one; on a layered action a layer, a keyframe strip
        and a slot are created as needed).
    name : str, default "motioncurves"
        The new action's name.

    Returns
    -------
    action : bpy.types.Action
        The action.
    notes : dict of str to list of str
        What was converted, per channel (:func:`channel_to_fcurve`).

    Notes
    -----
    Refuses, in one line, what Blender cannot hold (``Blender cannot hold ...``), before touching the
    action; :func:`fcurves_report` measures what Blender evaluates of the F-curves written. The
    example needs Blender's ``bpy`` (inside Blender, or ``pip install bpy``); the doctests skip it
    where ``bpy`` cannot be imported.

    References
    ----------
    .. [1] Blender Python API, ``bpy.types.Action``, ``bpy.types.FCurve``, ``bpy.types.Keyframe``,
       https://docs.blender.org/api/current/bpy.types.Action.html
    .. [2] Blender manual, "F-Curves" and "F-Curve Modifiers",
       https://docs.blender.org/manual/en/latest/editors/graph_editor/fcurves/index.html

    Examples
    --------
    >>> import bpy
    >>> import motioncurves as mc
    >>> from motioncurves.blender import clip_to_action
    >>> clip = mc.Clip({"location.2": mc.Curve([mc.Key(1, 0.0), mc.Key(12, 2.0), mc.Key(24, 0.0)],
    ...                                         post="cycle")})
    >>> action, notes = clip_to_action(clip, name="hop")
    >>> fc = action.fcurves.find("location", index=2)
    >>> [tuple(k.co) for k in fc.keyframe_points]
    [(1.0, 0.0), (12.0, 2.0), (24.0, 0.0)]
    >>> [m.type for m in fc.modifiers], abs(fc.evaluate(30.0) - float(clip["location.2"](30.0))) < 1e-5
    (['CYCLES'], True)
    """
    import bpy

    data, notes = fcurves_from_clip(clip)
    if action is None:
        action = bpy.data.actions.new(name)
    for cname, d in data.items():
        ident, path, index = _split(cname)
        fcurves, _ = _fcurve_collection(action, ident)
        _write_fcurve(fcurves, path, index, d)
    return action, notes


def clip_document(clip: Clip) -> dict[str, Any]:
    """The clip as our JSON document (convenience for scripts run inside Blender)."""
    return clip_to_dict(clip)
