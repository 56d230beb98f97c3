"""The closed loop on one integer tick clock.

Per tick: plant state -> (every f_c) sensor -> reference -> tracking law -> command held ->
aircraft (inner loops + plant) step. Observers only watch. t_k = k / f_sim, never t += dt.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from tracker.laws.base import LawOutput, TrackingLaw
from tracker.laws.error import tracking_error
from tracker.messages import (
    AircraftState,
    AutopilotCommand,
    NavEstimate,
    PoseMeasurement,
    ReferencePose,
    TrackerSample,
)
from tracker.rates import Rates
from tracker.reference.generator import ReferenceGenerator

_new = tuple.__new__  # builds a NamedTuple without its Python-level __new__ (hot path)


class Diverged(RuntimeError):
    """The flight left its safe envelope (NaN, ground contact, stall held, attitude)."""

    def __init__(self, k: int, t_s: float, reason: str):
        super().__init__(f"diverged at t = {t_s:.2f} s: {reason}")
        self.k, self.t_s, self.reason = k, t_s, reason


class Aircraft(Protocol):
    """commands -> state. The kinematic aircraft and JSBSim + autopilot both implement it."""

    dt_s: float  # the sim tick
    ticks_per_step: int  # sim ticks one ``step`` advances (the autopilot period / the tick)
    last: Any  # the inner loops' last output (surface commands, setpoints), None if none

    def step(self, cmd: AutopilotCommand) -> AircraftState: ...

    def inertial_body(self) -> tuple[float, float, float, float, float, float]:
        """What an ideal IMU senses now: body rates p, q, r [rad/s], specific force f_x, f_y,
        f_z [m/s^2]. Called only on the aircraft of a kind that declares ``has_imu``."""
        ...


class Navigation(Protocol):
    """What the tracker sees of the aircraft: ``measure`` once per control sample; an
    estimator that propagates between samples sets ``per_step`` and gets ``on_step`` with the
    true state at every aircraft step (its predict). ``measure`` returning the very object it
    returned last time means nothing new was measured: the law is not run and its last
    command is held (the ``none`` estimator between the fixes of a slow GPS)."""

    per_step: bool

    def on_step(self, state: AircraftState) -> None: ...

    def measure(self, state: AircraftState) -> NavEstimate: ...


Guard = Callable[[AircraftState], "str | None"]  # a reason to stop the flight, or None


class Observer:
    """Watches the loop; never changes it. ``on_control`` sees every control sample with the
    true state at that instant and the navigation block's output the law used. Observers that
    set ``per_tick`` also get ``on_tick`` at every aircraft step: ``surfaces`` is the
    aircraft's ``last`` (the autopilot's surface commands and bank/pitch setpoints), None for
    aircraft without one."""

    per_tick = False

    def on_control(self, sample: TrackerSample, state: AircraftState, nav: NavEstimate) -> None:
        pass

    def on_tick(self, k: int, state: AircraftState, cmd: AutopilotCommand, surfaces) -> None:
        pass


def tracker_sample(
    ref: ReferencePose,
    meas: NavEstimate,
    state: AircraftState,
    law_out: LawOutput,
    k_x: float,
    k_y: float,
) -> TrackerSample:
    """Assemble the ``/tracker`` record: the law's view and the truth at the same instant.
    ``k_x``, ``k_y`` are the law's parameters of those names (NaN for a law without them)."""
    true_err = tracking_error(ref, _new(PoseMeasurement, (state.x_m, state.y_m, state.psi_rad)))
    e = law_out.error
    return _new(  # in the field order of TrackerSample, without its Python-level __new__
        TrackerSample,
        (
            ref.t_s,
            ref.x_m,
            ref.y_m,
            ref.psi_rad,
            ref.v_mps,
            ref.omega_radps,
            meas.x_m,
            meas.y_m,
            meas.psi_rad,
            state.x_m,
            state.y_m,
            state.psi_rad,
            e.x_e_m,
            e.y_e_m,
            e.psi_e_rad,
            true_err.x_e_m,
            true_err.y_e_m,
            true_err.psi_e_rad,
            law_out.v_cmd_mps,
            law_out.v_cmd_unsat_mps,
            law_out.psi_cmd_rad,
            k_x,
            k_y,
        ),
    )


def autopilot_command(out: LawOutput, altitude_cmd_m: float) -> AutopilotCommand:
    """What the law's output asks of the autopilot (its bank command, when it gives one,
    takes the heading loop's place)."""
    return _new(
        AutopilotCommand,
        (out.v_cmd_mps, out.psi_cmd_rad, altitude_cmd_m, out.turn_rate_ff_radps, out.bank_cmd_rad),
    )


@dataclass(frozen=True)
class LoopConfig:
    rates: Rates
    altitude_cmd_m: float


def _whole_steps(n_c: int, block: int) -> int:
    """The aircraft's step in ticks, once checked to divide the control period."""
    if n_c % block:
        raise ValueError(
            f"the control period ({n_c} ticks) must be a whole number of aircraft steps "
            f"({block} ticks)"
        )
    return block


def run_loop(
    aircraft: Aircraft,
    initial_state: AircraftState,
    generator: ReferenceGenerator,
    nav: Navigation,
    law: TrackingLaw,
    cfg: LoopConfig,
    n_ticks: int,
    observers: Sequence[Observer] = (),
    guard: Guard | None = None,
) -> AircraftState:
    """Run ticks 0..n_ticks (the last state is observed, not stepped past) in steps of the
    aircraft's ``ticks_per_step``. The generator starts at tick 0 and advances f_s/f_c steps
    per control sample, so every reference pose is aligned with one (eq. 29). ``guard`` sees
    every state; ``Diverged`` is raised after the observers have seen that tick."""
    n_c, n_g = cfg.rates.ticks_per_control, cfg.rates.gen_steps_per_control
    block = _whole_steps(n_c, aircraft.ticks_per_step)
    n_ticks -= n_ticks % block  # the run ends at the last whole aircraft step
    on_control = [o.on_control for o in observers]
    on_tick = [o.on_tick for o in observers if o.per_tick]
    nav_step = nav.on_step if nav.per_step else None
    params = law.params()
    k_x, k_y = params.get("k_x", math.nan), params.get("k_y", math.nan)
    state = initial_state
    # the first heading command is taken on the branch nearest the aircraft's own heading
    psi_cmd_prev: float = initial_state.psi_rad
    ref = generator.pose()
    meas_prev = None
    for k0 in range(0, n_ticks + 1, n_c):  # one control period (hot path below)
        if k0 > 0:
            ref = generator.advance(n_g)
        meas = nav.measure(state)
        if meas is not meas_prev:  # the same object again: nothing new, the command is held
            meas_prev = meas
            out = law(ref, meas, psi_cmd_prev)
            psi_cmd_prev = out.psi_cmd_rad
            cmd = autopilot_command(out, cfg.altitude_cmd_m)
        if on_control:
            sample = tracker_sample(ref, meas, state, out, k_x, k_y)
            for f in on_control:
                f(sample, state, meas)
        state = fly_ticks(aircraft, state, cmd, range(k0, min(k0 + n_c, n_ticks + 1), block),
                          n_ticks, on_tick, guard, nav_step)  # fmt: skip
    return state


def fly_ticks(
    aircraft: Aircraft,
    state: AircraftState,
    cmd: AutopilotCommand,
    ticks: range,
    last_tick: int,
    on_tick: Sequence[Callable],
    guard: Guard | None,
    nav_step: Callable[[AircraftState], None] | None,
) -> AircraftState:
    """The aircraft steps of one control period under the command held: at each tick of
    ``ticks`` (whole aircraft steps) the observers' ``on_tick`` and the guard see the state,
    then the aircraft steps (never past ``last_tick``, which is observed only) and the
    navigation block's per-step predict sees the new state. Returns the last state;
    ``Diverged`` when the guard gives a reason. One vehicle's loop (``run_loop``) and each
    vehicle of a fleet (``tracker.sim.fleet``) step through this one function."""
    step = aircraft.step
    for k in ticks:
        if on_tick:
            surfaces = aircraft.last
            for f in on_tick:
                f(k, state, cmd, surfaces)
        if guard is not None and (reason := guard(state)) is not None:
            raise Diverged(k, state.t_s, reason)
        if k < last_tick:
            state = step(cmd)
            if nav_step is not None:
                nav_step(state)
    return state
