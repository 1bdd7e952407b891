"""The JavaScript shipped as package data (three.js for the editor's 3-D preview, the notebook
widget's module: the editor's page bundled with three.js, the server's page's module) is what the
project's build makes: `npm ci && npm run build` (pinned esbuild and three.js in
package-lock.json, js/build.mjs) in a scratch copy of the build's inputs, compared byte for byte
with the committed files. Skipped without npm (or when the npm registry cannot be reached)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
OFFLINE = ("ENOTFOUND", "ETIMEDOUT", "EAI_AGAIN", "ECONNREFUSED", "ECONNRESET", "network")


def _npm(args: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["npm", *args], cwd=cwd, capture_output=True, text=True, timeout=600)


def test_the_committed_bundles_are_what_npm_run_build_makes(tmp_path: Path) -> None:
    if shutil.which("npm") is None:
        pytest.skip("npm is not installed")
    if not (ROOT / "package-lock.json").is_file():
        pytest.skip("not a source checkout (no package-lock.json)")
    for name in ("package.json", "package-lock.json"):
        shutil.copy(ROOT / name, tmp_path / name)
    shutil.copytree(ROOT / "js", tmp_path / "js")
    # the front end's own modules, page and style sheets, for the notebook widget's bundle
    static = Path("src") / "motioncurves" / "editor" / "static"
    shutil.copytree(ROOT / static / "js", tmp_path / static / "js")
    for f in (ROOT / static).glob("*.*"):
        shutil.copy(f, tmp_path / static / f.name)
    ci = _npm(["ci", "--no-audit", "--no-fund"], tmp_path)
    if ci.returncode != 0:
        if any(code in ci.stderr for code in OFFLINE):
            pytest.skip(f"the npm registry cannot be reached: {ci.stderr.strip().splitlines()[-1]}")
        pytest.fail(f"npm ci failed:\n{ci.stderr}")
    out = tmp_path / "out"
    build = _npm(["run", "build", "--", "--out", str(out)], tmp_path)
    assert build.returncode == 0, build.stderr
    built = sorted(p.relative_to(out) for p in out.rglob("*") if p.is_file())
    assert Path("src/motioncurves/editor/static/vendor/three.bundle.js") in built
    assert Path("src/motioncurves/editor/static/vendor/three.LICENSE") in built
    assert Path("src/motioncurves/editor/static/vendor/widget.bundle.js") in built
    assert Path("src/motioncurves/editor/static/vendor/page.bundle.js") in built
    stale = [str(p) for p in built if (ROOT / p).read_bytes() != (out / p).read_bytes()]
    assert not stale, f"out of date (run `npm ci && npm run build` and commit): {stale}"
