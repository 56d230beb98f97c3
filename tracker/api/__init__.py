"""The public Python API, re-exported as ``tracker.*`` (``import tracker``).

    scn = tracker.load_scenario("scenarios/low2010_auto.yaml", {"duration_s": 120})
    flight = tracker.fly(scn, seed=3)            # in memory: no file written
    flight.topic("/aircraft/state")["phi_rad"]   # every topic, every field, as numpy arrays
    b = tracker.batch(scn, runs=8, jobs=2, out="runs/b")
    c = tracker.compare(scn, laws=["low2010", "npfg"], runs=4, out="runs/c")

Errors are exceptions (``tracker.errors``), never SystemExit: the CLI (``tracker.cli``) is a
client of these functions that owns only parsing, printing and exit statuses.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from tracker.errors import ExitStatus, FlightError, TrackerError, UserError

if TYPE_CHECKING:
    from tracker.api.batches import Batch, Comparison, batch, compare
    from tracker.api.flight import Flight, fly, read_log
    from tracker.api.scenarios import load_scenario
    from tracker.api.summary import MissingDependency, Summary
    from tracker.sim.scenario import Scenario, ScenarioError

# each name's module, imported on first use: loading a scenario (``tracker.api.scenarios``)
# does not import the flight's modules (JSBSim, the log writer), so a bad one is refused fast
_WHERE = {
    "Batch": "tracker.api.batches",
    "Comparison": "tracker.api.batches",
    "batch": "tracker.api.batches",
    "compare": "tracker.api.batches",
    "Flight": "tracker.api.flight",
    "MissingDependency": "tracker.api.summary",
    "Summary": "tracker.api.summary",
    "fly": "tracker.api.flight",
    "read_log": "tracker.api.flight",
    "load_scenario": "tracker.api.scenarios",
    "Scenario": "tracker.sim.scenario",
    "ScenarioError": "tracker.sim.scenario",
}

__all__ = [
    "Batch",
    "Comparison",
    "ExitStatus",
    "Flight",
    "FlightError",
    "MissingDependency",
    "Scenario",
    "ScenarioError",
    "Summary",
    "TrackerError",
    "UserError",
    "batch",
    "compare",
    "fly",
    "load_scenario",
    "read_log",
]


def __getattr__(name: str):
    if name in _WHERE:
        value = getattr(importlib.import_module(_WHERE[name]), name)
        globals()[name] = value  # once: the next access is a plain attribute
        return value
    raise AttributeError(f"module 'tracker.api' has no attribute {name!r}")
