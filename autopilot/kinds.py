"""The autopilot kinds that can fly a JSBSim airframe (the scenario's ``autopilot`` key, a
profile's ``kind``): one ``AutopilotKind`` entry each, in the ``AUTOPILOTS`` registry.

``python``: the profile's PID loops (``autopilot.jsbsim_aircraft``). ``jsbsim``: the airframe's
own JSBSim autopilot holds heading and altitude, Python closes the airspeed loop
(``autopilot.jsbsim_own``). Each entry names the file its default profile has beside the
airframe, its profile's model (whose ``kind`` is the entry's name) and the aircraft class
that flies it (``"module:name"`` references, imported when needed: both import JSBSim).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from aircraft import MODELS_DIR
from aircraft.geo import DEFAULT_ORIGIN, Origin
from tracker.plugins import Registry, resolve


@dataclass(frozen=True)
class AutopilotKind:
    """One autopilot kind: what flies the inner loops of a JSBSim airframe."""

    name: str  # the scenario's ``autopilot`` value and the profile's ``kind``
    profile_model: str | type  # "module:name" or the profile's pydantic model
    profile_file: str  # its default profile's file name, beside the airframe
    aircraft: str | Callable[..., object]  # (airframe, profile, dt_s, origin, seed) -> aircraft
    summary: str
    own_autopilot: bool = False  # the airframe's own JSBSim autopilot holds heading, altitude

    def profile_path(self, airframe: str) -> Path:
        """The airframe's default profile of this kind: beside an aircraft XML path, else the
        shipped one in ``aircraft/models/<name>/``."""
        if airframe.endswith(".xml"):
            return Path(airframe).parent / self.profile_file
        return MODELS_DIR / airframe / self.profile_file


AUTOPILOTS: Registry[AutopilotKind] = Registry("autopilot", AutopilotKind)
AUTOPILOTS.register(
    AutopilotKind(
        "python",
        "autopilot.profile:AutopilotProfile",
        "autopilot.yaml",
        "autopilot.jsbsim_aircraft:JSBSimAircraft",
        "the profile's PID loops: airspeed, heading (bank), altitude (pitch), yaw damper",
    )
)
AUTOPILOTS.register(
    AutopilotKind(
        "jsbsim",
        "autopilot.own_profile:OwnAutopilotProfile",
        "own_autopilot.yaml",
        "autopilot.jsbsim_own:OwnAutopilotAircraft",
        "the airframe's own JSBSim autopilot holds heading and altitude; Python the airspeed",
        own_autopilot=True,
    )
)


def make_aircraft(
    airframe: str, profile, dt_s: float, origin: Origin = DEFAULT_ORIGIN, seed: int = 0
):
    """The JSBSim aircraft that flies ``profile``: the aircraft class of its kind's entry."""
    make = resolve(AUTOPILOTS.get(profile.kind).aircraft)
    return make(airframe, profile, dt_s, origin, seed)
