"""Sphinx extension: writes the generated reference pages before Sphinx reads the sources.

``docs/reference/_generated/*.md`` (not in git) are included by the reference pages; a key
without a meaning, or a meaning that names no key, is a Sphinx warning (an error under
``make docs``'s ``-W``). The built site also carries ``scenario.schema.json``, the output of
``uavtrack-sim schema``.
"""

from __future__ import annotations

import json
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


def _schema(app, exception) -> None:
    """The site carries the scenario format's JSON Schema beside its pages."""
    if exception is None and app.builder.format == "html":
        from tracker.cli.schema import scenario_json_schema

        text = json.dumps(scenario_json_schema(), indent=2) + "\n"
        (Path(app.outdir) / "scenario.schema.json").write_text(text)


def setup(app):
    app.connect("builder-inited", _generate)
    app.connect("build-finished", _schema)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
