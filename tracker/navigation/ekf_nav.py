"""The ``ekf`` navigation block: the IMU, airspeed, GPS and heading sensors around the filter
of ``tracker.navigation.ekf``.

At every aircraft step (``on_step``, the autopilot's rate for JSBSim) it samples the IMU and
the airspeed, turns the IMU sample into the vertical rate and predicts; a GPS fix taken at that
step is fused there (position and ground velocity, with the fix's latency). At each control
sample (``measure``) it fuses the heading sample and hands the law the estimate with its
standard deviations; its airspeed is the mean of the samples since the last control sample,
and its ground velocity V u(psi) + w with that airspeed. It starts at the first fix and
heading sample (t = 0) (``ekf_design.start``, shared with the Python block).

The steps' work waits for the control sample that ends them and runs there, step by step in
the same order, in ``_ekfc``: the equations of ``tracker.navigation.ekf`` and the attitude
of ``tracker.navigation.imu`` compiled (the loop then pays one call per control sample, not
a few dozen; the README's "What it costs").
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from tracker.messages import AircraftState, NavEstimate
from tracker.navigation import ekf, ekf_design
from tracker.navigation.ekf_design import EkfDesign
from tracker.navigation.ekf_nav_py import EkfNavPython
from tracker.navigation.gps import Fix, GpsReceiver
from tracker.navigation.imu import ROLL_DEADBAND_RADPS, Attitude, Imu
from tracker.navigation.sensors import WhiteSensor

try:
    from tracker.navigation import _ekfc
except ImportError:  # installed without a C compiler: ekf_block falls back to the Python block
    _ekfc = None

COMPILED = _ekfc is not None  # the kernel was built with the package
_new = tuple.__new__  # skips the NamedTuple's Python-level __new__ (17 arguments)


def kernel_filter(constants: dict[str, float]) -> tuple[bytearray, np.ndarray]:
    """A filter in the kernel's layout (``_ekfc``'s header), its constants set (by name, all
    of ``_ekfc.CONSTANTS``): the memory the kernel works on, and a view of it for Python."""
    mem = bytearray(8 * _ekfc.SIZE)
    m = np.frombuffer(mem)
    m[_ekfc.OK : _ekfc.OK + len(_ekfc.CONSTANTS)] = [constants[k] for k in _ekfc.CONSTANTS]
    return mem, m


def load_filter(m: np.ndarray, f: ekf.Ekf, airspeed_mps: float, attitude: Attitude) -> None:
    """Put ``f`` (settled) into the kernel's filter ``m``, no airspeed sample since the last
    one, ``airspeed_mps``, and the roll-and-pitch filter at ``attitude``."""
    n = len(f.x)
    m[_ekfc.OX : _ekfc.OX + n] = f.x
    m[_ekfc.OACC : _ekfc.OACC + 7] = 0.0
    m[_ekfc.OP : _ekfc.OP + 64].reshape(8, 8)[:n, :n] = f.P
    m[_ekfc.OV : _ekfc.OV + 3] = (0.0, 0.0, airspeed_mps)
    m[_ekfc.OA : _ekfc.OA + 2] = attitude


def read_attitude(m: np.ndarray) -> Attitude:
    """The kernel's roll-and-pitch estimate (after the last step)."""
    return Attitude(*m[_ekfc.OA : _ekfc.OA + 2].tolist())


def read_filter(m: np.ndarray, n: int) -> ekf.Ekf:
    """The kernel's filter ``m`` of ``n`` states as ``tracker.navigation.ekf`` holds one."""
    o = _ekfc.OACC
    acc = ekf.Acc(int(m[o]), *m[o + 1 : o + 7].tolist())
    P = m[_ekfc.OP : _ekfc.OP + 64].reshape(8, 8)[:n, :n].copy()
    return ekf.Ekf(tuple(m[_ekfc.OX : _ekfc.OX + n].tolist()), P, acc)


class EkfNav:
    """The navigation block of ``navigation.estimator: ekf`` (module docstring)."""

    per_step = True

    def __init__(
        self,
        design: EkfDesign,
        period_s: float,
        gps: GpsReceiver,
        imu: Imu,
        inertial: Callable[[], tuple[float, ...]],
        heading: WhiteSensor,
        airspeed: WhiteSensor,
    ):
        """``period_s``: the aircraft's step; ``inertial()``: the truth an ideal IMU senses
        now (body rates, specific force). ``measure`` is called at each control sample, after
        the aircraft steps that end there; a fix taken at that last step is fused together
        with the heading sample (one update, not two)."""
        self.design = design
        q = design.noise
        self._t = period_s
        self._gps, self._imu, self._inertial = gps, imu, inertial
        self._heading, self._air = heading, airspeed
        self._lat = gps.latency_steps
        self._ring = ekf_design.delay_ring(self._lat, 0.0)
        r_pos = design.r_pos
        self._n = ekf.N_GM if design.gauss_markov else ekf.N_BASE
        self._mem, self._m = kernel_filter(
            {
                "T": period_s,
                "AIR_BIAS": airspeed.bias,
                "AIR_SIGMA": airspeed.sigma,
                "N2": q.rate_density**2,
                "K2": q.bias_walk**2,
                "W2": q.wind_walk**2,
                "SV2": q.airspeed_sigma**2,
                "TAU": q.gm_tau_s,
                "GN2": q.gm_sigma_n_m**2,
                "GE2": q.gm_sigma_e_m**2,
                "R_POS_N": r_pos[0],
                "R_POS_E": r_pos[1],
                "R_VEL": design.r_vel,
                "R_PSI": design.r_psi,
                "N": self._n,
                "ATT_GAIN": design.attitude_gain_per_s,
                "ROLL_DEAD": ROLL_DEADBAND_RADPS,
                "C_PSI": q.roll_heading,
                "C_B": q.roll_bias,
            }
        )
        self._started = False
        self._pending: Fix | None = None  # a fix to fuse at this control sample
        self._steps: list[tuple[AircraftState, tuple[float, ...]]] = []
        push = self._steps.append

        def on_step(state: AircraftState) -> None:
            """The aircraft step's state and IMU truth, kept for the next control sample."""
            push((state, inertial()))

        self.on_step = on_step

    # --- the loop's interface -------------------------------------------------------------
    def measure(self, state: AircraftState) -> NavEstimate:
        mem = self._mem
        if not self._started:
            self._start(state)
            return self.estimate()
        if self._steps:
            self._predict()
        _ekfc.settle(mem)
        z_psi = self._heading.measure(state.psi_rad)
        if self._pending is None:
            _ekfc.update_heading(mem, z_psi)
        else:
            _ekfc.update_fix(mem, self._pending, self._delay(), z_psi)
            self._pending = None
        return _new(NavEstimate, _ekfc.estimate(mem))

    def estimate(self) -> NavEstimate:
        """The estimate now (the covariance settled to now) for the law and the log; its
        airspeed is the mean of the samples since the last estimate."""
        _ekfc.settle(self._mem)
        return _new(NavEstimate, _ekfc.estimate(self._mem))

    @property
    def f(self) -> ekf.Ekf | None:
        """The filter now as ``tracker.navigation.ekf`` holds one (a copy)."""
        return read_filter(self._m, self._n) if self._started else None

    # --- the filter ------------------------------------------------------------------------
    def _start(self, state: AircraftState) -> None:
        """The prior at the first fix, heading, airspeed and IMU sample (``ekf_design``)."""
        imu, inertial = self._imu, self._inertial
        f, v, attitude = ekf_design.start(
            self.design, state, self._gps, self._heading, self._air, lambda: imu.sample(inertial())
        )
        self._ring = ekf_design.delay_ring(self._lat, v)
        load_filter(self._m, f, v, attitude)
        self._started = True

    def _predict(self) -> None:
        """The aircraft steps since the last control sample, in turn: the airspeed and IMU
        samples, the prediction, and a fix taken at a step fused there (one taken at the last
        step, which ends at this control sample, waits for the heading sample)."""
        steps, mem = self._steps, self._mem
        n = len(steps)
        rows, devs = self._imu.take(n), self._air.take(n)
        fixes = self._gps.steps([s for s, _ in steps])
        moves = [] if self._lat else None
        if not fixes or (len(fixes) == 1 and fixes[0][0] == n - 1):  # the loop's case
            _ekfc.advance(mem, steps, rows, devs, moves)
            if fixes:
                self._pending = fixes[0][1]
        else:
            i = 0
            for j, fix in fixes:
                _ekfc.advance(mem, steps[i : j + 1], rows[i : j + 1], devs[i : j + 1], moves)
                i = j + 1
                if j == n - 1:
                    self._pending = fix
                    break
                self._ring.extend(moves or ())
                moves = [] if moves is not None else None
                _ekfc.settle(mem)
                _ekfc.update_fix(mem, fix, self._delay(), None)
            if i < n:
                _ekfc.advance(mem, steps[i:], rows[i:], devs[i:], moves)
        if moves:
            self._ring.extend(moves)
        steps.clear()

    def _delay(self) -> ekf.Delay:
        return ekf_design.delay(self._ring, self._lat, self._t, float(self._m[_ekfc.OV + 2]))

    @property
    def attitude(self) -> Attitude:
        """The roll-and-pitch estimate the vertical rate is taken with (after the last step
        predicted)."""
        return read_attitude(self._m)


def ekf_block(*args, **kwargs):
    """The ``ekf`` block: the compiled ``EkfNav`` where the extension was built, otherwise the
    same filter in Python (``ekf_nav_py.EkfNavPython``: it costs the loop about a quarter of
    its speed, the compiled one 4-5 %; README, Navigation, "What it costs")."""
    if COMPILED:
        return EkfNav(*args, **kwargs)
    return EkfNavPython(*args, **kwargs)
