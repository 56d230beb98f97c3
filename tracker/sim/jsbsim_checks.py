"""The JSBSim kind's checks when a scenario is validated (``tracker.sim.kinds``): its airframe
name resolves to a JSBSim aircraft file, and its autopilot profile, loaded once. Neither imports
JSBSim, the trim or the plant: a scenario with a bad key is refused before any of them is
needed (the kind's factory, ``tracker.sim.plant_jsbsim``, imports them when a flight is built).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from aircraft.airframe_files import JSBSimError, check_airframe
from autopilot.kinds import AUTOPILOTS
from autopilot.profile import load_profile
from tracker.sim.errors import ScenarioError

if TYPE_CHECKING:  # the scenario is validated above this module; only its type is named here
    from tracker.sim.scenario import Scenario


def check_airframe_name(aircraft: str) -> None:
    """The airframe resolves and its file is readable JSBSim XML (ValueError otherwise)."""
    try:
        check_airframe(aircraft)
    except JSBSimError as exc:
        raise ValueError(str(exc)) from None


def load_scenario_profile(scn: Scenario):
    """The scenario's autopilot profile (its ``profile`` key, else the airframe's own for its
    ``autopilot``), of the kind that autopilot needs; ScenarioError naming ``profile``."""
    kind = AUTOPILOTS.get(scn.autopilot)
    path = Path(scn.profile) if scn.profile else kind.profile_path(scn.aircraft)
    if not path.is_file():
        raise ScenarioError(
            f"profile: no {scn.autopilot} autopilot profile for {scn.aircraft!r} ({path})"
        )
    try:
        prof = load_profile(path)
    except ValueError as exc:
        raise ScenarioError(f"profile: {str(exc).splitlines()[0]}") from None
    if prof.kind != kind.name:
        raise ScenarioError(
            f"profile: {path} is a profile of kind {prof.kind!r}; autopilot: {scn.autopilot} "
            f"needs one of kind {scn.autopilot!r}"
        )
    from autopilot.profile_check import ProfileMismatch, check_profile

    try:  # made for this airframe? (a warning, once, when flown anyway or poorly tuned)
        check_profile(prof, path, scn.aircraft, scn.profile_check)
    except ProfileMismatch as exc:
        raise ScenarioError(str(exc)) from None
    return prof
