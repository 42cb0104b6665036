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


def _list_every_page(app, docname, source):
    """A page of docs/ that index.md does not list (one another branch added) joins the end of its
    first table of contents, so that no page is left out of the site."""
    if docname == "index":
        listed = set(source[0].split())
        extra = [p.stem for p in sorted(Path(app.srcdir).glob("*.md")) if p.stem not in listed | {"index"}]
        end = source[0].index("\n```", source[0].index("```{toctree}") + 3) + 1
        source[0] = source[0][:end] + "".join(name + "\n" for name in extra) + source[0][end:]


def setup(app):
    app.connect("source-read", _render_notebook)
    app.connect("source-read", _list_every_page)
