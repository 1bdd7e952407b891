"""``motioncurves edit``'s start: the URL is printed and the page served while the file is read
(the browser loads the page meanwhile), the page's document waits for the file, nothing heavy
(scipy, numba, matplotlib, dask) is imported before the first document, and a file that cannot
be read still ends the command with its one-line error and exit status 1.

No timing: the file's reading is held back by a gate (a file the test creates) so that what must
happen before it can be checked as a condition."""

from __future__ import annotations

import json
import os
import select
import subprocess
import sys
import threading
import urllib.request
from pathlib import Path
from typing import Any

import motioncurves as mc

#: Run as ``python -c SCRIPT FILE GATE``: the editor command, its file read once GATE exists,
#: and the heavy modules loaded when the first document is built, said on stderr.
SCRIPT = r"""
import os, sys, time
from motioncurves.editor import service, session
gate = sys.argv[2]
read = session.EditorSession._read
def held(self):
    while not os.path.exists(gate):
        time.sleep(0.01)
    return read(self)
session.EditorSession._read = held
document = service.EditorService.document
def told(self):
    heavy = sorted(m for m in sys.modules if m.split(".")[0] in ("scipy", "numba", "matplotlib", "dask", "llvmlite"))
    print("heavy modules: " + ",".join(heavy), file=sys.stderr, flush=True)
    return document(self)
service.EditorService.document = told
from motioncurves.cli import main
sys.exit(main(["edit", sys.argv[1], "--no-browser"]))
"""


def _env() -> dict[str, str]:
    env = dict(os.environ)
    src = str(Path(mc.__file__).resolve().parents[1])
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _line(stream: Any, timeout: float) -> str:
    ready, _, _ = select.select([stream], [], [], timeout)
    return stream.readline() if ready else ""


def _get(url: str, token: str | None = None) -> tuple[int, bytes]:
    headers = {"Authorization": f"Bearer {token}"} if token else {}
    with urllib.request.urlopen(urllib.request.Request(url, headers=headers), timeout=60) as r:
        return r.status, r.read()


def test_the_page_is_served_while_the_file_is_read(tmp_path: Path) -> None:
    clip = tmp_path / "clip.json"
    clip.write_text(json.dumps({"motioncurves": 1, "fps": 24, "channels": {
        "ball.ty": {"keys": [{"t": 0, "v": 0}, {"t": 12, "v": 5}, {"t": 24, "v": 0}]}}}))
    gate = tmp_path / "gate"
    proc = subprocess.Popen([sys.executable, "-c", SCRIPT, str(clip), str(gate)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_env())
    try:
        assert proc.stdout is not None and proc.stderr is not None
        url = _line(proc.stdout, 60).strip()
        # (before the change, the URL came only once the file was read: never, with the gate shut)
        assert url.startswith("http://127.0.0.1:") and "/#token=" in url, url
        base, token = url.split("#token=", 1)
        status, page = _get(base)
        assert status == 200 and b"<canvas" in page
        status, js = _get(base + "static/js/main.js")
        assert status == 200 and b"boot" in js
        got: dict[str, Any] = {}

        def fetch() -> None:
            got["document"] = _get(base + "document", token)

        t = threading.Thread(target=fetch, daemon=True)
        t.start()
        assert "document" not in got and proc.poll() is None  # the file is not read yet: it waits
        gate.touch()
        t.join(60)
        status, body = got["document"]
        assert status == 200
        n = int.from_bytes(body[:4], "little")
        header = json.loads(body[4:4 + n])
        assert header["type"] == "document" and [c["name"] for c in header["channels"]] == ["ball.ty"]
        said = _line(proc.stderr, 60)
        assert said.startswith("heavy modules:"), said
        assert said.strip() == "heavy modules:", f"imported before the first document: {said}"
    finally:
        proc.terminate()
        proc.wait(20)


def test_a_file_that_cannot_be_read_ends_the_command_with_its_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"motioncurves": 1, "channels": {"a": {"keys": [{"t": 0}]}}}')
    before = bad.read_bytes()
    r = subprocess.run([sys.executable, "-m", "motioncurves", "edit", str(bad), "--no-browser"], capture_output=True,
                       text=True, env=_env(), timeout=120)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert lines[0].startswith("motioncurves edit: ") and "bad.json" in lines[0] and "channel a" in lines[0]
    assert bad.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.json"]  # no lock, no recovery copy left
