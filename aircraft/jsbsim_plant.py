"""The one JSBSim adapter: the only module that knows JSBSim's property names and units.

Every property used is in ``PROPS`` (``aircraft/jsbsim_props.py``) with its JSBSim unit and
the factor to SI. Writes go only to properties that exist (JSBSim silently creates a property
on write to an unknown name). Models are loaded by ``aircraft/jsbsim_load.py``: silently, with
no file written and no socket opened.

Local frame: x north, y east (m) from the origin (lat, lon), altitude above mean sea level,
heading psi clockwise from north: the paper's eqs. (1)-(2). Flat-earth mapping with the WGS-84
meridian and prime-vertical radii at the origin (exact to < 1e-6 relative over a few km).

Wind: JSBSim's ``run_ic`` sets ``atmosphere/wind-*`` from its initial condition, whose wind is
zero here, so a wind written before ``run_ic`` is silently lost (measured: 10 m/s reads ~1e-13
after). The plant therefore keeps the steady wind itself (``set_wind_ned``) and every placement
(``initialise``, ``initialise_body``) is AIR-relative: the velocities given are relative to the
air mass, JSBSim is given the ground velocity air + wind, and after ``run_ic`` the wind is
written again and read back (``JSBSimError`` if JSBSim did not take it). Setting the wind after
``run_ic`` without that shift would keep the ground velocity and change the air-relative one
instead (measured: a trimmed 25 m/s start in a (3, -4) m/s wind jumps to 22.4 m/s airspeed and
10 deg of sideslip in one tick).

Over 300 lines: the adapter's whole surface (placement in the wind, the frozen trim, the
atmosphere, commands, the sensors it feeds) stays one class, the one place JSBSim is driven.
"""

from __future__ import annotations

import math

import numpy as np

from aircraft import DEFAULT_AIRCRAFT
from aircraft.airframe_files import airframe_facts
from aircraft.geo import DEFAULT_ORIGIN, EARTH_RATE_RADPS, Origin, ned_to_body
from aircraft.jsbsim_atmosphere import Gust, Schedule, Shear, follow_shear
from aircraft.jsbsim_engines import Engines
from aircraft.jsbsim_load import JSBSimError, load_fdm
from aircraft.jsbsim_props import (
    INTEGRATOR_NONE,
    PROPS,
    READBACK_TOL,
    TURB_MILSPEC_DRYDEN,
)
from aircraft.jsbsim_state import state_reader
from tracker.units import DEG_RAD

__all__ = ["JSBSimError", "JSBSimPlant"]  # JSBSimError: raised by the plant


class JSBSimPlant:
    """A JSBSim flight model behind SI, NED-local accessors. One instance per aircraft."""

    def __init__(
        self,
        aircraft: str = DEFAULT_AIRCRAFT,
        dt_s: float = 1.0 / 120.0,
        origin: Origin = DEFAULT_ORIGIN,
        seed: int = 0,
    ):
        self.aircraft = aircraft
        self.origin = origin
        self.dt_s = dt_s
        self.fdm = load_fdm(aircraft)
        self.fdm.set_dt(dt_s)
        pm = self.fdm.get_property_manager()
        self._nodes = {k: pm.get_node(p.name) for k, p in PROPS.items() if pm.hasNode(p.name)}
        self._to_si = {k: PROPS[k].to_si for k in self._nodes}
        self._aileron_key = "aileron_pos" if "aileron_pos" in self._nodes else "left_aileron_pos"
        self.engines = Engines(self.fdm)
        self.n_engines = self.engines.n
        self._throttles = self.engines.nodes["throttle_cmd"]  # one per engine
        # an actuator with free play (its position depends on the way it was reached), and
        # retractable gear (flown retracted)
        self.surface_hysteresis, self.gear_up = airframe_facts(aircraft)
        self._lat0_rad = origin.lat_deg * DEG_RAD
        self._lon0_rad = origin.lon_deg * DEG_RAD
        self._radii = origin.radii_m()
        self.state = state_reader(self, self._aileron_key)
        self._saved: dict[str, float] | None = None  # integrator settings while frozen
        self._specific_force: list | None = None  # bound getters, on first use
        self.wind_ned_mps: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self._schedule: Schedule | None = None  # a gust to start, a shear to follow
        # the timed faults between the commands and the FCS (aircraft/jsbsim_faults.py)
        self.faults = None
        self.thrust_loss = None  # the thrust-cancelling forces (aircraft/jsbsim_thrust.py)
        self.seed = seed
        self.set("sim_seed", seed)
        self.set("atmo_seed", seed)

    # --- raw access (SI) ---------------------------------------------------------------------
    def _getter(self, key: str):
        """(bound getter, factor to SI); NaN for a property this aircraft lacks."""
        node = self._nodes.get(key)
        if node is None:
            return (lambda: math.nan), 1.0
        return node.get_double_value, self._to_si[key]

    def get(self, key: str) -> float:
        """Value of a property in SI (NaN if this aircraft lacks it)."""
        node = self._nodes.get(key)
        return node.get_double_value() * self._to_si[key] if node is not None else math.nan

    def set(self, key: str, value_si: float) -> None:
        """Write a property given in SI. Refuses a key the adapter does not know and a property
        this aircraft lacks (JSBSim would silently create it)."""
        node = self._nodes.get(key)
        if node is None:
            if key not in PROPS:
                raise JSBSimError(f"no JSBSim property is known as {key!r} (see jsbsim_props)")
            raise JSBSimError(f"{self.aircraft}: property {PROPS[key].name} does not exist")
        node.set_double_value(value_si / self._to_si[key])

    # --- set-up ------------------------------------------------------------------------------
    def latlon_of(self, x_m: float, y_m: float) -> tuple[float, float]:
        r_n, r_e = self._radii
        return self.origin.lat_deg * DEG_RAD + x_m / r_n, self.origin.lon_deg * DEG_RAD + y_m / r_e

    def earth_rotation_east_m(self, seconds: float) -> float:
        """How far east the ground moves under a point frozen in inertial space, m."""
        return EARTH_RATE_RADPS * seconds * self._radii[1]

    def initialise(
        self,
        x_m: float,
        y_m: float,
        altitude_m: float,
        airspeed_mps: float,
        psi_rad: float,
        *,
        alpha_rad: float = 0.0,
        beta_rad: float = 0.0,
        gamma_rad: float = 0.0,
        phi_rad: float = 0.0,
        pqr_radps: tuple[float, float, float] = (0.0, 0.0, 0.0),
    ) -> None:
        """Place the aircraft at a local pose with the given air-relative attitude; run_ic."""
        self._place(
            x_m,
            y_m,
            altitude_m,
            ("ic_vt", airspeed_mps),
            ("ic_psi", psi_rad),
            ("ic_phi", phi_rad),
            ("ic_gamma", gamma_rad),
            ("ic_alpha", alpha_rad),
            ("ic_beta", beta_rad),
            ("ic_p", pqr_radps[0]),
            ("ic_q", pqr_radps[1]),
            ("ic_r", pqr_radps[2]),
        )

    def initialise_body(
        self,
        x_m: float,
        y_m: float,
        altitude_m: float,
        uvw_mps: tuple[float, float, float],
        euler_rad: tuple[float, float, float],
        pqr_radps: tuple[float, float, float],
    ) -> None:
        """Place the aircraft with body-axis velocities, Euler angles and body rates; run_ic."""
        self._place(
            x_m,
            y_m,
            altitude_m,
            ("ic_phi", euler_rad[0]),
            ("ic_theta", euler_rad[1]),
            ("ic_psi", euler_rad[2]),
            ("ic_u", uvw_mps[0]),
            ("ic_v", uvw_mps[1]),
            ("ic_w", uvw_mps[2]),
            ("ic_p", pqr_radps[0]),
            ("ic_q", pqr_radps[1]),
            ("ic_r", pqr_radps[2]),
        )

    def _place(self, x_m: float, y_m: float, altitude_m: float, *pairs) -> None:
        """Write the position and the (initial-condition key, SI value) pairs, then run_ic.

        The pairs are air-relative. JSBSim's initial condition holds no wind (so run_ic zeroes
        ``atmosphere/wind-*``): its body velocities are shifted by the steady wind in body axes
        (ground = air + wind) before run_ic, and the wind is written again after it."""
        lat, lon = self.latlon_of(x_m, y_m)
        for key, v in (("ic_lat", lat), ("ic_lon", lon), ("ic_h", altitude_m), *pairs):
            self.set(key, v)
        uvw_keys = ("ic_u", "ic_v", "ic_w")
        windy = any(self.wind_ned_mps)
        if windy:
            euler = (self.get("ic_phi"), self.get("ic_theta"), self.get("ic_psi"))
            w_body = ned_to_body(euler) @ np.array(self.wind_ned_mps)
            uvw_air = [self.get(k) for k in uvw_keys]
            for key, v_air, w in zip(uvw_keys, uvw_air, w_body, strict=True):
                self.set(key, v_air + float(w))
        if not self.fdm.run_ic():
            raise JSBSimError("JSBSim rejected the initial condition")
        if windy:
            # JSBSim's initial condition remembers its velocity: the next placement keeps its
            # direction when it sets alpha and beta, so it must be the air-relative one again
            for key, v_air in zip(uvw_keys, uvw_air, strict=True):
                self.set(key, v_air)
        self._write_wind()
        self.engines.start(self)  # every engine running (aircraft/jsbsim_engines.py)
        if self.gear_up:
            self.set("gear_cmd", 0.0)
            self.set("gear_pos", 0.0)

    def freeze(self, frozen: bool) -> None:
        """Freeze (or restore) JSBSim's state integrators and its fuel burn: for the trim's
        residual evaluation (a settle of seconds would otherwise change the mass)."""
        if frozen and self._saved is None:
            keys = _INTEGRATORS + (("fuel_freeze",) if "fuel_freeze" in self._nodes else ())
            self._saved = {k: self.get(k) for k in keys}
            for k in _INTEGRATORS:
                self.set(k, INTEGRATOR_NONE)
            if "fuel_freeze" in self._saved:
                self.set("fuel_freeze", 1)
        elif not frozen and self._saved is not None:
            for k, v in self._saved.items():
                self.set(k, v)
            self._saved = None

    def set_wind_ned(self, north_mps: float, east_mps: float, down_mps: float = 0.0) -> None:
        """Steady wind: the direction the air moves TOWARD, NED m/s. It acts at once (the
        ground velocity is kept, the air-relative one changes) and survives every later
        placement, which is air-relative (see the module docstring)."""
        self.wind_ned_mps = (float(north_mps), float(east_mps), float(down_mps))
        self._write_wind()

    def _write_wind(self) -> None:
        """Write the steady wind to JSBSim and read it back: a wind that did not take raises."""
        for key, w in zip(_WIND_KEYS, self.wind_ned_mps, strict=True):
            self.set(key, w)
        self.check_wind()

    def inertia_tensor_kgm2(self) -> np.ndarray:
        """The body-axis inertia tensor JSBSim integrates with (H = J omega), kg m^2.

        In the flight-dynamics convention (Beard and McLain eq. 3.12) the off-diagonal elements
        are minus the products of inertia: J[0, 2] = -Jxz with Jxz = +integral(x z dm) in body
        axes. Valid once the model is initialised (the properties read 0 before run_ic)."""
        g = self.get
        j_xy, j_xz, j_yz = -g("ixy"), g("ixz"), -g("iyz")  # FGMassBalance::GetIxy/Ixz/Iyz
        return np.array([[g("ixx"), j_xy, j_xz], [j_xy, g("iyy"), j_yz], [j_xz, j_yz, g("izz")]])

    def terrain_m(self) -> float:
        """Elevation of the ground under the aircraft above mean sea level, m."""
        return self.get("terrain")

    def check_wind(self) -> None:
        """Raise ``JSBSimError`` unless JSBSim's steady wind is the one this plant was given."""
        got = tuple(self.get(k) for k in _WIND_KEYS)
        if any(abs(g - w) > READBACK_TOL for g, w in zip(got, self.wind_ned_mps, strict=True)):
            raise JSBSimError(
                f"{self.aircraft}: JSBSim did not take the wind: set {self.wind_ned_mps} m/s, "
                f"reads {tuple(round(g, 6) for g in got)} m/s"
            )

    def set_turbulence(
        self, severity: int, wind_at_20ft_mps: float, seed: int, kind: int = TURB_MILSPEC_DRYDEN
    ) -> None:
        """Milspec Dryden turbulence (MIL-F-8785C as JSBSim implements it): severity 0-7 is the
        probability-of-exceedance curve (3 light, 4 moderate, 6 severe), 0 switches it off.
        Its intensity depends on the altitude above sea level: at or below 1000 ft (304.8 m)
        sigma_w = 0.1 * wind_at_20ft and severity only switches it on; from 2000 ft (609.6 m)
        up the severity's table alone sets it; in between the two are blended linearly (a
        scenario's level gives both: ``tracker.sim.atmosphere``).
        Set it after the trim (its random draws would perturb the trim's evaluations); the
        settings are read back."""
        if not 0 <= severity <= 7:
            raise ValueError(f"turbulence severity must be in 0..7, got {severity}")
        values = {
            "atmo_seed": seed,
            "turb_type": kind if severity > 0 else 0,
            "turb_severity": severity,
            "turb_wind20": wind_at_20ft_mps,
        }
        for key, v in values.items():
            self.set(key, v)
        for key, v in values.items():
            if abs(self.get(key) - v) > READBACK_TOL * max(1.0, abs(v)):
                raise JSBSimError(
                    f"{self.aircraft}: JSBSim did not take {PROPS[key].name} = {v} "
                    f"(reads {self.get(key)})"
                )

    def schedule_atmosphere(self, gust: Gust | None, shear: Shear | None) -> None:
        """From now on (tick 0) start ``gust`` at its tick and follow ``shear`` every tick
        (``aircraft/jsbsim_atmosphere.py``). Set after the trim, as the turbulence."""
        sch = Schedule(gust, shear)
        self._schedule = sch if sch.pending else None
        if shear is not None:
            follow_shear(self, shear)
            self.check_wind()

    def turbulence_ned_mps(self) -> tuple[float, float, float]:
        """The Dryden turbulence's velocity now, NED m/s (JSBSim's, added to the wind)."""
        return self.get("turb_north"), self.get("turb_east"), self.get("turb_down")

    def total_wind_ned_mps(self) -> tuple[float, float, float]:
        """Steady wind + 1 - cos gust + turbulence now, NED m/s: the air's velocity."""
        keys = ("total_wind_north", "total_wind_east", "total_wind_down")
        return tuple(self.get(k) for k in keys)

    # --- stepping ----------------------------------------------------------------------------
    def command(self, throttle: float, elevator: float, aileron: float, rudder: float) -> None:
        """Normalised commands: throttle [0, 1], surfaces [-1, 1] of their limits. A fault
        acting on a control (``faults``) changes what reaches the FCS, not the command."""
        if self.faults is not None:
            throttle, elevator, aileron, rudder = self.faults.surfaces(
                throttle, elevator, aileron, rudder
            )
        n = self._nodes
        for node in self._throttles:
            node.set_double_value(throttle)
        n["elevator_cmd"].set_double_value(elevator)
        n["aileron_cmd"].set_double_value(aileron)
        n["rudder_cmd"].set_double_value(rudder)

    def run(self, n: int = 1) -> None:
        if self._schedule is not None:  # a gust or a shear: the scheduled loop
            self._schedule.run(self, n)
            if not self._schedule.pending:
                self._schedule = None
            return
        run = self.fdm.run
        for _ in range(n):
            if not run():
                raise JSBSimError("JSBSim stopped the simulation")

    def specific_force_mps2(self) -> tuple[float, float, float]:
        """The specific force f = a - g at the centre of gravity in body axes, m/s^2 (what
        accelerometers there sense: (0, 0, -g) in level flight). Hot path (an IMU samples it
        every autopilot period): the getters are bound once."""
        if self._specific_force is None:
            self._specific_force = [self._getter(k) for k in ("n_x", "n_y", "n_z")]
        (gx, kx), (gy, ky), (gz, kz) = self._specific_force
        return gx() * kx, gy() * ky, gz() * kz

    def body_accelerations(self) -> np.ndarray:
        """(udot, vdot, wdot [m/s^2], pdot, qdot, rdot [rad/s^2]) in body axes."""
        return np.array([self.get(k) for k in ("udot", "vdot", "wdot", "pdot", "qdot", "rdot")])


_WIND_KEYS = ("wind_north", "wind_east", "wind_down")
_INTEGRATORS = ("int_rot_rate", "int_trans_rate", "int_rot_pos", "int_trans_pos")
