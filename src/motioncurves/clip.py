"""Clips: many named channels sampled together, the seed's P(t) = [p1(t), ..., pn(t)].

A :class:`Clip` maps channel names to channels (keyed :class:`~motioncurves.curve.Curve`,
:class:`~motioncurves.bspline.BSplineCurve` or :class:`~motioncurves.quaternion.QuaternionCurve`)
and carries the frame rate and time unit. Its scalar channels are packed once into one engine
table, so :meth:`Clip.sample` evaluates every channel in a single call. A rotation channel
``NAME`` is sampled as ``NAME.x``, ``NAME.y``, ``NAME.z``, ``NAME.w``; names are split at the
last dot (node names may contain dots: ``Cube.001.rotation.x``).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any, Protocol, TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .bspline import BSplineCurve
from .curve import Curve
from .errors import FormatError, shown
from .piecewise import Piecewise, SegmentTable, as_times, check_out, evaluate
from .quaternion import COMPONENTS, QuaternionComponent, QuaternionCurve

__all__ = ["ScalarChannel", "Clip"]

TIME_UNITS = ("frame", "second")


class ScalarChannel(Protocol):
    """What a scalar channel offers the clip: compiled engine segments and evaluation.

    A structural type (:class:`typing.Protocol`): any object with a ``piecewise`` property (a
    :class:`~motioncurves.piecewise.Piecewise`) and a ``__call__(times, derivative=0)`` is a scalar
    channel; :class:`~motioncurves.curve.Curve` and :class:`~motioncurves.bspline.BSplineCurve`
    are.

    Parameters
    ----------
    *args, **kwargs
        None are accepted: a protocol is a type to check against, not a class to instantiate.

    Raises
    ------
    TypeError
        On any attempt to instantiate the protocol itself.

    Notes
    -----
    The clip packs the ``piecewise`` of every scalar channel into one
    :class:`~motioncurves.piecewise.SegmentTable`, so that sampling all channels is one engine
    call; ``__call__`` is the channel's own evaluation, which gives the same values.

    References
    ----------
    .. [1] PEP 544, "Protocols: Structural subtyping (static duck typing)",
       https://peps.python.org/pep-0544/

    Examples
    --------
    >>> import motioncurves as mc
    >>> c = mc.Curve([mc.Key(0, 0.0), mc.Key(10, 1.0)])
    >>> hasattr(c, "piecewise") and callable(c)
    True
    """

    @property
    def piecewise(self) -> Piecewise: ...

    def __call__(self, times: ArrayLike, derivative: int = 0) -> np.ndarray | float: ...


#: A channel of a clip: a keyed Curve, a BSplineCurve or a QuaternionCurve (what edits, fits and
#: writers take). ``Clip.channels`` stays ``Mapping[str, Any]`` for readers of the mapping: a
#: value read from it is narrowed with ``isinstance`` where the kind matters.
Channel: TypeAlias = Curve | BSplineCurve | QuaternionCurve


@dataclass(frozen=True, eq=False)
class Clip:
    r"""Named channels with a frame rate and a time unit, the seed's :math:`P(t)`; immutable.

    Parameters
    ----------
    channels : mapping of str to channel
        Channel name to a keyed :class:`~motioncurves.curve.Curve`, a
        :class:`~motioncurves.bspline.BSplineCurve` or a
        :class:`~motioncurves.quaternion.QuaternionCurve` (a rotation: sampled as four rows
        ``NAME.x``, ``NAME.y``, ``NAME.z``, ``NAME.w``).
    fps : float, default 24.0
        Frames per second, > 0.
    time_unit : {"frame", "second"}, default "frame"
        The unit of key times and sample times.
    meta : mapping, optional
        Free metadata (the source file, the skeleton of a BVH or glTF file, a scene), carried
        through reading and writing.

    Raises
    ------
    FormatError
        For an fps that is not a positive finite number, an unknown time unit or a channel name
        that is not a non-empty string.

    Notes
    -----
    The clip is :math:`P(t) = [p_1(t), \dots, p_n(t)]`. Its scalar channels are packed once into
    one engine table, so :meth:`sample` evaluates every channel in one vectorised call;
    derivatives are per the clip's time unit (per frame or per second), as Blender's graph
    editor shows them per frame and USD's per time code. A keyed curve's easing periods are in
    frames, as in Blender; the clip sets each curve's ``frames_per_unit`` to match its time unit.
    Edits (:mod:`motioncurves.edit`) return new clips.

    References
    ----------
    .. [1] Bridson, R., "Motion Curves", course notes, University of British Columbia, 2011.
    .. [2] Blender manual, "Actions",
       https://docs.blender.org/manual/en/latest/animation/actions.html

    Examples
    --------
    >>> import numpy as np
    >>> import motioncurves as mc
    >>> clip = mc.Clip({"ball.tz": mc.Curve([mc.Key(0, 0.0), mc.Key(12, 1.0)]),
    ...                 "ball.tx": mc.Curve([mc.Key(0, 0.0, interp="linear"), mc.Key(24, 2.0)])})
    >>> clip
    Clip(2 channels, fps=24, time_unit='frame')
    >>> clip.time_range
    (0.0, 24.0)
    >>> clip.sample(np.array([0.0, 12.0, 24.0]))
    array([[0., 1., 1.],
           [0., 1., 2.]])
    """

    channels: Mapping[str, Any]
    fps: float = 24.0
    time_unit: str = "frame"
    meta: Mapping[str, Any] | None = field(default=None)

    def __post_init__(self) -> None:
        self._check_settings()
        chans = dict(self.channels)
        scale = 1.0 if self.time_unit == "frame" else self.fps
        for name, ch in chans.items():
            if not isinstance(name, str) or not name:
                raise FormatError(f"channel names must be non-empty strings, found {name!r}", field="channels")
            if isinstance(ch, Curve) and ch.frames_per_unit != scale:
                chans[name] = ch.replace(frames_per_unit=scale)
        object.__setattr__(self, "channels", chans)

    def _check_settings(self) -> None:
        if not (isinstance(self.fps, (int, float)) and not isinstance(self.fps, bool)) or not self.fps > 0 \
                or not np.isfinite(self.fps):
            raise FormatError(f"fps must be a positive number, found {shown(self.fps)}", field="fps")
        if self.time_unit not in TIME_UNITS:
            raise FormatError(f"unknown time_unit {self.time_unit!r}; expected frame or second", field="time_unit")
        object.__setattr__(self, "fps", float(self.fps))

    @classmethod
    def _of_checked(cls, channels: dict[str, Any], fps: float = 24.0, time_unit: str = "frame",
                    meta: Mapping[str, Any] | None = None) -> Clip:
        """``Clip(channels, fps, time_unit, meta)`` for channels a reader's bulk path built so that
        the per-channel pass of ``__post_init__`` holds already: every name a non-empty string,
        every :class:`Curve`'s ``frames_per_unit`` the clip's (1 for frames, ``fps`` for seconds).
        ``channels`` is kept (not copied); fps and time_unit are checked as usual."""
        self = cls.__new__(cls)
        for name, value in (("channels", channels), ("fps", fps), ("time_unit", time_unit), ("meta", meta)):
            object.__setattr__(self, name, value)
        self._check_settings()
        return self

    # -- names ----------------------------------------------------------------------------------
    @cached_property
    def names(self) -> tuple[str, ...]:
        """Scalar channel names in sampling order (rotations expanded to .x .y .z .w)."""
        out: list[str] = []
        for name, ch in self.channels.items():
            if isinstance(ch, QuaternionCurve):
                out.extend(f"{name}.{c}" for c in COMPONENTS)
            else:
                out.append(name)
        return tuple(out)

    def __getitem__(self, name: str) -> Channel | QuaternionComponent:
        if not isinstance(name, str):
            raise KeyError(f"channels are named by strings, got {name!r} ({type(name).__name__}); "
                           f"clip.names[i] gives the i-th row's name")
        if name in self.channels:
            channel: Channel = self.channels[name]
            return channel
        base, _, comp = name.rpartition(".")
        ch = self.channels.get(base)
        if isinstance(ch, QuaternionCurve) and comp in COMPONENTS:
            return QuaternionComponent(ch, COMPONENTS.index(comp))
        raise KeyError(f"no channel {name!r} in this clip (channels: {', '.join(self.names[:8])}"
                       f"{', ...' if len(self.names) > 8 else ''})")

    def __contains__(self, name: object) -> bool:
        try:
            self[name]  # type: ignore[index]
        except KeyError:
            return False
        return True

    def __iter__(self) -> Iterator[str]:
        return iter(self.names)

    def __len__(self) -> int:
        return len(self.names)

    # -- evaluation -----------------------------------------------------------------------------
    @cached_property
    def _layout(self) -> tuple[list[int], SegmentTable | None, list[tuple[int, QuaternionCurve]]]:
        """Rows of the scalar channels, their packed engine table, the rotation channels.

        Keyed curves are compiled in bulk (:func:`motioncurves.columns.compile_curves`), all
        together; a curve that already carries its channel of a bulk-compiled table (a loaded
        clip's, or an earlier clip's) is taken from there; other channels (B-splines, inner loops)
        are packed from their own compiled segments."""
        from . import columns

        rows: list[int] = []
        quats: list[tuple[int, QuaternionCurve]] = []
        scalar: list[tuple[str, Any]] = []
        r = 0
        for name, ch in self.channels.items():
            if isinstance(ch, QuaternionCurve):
                quats.append((r, ch))
                r += 4
            else:
                rows.append(r)
                scalar.append((name, ch))
                r += 1
        if not scalar:
            return rows, None, quats
        todo = [i for i, (_, ch) in enumerate(scalar) if isinstance(ch, Curve) and ch.inner_loop is None
                and "_bulk" not in ch.__dict__]
        if todo:
            columns.compile_curves([scalar[i][1] for i in todo], [scalar[i][0] for i in todo])
        tables: list[SegmentTable] = []
        index: dict[int, int] = {}
        which = np.empty(len(scalar), np.int64)
        row_of = np.empty(len(scalar), np.int64)
        own: list[int] = []
        for i, (_, ch) in enumerate(scalar):
            bulk = ch.__dict__.get("_bulk") if isinstance(ch, Curve) else None
            if bulk is None:
                own.append(i)
                continue
            j = index.setdefault(id(bulk.segments), len(tables))
            if j == len(tables):
                tables.append(bulk.segments)
            which[i], row_of[i] = j, bulk.row
        if own:
            which[own] = len(tables)
            row_of[own] = np.arange(len(own))
            tables.append(SegmentTable.pack([scalar[i][1].piecewise for i in own]))
        return rows, columns.stack_tables(tables, which, row_of), quats

    @property
    def table(self) -> SegmentTable | None:
        """The packed engine table of the scalar (non-rotation) channels."""
        return self._layout[1]

    def sample(self, times: ArrayLike, derivative: int = 0,
               out: NDArray[np.float64] | None = None, *,
               fast: bool | None = None) -> NDArray[np.float64]:
        """Every channel at ``times`` (in the clip's time unit): shape ``(len(names), *times.shape)``.

        Row ``i`` is channel ``names[i]``; a rotation channel ``NAME`` gives the four rows
        ``NAME.x``, ``NAME.y``, ``NAME.z``, ``NAME.w``. A scalar time gives shape
        ``(len(names),)``.

        Parameters
        ----------
        times : array_like
            Times of any shape.
        derivative : int, optional
            The derivative order (per the clip's time unit).
        out : numpy.ndarray, optional
            An array of the result's shape that receives it and is returned (numpy's ``out=``:
            shape checked, dtype float64, no cast, as for ``numpy.dot``; a C-contiguous one is
            written in place without a temporary).
        fast : bool, optional
            The compiled kernels for the scalar channels, as for
            :func:`motioncurves.piecewise.evaluate`: ``None`` (default) uses them once they are
            loaded, ``True`` loads and uses them now, ``False`` is the numpy path (the reference).

        Returns
        -------
        numpy.ndarray
            Shape ``(len(names), *numpy.shape(times))``.

        Raises
        ------
        ValueError
            ``out`` of another shape, or a derivative order that is not a non-negative integer.
        TypeError
            ``out`` that is not an array or cannot hold float64 values.

        Examples
        --------
        >>> import motioncurves as mc
        >>> clip = mc.load_example("bouncing_ball")
        >>> clip.sample([[0, 6], [12, 18]]).shape
        (3, 2, 2)
        >>> clip.sample(6.0).shape
        (3,)
        """
        t = as_times(times)
        flat = t.ravel()
        n = len(self.names)
        shape = (n, *t.shape)
        direct = False
        if out is not None:
            check_out(out, shape)
            direct = out.dtype == np.float64 and out.flags.c_contiguous
        buf = out.reshape(n, len(flat)) if out is not None and direct else np.empty((n, len(flat)))
        rows, table, quats = self._layout
        if table is not None:
            if len(rows) == n:
                evaluate(table, flat, derivative, out=buf, fast=fast)
            else:
                buf[rows] = evaluate(table, flat, derivative, fast=fast)
        for r, q in quats:
            buf[r:r + 4] = q.evaluate(flat, derivative)
        if out is None:
            return buf.reshape(shape)
        if not direct:
            out[...] = buf.reshape(shape)
        return out

    def sample_frames(self, start: float, stop: float, subframes: int = 1, shutter: float = 0.5,
                      centered: bool = True, derivative: int = 0,
                      out: np.ndarray | None = None) -> np.ndarray:
        """Every channel at sub-frames of the frames start, start + 1, ..., stop (inclusive), for
        motion blur: shape (len(names), frames, subframes).

        With N = ``subframes`` and the shutter open ``shutter`` of a frame, sub-frame i of frame f
        is at ``f + shutter * ((i + 0.5) / N - 0.5)`` when the shutter is centred on the frame
        (``centered``), at ``f + shutter * (i + 0.5) / N`` when it opens on the frame. Times are
        in frames, converted with the clip's fps (:meth:`frames_to_times`); derivatives are per
        the clip's time unit, as in :meth:`sample`. ``out`` (C-contiguous float64 of the result's
        shape) avoids the allocation.
        """
        for name, x in (("start", start), ("stop", stop), ("shutter", shutter)):
            if isinstance(x, bool) or not isinstance(x, (int, float, np.integer, np.floating)) \
                    or not np.isfinite(x):
                raise ValueError(f"{name} must be a finite number, got {shown(x)}")
        if stop < start:
            raise ValueError(f"stop ({stop}) is before start ({start})")
        if isinstance(subframes, bool) or int(subframes) != subframes or subframes < 1:
            raise ValueError(f"subframes must be an integer >= 1, got {subframes!r}")
        if shutter < 0:
            raise ValueError(f"shutter must be >= 0 (a fraction of a frame), got {shutter!r}")
        n = int(subframes)
        frames = float(start) + np.arange(int(np.floor(float(stop) - float(start) + 1e-9)) + 1)
        offsets = float(shutter) * ((np.arange(n) + 0.5) / n - (0.5 if centered else 0.0))
        times = self.frames_to_times(frames[:, None] + offsets[None, :])
        shape = (len(self.names), len(frames), n)
        if out is not None:
            if out.shape != shape or out.dtype != np.float64 or not out.flags.c_contiguous:
                raise ValueError(f"out must be C-contiguous float64 of shape {shape}, "
                                 f"got {out.dtype} {out.shape}")
        return self.sample(times, derivative, out=out)

    def sample_dict(self, times: ArrayLike, derivative: int = 0) -> dict[str, NDArray[np.float64]]:
        vals = self.sample(times, derivative)
        return dict(zip(self.names, vals, strict=True))

    @property
    def time_range(self) -> tuple[float, float]:
        """First and last key time over all channels."""
        lo, hi = np.inf, -np.inf
        for ch in self.channels.values():
            if isinstance(ch, Curve):
                a, b = ch.key_span  # no need to compile the curve
            elif isinstance(ch, QuaternionCurve):
                a, b = ch.keys[0].t, ch.keys[-1].t
            else:
                a, b = ch.piecewise.domain
            lo, hi = min(lo, a), max(hi, b)
        return float(lo), float(hi)

    def frames_to_times(self, frames: ArrayLike) -> NDArray[np.float64]:
        """Convert frame numbers into this clip's time unit."""
        f = np.asarray(frames, dtype=float)
        return f if self.time_unit == "frame" else f / self.fps

    # -- building -------------------------------------------------------------------------------
    def replace(self, **changes: Any) -> Clip:
        return replace(self, **changes)

    def with_channel(self, name: str, channel: Channel) -> Clip:
        chans = dict(self.channels)
        chans[name] = channel
        return replace(self, channels=chans)

    def without_channel(self, name: str) -> Clip:
        chans = dict(self.channels)
        del chans[name]
        return replace(self, channels=chans)

    # -- files ----------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        from . import format as fmt

        return fmt.clip_to_dict(self)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], *, file: str | None = None) -> Clip:
        from . import format as fmt

        return fmt.clip_from_dict(data, file=file)

    def save(self, path: str | Path) -> None:
        """Write the clip to ``path`` atomically (temporary file + rename)."""
        from . import format as fmt

        fmt.save(self, path)

    def edit(self, **kw: Any) -> Any:
        """The curve editor on this clip, as a notebook widget (see :func:`motioncurves.widget`).

        Shown as a cell's last expression, it is the graph editor, dope sheet and 3-D preview of
        ``motioncurves edit``; its ``clip`` is this clip until an edit in it makes a new one.
        Needs the ``[widget]`` extra (anywidget).
        """
        from .errors import require

        require("anywidget", "widget", "the notebook editor")
        from .editor.notebook import widget

        return widget(self, **kw)

    def __repr__(self) -> str:
        return f"Clip({len(self.names)} channels, fps={self.fps:g}, time_unit={self.time_unit!r})"

    def _repr_png_(self) -> bytes:
        """Jupyter shows a clip as its plot (curves, keys and handles)."""
        from . import plot

        return plot.clip_png(self)
