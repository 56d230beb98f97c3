"""``tracker.load_scenario``: a YAML file or a mapping, then overrides, into one validated,
frozen ``Scenario`` (``tracker.sim.scenario``: every limit stated once, in its models)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

from tracker.api.scenario_files import existing_file
from tracker.sim.scenario import Scenario, ScenarioError
from tracker.sim.scenario import load_scenario as _load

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
