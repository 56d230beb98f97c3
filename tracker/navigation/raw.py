"""The estimators ``none`` and ``hold`` on the aircraft-step clock.

GPS fixes come at any rate the aircraft's steps allow, with a latency, with either error
model.

``hold``: at every control sample the law gets the last fix (position, ground velocity) with a
fresh heading and airspeed sample: today's zero-order hold. ``none``: the law gets a pose
measurement only when a fix has arrived since the last control sample (heading and airspeed
sampled then); otherwise ``measure`` returns the same object again, and the loop keeps the
law's last command: the law runs on the raw measurements as they arrive.
"""

from __future__ import annotations

from tracker.messages import AircraftState, NavEstimate
from tracker.navigation.gps import Fix, GpsReceiver
from tracker.navigation.sensors import WhiteSensor


class FixNav:
    """``none`` (``new_only``) or ``hold`` around a ``GpsReceiver``."""

    per_step = True

    def __init__(
        self, gps: GpsReceiver, heading: WhiteSensor, airspeed: WhiteSensor, new_only: bool
    ):
        self._gps, self._heading, self._air = gps, heading, airspeed
        self._new_only = new_only
        self._fix: Fix | None = None
        self._new = False
        self._last: NavEstimate | None = None

    def on_step(self, state: AircraftState) -> None:
        fix = self._gps.step(state)
        if fix is not None:
            self._fix, self._new = fix, True

    def measure(self, state: AircraftState) -> NavEstimate:
        if self._fix is None:
            self._fix, self._new = self._gps.start(state), True
        if self._new_only and not self._new:
            return self._last
        self._new = False
        psi = self._heading.measure(state.psi_rad)
        air = self._air.measure(state.airspeed_mps)
        x, y, v_n, v_e = self._fix
        self._last = NavEstimate(x, y, psi, v_n, v_e, air)
        return self._last
