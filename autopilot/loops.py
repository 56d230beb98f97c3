"""The inner loops: airspeed -> throttle, heading -> bank -> aileron (+ yaw damper / turn
coordination on the rudder), altitude -> pitch -> elevator (with bank compensation).

The outer loop reaches it only through ``AutopilotCommand`` (the paper's Vc, psic, plus the
altitude hold and an optional turn-rate feedforward; or, for a guidance law that commands a
lateral acceleration, a bank command that takes the heading loop's place, clipped to the
same bank limit). The autopilot is a thin stateful shell
around pure PID steps; every tick it returns the surface commands and its own setpoints.
"""

from __future__ import annotations

import math
from array import array
from dataclasses import dataclass, replace
from math import atan, cos, pi, sin
from typing import NamedTuple

from autopilot.pid import PIDGains, pid_constants, pid_start, pid_stepper
from autopilot.profile import AutopilotProfile
from tracker.angles import TWO_PI
from tracker.messages import AircraftState, AutopilotCommand
from tracker.units import G_MPS2

try:  # the same arithmetic compiled (autopilot/_apc.c), where the package was built with it
    from autopilot import _apc
except ImportError:
    _apc = None

COMPILED = _apc is not None
_new = tuple.__new__  # builds the SurfaceCommand without its Python-level __new__


@dataclass(frozen=True, slots=True)
class Trim:
    """The trimmed controls and attitude the loops start from (their feedforward)."""

    throttle: float
    elevator: float
    aileron: float
    rudder: float
    theta_rad: float


class SurfaceCommand(NamedTuple):
    """Normalised commands to the plant, and the autopilot's own setpoints."""

    throttle_norm: float
    elevator_norm: float
    aileron_norm: float
    rudder_norm: float
    bank_cmd_rad: float
    pitch_cmd_rad: float


class Autopilot:
    """Steps at its own rate, the profile's ``rate_hz``: every integrator, rate limit, filter
    and the yaw washout advance by ``period_s = 1 / rate_hz`` per ``step``, whatever the tick
    of the plant that calls it (the caller must call it once per period).

    ``step`` is ``step_py`` (the reference) or, where the package was built with it and
    ``compiled`` is not False, the same arithmetic in C (``autopilot/_apc.c``: bit for bit the
    same outputs, a fifth of the cost); the loops' state then lives in the kernel's memory."""

    def __init__(self, profile: AutopilotProfile, trim: Trim, compiled: bool | None = None):
        self.p = profile
        self.trim = trim
        self.period_s = period_s = 1.0 / profile.rate_hz
        self._bank_lim = math.radians(profile.heading.bank_limit_deg)
        self._pitch_lim = math.radians(profile.altitude.pitch_limit_deg)
        sg = profile.signs  # the airframe's conventions: reversed surfaces reverse the gains
        yaw = profile.yaw
        # no rudder (yaw None): the yaw loop is off, the rudder stays at its trim
        self._k_beta = sg.rudder * yaw.k_beta if yaw else 0.0
        self._k_r = sg.rudder * yaw.k_r if yaw else 0.0
        self._k_turn = sg.rudder * yaw.k_turn if yaw else 0.0
        self._k_bank = profile.altitude.k_bank
        self._schedule_mps = profile.schedule_mps  # gains scheduled with airspeed, or None
        # first-order low-pass of the yaw-rate error (time constant tau), discretised exactly
        # for an input held over the period
        self._washout_a = -math.expm1(-period_s / yaw.washout_tau_s) if yaw else 0.0
        g_psi = PIDGains(
            kp=profile.heading.kp,
            ki=profile.heading.ki,
            out_min=-self._bank_lim,
            out_max=self._bank_lim,
        )
        self._pid_v = pid_stepper(profile.airspeed.gains(), period_s)
        self._pid_psi = pid_stepper(g_psi, period_s)
        self._pid_roll = pid_stepper(profile.roll.gains(sg.aileron), period_s)
        # the pitch limit is the altitude PID's own output limit, so its anti-windup sees it
        g_alt = replace(
            profile.altitude.pid.gains(),
            out_min=max(profile.altitude.pid.out_min, -self._pitch_lim),
            out_max=min(profile.altitude.pid.out_max, self._pitch_lim),
        )
        self._pid_alt = pid_stepper(g_alt, period_s)
        self._pid_pitch = pid_stepper(profile.pitch.gains(sg.elevator), period_s)
        gains = (profile.airspeed.gains(), g_psi, profile.roll.gains(sg.aileron), g_alt)
        gains += (profile.pitch.gains(sg.elevator),)
        self._mem = None
        if compiled is None:
            compiled = COMPILED
        if compiled:
            if _apc is None:
                raise RuntimeError("the compiled inner loops (autopilot._apc) were not built")
            self._mem = self._kernel_memory(gains)
            self.step = self._step_compiled

    def _kernel_memory(self, gains: tuple[PIDGains, ...]) -> bytearray:
        """The kernel's bytearray (``_apc.c``'s layout): the PIDs' constants, the autopilot's."""
        mem = bytearray(8 * _apc.SIZE)
        m = memoryview(mem).cast("d")
        for i, g in enumerate(gains):
            m[_apc.OC + _apc.N_C * i : _apc.OC + _apc.N_C * (i + 1)] = array(
                "d", pid_constants(g, self.period_s)
            )
        t = self.trim
        consts = (self._bank_lim, self._k_beta, self._k_r, self._k_turn, self._k_bank)
        consts += (self._schedule_mps or 0.0, self._washout_a, G_MPS2, t.throttle, t.elevator)
        consts += (t.aileron, t.rudder, t.theta_rad, TWO_PI)
        m[_apc.OA : _apc.OA + len(consts)] = array("d", consts)
        m.release()
        return mem

    def _step_compiled(self, cmd: AutopilotCommand, s: AircraftState) -> SurfaceCommand:
        return _new(SurfaceCommand, _apc.step(self._mem, cmd, s))

    def start(self, s: AircraftState) -> None:
        """Bumpless start at the current state (normally the trim point)."""
        t = self.trim
        self._s_v = pid_start(s.airspeed_mps, t.throttle)
        self._s_psi = pid_start(s.psi_rad, 0.0)
        self._s_roll = pid_start(s.phi_rad, t.aileron)
        self._s_alt = pid_start(s.altitude_m, t.theta_rad)
        self._s_pitch = pid_start(s.theta_rad, t.elevator)
        self._r_washed = 0.0
        if self._mem is not None:
            m = memoryview(self._mem).cast("d")
            states = (self._s_v, self._s_psi, self._s_roll, self._s_alt, self._s_pitch)
            for i, st in enumerate(states):
                m[_apc.OS + 4 * i : _apc.OS + 4 * (i + 1)] = array("d", st)
            m[_apc.OW] = 0.0
            m.release()

    def step_py(self, cmd: AutopilotCommand, s: AircraftState) -> SurfaceCommand:
        """One autopilot period (hot path: positional calls, constants bound in __init__)."""
        t = self.trim
        v = s.airspeed_mps if s.airspeed_mps > 1.0 else 1.0
        phi, theta = s.phi_rad, s.theta_rad
        sphi, cphi, ctheta = sin(phi), cos(phi), cos(theta)
        cphi_lim = cphi if cphi > 0.2 else 0.2
        g_over_v = G_MPS2 / v
        throttle, self._s_v = self._pid_v(self._s_v, cmd.airspeed_mps, s.airspeed_mps, t.throttle)
        bank_direct = cmd.bank_rad
        sched = self._schedule_mps  # AutopilotProfile.schedule_mps: the gains scaled by airspeed
        if bank_direct == bank_direct:  # finite: a guidance law commands the bank itself
            lim = self._bank_lim
            bank_cmd = -lim if bank_direct < -lim else lim if bank_direct > lim else bank_direct
        else:  # heading -> bank, with the optional reference turn-rate feedforward
            w_ff = cmd.turn_rate_ff_radps
            bank_ff = atan(v * w_ff / G_MPS2) if w_ff else 0.0
            psi_err = (cmd.heading_rad - s.psi_rad + pi) % TWO_PI - pi  # wrapped to [-pi, pi)
            if sched:
                psi_err *= v / sched
            bank_cmd, self._s_psi = self._pid_psi(self._s_psi, 0.0, 0.0, bank_ff, psi_err)
        if sched:  # scaling the error and the rate scales kp, ki and kd alike
            fs = (sched / v) * (sched / v)
            aileron, self._s_roll = self._pid_roll(
                self._s_roll, bank_cmd, phi, t.aileron, (bank_cmd - phi) * fs, s.p_radps * fs
            )
        else:
            aileron, self._s_roll = self._pid_roll(
                self._s_roll, bank_cmd, phi, t.aileron, None, s.p_radps
            )
        # rudder: sideslip feedback and a washed-out yaw-rate damper about the turn's rate
        e_r = s.r_radps - g_over_v * sphi * ctheta
        r_washed = self._r_washed = self._r_washed + self._washout_a * (e_r - self._r_washed)
        # positive rudder yaws LEFT in the loops' convention: positive gains damp and coordinate
        if sched:
            rudder = t.rudder + fs * (-self._k_beta * s.beta_rad + self._k_r * (e_r - r_washed))
        else:
            rudder = t.rudder - self._k_beta * s.beta_rad + self._k_r * (e_r - r_washed)
        if self._k_turn:  # the rudder a coordinated turn needs, fed forward
            rudder += self._k_turn * g_over_v * sphi * ctheta * (fs if sched else 1.0)
        rudder = -1.0 if rudder < -1.0 else 1.0 if rudder > 1.0 else rudder
        # altitude -> pitch (bank compensation) -> elevator (loops' convention: positive = nose
        # down; signs.elevator maps the airframe's)
        pitch_ff = t.theta_rad + self._k_bank * (1.0 / cphi_lim - 1.0)
        pitch_cmd, self._s_alt = self._pid_alt(  # limited to +- the pitch limit
            self._s_alt, cmd.altitude_m, s.altitude_m, pitch_ff, None, -s.v_down_mps
        )
        q_turn = g_over_v * sphi * sphi / cphi_lim * ctheta
        if sched:
            elevator, self._s_pitch = self._pid_pitch(
                self._s_pitch, theta, pitch_cmd, t.elevator, (theta - pitch_cmd) * fs,
                (q_turn - s.q_radps) * fs,
            )  # fmt: skip
        else:
            elevator, self._s_pitch = self._pid_pitch(
                self._s_pitch, theta, pitch_cmd, t.elevator, None, q_turn - s.q_radps
            )
        return _new(SurfaceCommand, (throttle, elevator, aileron, rudder, bank_cmd, pitch_cmd))

    step = step_py  # the compiled step replaces it per instance (see the class docstring)
