"""The notebook widget in a real JupyterLab, driven in headless Chromium by Playwright.

One JupyterLab server (127.0.0.1, a token, its own config, data and runtime folders under
tmp_path) and one notebook page serve both tests: the first cell shows ``mc.widget(clip)`` on the
bouncing ball; the tests drag a key in the widget and check ``w.clip`` in the kernel by running
another cell, and set ``w.time`` from Python and read the playhead back from the page.

Skipped when JupyterLab, anywidget, Playwright or /usr/bin/chromium is missing. Set
MC_EDITOR_SHOTS to a folder to save screenshots.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from editor_support import ARGS, CHROMIUM, EXAMPLES, SHOTS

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

#: JupyterLab's front-end plugins the test disables (none of them is needed to run a notebook).
UNUSED_LAB_PLUGINS = ("@jupyterlab/debugger-extension", "@jupyterlab/extensionmanager-extension",
                      "@jupyterlab/celltags-extension",
                      "@jupyterlab/pluginmanager-extension", "@jupyterlab/inspector-extension",
                      "@jupyterlab/logconsole-extension", "@jupyterlab/running-extension",
                      "@jupyterlab/mermaid-extension", "@jupyterlab/mathjax-extension",
                      "@jupyterlab/workspaces-extension")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module")
def lab(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Any]]:
    pytest.importorskip("jupyterlab", reason="JupyterLab is not installed (pip install jupyterlab)")
    pytest.importorskip("anywidget", reason="anywidget is not installed (pip install 'motioncurves[widget]')")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        pytest.skip("playwright is not installed (pip install playwright)")
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"no Chromium at {CHROMIUM} (apt-get install chromium)")
    import nbformat

    root = tmp_path_factory.mktemp("lab")
    shutil.copy(EXAMPLES / "bouncing_ball.json", root / "ball.json")
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(SETUP.format(path=str(root / "ball.json"))),
                nbformat.v4.new_code_cell(CHECK), nbformat.v4.new_code_cell(TIME)]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, root / "widget.ipynb")
    port = _free_port()
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([SRC, os.environ.get("PYTHONPATH", "")]),
           "JUPYTER_CONFIG_DIR": str(root / ".config"), "JUPYTER_RUNTIME_DIR": str(root / ".runtime"),
           "JUPYTERLAB_WORKSPACES_DIR": str(root / ".workspaces"), "JUPYTERLAB_SETTINGS_DIR": str(root / ".settings")}
    # no news prompt, no update check: nothing but the notebook on the page
    settings = root / ".settings" / "@jupyterlab" / "apputils-extension"
    settings.mkdir(parents=True)
    (settings / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    # what the test does not use is not loaded: the build check (the server hashes the app's
    # files, ~25 s of CPU on a loaded machine), the language servers, and the front end's plugins
    # that took 9-10 s each to activate in headless Chromium on 2 busy cores
    (root / ".config" / "labconfig").mkdir(parents=True)
    (root / ".config" / "labconfig" / "page_config.json").write_text(json.dumps(
        {"buildCheck": False, "buildAvailable": False, "disabledExtensions": dict.fromkeys(UNUSED_LAB_PLUGINS, True)}))
    (root / ".config" / "jupyter_server_config.json").write_text(
        json.dumps({"ServerApp": {"jpserver_extensions": {"jupyter_lsp": False}}}))
    cmd = [sys.executable, "-m", "jupyterlab", "--no-browser", "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={port}",
           f"--IdentityProvider.token={TOKEN}", f"--ServerApp.root_dir={root}", "--ServerApp.port_retries=0",
           "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate", "--ServerApp.allow_root=True",
           "--ServerApp.terminals_enabled=False"]
    log = open(root / "lab.log", "w")  # noqa: SIM115 - closed below
    proc = subprocess.Popen(cmd, cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        from playwright.sync_api import sync_playwright

        with sync_playwright() as p:
            # the browser starts while the server does (its imports take ~20 s on a busy machine)
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
            page = browser.new_page(viewport={"width": 1600, "height": 1000})
            errors: list[str] = []
            console: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.on("console", lambda m: console.append(f"{m.type}: {m.text[:300]}") if m.type in ("error", "warning")
                    else None)
            deadline = time.monotonic() + 90
            while True:
                try:
                    with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/status?token={TOKEN}", timeout=2) as r:
                        if r.status == 200:
                            break
                except OSError:
                    pass
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise AssertionError("JupyterLab did not start:\n" + (root / "lab.log").read_text()[-3000:])
                time.sleep(0.2)
            # (the notebook's cells are waited for below, not the page's load event)
            page.goto(f"http://127.0.0.1:{port}/lab/tree/widget.ipynb?token={TOKEN}", wait_until="commit",
                      timeout=90_000)
            yield {"page": page, "errors": errors, "console": console, "root": root}
            browser.close()
    finally:
        proc.terminate()
        with contextlib.suppress(subprocess.TimeoutExpired):
            proc.wait(10)
        if proc.poll() is None:
            proc.kill()
        log.close()


def _wait(fn: Any, what: str, timeout: float = 30.0, lab: dict[str, Any] | None = None) -> Any:
    deadline = time.monotonic() + timeout
    while True:
        got = fn()
        if got:
            return got
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}" + (_diagnosis(lab) if lab else ""))
        time.sleep(0.05)


def _diagnosis(lab: dict[str, Any]) -> str:
    """What a timeout leaves to look at: a screenshot, the page's errors and warnings, the server's log."""
    shot = lab["root"] / "timeout.png"
    with contextlib.suppress(Exception):
        lab["page"].screenshot(path=str(shot))
    log = (lab["root"] / "lab.log").read_text(errors="replace")[-2500:]
    return (f"\nscreenshot: {shot}\npage errors: {lab['errors'][-10:]}\nconsole: {lab['console'][-15:]}"
            f"\njupyter server log (end):\n{log}")


def _prompt(page: Any, index: int) -> str:
    return str(page.locator(".jp-Notebook .jp-Cell").nth(index).locator(".jp-InputPrompt").inner_text()).strip()


def _dismiss_dialogs(page: Any) -> None:
    """Answer a JupyterLab dialog that would take the click (seen under load: a modal
    ``.jp-Dialog`` over the notebook, e.g. the kernel's or the notebook's trust question) with its
    default button, as a user does, or Escape when it has none; its text is printed for the log."""
    for _ in range(3):
        dialog = page.locator(".jp-Dialog")
        if dialog.count() == 0:
            return
        print("JupyterLab dialog:", " ".join(str(dialog.first.inner_text()).split())[:300])
        accept = dialog.first.locator(".jp-Dialog-button.jp-mod-accept")
        if accept.count():
            accept.first.click()
        else:
            page.keyboard.press("Escape")
        time.sleep(0.5)


def _run_cell(page: Any, index: int) -> None:
    """Run the notebook's cell ``index`` as a user does: click into it, Shift+Enter; again if the
    keys went nowhere (the cell's prompt shows neither ``[*]`` nor a count: JupyterLab was still
    setting the editor up when the first ones came)."""
    cell = page.locator(".jp-Notebook .jp-Cell").nth(index)
    before = _prompt(page, index)
    for _ in range(3):
        _dismiss_dialogs(page)
        cell.locator(".jp-InputArea-editor").click()
        page.keyboard.press("Shift+Enter")
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            now = _prompt(page, index)
            if now != before and ("*" in now or any(c.isdigit() for c in now)):
                return
            time.sleep(0.1)
    raise AssertionError(f"cell {index} did not start running (its prompt stays {before!r})")


def _output(page: Any, index: int, prefix: str) -> str:
    cell = page.locator(".jp-Notebook .jp-Cell").nth(index)
    out = cell.locator(".jp-OutputArea-output")
    for i in range(out.count()):
        text = out.nth(i).inner_text()
        if prefix in text:
            return str(text[text.index(prefix) + len(prefix):].strip())
    return ""


@pytest.fixture(scope="module")
def shown(lab: dict[str, Any]) -> dict[str, Any]:
    """The first cell run: the widget in its output, its page ready."""
    page = lab["page"]
    _wait(lambda: page.locator(".jp-Notebook .jp-Cell").count() >= 3, "the notebook", 90, lab)
    # the kernel started and idle (the notebook's execution indicator), so the cell runs at once
    _wait(lambda: page.query_selector(".jp-Notebook-ExecutionIndicator[data-status='idle']"), "an idle kernel", 90, lab)
    _run_cell(page, 0)
    frame_el = _wait(lambda: page.query_selector("iframe.motioncurves-editor"), "the widget's frame", 60, lab)
    frame = _wait(lambda: frame_el.content_frame(), "the frame's document", 30, lab)
    _wait(lambda: frame.evaluate("() => !!(window.mcEditor && window.mcEditor.ready)"), "the editor", 60, lab)
    frame.evaluate("() => window.mcEditor.idle()")
    return {**lab, "frame": frame, "frame_el": frame_el}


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
    _wait(lambda: frame.evaluate("() => window.mcEditor.log().length") == 1, "the commit", 30, shown)
    frame.evaluate("() => window.mcEditor.idle()")
    commit = frame.evaluate("() => window.mcEditor.log()[0]")
    after = frame.evaluate("() => window.mcEditor.keys('ball.ty')[3]")
    assert after["v"] > before["v"] and after["t"] == before["t"], (before, after)
    _run_cell(page, 1)
    text = _wait(lambda: _output(page, 1, "CHECK "), "the check cell's output", 30, shown)
    if SHOTS:  # the picture in docs/widget.md: the edited key, the 3-D preview shown, the check's output
        Path(SHOTS).mkdir(parents=True, exist_ok=True)
        frame.evaluate("() => window.__mcPreview && window.__mcPreview.show(true)")
        page.wait_for_timeout(1500)
        page.screenshot(path=str(Path(SHOTS) / "widget-jupyterlab.png"))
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
    page, frame = shown["page"], shown["frame"]
    _run_cell(page, 2)
    _wait(lambda: frame.evaluate("() => window.mcEditor.timeline.frame") == 12.5, "the playhead at 12.5", 30, shown)
    assert frame.evaluate("() => document.getElementById('fc-frame').textContent").startswith("12.5")
    # mc.widget(..., layout="split"): the page opened with the graph above the dope sheet
    assert frame.evaluate("() => document.getElementById('views').dataset.layout") == "split"
    assert not shown["errors"], shown["errors"]
