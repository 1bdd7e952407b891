"""The graph's rasterised layer (static/js/raster.js) in real Chromium: a view panned by whole
device pixels moves the picture and draws only what came into view, and the result is the picture
a fresh drawing makes; the layer draws the curves where the canvas's own strokes put them.

The clip has every kind of extrapolation (cycles counted and not, with a line beyond, oscillate,
offset cycles, linear, constant), dual-valued and held keys, and a dense channel (more keys
than pixels).
"""

from __future__ import annotations

import base64
import json
import os
import random
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from editor_support import Editor

# the layer (raster), then the same view drawn afresh: the two pictures as device-pixel arrays
_PAN_THEN_FRESH = """([dx, dy, edge]) => {
  const app = window.mcEditor.app, r = app.renderer, d = r.dpr;
  const phases = r.layerPhases;
  app.view.pan(dx / d, dy / d);
  r.draw();
  const moved = r.layerPhases === phases;  // a full drawing records its phases
  const kept = r.raster.u32.slice();
  r.layerKey = ""; r.at = null; r.draw();
  const fresh = r.raster.u32, W = r.raster.w, bad = [];
  for (let i = 0; i < kept.length; i++) {
    if (kept[i] === fresh[i]) continue;
    const x = i % W;
    if (x < edge || x >= W - edge) continue;
    const a = kept[i], b = fresh[i];
    const m = Math.max(Math.abs((a & 255) - (b & 255)), Math.abs(((a >> 8) & 255) - ((b >> 8) & 255)),
      Math.abs(((a >> 16) & 255) - ((b >> 16) & 255)));
    if (m > 2) bad.push([x, (i / W) | 0, m]);
  }
  return [moved, bad.length, bad.slice(0, 5)];
}"""

# each picture's contrast to the plot's colour (the largest difference of a channel), per pixel
_RASTER_AND_NATIVE = """() => {
  const r = window.mcEditor.app.renderer;
  r.layerKey = ""; r.at = null; r.draw();
  const ras = r.raster.u32.slice();
  r.drawLayerNative();
  const nat = new Uint32Array(r.lctx.getImageData(0, 0, r.layer.width, r.layer.height).data.buffer);
  r.layerKey = ""; r.draw();
  const contrast = (u) => {
    const out = new Uint8Array(u.length);
    for (let i = 0; i < u.length; i++) {
      const p = u[i];
      out[i] = Math.max(Math.abs((p & 255) - 0x1e), Math.abs(((p >> 8) & 255) - 0x1f),
        Math.abs(((p >> 16) & 255) - 0x23));
    }
    let s = "";
    for (let i = 0; i < out.length; i += 8192) s += String.fromCharCode.apply(null, out.subarray(i, i + 8192));
    return btoa(s);
  };
  return [r.raster.w, r.raster.h, contrast(ras), contrast(nat)];
}"""


def _plane(w: int, h: int, b64: str) -> np.ndarray:
    return np.frombuffer(base64.b64decode(b64), np.uint8).reshape(h, w).astype(int)


def _clip(path: Path) -> None:
    rng = random.Random(5)
    wave = [{"t": t, "v": v} for t, v in [(0, 0.0), (6, 2.0), (11, -1.0), (18, 1.5)]]
    chans: dict[str, Any] = {
        "cyc.ty": {"keys": wave, "pre": {"mode": "cycle"}, "post": {"mode": "cycle"}},
        "osc.ty": {"keys": [{"t": 0, "v": 1.0, "v_in": -1.0}, {"t": 9, "v": 3.0, "interp": "constant"},
                            {"t": 14, "v": 0.5}],
                   "pre": {"mode": "oscillate", "count": 2, "beyond": "linear"},
                   "post": {"mode": "oscillate", "count": 3, "beyond": "linear"}},
        "off.ty": {"keys": wave, "pre": {"mode": "cycle_offset", "count": 2}, "post": {"mode": "cycle_offset"}},
        "lin.ty": {"keys": [{"t": 2, "v": -2.0}, {"t": 12, "v": 0.0}, {"t": 16, "v": -0.5}],
                   "pre": {"mode": "linear"}, "post": {"mode": "linear"}},
        "const.ty": {"keys": [{"t": 3, "v": 1.0, "interp": "constant"}, {"t": 10, "v": 2.5}]},
        "dense.ty": {"keys": [{"t": i * 0.05, "v": round(rng.uniform(-2.5, 2.5), 4)} for i in range(800)]},
    }
    path.write_text(json.dumps({"motioncurves": 1, "fps": 24, "channels": chans}))


@pytest.fixture
def raster_editor(browser: Any, tmp_path: Path) -> Any:
    _clip(tmp_path / "raster.json")
    opened: list[Editor] = []

    def open_(dpr: float) -> Editor:
        ed = Editor(browser, tmp_path / "raster.json", dpr)
        opened.append(ed)
        return ed

    yield open_
    errors = [e for ed in opened for e in ed.errors]
    for ed in opened:
        ed.close()
    assert not errors, errors


@pytest.mark.parametrize("dpr", [1.0, 2.0])
def test_a_panned_layer_is_the_fresh_drawing(raster_editor: Any, dpr: float) -> None:
    ed = raster_editor(dpr)
    # the extrapolations in view on both sides, and the view's top band (report strip, grid rows)
    ed.set_view(-40.0, 4.0, 4.0, 60.0)
    ed.idle()
    rng = random.Random(11)
    steps = [(rng.randint(-60, 60), 0) for _ in range(3)] + [(0, rng.randint(-40, 40)) for _ in range(3)]
    steps += [(rng.randint(-90, 90), rng.randint(-50, 50)) for _ in range(4)] + [(1, 1), (-1, 0), (0, -1)]
    moved = 0
    # the outermost columns differ by design: a fresh drawing's last columns lack the stroke of the
    # curve beyond the edge, which the moved picture has
    edge = int(np.ceil(3 * dpr))

    def pan(dx: float, dy: float) -> None:
        nonlocal moved
        was_moved, n_bad, first = ed.js(_PAN_THEN_FRESH, [dx, dy, edge])
        assert was_moved == (dx == int(dx)), (dx, dy, "a pan by whole pixels moves the picture")
        moved += was_moved
        assert n_bad == 0, (dx, dy, n_bad, first)

    for dx, dy in steps:
        pan(dx, dy)
    # most channels' keyed range out of view by a pan of a fraction of a pixel (drawn afresh), and
    # back by whole pixels (moved), then up: what was kept of a curve before it left the view must
    # not show
    ed.set_view(-40.0, 4.0, 4.0, 60.0)
    ed.idle()
    far = int(250 * dpr)
    pan(-far - 0.5, 0)
    pan(far, 0)
    pan(0, -int(130 * dpr))  # the curves up into the band under the ruler (drawn again)
    assert moved == len(steps) + 2


@pytest.mark.parametrize("dpr", [1.0, 2.0])
def test_the_layer_draws_the_curves_where_the_canvas_strokes_them(raster_editor: Any, dpr: float) -> None:
    ed = raster_editor(dpr)
    ed.set_view(-40.0, 4.0, 4.0, 60.0)
    ed.idle()
    w, h, ras, nat = ed.js(_RASTER_AND_NATIVE)
    contrast_a, contrast_b = _plane(w, h, ras), _plane(w, h, nat)
    # ink: clearly off the plot's colour; faint: a little (the grid is 15-35 off, a curve 40-150)
    ink_a, ink_b = contrast_a > 60, contrast_b > 60
    faint_a, faint_b = contrast_a > 30, contrast_b > 30
    assert ink_b.sum() > 2000 * dpr, "the view shows the curves"

    def grown(m: np.ndarray, r: int) -> np.ndarray:
        out = m.copy()
        for dy in range(-r, r + 1):
            for dx in range(-r, r + 1):
                out |= np.roll(np.roll(m, dy, 0), dx, 1)
        return out

    r = int(np.ceil(2 * dpr))
    # every inked pixel of each lies within two pixels of (fainter) ink of the other (a curve drawn
    # elsewhere, a missing one or a stray line would not)
    if os.environ.get("MC_RASTER_DUMP"):
        np.save(os.environ["MC_RASTER_DUMP"] + f"-{dpr}.npy", np.stack([contrast_a, contrast_b]))
    lost, stray = (ink_b & ~grown(faint_a, r)).sum(), (ink_a & ~grown(faint_b, r)).sum()
    assert lost <= 0.002 * ink_b.sum(), (lost, ink_b.sum())
    assert stray <= 0.002 * ink_a.sum(), (stray, ink_a.sum())


# wheel steps at every animation frame (the page draws each), the picture shown at the end of the
# gesture, then the picture once the gesture has settled (the layer traced afresh): which full
# drawings happened, and how well the two pictures' ink (curves, keys) coincide
_ZOOM_GESTURE = """async ([steps, delta, radius]) => {
  const app = window.mcEditor.app, r = app.renderer, c = document.getElementById("canvas");
  const frame = () => new Promise((res) => requestAnimationFrame(() => res()));
  const box = c.getBoundingClientRect();
  const phases = r.layerPhases;
  app.zoomSettleMs = 1500;  // (a loaded machine's slow frame must not settle the gesture here)
  for (let k = 0; k < steps; k++) {
    c.dispatchEvent(new WheelEvent("wheel", { clientX: box.left + box.width * 0.55,
      clientY: box.top + box.height * 0.45, deltaY: delta, bubbles: true, cancelable: true }));
    await frame();
  }
  const traced = r.layerPhases !== phases, transient = r.transient;
  const W = r.canvas.width, H = r.canvas.height;
  const during = r.ctx.getImageData(0, 0, W, H).data;
  await new Promise((res) => setTimeout(res, 1700));
  await frame(); await frame();
  const settled = !r.transient && r.layerPhases !== phases;
  const after = r.ctx.getImageData(0, 0, W, H).data;
  // ink: pixels far from the plot's colour
  const ink = (d) => { const o = new Uint8Array(W * H);
    for (let i = 0; i < W * H; i++) {
      o[i] = Math.max(Math.abs(d[4 * i] - 0x1e), Math.abs(d[4 * i + 1] - 0x1f), Math.abs(d[4 * i + 2] - 0x23)) > 60;
    }
    return o; };
  const a = ink(during), b = ink(after);
  // the share of one picture's ink within `radius` device px of the other's
  const near = (p, q) => { let n = 0, hit = 0;
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      if (!p[y * W + x]) continue;
      n++;
      search: for (let yy = Math.max(0, y - radius); yy <= Math.min(H - 1, y + radius); yy++)
        for (let xx = Math.max(0, x - radius); xx <= Math.min(W - 1, x + radius); xx++) {
          if (q[yy * W + xx]) { hit++; break search; }
        }
    }
    return [n, n ? hit / n : 0]; };
  return { traced, transient, settled, during: near(a, b), after: near(b, a) };
}"""


@pytest.mark.parametrize("dpr", [1.0, 2.0])
def test_a_zoom_gesture_scales_the_picture_then_traces_it_afresh(raster_editor: Any, dpr: float) -> None:
    """While the wheel turns, the graph shows its last full picture scaled to the new view (no
    curve is traced): its curves and keys lie where a fresh drawing puts them, within the blur of
    the scaling; once the gesture settles the layer is traced afresh. A gesture that scales the
    picture too far traces the layer afresh while it goes on."""
    ed = raster_editor(dpr)
    ed.set_view(-40.0, 4.0, 4.0, 60.0)
    ed.idle()
    radius = int(np.ceil(2 * dpr)) + 2
    got = ed.js(_ZOOM_GESTURE, [8, -60, radius])  # 8 steps of 1.094: 2.05 times
    assert got["transient"] and not got["traced"], got
    assert got["settled"], got
    assert got["during"][0] > 2000 * dpr and got["during"][1] > 0.97, got
    assert got["after"][1] > 0.9, got  # (the scaled picture's thicker lines cover the fresh ones)
    got = ed.js(_ZOOM_GESTURE, [12, -60, radius])  # 2.94 times: beyond what is shown scaled
    assert got["traced"] and got["settled"], got
    got = ed.js(_ZOOM_GESTURE, [6, 60, radius])  # out: 0.58 times
    assert got["traced"] and got["settled"], got
    assert not ed.errors, ed.errors


def test_idle_waits_for_the_report_that_redraws_the_layer(raster_editor: Any) -> None:
    """The motion report arrives after the first frame (and after each edit, debounced) and redraws
    the layer when it comes: the page is idle only once it has come, else a test of the picture
    taken before it arrives sees the picture change under it (a pan by whole pixels drawn afresh:
    this module's flake under load)."""
    ed = raster_editor(1.0)
    assert ed.js("() => window.mcEditor.app.report !== undefined"), "opened and idle: the report is in"
    got = ed.js("""async () => {
      const app = window.mcEditor.app, v = app.layerVersion;
      app.report = undefined;
      app.refreshReportSoon();  // as after an edit
      await app.idle();
      return [app.report !== undefined, app.layerVersion > v, !app._raf];
    }""")
    assert got == [True, True, True], got
