"""The sections of a scenario file, each a frozen pydantic model (unknown keys are errors).

Units are in the key names; degrees only where a key ends in ``_deg``. ``tracker.sim.scenario``
assembles them and checks what spans sections (rates, which keys act on which aircraft);
the ``trajectory`` section is in ``tracker.sim.mission_spec``.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, SerializeAsAny, model_validator

from tracker.config import AIRSPEED_MAX_MPS, EnvelopeSpec, Frozen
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


class WindSpec(Frozen):
    """Steady wind, NED m/s, the direction the air moves TOWARD."""

    north_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)
    east_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)
    down_mps: float = Field(0.0, ge=-MAX_WIND_MPS, le=MAX_WIND_MPS)


class TurbulenceSpec(Frozen):
    severity: int = Field(0, ge=0, le=7)  # Milspec Dryden: 3 light, 4 moderate, 6 severe
    wind_at_20ft_mps: float = Field(0.0, ge=0, le=MAX_WIND_MPS)


class MetricsSpec(Frozen):
    """How a run is judged (``tracker.sim.verdict``): the true position error must stay below
    ``converge_radius_m`` to have converged; above ``lost_radius_m`` after being inside it,
    the track is lost."""

    converge_radius_m: float = Field(10.0, gt=0, le=MAX_POSITION_M)
    lost_radius_m: float = Field(100.0, gt=0, le=MAX_POSITION_M)

    @model_validator(mode="after")
    def _order(self) -> MetricsSpec:
        if not self.converge_radius_m < self.lost_radius_m:
            raise ValueError(
                f"converge_radius_m ({self.converge_radius_m:g} m) must be below "
                f"lost_radius_m ({self.lost_radius_m:g} m)"
            )
        return self


class LogSpec(Frozen):
    state_hz: float | None = Field(None, gt=0, le=MAX_RATE_HZ)  # /aircraft/state; sim rate
    pose_hz: float = Field(10.0, gt=0, le=MAX_RATE_HZ)  # /aircraft/pose, /reference/pose, /tf
