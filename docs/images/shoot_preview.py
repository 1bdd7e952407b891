"""Regenerate the 3-D preview screenshots of docs/editor.md (headless Chromium, as the tests).

    PYTHONPATH=src python docs/images/shoot_preview.py

Writes docs/images/preview.png (the editor with the bouncing ball's motion path) and
docs/images/preview-gallery.png (the 3-D view of every bundled example, a glTF scene and a BVH
skeleton).
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from pathlib import Path

from PIL import Image
from playwright.sync_api import sync_playwright

import motioncurves as mc
from motioncurves import format as fmt
from motioncurves.cli import main
from motioncurves.editor.server import ServerThread, bind, create_app, url_for
from motioncurves.io.bvh import read_bvh

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = Path(mc.__file__).parent / "examples"
OUT = Path(__file__).resolve().parent
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run"]


def cases(tmp: Path) -> list[tuple[str, Path, str | None, float]]:
    out = [(n, tmp / n, obj, f) for n, obj, f in [("bouncing_ball.json", "ball", 14), ("camera_move.json", "camera", 40),
                                                     ("rotating_prop.json", "prop", 10), ("walk_cycle.json", "hips", 8),
                                                     ("blinking_light.json", "light", 8)]]
    for n, p, _, _ in out:
        shutil.copy(EXAMPLES / n, p)
    gl = ROOT / "tests" / "data" / "gltf" / "CesiumMan" / "glTF-Embedded" / "CesiumMan.gltf"
    shutil.copy(gl, tmp / gl.name)
    main(["convert", str(tmp / gl.name), str(tmp / "cesium.json")])
    out.append(("CesiumMan (glTF, skinned)", tmp / "cesium.json", None, 14))
    fmt.save(read_bvh(ROOT / "tests" / "data" / "bvh" / "bvh-python_test_mocapbank.bvh", length_unit="cm"),
             tmp / "mocap.json")
    out.append(("MocapBank (BVH)", tmp / "mocap.json", "Hips", 120))
    return out


def shoot(browser, path: Path, obj: str | None, frame: float, out: Path, full: bool = False) -> Image.Image:
    sock = bind(0)
    port = sock.getsockname()[1]
    srv = ServerThread(create_app(path, "shots", port=port), sock).start()
    page = browser.new_page(viewport={"width": 1400, "height": 800})
    page.goto(url_for(port, "shots"))
    page.wait_for_function("() => window.mcEditor?.ready && window.__mcPreview?.ready", timeout=120_000)
    if obj:
        page.evaluate("(o) => window.__mcPreview.select(o)", obj)
    page.evaluate("(f) => window.mcEditor.app.setPlayhead(f)", frame)
    time.sleep(0.8)
    page.screenshot(path=str(out))
    box = page.evaluate("() => { const r = document.getElementById('preview').getBoundingClientRect(); "
                        "return [r.left, r.top, r.right, r.bottom]; }")
    page.close()
    srv.stop()
    img = Image.open(out)
    return img if full else img.crop(tuple(round(v) for v in box))


def run() -> int:
    with tempfile.TemporaryDirectory() as d, sync_playwright() as p:
        tmp = Path(d)
        b = p.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=ARGS)
        all_cases = cases(tmp)
        shoot(b, all_cases[0][1], "ball", 14, OUT / "preview.png", full=True)
        panes = [shoot(b, path, obj, f, tmp / "shot.png") for _, path, obj, f in all_cases]
        b.close()
    w, h = panes[0].width, panes[0].height
    cols = 4
    rows = (len(panes) + cols - 1) // cols
    sheet = Image.new("RGB", (cols * w, rows * h), (24, 25, 28))
    for i, im in enumerate(panes):
        sheet.paste(im.resize((w, h)), ((i % cols) * w, (i // cols) * h))
    sheet = sheet.resize((sheet.width * 3 // 4, sheet.height * 3 // 4), Image.LANCZOS)
    sheet.save(OUT / "preview-gallery.png", optimize=True)
    print(OUT / "preview.png", OUT / "preview-gallery.png")
    return 0


if __name__ == "__main__":
    sys.exit(run())
