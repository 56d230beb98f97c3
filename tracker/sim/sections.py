"""The sections of a scenario file, each a frozen pydantic model (unknown keys are errors).

Units are in the key names; degrees only where a key ends in ``_deg``. ``tracker.sim.scenario``
assembles them and checks what spans sections (rates, which keys act on which aircraft);
the ``trajectory`` section is in ``tracker.sim.mission_spec``.
Over 300 lines: one small model per section, side by side, each with its ranges' reasons.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field, SerializeAsAny, field_validator, model_validator

from tracker.config import AIRSPEED_MAX_MPS, EnvelopeSpec, Frozen
from tracker.sim.atmosphere import (
    LEVELS,
    SHEAR_REF_HEIGHT_M,
    SHEAR_ROUGHNESS_M,
    level_wind_at_20ft_mps,
    severity_index,
    shear_factor,
    turbulence_sigmas_mps,
)
from tracker.sim.registry import law_entry

# The ranges of the physical quantities (README, Scenario format), each with its reason:
MAX_DURATION_S = 36_000.0  # 10 h: the metrics and the reference path are held in memory
MAX_RATE_HZ = 1000.0  # JSBSim's default step is 120 Hz; beyond 1 kHz only the cost grows
MAX_ERROR_M = 10_000.0  # an initial error beyond 10 km is navigation, not tracking
MAX_POSITION_M = 100_000.0  # the flat north-east frame: 0.8 km below the sphere at 100 km
MAX_TURN_RATE_RADPS = 1.0  # 1 rad/s at 10 m/s already banks 46 deg
MAX_WIND_MPS = 100.0  # hurricane force is 33 m/s: beyond 100 m/s nothing here flies
ALTITUDE_MAX_M = 20_000.0  # above it none of the airframes here trims (a stated band)


class KinematicSpec(Frozen):
    """Inner loops of the kinematic aircraft, eqs. (3)-(4)."""

    airspeed_bw_hz: float = Field(0.3, gt=0, le=50)  # a 50 Hz inner loop is a servo's
    heading_bw_hz: float = Field(0.2, gt=0, le=50)
    order: Literal[1, 2] = 1
    zeta: float = Field(0.7, gt=0, le=10)
    delay_s: float = Field(0.0, ge=0, le=10)  # a 10 s dead time is a broken link


class OriginSpec(Frozen):
    lat_deg: float = Field(47.0, ge=-89, le=89)
    lon_deg: float = Field(8.0, ge=-180, le=180)


class TrackingErrorSpec(Frozen):
    """The paper's initial condition: the error (xe, ye, psie) to the reference start."""

    x_e_m: float = Field(0.0, ge=-MAX_ERROR_M, le=MAX_ERROR_M)
    y_e_m: float = Field(0.0, ge=-MAX_ERROR_M, le=MAX_ERROR_M)
    psi_e_rad: float = Field(0.0, ge=-math.pi, le=math.pi)  # the error is wrapped to +-pi


class PoseSpec(Frozen):
    x_m: float = Field(0.0, ge=-MAX_POSITION_M, le=MAX_POSITION_M)
    y_m: float = Field(0.0, ge=-MAX_POSITION_M, le=MAX_POSITION_M)
    psi_deg: float = Field(0.0, ge=-360, le=360)  # one turn either way


class InitialSpec(Frozen):
    """Either ``tracking_error`` (relative to the reference start) or an absolute ``pose``."""

    tracking_error: TrackingErrorSpec | None = None
    pose: PoseSpec | None = None
    airspeed_mps: float | None = Field(
        None, gt=0, le=AIRSPEED_MAX_MPS
    )  # default: the reference's V_r at t = 0

    @model_validator(mode="after")
    def _one(self) -> InitialSpec:
        if (self.tracking_error is None) == (self.pose is None):
            raise ValueError("give exactly one of tracking_error or pose")
        return self


class GainsSpec(Frozen):
    k_x: float = Field(gt=0, le=100)  # 1/s: a 100 rad/s position loop needs a 3 kHz f_c
    k_y: float = Field(gt=0, le=10)  # 1/m


class LawSpec(Frozen):
    """``tracker.law``: a registered law by name, ``low2010`` or ``{kind: low2010, ...}``;
    the keys beside ``kind`` are the law's own parameters, validated by its registry entry."""

    kind: str = "low2010"
    params: SerializeAsAny[Frozen] | None = None  # validated by the law's entry

    @model_validator(mode="before")
    @classmethod
    def _from_yaml(cls, raw):
        if isinstance(raw, str):
            raw = {"kind": raw}
        if isinstance(raw, dict) and "params" not in raw:
            raw = dict(raw)
            kind = raw.pop("kind", "low2010")
            raw = {"kind": kind, "params": raw}
        if isinstance(raw, dict):
            entry = law_entry(raw["kind"]) if isinstance(raw.get("kind"), str) else None
            if entry is not None and not isinstance(raw["params"], Frozen):
                raw["params"] = entry.params.model_validate(raw["params"] or {})
        return raw

    def resolved_params(self) -> Frozen:
        return self.params if self.params is not None else law_entry(self.kind).params()


class WindEstimateSpec(Frozen):
    """The wind estimate of a ground-referenced law: a low-pass of GPS ground velocity minus
    the airspeed along the heading (``tracker.navigation.wind``)."""

    tau_s: float = Field(10.0, gt=0, le=3600)  # a time constant beyond an hour is a constant


class TrackerSpec(Frozen):
    law: LawSpec = LawSpec()
    wind_estimate: Literal["truth"] | WindEstimateSpec = WindEstimateSpec()
    gains: Literal["auto"] | GainsSpec = "auto"
    fc_hz: float = Field(5.0, gt=0, le=MAX_RATE_HZ)
    envelope: EnvelopeSpec | None = None  # default: the autopilot profile's envelope
    turn_rate_feedforward: bool = False
    design_fraction: float = Field(0.5, gt=0, lt=1)


class ShearSpec(Frozen):
    """Steady wind shear with height, MIL-F-8785C's log profile (``tracker.sim.atmosphere``):
    the wind of ``wind`` blows at ``reference_height_m`` above the ground and scales by
    ln(h / z0) / ln(h_ref / z0) at the height h the aircraft flies (followed every step)."""

    reference_height_m: float = Field(SHEAR_REF_HEIGHT_M, gt=0, le=ALTITUDE_MAX_M)  # 20 ft
    roughness_m: float = Field(SHEAR_ROUGHNESS_M, gt=0, le=100)  # z0: 2 ft; 0.15 ft terminal

    @model_validator(mode="after")
    def _order(self) -> ShearSpec:
        if not self.roughness_m < self.reference_height_m:
            raise ValueError(
                f"roughness_m ({self.roughness_m:g} m) must be below reference_height_m "
                f"({self.reference_height_m:g} m)"
            )
        return self


class WindSpec(Frozen):
    """Steady wind, NED m/s, the direction the air moves TOWARD; with ``shear`` it is the
    wind at the shear's reference height."""

    north_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)
    east_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)
    down_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)
    shear: ShearSpec | None = None

    def horizontal_at_mps(self, height_m: float) -> tuple[float, float]:
        """(north, east) of the steady wind at ``height_m`` above the ground."""
        f = 1.0 if self.shear is None else shear_factor(height_m, *self.shear_args)
        return self.north_mps * f, self.east_mps * f

    @property
    def shear_args(self) -> tuple[float, float]:
        sh = self.shear
        return (sh.reference_height_m, sh.roughness_m) if sh else (1.0, 0.5)


class GustSpec(Frozen):
    """MIL-F-8785C's discrete gust, 1 - cos (3.7.4), as JSBSim flies it: from ``start_s`` the
    gust velocity rises as (1 - cos(pi t / rise_s)) / 2 to its peak, holds ``hold_s``, and
    falls back the same way over ``decay_s``. The peak (north, east, down) m/s is the
    direction the air moves toward, in the local frame, added to the steady wind."""

    start_s: float = Field(ge=0, le=MAX_DURATION_S)
    rise_s: float = Field(gt=0, le=600)  # a 10 min ramp is a change of wind, not a gust
    hold_s: float = Field(0.0, ge=0, le=MAX_DURATION_S)
    decay_s: float = Field(gt=0, le=600)
    north_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)
    east_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)
    down_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)

    @model_validator(mode="after")
    def _some(self) -> GustSpec:
        if self.magnitude_mps == 0.0:
            raise ValueError("a gust needs a velocity: north_mps, east_mps or down_mps")
        return self

    @property
    def magnitude_mps(self) -> float:
        return math.sqrt(self.north_mps**2 + self.east_mps**2 + self.down_mps**2)


class TurbulenceSpec(Frozen):
    """Milspec Dryden turbulence (``tracker.sim.atmosphere``). ``severity``: a level of
    MIL-F-8785C (``light``, ``moderate``, ``severe``: the spec's intensity at every height)
    or the probability-of-exceedance index 0-7 (0 off; 3, 4, 6 are the three levels).
    ``wind_at_20ft_mps`` overrides the level's wind at 20 ft (light 15 kt, moderate 30 kt,
    severe 45 kt), which alone sets the intensity at or below 1000 ft; the indices 1, 2, 5
    and 7 need it. ``gust``: one discrete 1 - cos gust."""

    severity: Literal["light", "moderate", "severe"] | Annotated[int, Field(ge=0, le=7)] = 0
    wind_at_20ft_mps: float | None = Field(None, ge=0, le=MAX_WIND_MPS)  # None: the level's
    gust: GustSpec | None = None

    @field_validator("severity", mode="before")
    @classmethod
    def _level(cls, v):
        if isinstance(v, str) and v.strip().isdigit():
            return int(v)
        if isinstance(v, str) and v not in LEVELS:
            raise ValueError(f"{v!r} is not a level ({', '.join(LEVELS)}) nor an index 0-7")
        return v

    @model_validator(mode="after")
    def _w20(self) -> TurbulenceSpec:
        if self.index and self.wind_at_20ft_mps == 0.0:
            raise ValueError("wind_at_20ft_mps must be > 0 when severity > 0")
        if self.index and self.w20_mps is None:
            raise ValueError(
                f"wind_at_20ft_mps: severity {self.severity} has no wind at 20 ft in "
                "MIL-F-8785C (light, moderate, severe: 3, 4, 6 do); give wind_at_20ft_mps"
            )
        return self

    @property
    def index(self) -> int:
        """JSBSim's probability-of-exceedance index (0: off)."""
        return severity_index(self.severity)

    @property
    def w20_mps(self) -> float | None:
        """The wind at 20 ft the intensity comes from below 1000 ft."""
        if self.wind_at_20ft_mps is not None:
            return self.wind_at_20ft_mps
        return level_wind_at_20ft_mps(self.index)

    def sigmas_mps(self, height_m: float) -> tuple[float, float, float]:
        """(sigma_u, sigma_v, sigma_w) at ``height_m`` (0 when off)."""
        if not self.index:
            return 0.0, 0.0, 0.0
        return turbulence_sigmas_mps(self.index, self.w20_mps, height_m)


CONVERGE_RADIUS_MIN_M = 10.0  # the default R_c where the GPS noise is small
GPS_SIGMAS = 3.0  # the default R_c: 3 sigma of the GPS noise (a law cannot beat its fixes)
LOST_OVER_CONVERGE = 10.0  # the default R_l: 10 R_c


class MetricsSpec(Frozen):
    """How a run is judged (``tracker.sim.verdict``): the error must stay below
    ``converge_radius_m`` to have converged; above ``lost_radius_m`` after being inside it,
    the track is lost. The trajectory verdict judges the true position error, the path
    verdict the path error, with the same radii. Not given, they come from the scenario
    (``radii_m``): R_c = max(10 m, 3 sigma of the GPS noise), R_l = 10 R_c."""

    converge_radius_m: float | None = Field(None, gt=0, le=MAX_POSITION_M)
    lost_radius_m: float | None = Field(None, gt=0, le=MAX_POSITION_M)

    def radii_m(self, gps_sigma_m: float) -> tuple[float, float]:
        """(R_c, R_l): the keys, or their defaults for a GPS noise of ``gps_sigma_m``."""
        r_c = self.converge_radius_m
        if r_c is None:
            r_c = max(CONVERGE_RADIUS_MIN_M, GPS_SIGMAS * gps_sigma_m)
        r_l = LOST_OVER_CONVERGE * r_c if self.lost_radius_m is None else self.lost_radius_m
        return r_c, r_l

    @model_validator(mode="after")
    def _order(self) -> MetricsSpec:
        if None in (self.converge_radius_m, self.lost_radius_m):
            return self  # checked with the derived one (Scenario.verdict_radii_m)
        if not self.converge_radius_m < self.lost_radius_m:
            raise ValueError(
                f"converge_radius_m ({self.converge_radius_m:g} m) must be below "
                f"lost_radius_m ({self.lost_radius_m:g} m)"
            )
        return self


class LogSpec(Frozen):
    state_hz: float | None = Field(None, gt=0, le=MAX_RATE_HZ)  # /aircraft/state; sim rate
    pose_hz: float = Field(10.0, gt=0, le=MAX_RATE_HZ)  # /aircraft/pose, /reference/pose, /tf
