"""Notebook widget benchmark: opening and dragging a big clip in JupyterLab, beside the server editor.

    python -m benchmarks.bench_widget [--channels 100] [--keys 1000] [--json]

One clip of ``channels`` x ``keys`` automatic-tangent keys (benchmarks.bench_preview's channels)
is opened twice in one run, in headless Chromium: by ``motioncurves edit``'s server (uvicorn in
this process, the page on 127.0.0.1) and by ``mc.widget(clip)`` in a real JupyterLab notebook
(its own server and kernel on 127.0.0.1). For each it reports

* open: from the request (the page's navigation; the cell's Shift+Enter, ``mc.widget(clip)`` and
  its display included) to the editor's first drawn frame with every channel, by the page's own
  clock (``drawn``), and as Playwright sees it (later when the page's thread is busy after it:
  the motion report, the 3-D module);
* a drag of one key over 40 mouse steps: the preview requests sent and answered, the bytes the
  page received per preview (frame header and float64 data, as the page decodes them), against
  the document's bytes, and the preview round trip (median, ms), beside (widget) the kernel's
  own time answering a preview (``w.handling``): the rest is the transport;
* (widget) the wall-clock steps of the opening, kernel's and page's, from the cell's Shift+Enter.

JupyterLab is driven by tests/lab_support.py, as the widget's browser test drives it.

Needs JupyterLab, anywidget, Playwright and /usr/bin/chromium. Report the load average with it.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Any

from benchmarks.bench_preview import ARGS, CHROMIUM, make_clip

# the JupyterLab driver the widget's browser test uses (its waits on conditions, dialogs, retries)
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from lab_support import Lab, write_notebook  # noqa: E402

TOKEN = "bench-widget-token"
# counts what reaches the page through its transport (either one): bytes of every decoded frame
COUNT = """() => { const w = window.mcEditor.app.wire; if (w.__counted) return; w.__counted = true;
  window.__rx = { n: 0, bytes: 0 }; const deliver = w.deliver.bind(w);
  w.deliver = (msg) => { window.__rx.n += 1;
    window.__rx.bytes += msg.data.byteLength + JSON.stringify(msg.header).length; deliver(msg); }; }"""


# the page's wall-clock marks of its opening (ms since the epoch)
STEPS = """() => { const a = window.mcEditor.app, o = performance.timeOrigin, t = a.timings || {};
  const out = { "page: frame started": o, "page: editor ready": o + a.openTime };
  if (t.hello) out["page: document received"] = o + t.hello;
  if (t.decoded) out["page: document decoded"] = o + t.decoded;
  if (t.drawStart) out["page: first draw started"] = o + t.drawStart;
  return out; }"""


def drag(page: Any, frame: Any, offset: tuple[float, float], name: str) -> dict[str, Any]:
    frame.evaluate("() => window.mcEditor.idle()")
    frame.evaluate(COUNT)
    frame.evaluate("() => { window.mcEditor.resetStats(); window.__rx.n = 0; window.__rx.bytes = 0; }")
    p = frame.evaluate("(n) => window.mcEditor.keyPos(n, 6)", name)
    x, y = offset[0] + p["x"], offset[1] + p["y"]
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 41):
        page.mouse.move(x, y - 2 * k)
        page.wait_for_timeout(16)
    frame.evaluate("() => new Promise((r) => { const t = () => { const g = window.mcEditor.gesture(); "
                   "if (!g || (!g.inflight && !g.dirty)) r(); else setTimeout(t, 10); }; t(); })")
    rx = frame.evaluate("() => ({ ...window.__rx })")
    stats = frame.evaluate("() => window.mcEditor.stats()")
    page.mouse.up()
    frame.evaluate("() => window.mcEditor.idle()")
    return {"previews": stats["previews"], "bytes_per_preview": rx["bytes"] / max(rx["n"], 1),
            "messages": rx["n"], "preview_ms_median": _median(stats["previewMs"]),
            "committed": len(frame.evaluate("() => window.mcEditor.log()"))}


def _summarise(profile: dict[str, Any], out: str) -> None:
    """Self time per function of a DevTools CPU profile, the top 40 printed and the profile saved."""
    Path(out).write_text(json.dumps(profile))
    nodes = {n["id"]: n for n in profile["nodes"]}
    dt = dict.fromkeys(nodes, 0.0)
    for sid, d in zip(profile["samples"], profile["timeDeltas"], strict=False):
        dt[sid] += d / 1e6
    agg: dict[str, float] = {}
    for nid, t in dt.items():
        cf = nodes[nid]["callFrame"]
        key = f"{cf['functionName'] or '(anon)'} {cf['url'].rsplit('/', 1)[-1][:40]}:{cf['lineNumber']}"
        agg[key] = agg.get(key, 0.0) + t
    for k, v in sorted(agg.items(), key=lambda kv: -kv[1])[:40]:
        print(f"  profile {v:7.3f} s  {k}")


def server_run(browser: Any, path: Path, name: str) -> dict[str, Any]:
    from motioncurves.editor.server import ServerThread, bind, create_app, url_for

    sock = bind(0)
    port = sock.getsockname()[1]
    srv = ServerThread(create_app(path, TOKEN, port=port), sock).start()
    try:
        page = browser.new_page(viewport={"width": 1400, "height": 800})
        t0, t0_wall = time.perf_counter(), time.time()
        page.goto(url_for(port, TOKEN) + "&preview=0")
        page.wait_for_function("() => window.mcEditor && window.mcEditor.ready", timeout=300_000)
        opened = time.perf_counter() - t0
        drawn = page.evaluate(STEPS)["page: editor ready"] / 1000 - t0_wall
        doc = len(urllib.request.urlopen(urllib.request.Request(
            f"http://127.0.0.1:{port}/document", headers={"Authorization": f"Bearer {TOKEN}"})).read())
        out = {"open_s": opened, "drawn_s": drawn, "document_bytes": doc,
               **drag(page, page.main_frame, (0.0, 0.0), name)}
        page.close()
        return out
    finally:
        srv.stop()


def widget_run(browser: Any, path: Path, name: str, root: Path) -> dict[str, Any]:
    import motioncurves as mc

    src = str(Path(mc.__file__).resolve().parents[1])
    write_notebook(root / "bench.ipynb", [
        f"import motioncurves as mc\nclip = mc.load({str(path)!r})\nprint('LOADED')",
        "import time\n_t = time.time()\nw = mc.widget(clip, height=600, preview=False)\n"
        "w.timings['kernel: cell started'] = _t\nw",
        "import json\nprint('TRAFFIC', w.traffic, 'STEPS', json.dumps(w.timings), 'DOC', len(w._service.document()), "
        "'HANDLING', json.dumps(w.handling))"])
    lab = Lab(root, TOKEN, src).start()
    try:
        page = lab.open(browser, "bench.ipynb", {"width": 1400, "height": 900})
        lab.wait_notebook(3, 180)
        lab.run_cell(0, 120)
        lab.wait_output(0, "LOADED", 180)
        lab.wait_for("() => !!document.querySelector(\".jp-Notebook-ExecutionIndicator[data-status='idle']\")",
                     "an idle kernel", 120)
        cdp = None
        if os.environ.get("MC_BENCH_PROFILE"):  # a CPU profile of the page's opening (Chrome DevTools)
            cdp = page.context.new_cdp_session(page)
            cdp.send("Profiler.enable")
            cdp.send("Profiler.setSamplingInterval", {"interval": 500})
            cdp.send("Profiler.start")
        t0 = time.perf_counter()
        lab.run_cell(1, 120)
        el, frame = lab.widget_frame(300)
        opened = time.perf_counter() - t0
        t0_wall = time.time() - opened
        steps = frame.evaluate(STEPS)
        if cdp is not None:
            _summarise(cdp.send("Profiler.stop")["profile"], os.environ["MC_BENCH_PROFILE"])
        el.scroll_into_view_if_needed()
        box = el.bounding_box()
        out = {"open_s": opened, "drawn_s": steps["page: editor ready"] / 1000 - t0_wall,
               **drag(page, frame, (box["x"], box["y"]), name)}
        lab.run_cell(2, 120)
        text = lab.wait_output(2, "TRAFFIC", 120)
        out["kernel_traffic_after"] = text.split("STEPS", 1)[0].strip()
        kernel = json.loads(text.split("STEPS", 1)[1].split("DOC", 1)[0].strip())
        out["document_bytes"] = int(text.split("DOC", 1)[1].split("HANDLING", 1)[0].strip())
        handling = json.loads(text.split("HANDLING", 1)[1].strip())
        out["kernel_preview_ms_median"] = _median([1000 * x for x in handling.get("preview", [])])
        # wall-clock steps of the opening, from the cell's Shift+Enter (page and kernel share the clock)
        marks = {**{k: v / 1000 for k, v in steps.items()}, **kernel}
        out["open_steps_s"] = {k: round(v - t0_wall, 3) for k, v in sorted(marks.items(), key=lambda kv: kv[1])}
        page.close()
        return out
    finally:
        lab.stop()


def _median(xs: list[float]) -> float | None:
    xs = sorted(xs)
    return xs[len(xs) // 2] if xs else None


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--channels", type=int, default=100)
    ap.add_argument("--keys", type=int, default=1000)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--widget-only", action="store_true", help="skip the server editor (no ratios)")
    a = ap.parse_args(argv)
    from playwright.sync_api import sync_playwright

    root = Path(tempfile.mkdtemp(prefix="bench-widget-"))
    try:
        path = root / "big.json"
        make_clip(path, max(1, a.channels // 10), a.keys)
        name = "obj00.ty"
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
            server = None if a.widget_only else server_run(browser, path, name)
            widget = widget_run(browser, path, name, root)
            browser.close()
        result = {"channels": a.channels, "keys": a.keys, "loadavg": Path("/proc/loadavg").read_text().split()[:3],
                  "server": server, "widget": widget,
                  "open_ratio_widget_over_server": widget["drawn_s"] / server["drawn_s"] if server else None,
                  "preview_bytes_over_document": widget["bytes_per_preview"] / widget["document_bytes"]}
        if a.json:
            print(json.dumps(result, indent=1))
        else:
            print(f"{a.channels} channels x {a.keys} keys; load average {' '.join(result['loadavg'])}")
            for k in ("server", "widget"):
                r = result[k]
                if r is None:
                    continue
                kernel = r.get("kernel_preview_ms_median")
                print(f"  {k:7s} drawn {r['drawn_s']:.2f} s (seen by Playwright {r['open_s']:.2f} s); drag: "
                      f"{r['previews']} previews, "
                      f"{r['bytes_per_preview'] / 1024:.1f} KiB per preview, round trip "
                      f"{r['preview_ms_median']:.0f} ms (median"
                      + ("" if kernel is None else f"; in the kernel {kernel:.1f} ms")
                      + f"), committed {r['committed']}")
            ratio = result["open_ratio_widget_over_server"]
            print(f"  document {widget['document_bytes'] / 1024:.0f} KiB; widget open / server open "
                  f"{'-' if ratio is None else f'{ratio:.2f}'}; kernel sent {widget['kernel_traffic_after']}")
            print("  widget open, seconds from the cell's Shift+Enter:")
            for k, v in widget["open_steps_s"].items():
                print(f"    {v:7.3f}  {k}")
        return 0
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    raise SystemExit(main())
