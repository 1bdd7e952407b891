"""Regenerate the editor screenshots of docs/editor.md (headless Chromium, as the tests).

    PYTHONPATH=src python docs/images/shoot_editor.py

Writes docs/images/editor-graph.png (the graph), editor-dopesheet.png (the dope sheet),
editor-split.png (both) and editor-preview.png (the 3-D view with the ball's motion path), all of
the bouncing ball.
"""

from __future__ import annotations

import shutil
import tempfile
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

import motioncurves as mc
from motioncurves.editor.server import ServerThread, bind, create_app, url_for

EXAMPLES = Path(mc.__file__).parent / "examples"
OUT = Path(__file__).resolve().parent
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run"]


def run() -> int:
    with tempfile.TemporaryDirectory() as d, sync_playwright() as p:
        path = Path(d) / "bouncing_ball.json"
        shutil.copy(EXAMPLES / "bouncing_ball.json", path)
        sock = bind(0)
        port = sock.getsockname()[1]
        srv = ServerThread(create_app(path, "shots", port=port), sock).start()
        b = p.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=ARGS)
        for name, layout, preview in (("graph", "graph", 0), ("dopesheet", "dope", 0), ("split", "split", 0),
                                      ("preview", "graph", 1)):
            page = b.new_page(viewport={"width": 1400, "height": 800})
            page.goto(url_for(port, "shots") + f"&preview={preview}")
            page.wait_for_function("() => window.mcEditor?.ready && (!PREVIEW || window.__mcPreview?.ready)"
                                   .replace("PREVIEW", str(preview)), timeout=120_000)
            page.evaluate("(l) => window.mcEditor.setLayout(l)", layout)
            page.evaluate("() => window.mcEditor.app.frameAll()")
            page.evaluate("() => { const a = window.mcEditor.app; a.selectKey('ball.ty', 2, 'set'); }")
            if preview:
                page.evaluate("() => window.__mcPreview.select('ball')")
                page.evaluate("() => window.mcEditor.app.selectKey('ball.ty', 2, 'set')")
            page.evaluate("() => window.mcEditor.app.setPlayhead(14)")
            page.evaluate("() => window.mcEditor.idle()")
            time.sleep(1.0)
            page.screenshot(path=str(OUT / f"editor-{name}.png"))
            page.close()
        b.close()
        srv.stop()
    return 0


if __name__ == "__main__":
    raise SystemExit(run())
