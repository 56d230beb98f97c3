"""The Python examples of the README and of the tutorial "From Python" run as written.

Each page's ``python`` blocks run in order in one namespace, in a scratch folder where
``scenarios/`` is the shipped one and ``runs/`` is new; matplotlib draws off-screen. They
need the public API (``tracker.fly``, ``load_scenario``, ``read_log``, ``batch``,
``compare``): before it is in the package the test says so and skips.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import tracker

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", ROOT / "docs" / "tutorial" / "python.md"]
API = ("load_scenario", "fly", "read_log", "batch", "compare")

pytestmark = [
    pytest.mark.e2e,
    pytest.mark.skipif(
        not all(name in dir(tracker) for name in API),
        reason="the public API (tracker.fly, load_scenario, ...) is not in the package yet",
    ),
]


def python_blocks(page: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", page.read_text(), re.S)


@pytest.mark.parametrize("page", PAGES, ids=[p.name for p in PAGES])
def test_the_pages_python_examples_run(page, tmp_path, monkeypatch):
    blocks = python_blocks(page)
    assert blocks, f"{page}: no python example"
    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setenv("MPLCONFIGDIR", str(tmp_path / "mpl"))
    namespace: dict = {}
    for block in blocks:
        exec(compile(block, str(page), "exec"), namespace)  # noqa: S102 - our own docs
    assert "flight" in namespace and namespace["flight"].tracking in (
        "converged",
        "not_converged",
        "lost",
    )
