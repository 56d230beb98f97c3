"""What every autopilot profile holds, whichever autopilot flies the airframe: the envelope,
the guard, the rate the Python side steps at, the trim's search space, the identified
bandwidths (one point, or one per airspeed) and how ``tune`` made it."""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field, field_validator, model_validator

from autopilot.pid import PIDGains
from autopilot.profile_sections import AirframeRecord, Identified, TrimSpec, TuneReport
from tracker.config import EnvelopeSpec, Frozen

_UNBOUNDED = {"allow_inf_nan": True}  # .inf: no limit (a nan is still refused, by _no_nan)


class PIDSpec(Frozen):
    """A PID loop's gains (finite) and its output and rate limits (``.inf``: none)."""

    kp: float = Field(ge=-1e6, le=1e6)
    ki: float = Field(0.0, ge=-1e6, le=1e6)
    kd: float = Field(0.0, ge=-1e6, le=1e6)
    tau_d_s: float = Field(0.05, gt=0, le=100)
    out_min: float = Field(-math.inf, **_UNBOUNDED)
    out_max: float = Field(math.inf, **_UNBOUNDED)
    rate_max_per_s: float = Field(math.inf, gt=0, **_UNBOUNDED)

    @field_validator("out_min", "out_max", "rate_max_per_s")
    @classmethod
    def _no_nan(cls, v: float) -> float:
        if math.isnan(v):
            raise ValueError("a limit is a number or .inf (none), not .nan")
        return v

    @model_validator(mode="after")
    def _order(self) -> PIDSpec:
        if not self.out_min < self.out_max:
            raise ValueError("out_min must be below out_max")
        return self

    def gains(self, sign: float = 1.0) -> PIDGains:
        """The gains, with kp, ki, kd multiplied by ``sign`` (an airframe's convention)."""
        d = self.model_dump()
        for k in ("kp", "ki", "kd"):
            d[k] *= sign
        return PIDGains(**d)


class GuardSpec(Frozen):
    """Where a flight of this airframe is declared diverged (``tracker.sim.guards``)."""

    min_height_agl_m: float = Field(2.0, ge=0)  # ground contact
    max_bank_deg: float = Field(80.0, gt=0, lt=180)
    max_pitch_deg: float = Field(60.0, gt=0, le=90)
    stall_alpha_rad: float = Field(0.40, gt=0, lt=1.5)  # the wing's stall angle of attack
    stall_hold_s: float = Field(2.0, gt=0)  # a stall held this long stops the flight


class ProfileBase(Frozen):
    # the airframe it was made for (None: a profile written before the record existed, not
    # checked); ``autopilot.profile.airframe_mismatch``
    airframe: AirframeRecord | None = None
    envelope: EnvelopeSpec
    guard: GuardSpec = GuardSpec()
    rate_hz: float = Field(
        40.0, gt=0, le=1000
    )  # the autopilot's own rate; sim_hz / rate_hz an integer
    trim: TrimSpec = TrimSpec()
    # one point, or one per airspeed (``uavtrack-sim tune`` identifies at three or more)
    identified: Identified | tuple[Identified, ...] | None = None
    tuned: TuneReport | None = None  # how ``uavtrack-sim tune`` designed the gains

    @field_validator("identified")
    @classmethod
    def _points_sorted(cls, v):
        if isinstance(v, tuple):
            if not v:
                raise ValueError("identified: an empty list (leave it out instead)")
            speeds = [p.airspeed_mps for p in v]
            if speeds != sorted(set(speeds)):
                raise ValueError("identified: points must be at distinct, increasing airspeeds")
        return v

    @property
    def identified_points(self) -> tuple[Identified, ...]:
        """The identified points by increasing airspeed (empty when none)."""
        if self.identified is None:
            return ()
        return self.identified if isinstance(self.identified, tuple) else (self.identified,)

    def bandwidths_at(self, airspeed_mps: float) -> tuple[float, float]:
        """(B_v, B_psi) [Hz] at ``airspeed_mps``: linear between the identified points, the
        nearest one's outside them."""
        pts = self.identified_points
        if not pts:
            raise ValueError("the profile has no identified bandwidths")
        vs = [p.airspeed_mps for p in pts]
        return (
            float(np.interp(airspeed_mps, vs, [p.airspeed_bw_hz for p in pts])),
            float(np.interp(airspeed_mps, vs, [p.heading_bw_hz for p in pts])),
        )

    def lowest_bandwidths(self, v_lo_mps: float, v_hi_mps: float) -> tuple[float, float]:
        """The lowest (B_v, B_psi) [Hz] over the airspeeds [v_lo, v_hi] (each may come from a
        different airspeed: piecewise linear, so the lowest lies at an end or a point)."""
        vs = [v_lo_mps, v_hi_mps] + [
            p.airspeed_mps for p in self.identified_points if v_lo_mps < p.airspeed_mps < v_hi_mps
        ]
        at = [self.bandwidths_at(v) for v in vs]
        return min(b[0] for b in at), min(b[1] for b in at)
