"""The paper's pose sensor for the loop tests: GPS position (and ground velocity from the same
fix), heading and airspeed with white noise and biases, measured at the control samples.
The scenarios' estimators measure through ``tracker.navigation.raw.FixNav``, which gives the
same numbers on the aircraft-step clock."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tracker.messages import AircraftState, NavEstimate
from tracker.navigation.sensors import BLOCK, Deviates


@dataclass(frozen=True)
class NoiseSpec:
    """Standard deviations and biases of the measurement (SI, radians)."""

    sigma_x_m: float = 0.0
    sigma_y_m: float = 0.0
    sigma_psi_rad: float = 0.0
    bias_x_m: float = 0.0
    bias_y_m: float = 0.0
    bias_psi_rad: float = 0.0
    sigma_v_mps: float = 0.0  # GPS ground velocity, each of north and east
    sigma_airspeed_mps: float = 0.0


class PoseSensor:
    """Measures (x, y, psi) and, when given their generators, the GPS ground velocity (from
    the same fix) and the airspeed. A GPS fix is taken every ``gps_every`` calls and held.

    The caller queries it once per control sample; ``gps_every = fc / f_gps`` (an integer).
    Normal deviates are drawn in blocks of ``BLOCK`` as Python floats: numpy gives the same
    stream drawn one by one or in blocks, so the block size never changes a realisation.
    """

    BLOCK = BLOCK
    per_step = False  # a sensor: nothing to propagate between control samples

    def __init__(
        self,
        noise: NoiseSpec,
        gps_rng: np.random.Generator,
        heading_rng: np.random.Generator,
        gps_every: int = 1,
        velocity_rng: np.random.Generator | None = None,
        airspeed_rng: np.random.Generator | None = None,
        new_only: bool = False,
    ):
        """Without ``velocity_rng`` / ``airspeed_rng`` those quantities are not measured (NaN).
        ``new_only`` (the ``none`` estimator): between fixes ``measure`` returns the very
        object it returned at the last fix, which tells the loop there is nothing new (the
        law then keeps its command); otherwise (``hold``) every call measures the heading and
        airspeed afresh around the held fix."""
        if gps_every < 1:
            raise ValueError(f"gps_every must be >= 1, got {gps_every}")
        self.noise = noise
        self._gps = Deviates(gps_rng, self.BLOCK)
        self._heading = Deviates(heading_rng, self.BLOCK)
        self._vel = Deviates(velocity_rng, self.BLOCK) if velocity_rng is not None else None
        self._air = Deviates(airspeed_rng, self.BLOCK) if airspeed_rng is not None else None
        self._gps_every = gps_every
        self._new_only = new_only
        self._last: NavEstimate | None = None
        self._calls = 0
        nan = float("nan")
        self._fix: tuple[float, float, float, float] = (0.0, 0.0, nan, nan)

    def on_step(self, state: AircraftState) -> None:
        pass

    def measure(self, state: AircraftState) -> NavEstimate:
        n = self.noise
        fix_due = self._calls % self._gps_every == 0
        if self._new_only and not fix_due:
            self._calls += 1
            return self._last
        if fix_due:
            ex, ey = self._gps.next(), self._gps.next()
            v_n = v_e = float("nan")
            if self._vel is not None:
                v_n = state.v_north_mps + n.sigma_v_mps * self._vel.next()
                v_e = state.v_east_mps + n.sigma_v_mps * self._vel.next()
            self._fix = (
                state.x_m + n.bias_x_m + n.sigma_x_m * ex,
                state.y_m + n.bias_y_m + n.sigma_y_m * ey,
                v_n,
                v_e,
            )
        self._calls += 1
        epsi = self._heading.next()
        psi = state.psi_rad + n.bias_psi_rad + n.sigma_psi_rad * epsi
        air = float("nan")
        if self._air is not None:
            air = state.airspeed_mps + n.sigma_airspeed_mps * self._air.next()
        x, y, v_n, v_e = self._fix
        self._last = NavEstimate(x, y, psi, v_n, v_e, air)
        return self._last
