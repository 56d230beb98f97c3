"""The aircraft kinds a scenario flies (its ``aircraft`` key): one ``AircraftKind`` entry each,
in the ``AIRCRAFT`` registry.

``kinematic`` is the kinematic aircraft of eqs. (1)-(4) with the scenario's inner loops
(``tracker.sim.plants``). Any other name is an airframe of the ``jsbsim`` kind (ours, a bundled
one, or an aircraft XML path), flown by an autopilot kind of ``autopilot.kinds`` (the scenario's
``autopilot`` key) from its profile (``tracker.sim.plant_jsbsim``). An entry declares what the
kind offers (an IMU for the ``ekf`` estimator, which of the scenario keys of ``KIND_KEYS`` act
on it), how a name of it is checked at load, and its factory: ``(scenario, pose, airspeed,
rng) -> Plant``, given as a ``"module:name"`` reference so that loading a scenario never
imports plant code (the JSBSim kind's pulls in JSBSim and scipy).

Adding a kind is one module with its factory and one ``AIRCRAFT.register`` call here; a kind
from another package registers through the entry-point group ``uavtrack_sim.aircraft``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from tracker.plugins import Registry

# The scenario keys that act on some kinds only, each with what it needs (the message of a
# key that cannot act on the scenario's aircraft: refused, not silently ignored).
KIND_KEYS = {
    "turbulence.severity": "a turbulence model (JSBSim's Dryden)",
    "turbulence.gust": "a discrete-gust model (JSBSim's 1 - cos gust)",
    "wind.shear": "a wind that varies with height (JSBSim)",
    "wind.down_mps": "a vertical degree of freedom (the kinematic aircraft holds its altitude)",
    "profile": "an autopilot profile (JSBSim aircraft only)",
    "profile_check": "an autopilot profile to check (JSBSim aircraft only)",
    "autopilot": "a choice of autopilot (JSBSim aircraft only)",
    "origin": "a geodetic origin (JSBSim aircraft only)",
    "kinematic": "the kinematic inner loops (aircraft: kinematic only)",
}


@dataclass(frozen=True)
class AircraftKind:
    """One kind of aircraft: what it offers and how it is made."""

    name: str
    build: str | Callable  # "module:name" or the factory: (scn, pose, v0_mps, rng) -> Plant
    summary: str
    acts_on: frozenset[str] = frozenset()  # the keys of KIND_KEYS that act on it
    has_imu: bool = True  # its aircraft senses body rates and specific force (ekf)
    # its build costs nothing and cannot fail to trim: a batch builds the first run of each
    # law before it starts (a law the aircraft cannot fly is refused then, not in every run)
    built_at_plan: bool = False
    check_name: str | Callable | None = None  # (aircraft) -> None, or ValueError, at load
    # a kind flown by an autopilot kind of ``autopilot.kinds``: (scn) -> its profile, loaded
    # once at validation (``Scenario.autopilot_profile``); None: it flies no profile
    load_profile: str | Callable | None = None
    # the kinds of timed event (``tracker.sim.faults.KINDS``) that can act on it, and its
    # fault target: (aircraft) -> what the events do to it (``tracker.sim.fault_apply``)
    faults: frozenset[str] = frozenset()
    fault_target: str | Callable | None = None

    def __post_init__(self) -> None:
        unknown = self.acts_on - KIND_KEYS.keys()
        if unknown:
            raise ValueError(f"aircraft kind {self.name}: unknown keys {sorted(unknown)}")
        from tracker.sim.faults import KINDS

        if not self.faults <= set(KINDS) or (self.faults - {"gps"} and self.fault_target is None):
            raise ValueError(
                f"aircraft kind {self.name}: faults {sorted(self.faults)} must be event kinds "
                f"of {', '.join(KINDS)}, and all but gps need a fault_target"
            )
        if self.load_profile is not None and not {"autopilot", "profile"} <= self.acts_on:
            raise ValueError(f"aircraft kind {self.name}: an autopilot takes autopilot, profile")


AIRCRAFT: Registry[AircraftKind] = Registry("aircraft kind", AircraftKind, "uavtrack_sim.aircraft")
AIRCRAFT.register(
    AircraftKind(
        "kinematic",
        "tracker.sim.plants:build_kinematic",
        "eqs. (1)-(4) with first- or second-order inner loops (the kinematic section)",
        acts_on=frozenset({"kinematic"}),
        built_at_plan=True,
        faults=frozenset({"gps", "airspeed", "wind"}),
        fault_target="tracker.sim.fault_apply:kinematic_target",
    )
)
AIRFRAMES = AIRCRAFT.register(
    AircraftKind(
        "jsbsim",
        "tracker.sim.plant_jsbsim:build_jsbsim",
        "a JSBSim airframe flown by an autopilot kind from its profile, trimmed at the start",
        acts_on=frozenset(KIND_KEYS.keys() - {"kinematic"}),
        check_name="tracker.sim.jsbsim_checks:check_airframe_name",
        load_profile="tracker.sim.jsbsim_checks:load_scenario_profile",
        faults=frozenset({"actuator", "engine", "gps", "airspeed", "gust", "wind"}),
        fault_target="aircraft.jsbsim_faults:jsbsim_target",
    )
)


def aircraft_kind(aircraft: str) -> AircraftKind:
    """The kind of the scenario's ``aircraft``: a registered kind by its name, else an
    airframe of the JSBSim kind."""
    return AIRCRAFT.get(aircraft) if aircraft in AIRCRAFT else AIRFRAMES
