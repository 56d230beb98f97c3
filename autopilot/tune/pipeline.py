"""``uavtrack-sim tune``: an autopilot profile for any JSBSim fixed-wing, from nothing.

1. whether the rudder acts (``aircraft.command_response.rudder_acts``): no rudder, no yaw loop;
2. the envelope at the altitude (``envelope.find_envelope``: 1.3 x the lowest trim speed to
   the fastest at <= 90 % throttle);
3. trims and linear models at ``n_speeds`` airspeeds across it;
4. at mid-envelope: each command's lag and sign (``command_response``) and the pitch a banked
   turn needs (the altitude loop's bank compensation, from a trimmed 30 deg turn);
5. the gains, loop by loop, on the sampled linear models at every airspeed (``design``),
   scheduled with airspeed about mid-envelope (``AutopilotProfile.schedule_mps``), then all
   loops checked together and any that misses its targets with the others closed turned down;
6. the bandwidths identified on JSBSim at every airspeed (chirps and steps, as ``identify``).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from aircraft.command_response import acts, responses, rudder_acts
from aircraft.jsbsim_plant import JSBSimPlant
from aircraft.linear import linearize
from aircraft.trim import TrimError, trim
from aircraft.trim_spec import DEFAULT_SETTINGS
from autopilot.profile import AutopilotProfile, airframe_record
from autopilot.profile_sections import LoopReport, TuneReport
from autopilot.tune import design as d
from autopilot.tune import stages
from autopilot.tune.envelope import Envelope, find_envelope, first_guess_mps, warm
from autopilot.tune.evaluate import speed_point
from autopilot.tune.together import together

TURN_BANK_RAD = math.radians(30.0)
STALL_ALPHA_MARGIN_RAD = math.radians(2.0)  # the guard's stall angle: the stall trim's + this
RAISE, RAISES = 1.1, 3  # v_min raised by this factor, at most this often, to design at all


@dataclass(frozen=True)
class TuneSettings:
    altitude_m: float = 300.0
    rate_hz: float = 20.0
    bank_limit_deg: float = 30.0
    pitch_limit_deg: float = 15.0
    n_speeds: int = 3
    fine: bool = True  # False: coarse design grids (tests)
    identify: bool = True
    chirp_scale: float = 1.0  # < 1: shorter identification experiments (tests)

    def __post_init__(self) -> None:
        if self.n_speeds < 3:
            raise ValueError(f"tune designs at 3 or more airspeeds, not {self.n_speeds}")
        if not (self.altitude_m > 0 and self.rate_hz > 0):
            raise ValueError("altitude_m and rate_hz must be positive")


@dataclass(frozen=True)
class Tuned:
    profile: AutopilotProfile
    envelope: Envelope
    seconds: float
    altitude_m: float


def n_steps(s: TuneSettings) -> int:
    """How many times ``tune`` reports a step (for a progress bar)."""
    return 2 + s.n_speeds + len(STAGES) + (s.n_speeds if s.identify else 0)


def write_tuned(tuned: Tuned, aircraft: str, target) -> None:
    """Write the tuned profile to ``target`` with a header saying how it was made."""
    from autopilot.profile import dump_profile

    p = tuned.profile
    header = (
        f"# Autopilot profile of {aircraft}, written by `uavtrack-sim tune` at "
        f"{tuned.altitude_m:g} m ({tuned.seconds:.0f} s).\n"
        f"# Envelope {p.envelope.v_min_mps:g}-{p.envelope.v_max_mps:g} m/s: 1.3 x the lowest "
        "trim speed to the fastest at <= 90 % throttle. Gains designed on the sampled linear\n"
        "# models at the `tuned.speeds_mps` (phase margin >= 45 deg, gain margin >= 6 dB, "
        "overshoot <= 10 %), scheduled with airspeed\n# about `schedule_mps`; `identified`: "
        "the bandwidths on JSBSim at the same airspeeds. `tuned.loops.*.limited_by` says what "
        "stops each loop.\n"
    )
    dump_profile(p, target, header)


Step = Callable[[str], None]


def tune(aircraft: str, s: TuneSettings = TuneSettings(), step: Step = lambda _: None) -> Tuned:
    """The tuned profile of ``aircraft`` (module docstring). Raises ``EnvelopeError``,
    ``TrimError`` or ``DesignError`` with one line when it cannot. Where no gains keep a
    loop's stability and margins at the envelope's lowest speed, ``v_min`` is raised by
    ``RAISE`` (up to ``RAISES`` times) and the design done again: the envelope is then what
    the autopilot can fly, and the report says why."""
    t0 = time.perf_counter()
    plant = JSBSimPlant(aircraft)
    rudder = rudder_acts(plant, first_guess_mps(plant, s.altitude_m), s.altitude_m)
    settings = DEFAULT_SETTINGS.with_overrides(rudder=rudder)
    step("envelope")
    env = find_envelope(plant, s.altitude_m, settings, tick=lambda: None)
    v_lo, note = env.v_min_mps, None
    for attempt in range(RAISES + 1):
        try:
            speeds, profile, reports = _design_at(plant, s, settings, env, v_lo, rudder, step)
            break
        except d.DesignError as exc:
            if attempt == RAISES or v_lo * RAISE >= env.v_max_mps * 0.9:
                raise
            note = f"v_min raised from {env.v_min_mps:.4g} to {v_lo * RAISE:.4g} m/s: below, {exc}"
            v_lo *= RAISE
    if s.identify:
        profile, reports = _identify(aircraft, profile, speeds, s, reports, step)
    seconds = time.perf_counter() - t0
    tuned = TuneReport(
        speeds_mps=tuple(round(v, 3) for v in speeds),
        stall_mps=round(env.stall_mps, 3),
        envelope_note=note,
        loops=reports,
        seconds=round(seconds, 1),
        targets_met=not any(r.missed for r in reports.values()),
    )
    update = {"tuned": tuned, "airframe": airframe_record(aircraft)}
    return Tuned(profile.model_copy(update=update), env, seconds, s.altitude_m)


def _design_at(plant, s: TuneSettings, settings, env: Envelope, v_lo: float, rudder, step):
    """(speeds, profile, loop reports): linear models at ``n_speeds`` airspeeds from ``v_lo``
    to the envelope's top, the command responses and turn feedforwards at mid-envelope, and
    the gains designed on them."""
    speeds = [float(v) for v in np.linspace(v_lo, env.v_max_mps, s.n_speeds)]
    trims, models = [], []
    for i, v in enumerate(speeds):
        step(f"linearise at {v:.3g} m/s")
        tr = _trim_near(plant, v, s.altitude_m, settings, trims[-1] if trims else None)
        speeds[i] = tr.airspeed_mps
        trims.append(tr)
        models.append(linearize(plant, tr, settings))
    mid = trims[len(trims) // 2]
    step("command lags and signs")
    resp = responses(plant, mid, settings)
    k_bank, rudder_per_turn = _turn_feedforward(plant, mid, settings)
    rudder = rudder and acts(resp, "rudder")
    base = _skeleton(s, env, resp, rudder, (k_bank, rudder_per_turn), mid, (speeds[0], speeds[-1]))
    points = [speed_point(m, tr, base) for m, tr in zip(models, trims, strict=True)]
    profile, reports = _design(points, base, d.loops(base), s.fine, step)
    profile, reports = together(points, profile, d.loops(base), reports)
    return speeds, profile, reports


def _trim_near(plant, v: float, h: float, settings, neighbour):
    """The trim at ``v``, warm-started from ``neighbour``, else cold, else 2 % inward (an
    envelope end found by a plain Newton iteration that a full trim then misses)."""
    for v_try in (v, v * 0.98 if neighbour is not None else v * 1.02):
        for s in (warm(settings, neighbour), settings) if neighbour is not None else (settings,):
            try:
                return trim(plant, v_try, h, settings=s)
            except TrimError as exc:
                last = exc
    raise last


def _turn_feedforward(plant: JSBSimPlant, level, settings) -> tuple[float, float]:
    """From a trimmed 30 deg coordinated turn against the level trim: (k_bank, the pitch a
    level turn needs per (1/cos(phi) - 1); the rudder it needs per rad/s of turn rate)."""
    turn = trim(
        plant, level.airspeed_mps, level.altitude_m, bank_rad=TURN_BANK_RAD, settings=settings
    )
    k_bank = (turn.theta_rad - level.theta_rad) / (1.0 / math.cos(TURN_BANK_RAD) - 1.0)
    return max(0.0, k_bank), (turn.rudder - level.rudder) / turn.turn_rate_radps


def _skeleton(
    s, env, resp, rudder: bool, turn: tuple[float, float], mid, ends: tuple[float, float]
) -> AutopilotProfile:
    """The profile before its gains: envelope, rate, limits, conventions, lags, schedule,
    and the turn's feedforwards (pitch per 1/cos(phi) - 1, rudder per turn rate)."""
    k_bank, rudder_per_turn = turn
    sign = {
        "elevator": 1 if resp["elevator"].gain < 0 else -1,  # + : nose down
        "aileron": 1 if resp["aileron"].gain > 0 else -1,  # + : roll right
        "rudder": 1 if resp["rudder"].gain < 0 or not rudder else -1,  # + : yaw left
    }
    lags = {f"{ch}_tau_s": round(r.tau_s, 4) for ch, r in resp.items()}
    return AutopilotProfile.model_validate(
        {
            "envelope": {
                "v_min_mps": round(env.v_min_mps, 2),
                "v_max_mps": round(env.v_max_mps, 2),
            },
            "guard": {"stall_alpha_rad": round(env.stall_alpha_rad + STALL_ALPHA_MARGIN_RAD, 4)},
            "rate_hz": s.rate_hz,
            "schedule_mps": round(mid.airspeed_mps, 3),
            "signs": sign,
            "actuators": lags,
            "airspeed": {"kp": 0.0, "out_min": 0.0, "out_max": 1.0, "rate_max_per_s": 4.0},
            "heading": {"kp": 1e-9, "bank_limit_deg": s.bank_limit_deg},
            "roll": {"kp": 0.0, "out_min": -1.0, "out_max": 1.0},
            "yaw": {"k_turn": round(sign["rudder"] * rudder_per_turn, 4)} if rudder else None,
            "altitude": {
                "pid": {"kp": 0.0},
                "pitch_limit_deg": s.pitch_limit_deg,
                "k_bank": round(k_bank, 4),
            },
            "pitch": {"kp": 0.0, "out_min": -1.0, "out_max": 1.0},
        }
    )


# the airspeed loop twice: with the altitude loop open first (below the minimum-drag speed,
# holding altitude with the throttle fixed is unstable: measured on the J3Cub at 1.3 V_s),
# then again with it closed
STAGES = (
    ("roll", stages.design_roll),
    ("yaw", stages.design_yaw),
    ("heading", stages.design_heading),
    ("pitch", stages.design_pitch),
    ("airspeed", lambda *a: stages.design_airspeed(*a, provisional=True)),
    ("altitude", stages.design_altitude),
    ("airspeed", stages.design_airspeed),
)


def _design(points, p: AutopilotProfile, defs, fine: bool, step: Step):
    reports: dict[str, LoopReport] = {}
    for name, stage in STAGES:
        if name == "yaw" and p.yaw is None:
            continue
        step(f"design the {name} loop")
        p, rep = stage(points, p, defs, fine)
        if rep is not None:
            reports[name] = rep
    return p, reports


def _identify(aircraft, profile, speeds, s: TuneSettings, reports, step: Step):
    """The bandwidths on JSBSim at every airspeed (``identify_all``), into the profile, and
    each loop's identified bandwidth and step overshoot into its report."""
    from autopilot.identify.experiments import identify_all, to_identified

    points, runs = [], []
    for v in speeds:
        step(f"identify at {v:.3g} m/s")
        res = identify_all(aircraft, profile, v, s.altitude_m, scale=s.chirp_scale)
        runs.append(res)
        points.append(to_identified(res, round(v, 3), s.altitude_m))
    bw = {
        "airspeed": tuple(p.airspeed_bw_hz for p in points),
        "heading": tuple(p.heading_bw_hz for p in points),
        "altitude": tuple(p.altitude_bw_hz or float("nan") for p in points),
    }
    out = {}
    for name, r in reports.items():
        if name in bw:
            over = tuple(round(res[name].step.overshoot_pct, 1) for res in runs)
            r = r.model_copy(
                update={"identified_bw_hz": bw[name], "identified_overshoot_pct": over}
            )
        out[name] = r
    return profile.model_copy(update={"identified": tuple(points)}), out
