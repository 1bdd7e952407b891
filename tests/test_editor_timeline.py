"""The editor's timeline in real Chromium: playback in real time at the clip's fps (counted against
the page clock), looping over the clip or a preview range, dropped (never slowed) frames, J/K/L,
the range ends, markers saved in the file's meta, and the channel list's values while playing."""

from __future__ import annotations

from typing import Any

import numpy as np

import motioncurves as mc

# Records every "playhead" event of the timeline with the clock time its frame was chosen for.
_RECORD = """() => {
  const tl = window.mcEditor.timeline;
  window.__frames = [];
  window.__off && window.__off();
  window.__off = tl.subscribe((ev) => {
    if (ev === "playhead" && tl.playing) window.__frames.push([tl.clock, tl.frame, performance.now()]);
  });
}"""


# Conditions to wait on while playing (never a fixed time: under load the page shows fewer frames in
# it, or none): the last frame recorded was chosen at least ``ms`` after the clock's start ...
_PLAYED = """(ms) => { const f = window.__frames, s = window.mcEditor.timeline.lastStart;
  return f.length > 0 && f[f.length - 1][0] - s.now >= ms; }"""
# ... playback has wrapped round the range ``n`` times ...
_WRAPPED = """(n) => { const f = window.__frames; let k = 0;
  for (let i = 1; i < f.length; i++) if (f[i][1] < f[i - 1][1]) k++;
  return k >= n; }"""
# ... ``n`` frames were recorded since the clock last started (a change of speed restarts it).
_SINCE_START = """(n) => { const s = window.mcEditor.timeline.lastStart;
  return window.__frames.filter((r) => r[0] >= s.now).length >= n; }"""


def _frames(ed: Any) -> np.ndarray:
    return np.array(ed.js("() => window.__frames"), dtype=float).reshape(-1, 3)


def test_playback_runs_at_the_clip_fps_against_the_page_clock_and_loops(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    clip = mc.load(ed.path)
    lo, hi = clip.time_range
    first, last = int(np.floor(lo)), int(np.ceil(hi))
    assert ed.js("() => window.mcEditor.timeline.range()") == [first, last]
    ed.js(_RECORD)
    page.mouse.move(600, 400)
    page.keyboard.press("Space")  # a tap plays
    # until the page clock has run 1.3 s (a condition, not a sleep: a starved page shows fewer frames)
    page.wait_for_function(_PLAYED, arg=1300, timeout=60_000)
    page.keyboard.press("Space")  # and pauses
    rec = _frames(ed)
    assert not ed.js("() => window.mcEditor.timeline.playing")
    clock, frame, seen = rec[:, 0], rec[:, 1], rec[:, 2]
    fps = clip.fps
    # each frame shown is the one the clock says: first + floor(elapsed * fps), wrapped to the range
    start = ed.js("() => window.mcEditor.timeline.lastStart")
    n = last - first + 1
    expected = first + (start["frame"] - first + np.floor((clock - start["now"]) / 1000 * fps + 1e-9)) % n
    assert np.array_equal(frame, expected), (frame[:20], expected[:20])
    assert np.all(seen >= clock) and np.all(np.diff(clock) > 0)
    # and in real time: over 1.3 s about 31 frames at 24 fps (never slowed down)
    steps = np.floor((clock[-1] - start["now"]) / 1000 * fps)
    assert steps >= 0.9 * 1.2 * fps, steps
    assert np.all(frame == np.round(frame)) and frame.min() >= first and frame.max() <= last

    # a preview range (Ctrl-drag on the ruler) loops: 10 frames at 24 fps wrap every 0.42 s
    x0, y0 = ed.pos("framePos", 20)
    x1, _ = ed.pos("framePos", 29)
    page.keyboard.down("Control")
    page.mouse.move(x0, y0)
    page.mouse.down()
    page.mouse.move(x1, y0, steps=4)
    page.mouse.up()
    page.keyboard.up("Control")
    assert ed.js("() => window.mcEditor.timeline.preview") == [20, 29]
    ed.js(_RECORD)
    page.keyboard.press("l")  # L plays forwards
    page.wait_for_function(_WRAPPED, arg=2, timeout=60_000)  # until it has wrapped twice
    page.keyboard.press("k")  # K stops
    rec = _frames(ed)
    start = ed.js("() => window.mcEditor.timeline.lastStart")
    steps = np.floor((rec[:, 0] - start["now"]) / 1000 * 24 + 1e-9)
    assert np.array_equal(rec[:, 1], 20 + (start["frame"] - 20 + steps) % 10), rec[:, 1]
    assert (start["frame"] - 20 + steps[-1]) // 10 >= 2, "looped over the range at least twice"
    assert np.sum(np.diff(rec[:, 1]) < 0) >= 2
    ed.shot("timeline-preview-range")
    # J plays backwards; pressed again, twice as fast
    ed.js(_RECORD)
    page.keyboard.press("j")
    page.keyboard.press("j")
    assert ed.js("() => window.mcEditor.timeline.playing") == -2
    page.wait_for_function(_SINCE_START, arg=5, timeout=60_000)  # 5 frames shown at the new speed
    page.keyboard.press("k")
    rec = _frames(ed)
    start = ed.js("() => window.mcEditor.timeline.lastStart")
    rec = rec[rec[:, 0] >= start["now"]]  # since the second J (the clock restarts at the new speed)
    expected = 20 + (start["frame"] - 20 - np.floor((rec[:, 0] - start["now"]) / 1000 * 48 + 1e-9)) % 10
    assert np.array_equal(rec[:, 1], expected) and len(rec) >= 5, (rec[:, 1], expected)
    # Shift+Left / Shift+Right: the range's ends; Alt+P clears the range
    page.keyboard.press("Shift+ArrowRight")
    assert ed.js("() => window.mcEditor.timeline.frame") == 29
    page.keyboard.press("Shift+ArrowLeft")
    assert ed.js("() => window.mcEditor.timeline.frame") == 20
    page.keyboard.press("Alt+p")
    assert ed.js("() => window.mcEditor.timeline.preview") is None
    # P then a drag anywhere on the graph sets it too
    page.keyboard.press("p")
    a, y = ed.pos("framePos", 5)
    b, _ = ed.pos("framePos", 12)
    page.mouse.move(a, y + 200)
    page.mouse.down()
    page.mouse.move(b, y + 220, steps=3)
    page.mouse.up()
    assert ed.js("() => window.mcEditor.timeline.preview") == [5, 12]
    # Space held down while dragging pans and does not play
    page.keyboard.down("Space")
    page.mouse.move(600, 400)
    page.mouse.down()
    page.mouse.move(650, 420, steps=3)
    page.mouse.up()
    page.keyboard.up("Space")
    assert not ed.js("() => window.mcEditor.timeline.playing")


def test_frames_are_dropped_never_slowed_and_the_counter_says_so(open_editor: Any) -> None:
    ed = open_editor("camera_move.json")
    page = ed.page
    # drawing that takes 90 ms a frame (about 11 frames/s where 24 are due)
    ed.js("""() => { const r = window.mcEditor.app.renderer; const draw = r.draw.bind(r);
      r.draw = () => { const t = performance.now(); while (performance.now() - t < 90) {} draw(); }; }""")
    ed.js(_RECORD)
    page.keyboard.press("Space")
    # until the page clock has run 1.6 s and the counter says frames are dropped
    page.wait_for_function(_PLAYED, arg=1600, timeout=60_000)
    page.wait_for_function("() => document.getElementById('fc-rate').classList.contains('dropping')",
                           timeout=60_000)
    counter = page.inner_text("#frame-counter")
    dropping = ed.js("() => document.getElementById('fc-rate').classList.contains('dropping')")
    page.keyboard.press("Space")
    rec = _frames(ed)
    start = ed.js("() => window.mcEditor.timeline.lastStart")
    dropped = ed.js("() => window.mcEditor.timeline.dropped")
    first, last = ed.js("() => window.mcEditor.timeline.range()")
    steps = np.floor((rec[:, 0] - start["now"]) / 1000 * 24 + 1e-9)
    n = last - first + 1
    # every frame shown is the one the clock says (real time, whatever the drawing costs) ...
    assert np.array_equal(rec[:, 1], first + (start["frame"] - first + steps) % n)
    # ... so frames were skipped, and counted
    assert len(rec) <= 0.8 * steps[-1] + 1, (len(rec), steps[-1])
    assert dropped == steps[-1] - (len(rec) - 1)
    assert dropped > 0 and dropping and "dropped" in counter, counter


def test_markers_are_saved_in_meta_and_values_follow_the_playhead(open_editor: Any) -> None:
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    ed.js("() => window.mcEditor.app.setPlayhead(12)")
    page.mouse.move(600, 400)
    page.keyboard.press("m")
    ed.idle()
    ed.js("() => window.mcEditor.app.setPlayhead(30)")
    page.keyboard.press("m")
    ed.idle()
    assert ed.js("() => window.mcEditor.timeline.markers") == [{"frame": 12, "name": "F_12"},
                                                               {"frame": 30, "name": "F_30"}]
    # double-click renames, a drag moves, Alt+M at the playhead deletes
    x, y = ed.pos("toPage", 12, 0)
    h = ed.js("() => window.mcEditor.app.view.h")
    top = ed.js("() => document.getElementById('canvas').getBoundingClientRect().top")
    yb = round(top + h - 9)
    page.once("dialog", lambda d: d.accept("contact"))
    page.mouse.dblclick(x, yb)
    ed.idle()
    page.mouse.move(x, yb)
    page.mouse.down()
    x2, _ = ed.pos("toPage", 15, 0)
    page.mouse.move(x2, yb, steps=4)
    page.mouse.up()
    ed.idle()
    ed.js("() => window.mcEditor.app.setPlayhead(30)")
    page.keyboard.press("Alt+m")
    ed.idle()
    assert ed.js("() => window.mcEditor.timeline.markers") == [{"frame": 15, "name": "contact"}]
    ed.shot("timeline-markers")
    # undo restores the deleted one (one step per edit)
    page.keyboard.press("Control+z")
    ed.idle()
    assert len(ed.js("() => window.mcEditor.timeline.markers")) == 2
    page.keyboard.press("Control+s")
    ed.idle()
    saved = mc.load(ed.path)
    assert saved.meta is not None
    assert saved.meta["markers"] == [{"frame": 15, "name": "contact"}, {"frame": 30, "name": "F_30"}]
    # the channel list shows each channel's value at the playhead, also while playing
    ed.js(_RECORD)
    ed.js("""() => { window.__values = []; window.mcEditor.timeline.subscribe((ev, tl) => {
      if (ev === "playhead" && tl.playing) window.__values.push([tl.frame,
        document.querySelector("#channel-list .row.channel[data-name='ball.ty'] .value").textContent]);
    }); }""")
    page.keyboard.press("Space")
    page.wait_for_function("() => window.__values.length >= 4", timeout=60_000)
    page.keyboard.press("Space")
    values = ed.js("() => window.__values")
    assert len(values) >= 4
    c = saved["ball.ty"]
    for f, text in values:
        v = float(c(f))
        assert abs(float(text) - v) <= 1e-6 * max(1.0, abs(v)), (f, text, v)


def test_the_frame_counter_and_the_ruler_show_the_same_frame_while_playing(open_editor: Any) -> None:
    """Each frame playback shows is drawn (the ruler's playhead, the graph) in the same animation
    frame as the counter's text is set: at every step the frame drawn, the counter's text and the
    timeline's frame agree (the ruler was drawn one animation frame later, so that under load the
    counter and the ruler's playhead showed different frames)."""
    ed = open_editor("bouncing_ball.json")
    page = ed.page
    ed.js("""() => {
      const app = window.mcEditor.app, r = app.renderer, tl = window.mcEditor.timeline;
      window.__drawn = null; window.__steps = [];
      const draw = r.draw.bind(r);
      r.draw = () => { draw(); window.__drawn = app.playhead; };
      tl.subscribe((ev) => {
        if (ev === "playhead" && tl.playing) {
          window.__steps.push([tl.frame, window.__drawn, document.getElementById("fc-frame").textContent]);
        }
      });
    }""")
    page.mouse.move(600, 400)
    page.keyboard.press("Space")
    page.wait_for_function("() => window.__steps.length >= 12", timeout=60_000)
    page.keyboard.press("Space")
    steps = ed.js("() => window.__steps")
    assert len({f for f, _, _ in steps}) >= 6  # it played
    for frame, drawn, text in steps:
        assert drawn == frame and text == str(frame), (frame, drawn, text)
