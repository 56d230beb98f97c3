"""The scenario file a command names: there, or a one-line error naming the nearest one (in
its folder, ./scenarios or the shipped scenarios). Without the scenario's models: a mistyped
file name is refused before pydantic or numpy is imported (``tracker.api.scenarios`` loads it).
"""

from __future__ import annotations

import contextlib
from pathlib import Path

from tracker.errors import closest
from tracker.sim.errors import ScenarioError

SCENARIOS_DIR = Path(__file__).resolve().parents[2] / "scenarios"  # the shipped ones


def existing_file(path: str | Path) -> Path:
    """``path``, if it exists; ScenarioError with the nearest scenario file otherwise."""
    path = Path(path)
    if not path.exists():
        raise ScenarioError(f"{path}: cannot read the scenario (no such file){_near_file(path)}")
    return path


def _near_file(path: Path) -> str:
    """`` (did you mean scenarios/NAME.yaml?)`` for the scenario file nearest ``path``: in
    its folder, in ./scenarios or among the shipped scenarios (``run low2010_auto`` finds
    ``scenarios/low2010_auto.yaml``)."""
    by_name: dict[str, Path] = {}
    for folder in (path.parent, Path("scenarios"), SCENARIOS_DIR):
        try:
            files = sorted(folder.glob("*.y*ml"))
        except OSError:
            continue
        for f in files:
            by_name.setdefault(f.stem, f)
    near = closest(path.name.removesuffix(path.suffix) if path.suffix else path.name, by_name)
    if near is None:
        return ""
    found = by_name[near]
    with contextlib.suppress(ValueError):
        found = found.relative_to(Path.cwd())
    return f" (did you mean {found}?)"
