r"""Rotation (quaternion) channels written to formats that animate Euler angles (USD, Maya).

USD splines and Maya animCurves are scalar: a rotation is three angle channels in degrees. The
writers call :func:`write_as_euler` when a clip holds quaternion channels: each becomes the
channels ``NODE.rotateX/Y/Z`` (Maya) or ``PRIM.xformOp:rotateX/Y/Z`` (USD; composed as
``rotateXYZ``: X acts first) of :func:`motioncurves.euler.quaternion_to_euler`, the clip is
written, read back with this package's reader (and, for USD, ``pxr.Ts``), and the rotation of the
three channels read back is measured against the quaternion channel on the dense grid
(:func:`motioncurves.io.readback.read_back` with ``rotation=True``: the angle in radians).
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ..clip import Clip
from ..errors import FormatError
from ..quaternion import QuaternionCurve

__all__ = ["euler_names", "write_as_euler"]


def euler_names(fmt: str, name: str) -> tuple[str, str, str]:
    """The names of a rotation channel's X, Y and Z angle channels in a ``fmt`` ("usd", "maya") file.

    Parameters
    ----------
    fmt : {"usd", "maya"}
        The target.
    name : str
        The rotation channel's name (``node2.rotation`` from glTF).

    Returns
    -------
    (str, str, str)
        Maya: ``NODE.rotateX`` .. (``NODE`` the name before its last ``.``); USD:
        ``PRIM.xformOp:rotateX`` .. with the prim of :func:`motioncurves.io.usd.usd_name` and, where
        the rest of the name has a namespace before its last part, that as the op's suffix
        (``xformOp:rotateX:SUFFIX``).

    Notes
    -----
    USD's names are real ``UsdGeomXformOp`` attribute names (``xformOp:rotateX[:suffix]``) on the
    prim the channel's other attributes go to; Maya's are the transform's ``rotateX/Y/Z``.

    References
    ----------
    .. [1] OpenUSD, ``UsdGeomXformOp`` (``rotateX``, ``rotateXYZ``: rotate about X, then Y, then Z),
       https://openusd.org/release/api/class_usd_geom_xform_op.html
    .. [2] Autodesk Maya help, "transform node" (``rotateX``, ``rotateOrder``) and "animCurve node".

    Examples
    --------
    >>> from motioncurves.io.rotations import euler_names
    >>> euler_names("maya", "node2.rotation")
    ('node2.rotateX', 'node2.rotateY', 'node2.rotateZ')
    >>> euler_names("usd", "node2.rotation")
    ('/node2.xformOp:rotateX', '/node2.xformOp:rotateY', '/node2.xformOp:rotateZ')
    """
    if fmt == "usd":
        from .usd import usd_name

        prim, attr = usd_name(name)
        prefix = attr.rpartition(":")[0] if name.rpartition("/")[2].count(".") else ""
        suffix = f":{prefix.replace(':', '_')}" if prefix else ""
        return tuple(f"{prim}.xformOp:rotate{c}{suffix}" for c in "XYZ")  # type: ignore[return-value]
    node = name.rpartition(".")[0] if "." in name else name
    return tuple(f"{node}.rotate{c}" for c in "XYZ")  # type: ignore[return-value]


def write_as_euler(clip: Clip, path: str | os.PathLike[str], *, fmt: str, write: Callable[..., Any],
                   max_angle: float | None = None, order: str = "xyz", **options: Any) -> dict[str, Any]:
    r"""Write a clip whose quaternion channels become Euler-angle channels; measure them read back.

    Parameters
    ----------
    clip : Clip
        The clip.
    path : str or os.PathLike
        The file.
    fmt : {"usd", "maya"}
        The target format.
    write : callable
        The format's writer, ``write(clip, path, **options)`` returning its per-channel report.
    max_angle : float, optional
        The largest rotation error allowed, in degrees (default
        :data:`motioncurves.euler.DEFAULT_MAX_ANGLE`); when given, a rotation whose measured error
        is over it is refused and nothing is written.
    order : str, default "xyz"
        The rotation order (Maya's default ``rotateOrder``, USD's ``rotateXYZ``).
    **options
        The writer's keywords.

    Returns
    -------
    dict
        The writer's report per channel of ``clip``; a rotation channel's entry has ``keys`` (per
        angle channel), ``max_error`` (radians, the rotation read back: every reader's worst on the
        dense grid), ``at``, ``readers``, ``fitted`` (keys were added), ``notes``, ``name_in_file``
        (the three channels read back) and ``euler`` (order, degrees, source and added keys, each
        angle channel's own round-trip error).

    Raises
    ------
    FormatError
        A rotation over ``max_angle``, a name taken by another channel, or what the writer refuses;
        an existing file is then left as it was.

    Notes
    -----
    The angles come from :func:`motioncurves.euler.quaternion_to_euler`. The file is written to a
    temporary beside ``path``, read back (:func:`motioncurves.io.read_any`; USD through
    ``pxr.Ts`` too) and measured with :func:`motioncurves.io.readback.read_back` on the dense grid
    of the rotation, the angle curves and the curves read back (their knots in the clip's time),
    against the rotations the quaternions stand for (:func:`motioncurves.euler.unit_rotation`);
    only then does it replace ``path``.

    References
    ----------
    .. [1] OpenUSD, ``UsdGeomXformOp`` (``rotateX``, ``rotateXYZ``: rotate about X, then Y, then Z),
       https://openusd.org/release/api/class_usd_geom_xform_op.html
    .. [2] Autodesk Maya help, "transform node" (``rotateX``, ``rotateOrder``) and "animCurve node".

    Examples
    --------
    >>> import motioncurves as mc
    >>> from motioncurves.io.maya import write_maya
    >>> clip = mc.load(mc.examples.path("rotating_prop.json"))
    >>> entry = write_maya(clip, "prop.anim")["prop.rotation"]  # calls write_as_euler
    >>> entry["name_in_file"], entry["max_error"] < 2e-6
    (['prop.rotateX', 'prop.rotateY', 'prop.rotateZ'], True)
    """
    from ..euler import DEFAULT_MAX_ANGLE, euler_quaternions, quaternion_to_euler, unit_rotation
    from ..measure import dense_times
    from . import read_any
    from .readback import Evaluator, name_in_file, read_back, report_entry

    file = str(path)
    target = {"usd": "USD", "maya": "Maya"}[fmt]
    limit = DEFAULT_MAX_ANGLE if max_angle is None else float(max_angle)
    if not (math.isfinite(limit) and limit > 0):
        raise FormatError(f"the rotation tolerance must be a positive number of degrees, got {max_angle!r}",
                          file=file)
    channels: dict[str, Any] = {}
    splits: dict[str, tuple[Any, tuple[str, str, str]]] = {}
    rot_names = {n for n, ch in clip.channels.items() if isinstance(ch, QuaternionCurve)}
    for name, ch in clip.channels.items():
        if name not in rot_names:
            channels[name] = ch
            continue
        names = euler_names(fmt, name)
        for n in names:
            if n in clip.channels or n in channels:
                raise FormatError(f"{target} cannot hold rotation {name!r} as Euler angles: the clip already has a "
                                  f"channel {n!r}", file=file, channel=name)
        e = quaternion_to_euler(ch, order, max_angle=limit)
        meta = {"maya": {"type": "animCurveTA"}} if fmt == "maya" else None
        for n, c in zip(names, e.curves, strict=True):
            channels[n] = c.replace(meta=meta) if meta else c
        splits[name] = (e, names)
    euler_clip = clip.replace(channels=channels)
    suffix = Path(file).suffix
    from ..format import refuse_special_target

    refuse_special_target(file)
    fd, tmp = tempfile.mkstemp(prefix=f".{Path(file).name}.", suffix=suffix, dir=str(Path(file).parent) or ".")
    os.close(fd)
    try:
        report = write(euler_clip, tmp, **options)
        back = read_any(tmp, fmt=fmt)
        scale = 1.0 if clip.time_unit == "frame" else float(clip.fps)
        if back.time_unit != "frame":
            scale = scale / float(back.fps) if clip.time_unit == "frame" else 1.0
        stage = None
        if fmt == "usd":
            from . import _tf

            _tf.import_pxr()
            from pxr import Usd  # type: ignore[import-untyped]

            stage = Usd.Stage.Open(tmp)
        out: dict[str, Any] = {}
        for name in clip.channels:
            if name not in splits:
                out[name] = report[name]
                continue
            e, names = splits[name]
            read_names = []
            for n in names:
                written = report[n].get("name_in_file") or name_in_file(fmt, tmp, n)
                read_names.append(written if isinstance(written, str) else written[0])
            ours = {n: back.channels[n] for n in read_names}
            readers: dict[str, Any] = {"motioncurves": _reader(ours, read_names, order, scale, euler_quaternions)}
            if stage is not None:
                ts = {}
                for n in read_names:
                    prim, _, attr = n.partition(".")
                    spline = stage.GetPrimAtPath(prim).GetAttribute(attr).GetSpline()
                    ts[n] = Evaluator(spline.Eval, ours[n])
                readers["pxr.Ts"] = _reader(ts, read_names, order, scale, euler_quaternions)
            # the grid: every break of the rotation, of the angle curves and of the curves read back
            # (their knots in the clip's time), 8 points per interval between them
            read_knots = np.concatenate([np.asarray([k.t for k in ours[n].keys], float) / scale for n in read_names])
            grid = dense_times(clip.channels[name], *e.curves, times=read_knots)
            m = read_back(unit_rotation(clip.channels[name]), readers, times=grid, rotation=True)
            worst = m.worst
            each = dict(m.each)
            axes = {n: report[n]["max_error"] for n in names}
            notes = [f"rotation (quaternion) written as Euler angles {', '.join(read_names)} in degrees, rotation "
                     f"order {order} ({order[0].upper()} acts first): {e.source_keys} keys at the rotation's keys"
                     + (f" and {e.extra_keys} more for the tolerance" if e.extra_keys else "")
                     + f"; measured rotation error read back {math.degrees(worst.value):.3g} degrees"
                     f" (tolerance {limit:.3g}; against the rotation each stored quaternion stands for, "
                     "normalised)", *e.notes]
            if worst.value > math.radians(limit):
                msg = (f"{target} cannot hold rotation {name!r} as Euler angles within {limit:g} degrees: measured "
                       f"{math.degrees(worst.value):.3g} degrees at t={worst.at:g}")
                if max_angle is not None:
                    raise FormatError(msg + (" (near gimbal lock the angles turn without bound)" if e.notes else "")
                                      + "; allow a larger --max-error", file=file, channel=name)
                notes.append(msg)
            entry = report_entry(worst, each, keys=len(e.x.keys), fitted=e.extra_keys > 0, notes=notes,
                                 name_in_file=read_names,
                                 euler={"order": order, "unit": "deg", "channels": list(names),
                                        "source_keys": e.source_keys, "extra_keys": e.extra_keys,
                                        "tolerance_deg": limit, "max_error_deg": math.degrees(worst.value),
                                        "axes_max_error": axes})
            out[name] = entry
        del stage
        from ..format import settle_temporary

        settle_temporary(tmp, file)
        os.replace(tmp, file)
        tmp = ""
    except FormatError as err:
        raise err.within(file=file) from None
    except OSError as err:
        raise FormatError(f"cannot write: {err.strerror or err}", file=file) from None
    finally:
        if tmp and os.path.exists(tmp):
            os.unlink(tmp)
    return out


def _reader(channels: dict[str, Any], names: list[str], order: str, scale: float,
            to_quat: Callable[..., np.ndarray]) -> Callable[[Any], np.ndarray]:
    def q(t: Any) -> np.ndarray:
        tt = np.asarray(t, dtype=float).ravel() * scale
        return to_quat(np.stack([np.asarray(channels[n](tt), float).ravel() for n in names], axis=1), order)

    return q
