"""The toolbar's buttons stay where they are: starting playback (the frame counter then shows the
frames shown per second and those dropped), an unsaved edit (the dirty dot) and the page getting
ready (the file name, the range and the rate filled in) move no button, at a laptop's 1280 px and
at a notebook output's 953 px, where part of the toolbar is in its More row. A second click where Play was
must stop the playback it started."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pytest
from editor_support import EXAMPLES

_BOXES = """() => Object.fromEntries([...document.querySelectorAll('#toolbar button')].map(b => {
  const r = b.getBoundingClientRect();
  return [b.id, [Math.round(r.x * 10) / 10, Math.round(r.y * 10) / 10, Math.round(r.width * 10) / 10,
                 Math.round(r.height * 10) / 10]];
}))"""


@pytest.mark.parametrize("width,height", [(1280, 800), (953, 700)])
def test_toolbar_buttons_stay_put_through_ready_playback_and_edits(browser: Any, tmp_path: Path, width: int,
                                                                   height: int) -> None:
    path = tmp_path / "bouncing_ball.json"
    shutil.copy(EXAMPLES / "bouncing_ball.json", path)
    # the page as it is before its script runs: its module (the bundle of main.js) held back until
    # the boxes are measured
    held: list[Any] = []
    from motioncurves.editor.server import ServerThread, bind, create_app, url_for
    sock = bind(0)
    port = sock.getsockname()[1]
    server = ServerThread(create_app(path, "browser-test-token", port=port), sock).start()
    page = browser.new_page(viewport={"width": width, "height": height})
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.route("**/static/vendor/page.bundle.js", lambda route: held.append(route))
        page.goto(url_for(port, "browser-test-token") + "&preview=0", wait_until="commit")
        # parsed, styled, and the page's module asked for (and held)
        page.wait_for_function("""() => document.readyState !== 'loading' && document.styleSheets.length >= 3
          && document.fonts.status === 'loaded'""")
        while not held:
            page.wait_for_timeout(20)  # polls for the request of the module, a condition, not a time
        before = page.evaluate(_BOXES)
        held[0].continue_()
        page.wait_for_function("() => !!(window.mcEditor && window.mcEditor.ready)")
        page.evaluate("() => window.mcEditor.idle()")
        ready = page.evaluate(_BOXES)
        assert ready == before, ("the page getting ready moved toolbar buttons", _moved(before, ready))
        play = ready["btn-play"]
        page.mouse.click(play[0] + play[2] / 2, play[1] + play[3] / 2)
        page.wait_for_function("() => !!window.mcEditor.timeline.playing")
        # the counter shows the playback rate from its first update (and every 250 ms after)
        page.wait_for_function("() => document.getElementById('fc-rate').textContent.includes('\\u25b6')")
        page.wait_for_function("() => / fps/.test(document.getElementById('fc-rate').textContent)")
        playing = page.evaluate(_BOXES)
        assert playing == ready, ("starting playback moved toolbar buttons", _moved(ready, playing))
        # a frame counter as full as it gets: a fast rate, many dropped frames, a fractional frame
        # (written and measured in one task, before the counter's next update rewrites it)
        full = page.evaluate("""() => { const t = (id, s) => { document.getElementById(id).textContent = s; };
          t('fc-frame', '12345.25'); t('fc-range', '-1000\u201310000 preview');
          t('fc-rate', '\u25b6 \u22124\u00d7 59.9 fps \u00b7 99999 dropped'); return (BOXES)(); }""".replace(
            "BOXES", _BOXES))
        assert full == ready, ("a full frame counter moved toolbar buttons", _moved(ready, full))
        page.mouse.click(play[0] + play[2] / 2, play[1] + play[3] / 2)  # the second click stops it
        page.wait_for_function("() => !window.mcEditor.timeline.playing")
        stopped = page.evaluate(_BOXES)
        assert stopped == ready, ("stopping playback moved toolbar buttons", _moved(ready, stopped))
        # an edit: the unsaved-changes dot shows, and nothing moves
        page.evaluate("() => window.mcEditor.app.setPlayhead(3.25)")
        page.evaluate("() => window.mcEditor.idle()")
        page.keyboard.press("Control+a")
        page.keyboard.press("Delete")
        page.wait_for_function("() => !document.getElementById('dirty').hidden")
        page.evaluate("() => window.mcEditor.idle()")
        edited = page.evaluate(_BOXES)
        assert edited == ready, ("an edit (the dirty dot) moved toolbar buttons", _moved(ready, edited))
    finally:
        page.close()
        server.stop()
    assert not errors, errors


def _moved(a: dict[str, list[float]], b: dict[str, list[float]]) -> dict[str, tuple[Any, Any]]:
    return {k: (a.get(k), b.get(k)) for k in set(a) | set(b) if a.get(k) != b.get(k)}
