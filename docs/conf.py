"""Sphinx configuration of the uavtrack-sim documentation (``make docs``)."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

project = "uavtrack-sim"
author = "the uavtrack-sim authors"
copyright = "2026, the uavtrack-sim authors"

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "sphinxarg.ext",
    "uavtrack_docs",
]
source_suffix = {".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "reference/_generated", "README.md"]
myst_enable_extensions = ["colon_fence", "deflist"]
myst_heading_anchors = 3
# a glob toctree that matches nothing (docs/guide/ emptied) is not an error
suppress_warnings = ["toc.empty_glob"]

autodoc_default_options = {"members": True, "show-inheritance": False}
autodoc_typehints = "description"
autodoc_member_order = "bysource"

html_theme = "furo"
html_title = "uavtrack-sim"
html_static_path = []
# the help texts and pages write flags as --set: no typographic dashes or quotes
smartquotes = False
