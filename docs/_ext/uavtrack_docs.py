"""Sphinx extension: writes the generated reference pages before Sphinx reads the sources.

``docs/reference/_generated/*.md`` (not in git) are included by the reference pages; a key
without a meaning, or a meaning that names no key, is a Sphinx warning (an error under
``make docs``'s ``-W``).
"""

from __future__ import annotations

from pathlib import Path

import refpages
from sphinx.util import logging

log = logging.getLogger(__name__)
PAGES = {
    "scenario_keys.md": refpages.scenario_page,
    "profile_keys.md": refpages.profile_page,
    "log_fields.md": refpages.log_page,
}


def write_pages(out: Path) -> list[str]:
    """Write every generated page into ``out``; the problems found."""
    out.mkdir(parents=True, exist_ok=True)
    problems = []
    for name, make in PAGES.items():
        text, found = make()
        target = out / name
        if not target.exists() or target.read_text() != text:  # an unchanged page is not re-read
            target.write_text(text)
        problems += found
    return problems


def _generate(app) -> None:
    for problem in write_pages(Path(app.srcdir) / "reference" / "_generated"):
        log.warning(problem, type="uavtrack", subtype="reference")


def setup(app):
    app.connect("builder-inited", _generate)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
