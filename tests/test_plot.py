"""Plots: files are written (PNG, SVG, PDF), show what they should, and notebooks get PNG bytes."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import Clip, Curve, Key
from motioncurves import plot as P
from motioncurves.report import motion_report


def demo_clip() -> Clip:
    t = np.arange(0, 145, 12.0)
    keys = [Key(float(a), float(10 * np.sin(a / 20)), tangent="auto_clamped") for a in t]
    c = Curve(keys, unit="cm")
    hin, hout = c.handles
    keys[5] = keys[5].replace(tangent=("free", "free"), in_handle=tuple(hin[5]),
                              out_handle=(float(hout[5][0]), float(hout[5][1]) + 2.0))
    arm = Curve([Key(0, 0, interp="constant"), Key(30, 4, interp="linear"), Key(50, 6, tangent="auto"),
                 Key(80, 6, tangent="auto"), Key(110, 1, tangent="auto"), Key(144, 2)], unit="cm")
    return Clip({"arm.tx": Curve(keys, unit="cm"), "arm.ty": arm}, fps=24)


@pytest.mark.parametrize("ext,magic", [(".png", b"\x89PNG"), (".svg", b"<?xml"), (".pdf", b"%PDF")])
def test_plot_files_are_written(tmp_path: Path, ext: str, magic: bytes) -> None:
    clip = demo_clip()
    out = tmp_path / f"plot{ext}"
    fig = P.plot_clip(clip, out, derivatives=(1, 2, 3), report=motion_report(clip, source="demo.json"))
    data = out.read_bytes()
    assert data.startswith(magic) and len(data) > 5000
    # a lane strip for the flags, the values and three derivative panels
    labels = [ax.get_ylabel() for ax in fig.axes]
    assert any("value (cm)" in s for s in labels)
    for word in ("velocity\n(cm/s)", "acceleration", "jerk"):
        assert any(word in s for s in labels), labels
    assert not list(tmp_path.glob(".*.tmp"))  # written atomically, nothing left behind


def test_plot_shows_keys_handles_legend_and_flags(tmp_path: Path) -> None:
    clip = demo_clip()
    rep = motion_report(clip)
    fig = P.plot_clip(clip, report=rep, derivatives=(1,))
    values_ax = next(ax for ax in fig.axes if ax.get_ylabel().startswith("value"))
    legend = values_ax.get_legend()
    texts = [t.get_text() for t in legend.get_texts()]
    assert "arm.tx" in texts and "arm.ty" in texts and "keys" in texts and "discontinuity" in texts
    markers = [ln for ln in values_ax.get_lines() if ln.get_marker() == "o" and ln.get_linestyle() == "None"]
    xs = np.concatenate([ln.get_xdata() for ln in markers])
    for t in clip["arm.tx"].times:
        assert np.any(np.isclose(xs, t)), f"no key marker at frame {t}"
    assert values_ax.collections, "handles are drawn"
    lanes = fig.axes[0]
    top_down = [t.get_text() for t in lanes.get_yticklabels()][::-1]  # ticks run bottom-up
    assert top_down == [n for n in ("arm.tx", "arm.ty") if rep.flags_for(n)]
    assert "frame (24 fps)" in fig.axes[-1].get_xlabel() or any("frame (24 fps)" in ax.get_xlabel()
                                                                for ax in fig.axes)


def test_notebook_pngs_are_images() -> None:
    from matplotlib.image import imread

    clip = demo_clip()
    for data in (P.curve_png(clip["arm.ty"]), P.clip_png(clip)):
        assert data.startswith(b"\x89PNG")
        img = imread(io.BytesIO(data))
        assert img.shape[0] > 200 and img.shape[1] > 400
        assert float(np.std(img[..., :3])) > 0.05  # not blank


def test_plot_selection_window_and_errors(tmp_path: Path) -> None:
    chans = {f"c{i}": Curve([Key(0, 0), Key(10, float(i))]) for i in range(12)}
    clip = Clip(chans, fps=30)
    fig = P.plot_clip(clip, frames=(2, 8))
    assert "6 of 12 channels" in fig._suptitle.get_text()
    assert fig.axes[-1].get_xlim() == (2.0, 8.0)
    fig = P.plot_clip(clip, channels=["c3", "c7"], normalize=False)
    values_ax = next(ax for ax in fig.axes if ax.get_ylabel().startswith("value"))
    assert [t.get_text() for t in values_ax.get_legend().get_texts()][:2] == ["c3", "c7"]
    with pytest.raises(ValueError, match="png"):
        P.save_plot(fig, tmp_path / "x.jpg")
    with pytest.raises(ValueError, match="derivative"):
        P.plot_clip(clip, derivatives=(4,))
    with pytest.raises(KeyError):
        P.plot_clip(clip, channels=["nope"])


def test_normalised_when_scales_differ() -> None:
    clip = Clip({"big": Curve([Key(0, 0), Key(10, 500)]), "small": Curve([Key(0, 0), Key(10, 1)])}, fps=24)
    fig = P.plot_clip(clip)
    assert any("normalised" in ax.get_ylabel() for ax in fig.axes)


def test_gallery_gives_each_channel_its_own_panel(tmp_path: Path) -> None:
    """Channels far apart in time (frame 0 and frame 10^7) each get a panel over their own keys; a
    rotation's components and a B-spline plot too; ``plot --gallery`` writes it."""
    from motioncurves import museum
    from motioncurves.cli import main
    from motioncurves.plot import plot_gallery

    rot = mc.QuaternionCurve((mc.QuaternionKey(0, (0.0, 0.0, 0.0, 1.0)),
                              mc.QuaternionKey(10, (0.0, 0.0, 0.7071067811865476, 0.7071067811865476))))
    clip = mc.Clip({"a.tx": museum.get("cusp"), "far.tx": museum.get("huge_times"),
                    "spline.ty": museum.get("quintic_bspline"), "arm.rot": rot}, fps=24)
    fig = plot_gallery({n: clip[n] for n in clip.names}, tmp_path / "g.png", columns=2)
    panels = [ax for ax in fig.axes if ax.get_visible()]
    assert [ax.get_title(loc="left") for ax in panels] == list(clip.names)
    lo, hi = panels[1].get_xlim()  # the far channel's panel is over its own keys
    assert 1e7 - 48 < lo < 1e7 and 1e7 + 48 < hi < 1e7 + 100
    assert (tmp_path / "g.png").read_bytes()[:4] == b"\x89PNG"
    mc.save(clip, tmp_path / "c.json")
    assert main(["plot", str(tmp_path / "c.json"), "-o", str(tmp_path / "cli.svg"), "--gallery"]) == 0
    assert (tmp_path / "cli.svg").read_text().lstrip().startswith("<?xml")
