"""Sphinx configuration of the documentation site: the Markdown pages of docs/ (MyST), the API
reference from the docstrings (autodoc) and the notebooks, rendered from their jupytext sources in
notebooks/ without running them (tests/test_notebooks.py runs them).

Build: ``python -m sphinx -W -b html docs docs/_build/html`` (tests/test_docs.py builds it so)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

project = "roughdisks"
author = "the roughdisks project"
extensions = ["myst_parser", "sphinx.ext.autodoc"]
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3
source_suffix = {".md": "markdown"}
exclude_patterns = ["_build"]
html_theme = "alabaster"
html_static_path = []
autodoc_member_order = "bysource"


def _render_notebook(app, docname, source):
    """docs/notebooks/NAME.md is a stub; its page is notebooks/NAME.py as Markdown (code cells as
    Python blocks, no outputs: nothing is executed)."""
    if docname.startswith("notebooks/"):
        import jupytext

        nb = jupytext.read(ROOT / "notebooks" / (docname.split("/", 1)[1] + ".py"))
        nb.metadata = {}
        source[0] = jupytext.writes(nb, fmt="md")


def setup(app):
    app.connect("source-read", _render_notebook)
