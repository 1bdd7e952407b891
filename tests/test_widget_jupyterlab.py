"""The notebook widget in a real JupyterLab and in a real Notebook 7, driven in headless
Chromium by Playwright.

For each front end, one server (tests/lab_support.py: ``jupyter lab`` or ``jupyter notebook`` on
127.0.0.1, a token, its own config, data and runtime folders under tmp_path; every wait on a
condition of the page) and one notebook page serve both tests: the first cell shows
``mc.widget(clip)`` on the bouncing ball; the tests drag a key in the widget and check ``w.clip``
in the kernel by running another cell, and set ``w.time`` from Python and read the playhead back
from the page.

Skipped when JupyterLab (or, for Notebook 7, ``notebook``), anywidget, Playwright or
/usr/bin/chromium is missing. Set MC_EDITOR_SHOTS to a folder to save screenshots
(widget-jupyterlab.png, widget-notebook7.png).
"""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from editor_support import ARGS, CHROMIUM, EXAMPLES, SHOTS
from lab_support import Lab, write_notebook

import motioncurves as mc

TOKEN = "widget-test-token"
SRC = str(Path(mc.__file__).resolve().parents[1])

SETUP = """\
import json
import motioncurves as mc
clip0 = mc.load({path!r})
w = mc.widget(clip0, height=520, preview=False, layout="split")
heard = []
w.observe(lambda change: heard.append(change["new"]), "clip")
w"""

CHECK = """\
k = w.clip["ball.ty"].keys[3]
print("CHECK " + json.dumps({
    "t": k.t, "v": k.v, "heard": len(heard), "is_last_heard": bool(heard) and heard[-1] is w.clip,
    "others_kept": all(w.clip[n] is clip0[n] for n in clip0.names if n != "ball.ty"),
    "original_kept": clip0["ball.ty"].keys[3].v, "selection": {n: list(i) for n, i in w.selection.items()},
    "can_undo": w.session.state()["history"]["notebook"]["can_undo"],
}))"""

TIME = "w.time = 12.5"


#: the front ends: Lab's app, and the name of the screenshot's file
APPS = {"lab": "jupyterlab", "notebook": "notebook7"}


@pytest.fixture(scope="module", params=list(APPS), ids=list(APPS.values()))
def lab(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Lab]:
    app = request.param
    pytest.importorskip("jupyterlab", reason="JupyterLab is not installed (pip install jupyterlab)")
    if app == "notebook":
        pytest.importorskip("notebook", reason="Notebook 7 is not installed (pip install notebook)")
    pytest.importorskip("anywidget", reason="anywidget is not installed (pip install 'motioncurves[widget]')")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        pytest.skip("playwright is not installed (pip install playwright)")
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"no Chromium at {CHROMIUM} (apt-get install chromium)")
    root = tmp_path_factory.mktemp(APPS[app])
    shutil.copy(EXAMPLES / "bouncing_ball.json", root / "ball.json")
    write_notebook(root / "widget.ipynb", [SETUP.format(path=str(root / "ball.json")), CHECK, TIME])
    lab = Lab(root, TOKEN, SRC, app=app).start()
    try:
        from playwright.sync_api import sync_playwright

        with sync_playwright() as p:
            # the browser starts while the server does (its imports take ~20 s on a busy machine)
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
            lab.open(browser, "widget.ipynb")
            yield lab
            browser.close()
    finally:
        lab.stop()


@pytest.fixture(scope="module")
def shown(lab: Lab) -> dict[str, Any]:
    """The first cell run: the widget in its output, its page ready."""
    lab.wait_notebook(3, 120)
    lab.run_cell(0)
    frame_el, frame = lab.widget_frame(90)
    frame.evaluate("() => window.mcEditor.idle()")
    return {"lab": lab, "page": lab.page, "frame": frame, "frame_el": frame_el, "root": lab.root,
            "errors": lab.errors}


def _frame_to_page(shown: dict[str, Any], p: dict[str, float]) -> tuple[float, float]:
    box = shown["frame_el"].bounding_box()
    return box["x"] + p["x"], box["y"] + p["y"]


def test_dragging_a_key_in_the_widget_replaces_w_clip_in_the_kernel(shown: dict[str, Any]) -> None:
    page, frame = shown["page"], shown["frame"]
    before = frame.evaluate("() => window.mcEditor.keys('ball.ty')[3]")
    shown["frame_el"].scroll_into_view_if_needed()
    x, y = _frame_to_page(shown, frame.evaluate("() => window.mcEditor.keyPos('ball.ty', 3)"))
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x, y - 60, steps=6)
    page.mouse.up()
    lab = shown["lab"]
    lab.wait_for("() => window.mcEditor.log().length === 1", "the commit", 60, frame=frame)
    frame.evaluate("() => window.mcEditor.idle()")
    commit = frame.evaluate("() => window.mcEditor.log()[0]")
    after = frame.evaluate("() => window.mcEditor.keys('ball.ty')[3]")
    assert after["v"] > before["v"] and after["t"] == before["t"], (before, after)
    lab.run_cell(1)
    text = lab.wait_output(1, "CHECK ", 60)
    if SHOTS:  # the pictures in docs/widget.md: the edited key, the 3-D preview shown, the check's output
        Path(SHOTS).mkdir(parents=True, exist_ok=True)
        frame.evaluate("() => window.__mcPreview && window.__mcPreview.show(true)")
        frame.wait_for_function("() => !window.__mcPreview || window.__mcPreview.ready", timeout=60_000)
        page.screenshot(path=str(Path(SHOTS) / f"widget-{APPS[shown['lab'].app]}.png"))
        frame.evaluate("() => window.__mcPreview && window.__mcPreview.show(false)")
    got = json.loads(text)
    # the kernel's clip is the page's, and what the server's maths makes of the committed move
    from motioncurves import edit

    expected = edit.move_keys(mc.load(shown["root"] / "ball.json")["ball.ty"], [3], 0.0,
                                 commit["edit"]["channels"]["ball.ty"]["dv"])
    assert got["t"] == after["t"] == expected.keys[3].t
    assert got["v"] == pytest.approx(after["v"], abs=1e-12) and got["v"] == pytest.approx(expected.keys[3].v, abs=1e-12)
    assert got["heard"] == 1 and got["is_last_heard"] and got["others_kept"] and got["can_undo"]
    assert got["original_kept"] == before["v"]  # the clip given was not touched
    assert got["selection"] == {"ball.ty": [3]}
    assert not shown["errors"], shown["errors"]


def test_setting_w_time_in_python_moves_the_playhead_in_the_page(shown: dict[str, Any]) -> None:
    frame = shown["frame"]
    shown["lab"].run_cell(2)
    shown["lab"].wait_for("() => window.mcEditor.timeline.frame === 12.5", "the playhead at 12.5", 60, frame=frame)
    assert frame.evaluate("() => document.getElementById('fc-frame').textContent").startswith("12.5")
    # mc.widget(..., layout="split"): the page opened with the graph above the dope sheet
    assert frame.evaluate("() => document.getElementById('views').dataset.layout") == "split"
    assert not shown["errors"], shown["errors"]
