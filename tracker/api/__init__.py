"""The public Python API, re-exported as ``tracker.*`` (``import tracker``).

    scn = tracker.load_scenario("scenarios/low2010_auto.yaml", {"duration_s": 120})
    flight = tracker.fly(scn, seed=3)            # in memory: no file written
    flight.topic("/aircraft/state")["phi_rad"]   # every topic, every field, as numpy arrays
    b = tracker.batch(scn, runs=8, jobs=2, out="runs/b")
    c = tracker.compare(scn, laws=["low2010", "npfg"], runs=4, out="runs/c")

Errors are exceptions (``tracker.errors``), never SystemExit: the CLI (``tracker.cli``) is a
client of these functions that owns only parsing, printing and exit statuses.
"""

from tracker.api.batches import Batch, Comparison, batch, compare
from tracker.api.flight import Flight, MissingDependency, Summary, fly, read_log
from tracker.api.scenarios import load_scenario
from tracker.errors import ExitStatus, FlightError, TrackerError, UserError
from tracker.sim.scenario import Scenario, ScenarioError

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
