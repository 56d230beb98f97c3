"""The scheduled part of the JSBSim adapter's atmosphere: MIL-F-8785C's discrete 1 - cos gust
started at its sim tick (JSBSim starts one at once when ``atmosphere/cosine-gust/start`` is
written: it has no start time), and the steady wind shear of the log profile followed at
every tick (JSBSim's steady wind is one vector at every height). Property names stay in
``aircraft/jsbsim_props.py``; the plant runs its ticks through ``Schedule.run`` only while
something is scheduled, so a flight without either keeps the plain loop."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from aircraft.jsbsim_load import JSBSimError
from aircraft.jsbsim_props import GUST_FRAME_LOCAL


@dataclass(frozen=True)
class Gust:
    """A 1 - cos gust: start tick, rise, hold and decay times [s], peak velocity NED [m/s]
    (the direction the air moves toward)."""

    start_tick: int
    rise_s: float
    hold_s: float
    decay_s: float
    ned_mps: tuple[float, float, float]


@dataclass(frozen=True)
class Shear:
    """The steady horizontal wind as a function of the height above the ground [m]:
    ``factor(h)`` times ``base_ne_mps`` (``tracker.sim.atmosphere.shear_factor``)."""

    base_ne_mps: tuple[float, float]
    factor: Callable[[float], float]


class Schedule:
    """What the plant's ``run`` does besides stepping JSBSim: start the gust at its tick,
    follow the shear. ``tick`` counts the sim ticks run since the schedule was set (the
    flight's tick clock: t = tick * dt)."""

    def __init__(self, gust: Gust | None, shear: Shear | None) -> None:
        self.gust = gust
        self.shear = shear
        self.tick = 0

    @property
    def pending(self) -> bool:
        return self.gust is not None or self.shear is not None

    def run(self, plant, n: int) -> None:
        run = plant.fdm.run
        for _ in range(n):
            if self.gust is not None and self.tick >= self.gust.start_tick:
                start_gust(plant, self.gust)
                self.gust = None
            if self.shear is not None:
                follow_shear(plant, self.shear)
            if not run():
                raise JSBSimError("JSBSim stopped the simulation")
            self.tick += 1


def start_gust(plant, g: Gust) -> None:
    """Write the gust's shape and direction (local frame) and start it now."""
    mag = math.sqrt(sum(v * v for v in g.ned_mps))
    plant.set("gust_rise", g.rise_s)
    plant.set("gust_hold", g.hold_s)
    plant.set("gust_decay", g.decay_s)
    plant.set("gust_magnitude", mag)
    plant.set("gust_frame", GUST_FRAME_LOCAL)
    for key, v in zip(("gust_x", "gust_y", "gust_z"), g.ned_mps, strict=True):
        plant.set(key, v / mag)
    plant.set("gust_start", 1)


def follow_shear(plant, s: Shear) -> None:
    """Set the steady wind to the profile's at the aircraft's height above the ground."""
    f = s.factor(plant.get("h") - plant.terrain_m())
    down = plant.wind_ned_mps[2]
    plant.wind_ned_mps = (s.base_ne_mps[0] * f, s.base_ne_mps[1] * f, down)
    for key, w in zip(("wind_north", "wind_east"), plant.wind_ned_mps[:2], strict=True):
        plant.set(key, w)
