"""``tracker.load_scenario``: a YAML file or a mapping, then overrides, into one validated,
frozen ``Scenario`` (``tracker.sim.scenario``: every limit stated once, in its models)."""

from __future__ import annotations

import contextlib
from collections.abc import Iterable, Mapping
from pathlib import Path

from tracker.errors import closest
from tracker.sim.scenario import Scenario, ScenarioError
from tracker.sim.scenario import load_scenario as _load

SCENARIOS_DIR = Path(__file__).resolve().parents[2] / "scenarios"  # the shipped ones

ScenarioSource = Scenario | Mapping | str | Path
Overrides = Mapping[str, object] | Iterable[tuple[str, object]]


def load_scenario(source: ScenarioSource, overrides: Overrides | None = None) -> Scenario:
    """The validated, frozen scenario of ``source`` (a YAML file's path, a mapping of the same
    keys, or a ``Scenario``) with ``overrides`` applied: dotted keys to values, as a mapping
    (``{"duration_s": 60, "tracker.law": "npfg"}``) or (key, value) pairs, in order.

    Raises ``tracker.ScenarioError`` (one line naming the file and the key, with "did you
    mean ...?" for a misspelt key or a scenario file that is not there)."""
    pairs = list(overrides.items() if isinstance(overrides, Mapping) else overrides or ())
    for key, _ in pairs:
        if not isinstance(key, str) or not key or any(not p for p in key.split(".")):
            raise ScenarioError(f"override {key!r}: expected a dotted key such as tracker.fc_hz")
    if isinstance(source, Scenario):
        if not pairs:
            return source
        source = source.model_dump(mode="json")
    if not isinstance(source, Mapping):
        source = existing_file(source)
    return _load(source, pairs)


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
