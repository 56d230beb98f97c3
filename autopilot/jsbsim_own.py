"""A JSBSim airframe flown by its OWN autopilot (the c172x's ``c172ap.xml``): the loop's
heading and altitude commands go to that autopilot's holds; Python closes only the airspeed
loop (throttle), at the profile's ``rate_hz``.

The surfaces are commanded at their trim values throughout; the airframe's autopilot adds its
own commands to them inside its flight control system (the c172ap sums ``ap/aileron_cmd`` and
``ap/elevator_cmd`` into its roll and pitch channels), so its holds start bumplessly at the
trim. The reference's turn-rate feedforward, which this autopilot has no input for, becomes a
heading lead: the bank atan(V omega / g) the turn needs, divided by the bank the heading hold
commands per rad of heading error (``own.bank_per_heading_error``).
"""

from __future__ import annotations

import math

from aircraft.geo import DEFAULT_ORIGIN, Origin
from aircraft.jsbsim_named import airframe_property
from aircraft.jsbsim_plant import JSBSimPlant
from aircraft.trim import TrimResult, trim
from autopilot.loops import SurfaceCommand
from autopilot.own_profile import OwnAutopilotProfile
from autopilot.pid import pid_start, pid_stepper
from tracker.messages import AircraftState, AutopilotCommand
from tracker.rates import integer_ratio
from tracker.units import G_MPS2

TWO_PI = 2.0 * math.pi


class OwnAutopilotAircraft:
    """Same interface as ``JSBSimAircraft``: ``trim_and_start``, then one ``step`` per period."""

    def __init__(
        self,
        aircraft: str,
        profile: OwnAutopilotProfile,
        dt_s: float,
        origin: Origin = DEFAULT_ORIGIN,
        seed: int = 0,
    ):
        self.plant = JSBSimPlant(aircraft, dt_s, origin, seed)
        self.profile = profile
        self.dt_s = dt_s
        self.ticks_per_step = integer_ratio(
            1.0 / dt_s, profile.rate_hz, "sim_hz / autopilot rate_hz"
        )
        self.period_s = 1.0 / profile.rate_hz
        own = profile.own
        self._heading = airframe_property(self.plant, *_pu(own.heading_setpoint))[0]
        self._altitude = airframe_property(self.plant, *_pu(own.altitude_setpoint))[0]
        self._holds = [
            airframe_property(self.plant, *_pu(own.heading_hold))[0],
            airframe_property(self.plant, *_pu(own.altitude_hold))[0],
        ]
        self._bank = (
            airframe_property(self.plant, *_pu(own.bank_command))[1]
            if own.bank_command
            else (lambda: math.nan)
        )
        self._pid_v = pid_stepper(profile.airspeed.gains(), self.period_s)
        self.trim: TrimResult | None = None
        self.last: SurfaceCommand | None = None
        self._state: AircraftState | None = None
        # a stuck airspeed sensor: the airspeed the throttle's loop sees (None: the truth)
        self.sensed_airspeed_mps: float | None = None

    def trim_and_start(
        self, x_m: float, y_m: float, altitude_m: float, airspeed_mps: float, psi_rad: float
    ) -> AircraftState:
        """Trim straight-and-level at the pose, then engage the airframe's holds there. The
        setpoints are set first: the autopilot's own filters on its errors run during the
        trim's settle (measured on the c172ap: its altitude-error lag held the -100 ft clip
        of a zero setpoint, and the hold dived 18 m when engaged)."""
        self._heading(psi_rad % TWO_PI)
        self._altitude(altitude_m)
        self.trim = t = trim(
            self.plant,
            airspeed_mps,
            altitude_m,
            psi_rad,
            x_m=x_m,
            y_m=y_m,
            settings=self.profile.trim_settings(),
        )
        self.plant.command(t.throttle, t.elevator, t.aileron, t.rudder)
        for hold in self._holds:
            hold(1.0)
        self._state = s = self.plant.state()
        self._s_v = pid_start(s.airspeed_mps, t.throttle)
        return s

    def inertial_body(self) -> tuple[float, float, float, float, float, float]:
        """What an ideal IMU at the centre of gravity senses now: body rates p, q, r [rad/s]
        (of the last state) and the specific force f_x, f_y, f_z [m/s^2], body axes."""
        s = self._state
        fx, fy, fz = self.plant.specific_force_mps2()
        return s[12], s[13], s[14], fx, fy, fz  # p_radps, q_radps, r_radps

    def step(self, cmd: AutopilotCommand) -> AircraftState:
        t, s = self.trim, self._state
        v = s.airspeed_mps if self.sensed_airspeed_mps is None else self.sensed_airspeed_mps
        throttle, self._s_v = self._pid_v(self._s_v, cmd.airspeed_mps, v, t.throttle)
        lead = 0.0
        if cmd.turn_rate_ff_radps:  # the turn's bank, as a heading lead (module docstring)
            v = max(s.airspeed_mps, 1.0)
            bank = math.atan(v * cmd.turn_rate_ff_radps / G_MPS2)
            lead = bank / self.profile.own.bank_per_heading_error
        self._heading((cmd.heading_rad + lead) % TWO_PI)
        self._altitude(cmd.altitude_m)
        self.plant.command(throttle, t.elevator, t.aileron, t.rudder)
        self.plant.run(self.ticks_per_step)
        self.last = SurfaceCommand(
            throttle, t.elevator, t.aileron, t.rudder, self._bank(), math.nan
        )
        self._state = self.plant.state()
        return self._state


def _pu(p) -> tuple[str, str]:
    return p.property, p.unit
