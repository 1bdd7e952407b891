"""Curve editor benchmark: how fast a big clip opens, pans, zooms, drags and plays, in headless
Chromium with software rendering, side by side with another version of the editor.

Drives the real thing: ``motioncurves edit FILE --no-browser`` as a subprocess (the command a user
runs), headless Chromium through Playwright on the printed URL, and input events dispatched in the
page at every animation frame (as a mouse held down and moving, or a wheel, delivers them).

    python -m benchmarks.bench_editor [--channels 100] [--keys 1000] [--seconds 2]
                                      [--against PATH_TO_OTHER_SRC] [--json]

``--against`` names the ``src`` folder of another version (for example the previous release,
``git archive <commit> | tar -x -C /tmp/prev`` then ``--against /tmp/prev/src``): both are run in
this process, in turn, on the same clip and browser, and each figure is printed beside the
other's (the machine is shared and noisy: only same-run comparisons mean anything).

Figures (frames per second are draws of the page per second of real time; a draw happens on an
animation frame that has a change):

* open: from starting the command to the first complete frame (server start-up + page), with
  the CPU time of each step (the ``motioncurves edit`` process's, from /proc, up to the printed
  URL and then up to the first frame; the page's processes' over the page's part) and the page's
  own marks (``mc: ...``: document requested, received, models built, panels built, first
  frame, in ms from the navigation's start; and from the document's resource timing, when the
  server began answering it and when its last byte arrived); with ``--open-only N`` the fastest
  open and the median of the N;
* pan / zoom at device scale factor 1 and 2, with the whole clip in view ("all") and zoomed to
  100 frames ("100 frames"): a middle-button drag, and the wheel zooming in and out;
* drag: redraws per second while a key of a 1,000-key channel is dragged;
* playback: frames drawn per second of the page's clock while playing (Space), by the graph and
  (with the 3-D view on) by the 3-D view, and the frames the playhead showed, on the same keys at
  60 fps (``PLAY_FPS``): playback shows one frame per clip frame at most, so the 24 fps clip could
  never show whether the page draws 30 or more a second. A version without playback reports
  nothing.

Each version's sources are compiled to bytecode first (``compileall``, as ``pip install`` does):
with PYTHONDONTWRITEBYTECODE set (as on these machines) a source tree would otherwise be
compiled again at every start, which no installed copy does.

Needs Playwright and /usr/bin/chromium (``apt-get install chromium``); nothing leaves 127.0.0.1.
"""

from __future__ import annotations

import argparse
import compileall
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
VIEWPORT = {"width": 1600, "height": 900}
HERE = Path(__file__).resolve().parents[1] / "src"
#: The playback clip's frame rate: above the 30 frames/s to be shown (a clip's playback never
#: shows more frames a second than the clip has), as high as a screen refreshes.
PLAY_FPS = 60


def make_clip(path: Path, channels: int, keys: int, seed: int = 7, fps: float = 24) -> None:
    """A clip of ``channels`` x ``keys`` keys (Blender's default auto-clamped Bézier keys on a
    smooth motion with some noise), grouped ten channels per object."""
    rng = random.Random(seed)
    chans: dict[str, Any] = {}
    for c in range(channels):
        ph, fr, amp = rng.uniform(0, 6.3), rng.uniform(0.004, 0.04), rng.uniform(0.5, 10)
        ks = [{"t": i * 2, "v": round(amp * math.sin(ph + fr * i * 2) + 0.2 * rng.uniform(-1, 1), 5)}
              for i in range(keys)]
        chans[f"object{c // 10:02d}.channel{c % 10}"] = {"keys": ks}
    path.write_text(json.dumps({"motioncurves": 1, "fps": fps, "channels": chans}))


def _wait(page: Any, expr: str, timeout: float = 90.0) -> None:
    deadline = time.monotonic() + timeout
    while not page.evaluate(expr):
        if time.monotonic() > deadline:
            raise RuntimeError(f"timed out waiting for {expr}")
        time.sleep(0.005)


def process_cpu(pid: int) -> float:
    """CPU time so far (user + system) of a process of this machine, from /proc."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


#: The page's marks of its opening (editor.js ``mark``), in ms from the navigation's start.
_MARKS = """() => {
  const out = {};
  const nav = performance.getEntriesByType("navigation")[0];
  if (nav) out["page received"] = nav.responseEnd;
  for (const m of performance.getEntriesByType("mark")) {
    if (m.name.startsWith("mc: ") && !(m.name.slice(4) in out)) out[m.name.slice(4)] = m.startTime;
  }
  // the document's first fetch: when the server began answering (it had the document built), and
  // when its last byte arrived
  const doc = performance.getEntriesByType("resource").find((e) => new URL(e.name).pathname === "/document");
  if (doc) { out["document answered"] = doc.responseStart; out["document's last byte"] = doc.responseEnd; }
  return out;
}"""


def cpu_seconds(cdp: Any) -> float:
    """CPU time so far of the browser's renderer and GPU processes (the page's drawing, whatever
    the machine's load), from the browser's own process list."""
    info = cdp.send("SystemInfo.getProcessInfo")["processInfo"]
    return float(sum(p["cpuTime"] for p in info if p["type"] in ("renderer", "GPU")))


class Session:
    """One ``motioncurves edit`` process of a version (its ``src``) and one page on it."""

    def __init__(self, browser: Any, src: Path, clip: Path, dpr: float) -> None:
        self.cdp = browser.new_browser_cdp_session()
        env = dict(os.environ)
        env["PYTHONPATH"] = str(src) + os.pathsep + env.get("PYTHONPATH", "")
        self.page = browser.new_page(viewport=VIEWPORT, device_scale_factor=dpr)
        c0 = cpu_seconds(self.cdp)
        t0 = time.perf_counter()
        self.proc = subprocess.Popen([sys.executable, "-m", "motioncurves", "edit", str(clip), "--no-browser"],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        assert self.proc.stdout is not None
        url = self.proc.stdout.readline().strip()
        if not url.startswith("http://127.0.0.1:"):
            self.close()
            raise SystemExit(f"the editor did not start: {url!r}")
        t_url = time.perf_counter()
        cpu_url = process_cpu(self.proc.pid)
        self.page.goto(url)
        _wait(self.page, "() => !!(window.mcEditor && window.mcEditor.ready)")
        t_ready = time.perf_counter()
        cpu_ready = process_cpu(self.proc.pid)
        self.open = {"open_s": t_ready - t0, "server_start_s": t_url - t0, "page_s": t_ready - t_url,
                     "server_cpu_to_url_s": cpu_url, "server_cpu_page_s": cpu_ready - cpu_url,
                     "browser_cpu_s": cpu_seconds(self.cdp) - c0, "marks_ms": self.js(_MARKS)}
        self.js("() => window.mcEditor.idle()")

    def js(self, expr: str, arg: Any = None) -> Any:
        return self.page.evaluate(expr, arg)

    def close(self) -> None:
        try:
            self.page.close()
        finally:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()


# Counts the page's draws (whatever version: the renderer's draw is wrapped) while input events
# are dispatched at every animation frame for `seconds`.
_PUMP = """async ([kind, seconds]) => {
  const app = window.mcEditor.app, r = app.renderer, c = document.getElementById("canvas");
  const draws = [];
  const draw = r.draw.bind(r);
  r.draw = () => { const t0 = performance.now(); draw(); draws.push([t0, performance.now() - t0]); };
  const box = c.getBoundingClientRect();
  const x0 = box.left + box.width / 2, y0 = box.top + box.height / 2;
  const ev = (type, x, y, extra) => c.dispatchEvent(new PointerEvent(type, { clientX: x, clientY: y, pointerId: 1,
    bubbles: true, isPrimary: true, pointerType: "mouse", ...extra }));
  if (kind === "pan") ev("pointerdown", x0, y0, { button: 1, buttons: 4 });
  await new Promise((resolve) => {
    const t0 = performance.now();
    let k = 0;
    const step = () => {
      const t = (performance.now() - t0) / 1000;
      if (t > seconds) { resolve(); return; }
      k++;
      if (kind === "pan") ev("pointermove", x0 + 120 * Math.sin(t * 4), y0 + 60 * Math.sin(t * 2.7), { buttons: 4 });
      else c.dispatchEvent(new WheelEvent("wheel", { clientX: x0 + 40 * Math.sin(t * 3), clientY: y0,
        deltaY: (Math.floor(k / 12) % 2 ? 40 : -40), bubbles: true, cancelable: true }));
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  });
  if (kind === "pan") ev("pointerup", x0, y0, { button: 1, buttons: 0 });
  r.draw = draw;
  return draws;
}"""


def _rate(draws: list[list[float]], cpu: float | None = None) -> dict[str, Any]:
    ts = [d[0] for d in draws]
    ms = sorted(d[1] for d in draws)
    span = (ts[-1] - ts[0]) / 1000 if len(ts) > 1 else float("nan")
    per = cpu * 1000 / len(ts) if cpu is not None and ts else None
    return {"fps": (len(ts) - 1) / span if len(ts) > 1 else 0.0, "frames": len(ts),
            # CPU milliseconds of the page's processes per frame, and the frame rate that makes on
            # one free core: the load-independent figure
            "cpu_ms_per_frame": per, "cpu_fps": 1000 / per if per else None,
            "draw_ms_median": statistics.median(ms) if ms else None,
            "draw_ms_p95": ms[int(0.95 * (len(ms) - 1))] if ms else None}


def _views(s: Session) -> dict[str, dict[str, float]]:
    """The two views measured: every key in view, and 100 frames wide (values as framed)."""
    s.js("() => { window.mcEditor.app.frameAll(); }")
    s.js("() => window.mcEditor.idle()")
    whole = s.js("() => window.mcEditor.view()")
    w = s.js("() => window.mcEditor.app.view.w")
    mid = s.js("() => { const r = window.mcEditor.app.keyRange(); return (r[0] + r[1]) / 2; }")
    sx = w / 100
    return {"all": whole, "100 frames": {**whole, "sx": sx, "fx0": mid - 50 - 82 / sx}}


def navigate(s: Session, seconds: float) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for label, view in _views(s).items():
        for kind in ("pan", "zoom"):
            s.js("(v) => window.mcEditor.setView(v)", view)
            s.js("() => window.mcEditor.idle()")
            c0 = cpu_seconds(s.cdp)
            draws = s.js(_PUMP, [kind, seconds])
            out[f"{kind}, {label}"] = _rate(draws, cpu_seconds(s.cdp) - c0)
    s.js("(v) => window.mcEditor.setView(v)", _views(s)["all"])
    return out


_DRAG = """async ([x0, y0, seconds]) => {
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


def drag(s: Session, channels: int, keys: int, seconds: float) -> dict[str, Any]:
    """Redraws per second while a key of a 1,000-key channel is dragged (whole clip in view, and
    zoomed on the key)."""
    page = s.page
    name = f"object{channels // 20:02d}.channel{(channels // 2) % 10}"
    mid = keys // 2
    s.js("([n, i]) => { const a = window.mcEditor.app; a.selectKey(n, i, 'set'); }", [name, mid])
    s.js("() => window.mcEditor.idle()")
    out = {}
    for label in ("drag, all", "drag, zoomed"):
        if label == "drag, zoomed":
            page.keyboard.press("f")
            s.js("() => { const v = window.mcEditor.app.view; v.zoomAt(v.w / 2, v.h / 2, 0.05, 0.5); "
                 "window.mcEditor.app.touch(); }")
            s.js("() => window.mcEditor.idle()")
        pos = s.js("([n, i]) => window.mcEditor.keyPos(n, i)", [name, mid])
        x, y = round(pos["x"]), round(pos["y"])
        page.mouse.move(x, y)
        page.mouse.down()
        s.js("() => window.mcEditor.resetStats()")
        t0 = time.perf_counter()
        c0 = cpu_seconds(s.cdp)
        s.js(_DRAG, [x, y, seconds])
        cpu = cpu_seconds(s.cdp) - c0
        elapsed = time.perf_counter() - t0
        stats = s.js("() => window.mcEditor.stats()")
        page.mouse.up()
        s.js("() => window.mcEditor.idle()")
        page.keyboard.press("Control+z")
        s.js("() => window.mcEditor.idle()")
        frames = stats["frameTimes"]
        ts = [f["ts"] for f in frames]
        span = (ts[-1] - ts[0]) / 1000 if len(ts) > 1 else elapsed
        prev = stats["previewMs"]
        out[label] = {"fps": (len(ts) - 1) / span if len(ts) > 1 else 0.0,
                      "cpu_fps": len(ts) / cpu if cpu > 0 and ts else None,
                      "draw_ms_median": statistics.median(f["ms"] for f in frames) if frames else None,
                      "preview_ms_median": statistics.median(prev) if prev else None,
                      "previews_per_s": stats["previews"] / elapsed}
    return out


# Playing for `seconds` of the page's clock: the graph's draws (its renderer's draw wrapped), the
# 3-D view's draws (its counter) and the frames the playhead showed, each per second of that clock.
_PLAY = """async ([seconds]) => {
  const app = window.mcEditor.app, r = app.renderer, tl = window.mcEditor.timeline, pv = window.__mcPreview;
  const draws = [], shown = [];
  const draw = r.draw.bind(r);
  r.draw = () => { draw(); draws.push(performance.now()); };
  const off = tl.subscribe((ev) => { if (ev === "playhead" && tl.playing) shown.push(performance.now()); });
  const pv0 = pv && pv.visible ? pv.drawn().count : null;
  const t0 = performance.now();
  tl.play(1);
  await new Promise((res) => setTimeout(res, seconds * 1000));
  const t1 = performance.now(), pv1 = pv0 === null ? null : pv.drawn().count;
  tl.stop();
  r.draw = draw;
  off();
  const rate = (ts) => (ts.length > 1 ? (ts.length - 1) / ((ts[ts.length - 1] - ts[0]) / 1000) : 0);
  return { fps: rate(draws.filter((t) => t >= t0 && t <= t1)), shown_fps: rate(shown), dropped: tl.dropped,
           preview_fps: pv1 === null ? null : (pv1 - pv0) / ((t1 - t0) / 1000), clip_fps: app.fps };
}"""


def playback(s: Session, seconds: float) -> dict[str, Any]:
    """Frames drawn per second while playing 100 channels at the clip's fps (``PLAY_FPS``), with
    the channel list's values, the graph and (when the page has one) the 3-D view."""
    if not s.js("() => !!window.mcEditor.timeline"):
        return {}
    s.js("() => window.mcEditor.app.frameAll()")
    s.js("() => window.mcEditor.idle()")
    out = {"play": _play(s, seconds)}
    # the 3-D view (preview.js: window.__mcPreview), once it has loaded its scene
    has3d = s.js("() => !!window.__mcPreview")
    if has3d:
        try:
            _wait(s.page, "() => window.__mcPreview.ready", 30.0)
        except RuntimeError:
            return out  # nothing to show for this clip
        for shown in (True, False):
            s.js("(b) => window.__mcPreview.show(b)", shown)
            s.js("() => window.mcEditor.idle()")
            out["play, 3-D view " + ("on" if shown else "off")] = _play(s, seconds)
    return out


def _play(s: Session, seconds: float) -> dict[str, Any]:
    """One playback measurement (_PLAY), with the frame rate one free core would give: the CPU
    time of the page's processes per frame the graph drew."""
    c0 = cpu_seconds(s.cdp)
    got = s.js(_PLAY, [seconds])
    cpu = cpu_seconds(s.cdp) - c0
    frames = got["fps"] * seconds
    got["cpu_fps"] = frames / cpu if cpu > 0 and frames > 0 else None
    return dict(got)


def run_opens(browser: Any, src: Path, clip: Path, times: int) -> dict[str, Any]:
    """Only the open figure, ``times`` times (``--open-only``)."""
    compileall.compile_dir(str(src), quiet=1)
    opens = []
    for _ in range(times):
        s = Session(browser, src, clip, 1)
        s.close()
        opens.append(s.open)
    return {"src": str(src), "open": min(opens, key=lambda o: o["open_s"]), "opens_s": [o["open_s"] for o in opens]}


def run_version(browser: Any, src: Path, clip: Path, channels: int, keys: int, seconds: float) -> dict[str, Any]:
    out: dict[str, Any] = {"src": str(src)}
    compileall.compile_dir(str(src), quiet=1)  # as an installed copy is (see the module's notes)
    opens = []
    for dpr in (1, 2):
        s = Session(browser, src, clip, dpr)
        try:
            opens.append(s.open)
            for k, v in navigate(s, seconds).items():
                out[f"{k}, DSF {dpr}"] = v
            if dpr == 1:
                out.update(drag(s, channels, keys, seconds))
        finally:
            s.close()
    s = Session(browser, src, clip.with_name(f"{clip.stem}-{PLAY_FPS}fps.json"), 1)
    try:
        out.update(playback(s, seconds))
    finally:
        s.close()
    out["open"] = min(opens, key=lambda o: o["open_s"])
    out["opens_s"] = [o["open_s"] for o in opens]
    return out


def run(channels: int = 100, keys: int = 1000, seconds: float = 2.0, against: Path | None = None,
        open_only: int = 0) -> dict[str, Any]:
    from playwright.sync_api import sync_playwright

    if not os.path.exists(CHROMIUM):
        raise SystemExit(f"needs Chromium at {CHROMIUM} (apt-get install chromium)")
    tmp = Path(tempfile.mkdtemp(prefix="mc-bench-editor-"))
    clip = tmp / "big.json"
    make_clip(clip, channels, keys)
    make_clip(clip.with_name(f"{clip.stem}-{PLAY_FPS}fps.json"), channels, keys, fps=PLAY_FPS)
    out: dict[str, Any] = {"channels": channels, "keys_per_channel": keys, "file_bytes": clip.stat().st_size,
                           "loadavg_before": os.getloadavg()}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        try:
            if open_only:
                # in turn, so that both versions see the same load
                mine, theirs = [], []
                for _ in range(open_only):
                    mine.append(run_opens(browser, HERE, clip, 1))
                    if against is not None:
                        theirs.append(run_opens(browser, against, clip, 1))
                for key, got in (("this", mine), ("other", theirs)):
                    if got:
                        best = min(got, key=lambda r: r["open"]["open_s"])
                        out[key] = {**best, "opens_s": [r["open"]["open_s"] for r in got]}
            else:
                out["this"] = run_version(browser, HERE, clip, channels, keys, seconds)
                if against is not None:
                    out["other"] = run_version(browser, against, clip, channels, keys, seconds)
        finally:
            browser.close()
    out["loadavg_after"] = os.getloadavg()
    return out


def _fmt(x: Any, unit: str = "") -> str:
    return "—" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.1f}{unit}"


def report(r: dict[str, Any]) -> str:
    this, other = r["this"], r.get("other")
    lines = [f"curve editor, {r['channels']} channels x {r['keys_per_channel']} keys "
             f"({r['file_bytes'] / 1e6:.1f} MB), headless Chromium, software rendering; load average "
             f"{r['loadavg_before'][0]:.1f} before, {r['loadavg_after'][0]:.1f} after"]
    head = f"  {'':34} {'this':>10}" + (f" {'other':>10} {'ratio':>7}" if other else "")
    head += f"   {'this, CPU':>10}" + (f" {'other, CPU':>10} {'ratio':>7}" if other else "")
    lines.append(head + "   (frames/s; CPU: on one free core, from the CPU time per frame)")

    def cells(a: Any, b: Any, unit: str, better_low: bool) -> str:
        s = f" {_fmt(a, unit):>10}"
        if other:
            ratio = (b / a if better_low else a / b) if a and b else None
            s += f" {_fmt(b, unit):>10} {('—' if ratio is None else f'{ratio:.2f}x'):>7}"
        return s

    def row(label: str, a: Any, b: Any, unit: str, better_low: bool = False, ca: Any = None, cb: Any = None) -> None:
        s = f"  {label:34}" + cells(a, b, unit, better_low)
        if ca is not None or cb is not None:
            s += "  " + cells(ca, cb, "", False)
        lines.append(s)

    o = other or {}
    row("open, command to first frame", this["open"]["open_s"], o.get("open", {}).get("open_s"), " s", True)
    row("open, median of the opens", statistics.median(this["opens_s"]) if this.get("opens_s") else None,
        statistics.median(o["opens_s"]) if o.get("opens_s") else None, " s", True)
    lines.append(f"  {'  (all opens, s)':34} " + " ".join(f"{x:.2f}" for x in this.get("opens_s", []))
                 + ("   other: " + " ".join(f"{x:.2f}" for x in o.get("opens_s", [])) if other else ""))
    row("  server start-up", this["open"]["server_start_s"], o.get("open", {}).get("server_start_s"), " s", True)
    row("  page", this["open"]["page_s"], o.get("open", {}).get("page_s"), " s", True)
    oo = o.get("open", {})
    row("  CPU: server to the URL", this["open"].get("server_cpu_to_url_s"), oo.get("server_cpu_to_url_s"), " s", True)
    row("  CPU: server, URL to first frame", this["open"].get("server_cpu_page_s"), oo.get("server_cpu_page_s"),
        " s", True)
    row("  CPU: browser, whole open", this["open"].get("browser_cpu_s"), oo.get("browser_cpu_s"), " s", True)
    marks = dict(this["open"].get("marks_ms") or {})
    for k, v in sorted(marks.items(), key=lambda kv: kv[1]):
        row(f"  page mark: {k} (ms)", v, (oo.get("marks_ms") or {}).get(k), "", True)
    keys = [k for k in this if isinstance(this[k], dict) and "fps" in this[k]]
    for k in keys:
        ok = o.get(k, {}) if k in o else {}
        row(k, this[k]["fps"], ok.get("fps"), "", False, this[k].get("cpu_fps"), ok.get("cpu_fps"))
        if this[k].get("preview_fps") is not None:
            row("  3-D view's draws", this[k]["preview_fps"], ok.get("preview_fps"), "")
        if "shown_fps" in this[k]:
            row(f"  frames shown (clip: {this[k]['clip_fps']:g} fps)", this[k]["shown_fps"], ok.get("shown_fps"), "")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_editor", description=__doc__.split("\n")[0])
    ap.add_argument("--channels", type=int, default=100)
    ap.add_argument("--keys", type=int, default=1000)
    ap.add_argument("--seconds", type=float, default=2.0, help="how long each gesture is measured")
    ap.add_argument("--against", type=Path, help="the src folder of another version, run side by side")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    ap.add_argument("--open-only", type=int, default=0, metavar="N",
                    help="measure only the open, N times per version (in turn), and report the fastest")
    a = ap.parse_args(argv)
    r = run(a.channels, a.keys, a.seconds, a.against, a.open_only)
    print(json.dumps(r, indent=1) if a.json else report(r))
    return 0


if __name__ == "__main__":
    sys.exit(main())
