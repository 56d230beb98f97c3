"""The paper's law in the ground frame (``tracker.law: low2010_wind``): our extension, not the
paper's. Eqs. (8), (22)-(23) written for course chi and ground speed V_g instead of heading psi
and airspeed V, then the wind triangle turns the ground-velocity command into the airspeed and
heading commands the autopilots take (README, Theory notes: "Tracking in wind").

    error (8) with chi:   x_e, y_e from R(chi) (p_r - p),  chi_e = psi_r - chi
    (22) in the ground:   V_g,c = k_x x_e + V_r cos(chi_e)
    (23) in the ground:   chi_c = psi_r + atan(k_y y_e)
    wind triangle:        v_a,c = V_g,c (cos chi_c, sin chi_c) - W^,  V_c = |v_a,c|,
                          psi_c = atan2(v_a,c east, v_a,c north)

The envelope holds the path first: the course chi_c is kept and only the ground speed along it
is clipped, to what the airspeed envelope allows along that course (the along-track error
absorbs the rest). The ground speed at airspeed A along chi is W_par + sqrt(A^2 - W_perp^2),
increasing in A, so clipping the airspeed and clipping the ground speed are the same act. On
a turn the along-track error the speed cannot remove would turn the course too (toward the
point, off the path), so eq. (23) is then taken to the reference moved along its path by that
much, (V_g - V_g,c) / k_x: zero inside the envelope. And on a turn whose lap the envelope
cannot fly on schedule the speed aims at the along-track error of the re-timed lap
(``tracker.laws.along_track``): V_g,c = k_x (x_e - e*) + V_r cos(chi_e) / (1 + de*/ds).

Turn-rate feedforward: the ground track turns at omega_r; with the wind constant the air
velocity turns at psi' = omega_r (v_a . v_g) / |v_a|^2 = omega_r V_g cos(c) / V_a (c the crab
angle), and the heading autopilot's bank atan(V_a psi' / g) is then atan(V_g omega_r cos(c) /
g): the lateral acceleration V_g omega_r of the ground turn, less its share along the air
velocity (which changes the airspeed, not the heading). In calm air every formula here is the
paper's (tests/unit/test_low2010_wind.py).

When the wind beats the aircraft. Along a course the envelope also gives the ground speeds
of the nose held INTO the wind, W_par - sqrt(A^2 - W_perp^2), wherever the tail wind W_par
exceeds sqrt(v_min^2 - W_perp^2): a tail wind too strong for v_min is flown at the least
ground speed, heading into the wind (40 m/s of tail wind at v_min 20 m/s: 20 m/s over the
ground, not the 60 m/s of the nose downwind). Where no airspeed of the envelope gives
forward progress along the course (a crosswind or a head wind above v_max) the course cannot
be held, and the law takes the least drift, NPFG's bearing feasibility pushed to its end:
nose straight into the wind at v_max, drifting at |W| - v_max. And where the wind is at or
above v_max no closed path and no schedule can be kept (every course upwind is lost, and a
chase downwind is a one-way trip): the law then asks the least ground speed along every
course it can hold (measured on the paper's circle, 300 s: 5.2 m/s of net drift in a 40 m/s
wind on the kinematic aircraft, the floor |W| - v_max being 5 m/s). ``course_held`` and
``speed_held`` say which held; ``tracker.flight.events`` reports the time spent without.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from tracker.angles import unwrap_near
from tracker.laws.along_track import NO_PLAN, AlongTrackPlan, along_track_plan, schedule_fits
from tracker.laws.base import Envelope, LawOutput
from tracker.laws.error import tracking_error
from tracker.laws.guidance import heading_rate_radps
from tracker.laws.low2010 import Gains
from tracker.messages import NavEstimate, PoseMeasurement, ReferencePose, TrackingError

MIN_COURSE_SPEED_MPS = 1.0  # below this ground speed the GPS course is noise: use the heading


class WindCommand(NamedTuple):
    """One control sample of the ground-referenced law (SI, radians)."""

    error: TrackingError  # eq. (8) in the course frame: (x_e, y_e, chi_e)
    v_g_cmd_mps: float  # ground speed along chi_c, after the envelope
    v_g_cmd_unsat_mps: float  # eq. (22) in the ground frame
    chi_cmd_rad: float  # eq. (23) in the ground frame (not unwrapped)
    airspeed_cmd_mps: float  # |v_g,c - W^| after the envelope
    airspeed_cmd_unsat_mps: float  # the airspeed eq. (22) asks; negative: behind W_par
    psi_cmd_rad: float  # the air velocity's direction, continuous (unwrapped)
    heading_rate_ff_radps: float  # psi' of the ground turn at omega_r in this wind
    course_held: bool  # False: no airspeed gives forward progress along chi_c (least drift)
    speed_held: bool = True  # False: a tail wind beyond v_min, faster than asked (or |W| >= v_max)

    @property
    def saturated(self) -> bool:
        return self.airspeed_cmd_mps != self.airspeed_cmd_unsat_mps


def course_rad(nav: NavEstimate) -> float:
    """The course chi = atan2(v_east, v_north) of the GPS ground velocity; the heading where
    the velocity is not measured (NaN) or too slow to give a direction."""
    v_n, v_e = nav.v_north_mps, nav.v_east_mps
    if math.isfinite(v_n) and math.isfinite(v_e) and math.hypot(v_n, v_e) >= MIN_COURSE_SPEED_MPS:
        return math.atan2(v_e, v_n)
    return nav.psi_rad


def wind_of(nav: NavEstimate) -> tuple[float, float]:
    """The wind estimate (north, east) [m/s]; calm air where the navigation gives none."""
    w_n, w_e = nav.wind_north_mps, nav.wind_east_mps
    if math.isfinite(w_n) and math.isfinite(w_e):
        return w_n, w_e
    return 0.0, 0.0


def ground_speed_at_airspeed(airspeed_mps: float, w_par_mps: float, w_perp_mps: float) -> float:
    """The ground speed along a course at the given airspeed: W_par + sqrt(A^2 - W_perp^2),
    W_par and W_perp the wind along and across the course. NaN when |W_perp| > A (the
    crosswind alone is faster than the aircraft: that course cannot be flown)."""
    d = airspeed_mps * airspeed_mps - w_perp_mps * w_perp_mps
    return w_par_mps + math.sqrt(d) if d >= 0.0 else math.nan


def _signed_airspeed(v_g_mps: float, w_par_mps: float, w_perp_mps: float) -> float:
    """|v_g ĉ - W| with the sign of (v_g - W_par): the inverse of ground_speed_at_airspeed,
    continuous through the ground speeds no airspeed along ĉ gives (then negative, below any
    envelope, like a negative V_c of eq. 22). Calm air: exactly v_g."""
    if w_par_mps == 0.0 and w_perp_mps == 0.0:
        return v_g_mps
    d = v_g_mps - w_par_mps
    return math.copysign(math.hypot(d, w_perp_mps), d)


def along_path(ref: ReferencePose, arc_m: float) -> ReferencePose:
    """The reference pose moved ``arc_m`` along its path (forward if positive), the path taken
    as the turn it is on now: curvature kappa = omega_r / V_r, exact for a circle or a line."""
    kappa = ref.omega_radps / ref.v_mps if ref.v_mps > 0.0 else 0.0
    turn = kappa * arc_m
    if abs(turn) < 1e-9:
        c, s = math.cos(ref.psi_rad), math.sin(ref.psi_rad)
        return ref._replace(x_m=ref.x_m + arc_m * c, y_m=ref.y_m + arc_m * s)
    psi = ref.psi_rad + turn
    x = ref.x_m + (math.sin(psi) - math.sin(ref.psi_rad)) / kappa
    y = ref.y_m - (math.cos(psi) - math.cos(ref.psi_rad)) / kappa
    return ref._replace(x_m=x, y_m=y, psi_rad=psi)


class _Speed(NamedTuple):
    """The envelope's verdict on a ground-speed command along a course."""

    v_g_mps: float  # the ground speed along the course (its projection where not held)
    airspeed_mps: float
    airspeed_unsat_mps: float
    held: bool  # the course can be flown with forward progress
    w_par_mps: float
    w_perp_mps: float
    speed_held: bool = True  # False: the tail wind beats v_min and is faster than asked


def _clip_along(v_g_unsat: float, chi_rad: float, wind_ne: tuple[float, float], env) -> _Speed:
    """The path-first rule: keep the course, clip the ground speed along it to what the
    envelope allows there (module docstring, "When the wind beats the aircraft").

    Along the course the envelope gives two sets of ground speeds: nose along the course,
    [W_par + s(v_min), W_par + s(v_max)], and, where the tail wind W_par exceeds s(v_min),
    nose into the wind, [max(0, W_par - s(v_max)), W_par - s(v_min)], s(A) = sqrt(A^2 -
    W_perp^2). The one nearer the asked ground speed is taken: a tail wind too strong for
    v_min flies the least ground speed, heading into the wind. Where neither set holds a
    forward ground speed (a crosswind above v_max, or a head wind above it) the course
    cannot be held: ``held`` is False and the caller takes the least drift."""
    c, s = math.cos(chi_rad), math.sin(chi_rad)
    w_par, w_perp = c * wind_ne[0] + s * wind_ne[1], -s * wind_ne[0] + c * wind_ne[1]
    a_unsat = _signed_airspeed(v_g_unsat, w_par, w_perp)
    a_cmd = env.clip(a_unsat)
    if a_cmd == a_unsat:
        return _Speed(v_g_unsat, a_cmd, a_unsat, True, w_par, w_perp)
    d_max = env.v_max_mps * env.v_max_mps - w_perp * w_perp
    if d_max < 0.0 or w_par + math.sqrt(d_max) <= 0.0:  # no forward progress along chi
        # into the wind at v_max (|W| >= v_max here): the ground velocity (|W| - v_max) W^
        g_along = w_par * (1.0 - env.v_max_mps / math.hypot(w_par, w_perp))
        return _Speed(g_along, env.v_max_mps, a_unsat, False, w_par, w_perp, False)
    s_max = math.sqrt(d_max)
    s_min = math.sqrt(max(env.v_min_mps * env.v_min_mps - w_perp * w_perp, 0.0))
    g = min(max(v_g_unsat, w_par + s_min), w_par + s_max)  # nose along the course
    # the tail wind beats v_min and the slowest nose-forward speed is still too fast
    speed_held = not (v_g_unsat < w_par + s_min and w_par - s_min > 0.0)
    if not speed_held:  # nose into the wind: the least ground speed
        g_back = min(max(v_g_unsat, max(w_par - s_max, 0.0)), w_par - s_min)
        if abs(g_back - v_g_unsat) < abs(g - v_g_unsat):
            g = g_back
    a = env.clip(math.hypot(g - w_par, w_perp))  # |g c^ - W|, inside the envelope
    return _Speed(g, a, a_unsat, True, w_par, w_perp, speed_held)


def wind_commands(
    ref: ReferencePose,
    pose: PoseMeasurement,
    gains: Gains,
    envelope: Envelope,
    wind_ne_mps: tuple[float, float],
    psi_cmd_prev_rad: float | None = None,
    plan: AlongTrackPlan = NO_PLAN,
) -> WindCommand:
    """Eqs. (8), (22)-(23) in the ground frame on ``pose`` = (x, y, course), the envelope by
    the path-first rule, and the wind triangle (module docstring). ``plan``: the along-track
    error to aim at on a turn the envelope cannot fly on schedule (``along_track``)."""
    w_n, w_e = wind_ne_mps
    err = tracking_error(ref, pose)
    v_ff = ref.v_mps * math.cos(err.psi_e_rad) / (1.0 + plan.slope)
    v_g_unsat = gains.k_x * (err.x_e_m - plan.target_m) + v_ff
    chi_c = ref.psi_rad + math.atan(gains.k_y * err.y_e_m)
    beaten = math.hypot(w_n, w_e) >= envelope.v_max_mps
    sp = _clip_along(0.0 if beaten else v_g_unsat, chi_c, wind_ne_mps, envelope)
    # the along-track error the speed cannot remove (the plan's and the envelope's) must not
    # turn the course: eq. (23) is taken to the reference moved that far along its path
    shift_m = (sp.v_g_mps - v_g_unsat) / gains.k_x - plan.target_m  # 0 when unclipped
    if shift_m != 0.0:
        virtual = along_path(ref, shift_m)
        chi_c = virtual.psi_rad + math.atan(gains.k_y * tracking_error(virtual, pose).y_e_m)
        sp = _clip_along(0.0 if beaten else v_g_unsat, chi_c, wind_ne_mps, envelope)
    c, s = math.cos(chi_c), math.sin(chi_c)
    v_g_ne = (sp.v_g_mps * c, sp.v_g_mps * s)
    if w_n == 0.0 and w_e == 0.0:
        psi_c, v_a_ne = chi_c, v_g_ne  # calm air: the command is the course itself, eq. (23)
    elif sp.held:
        v_a_ne = (v_g_ne[0] - w_n, v_g_ne[1] - w_e)
        psi_c = math.atan2(v_a_ne[1], v_a_ne[0])
    else:  # the least drift: straight into the wind at v_max (|W| >= v_max here)
        psi_c = math.atan2(-w_e, -w_n)
        v_a_ne = (sp.airspeed_mps * math.cos(psi_c), sp.airspeed_mps * math.sin(psi_c))
        v_g_ne = (v_a_ne[0] + w_n, v_a_ne[1] + w_e)
    if psi_cmd_prev_rad is not None:
        psi_c = unwrap_near(psi_c, psi_cmd_prev_rad)
    psi_rate = heading_rate_radps(ref.omega_radps, v_g_ne, v_a_ne)
    a_unsat = _signed_airspeed(v_g_unsat, sp.w_par_mps, sp.w_perp_mps)
    return WindCommand(
        err,
        sp.v_g_mps,
        v_g_unsat,
        chi_c,
        sp.airspeed_mps,
        a_unsat,
        psi_c,
        psi_rate,
        sp.held,
        sp.speed_held and not beaten,
    )


@dataclass(frozen=True, slots=True)
class Low2010Wind:
    """The ground-referenced law (``tracker.law: low2010_wind``) with its gains (the design's,
    as for ``low2010``), the airspeed envelope and the turn-rate feedforward switch.

    Uses of ``nav``: the position (x, y), the GPS ground velocity (v_north, v_east) for the
    course, the wind estimate (wind_north, wind_east). Without a ground velocity the heading
    stands in for the course, without a wind estimate the air is calm: the law is then the
    paper's."""

    gains: Gains
    envelope: Envelope
    turn_rate_feedforward: bool = False
    name: str = "low2010_wind"

    def command(
        self, ref: ReferencePose, nav: NavEstimate, psi_cmd_prev_rad: float | None
    ) -> WindCommand:
        """The full typed result of one control sample."""
        pose = PoseMeasurement(nav.x_m, nav.y_m, course_rad(nav))
        wind = wind_of(nav)
        env = self.envelope
        plan = NO_PLAN
        if not schedule_fits(ref.v_mps, math.hypot(*wind), env.v_min_mps, env.v_max_mps):
            # the aircraft's place on the turn: the path course x_e behind the reference
            theta_rad = ref.psi_rad - ref.omega_radps / ref.v_mps * tracking_error(ref, pose).x_e_m
            plan = along_track_plan(
                ref.v_mps, ref.omega_radps, wind, (env.v_min_mps, env.v_max_mps), theta_rad
            )
        return wind_commands(ref, pose, self.gains, env, wind, psi_cmd_prev_rad, plan)

    def held(self, ref: ReferencePose, nav: NavEstimate) -> tuple[bool, bool]:
        """(course held, ground speed held) of the sample ``command`` gives: what
        ``tracker.flight.events`` reports when either is lost."""
        w = self.command(ref, nav, None)
        return w.course_held, w.speed_held

    def __call__(
        self, ref: ReferencePose, nav: NavEstimate, psi_cmd_prev_rad: float | None
    ) -> LawOutput:
        """The interface's view: airspeed and heading commands, the heading-rate feedforward."""
        w = self.command(ref, nav, psi_cmd_prev_rad)
        ff = w.heading_rate_ff_radps if self.turn_rate_feedforward else 0.0
        return LawOutput(w.error, w.airspeed_cmd_mps, w.airspeed_cmd_unsat_mps, w.psi_cmd_rad, ff)

    def params(self) -> dict[str, float]:
        return {"k_x": self.gains.k_x, "k_y": self.gains.k_y}
