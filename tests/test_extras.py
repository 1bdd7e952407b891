"""Optional dependencies: the core imports none of them, and a feature whose extra is missing
says so in one line naming ``pip install 'motioncurves[EXTRA]'`` (CLI exit 1, library
:class:`motioncurves.errors.MissingExtra`). Missing packages are simulated by hiding them from
the import system (``sys.modules[name] = None``); tests/test_install.py installs the core alone
for real."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import motioncurves as mc
import motioncurves.plot
from motioncurves import batch
from motioncurves.cli import main
from motioncurves.errors import MissingExtra, require

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = Path(mc.__file__).parent / "examples" / "bouncing_ball.json"
OPTIONAL = ("matplotlib", "pygltflib", "dask", "distributed", "starlette", "uvicorn", "websockets", "pxr", "ufbx",
            "anywidget", "numba", "sphinx")


def hide(monkeypatch: pytest.MonkeyPatch, *names: str) -> None:
    """Make ``import NAME`` (and its submodules) fail as if NAME were not installed."""
    for mod in list(sys.modules):
        if mod.split(".")[0] in names:
            monkeypatch.delitem(sys.modules, mod)
    for name in names:
        monkeypatch.setitem(sys.modules, name, None)


def one_line_naming(err: str, extra: str) -> None:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert f"pip install 'motioncurves[{extra}]'" in lines[0], err
    assert "Traceback" not in err


def test_import_and_cli_start_import_no_optional_dependency() -> None:
    code = ("import sys, motioncurves\nfrom motioncurves import cli\ncli.build_parser()\n"
            f"print(sorted({{m.split('.')[0] for m in sys.modules}} & set({OPTIONAL!r})))")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                         env={"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin"})
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "[]"


def test_require_raises_missing_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    hide(monkeypatch, "matplotlib")
    with pytest.raises(MissingExtra) as e:
        require("matplotlib", "plot", "plotting")
    assert isinstance(e.value, ImportError) and e.value.extra == "plot" and e.value.name == "matplotlib"
    assert str(e.value) == "plotting needs matplotlib, which is not installed: pip install 'motioncurves[plot]'"
    with pytest.raises(MissingExtra):
        mc.plot.plot_clip(mc.load(EXAMPLE))  # the library raises it too


@pytest.mark.parametrize(("hidden", "extra", "argv"), [
    (("matplotlib",), "plot", ["plot", str(EXAMPLE), "-o", "{tmp}/ball.png"]),
    (("matplotlib",), "plot", ["report", str(EXAMPLE), "--plot", "{tmp}/report.png"]),
    (("starlette", "uvicorn", "websockets"), "editor", ["edit", "{tmp}/new.json", "--no-browser"]),
    (("pygltflib",), "gltf", ["convert", "{tmp}/in.gltf", "{tmp}/out.json"]),
    (("pygltflib",), "gltf", ["convert", str(EXAMPLE), "{tmp}/out.glb"]),  # writing reads the file back
    (("pxr",), "usd", ["convert", str(EXAMPLE), "{tmp}/out.usda"]),
    (("ufbx",), "fbx", ["convert", "{tmp}/in.fbx", "{tmp}/out.json"]),
    (("dask", "distributed"), "batch", ["check", str(EXAMPLE), str(EXAMPLE), "--scheduler", "tcp://127.0.0.1:1"]),
])
def test_cli_names_the_missing_extra(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                     capsys: pytest.CaptureFixture[str], hidden: tuple[str, ...], extra: str,
                                     argv: list[str]) -> None:
    (tmp_path / "in.gltf").write_text('{"asset": {"version": "2.0"}}')
    (tmp_path / "in.fbx").write_bytes(b"Kaydara FBX Binary  \x00\x1a\x00" + bytes(100))
    hide(monkeypatch, *hidden)
    code = main([a.replace("{tmp}", str(tmp_path)) for a in argv])
    err = capsys.readouterr().err
    assert code == 1, err
    one_line_naming(err, extra)
    assert not any(p.name.startswith(("out", "ball", "report", "new")) for p in tmp_path.iterdir())
    if argv[-1].endswith(".glb"):
        assert "writing glTF" in err  # not "reading": the user asked to write


def test_many_inputs_run_on_a_local_pool_without_dask(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    ins = []
    for i in range(3):
        ins.append(tmp_path / "in" / f"clip{i}.json")
        ins[-1].parent.mkdir(exist_ok=True)
        shutil.copyfile(EXAMPLE, ins[-1])
    (tmp_path / "in" / "bad.json").write_text('{"motioncurves": 1, "channels": 3}')
    hide(monkeypatch, "dask", "distributed")  # the local pool needs neither
    monkeypatch.setattr(batch, "_run_dask", lambda *a, **k: pytest.fail("Dask used"))
    code = main(["convert", str(tmp_path / "in"), "--out-dir", str(tmp_path / "out"), "--workers", "2",
                 "--summary", str(tmp_path / "summary.json")])
    assert code == 1  # the bad input; the others are converted
    import json

    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["scheduler"] == "local process pool"
    status = {Path(r["input"]).name: r["status"] for r in summary["files"]}
    assert status == {"clip0.json": "ok", "clip1.json": "ok", "clip2.json": "ok", "bad.json": "error"}
    for p in ins:
        assert mc.load(tmp_path / "out" / p.name).names == mc.load(p).names
