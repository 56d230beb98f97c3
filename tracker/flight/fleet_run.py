"""Fly a fleet scenario end to end: build every vehicle, fly them in lock-step, log one
run.mcap, judge each vehicle as a flight and the fleet as a whole, write summary.json.

Whatever ends the flight (completion, Ctrl-C or SIGTERM, a crash, a dead log writer) the MCAP
is finalised there and summary.json says how it ended. A vehicle that diverges or crashes ends
only its own flight (status and reason in summary.json, an error on /events); the others fly
on. Exit status: 0 when every vehicle flew to the end, 1 when one did not or the flight
crashed, 128 + N on signal N. No fig5.png: the figure is one vehicle's.

Over 300 lines: the fleet's set-up, flight, log and judgement in order, as run.py has them."""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tracker.flight import signals
from tracker.flight.events import (
    log_analysis,
    log_fleet_faults,
    log_setup,
    saturation_names,
    say_design_warnings,
)
from tracker.flight.fleet_summary import FleetSummary, VehicleSummary
from tracker.flight.outdir import check_out_dir, prepare_out_dir
from tracker.flight.run import EXIT_FAILED, EXIT_OK, Progress, RunResult, log_every
from tracker.log.fleet_log import FleetLogger
from tracker.log.writer import LogWriterError
from tracker.sim.fleet import COMPLETED, CoordinationSample, Fleet, build_fleet, fly_fleet
from tracker.sim.fleet_metrics import (
    FleetMetrics,
    arrival_time_s,
    coordination_error,
    fleet_verdict,
    min_separation,
)
from tracker.sim.metrics import BankRecorder, Recorder, analyse
from tracker.sim.scenario import Scenario

log = logging.getLogger("uavtrack.fleet")


@dataclass
class CoordinationRecorder:
    """Every control sample's coordination, as rows (``fleet.CoordinationSample``)."""

    samples: list[CoordinationSample] = field(default_factory=list)

    def arrays(self) -> dict[str, np.ndarray]:
        s = self.samples
        if not s:
            return {"t_s": np.zeros(0)}
        return {
            "t_s": np.array([c.t_s for c in s]),
            "gamma_s": np.array([c.gamma_s for c in s]),
            "rate": np.array([c.rate for c in s]),
            "xi_s": np.array([c.xi_s for c in s]),
            "lag_s": np.array([c.lag_s for c in s]),
            "alive": np.array([c.alive for c in s]),
        }


@dataclass
class _Observed:
    rec: list[Recorder]
    bank: list[BankRecorder | None]
    coord: CoordinationRecorder
    logger: FleetLogger | None
    views: list


def _observe(fleet: Fleet, out: Path | None) -> _Observed:
    scn = fleet.scenario
    expect = round(scn.duration_s * scn.tracker.fc_hz) + 2
    obs = _Observed([], [], CoordinationRecorder(), None, [])
    if out is not None:
        obs.logger = FleetLogger(out / "run.mcap", scn.sim_hz, fleet.ids)
        obs.logger.writer.metadata(
            "scenario", {"yaml": scn.to_yaml(), "seed": str(scn.seed), "name": scn.name}
        )
        obs.logger.writer.metadata("fleet", {"vehicles": ",".join(fleet.ids)})
    for v in fleet.vehicles:
        b, vs = v.built, v.scenario
        block = b.aircraft.ticks_per_step
        rec = Recorder(expect)
        bank = None
        if b.bank_limit_rad is not None:
            bank = BankRecorder(vs.sim_hz, round(vs.duration_s * vs.sim_hz / block) + 2)
        v.observers = [rec] + ([bank] if bank else [])
        if obs.logger is not None:
            view = obs.logger.vehicle(v.id, *log_every(vs, block), vs.altitude_m)
            log_setup(view, vs, b)
            v.observers.append(view)
            obs.views.append(view)
        obs.rec.append(rec)
        obs.bank.append(bank)
    return obs


def _on_coordination(fleet: Fleet, obs: _Observed, bar: Progress):
    rows = obs.coord.samples
    logger = obs.logger

    def on(c: CoordinationSample) -> None:
        rows.append(c)
        if logger is not None:
            logger.coordination(c, c.alive)
        bar.on_control(c, None)

    return on


def _fly(fleet: Fleet, obs: _Observed, bar: Progress) -> tuple[str, int, str]:
    """(status, exit code, reason) of the fleet's flight; nothing is raised."""
    try:
        fly_fleet(
            fleet,
            fleet.scenario.n_ticks,
            _on_coordination(fleet, obs, bar),
            fatal=(LogWriterError,),
        )
    except LogWriterError as exc:
        return "error", EXIT_FAILED, str(exc)
    except KeyboardInterrupt as exc:  # Ctrl-C, SIGTERM or SIGHUP (tracker.flight.signals)
        for v in fleet.vehicles:
            if v.status == "flying":
                v.status = "interrupted"
        return "interrupted", signals.exit_code(exc), f"interrupted ({signals.describe(exc)})"
    except Exception as exc:
        log.exception("fleet flight crashed")
        return "error", EXIT_FAILED, f"{type(exc).__name__}: {exc}"
    ended = [v for v in fleet.vehicles if v.status != COMPLETED]
    if ended:
        why = "; ".join(f"{v.id} {v.status}: {v.reason}" for v in ended)
        return "diverged", EXIT_FAILED, why
    return "completed", EXIT_OK, ""


def _vehicles(fleet: Fleet, obs: _Observed) -> tuple[list[VehicleSummary], list[dict]]:
    out, all_cols = [], []
    for i, v in enumerate(fleet.vehicles):
        cols, vs, b = obs.rec[i].arrays(), v.scenario, v.built
        a = None
        r_c, r_l = vs.verdict_radii_m
        if obs.rec[i].n:
            a = analyse(
                cols,
                vs.t_settle_s,
                converge_radius_m=r_c,
                lost_radius_m=r_l,
                bank=obs.bank[i].arrays() if obs.bank[i] else None,
                bank_limit_rad=b.bank_limit_rad,
                mission=b.mission,
            )
            if obs.views:
                log_analysis(obs.views[i], a, float(cols["t_s"][-1]), saturation_names(b))
        if obs.views and v.status != COMPLETED:
            obs.views[i].event(v.end_t_s or 0.0, "error", f"{v.status}: {v.reason}")
        arrival = None
        if obs.rec[i].n > 1:
            window = r_l
            arrival = arrival_time_s(cols["t_s"], cols["x_m"], cols["y_m"], v.reference.end, window)
        d = b.design
        out.append(
            VehicleSummary(
                v.id,
                v.status,
                v.reason,
                vs.seed,
                a,
                {"name": b.law.name, "params": dict(b.law.params())},
                {"k_x": d.kx, "k_y": d.ky, "source": d.gains_source},
                d.as_dict(),
                arrival,
            )
        )
        all_cols.append(cols)
    return out, all_cols


def fleet_positions(cols: list[dict], t_s: np.ndarray) -> np.ndarray:
    """(samples, vehicles, 3) true positions north, east, up at the control times ``t_s``
    (NaN after a vehicle's flight ended; a sample a vehicle took after the fleet's last, when
    a signal stopped the fleet between two vehicles, left out)."""
    pos = np.full((t_s.size, len(cols), 3), np.nan)
    for j, c in enumerate(cols):
        m = min(c["t_s"].size, t_s.size)
        pos[:m, j] = np.column_stack([c["x_m"][:m], c["y_m"][:m], c["altitude_m"][:m]])
    return pos


def _fleet_metrics(fleet: Fleet, vehicles: list[VehicleSummary], cols, obs) -> FleetMetrics:
    scn = fleet.scenario
    c = obs.coord.arrays()
    t = c["t_s"]
    if t.size:
        rms, mx = coordination_error(t, c["xi_s"], c["alive"], scn.t_settle_s)
    else:
        rms = mx = math.nan
    sep = min_separation(t, fleet_positions(cols, t), fleet.ids) if t.size > 1 else None
    arrivals = {v.id: v.arrival_s for v in vehicles}
    verdict, reason, spread = fleet_verdict(
        arrivals,
        {v.id: v.status for v in vehicles},
        {v.id: v.tracking for v in vehicles},
        scn.coordination.arrival_tolerance_s,
    )
    n = fleet.network.counts if fleet.network is not None else None
    return FleetMetrics(
        arrivals,
        spread,
        rms,
        mx,
        sep[0] if sep else None,
        sep[1] if sep else None,
        sep[2] if sep else None,
        n.sent if n else 0,
        n.delivered if n else 0,
        n.lost if n else 0,
        verdict,
        reason,
        n.lost_link if n else 0,
    )


def _summary(scn, fleet, obs, how, fm, vehicles, wall0: float, setup_s: float) -> FleetSummary:
    return FleetSummary(
        scenario=scn.name,
        status=how[0],
        reason=how[1],
        seed=scn.seed,
        sim_time_s=obs.coord.samples[-1].t_s if obs.coord.samples else 0.0,
        wall_time_s=time.perf_counter() - wall0,
        setup_s=setup_s,
        coordination=scn.coordination.model_dump(mode="json"),
        fleet=fm,
        vehicles=vehicles,
        log={"file": "run.mcap", "messages": obs.logger.writer.messages} if obs.logger else None,
        resolved_scenario=scn.model_dump(mode="json"),
    )


def run_fleet(
    scn: Scenario,
    out: Path | None,
    *,
    progress: bool = True,
    force: bool = False,
    keep_samples: bool = False,
    on_warning=None,
) -> RunResult:
    """Fly the fleet ``scn``; with ``out`` write run.mcap and summary.json there (the folder
    locked against another run meanwhile). ``keep_samples``: ``RunResult.samples`` = {id:
    control-rate columns, "/coordination": the coordination's columns}. ``on_warning(line)``:
    each vehicle's design warnings, its id first, BEFORE the flight (as one vehicle's)."""
    wall0 = time.perf_counter()
    if out is not None:
        check_out_dir(out, force)
    fleet = build_fleet(scn)
    for v in fleet.vehicles if on_warning is not None else ():
        say_design_warnings(v.built.design, lambda line, vid=v.id: on_warning(f"{vid}: {line}"))
    lock = prepare_out_dir(out, force) if out is not None else None  # held while it writes
    try:
        return _run(scn, fleet, out, progress, keep_samples, wall0)
    finally:
        if lock is not None:
            lock.release()


def _run(scn, fleet: Fleet, out: Path | None, progress, keep_samples, wall0) -> RunResult:
    obs = _observe(fleet, out)
    setup_s = time.perf_counter() - wall0
    bar = Progress(scn.duration_s, progress)
    try:
        status, code, reason = _fly(fleet, obs, bar)
    finally:
        bar.close()
    vehicles, cols = _vehicles(fleet, obs)
    fm = _fleet_metrics(fleet, vehicles, cols, obs) if obs.coord.samples else None
    unwritten: list[str] = []
    fault = None
    if obs.logger is not None:
        log_fleet_faults(fleet, obs.views, obs.logger.writer, obs.coord.samples)
        if fm is not None:
            level = "info" if fm.verdict == "coordinated" else "warning"
            t_end = obs.coord.samples[-1].t_s
            obs.logger.writer.event(t_end, level, f"fleet {fm.verdict}: {fm.reason}")
        try:
            obs.logger.writer.close()
        except LogWriterError as exc:
            unwritten.append("run.mcap (cut short, not finalised)")
            fault = "log writer"
            if status == "completed":
                status, code, reason = "error", EXIT_FAILED, str(exc)
    summary = _summary(scn, fleet, obs, (status, reason), fm, vehicles, wall0, setup_s)
    if out is not None:
        try:
            summary.write(out / "summary.json")
        except OSError as exc:
            unwritten.append(f"summary.json ({exc.strerror})")
            code = code or EXIT_FAILED
    samples = None
    if keep_samples:
        samples = {v.id: c for v, c in zip(vehicles, cols, strict=True)}
        samples["/coordination"] = obs.coord.arrays()
    return RunResult(status, code, summary, out, samples, unwritten, fault)
