"""The documentation site builds with warnings as errors, and no internal link of it is broken.

Runs the one documented command, ``python -m sphinx -W docs docs/_build`` (into a temporary
folder), which executes the gallery (``docs/gallery/*.py``) and writes one API page per public
module, then checks every ``href``/``src`` of the built HTML that points inside the site: the
file exists and, for ``page.html#anchor``, the page has an element with that id. Sphinx's own
``linkcheck`` builder is for external links; this is the internal counterpart.

Also checks the hand-written format page against the JSON Schema: every field and every enumerated
value the schema defines is named on ``docs/format.md``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"

pytest.importorskip("sphinx", reason="Sphinx is in the [docs] extra")
pytest.importorskip("sphinx_gallery", reason="sphinx-gallery is in the [docs] extra")


class _Links(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key) and (key == "id" or tag == "a"):
                self.ids.add(str(a[key]))
        for key in ("href", "src"):
            if a.get(key) and tag in ("a", "img", "link", "script", "source", "iframe"):
                self.links.append(str(a[key]))


def _parse(path: Path) -> _Links:
    p = _Links()
    p.feed(path.read_text(encoding="utf-8", errors="replace"))
    return p


def broken_internal_links(site: Path) -> list[str]:
    """``page: link`` for every internal link of the built site that leads nowhere."""
    site = site.resolve()
    # the pages of the site; _static holds the theme's files (one is a Jinja template named .html)
    pages = {path.resolve(): _parse(path) for path in site.rglob("*.html")
             if "_static" not in path.relative_to(site).parts}
    broken = []
    for page, parsed in pages.items():
        for link in parsed.links:
            parts = urlsplit(link)
            if parts.scheme or link.startswith("//"):
                continue  # external (http, https, mailto, data, javascript)
            target = page if not parts.path else (page.parent / unquote(parts.path)).resolve()
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                broken.append(f"{page.relative_to(site)}: {link} (no such file)")
                continue
            if parts.fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else _parse(target).ids
                if unquote(parts.fragment) not in ids:
                    broken.append(f"{page.relative_to(site)}: {link} (no such anchor)")
    return broken


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("docs") / "html"
    path = str(ROOT / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")
    env = dict(os.environ, MPLBACKEND="agg", PYTHONPATH=path)
    proc = subprocess.run([sys.executable, "-m", "sphinx", "-W", "-q", "-j", "1", str(DOCS), str(out)],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"sphinx -W failed:\n{proc.stderr[-6000:]}\n{proc.stdout[-2000:]}"
    return out


def test_docs_build_with_warnings_as_errors(site: Path) -> None:
    sys.path.insert(0, str(DOCS))
    import publicapi

    for module in publicapi.public_modules():
        assert (site / "api" / f"{module}.html").exists(), f"no API page for {module}"
    gallery = sorted(p.stem for p in (DOCS / "gallery").glob("plot_*.py"))
    assert len(gallery) >= 10
    for stem in gallery:
        page = site / "auto_examples" / f"{stem}.html"
        assert page.exists(), stem
        images = [link for link in _parse(page).links if "sphx_glr_" + stem in link and link.endswith(".png")]
        assert images, f"gallery example {stem} drew no figure"
    index = (site / "auto_examples" / "index.html").read_text(encoding="utf-8")
    assert all(f"{stem}.html" in index for stem in gallery)
    for page in ("format", "editing", "interchange", "editor", "museum", "architecture", "performance"):
        assert (site / f"{page}.html").exists(), page
    assert (site / "reference" / "schema.html").exists()


def test_built_site_has_no_broken_internal_links(site: Path) -> None:
    broken = broken_internal_links(site)
    assert not broken, "\n".join(broken[:40])


def test_link_check_finds_a_broken_link(tmp_path: Path) -> None:
    (tmp_path / "a.html").write_text('<a id="top" href="b.html#there">b</a><a href="#top">up</a>'
                                     '<a href="https://example.org/x">out</a><img src="missing.png">')
    (tmp_path / "b.html").write_text('<p id="here">b</p>')
    assert broken_internal_links(tmp_path) == ["a.html: b.html#there (no such anchor)",
                                               "a.html: missing.png (no such file)"]


def _schema_names(spec: object, fields: set[str], values: set[str]) -> None:
    if isinstance(spec, dict):
        for name, sub in spec.get("properties", {}).items():
            fields.add(name)
            _schema_names(sub, fields, values)
        for value in spec.get("enum", ()):
            values.add(json.dumps(value).strip('"'))
        for key, sub in spec.items():
            if key != "properties":
                _schema_names(sub, fields, values)
    elif isinstance(spec, list):
        for sub in spec:
            _schema_names(sub, fields, values)


def test_format_page_names_every_field_and_value_of_the_schema() -> None:
    schema = json.loads((ROOT / "src" / "motioncurves" / "schema" / "motioncurves-1.schema.json").read_text())
    fields: set[str] = set()
    values: set[str] = set()
    _schema_names(schema, fields, values)
    page = (DOCS / "format.md").read_text(encoding="utf-8")
    absent_fields = sorted(f for f in fields if f"`{f}`" not in page and f'"{f}"' not in page)
    absent_values = sorted(v for v in values if v not in page)
    assert not absent_fields, f"fields of the schema missing from docs/format.md: {absent_fields}"
    assert not absent_values, f"enumerated values of the schema missing from docs/format.md: {absent_values}"
