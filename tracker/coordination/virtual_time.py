"""Coordination on a virtual time: each vehicle's reference runs on its own clock gamma_i.

The law is the first-order virtual-time consensus of time-critical cooperative path following
(Ghabcheloo, Aguiar, Pascoal, Silvestre, Kaminer and Hespanha, "Coordinated path-following in
the presence of communication losses and time delays", SIAM J. Control Optim. 2009; Xargay,
Kaminer, Pascoal, Hovakimyan et al., "Time-Critical Cooperative Path Following of Multiple UAVs
over Time-Varying Networks", AIAA JGCD 2013, whose coordination state is the vehicle's own
progress along its path expressed as a virtual time):

    gamma_i' = 1 + u_i,   u_i = -k sum_j a_ij (xi_i(t_ij) - xi_j(t_ij)) - k_p lag_i
    xi_i = gamma_i - lag_i                      (the vehicle's progress, as a virtual time)
    lag_i = ((x_r, y_r) - (x, y)) . (cos psi_r, sin psi_r) / V_r     [s], at gamma_i
            (from the navigation estimate, low-passed with time constant ``lag_tau_s``)

with gamma_i' held inside [1 - max_rate, 1 + max_rate] and inside the envelope,
g_min <= V_r(gamma_i) gamma_i' <= g_max, g the ground speeds along psi_r that the vehicle's
airspeed envelope allows in its estimated wind (``tracker.sim.fleet``). xi_j(t_ij) is
neighbour j's last RECEIVED value, stamped at its send time t_ij, and it is compared with the
vehicle's own xi_i at that same stamp (each vehicle keeps its own recent history): the
disagreement then obeys exactly the delayed consensus of Olfati-Saber and Murray (IEEE TAC
2004), delta' = -k L delta(t - tau), and the nominal drift gamma' = 1 cancels. ``k_p lag_i``
slows a reference whose vehicle cannot keep up; through xi_i a vehicle behind its schedule
pulls the others back.

What it guarantees (the rate limits inactive, lag_i = 0, i.e. vehicles that track):
- no delay, no loss, a connected graph: the disagreement decays as exp(-k lambda_2(L) t);
- a constant delay tau: it converges iff k lambda_max(L) tau < pi/2 and oscillates with a
  growing amplitude above it (Olfati-Saber and Murray 2004, Theorem 10);
- losses make the graph time-varying: if the graph of the links that delivered in every window
  of length T is connected (a persistency-of-excitation condition, Xargay et al. 2013), the
  disagreement still converges exponentially, at a rate that degrades with the loss; sending
  at ``rate_hz`` adds up to one send period to the age of a value.
With lag_i != 0 (wind, saturation) the vehicles agree up to a neighbourhood of size
~ k_p max|lag_i - lag_j| / (k lambda_2).
"""

from __future__ import annotations

import math

import numpy as np

from tracker.coordination.network import Network


def rate_bounds(v_r_mps: np.ndarray, v_min_mps: float, v_max_mps: float, max_rate: float):
    """(lo, hi) of gamma': 1 -/+ max_rate, and V_r gamma' inside the envelope; the nominal
    rate 1 is always allowed (a reference outside the envelope is not made worse)."""
    v = np.maximum(v_r_mps, 1e-9)
    lo = np.minimum(np.maximum(1.0 - max_rate, v_min_mps / v), 1.0)
    hi = np.maximum(np.minimum(1.0 + max_rate, v_max_mps / v), 1.0)
    return lo, hi


def consensus_input(
    a: np.ndarray, own_at_stamp: np.ndarray, received: np.ndarray, have: np.ndarray, k: float
) -> np.ndarray:
    """u_i = -k sum_j a_ij (xi_i(t_ij) - xi_j(t_ij)) over the links that have delivered
    (``have[i, j]``); ``own_at_stamp[i, j]`` is xi_i at the stamp of ``received[i, j]``."""
    return -k * np.where(have, a * (own_at_stamp - received), 0.0).sum(axis=1)


class VirtualTime:
    """The fleet's virtual times, advanced at every control sample (period n_c sim ticks).

    ``update`` takes each vehicle's lag at the control instant k0 and its reference speed
    V_r(gamma_i); it applies the messages that have arrived, fixes gamma' for the coming
    period, sends at the send ticks inside it (xi at that tick: gamma moves linearly over the
    period) and advances gamma to k0 + n_c."""

    def __init__(
        self,
        a: np.ndarray,
        network: Network,
        gain_per_s: float,
        progress_gain_per_s: float,
        max_rate: float,
        dt_s: float,
        ticks_per_control: int,
        gamma0_s: np.ndarray | None = None,
        lag_tau_s: float = 0.0,
    ):
        self.a, self.net = a, network
        self.k, self.k_p, self.max_rate = gain_per_s, progress_gain_per_s, max_rate
        self.dt_s, self.n_c = dt_s, ticks_per_control
        n = a.shape[0]
        self.gamma_s = np.zeros(n) if gamma0_s is None else np.array(gamma0_s, float)
        self.rate = np.ones(n)
        self.xi_s = self.gamma_s.copy()
        # the lag is low-passed (time constant lag_tau_s, 0: not at all) before it is used:
        # it is measured through the navigation's noise at every control sample
        self._alpha = 1.0 - math.exp(-ticks_per_control * dt_s / lag_tau_s) if lag_tau_s else 1.0
        self.lag_s: np.ndarray | None = None
        # every vehicle's xi at every send tick so far (row: tick / period): a few kB a flight
        self._history = np.zeros((64, n))
        self._rows = np.arange(n)[:, None]

    def _own_at_stamps(self, have: np.ndarray) -> np.ndarray:
        """own[i, j] = xi_i at the stamp of what i last received from j (0 where nothing)."""
        row = np.where(have, self.net.last_stamp // self.net.period_ticks, 0)
        return np.where(have, self._history[row, self._rows], 0.0)

    def update(
        self,
        k0: int,
        lag_s: np.ndarray,
        v_r_mps: np.ndarray,
        envelope_mps: tuple[float, float] = (0.0, math.inf),
    ) -> np.ndarray:
        """The rates gamma' for ticks [k0, k0 + n_c); gamma is then at k0 + n_c."""
        lag_s = self._filter(np.asarray(lag_s, float))
        net = self.net
        if net.due(k0):  # xi at k0 does not depend on the rate: sent first (delay 0 arrives now)
            self._send(k0, self.gamma_s - lag_s)
        net.deliver(k0)
        have = (net.last_stamp >= 0) & (self.a > 0)
        u = consensus_input(self.a, self._own_at_stamps(have), net.last_value, have, self.k)
        u -= self.k_p * lag_s
        lo, hi = rate_bounds(v_r_mps, envelope_mps[0], envelope_mps[1], self.max_rate)
        self.rate = np.clip(1.0 + u, lo, hi)
        self.xi_s = self.gamma_s - lag_s
        first = (k0 // net.period_ticks + 1) * net.period_ticks
        for s in range(first, k0 + self.n_c, net.period_ticks):
            self._send(s, self.gamma_s + (s - k0) * self.dt_s * self.rate - lag_s)
        self.gamma_s = self.gamma_s + self.n_c * self.dt_s * self.rate
        return self.rate

    def _filter(self, lag_s: np.ndarray) -> np.ndarray:
        if self.lag_s is None:
            self.lag_s = lag_s.copy()
        else:
            self.lag_s = self.lag_s + self._alpha * (lag_s - self.lag_s)
        return self.lag_s

    def remove(self, i: int) -> None:
        """Vehicle i ended its flight: nobody waits for it any more."""
        self.a = self.a.copy()
        self.a[i, :] = self.a[:, i] = 0.0
        self.net.silence(i)

    def _send(self, s: int, xi: np.ndarray) -> None:
        row = s // self.net.period_ticks
        if row >= self._history.shape[0]:
            self._history = np.concatenate([self._history, np.zeros_like(self._history)])
        self._history[row] = xi
        self.net.send(s, xi)


def disagreement_s(values: np.ndarray) -> float:
    """max_ij |v_i - v_j|."""
    return float(np.max(values) - np.min(values)) if values.size else 0.0
