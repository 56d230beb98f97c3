"""The JSBSim aircraft as the loop sees it: autopilot + flight model, commands -> state."""

from __future__ import annotations

from aircraft.geo import DEFAULT_ORIGIN, Origin
from aircraft.jsbsim_plant import JSBSimPlant
from aircraft.trim import TrimResult, trim
from autopilot.loops import Autopilot, SurfaceCommand, Trim
from autopilot.profile import AutopilotProfile
from tracker.messages import AircraftState, AutopilotCommand
from tracker.rates import integer_ratio


class JSBSimAircraft:
    """One ``step`` is one autopilot period: the autopilot samples the state, commands the
    surfaces, and JSBSim runs ``ticks_per_step`` sim ticks with them held (zero-order hold).

    ``dt_s`` is the sim tick (JSBSim's step); the autopilot's own period, ``period_s =
    ticks_per_step * dt_s``, is derived by the autopilot from the profile's ``rate_hz``.
    """

    def __init__(
        self,
        aircraft: str,
        profile: AutopilotProfile,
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
        self.autopilot: Autopilot | None = None
        self.trim: TrimResult | None = None
        self.last: SurfaceCommand | None = None
        self._state: AircraftState | None = None
        # a stuck airspeed sensor: the airspeed the autopilot's loop sees (None: the truth)
        self.sensed_airspeed_mps: float | None = None

    def trim_and_start(
        self, x_m: float, y_m: float, altitude_m: float, airspeed_mps: float, psi_rad: float
    ) -> AircraftState:
        """Trim straight-and-level at the pose and start the autopilot bumplessly there."""
        self.trim = trim(
            self.plant,
            airspeed_mps,
            altitude_m,
            psi_rad,
            x_m=x_m,
            y_m=y_m,
            settings=self.profile.trim_settings(),
        )
        t = self.trim
        self.autopilot = Autopilot(
            self.profile, Trim(t.throttle, t.elevator, t.aileron, t.rudder, t.theta_rad)
        )
        self.plant.command(t.throttle, t.elevator, t.aileron, t.rudder)
        self._state = self.plant.state()
        self.autopilot.start(self._state)
        return self._state

    def inertial_body(self) -> tuple[float, float, float, float, float, float]:
        """What an ideal IMU at the centre of gravity senses now: body rates p, q, r [rad/s]
        (of the last state) and the specific force f_x, f_y, f_z [m/s^2], body axes."""
        s = self._state
        fx, fy, fz = self.plant.specific_force_mps2()
        return s[12], s[13], s[14], fx, fy, fz  # p_radps, q_radps, r_radps

    def step(self, cmd: AutopilotCommand) -> AircraftState:
        s = self._state
        if self.sensed_airspeed_mps is not None:
            s = s._replace(airspeed_mps=self.sensed_airspeed_mps)
        out = self.autopilot.step(cmd, s)
        self.plant.command(out.throttle_norm, out.elevator_norm, out.aileron_norm, out.rudder_norm)
        self.plant.run(self.ticks_per_step)
        self.last = out
        self._state = self.plant.state()
        return self._state
