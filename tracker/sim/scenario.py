"""Scenario files: YAML validated into frozen pydantic models (unknown keys are errors).

Units are in the key names; degrees only where a key ends in ``_deg``. Every rate must be an
integer division of the sim rate, and f_s a natural multiple of f_c (eq. 29): checked at load.
A malformed scenario raises ``ScenarioError`` with one line naming the key and the reason.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml
from pydantic import Field, ValidationError, field_validator, model_validator

from aircraft import DEFAULT_AIRCRAFT
from tracker.config import (
    Frozen,
    dump_yaml,
    first_error,
    load_yaml,
    one_line,
    read_config_mapping,
)
from tracker.rates import Rates, integer_ratio
from tracker.reference.generator import Segment
from tracker.sim.dispersions import MonteCarloSpec
from tracker.sim.fleet_sections import MAX_VEHICLES, CoordinationSpec, VehicleSpec, fill_top_level
from tracker.sim.nav_sections import NavigationSpec, merge_legacy_noise
from tracker.sim.sections import (
    ALTITUDE_MAX_M,
    MAX_DURATION_S,
    MAX_RATE_HZ,
    AutopilotKind,
    InitialSpec,
    KinematicSpec,
    LogSpec,
    MetricsSpec,
    OriginSpec,
    TrackerSpec,
    TrajectorySpec,
    TurbulenceSpec,
    WindEstimateSpec,
    WindSpec,
)

MAX_TICKS = 10_000_000  # duration_s * sim_hz: 23 h at 120 Hz; the loop is Python, per tick
MAX_SAMPLES = 2_000_000  # duration_s * fc_hz or fs_hz: the samples held in memory
MAX_SEED = 2**53  # exact in JSON and in a float


class ScenarioError(ValueError):
    """A malformed scenario: ``str()`` is one line naming the key and the reason."""

    def __init__(self, message: str) -> None:
        super().__init__(one_line(message))


class Scenario(Frozen):
    name: str = Field("scenario", min_length=1, max_length=200)  # titles figures and tables
    description: str = Field("", max_length=10_000)
    aircraft: str = DEFAULT_AIRCRAFT  # ours, a bundled JSBSim name, an .xml path, or "kinematic"
    profile: str | None = None  # autopilot profile YAML; default: the airframe's own
    autopilot: AutopilotKind = "python"  # who flies the inner loops (sections.AutopilotKind)
    kinematic: KinematicSpec = KinematicSpec()
    origin: OriginSpec = OriginSpec()
    sim_hz: float = Field(120.0, gt=0, le=MAX_RATE_HZ)
    duration_s: float = Field(gt=0, le=MAX_DURATION_S)
    seed: int = Field(0, ge=0, le=MAX_SEED)
    altitude_m: float = Field(300.0, gt=0, le=ALTITUDE_MAX_M)
    initial: InitialSpec
    trajectory: TrajectorySpec
    tracker: TrackerSpec = TrackerSpec()
    navigation: NavigationSpec = NavigationSpec()  # the old ``noise`` keys are merged in
    wind: WindSpec = WindSpec()
    turbulence: TurbulenceSpec = TurbulenceSpec()
    t_settle_s: float = Field(100.0, ge=0, le=MAX_DURATION_S)
    metrics: MetricsSpec = MetricsSpec()
    log: LogSpec = LogSpec()
    montecarlo: MonteCarloSpec | None = None  # used by `uavtrack-sim batch` only
    # a fleet (tracker.sim.fleet_sections): None flies the one vehicle of the top level
    vehicles: tuple[VehicleSpec, ...] | None = Field(None, min_length=1, max_length=MAX_VEHICLES)
    coordination: CoordinationSpec = CoordinationSpec()

    @model_validator(mode="before")
    @classmethod
    def _legacy_noise(cls, raw):
        return merge_legacy_noise(fill_top_level(raw))

    @field_validator("name")
    @classmethod
    def _printable(cls, v: str) -> str:
        if not v.isprintable():
            raise ValueError("a name is printable text: no newline, tab or control character")
        return v

    @field_validator("aircraft")
    @classmethod
    def _known_aircraft(cls, v: str) -> str:
        """A JSBSim airframe must resolve and its file be readable XML, at load (so ``batch``
        refuses it before any run)."""
        if v != "kinematic":
            from aircraft.jsbsim_load import JSBSimError, check_airframe

            try:
                check_airframe(v)
            except JSBSimError as exc:
                raise ValueError(str(exc)) from None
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
        if self.turbulence.severity and not self.turbulence.wind_at_20ft_mps:
            raise ValueError("turbulence.wind_at_20ft_mps must be > 0 when severity > 0")
        if not self.duration_s > self.t_settle_s:
            raise ValueError(
                f"duration_s ({self.duration_s:g} s) must be longer than t_settle_s "
                f"({self.t_settle_s:g} s), from which the metrics are computed"
            )
        self._only_where_it_acts()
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
        """A key that cannot act on this aircraft is refused, not silently ignored (default
        values pass, so a resolved scenario loads again)."""
        kinematic = self.aircraft == "kinematic"
        unused = (
            (kinematic and self.turbulence.severity > 0, "turbulence.severity", "JSBSim only"),
            (
                kinematic and self.wind.down_mps != 0.0,
                "wind.down_mps",
                "the kinematic aircraft holds its altitude exactly, so a vertical wind cannot act",
            ),
            (kinematic and self.profile is not None, "profile", "JSBSim aircraft only"),
            (kinematic and self.autopilot != "python", "autopilot", "JSBSim aircraft only"),
            (kinematic and self.origin != OriginSpec(), "origin", "JSBSim aircraft only"),
            (
                not kinematic and self.kinematic != KinematicSpec(),
                "kinematic",
                "applies to aircraft: kinematic only",
            ),
        )
        for refused, key, why in unused:
            if refused:
                raise ValueError(f"{key}: has no effect on aircraft {self.aircraft!r} ({why})")
        if self.navigation.estimator == "ekf" and self.tracker.wind_estimate not in (
            "truth",
            WindEstimateSpec(),
        ):
            raise ValueError(
                "tracker.wind_estimate: has no effect with navigation.estimator ekf, which "
                "estimates the wind itself (only truth replaces its estimate)"
            )

    @property
    def rates(self) -> Rates:
        return Rates(self.sim_hz, self.tracker.fc_hz, self.trajectory.fs_hz)

    @property
    def n_ticks(self) -> int:
        return round(self.duration_s * self.sim_hz)

    def segments(self) -> list[Segment]:
        return [s.segment() for s in self.trajectory.segments]

    def to_yaml(self) -> str:
        return dump_yaml(self.model_dump(mode="json"), sort_keys=False)


def _set_dotted(raw: dict, dotted: str, value) -> None:
    """Set ``raw[a][b]...`` from ``a.b...``; ScenarioError naming the key when a part is not a
    section, an index is not a whole number or is out of range."""
    keys = dotted.split(".")
    node = raw
    for i, k in enumerate(keys):
        last = i == len(keys) - 1
        where = ".".join(keys[: i + 1])
        if isinstance(node, list):
            if not re.fullmatch(r"-?[0-9]+", k):
                raise ScenarioError(f"--set {dotted}: {where}: a list index must be an integer")
            j = int(k)
            if not -len(node) <= j < len(node):
                raise ScenarioError(
                    f"--set {dotted}: {where}: index {j} out of range (the list has "
                    f"{len(node)} item{'s' * (len(node) != 1)})"
                )
            if last:
                node[j] = value
            else:
                node = node[j]
        elif isinstance(node, dict):
            if last:
                node[k] = value
            else:
                if node.get(k) is None:  # absent, or a section left empty (``noise:``)
                    node[k] = {}
                node = node[k]
        else:
            parent = ".".join(keys[:i]) or dotted
            raise ScenarioError(f"--set {dotted}: {parent} is a value, not a section")


def parse_overrides(items: list[str]) -> list[tuple[str, object]]:
    out = []
    for item in items:
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or not key or any(not part for part in key.split(".")):
            raise ScenarioError(f"--set {item}: expected dotted.key=value")
        try:
            out.append((key, load_yaml(value)))
        except yaml.YAMLError as exc:
            why = getattr(exc, "problem", None) or "not a YAML value"
            raise ScenarioError(f"--set {key}: {value!r} is not a YAML value ({why})") from None
    return out


def load_scenario(path: str | Path, overrides: list[tuple[str, object]] = ()) -> Scenario:
    """Read, override and validate a scenario file; ScenarioError on any problem (a file of
    at most 1 MiB of UTF-8 YAML, ``tracker.config.read_config_mapping``)."""
    path = Path(path)
    try:
        raw = read_config_mapping(path, "scenario")
    except ValueError as exc:
        raise ScenarioError(str(exc)) from None
    for key, value in overrides:
        _set_dotted(raw, key, value)
    try:
        scn = Scenario.model_validate(raw)
    except ValidationError as exc:
        raise ScenarioError(f"{path}: {first_error(exc)}") from None
    except RecursionError:
        raise ScenarioError(f"{path}: nested too deeply to be a scenario") from None
    from tracker.sim.fleet_scenario import vehicle_scenarios

    each = [scn] if scn.vehicles is None else vehicle_scenarios(scn)  # a fleet: every vehicle's
    for one in (s for s in each if s.aircraft != "kinematic"):  # its profile loads, here: a
        from tracker.sim.plant_jsbsim import load_scenario_profile  # batch refuses it whole

        try:
            load_scenario_profile(one)
        except ScenarioError as exc:
            where = f"{one.name.rpartition('/')[2]}: " if scn.vehicles is not None else ""
            raise ScenarioError(f"{path}: {where}{exc}") from None
    return scn
