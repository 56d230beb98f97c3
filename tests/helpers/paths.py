"""Paths of the source tree the tests read (scenarios, airframes)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ALL_SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
# fleets (a ``vehicles:`` list) have their own end-to-end tests (tests/e2e/test_fleet_scenarios.py)
FLEET_SCENARIOS = [p for p in ALL_SCENARIOS if "\nvehicles:" in p.read_text()]
SCENARIOS = [p for p in ALL_SCENARIOS if p not in FLEET_SCENARIOS]
