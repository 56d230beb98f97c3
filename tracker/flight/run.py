"""Run one scenario end to end: build, fly, log to MCAP, summarise, plot.

Whatever ends the flight (completion, divergence, Ctrl-C, a crash) the MCAP is finalised up to
that moment and summary.json says how it ended. Exit status: 0 completed, 1 diverged or
crashed, 128 + N interrupted by signal N (Ctrl-C 130, SIGHUP 129, SIGTERM 143). A completed
flight that lost the track still exits 0: the flight itself went as asked, and its ``tracking``
verdict (summary.json, the CLI, /events) says how well the law did; a batch or a script
decides what a lost track means to it.

After the flight its samples are judged (``tracker.sim.metrics.analyse``: the tracking verdict and
the saturations held > 2 s) and the findings are written to /events at the sim time they
happened (so some come after later messages in the file; readers order by log time).

Over 300 lines: every way a flight ends (completed, diverged, interrupted by a signal, crashed,
its writer or its folder lost) is handled here, in one place, so that each leaves the same
finalised log and summary.
"""

from __future__ import annotations

import logging
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tracker.errors import ExitStatus
from tracker.flight import events, signals
from tracker.flight.events import log_analysis, log_setup, saturation_names
from tracker.flight.outdir import check_out_dir, prepare_out_dir
from tracker.flight.progress import Progress
from tracker.flight.signals import Trap, interrupting
from tracker.flight.summary import RunSummary
from tracker.log.memory import MemoryMcapLogger
from tracker.log.writer import LogWriterError, McapLogger
from tracker.sim.build import Built, build
from tracker.sim.loop import Diverged
from tracker.sim.metrics import Analysis, BankRecorder, Recorder, analyse
from tracker.sim.scenario import Scenario, ScenarioError
from tracker.viz.fig5 import Fig5Process

log = logging.getLogger("uavtrack.run")
EXIT_OK, EXIT_FAILED, EXIT_INTERRUPTED = ExitStatus.OK, ExitStatus.FAILED, ExitStatus.INTERRUPTED


@dataclass
class RunResult:
    status: str  # completed | diverged | interrupted | error
    exit_code: int
    summary: RunSummary
    out_dir: Path | None = None
    samples: dict | None = None  # the control-rate columns, when asked for
    # what the run could not write (run.mcap cut short, summary.json, fig5.png), one phrase
    # each, and what stopped it: "log writer" (its process died) or "output folder" (removed
    # or made unwritable mid-flight): faults of the machinery, not outcomes of the flight
    unwritten: list[str] = field(default_factory=list)
    fault: str | None = None
    log_bytes: bytes | None = None  # the finalised run.mcap held in memory (``memory_log``)


def log_every(scn: Scenario, block: int) -> tuple[int, int]:
    """Sim ticks between /aircraft/state samples and between /aircraft/pose samples (a fleet
    vehicle's /<id>/... too) for an aircraft stepping every ``block`` ticks: both whole
    aircraft steps (the state exists only there)."""
    sim_hz = scn.rates.sim_hz
    state_every = round(sim_hz / (scn.log.state_hz or sim_hz / block))
    pose_every = round(sim_hz / scn.log.pose_hz)
    if state_every % block or pose_every % block:
        raise ScenarioError(
            f"log: state_hz and pose_hz must divide the aircraft's step rate "
            f"({sim_hz / block:g} Hz)"
        )
    return state_every, pose_every


@dataclass
class _Flight:
    """The observers of one flight and how it ended."""

    rec: Recorder
    bank: BankRecorder | None
    mcap: McapLogger | None
    status: str = "completed"
    exit_code: int = EXIT_OK
    reason: str = ""
    unwritten: list[str] = field(default_factory=list)
    fault: str | None = None
    held: events.HeldRecorder | None = None  # the law's course and ground speed held

    def fail(self, status: str, code: int, reason: str, t_s: float | None) -> None:
        self.status, self.exit_code, self.reason = status, code, reason
        if self.mcap and t_s is not None:
            self.mcap.event(t_s, "error", reason)

    def log_lost(self, exc: LogWriterError, t_s: float) -> None:
        """The writer died or the folder went: an error, recorded where it still can be (on
        /events if the writer lives; summary.json if the folder does)."""
        died = self.mcap is not None and self.mcap.dead is not None
        self.fault = "log writer" if died else "output folder"
        if died:
            self.unwritten.append(
                f"run.mcap after t = {t_s:.2f} s (cut there, not finalised: `uavtrack-sim "
                f"recover {self.mcap.path} -o FIXED.mcap` keeps what it holds)"
            )
        if self.status == "completed":  # an interruption or a divergence keeps its status
            self.fail("error", EXIT_FAILED, f"{exc} (t = {t_s:.2f} s)", t_s)


def _fly(b: Built, scn: Scenario, f: _Flight, bar: Progress) -> None:
    """Fly to the end, or until a divergence, Ctrl-C or a crash: each is recorded on ``f``
    (and on /events at the last control sample), never raised."""
    observers = [f.rec, bar] + [o for o in (f.bank, f.mcap, f.held) if o is not None]
    try:
        b.fly(scn.n_ticks, observers)
    except LogWriterError as exc:  # not a crash of the flight: no traceback
        f.log_lost(exc, f.rec.last.t_s if f.rec.last else 0.0)
    except Diverged as exc:
        f.fail("diverged", EXIT_FAILED, str(exc), exc.t_s)
    except KeyboardInterrupt as exc:  # Ctrl-C, SIGTERM or SIGHUP: exit 128 + the signal
        last = f.rec.last.t_s if f.rec.last else None
        f.fail(
            "interrupted", signals.exit_code(exc), f"interrupted ({signals.describe(exc)})", last
        )
    except Exception as exc:  # a crash still leaves a finalised log and a summary
        log.exception("run crashed")
        last = f.rec.last.t_s if f.rec.last else 0.0
        f.fail("error", EXIT_FAILED, f"{type(exc).__name__}: {exc}", last)


def _judge(b: Built, scn: Scenario, f: _Flight, cols: dict) -> Analysis | None:
    """The verdict and the saturations from the samples, written to /events; the log is
    finalised whatever happens here."""
    try:
        if not f.rec.n:
            return None
        a = analyse(
            cols,
            scn.t_settle_s,
            converge_radius_m=scn.verdict_radii_m[0],
            lost_radius_m=scn.verdict_radii_m[1],
            bank=f.bank.arrays() if f.bank else None,
            bank_limit_rad=b.bank_limit_rad,
            mission=b.mission,
        )
        if f.mcap:
            log_analysis(f.mcap, a, float(cols["t_s"][-1]), saturation_names(b))
            events.log_held(f.mcap, f.held)
            events.log_faults(f.mcap, b.faults)
        return a
    finally:
        if f.mcap:
            _close_log(f, float(cols["t_s"][-1]) if f.rec.n else 0.0)


def _close_log(f: _Flight, t_end_s: float) -> None:
    """Finalise the log; a writer that died or a folder that went is recorded on ``f``."""
    mcap = f.mcap
    if mcap.folder_lost is None and not mcap.check_folder():
        f.log_lost(LogWriterError(mcap.folder_lost), t_end_s)
    try:
        mcap.close()
    except LogWriterError as exc:
        if f.fault != "log writer":
            f.log_lost(exc, t_end_s)


def _write_outputs(summary: RunSummary, f: _Flight, out: Path, fig, draw) -> None:
    """summary.json and fig5.png, where the folder still takes them; what it does not take
    is added to ``f.unwritten``."""
    try:
        summary.write(out / "summary.json")
    except OSError as exc:
        f.unwritten.append(f"summary.json ({exc.strerror})")
    if fig is None:
        return
    if not fig.sent and (f.fault == "output folder" or not os.access(out, os.W_OK | os.X_OK)):
        fig.close()
        f.unwritten.append("fig5.png")
    else:
        try:  # a figure handed over after the flight was drawn meanwhile: its own verdict
            if not fig.sent:
                draw()
            fig.finish()
        except RuntimeError as exc:  # e.g. a full disk: the record is missing (exit 1)
            f.unwritten.append(f"fig5.png ({exc})")


def _summary(scn, b, f, a, cols, wall0: float, setup_s: float) -> RunSummary:
    return RunSummary(
        scenario=scn.name,
        status=f.status,
        reason=f.reason,
        seed=scn.seed,
        sim_time_s=float(cols["t_s"][-1]) if f.rec.n else 0.0,
        wall_time_s=time.perf_counter() - wall0,
        setup_s=setup_s,
        analysis=a,
        law={"name": b.law.name, "params": dict(b.law.params())},
        gains={"k_x": b.design.kx, "k_y": b.design.ky, "source": b.design.gains_source},
        bandwidths_hz={
            "airspeed": b.bandwidths_hz[0],
            "heading": b.bandwidths_hz[1],
            "source": b.bandwidth_source,
        },
        design=b.design.as_dict(),
        trim=b.trim,
        log={"file": "run.mcap", "messages": f.mcap.messages} if f.mcap else None,
        resolved_scenario=scn.model_dump(mode="json"),
    )


def _draw(fig: Fig5Process, scn: Scenario, b: Built, cols: dict[str, np.ndarray], out: Path):
    """Hand the columns to the figure's process (``fig.finish`` waits for it)."""
    if not cols["t_s"].size:
        fig.close()
        return
    title = f"{scn.name}: k_x = {b.design.kx:.3g}, k_y = {b.design.ky:.3g}, seed {scn.seed}"
    fig.send({**cols, **events.fault_spans(b.faults)}, out / "fig5.png", title)


def run_scenario(
    scn: Scenario,
    out: Path | None,
    *,
    progress: bool = True,
    figure: bool = True,
    force: bool = False,
    keep_samples: bool = False,
    memory_log: bool = False,
    on_warning=None,
) -> RunResult:
    """Fly ``scn``; with ``out`` write run.mcap, summary.json and fig5.png there; without
    it and with ``memory_log``, keep the same run.mcap in memory (``RunResult.log_bytes``,
    ``tracker.log.memory``), writing no file.

    Everything that can be wrong with the input (the scenario, the output directory, an
    untrimmable start) is found before anything is written. ``on_warning(line)``: each
    design warning (violations, then ``marginal`` ones), called BEFORE the flight starts.
    SIGTERM and SIGHUP end it as Ctrl-C does (``tracker.flight.signals``); ``out`` is locked
    against another run while its files are written (``tracker.flight.outdir``). A fleet
    (``vehicles:``) is flown by ``tracker.flight.fleet_run.run_fleet`` (its summary a
    ``FleetSummary``)."""
    with interrupting() as trap:
        if scn.vehicles is not None:
            from tracker.flight.fleet_run import run_fleet

            return run_fleet(scn, out, progress=progress, force=force, keep_samples=keep_samples,
                             on_warning=on_warning)  # fmt: skip
        return _run(scn, out, trap, progress, figure, force, keep_samples, memory_log, on_warning)


def _run(
    scn, out, trap: Trap, progress, figure, force, keep_samples, memory_log, on_warning
) -> RunResult:
    wall0 = time.perf_counter()
    if out is not None:
        check_out_dir(out, force)
    b = build(scn)
    state_every, pose_every = log_every(scn, b.aircraft.ticks_per_step)
    events.say_design_warnings(b.design, on_warning)
    lock = prepare_out_dir(out, force) if out is not None else None
    try:
        f = _observers(scn, b, out, memory_log, state_every, pose_every)
        setup_s = time.perf_counter() - wall0
        fig = Fig5Process() if out is not None and figure else None  # warms up while we fly
        bar = Progress(scn.duration_s, progress)
        try:
            _fly(b, scn, f, bar)
        finally:
            trap.disarm()  # the flight is over: a signal now waits for the files
            bar.close()
            cols = f.rec.arrays()
            if fig is not None and f.fault is None and os.access(out, os.W_OK | os.X_OK):
                _draw(fig, scn, b, cols, out)  # drawn on another core while the flight is judged
            a = _judge(b, scn, f, cols)
        summary = _summary(scn, b, f, a, cols, wall0, setup_s)
        if out is not None:
            _write_outputs(summary, f, out, fig, lambda: _draw(fig, scn, b, cols, out))
            if f.unwritten and f.exit_code == EXIT_OK:  # e.g. a full disk: the record is missing
                f.exit_code = EXIT_FAILED
    finally:
        if lock is not None:
            lock.release()
    kept = cols if keep_samples else None
    data = f.mcap.data if isinstance(f.mcap, MemoryMcapLogger) else None  # memory_log
    return RunResult(f.status, f.exit_code, summary, out, kept, f.unwritten, f.fault, data)


def _observers(scn, b: Built, out, memory_log: bool, state_every: int, pose_every: int):
    """The flight's recorders and its log (a file in ``out``, in memory, or none), the log's
    set-up records written."""
    rates, block = scn.rates, b.aircraft.ticks_per_step
    f = _Flight(Recorder(round(scn.duration_s * rates.fc_hz) + 2), None, None)
    f.held = events.held_recorder(b.law)
    if b.bank_limit_rad is not None:
        f.bank = BankRecorder(rates.sim_hz, round(scn.duration_s * rates.sim_hz / block) + 2)
    if out is not None:
        f.mcap = McapLogger(out / "run.mcap", rates.sim_hz, state_every, pose_every, scn.altitude_m)
    elif memory_log:
        f.mcap = MemoryMcapLogger(rates.sim_hz, state_every, pose_every, scn.altitude_m)
    if f.mcap is not None:
        log_setup(f.mcap, scn, b)
    return f
