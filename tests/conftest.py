"""Shared test helpers: fixture data locations and loaders."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from editor_support import browser, open_editor  # noqa: F401 - the editor's browser-test fixtures

DATA = Path(__file__).parent / "data"
REFERENCE = DATA / "reference"
EXTERNAL = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "external"


def load_reference(name: str) -> dict[str, Any]:
    path = REFERENCE / name
    if not path.exists():
        pytest.skip(f"reference data {path} is missing")
    data = json.loads(path.read_text())
    return data if isinstance(data, dict) else {"cases": data}


def channel_doc(channel: dict[str, Any], fps: float = 24, time_unit: str = "frame") -> dict[str, Any]:
    """A one-channel motioncurves document around a fixture's channel object."""
    ch = {k: v for k, v in channel.items() if k not in ("time_unit", "fps")}
    return {"motioncurves": 1, "fps": channel.get("fps", fps), "time_unit": channel.get("time_unit", time_unit),
            "channels": {"c": ch}}
