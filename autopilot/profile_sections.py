"""Sections of the autopilot profile that hold airframe data and measurements: the command
conventions, the actuators' lags, the trim's search space, the identified bandwidths and the
report of how ``uavtrack-sim tune`` designed the gains."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from aircraft.settle import SettleSpec
from aircraft.trim_spec import DEFAULT_SETTINGS, TrimSettings
from tracker.config import Frozen


class SignSpec(Frozen):
    """The airframe's command conventions against the loops' own (+1: the same, -1: reversed).

    The loops assume (as JSBSim's usual convention and our airframe do) that a positive
    elevator command pitches the nose DOWN, a positive aileron command rolls RIGHT and a
    positive rudder command yaws LEFT. ``uavtrack-sim tune`` measures them at trim (the signs
    of dq'/d elevator, dp'/d aileron and dr'/d rudder)."""

    elevator: Literal[1, -1] = 1
    aileron: Literal[1, -1] = 1
    rudder: Literal[1, -1] = 1


class ActuatorSpec(Frozen):
    """First-order lags from each command to its effect, s (0: none), as the linear model
    sees them: the servo and, for the throttle, the engine and propeller (``tune`` measures
    them from step responses with the rigid body frozen)."""

    throttle_tau_s: float = Field(0.0, ge=0)
    elevator_tau_s: float = Field(0.0, ge=0)
    aileron_tau_s: float = Field(0.0, ge=0)
    rudder_tau_s: float = Field(0.0, ge=0)

    def taus(self) -> tuple[float, float, float, float]:
        """(throttle, elevator, aileron, rudder) lags, s."""
        return (self.throttle_tau_s, self.elevator_tau_s, self.aileron_tau_s, self.rudder_tau_s)


class TrimSpec(Frozen):
    """Where the trim looks (the unknowns' bounds and first guess) and how long the engines
    may take to settle; defaults suit most fixed-wings (``aircraft/trim_spec.py``)."""

    alpha_min_rad: float = DEFAULT_SETTINGS.bounds["alpha"][0]
    alpha_max_rad: float = DEFAULT_SETTINGS.bounds["alpha"][1]
    alpha_guess_rad: float = DEFAULT_SETTINGS.guess["alpha"]
    throttle_guess: float = Field(DEFAULT_SETTINGS.guess["throttle"], ge=0, le=1)
    elevator_guess: float = Field(DEFAULT_SETTINGS.guess["elevator"], ge=-1, le=1)
    settle_min_s: float = Field(SettleSpec().min_s, gt=0)
    settle_max_s: float = Field(SettleSpec().max_s, gt=0)
    preload_s: float | None = Field(None, ge=0)  # None: when an actuator has free play

    @model_validator(mode="after")
    def _order(self) -> TrimSpec:
        if not self.alpha_min_rad < self.alpha_guess_rad < self.alpha_max_rad:
            raise ValueError("need alpha_min_rad < alpha_guess_rad < alpha_max_rad")
        if self.settle_max_s < self.settle_min_s:
            raise ValueError("settle_max_s must not be below settle_min_s")
        return self

    def settings(self, rudder: bool) -> TrimSettings:
        return DEFAULT_SETTINGS.with_overrides(
            bounds={"alpha": (self.alpha_min_rad, self.alpha_max_rad)},
            guess={
                "alpha": self.alpha_guess_rad,
                "throttle": self.throttle_guess,
                "elevator": self.elevator_guess,
            },
            rudder=rudder,
            settle=SettleSpec(min_s=self.settle_min_s, max_s=self.settle_max_s),
            preload_s=self.preload_s,
        )


class FittedModel(Frozen):
    """A fitted inner-loop model: num/den in s (descending powers) and a delay."""

    num: tuple[float, ...]
    den: tuple[float, ...]
    delay_s: float = 0.0


class Identified(Frozen):
    """Bandwidths identified from time responses at a trim point (``uavtrack-sim identify``)."""

    airspeed_mps: float
    altitude_m: float
    airspeed_bw_hz: float = Field(gt=0)
    heading_bw_hz: float = Field(gt=0)
    # None: the altitude loop's response did not cross -3 dB in the band (the c172x's own
    # autopilot, its elevator's free play: the tracking law does not need it)
    altitude_bw_hz: float | None = Field(None, gt=0)
    airspeed_model: FittedModel | None = None
    heading_model: FittedModel | None = None
    altitude_model: FittedModel | None = None


class LoopPoint(Frozen):
    """One designed loop at one airspeed, on the sampled linear model."""

    airspeed_mps: float
    bandwidth_hz: float | None = None  # closed loop, -3 dB (None: a damper, no bandwidth)
    crossover_hz: float | None = None  # where the loop transfer falls through 1
    phase_margin_deg: float
    gain_margin_db: float
    overshoot_pct: float | None = None
    damping: float | None = None  # the yaw damper: the Dutch roll's damping ratio


class LoopReport(Frozen):
    """How one loop was designed: what stopped its bandwidth from going higher, and where;
    ``missed``: the targets it misses with every loop closed (none: it meets them all)."""

    limited_by: str
    points: tuple[LoopPoint, ...]
    missed: tuple[str, ...] = ()
    identified_bw_hz: tuple[float, ...] = ()  # on JSBSim, at the same airspeeds (if any)
    identified_overshoot_pct: tuple[float, ...] = ()  # its step on JSBSim, at those airspeeds


class TuneReport(Frozen):
    """Written by ``uavtrack-sim tune``: the targets, the speeds, each loop's report."""

    phase_margin_deg: float = 45.0
    gain_margin_db: float = 6.0
    overshoot_pct: float = 10.0
    speeds_mps: tuple[float, ...]
    stall_mps: float | None = None
    envelope_note: str | None = None  # why v_min is above 1.3 x the lowest trim speed
    loops: dict[str, LoopReport]
    seconds: float | None = None  # how long the tune took (wall clock; a record, not a check)
    # every loop meets its targets with the others closed; false: a profile `tune --accept`
    # wrote all the same (a run with it says so at its start)
    targets_met: bool = True

    @model_validator(mode="after")
    def _met_is_what_the_loops_say(self) -> TuneReport:
        missed = [name for name, r in self.loops.items() if r.missed]
        if self.targets_met and missed:
            raise ValueError(f"targets_met: true, but the {', '.join(missed)} loop(s) miss targets")
        return self

    def misses(self) -> list[str]:
        """One phrase per loop that misses its targets: "the pitch loop misses overshoot ..."."""
        return [
            f"the {name} loop misses {', '.join(r.missed)}"
            for name, r in self.loops.items()
            if r.missed
        ]


class AirframeRecord(Frozen):
    """The airframe a profile was made for: its model name (the XML file's stem) and the
    SHA-256 of that XML file's bytes. A scenario that flies the profile on another airframe,
    or on this one changed since, is refused (``profile_check: false`` flies it with a
    warning): gains tuned for one airframe say nothing about another."""

    name: str = Field(min_length=1)
    xml_sha256: str = Field(pattern=r"^[0-9a-f]{64}$")
