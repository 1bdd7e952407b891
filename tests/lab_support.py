"""A real JupyterLab (or Notebook 7) on 127.0.0.1 driven in headless Chromium (Playwright): the
notebook widget's test (tests/test_widget_jupyterlab.py, in both) and benchmark
(benchmarks/bench_widget.py) share it.

:class:`Lab` starts the server (a token; its own config, data, runtime, settings and workspace
folders under ``root``; no build check, no language servers, no update check or news, the
front-end plugins a notebook does not need disabled), opens a notebook in a page and runs its
cells as a user does: click into the cell, Shift+Enter. Notebook 7 (``app="notebook"``) is
built from JupyterLab's components: the same cells, prompts, execution indicator, dialogs and
page configuration; only the server's module and the notebook's address differ. Every wait is on
a condition of the page or the server (the kernel idle, the cell active, its prompt changed),
never a fixed sleep; a JupyterLab dialog that would take the click is answered first and its
text printed. A timeout says what it waited for and leaves a screenshot, the page's errors and
the server's log.
"""

from __future__ import annotations

import contextlib
import json
import os
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path
from typing import Any

#: JupyterLab's front-end plugins a notebook does not need (each took 9-10 s to activate in
#: headless Chromium on 2 busy cores).
UNUSED_LAB_PLUGINS = ("@jupyterlab/debugger-extension", "@jupyterlab/extensionmanager-extension",
                      "@jupyterlab/celltags-extension",
                      "@jupyterlab/pluginmanager-extension", "@jupyterlab/inspector-extension",
                      "@jupyterlab/logconsole-extension", "@jupyterlab/running-extension",
                      "@jupyterlab/mermaid-extension", "@jupyterlab/mathjax-extension",
                      "@jupyterlab/workspaces-extension")

CELLS = ".jp-Notebook .jp-Cell"


class LabError(AssertionError):
    """A wait on JupyterLab timed out or the server did not start (with what to look at)."""


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def write_notebook(path: Path, sources: list[str]) -> None:
    """A notebook of code cells (Python 3 kernel)."""
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(s) for s in sources]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)


#: What differs between the two front ends: the server's module and the notebook's address (the
#: kernel's execution indicator, ``.jp-Notebook-ExecutionIndicator``, is in JupyterLab's status
#: bar and in Notebook 7's notebook toolbar).
APPS = {"lab": {"module": "jupyterlab", "path": "lab/tree"},
        "notebook": {"module": "notebook", "path": "notebooks"}}

#: Page errors of the front end's own code, seen on a notebook without any widget, so not ours:
#: (app, message, the folder every frame of its stack is in). Notebook 7.7.0 (JupyterLab 4.7.0's
#: shortcuts plugin, as bundled in ``notebook_core.*.js``) reads the shortcuts plugin's schema in
#: its ``pluginChanged`` handler before that plugin's settings are loaded.
UPSTREAM_ERRORS = (("notebook", "Cannot read properties of undefined (reading 'schema')", "/static/notebook/"),)


def upstream(app: str, message: str, stack: str) -> bool:
    """Whether a page error is one of :data:`UPSTREAM_ERRORS`: its message, and every frame of its
    stack that has a source (not ``at async Promise.all``) in the front end's own bundles."""
    frames = [line for line in stack.splitlines() if line.strip().startswith("at ") and "://" in line]
    return any(app == a and message == m and bool(frames) and all(where in f for f in frames)
               for a, m, where in UPSTREAM_ERRORS)


class Lab:
    """A JupyterLab server on ``root`` (started by :meth:`start`, stopped by :meth:`stop`) and
    one page on a notebook of it (:meth:`open`).

    ``src``: a folder put first on the kernel's PYTHONPATH (the motioncurves under test);
    ``app``: ``"lab"`` (JupyterLab) or ``"notebook"`` (Notebook 7)."""

    def __init__(self, root: Path, token: str, src: str, app: str = "lab") -> None:
        if app not in APPS:
            raise ValueError(f"app must be one of {sorted(APPS)}, not {app!r}")
        self.root, self.token, self.src, self.app = root, token, src, app
        self.port = free_port()
        self.proc: subprocess.Popen[bytes] | None = None
        self.page: Any = None
        self.errors: list[str] = []
        self.upstream_errors: list[str] = []  # (UPSTREAM_ERRORS: not failures of ours)
        self.console: list[str] = []
        self.dialogs: list[str] = []

    # -- the server ---------------------------------------------------------------------------
    def start(self) -> Lab:
        root = self.root
        env = {**os.environ, "PYTHONPATH": os.pathsep.join([self.src, os.environ.get("PYTHONPATH", "")]),
               "JUPYTER_CONFIG_DIR": str(root / ".config"), "JUPYTER_RUNTIME_DIR": str(root / ".runtime"),
               "JUPYTERLAB_WORKSPACES_DIR": str(root / ".workspaces"),
               "JUPYTERLAB_SETTINGS_DIR": str(root / ".settings")}
        # no news prompt, no update check: nothing but the notebook on the page
        settings = root / ".settings" / "@jupyterlab" / "apputils-extension"
        settings.mkdir(parents=True, exist_ok=True)
        (settings / "notification.jupyterlab-settings").write_text(
            json.dumps({"fetchNews": "false", "checkForUpdates": False}))
        # what a notebook does not use is not loaded: the build check (the server hashes the
        # app's files, ~25 s of CPU on a loaded machine), the language servers, the plugins above
        (root / ".config" / "labconfig").mkdir(parents=True, exist_ok=True)
        (root / ".config" / "labconfig" / "page_config.json").write_text(json.dumps(
            {"buildCheck": False, "buildAvailable": False,
             "disabledExtensions": dict.fromkeys(UNUSED_LAB_PLUGINS, True)}))
        (root / ".config" / "jupyter_server_config.json").write_text(
            json.dumps({"ServerApp": {"jpserver_extensions": {"jupyter_lsp": False}}}))
        cmd = [sys.executable, "-m", APPS[self.app]["module"], "--no-browser", "--ServerApp.ip=127.0.0.1",
               f"--ServerApp.port={self.port}", f"--IdentityProvider.token={self.token}",
               f"--ServerApp.root_dir={root}", "--ServerApp.port_retries=0", "--ServerApp.allow_root=True",
               "--ServerApp.terminals_enabled=False"]
        if self.app == "lab":
            cmd.append("--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate")
        self.log = open(root / "lab.log", "w")  # noqa: SIM115 - closed by stop()
        self.proc = subprocess.Popen(cmd, cwd=root, env=env, stdout=self.log, stderr=subprocess.STDOUT)
        return self

    def wait_started(self, timeout: float = 90.0) -> None:
        """Until the server answers its status request (its imports take ~20 s on a busy machine)."""
        assert self.proc is not None
        deadline = time.monotonic() + timeout
        while True:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{self.port}/api/status?token={self.token}",
                                            timeout=2) as r:
                    if r.status == 200:
                        return
            except OSError:
                pass
            if self.proc.poll() is not None or time.monotonic() > deadline:
                raise LabError(f"{self.app} did not start:\n" + (self.root / "lab.log").read_text()[-3000:])
            time.sleep(0.2)  # (the server is polled: it has no event to wait on)

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.terminate()
            with contextlib.suppress(subprocess.TimeoutExpired):
                self.proc.wait(10)
            if self.proc.poll() is None:
                self.proc.kill()
            self.log.close()
            self.proc = None

    # -- the page -----------------------------------------------------------------------------
    def open(self, browser: Any, notebook: str, viewport: dict[str, int] | None = None) -> Any:
        """A page on ``notebook`` (a path under root), its errors and warnings kept."""
        page = browser.new_page(viewport=viewport or {"width": 1600, "height": 1000})
        page.on("pageerror", lambda e: (self.upstream_errors if upstream(self.app, e.message, e.stack or "")
                                        else self.errors).append(str(e)))
        page.on("console", lambda m: self.console.append(f"{m.type}: {m.text[:300]}")
                if m.type in ("error", "warning") else None)
        self.wait_started()
        # (the notebook's cells are waited for, not the page's load event)
        page.goto(f"http://127.0.0.1:{self.port}/{APPS[self.app]['path']}/{notebook}?token={self.token}",
                  wait_until="commit", timeout=90_000)
        self.page = page
        return page

    def wait_notebook(self, cells: int, timeout: float = 120.0) -> None:
        """Until the notebook shows ``cells`` cells and its kernel is idle (the notebook's
        execution indicator), so that a cell run starts at once."""
        self.wait_for(f"() => document.querySelectorAll({CELLS!r}).length >= {cells}", "the notebook", timeout)
        self.wait_for("() => !!document.querySelector(\".jp-Notebook-ExecutionIndicator[data-status='idle']\")",
                      "an idle kernel", timeout)

    def wait_for(self, expression: str, what: str, timeout: float = 60.0, frame: Any = None, arg: Any = None) -> Any:
        """Until the page's (or ``frame``'s) ``expression`` is truthy; its value."""
        target = frame if frame is not None else self.page
        try:
            return target.wait_for_function(expression, arg=arg, timeout=timeout * 1000, polling=50).json_value()
        except Exception as e:
            if type(e).__name__ != "TimeoutError":
                raise
            raise LabError(f"timed out waiting for {what}" + self.diagnosis()) from None

    def diagnosis(self) -> str:
        """What a timeout leaves to look at: a screenshot, the page's errors, the server's log."""
        shot = self.root / "timeout.png"
        with contextlib.suppress(Exception):
            self.page.screenshot(path=str(shot))
        log = (self.root / "lab.log").read_text(errors="replace")[-2500:]
        return (f"\nscreenshot: {shot}\ndialogs: {self.dialogs}\npage errors: {self.errors[-10:]}"
                f"\nconsole: {self.console[-15:]}\njupyter server log (end):\n{log}")

    def dismiss_dialogs(self) -> None:
        """Answer a JupyterLab dialog that would take the click (seen under load: a modal
        ``.jp-Dialog`` over the notebook, e.g. the kernel's or the notebook's trust question) with
        its default button, as a user does, or Escape when it has none; its text is printed."""
        page = self.page
        for _ in range(5):
            dialog = page.locator(".jp-Dialog")
            if dialog.count() == 0:
                return
            text = " ".join(str(dialog.first.inner_text()).split())[:300]
            self.dialogs.append(text)
            print("JupyterLab dialog:", text)
            accept = dialog.first.locator(".jp-Dialog-button.jp-mod-accept")
            if accept.count():
                accept.first.click()
            else:
                page.keyboard.press("Escape")
            with contextlib.suppress(Exception):  # (another dialog may follow: the loop looks again)
                dialog.first.wait_for(state="detached", timeout=10_000)

    def prompt(self, index: int) -> str:
        return str(self.page.locator(CELLS).nth(index).locator(".jp-InputPrompt").inner_text()).strip()

    def run_cell(self, index: int, timeout: float = 60.0) -> None:
        """Run cell ``index`` as a user does: click into it until it is the active cell with its
        editor focused, then Shift+Enter; again only if the keys went nowhere. Only the cell's
        prompt tells that it runs (``[*]`` as soon as the run is asked for, then ``[n]``): the next
        cell becoming active does not, since JupyterLab moves on even when the run is never sent
        (seen in CI: the keys moved to the next cell while the first stayed ``[ ]``)."""
        page = self.page
        cell = page.locator(CELLS).nth(index)
        before = self.prompt(index)
        ran = (f"(before) => {{ const c = document.querySelectorAll({CELLS!r})[{index}];"
               " const p = c.querySelector('.jp-InputPrompt').innerText.trim();"
               " return p !== before && /[*0-9]/.test(p); }")
        focused = (f"() => {{ const c = document.querySelectorAll({CELLS!r})[{index}];"
                   " return c.classList.contains('jp-mod-active') && !!c.querySelector('.cm-editor.cm-focused'); }")
        deadline = time.monotonic() + timeout
        pressed = False
        while time.monotonic() < deadline:
            self.dismiss_dialogs()
            if pressed and page.evaluate(ran, before):  # (it did run, late: never run it twice)
                return
            cell.locator(".jp-InputArea-editor").click()
            try:
                page.wait_for_function(focused, timeout=5_000, polling=50)
            except Exception as e:  # noqa: BLE001 - not focused yet: a dialog, or the editor not set up
                if type(e).__name__ != "TimeoutError":
                    raise
                continue
            page.keyboard.press("Shift+Enter")
            pressed = True
            try:
                page.wait_for_function(ran, arg=before, timeout=10_000, polling=50)
                return
            except Exception as e:  # noqa: BLE001 - the keys went nowhere: again
                if type(e).__name__ != "TimeoutError":
                    raise
        raise LabError(f"cell {index} did not start running (its prompt stays {before!r})" + self.diagnosis())

    def output(self, index: int, prefix: str) -> str:
        """The text after ``prefix`` in cell ``index``'s outputs ("" while there is none)."""
        out = self.page.locator(CELLS).nth(index).locator(".jp-OutputArea-output")
        for i in range(out.count()):
            text = out.nth(i).inner_text()
            if prefix in text:
                return str(text[text.index(prefix) + len(prefix):].strip())
        return ""

    def wait_output(self, index: int, prefix: str, timeout: float = 60.0) -> str:
        """Until cell ``index`` prints ``prefix``; the text after it."""
        self.wait_for(f"(p) => [...document.querySelectorAll({CELLS!r})[{index}]"
                      ".querySelectorAll('.jp-OutputArea-output')].some((o) => o.innerText.includes(p))",
                      f"cell {index}'s output {prefix!r}", timeout, arg=prefix)
        return self.output(index, prefix)

    def widget_frame(self, timeout: float = 90.0, nth: int = 0) -> tuple[Any, Any]:
        """The ``nth`` widget's frame element and frame, once its editor is ready."""
        self.wait_for(f"() => document.querySelectorAll('iframe.motioncurves-editor').length > {nth}",
                      "the widget's frame", timeout)
        el = self.page.query_selector_all("iframe.motioncurves-editor")[nth]
        frame = el.content_frame()
        self.wait_for("() => !!(window.mcEditor && window.mcEditor.ready)", "the editor", timeout, frame=frame)
        return el, frame
