"""The inner loops: airspeed -> throttle, heading -> bank -> aileron (+ yaw damper / turn
coordination on the rudder), altitude -> pitch -> elevator (with bank compensation).

The outer loop reaches it only through ``AutopilotCommand`` (the paper's Vc, psic, plus the
altitude hold and an optional turn-rate feedforward). The autopilot is a thin stateful shell
around pure PID steps; every tick it returns the surface commands and its own setpoints.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from autopilot.pid import PIDGains, pid_start, pid_step
from autopilot.profile import AutopilotProfile
from tracker.angles import wrap_pi
from tracker.messages import AircraftState, AutopilotCommand

G_MPS2 = 9.80665


@dataclass(frozen=True, slots=True)
class Trim:
    """The trimmed controls and attitude the loops start from (their feedforward)."""

    throttle: float
    elevator: float
    aileron: float
    rudder: float
    theta_rad: float


@dataclass(frozen=True, slots=True)
class SurfaceCommand:
    """Normalised commands to the plant, and the autopilot's own setpoints."""

    throttle_norm: float
    elevator_norm: float
    aileron_norm: float
    rudder_norm: float
    bank_cmd_rad: float
    pitch_cmd_rad: float


class Autopilot:
    def __init__(self, profile: AutopilotProfile, trim: Trim, dt_s: float):
        self.p = profile
        self.trim = trim
        self.dt_s = dt_s * profile.rate_divisor
        self._g_v = profile.airspeed.gains()
        self._g_roll = profile.roll.gains()
        self._g_alt = profile.altitude.pid.gains()
        self._g_pitch = profile.pitch.gains()
        self._bank_lim = math.radians(profile.heading.bank_limit_deg)
        self._pitch_lim = math.radians(profile.altitude.pitch_limit_deg)
        self._g_psi = PIDGains(
            kp=profile.heading.kp,
            ki=profile.heading.ki,
            out_min=-self._bank_lim,
            out_max=self._bank_lim,
        )
        self._out: SurfaceCommand | None = None
        self._k = 0

    def start(self, s: AircraftState) -> None:
        """Bumpless start at the current state (normally the trim point)."""
        t = self.trim
        self._s_v = pid_start(s.airspeed_mps, t.throttle)
        self._s_psi = pid_start(s.psi_rad, 0.0)
        self._s_roll = pid_start(s.phi_rad, t.aileron)
        self._s_alt = pid_start(s.altitude_m, t.theta_rad)
        self._s_pitch = pid_start(s.theta_rad, t.elevator)
        self._r_washed = 0.0
        self._k = 0
        self._out = None

    def step(self, cmd: AutopilotCommand, s: AircraftState) -> SurfaceCommand:
        if self._out is not None and self._k % self.p.rate_divisor:
            self._k += 1
            return self._out
        self._k += 1
        dt, t = self.dt_s, self.trim
        v = max(s.airspeed_mps, 1.0)
        throttle, self._s_v = pid_step(
            self._g_v, self._s_v, cmd.airspeed_mps, s.airspeed_mps, dt, feedforward=t.throttle
        )
        # heading -> bank, with the optional reference turn-rate feedforward
        bank_ff = math.atan(v * cmd.turn_rate_ff_radps / G_MPS2)
        psi_err = wrap_pi(cmd.heading_rad - s.psi_rad)
        bank_cmd, self._s_psi = pid_step(
            self._g_psi, self._s_psi, 0.0, 0.0, dt, feedforward=bank_ff, error=psi_err
        )
        aileron, self._s_roll = pid_step(
            self._g_roll,
            self._s_roll,
            bank_cmd,
            s.phi_rad,
            dt,
            feedforward=t.aileron,
            measurement_rate=s.p_radps,
        )
        # rudder: sideslip feedback and a washed-out yaw-rate damper about the turn's rate
        r_turn = G_MPS2 / v * math.sin(s.phi_rad) * math.cos(s.theta_rad)
        a = dt / (self.p.yaw.washout_tau_s + dt)
        self._r_washed += a * ((s.r_radps - r_turn) - self._r_washed)
        r_hp = (s.r_radps - r_turn) - self._r_washed
        # positive rudder yaws LEFT (Cn_dr < 0): positive gains damp and coordinate
        rudder = t.rudder - self.p.yaw.k_beta * s.beta_rad + self.p.yaw.k_r * r_hp
        rudder = min(max(rudder, -1.0), 1.0)
        # altitude -> pitch (bank compensation) -> elevator (positive elevator = nose down)
        cphi = max(math.cos(s.phi_rad), 0.2)
        pitch_ff = t.theta_rad + self.p.altitude.k_bank * (1.0 / cphi - 1.0)
        pitch_cmd, self._s_alt = pid_step(
            self._g_alt,
            self._s_alt,
            cmd.altitude_m,
            s.altitude_m,
            dt,
            feedforward=pitch_ff,
            measurement_rate=-s.v_down_mps,
        )
        pitch_cmd = min(max(pitch_cmd, -self._pitch_lim), self._pitch_lim)
        q_turn = G_MPS2 / v * math.sin(s.phi_rad) * math.tan(s.phi_rad) * math.cos(s.theta_rad)
        elevator, self._s_pitch = pid_step(
            self._g_pitch,
            self._s_pitch,
            s.theta_rad,
            pitch_cmd,
            dt,
            feedforward=t.elevator,
            measurement_rate=q_turn - s.q_radps,
        )
        self._out = SurfaceCommand(throttle, elevator, aileron, rudder, bank_cmd, pitch_cmd)
        return self._out
