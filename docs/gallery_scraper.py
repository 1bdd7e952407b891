"""A sphinx-gallery image scraper for the figures motioncurves' plot functions return.

:mod:`motioncurves.plot` draws on plain :class:`matplotlib.figure.Figure` objects with the Agg
canvas and never touches pyplot, so sphinx-gallery's matplotlib scraper (which collects pyplot's
figures) does not see them. This scraper saves every such figure an example's code block left
in its globals, once.
"""

from __future__ import annotations

from typing import Any


def motioncurves_figures(block: Any, block_vars: dict[str, Any], gallery_conf: dict[str, Any]) -> str:
    """Save the example's new pyplot-less figures and return their reST (sphinx-gallery's API)."""
    from matplotlib.figure import Figure
    from sphinx_gallery.scrapers import figure_rst

    env = block_vars["example_globals"]
    done = env.setdefault("_motioncurves_scraped", set())
    paths = []
    for value in list(env.values()):
        if isinstance(value, Figure) and value.canvas.manager is None and id(value) not in done:
            done.add(id(value))
            path = next(block_vars["image_path_iterator"])
            value.savefig(path, dpi=value.dpi)
            paths.append(path)
    return figure_rst(paths, gallery_conf["src_dir"])
