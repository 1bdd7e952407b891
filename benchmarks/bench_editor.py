"""Curve editor benchmark: how fast a big clip opens and how smoothly a key drag redraws.

Drives the real thing: ``motioncurves edit FILE --no-browser`` as a subprocess (the command a user
runs), headless Chromium through Playwright on the printed URL, and a mouse drag of a key.

    python -m benchmarks.bench_editor [--channels 100] [--keys 1000] [--drag-seconds 3] [--json]

Reports

* open time: from starting the command to the first complete frame of the editor with every
  channel drawn, split into the server's start-up (until the URL is printed) and the page (until
  the first frame); the browser's own launch is excluded (it is already running for a user);
* drag: frames redrawn per second while a key of a 1,000-key channel is dragged (the page redraws
  on every animation frame that has a change), the time one redraw takes, and the server's
  preview round trip (recomputing the channel, automatic tangents included).

Needs Playwright and /usr/bin/chromium (``apt-get install chromium``); nothing leaves 127.0.0.1.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]


def make_clip(path: Path, channels: int, keys: int, seed: int = 7) -> None:
    """A clip of ``channels`` x ``keys`` keys (Blender's default auto-clamped Bézier keys on a
    smooth motion with some noise), grouped ten channels per object."""
    rng = random.Random(seed)
    chans: dict[str, Any] = {}
    for c in range(channels):
        ph, fr, amp = rng.uniform(0, 6.3), rng.uniform(0.004, 0.04), rng.uniform(0.5, 10)
        ks = [{"t": i * 2, "v": round(amp * math.sin(ph + fr * i * 2) + 0.2 * rng.uniform(-1, 1), 5)}
              for i in range(keys)]
        chans[f"object{c // 10:02d}.channel{c % 10}"] = {"keys": ks}
    path.write_text(json.dumps({"motioncurves": 1, "fps": 24, "channels": chans}))


def _wait(page: Any, expr: str, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while not page.evaluate(expr):
        if time.monotonic() > deadline:
            raise RuntimeError(f"timed out waiting for {expr}")
        time.sleep(0.005)


def run(channels: int = 100, keys: int = 1000, drag_seconds: float = 3.0) -> dict[str, Any]:
    from playwright.sync_api import sync_playwright

    if not os.path.exists(CHROMIUM):
        raise SystemExit(f"needs Chromium at {CHROMIUM} (apt-get install chromium)")
    tmp = Path(tempfile.mkdtemp(prefix="mc-bench-editor-"))
    clip = tmp / "big.json"
    make_clip(clip, channels, keys)
    env = dict(os.environ)
    src = Path(__file__).resolve().parents[1] / "src"
    if src.is_dir():
        env["PYTHONPATH"] = str(src) + os.pathsep + env.get("PYTHONPATH", "")
    out: dict[str, Any] = {"channels": channels, "keys_per_channel": keys, "file_bytes": clip.stat().st_size}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        page = browser.new_page(viewport={"width": 1600, "height": 900})
        t0 = time.perf_counter()
        proc = subprocess.Popen([sys.executable, "-m", "motioncurves", "edit", str(clip), "--no-browser"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        try:
            assert proc.stdout is not None
            url = proc.stdout.readline().strip()
            if not url.startswith("http://127.0.0.1:"):
                raise SystemExit(f"the editor did not start: {url!r} {proc.stderr.read() if proc.stderr else ''}")
            t_url = time.perf_counter()
            page.goto(url)
            _wait(page, "() => !!(window.mcEditor && window.mcEditor.ready)")
            t_ready = time.perf_counter()
            out["open_s"] = t_ready - t0
            out["server_start_s"] = t_url - t0
            out["page_s"] = t_ready - t_url
            out["drawn_channels"] = len(page.evaluate("() => window.mcEditor.channels()"))

            # a key in the middle of the middle channel, zoomed so the neighbourhood is visible
            name = f"object{channels // 20:02d}.channel{(channels // 2) % 10}"
            mid = keys // 2
            page.evaluate("([n, i]) => { const a = window.mcEditor.app; a.selectKey(n, i, 'set'); }", [name, mid])
            page.evaluate("() => window.mcEditor.idle()")
            out["frame_all"] = _drag(page, name, mid, drag_seconds)
            page.keyboard.press("Home")
            # zoomed in on the key (the usual editing view): fewer segments on screen
            page.keyboard.press("f")
            page.evaluate("() => { const v = window.mcEditor.app.view; v.zoomAt(v.w / 2, v.h / 2, 0.05, 0.5); "
                          "window.mcEditor.app.touch(); }")
            page.evaluate("() => window.mcEditor.idle()")
            out["zoomed"] = _drag(page, name, mid, drag_seconds)
        finally:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
            browser.close()
    return out


_PUMP = """async ([x0, y0, seconds]) => {
  // pointer moves at every animation frame, as a mouse held down and moving delivers them
  const c = document.getElementById("canvas");
  return await new Promise((resolve) => {
    const t0 = performance.now();
    let k = 0;
    const step = () => {
      const t = (performance.now() - t0) / 1000;
      if (t > seconds) { resolve(k); return; }
      k++;
      const x = x0 + 40 * Math.sin(t * 5), y = y0 - 60 * Math.sin(t * 3.3);
      c.dispatchEvent(new PointerEvent("pointermove", { clientX: x, clientY: y, pointerId: 1, bubbles: true,
                                                        buttons: 1, isPrimary: true, pointerType: "mouse" }));
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  });
}"""


def _drag(page: Any, name: str, i: int, seconds: float) -> dict[str, Any]:
    """Press the mouse on key ``i`` of ``name``, move it for ``seconds`` (a pointer move per
    animation frame, from inside the page: Playwright's own mouse moves wait a frame or more
    each), release it; the figures come from the page's own frame log."""
    pos = page.evaluate("([n, i]) => window.mcEditor.keyPos(n, i)", [name, i])
    x, y = round(pos["x"]), round(pos["y"])
    page.mouse.move(x, y)
    page.mouse.down()
    page.evaluate("() => window.mcEditor.resetStats()")
    t0 = time.perf_counter()
    moves = page.evaluate(_PUMP, [x, y, seconds])
    elapsed = time.perf_counter() - t0
    stats = page.evaluate("() => window.mcEditor.stats()")
    page.mouse.up()
    page.evaluate("() => window.mcEditor.idle()")
    page.keyboard.press("Control+z")
    page.evaluate("() => window.mcEditor.idle()")
    frames = stats["frameTimes"]
    draw = sorted(f["ms"] for f in frames)
    ts = [f["ts"] for f in frames]
    span = (ts[-1] - ts[0]) / 1000 if len(ts) > 1 else elapsed
    gaps = sorted(b - a for a, b in zip(ts, ts[1:], strict=False))
    prev = stats["previewMs"]
    return {
        "pointer_moves": moves, "seconds": elapsed, "frames": len(frames),
        "fps": (len(frames) - 1) / span if len(frames) > 1 else 0.0,
        "frame_interval_ms_p95": gaps[int(0.95 * (len(gaps) - 1))] if gaps else None,
        "draw_ms_median": statistics.median(draw) if draw else None,
        "draw_ms_p95": draw[int(0.95 * (len(draw) - 1))] if draw else None,
        "previews": stats["previews"],
        "preview_ms_median": statistics.median(prev) if prev else None,
        "previews_per_s": stats["previews"] / elapsed,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_editor", description=__doc__.split("\n")[0])
    ap.add_argument("--channels", type=int, default=100)
    ap.add_argument("--keys", type=int, default=1000)
    ap.add_argument("--drag-seconds", type=float, default=3.0)
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    a = ap.parse_args(argv)
    r = run(a.channels, a.keys, a.drag_seconds)
    if a.json:
        print(json.dumps(r, indent=1))
        return 0
    print(f"curve editor, {r['channels']} channels x {r['keys_per_channel']} keys "
          f"({r['file_bytes'] / 1e6:.1f} MB file), headless Chromium")
    print(f"  open: {r['open_s']:.2f} s from the command to the first frame "
          f"(server start-up {r['server_start_s']:.2f} s, page {r['page_s']:.2f} s; "
          f"{r['drawn_channels']} channels drawn)")
    for label in ("frame_all", "zoomed"):
        d = r[label]
        view = "whole clip in view" if label == "frame_all" else "zoomed on the key"
        print(f"  drag ({view}): {d['fps']:.1f} frames/s redrawn (p95 frame interval "
              f"{d['frame_interval_ms_p95']:.0f} ms), draw {d['draw_ms_median']:.1f} ms median "
              f"({d['draw_ms_p95']:.1f} ms p95); server previews {d['previews_per_s']:.1f}/s, "
              f"round trip {d['preview_ms_median']:.0f} ms median")
    return 0


if __name__ == "__main__":
    sys.exit(main())
