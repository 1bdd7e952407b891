"""3-D preview benchmark: playback frame rate with the 3-D view on, beside the same run without it.

    python -m benchmarks.bench_preview [--objects 10] [--keys 1000] [--seconds 4] [--dpr 1] [--json]

The clip has ``objects`` x 10 channels of ``keys`` automatic keys each: per object tx ty tz, rx ry
rz (degrees), sx sy sz and one channel that drives nothing (a gauge), so 100 channels by default,
every one of them drawn by the graph and evaluated by the 3-D view on every frame. The editor is
served in-process (uvicorn on 127.0.0.1), the page opened in headless Chromium (software WebGL
through SwiftShader, as on these machines) at device scale factor ``dpr``, the 3-D view shown
(``#...&preview=1``) or hidden (``&preview=0``), and playback runs for ``seconds``: the figure is
the timeline's frames shown per second (its display rate: frames are dropped, never slowed, when
drawing lags) and the 3-D view's renders per second. Needs Playwright and /usr/bin/chromium.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]
PROPS = ("tx", "ty", "tz", "rx", "ry", "rz", "sx", "sy", "sz", "amount")


def make_clip(path: Path, objects: int, keys: int, seed: int = 11) -> None:
    rng = random.Random(seed)
    chans: dict[str, Any] = {}
    for o in range(objects):
        for p in PROPS:
            base = 1.0 if p.startswith("s") else 0.0
            amp = 45.0 if p.startswith("r") else (0.2 if p.startswith("s") else 1.5)
            phase = rng.uniform(0, 2 * math.pi)
            ks = [{"t": i, "v": round(base + amp * math.sin(i / 9 + phase) + rng.uniform(-0.05, 0.05) * amp, 6)}
                  for i in range(keys)]
            doc: dict[str, Any] = {"keys": ks}
            if p.startswith("r"):
                doc.update(unit="degree", rotation_order="XYZ")
            chans[f"obj{o:02d}.{p}"] = doc
    path.write_text(json.dumps({"motioncurves": 1, "fps": 24, "channels": chans}))


def measure(browser: Any, url: str, dpr: float, seconds: float, preview: bool) -> dict[str, Any]:
    page = browser.new_page(viewport={"width": 1400, "height": 800}, device_scale_factor=dpr)
    page.goto(url + ("&preview=1" if preview else "&preview=0"))
    page.wait_for_function("() => window.mcEditor?.ready && window.__mcPreview?.ready", timeout=300_000)
    page.evaluate("() => window.mcEditor.idle()")
    assert page.evaluate("() => window.__mcPreview.visible") is preview
    page.evaluate("() => { window.__d0 = window.__mcPreview.drawn().count; window.mcEditor.timeline.play(1); }")
    t0 = time.perf_counter()
    time.sleep(seconds)
    r = page.evaluate("""() => { const tl = window.mcEditor.timeline;
        const out = { shown: tl.shown, dropped: tl.dropped, rate: tl.displayRate(),
                      renders: window.__mcPreview.drawn().count - window.__d0 };
        tl.stop(); return out; }""")
    elapsed = time.perf_counter() - t0
    page.close()
    return {"preview": preview, "frames_per_s": r["shown"] / elapsed, "display_rate_last_s": r["rate"],
            "dropped": r["dropped"], "preview_renders_per_s": r["renders"] / elapsed}


def run(objects: int = 10, keys: int = 1000, seconds: float = 4.0, dpr: float = 1.0) -> dict[str, Any]:
    from playwright.sync_api import sync_playwright

    from motioncurves.editor.server import ServerThread, bind, create_app, url_for

    with tempfile.TemporaryDirectory() as d:
        clip = Path(d) / "bench_preview.json"
        make_clip(clip, objects, keys)
        sock = bind(0)
        port = sock.getsockname()[1]
        server = ServerThread(create_app(clip, "bench", port=port), sock).start()
        try:
            with sync_playwright() as p:
                b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
                without = measure(b, url_for(port, "bench"), dpr, seconds, False)
                with_ = measure(b, url_for(port, "bench"), dpr, seconds, True)
                b.close()
        finally:
            server.stop()
    return {"channels": objects * len(PROPS), "keys_per_channel": keys, "dpr": dpr, "seconds": seconds,
            "with_preview": with_, "without_preview": without,
            "ratio": with_["frames_per_s"] / without["frames_per_s"] if without["frames_per_s"] else None,
            "loadavg": os.getloadavg()}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--objects", type=int, default=10)
    ap.add_argument("--keys", type=int, default=1000)
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--dpr", type=float, default=1.0)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    if not os.path.exists(CHROMIUM):
        print(f"no Chromium at {CHROMIUM}", file=sys.stderr)
        return 1
    r = run(a.objects, a.keys, a.seconds, a.dpr)
    if a.json:
        print(json.dumps(r, indent=2))
        return 0
    w, wo = r["with_preview"], r["without_preview"]
    print(f"playback, {r['channels']} channels x {r['keys_per_channel']} keys, device scale {r['dpr']:g}: "
          f"{w['frames_per_s']:.1f} frames/s with the 3-D view ({w['preview_renders_per_s']:.1f} renders/s, "
          f"{w['dropped']} dropped), {wo['frames_per_s']:.1f} without (ratio {r['ratio']:.2f}); "
          f"load average {r['loadavg'][0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
