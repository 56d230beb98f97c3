"""The timed faults on a JSBSim aircraft (part of the JSBSim adapter): what a scenario's events
(``tracker.sim.faults``) do to the flight model.

A control's fault sits between the autopilot's command and JSBSim's FCS: the plant's
``command`` hands its four normalised commands through ``SurfaceFaults.surfaces``, so the
autopilot's command goes out (and is logged) and the FCS gets something else:

- ``stuck``: the command is the position held (``value_deg``, or the surface's position at
  the start); the FCS's actuator then holds the surface there;
- ``offset``: ``value_deg`` added (the throttle's ``value``, normalised);
- ``loss_of_effectiveness``: the command times the fraction kept;
- ``float``: 0, whatever is commanded (the surface trails at its neutral).

Degrees become the normalised command by the airframe's own ratio of the surface's position
in radians to its normalised position (``fcs/*-pos-rad`` over ``fcs/*-pos-norm``: the FCS's
gain), read when the fault starts. An engine ``off`` is the throttle held at 0 (the motor
unpowered: its propeller windmills). ``thrust_fraction`` scales the propeller's thrust by an
external force along the thrust line that cancels the part lost (``ThrustLoss``). A wind
step sets the steady wind (with shear: the shear's base), a gust starts MIL-F-8785C's 1 - cos
gust at once (``aircraft/jsbsim_atmosphere.start_gust``).
"""

from __future__ import annotations

import math

from aircraft.jsbsim_atmosphere import Gust, Shear, start_gust
from aircraft.jsbsim_load import JSBSimError

ORDER = ("throttle", "elevator", "aileron", "rudder")  # the plant's ``command`` arguments
_POS = {"throttle": "throttle_pos", "elevator": "elevator_pos", "rudder": "rudder_pos"}
MIN_NORM = 1e-12  # |position| below which its rad/norm ratio is not read (exact in doubles)


class SurfaceFaults:
    """The active faults of the controls: one function of the command per control."""

    def __init__(self) -> None:
        self.fns: dict[int, object] = {}  # ORDER index -> (command) -> what the FCS gets
        self.thrust_loss = None  # a ThrustLoss to update at each command, while it acts

    @property
    def active(self) -> bool:
        return bool(self.fns) or self.thrust_loss is not None

    def surfaces(self, *cmds: float) -> tuple[float, float, float, float]:
        if self.thrust_loss is not None:
            self.thrust_loss.update()
        out = list(cmds)
        for i, fn in self.fns.items():
            out[i] = fn(out[i])
        return tuple(out)


class JSBSimFaults:
    """The JSBSim aircraft's fault target (``tracker.sim.fault_apply.FaultTarget``)."""

    def __init__(self, aircraft) -> None:
        self._ac = aircraft
        self._plant = aircraft.plant
        self._faults = SurfaceFaults()
        self._thrust_loss: float = 0.0  # the fraction of the thrust cancelled

    # --- controls ------------------------------------------------------------------------
    def _pos_key(self, surface: str) -> str:
        if surface == "aileron":
            return self._plant._aileron_key
        return _POS[surface]

    def _rad_per_norm(self, surface: str) -> float:
        p = self._plant
        key = self._pos_key(surface)
        norm, rad = p.get(key), p.get(f"{key}_rad")
        if math.isnan(rad) or abs(norm) < MIN_NORM:
            raise JSBSimError(
                f"{p.aircraft}: the {surface}'s degrees cannot be read from its FCS now "
                f"(position {norm:.3g} of its range; give the fault as a fraction)"
            )
        return rad / norm

    def set_actuator(self, fault, on: bool) -> None:
        i = ORDER.index(fault.surface)
        fns = self._faults.fns
        if not on:
            fns.pop(i, None)
            self._engage()
            return
        throttle = fault.surface == "throttle"
        mode = fault.mode
        if mode == "float":
            fns[i] = lambda c: 0.0
        elif mode == "loss_of_effectiveness":
            kept = fault.value
            fns[i] = lambda c: kept * c
        elif mode == "stuck":
            if throttle:
                held = self._plant.get("throttle_pos") if fault.value is None else fault.value
            elif fault.value_deg is None:
                held = self._plant.get(self._pos_key(fault.surface))
            else:
                held = math.radians(fault.value_deg) / self._rad_per_norm(fault.surface)
            fns[i] = lambda c: held
        else:  # offset
            if throttle:
                bias = fault.value
            else:
                bias = math.radians(fault.value_deg) / self._rad_per_norm(fault.surface)
            fns[i] = lambda c: c + bias
        self._engage()

    def set_engine(self, fault, on: bool) -> None:
        i = ORDER.index("throttle")
        if fault.off:
            if on:
                self._faults.fns[i] = lambda c: 0.0
            else:
                self._faults.fns.pop(i, None)
            self._engage()
            return
        from aircraft.jsbsim_thrust import ThrustLoss

        loss = ThrustLoss.of(self._plant)
        loss.set_fraction(fault.thrust_fraction if on else 1.0)
        self._faults.thrust_loss = loss if on else None
        self._engage()

    def _engage(self) -> None:
        self._plant.faults = self._faults if self._faults.active else None

    # --- the atmosphere ------------------------------------------------------------------
    def wind_ne_mps(self) -> tuple[float, float]:
        sch = self._plant._schedule
        if sch is not None and sch.shear is not None:
            return sch.shear.base_ne_mps
        return self._plant.wind_ned_mps[:2]

    def set_wind(self, north_mps: float, east_mps: float) -> None:
        p = self._plant
        sch = p._schedule
        if sch is not None and sch.shear is not None:
            sch.shear = Shear((north_mps, east_mps), sch.shear.factor)
        else:
            p.set_wind_ned(north_mps, east_mps, p.wind_ned_mps[2])

    def start_gust(self, g) -> None:
        start_gust(
            self._plant,
            Gust(0, g.rise_s, g.hold_s, g.decay_s, (g.north_mps, g.east_mps, g.down_mps)),
        )

    # --- the autopilot's sensors ---------------------------------------------------------
    def set_sensed_airspeed(self, airspeed_mps: float | None) -> None:
        self._ac.sensed_airspeed_mps = airspeed_mps


def jsbsim_target(aircraft) -> JSBSimFaults:
    return JSBSimFaults(aircraft)
