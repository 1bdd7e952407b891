"""Helpers of the editor's browser tests: a served file and a real headless Chromium page on it.

``browser`` (module scope) launches the system Chromium through Playwright (skipped without
Playwright or ``/usr/bin/chromium``); ``open_editor(example)`` copies an example clip to the test's
tmp_path, serves it with the editor's app in a uvicorn thread on a free 127.0.0.1 port and opens a
page on it (:class:`Editor`). ``MC_EDITOR_SHOTS=DIR`` saves screenshots of the steps.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc

CHROMIUM = "/usr/bin/chromium"
EXAMPLES = Path(mc.__file__).parent / "examples"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1400, "height": 800}
SHOTS = os.environ.get("MC_EDITOR_SHOTS")


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (pip install playwright)")
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"no Chromium at {CHROMIUM} (apt-get install chromium)")
    pytest.importorskip("uvicorn")
    pytest.importorskip("starlette")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        yield b
        b.close()


class Editor:
    """One served file and one page on it (``same_server``: another page, a second tab, on the
    server of that Editor; ``preview``: with the 3-D preview, else the page opens without it)."""

    def __init__(self, browser: Any, path: Path, dpr: float = 1.0, same_server: Editor | None = None,
                 preview: bool = False) -> None:
        from motioncurves.editor.server import ServerThread, bind, create_app, url_for

        self.path = path
        self.token = "browser-test-token"
        self.owns_server = same_server is None
        if same_server is None:
            sock = bind(0)
            self.port = sock.getsockname()[1]
            self.server = ServerThread(create_app(path, self.token, port=self.port), sock).start()
        else:
            self.port, self.server = same_server.port, same_server.server
        # the graph's tests open the page without the 3-D preview (test_editor_preview.py has it)
        self.url = url_for(self.port, self.token) + ("" if preview else "&preview=0")
        self.page = browser.new_page(viewport=VIEWPORT, device_scale_factor=dpr)
        self.errors: list[str] = []
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.open()

    def open(self) -> None:
        self.page.goto(self.url)
        self.wait("() => !!(window.mcEditor && window.mcEditor.ready)")
        self.idle()

    def js(self, expr: str, arg: Any = None) -> Any:
        return self.page.evaluate(expr, arg)

    def wait(self, expr: str, arg: Any = None, timeout: float = 60.0) -> Any:
        """Poll the page until ``expr`` is truthy (its value), or fail after ``timeout`` seconds: a
        condition, never a fixed time. The default is generous (CI may share its cores with other
        work, which slows the page down many times); a condition that holds returns at once."""
        deadline = time.monotonic() + timeout
        while True:
            got = self.js(expr, arg)
            if got:
                return got
            if time.monotonic() > deadline:
                raise AssertionError(f"timed out waiting for {expr}; page errors: {self.errors}")
            time.sleep(0.02)

    def idle(self) -> None:
        self.js("() => window.mcEditor.idle()")

    def pos(self, expr: str, *args: Any) -> tuple[int, int]:
        p = self.js(f"(a) => window.mcEditor.{expr}(...a)", list(args))
        return round(p["x"]), round(p["y"])

    def set_view(self, fx0: float, sx: float, vy0: float, sy: float) -> None:
        self.js("(v) => window.mcEditor.setView(v)", {"fx0": fx0, "sx": sx, "vy0": vy0, "sy": sy})

    def log(self) -> list[dict[str, Any]]:
        return self.js("() => window.mcEditor.log()")

    def shot(self, name: str) -> None:
        if SHOTS:
            Path(SHOTS).mkdir(parents=True, exist_ok=True)
            self.page.screenshot(path=str(Path(SHOTS) / f"{name}.png"))

    def model(self, name: str, times: np.ndarray) -> np.ndarray:
        return np.array(self.js("([n, t]) => window.mcEditor.evaluate(n, t)", [name, [float(x) for x in times]]))

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.page.close()
        if self.owns_server:
            self.server.stop()


@pytest.fixture
def open_editor(browser: Any, tmp_path: Path) -> Iterator[Any]:
    editors: list[Editor] = []

    def open_(example: str, dpr: float = 1.0, same_server: Editor | None = None) -> Editor:
        dst = tmp_path / example
        if not dst.exists():
            shutil.copy(EXAMPLES / example, dst)
        ed = Editor(browser, dst, dpr, same_server)
        editors.append(ed)
        return ed

    yield open_
    errors = [e for ed in editors for e in ed.errors]
    for ed in sorted(editors, key=lambda e: e.owns_server):  # pages of a shared server first
        ed.close()
    assert not errors, errors


def _span(v: np.ndarray) -> float:
    span = float(np.ptp(v))
    return span if span > 0 else max(1.0, float(np.max(np.abs(v))))


def assert_model_matches(ed: Editor, clip: Any, times: np.ndarray) -> None:
    """The curves the page draws equal the engine within 1e-6 of each channel's value range."""
    vals = clip.sample(times)
    for j, name in enumerate(clip.names):
        got = ed.model(name, times)
        err = float(np.max(np.abs(got - vals[j])))
        assert err <= 1e-6 * _span(vals[j]), (name, err)


def cli_sample(path: Path, times: np.ndarray) -> dict[str, np.ndarray]:
    from motioncurves.cli import main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["sample", str(path), "--times=" + ",".join(repr(float(t)) for t in times)]) == 0
    doc = json.loads(buf.getvalue())
    return {k: np.array(v, dtype=float) for k, v in doc["channels"].items()}


