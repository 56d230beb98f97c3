"""Run one scenario end to end: build, fly, log to MCAP, summarise, plot.

Whatever ends the flight (completion, divergence, Ctrl-C, a crash) the MCAP is finalised up to
that moment and summary.json says how it ended. Exit status: 0 completed, 1 diverged or
crashed, 130 interrupted. A completed flight that lost the track still exits 0: the flight
itself went as asked, and its ``tracking`` verdict (summary.json, the CLI, /events) says how
well the law did; a batch or a script decides what a lost track means to it.

After the flight its samples are judged (``tracker.sim.metrics.analyse``: the tracking verdict and
the saturations held > 2 s) and the findings are written to /events at the sim time they
happened (so some come after later messages in the file; readers order by log time).
"""

from __future__ import annotations

import contextlib
import logging
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tracker.flight.events import log_analysis, log_setup, saturation_names
from tracker.flight.outdir import check_out_dir, prepare_out_dir
from tracker.flight.summary import RunSummary
from tracker.log.writer import LogWriterError, McapLogger
from tracker.messages import TrackerSample
from tracker.sim.build import Built, build
from tracker.sim.loop import Diverged, Observer
from tracker.sim.metrics import Analysis, BankRecorder, Recorder, analyse
from tracker.sim.scenario import Scenario, ScenarioError
from tracker.viz.fig5 import Fig5Process

log = logging.getLogger("uavtrack.run")
EXIT_OK, EXIT_FAILED, EXIT_INTERRUPTED = 0, 1, 130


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


class Progress(Observer):
    """A progress bar over simulated time (tqdm on stderr), updated every control sample. It
    never ends a flight: a stderr that cannot be written (closed, a full disk, a reader gone)
    turns the bar off and the flight goes on."""

    def __init__(self, duration_s: float, enabled: bool):
        self._bar = None
        self._shown = 0
        if enabled:
            from tqdm import tqdm

            self._bar = self._guard(
                lambda: tqdm(
                    total=round(duration_s),
                    unit="sim s",
                    mininterval=0.5,
                    dynamic_ncols=True,
                    leave=False,
                )
            )

    def _guard(self, call):
        """``call()``; if the stream fails, the bar is dropped (None) and stays off."""
        try:
            return call()
        except (OSError, ValueError, AttributeError):  # closed, full, or no stderr at all
            _quiet_close(self._bar)
            self._bar = None
            return None

    def on_control(self, s: TrackerSample, state, nav=None) -> None:
        if self._bar is not None and int(s.t_s) > self._shown:
            step, self._shown = int(s.t_s) - self._shown, int(s.t_s)
            self._guard(lambda: self._bar.update(step))

    def close(self) -> None:
        if self._bar is not None:
            self._guard(self._bar.close)
            self._bar = None


def _quiet_close(bar) -> None:
    """Drop a tqdm bar whose stream failed without writing to it again."""
    if bar is None:
        return
    bar.disable = True  # close() of a disabled bar writes nothing
    with contextlib.suppress(OSError, ValueError, AttributeError):
        bar.close()


def _log_every(scn: Scenario, b: Built) -> tuple[int, int]:
    """Sim ticks between /aircraft/state samples and between /aircraft/pose samples: both
    whole aircraft steps (the state exists only there)."""
    rates, block = scn.rates, b.aircraft.ticks_per_step
    state_every = round(rates.sim_hz / (scn.log.state_hz or rates.sim_hz / block))
    pose_every = round(rates.sim_hz / scn.log.pose_hz)
    if state_every % block or pose_every % block:
        raise ScenarioError(
            f"log: state_hz and pose_hz must divide the aircraft's step rate "
            f"({rates.sim_hz / block:g} Hz)"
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
            self.unwritten.append(f"run.mcap after t = {t_s:.2f} s (cut there, not finalised)")
        if self.status == "completed":  # an interruption or a divergence keeps its status
            self.fail("error", EXIT_FAILED, f"{exc} (t = {t_s:.2f} s)", t_s)


def _fly(b: Built, scn: Scenario, f: _Flight, bar: Progress) -> None:
    """Fly to the end, or until a divergence, Ctrl-C or a crash: each is recorded on ``f``
    (and on /events at the last control sample), never raised."""
    observers = [f.rec, bar] + [o for o in (f.bank, f.mcap) if o is not None]
    try:
        b.fly(scn.n_ticks, observers)
    except LogWriterError as exc:  # not a crash of the flight: no traceback
        f.log_lost(exc, f.rec.last.t_s if f.rec.last else 0.0)
    except Diverged as exc:
        f.fail("diverged", EXIT_FAILED, str(exc), exc.t_s)
    except KeyboardInterrupt:
        last = f.rec.last.t_s if f.rec.last else None
        f.fail("interrupted", EXIT_INTERRUPTED, "interrupted (Ctrl-C)", last)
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
            converge_radius_m=scn.metrics.converge_radius_m,
            lost_radius_m=scn.metrics.lost_radius_m,
            bank=f.bank.arrays() if f.bank else None,
            bank_limit_rad=b.bank_limit_rad,
        )
        if f.mcap:
            log_analysis(f.mcap, a, float(cols["t_s"][-1]), saturation_names(b))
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
    if f.fault == "output folder" or not os.access(out, os.W_OK | os.X_OK):
        fig.close()
        f.unwritten.append("fig5.png")
    else:
        try:
            draw()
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
    if not cols["t_s"].size:
        fig.close()
        return
    title = f"{scn.name}: k_x = {b.design.kx:.3g}, k_y = {b.design.ky:.3g}, seed {scn.seed}"
    fig.draw(cols, out / "fig5.png", title)  # RuntimeError if it was not drawn


def run_scenario(
    scn: Scenario,
    out: Path | None,
    *,
    progress: bool = True,
    figure: bool = True,
    force: bool = False,
    keep_samples: bool = False,
) -> RunResult:
    """Fly ``scn``; with ``out`` write run.mcap, summary.json and fig5.png there.

    Everything that can be wrong with the input (the scenario, the output directory, an
    untrimmable start) is found before anything is written. A fleet (``vehicles:``) is
    flown by ``tracker.flight.fleet_run.run_fleet`` (its summary a ``FleetSummary``)."""
    if scn.vehicles is not None:
        from tracker.flight.fleet_run import run_fleet

        return run_fleet(scn, out, progress=progress, force=force, keep_samples=keep_samples)
    wall0 = time.perf_counter()
    if out is not None:
        check_out_dir(out, force)
    b = build(scn)
    state_every, pose_every = _log_every(scn, b)
    if out is not None:
        prepare_out_dir(out, force)
    rates, block = scn.rates, b.aircraft.ticks_per_step
    f = _Flight(Recorder(round(scn.duration_s * rates.fc_hz) + 2), None, None)
    if b.bank_limit_rad is not None:
        f.bank = BankRecorder(rates.sim_hz, round(scn.duration_s * rates.sim_hz / block) + 2)
    if out is not None:
        f.mcap = McapLogger(out / "run.mcap", rates.sim_hz, state_every, pose_every, scn.altitude_m)
        log_setup(f.mcap, scn, b)
    setup_s = time.perf_counter() - wall0
    fig = Fig5Process() if out is not None and figure else None  # warms up while we fly
    bar = Progress(scn.duration_s, progress)
    try:
        _fly(b, scn, f, bar)
    finally:
        bar.close()
        cols = f.rec.arrays()
        a = _judge(b, scn, f, cols)
    summary = _summary(scn, b, f, a, cols, wall0, setup_s)
    if out is not None:
        _write_outputs(summary, f, out, fig, lambda: _draw(fig, scn, b, cols, out))
        if f.unwritten and f.exit_code == EXIT_OK:  # e.g. a full disk: the record is missing
            f.exit_code = EXIT_FAILED
    kept = cols if keep_samples else None
    return RunResult(f.status, f.exit_code, summary, out, kept, f.unwritten, f.fault)
