"""Sphinx configuration of the motioncurves documentation site.

Build it with ``python -m sphinx -W docs docs/_build`` (warnings are errors). Three kinds of pages
are written here at build time, from the code, so they cannot drift from it:

* ``api/*.rst``: one API reference page per public module (``publicapi.public_modules``);
* ``reference/schema.md``: the file-format reference generated from the JSON Schema;
* ``auto_examples/``: the executed gallery (sphinx-gallery, from ``gallery/*.py``).

Set ``MOTIONCURVES_DOCS_MATHJAX`` to a local ``MathJax.js`` (Debian's ``libjs-mathjax``:
``/usr/share/javascript/mathjax/MathJax.js``) to render the formulas offline; by default the
pages load MathJax from its CDN.
"""

from __future__ import annotations

import importlib
import inspect
import json
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(HERE))

import publicapi  # noqa: E402

import motioncurves  # noqa: E402

os.environ.setdefault("MPLBACKEND", "agg")

project = "motioncurves"
author = "the motioncurves developers"
copyright = "the motioncurves developers"
release = motioncurves.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "gallery/README.rst", "**/sg_execution_times.rst", "sg_execution_times.rst"]
templates_path: list[str] = []

# -- myst (the hand-written markdown pages) -----------------------------------------------------
myst_enable_extensions = ["dollarmath", "colon_fence"]
myst_heading_anchors = 4

# -- autodoc / numpydoc ---------------------------------------------------------------------------
autodoc_member_order = "bysource"
autodoc_typehints = "none"  # numpydoc's Parameters give the types; signatures stay readable
autodoc_default_options: dict[str, object] = {}  # each class page lists its own :members:
autosummary_generate = False
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_use_plots = False
numpydoc_validation_checks: set[str] = set()  # validated by tests/test_docstrings.py instead

# -- math -------------------------------------------------------------------------------------------
_mathjax = os.environ.get("MOTIONCURVES_DOCS_MATHJAX")
if _mathjax:
    mathjax_path = Path(_mathjax).resolve().as_uri() + "?config=TeX-AMS-MML_HTMLorMML"

# -- sphinx-gallery ---------------------------------------------------------------------------------
sphinx_gallery_conf = {
    "examples_dirs": "gallery",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "abort_on_example_error": True,
    "reset_modules": ("matplotlib",),
    "show_memory": False,
    "show_signature": False,
    "write_computation_times": False,
    "matplotlib_animations": False,
    "capture_repr": ("__repr__",),
    "image_scrapers": ("matplotlib", "gallery_scraper.motioncurves_figures"),
}

# -- HTML -------------------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"motioncurves {release}"
html_static_path: list[str] = []
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": [],
    "navbar_end": ["navbar-icon-links"],
}
html_show_sourcelink = False
html_copy_source = False


# -- pages written from the code --------------------------------------------------------------------


def _title(text: str, char: str = "=") -> str:
    return f"{text}\n{char * len(text)}\n"


def _api_pages() -> None:
    """One page per public module: its docstring, a summary table, then every public name."""
    out = HERE / "api"
    out.mkdir(exist_ok=True)
    modules = publicapi.public_modules()
    pages = []
    for modname in modules:
        module = importlib.import_module(modname)
        names = publicapi.public_names(module)
        lines = [f".. _api-{modname}:\n", _title(f"``{modname}``"), f".. automodule:: {modname}\n   :no-members:\n"]
        own, elsewhere, data = [], [], []
        for name in names:
            obj = getattr(module, name)
            home = getattr(obj, "__module__", modname) if (inspect.isfunction(obj) or inspect.isclass(obj)) else modname
            if inspect.ismodule(obj):
                elsewhere.append((name, obj.__name__, "mod"))
            elif home != modname and home in modules:
                elsewhere.append((name, f"{home}.{name}", "obj"))
            elif inspect.isfunction(obj) or inspect.isclass(obj):
                own.append((name, obj))
            else:
                data.append(name)
        if own:
            lines.append(".. autosummary::\n   :nosignatures:\n")
            lines += [f"   {name}" for name, _ in own]
            lines.append("")
        if elsewhere:
            lines.append(_title("Re-exported names", "-"))
            lines.append(".. list-table::\n   :header-rows: 0\n")
            for name, target, role in elsewhere:
                lines.append(f"   * - ``{modname}.{name}``\n     - :py:{role}:`{target}`")
            lines.append("")
        if own:
            lines.append(_title("Functions and classes", "-"))
        for name, obj in own:
            if inspect.isclass(obj):
                lines.append(f".. autoclass:: {modname}.{name}\n   :members:\n   :special-members: __call__\n   :show-inheritance:\n")
            else:
                lines.append(f".. autofunction:: {modname}.{name}\n")
        if data:
            lines.append(_title("Constants", "-"))
            for name in data:
                lines.append(f".. autodata:: {modname}.{name}\n   :no-value:\n")
        text = "\n".join(lines) + "\n"
        page = out / f"{modname}.rst"
        if not page.exists() or page.read_text(encoding="utf-8") != text:
            page.write_text(text, encoding="utf-8")
        pages.append(modname)
    index = [_title("API reference"), "One page per public module; ``motioncurves`` re-exports the names most "
             "scripts need.\n", ".. toctree::\n   :maxdepth: 1\n"]
    index += [f"   {m}" for m in pages]
    text = "\n".join(index) + "\n"
    page = out / "index.rst"
    if not page.exists() or page.read_text(encoding="utf-8") != text:
        page.write_text(text, encoding="utf-8")


def _schema_page() -> None:
    """The JSON Schema of the file format as tables, one per object (``reference/schema.md``)."""
    path = ROOT / "src" / "motioncurves" / "schema" / "motioncurves-1.schema.json"
    schema = json.loads(path.read_text(encoding="utf-8"))

    def kind(spec: dict) -> str:
        if "$ref" in spec:
            ref = spec["$ref"].rsplit("/", 1)[-1]
            return f"[{ref}](#{ref})"
        if "const" in spec:
            return f"`{json.dumps(spec['const'])}`"
        if "enum" in spec:
            return " or ".join(f"`{json.dumps(v)}`" for v in spec["enum"])
        if "oneOf" in spec:
            return "; or ".join(kind(s) for s in spec["oneOf"])
        t = spec.get("type", "any")
        t = " or ".join(t) if isinstance(t, list) else t
        if t == "array" and "items" in spec:
            n = ""
            if spec.get("minItems") == spec.get("maxItems") and "minItems" in spec:
                n = f" of {spec['minItems']}"
            elif "minItems" in spec:
                n = f" of at least {spec['minItems']}"
            return f"array{n} of {kind(spec['items'])}"
        if t == "object" and isinstance(spec.get("additionalProperties"), dict):
            return f"object of {kind(spec['additionalProperties'])}"
        bounds = [f"{op} {spec[k]}" for k, op in (("minimum", ">="), ("exclusiveMinimum", ">"),
                                                  ("maximum", "<="), ("exclusiveMaximum", "<")) if k in spec]
        return t + (f" ({', '.join(bounds)})" if bounds else "")

    def table(name: str, spec: dict) -> list[str]:
        required = set(spec.get("required", ()))
        rows = [f"## {name}\n" if name else "", spec.get("description", ""), "",
                "| field | type | default | meaning |", "|---|---|---|---|"]
        for field, sub in spec.get("properties", {}).items():
            default = "required" if field in required else (
                f"`{json.dumps(sub['default'])}`" if "default" in sub else "—")
            meaning = sub.get("description", "").replace("|", "\\|")
            rows.append(f"| `{field}` | {kind(sub).replace('|', chr(92) + '|')} | {default} | {meaning} |")
        extra = spec.get("additionalProperties")
        rows.append("")
        rows.append("No other fields." if extra is False else "")
        rows.append("")
        return rows

    lines = ["# File format reference (from the JSON Schema)", "",
             "This page is generated from `src/motioncurves/schema/motioncurves-1.schema.json` "
             f"(\"{schema['title']}\") when the documentation is built; [the format page](../format.md) "
             "explains each field and the rules the loader checks beyond the schema.", "",
             "## document", ""]
    lines += table("", schema)
    for name, spec in schema["$defs"].items():
        lines += table(name, spec)
    text = "\n".join(lines).rstrip() + "\n"
    out = HERE / "reference"
    out.mkdir(exist_ok=True)
    page = out / "schema.md"
    if not page.exists() or page.read_text(encoding="utf-8") != text:
        page.write_text(text, encoding="utf-8")


_api_pages()
_schema_page()
