"""Several vehicles in one process, in lock-step on the one integer tick clock.

Each vehicle is built by ``tracker.sim.build`` from its own scenario (one JSBSim instance each,
its own seeds) and flies the loop of ``tracker.sim.loop`` (the same pieces: its navigation
block, its law, ``tracker_sample``, ``autopilot_command``, its aircraft's steps and guard), with
one change: its reference is read at its own virtual time gamma_i
(``tracker.reference.sampled``), which the coordination block advances at every control
sample from the messages that have crossed the network (``tracker.coordination``). The pose
is the reference's at gamma_i; V_r and omega_r are scaled by gamma_i', so the reference stays
the time derivative of the pose. With ``coordination.kind: none`` gamma_i = t and every
vehicle flies exactly its single-vehicle flight.

All vehicles take control sample k0 before any steps past it; between control samples nothing
passes between vehicles, so each steps its own ticks in turn. A vehicle that diverges or
crashes ends its own flight (``status``, ``reason``); the others fly on.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from tracker.coordination.graph import adjacency
from tracker.coordination.network import Network
from tracker.coordination.virtual_time import VirtualTime
from tracker.messages import ReferencePose
from tracker.reference.sampled import SampledReference
from tracker.sim.build import Built, build
from tracker.sim.fleet_events import link_gate
from tracker.sim.fleet_scenario import fleet_seeds, vehicle_scenarios
from tracker.sim.loop import Diverged, Observer, autopilot_command, fly_ticks, tracker_sample
from tracker.sim.scenario import Scenario

FLYING, COMPLETED, DIVERGED, ERROR = "flying", "completed", "diverged", "error"


@dataclass
class Vehicle:
    id: str
    scenario: Scenario
    built: Built
    reference: SampledReference
    observers: list[Observer] = field(default_factory=list)
    status: str = FLYING
    reason: str = ""
    end_t_s: float | None = None  # when its flight ended early

    def end(self, status: str, reason: str, t_s: float) -> None:
        self.status, self.reason, self.end_t_s = status, reason, t_s


@dataclass
class Fleet:
    scenario: Scenario
    vehicles: list[Vehicle]
    coordination: VirtualTime | None
    network: Network | None

    @property
    def ids(self) -> list[str]:
        return [v.id for v in self.vehicles]


def build_fleet(scn: Scenario) -> Fleet:
    """Every vehicle's parts, its sampled reference (to the longest its virtual time can run)
    and, for ``virtual_time``, the network and the consensus."""
    c = scn.coordination
    horizon_s = scn.duration_s * (1.0 + c.max_rate) + 1.0
    vehicles = []
    for vs, spec in zip(vehicle_scenarios(scn), scn.vehicles, strict=True):
        b = build(vs)
        vehicles.append(Vehicle(spec.id, vs, b, SampledReference(b.generator, horizon_s)))
    if c.kind == "none":
        return Fleet(scn, vehicles, None, None)
    ids = [v.id for v in vehicles]
    a = adjacency(ids, c.graph)
    _, net_seed = fleet_seeds(scn.seed, len(ids))
    sim_hz = scn.sim_hz
    net = Network(
        a,
        round(sim_hz / c.rate_hz),
        round(c.delay_s * sim_hz),
        c.loss,
        np.random.default_rng(net_seed),
        link_gate(scn, ids),  # the link events' outages (None: none)
    )
    vt = VirtualTime(
        a,
        net,
        c.gain_per_s,
        c.progress_gain_per_s,
        c.max_rate,
        1.0 / sim_hz,
        scn.rates.ticks_per_control,
        lag_tau_s=c.lag_tau_s,
    )
    return Fleet(scn, vehicles, vt, net)


@dataclass
class CoordinationSample:
    """What the coordination did at one control sample (``/coordination``)."""

    t_s: float
    gamma_s: np.ndarray  # the virtual time each reference was read at
    rate: np.ndarray  # gamma' over the coming control period
    xi_s: np.ndarray  # the coordination state: gamma - lag (the vehicle's progress)
    lag_s: np.ndarray
    sent: int
    delivered: int
    lost: int
    alive: np.ndarray  # the vehicles still flying
    lost_link: int = 0  # of ``lost``: to link outages (tracker.sim.fleet_events)


class _Flying:
    """One vehicle's loop state, the locals of ``run_loop``."""

    def __init__(self, v: Vehicle, last_tick: int):
        b = v.built
        self.v, self.last_tick = v, last_tick
        self.block = b.aircraft.ticks_per_step
        self.nav, self.law, self.guard = b.navigation, b.law, b.guard
        self.nav_step = b.navigation.on_step if b.navigation.per_step else None
        params = b.law.params()
        self.k_x, self.k_y = params.get("k_x", math.nan), params.get("k_y", math.nan)
        self.alt_m = b.loop.altitude_cmd_m
        self.state = b.initial
        self.psi_cmd_prev = b.initial.psi_rad
        self.meas = self.meas_prev = self.out = self.cmd = self.pose = None
        self.on_control = [o.on_control for o in v.observers]
        self.on_tick = [o.on_tick for o in v.observers if o.per_tick]
        self.aircraft = b.aircraft
        self.v_min, self.v_max = b.envelope.v_min_mps, b.envelope.v_max_mps
        r = v.scenario.rates
        self.n_g, self.gen_dt = r.gen_steps_per_control, 1.0 / r.fs_hz

    def sense(self, c: int, gamma_s: float | None) -> tuple[float, float, float, float]:
        """Measure, and read the reference at gamma_s (None: at generator step c n_g, on t):
        (lag [s], V_r, the ground speeds the envelope allows along psi_r)."""
        self.meas = m = self.nav.measure(self.state)
        ref = self.v.reference
        pose = ref.pose_at_index(c * self.n_g) if gamma_s is None else ref.pose_at(gamma_s)
        self.pose = pose
        lo, hi = ground_speed_range(
            pose[2], self.v_min, self.v_max, m.wind_north_mps, m.wind_east_mps
        )
        return _lag_s(pose, m), pose[3], lo, hi

    def control(self, ref: ReferencePose) -> None:
        meas = self.meas
        if meas is not self.meas_prev:
            self.meas_prev = meas
            self.out = self.law(ref, meas, self.psi_cmd_prev)
            self.psi_cmd_prev = self.out.psi_cmd_rad
            self.cmd = autopilot_command(self.out, self.alt_m)
        if self.on_control:
            sample = tracker_sample(ref, meas, self.state, self.out, self.k_x, self.k_y)
            for f in self.on_control:
                f(sample, self.state, meas)

    def ticks(self, k0: int, k1: int) -> None:
        """Ticks k0..k1-1 (and the last tick observed, never stepped past); Diverged as in
        ``run_loop`` (``fly_ticks``: the same steps)."""
        n = self.last_tick
        ticks = range(k0, min(k1, n + 1), self.block)
        self.state = fly_ticks(self.aircraft, self.state, self.cmd, ticks, n, self.on_tick,
                               self.guard, self.nav_step)  # fmt: skip


ENVELOPE_MARGIN_MPS = 1.0  # V_r gamma' stays this far inside the ground speeds flyable: room
# for the law's own correction k_x x_e (eq. 22)


def ground_speed_range(psi_r_rad, v_min_mps, v_max_mps, wind_n_mps, wind_e_mps):
    """(lowest, highest) ground speed along psi_r at airspeeds v_min..v_max in the wind
    (w_par + sqrt(V^2 - w_perp^2)), each ENVELOPE_MARGIN_MPS inside; the airspeeds themselves
    when the wind is not estimated (NaN)."""
    if not (math.isfinite(wind_n_mps) and math.isfinite(wind_e_mps)):
        return v_min_mps + ENVELOPE_MARGIN_MPS, v_max_mps - ENVELOPE_MARGIN_MPS
    c, s = math.cos(psi_r_rad), math.sin(psi_r_rad)
    par, perp = c * wind_n_mps + s * wind_e_mps, -s * wind_n_mps + c * wind_e_mps
    lo = par + math.sqrt(max(v_min_mps * v_min_mps - perp * perp, 0.0))
    hi = par + math.sqrt(max(v_max_mps * v_max_mps - perp * perp, 0.0))
    return max(lo, 0.0) + ENVELOPE_MARGIN_MPS, hi - ENVELOPE_MARGIN_MPS


def _lag_s(pose, meas) -> float:
    """The vehicle's lag on its reference [s]: the estimated position error along psi_r over
    V_r (positive: the reference is ahead)."""
    x, y, psi, v, _ = pose
    along = math.cos(psi) * (x - meas.x_m) + math.sin(psi) * (y - meas.y_m)
    return along / v if v > 0 else 0.0


def fly_fleet(
    fleet: Fleet,
    n_ticks: int,
    on_coordination: Callable[[CoordinationSample], None] | None = None,
    fatal: Sequence[type[BaseException]] = (),
) -> None:
    """Fly every vehicle over ticks 0..n_ticks in lock-step. A vehicle's Diverged or crash
    (any exception not in ``fatal``) ends that vehicle alone; ``fatal`` ones and Ctrl-C end
    the fleet's flight (raised)."""
    scn = fleet.scenario
    rates = scn.rates
    n_c = rates.ticks_per_control
    fly = [_Flying(v, n_ticks - n_ticks % v.built.aircraft.ticks_per_step) for v in fleet.vehicles]
    for f in fly:
        if n_c % f.block:
            raise ValueError(f"vehicle {f.v.id}: the control period must be whole aircraft steps")
    vt, net = fleet.coordination, fleet.network
    n = len(fly)
    lag, v_r, ones = np.zeros(n), np.zeros(n), np.ones(n)
    v_lo, v_hi = np.zeros(n), np.full(n, math.inf)
    fatal = tuple(fatal) + (KeyboardInterrupt,)
    for k0 in range(0, n_ticks + 1, n_c):
        c = k0 // n_c
        gamma = vt.gamma_s.copy() if vt is not None else None
        # Python floats from here on: numpy scalars would slow every sum of the law below
        gammas = gamma.tolist() if gamma is not None else None
        for i, f in enumerate(fly):
            if f.v.status == FLYING:
                lag[i], v_r[i], v_lo[i], v_hi[i] = f.sense(c, gammas[i] if gammas else None)
        rate = vt.update(k0, lag, v_r, (v_lo, v_hi)) if vt is not None else ones
        r = rate.tolist()
        for i, f in enumerate(fly):
            if f.v.status != FLYING:
                continue
            x, y, psi, v, w = f.pose
            try:
                t_s = c * f.n_g * f.gen_dt  # the control instant, on the generator's clock
                f.control(ReferencePose(t_s, x, y, psi, v * r[i], w * r[i]))
                f.ticks(k0, k0 + n_c)
            except Diverged as exc:
                _drop(fleet, i, DIVERGED, str(exc), exc.t_s)
            except fatal:
                raise
            except Exception as exc:  # a crash of one vehicle's model ends that vehicle, at
                # the control sample whose steps it crashed in
                _drop(fleet, i, ERROR, f"{type(exc).__name__}: {exc}", f.state.t_s)
        if on_coordination is not None:
            alive = np.array([v.status == FLYING for v in fleet.vehicles])
            on_coordination(_sample(k0 * rates.dt_s, gamma, rate, lag, alive, net))
    for v in fleet.vehicles:
        if v.status == FLYING:
            v.status = COMPLETED


def _drop(fleet: Fleet, i: int, status: str, reason: str, t_s: float) -> None:
    fleet.vehicles[i].end(status, reason, t_s)
    if fleet.coordination is not None:
        fleet.coordination.remove(i)


def _sample(t_s, gamma, rate, lag, alive, net) -> CoordinationSample:
    g = np.full(alive.size, t_s) if gamma is None else gamma
    c = net.counts if net is not None else None
    return CoordinationSample(
        t_s,
        g,
        rate.copy(),
        g - lag,
        lag.copy(),
        c.sent if c else 0,
        c.delivered if c else 0,
        c.lost if c else 0,
        alive,
        c.lost_link if c else 0,
    )
