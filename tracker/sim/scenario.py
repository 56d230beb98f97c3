"""Scenario files: YAML validated into frozen pydantic models (unknown keys are errors).

Units are in the key names; degrees only where a key ends in ``_deg``. Every rate must be an
integer division of the sim rate, and f_s a natural multiple of f_c (eq. 29): checked at load.
A malformed scenario raises ``ScenarioError`` with one line naming the key and the reason.
The aircraft's kind (``tracker.sim.kinds``) says which keys act on it and how its name is
checked; a kind that flies an autopilot has its profile loaded here, once, and the build reads
it (``Scenario.autopilot_profile``). The overrides (``--set``) are ``tracker.sim.overrides``:
parsed without pydantic, so a malformed one is refused before any model is built.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from pathlib import Path

from pydantic import Field, PrivateAttr, ValidationError, field_validator, model_validator

from aircraft import DEFAULT_AIRCRAFT
from autopilot.kinds import AUTOPILOTS
from tracker.config import Frozen, dump_yaml, first_error, read_config_mapping
from tracker.plugins import resolve
from tracker.rates import Rates, integer_ratio
from tracker.reference.generator import Segment
from tracker.sim.dispersions import MonteCarloSpec
from tracker.sim.errors import ScenarioError
from tracker.sim.estimators import estimator_entry
from tracker.sim.faults import MAX_EVENTS, EventSpec, check_events
from tracker.sim.fleet_sections import MAX_VEHICLES, CoordinationSpec, VehicleSpec, fill_top_level
from tracker.sim.kinds import KIND_KEYS, aircraft_kind
from tracker.sim.mission_spec import TrajectorySpec
from tracker.sim.nav_sections import NavigationSpec
from tracker.sim.overrides import parse_overrides, set_dotted  # noqa: F401  (its name here too)
from tracker.sim.sections import (
    ALTITUDE_MAX_M,
    MAX_DURATION_S,
    MAX_RATE_HZ,
    InitialSpec,
    KinematicSpec,
    LogSpec,
    MetricsSpec,
    OriginSpec,
    TrackerSpec,
    TurbulenceSpec,
    WindEstimateSpec,
    WindSpec,
)

_set_dotted = set_dotted  # its name before tracker.sim.overrides (tests in flight import it)
MAX_TICKS = 10_000_000  # duration_s * sim_hz: 23 h at 120 Hz; the loop is Python, per tick
MAX_SAMPLES = 2_000_000  # duration_s * fc_hz or fs_hz: the samples held in memory
MAX_SEED = 2**53  # exact in JSON and in a float


class Scenario(Frozen):
    name: str = Field("scenario", min_length=1, max_length=200)  # titles figures and tables
    description: str = Field("", max_length=10_000)
    aircraft: str = DEFAULT_AIRCRAFT  # a registered kind (kinematic) or a JSBSim airframe
    profile: str | None = None  # autopilot profile YAML; default: the airframe's own
    autopilot: str = "python"  # who flies a JSBSim airframe's inner loops (autopilot.kinds)
    # refuse a profile made for another airframe (its record: name and XML hash); false: fly
    # it anyway, with a warning (autopilot.profile.airframe_mismatch)
    profile_check: bool = True
    kinematic: KinematicSpec = KinematicSpec()
    origin: OriginSpec = OriginSpec()
    sim_hz: float = Field(120.0, gt=0, le=MAX_RATE_HZ)
    duration_s: float = Field(gt=0, le=MAX_DURATION_S)
    seed: int = Field(0, ge=0, le=MAX_SEED)
    altitude_m: float = Field(300.0, gt=0, le=ALTITUDE_MAX_M)
    initial: InitialSpec
    trajectory: TrajectorySpec
    tracker: TrackerSpec = TrackerSpec()
    navigation: NavigationSpec = NavigationSpec()
    wind: WindSpec = WindSpec()
    turbulence: TurbulenceSpec = TurbulenceSpec()
    t_settle_s: float = Field(100.0, ge=0, le=MAX_DURATION_S)
    metrics: MetricsSpec = MetricsSpec()
    log: LogSpec = LogSpec()
    montecarlo: MonteCarloSpec | None = None  # used by `uavtrack-sim batch` only
    # a fleet (tracker.sim.fleet_sections): None flies the one vehicle of the top level
    vehicles: tuple[VehicleSpec, ...] | None = Field(None, min_length=1, max_length=MAX_VEHICLES)
    coordination: CoordinationSpec = CoordinationSpec()
    events: tuple[EventSpec, ...] = Field((), max_length=MAX_EVENTS)  # timed faults (faults.py)
    _profile: object = PrivateAttr(None)  # the aircraft kind's autopilot profile, loaded once

    @model_validator(mode="before")
    @classmethod
    def _fleet_defaults(cls, raw):
        return fill_top_level(raw)

    @field_validator("name")
    @classmethod
    def _printable(cls, v: str) -> str:
        if not v.isprintable():
            raise ValueError("a name is printable text: no newline, tab or control character")
        return v

    @field_validator("aircraft")
    @classmethod
    def _known_aircraft(cls, v: str) -> str:
        """A name its kind accepts (a JSBSim airframe resolves and its file is readable XML),
        at load (so ``batch`` refuses it before any run)."""
        kind = aircraft_kind(v)
        if kind.check_name is not None:
            resolve(kind.check_name)(v)
        return v

    @field_validator("autopilot")
    @classmethod
    def _known_autopilot(cls, v: str) -> str:
        AUTOPILOTS.get(v)  # UnknownName (a ValueError) naming the known kinds
        return v

    @model_validator(mode="after")
    def _rates(self) -> Scenario:
        self._sizes()
        try:
            Rates(self.sim_hz, self.tracker.fc_hz, self.trajectory.fs_hz)
        except ValueError as exc:
            raise ValueError(f"rates: {exc}") from None
        gps = self.navigation.gps
        if gps.rate_hz is not None:
            integer_ratio(self.sim_hz, gps.rate_hz, "sim_hz / navigation.gps.rate_hz")
        latency_ticks = gps.latency_s * self.sim_hz
        if abs(latency_ticks - round(latency_ticks)) > 1e-6:
            raise ValueError(
                f"navigation.gps.latency_s: {gps.latency_s:g} s is not a whole number of sim "
                f"ticks (1/{self.sim_hz:g} s)"
            )
        integer_ratio(self.sim_hz, self.log.pose_hz, "sim_hz / log.pose_hz")
        if self.log.state_hz is not None:
            integer_ratio(self.sim_hz, self.log.state_hz, "sim_hz / log.state_hz")
        if not self.duration_s > self.t_settle_s:
            raise ValueError(
                f"duration_s ({self.duration_s:g} s) must be longer than t_settle_s "
                f"({self.t_settle_s:g} s), from which the metrics are computed"
            )
        self._only_where_it_acts()
        self.mission()  # a fillet that does not fit, a circuit that does not close
        r_c, r_l = self.verdict_radii_m
        if not r_c < r_l:
            raise ValueError(
                f"metrics: converge_radius_m ({r_c:g} m) must be below lost_radius_m ({r_l:g} m)"
            )
        if self.vehicles is not None:  # every vehicle is a whole scenario, checked here
            from tracker.sim.fleet_scenario import check_vehicles

            check_vehicles(self)
        elif self.coordination != CoordinationSpec():
            raise ValueError("coordination: has no effect without vehicles (a fleet)")
        return self

    def _sizes(self) -> None:
        """What a flight allocates and steps through is bounded (README, Scenario format)."""
        for n, what, limit in (
            (self.duration_s * self.sim_hz, "duration_s * sim_hz (ticks)", MAX_TICKS),
            (self.duration_s * self.tracker.fc_hz, "duration_s * tracker.fc_hz", MAX_SAMPLES),
            (self.duration_s * self.trajectory.fs_hz, "duration_s * trajectory.fs_hz", MAX_SAMPLES),
        ):
            if n > limit:
                raise ValueError(f"{what} is {n:.3g}, above the limit {limit:.3g}")

    def _only_where_it_acts(self) -> None:
        """A key that cannot act on this aircraft's kind is refused, not silently ignored
        (default values pass, so a resolved scenario loads again)."""
        kind = aircraft_kind(self.aircraft)
        own = kind.load_profile is not None and AUTOPILOTS.get(self.autopilot).own_autopilot
        if self.vehicles is None:  # a fleet's: against every vehicle (tracker.sim.fleet_events)
            check_events(self.events, self.duration_s, kind.faults, self.aircraft, own)
        for key, needs in KIND_KEYS.items():
            if key not in kind.acts_on and self._given(key):
                raise ValueError(
                    f"{key}: has no effect on aircraft {self.aircraft!r} (it needs {needs})"
                )
        estimator = estimator_entry(self.navigation.estimator)
        if estimator.needs_imu and not kind.has_imu:
            raise ValueError(
                f"navigation.estimator: {estimator.name} needs an IMU, and aircraft "
                f"{self.aircraft!r} has none"
            )
        if estimator.estimates_wind and self.tracker.wind_estimate not in (
            "truth",
            WindEstimateSpec(),
        ):
            raise ValueError(
                f"tracker.wind_estimate: has no effect with navigation.estimator "
                f"{estimator.name}, which estimates the wind itself (only truth replaces its "
                "estimate)"
            )

    def _given(self, dotted: str) -> bool:
        """Whether the key ``a.b`` holds anything but its default."""
        model, value = type(self), self
        for part in dotted.split("."):
            default = model.model_fields[part].get_default(call_default_factory=True)
            value = getattr(value, part)  # a key's path through the sections, not a probe
            model = type(value)
        return value != default

    @model_validator(mode="after")
    def _load_profile(self) -> Scenario:
        """The autopilot profile of a kind that flies one, loaded once (ScenarioError naming
        ``profile``), after everything else is valid."""
        kind = aircraft_kind(self.aircraft)
        if kind.load_profile is not None:
            self._profile = resolve(kind.load_profile)(self)
        return self

    @property
    def autopilot_profile(self):
        """The profile the aircraft's autopilot flies (None: its kind flies none)."""
        return self._profile

    @property
    def verdict_radii_m(self) -> tuple[float, float]:
        """(R_c, R_l) of the verdicts (``MetricsSpec.radii_m``): the GPS's noise is the
        larger of its two sigmas."""
        gps = self.navigation.gps
        return self.metrics.radii_m(max(gps.sigma_x_m, gps.sigma_y_m))

    @property
    def rates(self) -> Rates:
        return Rates(self.sim_hz, self.tracker.fc_hz, self.trajectory.fs_hz)

    @property
    def n_ticks(self) -> int:
        return round(self.duration_s * self.sim_hz)

    def segments(self) -> list[Segment]:
        """The reference as eq. (29)'s segments (a path's: the pieces that fly it)."""
        return self.trajectory.segment_list(self.duration_s)

    def mission(self):
        """The reference's path, timing and marks (``tracker.reference.mission``)."""
        return self.trajectory.mission(self.duration_s)

    def to_yaml(self) -> str:
        return dump_yaml(self.model_dump(mode="json"), sort_keys=False)


def load_scenario(
    source: str | Path | Mapping, overrides: list[tuple[str, object]] = ()
) -> Scenario:
    """Read (a file) or copy (a mapping), override and validate a scenario: the one way to a
    ``Scenario``; ScenarioError, one line naming the key (the file, or "scenario" for a
    mapping), on any problem (a file of at most 1 MiB of UTF-8 YAML,
    ``tracker.config.read_config_mapping``). A mapping is never changed."""
    if isinstance(source, Mapping):
        path = "scenario"
        raw = copy.deepcopy(dict(source))
    else:
        path = Path(source)
        try:
            raw = read_config_mapping(path, "scenario")
        except ValueError as exc:
            raise ScenarioError(str(exc)) from None
    for key, value in overrides:
        set_dotted(raw, key, value)
    try:
        scn = Scenario.model_validate(raw)
    except ValidationError as exc:
        raise ScenarioError(f"{path}: {first_error(exc, model=Scenario)}") from None
    except RecursionError:
        raise ScenarioError(f"{path}: nested too deeply to be a scenario") from None
    return scn
