"""The package as a user installs it: a wheel and an sdist built with ``python -m build``, the
wheel's contents, and the core alone (numpy, scipy, numba, tqdm) in a fresh virtual environment,
run from outside the checkout: import, load, sample, ``demo``, every verb in ``--help``, many
inputs without Dask, and the one-line message of verbs whose extra is absent.

Building takes 20-30 s here and installing 15-20 s (the dependencies come from pip's configured indexes and cache);
the tests skip when the package indexes cannot be reached.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

from motioncurves import __version__

ROOT = Path(__file__).resolve().parents[1]
CORE = {"numpy", "scipy", "numba", "tqdm"}
EXTRAS = {"editor", "plot", "batch", "gltf", "usd", "fbx", "widget", "docs", "all", "dev"}
OFFLINE = ("Could not find a version", "No matching distribution", "Failed to establish a new connection",
           "Temporary failure in name resolution", "Network is unreachable", "Max retries exceeded")


def _run(cmd: list[str], **kw: object) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, capture_output=True, text=True, timeout=900, **kw)  # type: ignore[call-overload,no-any-return]


def _clean_env() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV", "PYTHONHOME")
            and not k.startswith(("NUMBA_", "MOTIONCURVES_"))}


@pytest.fixture(scope="module")
def dist(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``python -m build``: the sdist, then the wheel built from the sdist."""
    pytest.importorskip("build", reason="the build package is not installed (it is in the [dev] extra)")
    out = tmp_path_factory.mktemp("dist")
    src = tmp_path_factory.mktemp("src") / "motioncurves"
    # a copy of the checkout's tracked files: the build must not depend on what lies around it
    files = _run(["git", "ls-files", "-z"], cwd=ROOT)
    if files.returncode != 0:
        pytest.skip("not a git checkout")
    for name in files.stdout.split("\0"):
        if name and (ROOT / name).is_file():
            (src / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, src / name)
    res = _run([sys.executable, "-m", "build", "--outdir", str(out), str(src)], env=_clean_env())
    if res.returncode != 0 and any(s in res.stdout + res.stderr for s in OFFLINE):
        pytest.skip("the package index is unreachable: " + (res.stdout + res.stderr).strip().splitlines()[-1])
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    return out


def _wheel(dist: Path) -> Path:
    (wheel,) = dist.glob("motioncurves-*.whl")
    return wheel


def test_wheel_and_sdist_hold_the_package_data(dist: Path) -> None:
    wheel = _wheel(dist)
    assert wheel.name.startswith(f"motioncurves-{__version__}-py3-none-any")
    names = set(zipfile.ZipFile(wheel).namelist())
    src = ROOT / "src" / "motioncurves"
    must = [p.relative_to(src.parent).as_posix() for pattern in
            ("editor/static/*.html", "editor/static/*.css", "editor/static/js/*.js", "schema/*.json",
             "examples/*.json") for p in src.glob(pattern)]
    assert len(must) > 10
    missing = sorted(set(must) - names)
    assert not missing, missing
    assert "motioncurves/py.typed" in names
    meta = zipfile.ZipFile(wheel).read(f"motioncurves-{__version__}.dist-info/METADATA").decode()
    core = {re.split(r"[<>=!~ ;\[]", line[len("Requires-Dist: "):])[0].lower()
            for line in meta.splitlines() if line.startswith("Requires-Dist:") and "extra ==" not in line}
    assert core == CORE, core
    extras = {line.split(":", 1)[1].strip() for line in meta.splitlines() if line.startswith("Provides-Extra:")}
    assert EXTRAS <= extras, extras
    (sdist,) = dist.glob("motioncurves-*.tar.gz")
    members = set(tarfile.open(sdist).getnames())
    top = f"motioncurves-{__version__}"
    for name in ("pyproject.toml", "README.md", "CHANGELOG.md", "src/motioncurves/schema/motioncurves-1.schema.json"):
        assert f"{top}/{name}" in members, name


def test_core_alone_in_a_fresh_venv(dist: Path, tmp_path: Path) -> None:
    venv = tmp_path / "venv"
    res = _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])  # (this pip installs into it)
    assert res.returncode == 0, res.stderr
    py = venv / "bin" / "python"
    env = _clean_env()
    pip = [sys.executable, "-m", "pip", "--python", str(py)]
    res = _run([*pip, "install", "--quiet", "--no-compile", str(_wheel(dist))], env=env)
    if res.returncode != 0 and any(s in res.stdout + res.stderr for s in OFFLINE):
        pytest.skip("the package index is unreachable: " + (res.stdout + res.stderr).strip().splitlines()[-1])
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    freeze = _run([*pip, "list", "--format", "json"], env=env)
    installed = {p["name"].lower() for p in json.loads(freeze.stdout)}
    for absent in ("matplotlib", "pygltflib", "dask", "distributed", "starlette", "uvicorn", "websockets",
                   "usd-core", "ufbx", "anywidget"):
        assert absent not in installed, absent
    assert CORE <= installed
    work = tmp_path / "work"  # outside the checkout
    work.mkdir()
    exe = venv / "bin" / "motioncurves"

    code = ("import motioncurves as mc, numpy as np\nfrom importlib import resources\n"
            "p = resources.files('motioncurves') / 'examples' / 'bouncing_ball.json'\n"
            "clip = mc.load(str(p))\nv = clip.sample(np.arange(0.0, 25.0))\n"
            "print(mc.__file__, v.shape, bool(np.isfinite(v).all()))")
    res = _run([str(py), "-c", code], env=env, cwd=work)
    assert res.returncode == 0, res.stderr
    where, shape = res.stdout.split()[0], " ".join(res.stdout.split()[1:])
    assert where.startswith(str(venv)) and shape == "(3, 25) True", res.stdout

    res = _run([str(exe), "demo"], env=env, cwd=work)
    assert res.returncode == 0, res.stderr
    assert "bouncing_ball.json: 3 channels" in res.stdout

    helptext = _run([str(exe), "--help"], env=env, cwd=work).stdout
    sys.path.insert(0, str(ROOT / "src"))
    from motioncurves.cli import build_parser

    verbs = build_parser()._subparsers._group_actions[0].choices  # type: ignore[union-attr]
    for verb in verbs:
        assert re.search(rf"^\s+{re.escape(verb)}\s", helptext, re.M), verb

    example = work / "ball.json"
    shutil.copyfile(ROOT / "src" / "motioncurves" / "examples" / "bouncing_ball.json", example)
    for argv, extra in ((["plot", str(example), "-o", "ball.png"], "plot"),
                        (["edit", str(example), "--no-browser"], "editor"),
                        (["convert", str(example), "ball.usda"], "usd")):
        res = _run([str(exe), *argv], env=env, cwd=work)
        assert res.returncode == 1, (argv, res.stdout, res.stderr)
        lines = res.stderr.strip().splitlines()
        assert len(lines) == 1 and f"pip install 'motioncurves[{extra}]'" in lines[0], (argv, res.stderr)
    assert not (work / "ball.png").exists() and not (work / "ball.usda").exists()
    # many inputs without Dask: a local process pool
    shutil.copyfile(example, work / "ball2.json")
    res = _run([str(exe), "check", str(example), str(work / "ball2.json"), "--summary", "s.json"], env=env, cwd=work)
    assert res.returncode == 0, res.stderr
    assert json.loads((work / "s.json").read_text())["scheduler"] == "local process pool"
