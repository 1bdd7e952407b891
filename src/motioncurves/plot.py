"""Plots of motion curves: values with keys and handles, derivative panels, flagged spans.

:func:`plot_clip` draws the chosen channels of a clip (or one curve) over a shared time axis in
frames (seconds on the top axis): the values with their keys and bezier handles, then optional
velocity / acceleration / jerk panels (per second), and, given a motion report, its flagged spans
shaded in every panel and its discontinuities as dashed lines. Channels whose value ranges differ
by more than ten times are drawn normalised (each to [-1, 1], derivatives scaled alike), as a
graph editor's normalise toggle does; the axis label says so.

:func:`plot_gallery` draws small multiples, one panel per curve over its own keys (the museum's
plot). :func:`curve_png` / :func:`clip_png` return PNG bytes (a notebook's ``_repr_png_``);
:func:`save_plot` writes PNG, SVG or PDF atomically. matplotlib is imported lazily and always
with the Agg canvas (no display, no global pyplot state).
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .clip import Channel, Clip
    from .report import MotionReport

__all__ = ["plot_clip", "plot_curve", "plot_gallery", "curve_png", "clip_png", "save_plot", "FORMATS"]

FORMATS = ("png", "svg", "pdf")
DERIV_LABELS = {1: "velocity", 2: "acceleration", 3: "jerk"}
#: Colour-blind-safe palette (Okabe-Ito, then Tableau).
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000",
           "#4E79A7", "#F28E2B", "#59A14F", "#B07AA1")
#: The palette without its yellow, which is too faint for a panel's only curve on white.
GALLERY_PALETTE = tuple(c for c in PALETTE if c != "#F0E442")
FLAG_STYLE = {
    "speed": ("#E69F00", "speed over limit"),
    "acceleration": ("#D55E00", "acceleration over limit"),
    "jerk": ("#CC79A7", "jerk over limit"),
    "hold": ("#999999", "flat hold"),
    "overshoot": ("#56B4E9", "overshoot"),
    "discontinuity": ("#C00000", "discontinuity"),
}
MAX_CHANNELS = 6
MAX_HANDLE_KEYS = 120  # per channel in view: more keys than this are drawn without handles
MAX_KEY_MARKERS = 600


def require_matplotlib() -> None:
    """Raise :class:`motioncurves.errors.MissingExtra` unless matplotlib (the ``[plot]`` extra)
    is installed (the CLI checks before any work)."""
    from .errors import require

    require("matplotlib", "plot", "plotting")


def _figure(width: float, height: float, dpi: float) -> Any:
    require_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _channel_list(clip: Any, channels: Sequence[str] | None, report: Any,
                  limit: int) -> tuple[list[str], int]:
    names = list(clip.names)
    if channels:
        for n in channels:
            if n not in clip:
                raise KeyError(f"no channel {n!r} in this clip")
        return list(channels), len(names)
    if len(names) <= limit:
        return names, len(names)
    # the most flagged channels first, then the ones that move the most relative to the others
    flagged: dict[str, int] = {}
    if report is not None:
        for f in report.flags:
            flagged[f.channel] = flagged.get(f.channel, 0) + 1
    order = sorted(names, key=lambda n: (-flagged.get(n, 0), names.index(n)))
    if not flagged:
        const = set()
        if report is not None:
            const = {c.name for c in report.channels if c.constant}
        order = [n for n in names if n not in const] + [n for n in names if n in const]
    return order[:limit], len(names)


def plot_clip(clip: Clip | Channel, path: str | Path | None = None, *, channels: Sequence[str] | None = None,
              derivatives: Sequence[int] = (), frames: tuple[float, float] | None = None,
              report: MotionReport | None = None,
              title: str | None = None, normalize: bool | None = None, handles: bool | None = None,
              max_channels: int = MAX_CHANNELS, width: float = 11.0, dpi: float = 110.0) -> Any:
    r"""Plot a clip's channels (or one curve), with derivative panels and a motion report's flags.

    Parameters
    ----------
    clip : Clip or Curve
        What to plot.
    path : str or pathlib.Path, optional
        Also save the figure there (PNG, SVG or PDF, from the extension).
    channels : sequence of str, optional
        The channels (default the first ``max_channels``).
    derivatives : sequence of int, default ()
        Panels for 1 (velocity), 2 (acceleration) and 3 (jerk), per second.
    frames : (float, float), optional
        The (first, last) frame window.
    report : MotionReport, optional
        A motion report whose flags are shaded.
    title : str, optional
        The figure's title.
    normalize : bool, optional
        Draw each channel scaled to [-1, 1] (default: when value ranges differ by more than 10x).
    handles : bool, optional
        Draw Bézier handles (default: when few enough keys are in view).
    max_channels : int, default 6
        Channels drawn when ``channels`` is not given.
    width : float, default 11.0
        The figure's width, inches.
    dpi : float, default 110.0
        Its resolution.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.

    Raises
    ------
    ValueError
        For a derivative panel other than 1, 2 or 3, or an empty frame window.
    KeyError
        For a channel the clip does not have.

    Notes
    -----
    The curve is drawn from dense samples that include every key time and repetition boundary
    from both sides, so exact jumps (steps, dual values, cycle seams) are drawn as jumps, not ramps;
    keys are dots and Bézier handles their lines. Figures use matplotlib's Agg canvas: no display
    and no global ``pyplot`` state, so plotting is safe in threads and on servers. Derivatives are
    exact (the engine's), per second, so panels of clips at different frame rates compare.

    References
    ----------
    .. [1] Hunter, J. D., "Matplotlib: a 2D graphics environment", *Computing in Science &
       Engineering* 9(3), pp. 90-95, 2007.
    .. [2] Tufte, E. R., *The Visual Display of Quantitative Information*, Graphics Press, 1983
       (small multiples).

    Examples
    --------
    >>> from motioncurves import museum, plot
    >>> fig = plot.plot_clip(museum.clip(), channels=["museum.cusp", "museum.steps"], derivatives=[1])
    >>> len(fig.axes)
    2
    """
    from .clip import Clip

    bare = not isinstance(clip, Clip)
    if not isinstance(clip, Clip):
        clip = Clip({"curve": clip}, fps=1.0, time_unit="frame")
    ders = sorted({int(d) for d in derivatives})
    for d in ders:
        if d not in DERIV_LABELS:
            raise ValueError(f"derivative panels are 1 (velocity), 2 (acceleration) and 3 (jerk), got {d}")
    names, total = _channel_list(clip, channels, report, max_channels)
    to_frame = 1.0 if clip.time_unit == "frame" else clip.fps
    per = clip.fps if clip.time_unit == "frame" else 1.0  # derivative per time unit -> per second
    lo, hi = clip.time_range
    f0, f1 = (lo * to_frame, hi * to_frame) if frames is None else (float(frames[0]), float(frames[1]))
    if not f1 > f0:
        if frames is not None:
            raise ValueError(f"the frame window {f0:g}:{f1:g} is empty")
        f0, f1 = f0 - 1.0, f1 + 1.0
    t0, t1 = f0 / to_frame, f1 / to_frame
    # sample: a dense grid plus the keys (and just before them, so that steps are drawn sharp)
    grid = np.linspace(t0, t1, 2400)
    key_times: dict[str, np.ndarray] = {}
    extra = []
    for n in names:
        kt = _key_times(clip[n])
        key_times[n] = kt
        inside = kt[(kt >= t0) & (kt <= t1)]
        if len(inside) <= 4000:
            extra.append(inside)
            extra.append(np.nextafter(inside, -np.inf))
    ts = np.unique(np.concatenate([grid, *extra])) if extra else grid
    ts = ts[(ts >= t0) & (ts <= t1)]
    fr = ts * to_frame
    vals = {d: np.array([np.asarray(clip[n](ts, d), dtype=float) * per ** d for n in names])
            for d in [0, *ders]}
    ranges = np.array([np.ptp(v) if len(v) else 0.0 for v in vals[0]])
    nz = ranges[ranges > 0]
    if normalize is None:
        normalize = len(nz) > 1 and float(nz.max() / nz.min()) > 10.0
    centre = np.array([0.5 * (v.min() + v.max()) if len(v) else 0.0 for v in vals[0]])
    half = np.where(ranges > 0, ranges / 2, 1.0)

    lanes = _lanes(report, names, f0, f1, to_frame)
    heights = [3.3] + [1.45] * len(ders)
    if lanes:
        heights = [0.26 * len(lanes) + 0.16] + heights
    fig = _figure(width, sum(heights) + 1.0, dpi)
    all_axes = fig.subplots(len(heights), 1, sharex=True, squeeze=False,
                            gridspec_kw={"height_ratios": heights})[:, 0]
    lane_ax = all_axes[0] if lanes else None
    axes = all_axes[1:] if lanes else all_axes
    units = {getattr(clip[n], "unit", None) for n in names}
    unit = next(iter(units)) if len(units) == 1 else None
    ax0 = axes[0]
    for j, n in enumerate(names):
        color = PALETTE[j % len(PALETTE)]
        y = vals[0][j]
        if normalize:
            y = (y - centre[j]) / half[j]
        ax0.plot(fr, y, color=color, lw=1.6, label=n, zorder=3)
        _draw_keys(ax0, clip[n], key_times[n], t0, t1, to_frame, color,
                   (centre[j], half[j]) if normalize else None, handles)
    ax0.set_ylabel("normalised value\n(each channel to [-1, 1])" if normalize
                   else f"value{' (' + unit + ')' if unit else ''}")
    for k, d in enumerate(ders, start=1):
        ax = axes[k]
        for j, _n in enumerate(names):
            y = vals[d][j]
            if normalize:
                y = y / half[j]
            ax.plot(fr, y, color=PALETTE[j % len(PALETTE)], lw=1.2, zorder=3)
        ax.axhline(0.0, color="#444444", lw=0.6, zorder=1)
        u = "normalised" if normalize else (unit or "units")
        ax.set_ylabel(f"{DERIV_LABELS[d]}\n({u}/s{'' if d == 1 else '$^' + str(d) + '$'})")
    present = _shade(axes, report, names, f0, f1, to_frame)
    if lane_ax is not None:
        _draw_lanes(lane_ax, lanes, names, f0, f1)
    for ax in axes:
        ax.grid(True, color="#dddddd", lw=0.6, zorder=0)
        ax.set_axisbelow(True)
        ax.margins(x=0)
        for side in ("top", "right"):
            ax.spines[side].set_visible(False)
        ax.tick_params(labelsize=8.5)
        ax.yaxis.label.set_size(9)
    axes[-1].set_xlim(f0, f1)
    fps = clip.fps
    if bare:
        axes[-1].set_xlabel("time", fontsize=9)
    else:
        axes[-1].set_xlabel(f"frame ({fps:g} fps)", fontsize=9)
        top_ax = lane_ax if lane_ax is not None else ax0
        top = top_ax.secondary_xaxis("top", functions=(lambda f: f / fps, lambda s: s * fps))
        top.set_xlabel("seconds", fontsize=9)
        top.tick_params(labelsize=8.5)
    _legend(fig, ax0, names, present)
    if title is not None:
        head = title
    else:
        head = str(getattr(report, "source", "") or "") if report is not None else ""
    if bare:
        nk = len(_key_times(clip["curve"]))
        shown = f"curve · {nk} key{'s' if nk != 1 else ''}"
        sub = f"{shown} · t {f0:g}–{f1:g}"
    else:
        shown = f"{len(names)} of {total} channels" if total > len(names) else \
            f"{len(names)} channel{'s' if len(names) != 1 else ''}"
        sub = f"{shown} · frames {f0:g}–{f1:g}"
    if report is not None:
        nf = sum(1 for f in report.flags if f.channel in names)
        sub += f" · {nf} flag{'s' if nf != 1 else ''}"
    if total > len(names) and not channels:
        sub += " (choose with --channel)"
    fig.suptitle(f"{head}\n{sub}" if head else sub, fontsize=10.5, x=0.01, ha="left")
    if path is not None:
        save_plot(fig, path)
    return fig


def plot_curve(curve: Channel, path: str | Path | None = None, **kw: Any) -> Any:
    r"""Plot one curve (:func:`plot_clip` of a single curve).

    Parameters
    ----------
    curve : Curve, BSplineCurve or QuaternionCurve
        The curve.
    path : str or pathlib.Path, optional
        Also save the figure there.
    **kw
        Keywords of :func:`plot_clip`.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.

    Notes
    -----
    The curve is drawn from dense samples that include every key time and repetition boundary
    from both sides, so exact jumps (steps, dual values, cycle seams) are drawn as jumps, not ramps;
    keys are dots and Bézier handles their lines. Figures use matplotlib's Agg canvas: no display
    and no global ``pyplot`` state, so plotting is safe in threads and on servers.

    References
    ----------
    .. [1] Hunter, J. D., "Matplotlib: a 2D graphics environment", *Computing in Science &
       Engineering* 9(3), pp. 90-95, 2007.
    .. [2] Tufte, E. R., *The Visual Display of Quantitative Information*, Graphics Press, 1983
       (small multiples).

    Examples
    --------
    >>> from motioncurves import museum, plot
    >>> fig = plot.plot_curve(museum.cusp(), "cusp.png")
    >>> len(fig.axes)
    1
    """
    return plot_clip(curve, path, **kw)


def _key_times(ch: Any) -> np.ndarray:
    keys = getattr(ch, "keys", None)
    if keys is not None and len(keys) and hasattr(keys[0], "t"):
        return np.array([k.t for k in keys], dtype=float)
    pw = getattr(ch, "piecewise", None)
    if pw is not None:
        return np.asarray(pw.breaks, dtype=float)
    comp = getattr(ch, "curve", None)  # a quaternion component
    if comp is not None:
        return np.array([k.t for k in comp.keys], dtype=float)
    return np.zeros(0)


def _draw_keys(ax: Any, ch: Any, kt: np.ndarray, t0: float, t1: float, to_frame: float, color: str,
               norm: tuple[float, float] | None, handles: bool | None) -> None:
    from .curve import Curve

    inside = np.flatnonzero((kt >= t0) & (kt <= t1))
    if not len(inside) or len(inside) > MAX_KEY_MARKERS or not isinstance(ch, Curve):
        return
    c0, h0 = norm if norm is not None else (0.0, 1.0)
    kv = np.array([ch.keys[i].v for i in inside])
    if len(inside) <= 60:
        ax.plot(kt[inside] * to_frame, (kv - c0) / h0, "o", ms=4.2, mfc="white", mec=color, mew=1.3, zorder=5)
    else:  # dense keys: small dots that do not hide the curve
        ax.plot(kt[inside] * to_frame, (kv - c0) / h0, "o", ms=2.8, color=color, mew=0, zorder=5)
    draw = handles if handles is not None else len(inside) <= MAX_HANDLE_KEYS
    if not draw:
        return
    hin, hout = ch.handles
    keys = ch.keys
    xs, ys = [], []
    for i in inside:
        k = keys[i]
        uses_in = i > 0 and keys[i - 1].interp == "bezier"
        uses_out = i < len(keys) - 1 and k.interp == "bezier"
        px, py = k.t, k.v
        for use, hh, base in ((uses_in, hin[i], k.value_in), (uses_out, hout[i], k.v)):
            if not use:
                continue
            xs.append([px * to_frame, (px + hh[0]) * to_frame])
            ys.append([(base - c0) / h0, (base + hh[1] - c0) / h0])
        del py
    if not xs:
        return
    from matplotlib.collections import LineCollection

    segs = [list(zip(x, y, strict=True)) for x, y in zip(xs, ys, strict=True)]
    ax.add_collection(LineCollection(segs, colors=color, linewidths=0.8, alpha=0.55, zorder=4))
    ends = np.array([s[1] for s in segs])
    ax.plot(ends[:, 0], ends[:, 1], "o", ms=2.6, color=color, alpha=0.7, zorder=4)


def _union(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Merge overlapping (or touching) intervals."""
    out: list[list[float]] = []
    for a, b in sorted(spans):
        if out and a <= out[-1][1] + 1e-9:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return [(a, b) for a, b in out]


def _shade(axes: Sequence[Any], report: Any, names: Sequence[str], f0: float, f1: float,
           to_frame: float) -> list[str]:
    """Shade the report's flagged spans of the plotted channels (one artist per kind and panel);
    returns the kinds drawn."""
    if report is None:
        return []
    spans: dict[str, list[tuple[float, float]]] = {}
    for f in report.flags:
        if f.channel not in names:
            continue
        a, b = f.t0 * to_frame, f.t1 * to_frame
        if b < f0 or a > f1:
            continue
        if f.kind != "discontinuity" and b - a < 1:
            a, b = a - 0.5, b + 0.5
        spans.setdefault(f.kind, []).append((a, b))
    present = [k for k in FLAG_STYLE if k in spans]
    for kind in present:
        color = FLAG_STYLE[kind][0]
        for ax in axes:
            tr = ax.get_xaxis_transform()
            if kind == "discontinuity":
                xs = sorted({a for a, _ in spans[kind]})
                ax.vlines(xs, 0, 1, transform=tr, colors=color, linewidth=1.1, linestyles=(0, (4, 2)),
                          alpha=0.9, zorder=2)
            else:
                merged = _union(spans[kind])
                ax.broken_barh([(a, b - a) for a, b in merged], (0, 1), transform=tr, facecolors=color,
                               alpha=0.14, linewidth=0, zorder=1)
    return present


def _lanes(report: Any, names: Sequence[str], f0: float, f1: float,
           to_frame: float) -> list[tuple[str, list[tuple[str, float, float]]]]:
    """Per plotted channel with flags in view: (name, [(kind, first frame, last frame)])."""
    if report is None:
        return []
    out: dict[str, list[tuple[str, float, float]]] = {}
    for f in report.flags:
        if f.channel not in names:
            continue
        a, b = f.t0 * to_frame, f.t1 * to_frame
        if b < f0 or a > f1:
            continue
        out.setdefault(f.channel, []).append((f.kind, a, b))
    return [(n, out[n]) for n in names if n in out]


def _draw_lanes(ax: Any, lanes: Sequence[tuple[str, list[tuple[str, float, float]]]], names: Sequence[str],
                f0: float, f1: float) -> None:
    """A timeline strip: one row per flagged channel, its flags as bars coloured by kind."""
    n = len(lanes)
    for row, (_name, items) in enumerate(lanes):
        y = n - 1 - row
        by_kind: dict[str, list[tuple[float, float]]] = {}
        for kind, a, b in items:
            if kind != "discontinuity" and b - a < 1:
                a, b = a - 0.5, b + 0.5
            by_kind.setdefault(kind, []).append((a, b))
        for kind, spans in by_kind.items():
            color = FLAG_STYLE.get(kind, ("#999999", kind))[0]
            if kind == "discontinuity":
                ax.vlines(sorted({a for a, _ in spans}), y - 0.38, y + 0.38, colors=color, linewidth=2.0)
            else:
                ax.broken_barh([(a, b - a) for a, b in _union(spans)], (y - 0.3, 0.6), facecolors=color,
                               alpha=0.85, linewidth=0)
    ax.set_ylim(-0.6, n - 0.4)
    ax.set_yticks(range(n))
    ax.set_yticklabels([name for name, _ in reversed(lanes)], fontsize=8)
    for lab, (name, _) in zip(ax.get_yticklabels(), list(reversed(lanes)), strict=True):
        lab.set_color(PALETTE[list(names).index(name) % len(PALETTE)])
    ax.tick_params(axis="y", length=0)
    ax.set_xlim(f0, f1)
    for side in ("left", "right", "top"):
        ax.spines[side].set_visible(False)
    ax.grid(True, axis="x", color="#eeeeee", lw=0.6)
    ax.set_axisbelow(True)
    ax.tick_params(axis="x", labelbottom=False, length=0)


def _legend(fig: Any, ax: Any, names: Sequence[str], kinds: Sequence[str]) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    hs: list[Any] = [Line2D([], [], color=PALETTE[j % len(PALETTE)], lw=1.8) for j in range(len(names))]
    labels = list(names)
    hs.append(Line2D([], [], ls="", marker="o", ms=4.2, mfc="white", mec="#444444"))
    labels.append("keys")
    for k in kinds:
        color, text = FLAG_STYLE.get(k, ("#999999", k))
        if k == "discontinuity":
            hs.append(Line2D([], [], color=color, ls=(0, (4, 2)), lw=1.1))
        else:
            hs.append(Patch(color=color, alpha=0.35, lw=0))
        labels.append(text)
    ncol = 1 if len(labels) <= 10 else 2
    ax.legend(hs, labels, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8.5,
              ncol=ncol, borderaxespad=0.0, handlelength=1.8)


def plot_gallery(curves: Mapping[str, Channel], path: str | Path | None = None, *, columns: int = 3,
                 margin: float = 0.35,
                 samples: int = 1200, panel: tuple[float, float] = (3.6, 2.2), dpi: float = 110.0,
                 title: str | None = None) -> Any:
    r"""Small multiples: one panel per curve, each over its own keys.

    Parameters
    ----------
    curves : mapping of str to channel
        Names to curves (a clip's ``channels``, the museum's exhibits built).
    path : str or pathlib.Path, optional
        Also save the figure there.
    columns : int, default 3
        Panels per row.
    margin : float, default 0.35
        The span drawn either side of each curve's keys, as a fraction of it (extrapolation shows).
    samples : int, default 1200
        Samples per panel (plus every key time and boundary, from both sides).
    panel : (float, float), default (3.6, 2.2)
        One panel's size, inches.
    dpi : float, default 110.0
        The resolution.
    title : str, optional
        The figure's title.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.

    Raises
    ------
    ValueError
        For nothing to plot.

    Notes
    -----
    The curve is drawn from dense samples that include every key time and repetition boundary
    from both sides, so exact jumps (steps, dual values, cycle seams) are drawn as jumps, not ramps;
    keys are dots and Bézier handles their lines. Figures use matplotlib's Agg canvas: no display
    and no global ``pyplot`` state, so plotting is safe in threads and on servers.

    References
    ----------
    .. [1] Hunter, J. D., "Matplotlib: a 2D graphics environment", *Computing in Science &
       Engineering* 9(3), pp. 90-95, 2007.
    .. [2] Tufte, E. R., *The Visual Display of Quantitative Information*, Graphics Press, 1983
       (small multiples).

    Examples
    --------
    >>> from motioncurves import museum, plot
    >>> fig = plot.plot_gallery({name: make() for name, make in museum.exhibits().items()})
    >>> len(fig.axes) >= 16
    True
    """
    items = list(curves.items())
    if not items:
        raise ValueError("nothing to plot")
    cols = max(1, min(columns, len(items)))
    rows = -(-len(items) // cols)
    fig = _figure(panel[0] * cols, panel[1] * rows + (0.4 if title else 0.0), dpi)
    axes = fig.subplots(rows, cols, squeeze=False)
    for k, (name, ch) in enumerate(items):
        ax = axes[k // cols][k % cols]
        kt = _key_times(ch)
        lo, hi = (float(kt[0]), float(kt[-1])) if len(kt) else (0.0, 1.0)
        span = hi - lo if hi > lo else 1.0
        t0, t1 = lo - margin * span, hi + margin * span
        marks = np.concatenate([kt, lo + span * np.arange(-2, 3)])
        eps = 1e-9 * max(span, abs(lo), abs(hi), 1.0)
        t = np.unique(np.concatenate([np.linspace(t0, t1, samples), marks - eps, marks + eps]))
        t = t[(t >= t0) & (t <= t1)]
        color = GALLERY_PALETTE[k % len(GALLERY_PALETTE)]
        v = np.asarray(ch(t), dtype=float)
        ax.plot(t, v, color=color, lw=1.5)
        ax.axvspan(lo, hi, color="#888888", alpha=0.08, lw=0)  # the keyed range
        _draw_keys(ax, ch, kt, t0, t1, 1.0, color, None, None)
        ax.set_xlim(t0, t1)
        ax.set_title(name, fontsize=9, loc="left")
        ax.tick_params(labelsize=7)
        ax.grid(True, lw=0.4, alpha=0.5)
    for k in range(len(items), rows * cols):
        axes[k // cols][k % cols].set_visible(False)
    if title:
        fig.suptitle(title, fontsize=11, x=0.01, ha="left")
    if path is not None:
        save_plot(fig, path)
    return fig


def save_plot(fig: Any, path: str | Path) -> None:
    r"""Write a figure to a file, atomically.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or pathlib.Path
        The file: ``.png``, ``.svg`` or ``.pdf``.

    Raises
    ------
    ValueError
        For another extension.

    Notes
    -----
    Written to a temporary file beside the target and renamed over it, so a failed save leaves the
    existing file as it was.

    References
    ----------
    .. [1] Hunter, J. D., "Matplotlib: a 2D graphics environment", *Computing in Science &
       Engineering* 9(3), pp. 90-95, 2007.
    .. [2] Tufte, E. R., *The Visual Display of Quantitative Information*, Graphics Press, 1983
       (small multiples).

    Examples
    --------
    >>> from motioncurves import museum, plot
    >>> plot.save_plot(plot.plot_curve(museum.cusp()), "cusp.svg")
    >>> open("cusp.svg").read(5)
    '<?xml'
    """
    from .format import write_atomic

    p = Path(path)
    fmt = p.suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise ValueError(f"cannot tell the plot format from {p.name!r}: use .png, .svg or .pdf")
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=fig.dpi if fmt == "png" else None,
                metadata={"Software": "motioncurves"} if fmt == "png" else None)
    write_atomic(p, buf.getvalue())


def _png(fig: Any) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=fig.dpi)
    return buf.getvalue()


def curve_png(curve: Channel, **kw: Any) -> bytes:
    r"""The PNG bytes of a curve's plot, for a notebook's ``_repr_png_``.

    Parameters
    ----------
    curve : Curve, BSplineCurve or QuaternionCurve
        The curve.
    **kw
        Keywords of :func:`plot_clip`.

    Returns
    -------
    bytes
        A PNG image.

    Notes
    -----
    Jupyter shows a :class:`~motioncurves.curve.Curve` as this picture.

    References
    ----------
    .. [1] Hunter, J. D., "Matplotlib: a 2D graphics environment", *Computing in Science &
       Engineering* 9(3), pp. 90-95, 2007.
    .. [2] Tufte, E. R., *The Visual Display of Quantitative Information*, Graphics Press, 1983
       (small multiples).

    Examples
    --------
    >>> from motioncurves import museum, plot
    >>> plot.curve_png(museum.cusp())[:4]
    b'\x89PNG'
    """
    kw.setdefault("width", 8.0)
    kw.setdefault("dpi", 96.0)
    return _png(plot_clip(curve, **kw))


def clip_png(clip: Clip, **kw: Any) -> bytes:
    r"""The PNG bytes of a clip's plot, for a notebook's ``_repr_png_``.

    Parameters
    ----------
    clip : Clip
        The clip.
    **kw
        Keywords of :func:`plot_clip`.

    Returns
    -------
    bytes
        A PNG image.

    Notes
    -----
    Jupyter shows a :class:`~motioncurves.clip.Clip` as this picture.

    References
    ----------
    .. [1] Hunter, J. D., "Matplotlib: a 2D graphics environment", *Computing in Science &
       Engineering* 9(3), pp. 90-95, 2007.
    .. [2] Tufte, E. R., *The Visual Display of Quantitative Information*, Graphics Press, 1983
       (small multiples).

    Examples
    --------
    >>> from motioncurves import museum, plot
    >>> plot.clip_png(museum.clip())[:4]
    b'\x89PNG'
    """
    kw.setdefault("width", 9.0)
    kw.setdefault("dpi", 96.0)
    return _png(plot_clip(clip, **kw))

