"""``tracker.fly`` and ``tracker.read_log``: one flight, and everything it recorded.

A ``Flight`` is the typed summary (what summary.json holds) and every topic of its MCAP log
as numpy columns. ``fly(scn)`` without ``out`` writes no file: the flight records the same
run.mcap into memory (``tracker.log.memory``) and reads it back with the reader every log goes
through (``tracker.log.runlog.read_log``, also ``uavtrack-sim replay``'s), so
``fly(scn).topic(T)`` and ``read_log(fly(scn, out=D)).topic(T)`` are equal for every topic by
construction, not by a second code path kept in step with the first.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

from tracker.api.scenarios import Overrides, ScenarioSource, load_scenario
from tracker.api.summary import SUMMARY_FILE, Summary, pandas_module
from tracker.errors import FlightError, UserError, did_you_mean
from tracker.flight.run import RunResult, run_scenario
from tracker.log.runlog import RunLog
from tracker.log.runlog import read_log as _read_mcap
from tracker.sim.scenario import ScenarioError

if TYPE_CHECKING:
    import pandas

LOG_FILE = "run.mcap"
T = TypeVar("T")


class Flight:
    """One flight: its ``summary`` and every topic of its log.

    ``topic(T)`` gives every field of topic ``T`` as numpy arrays, ``t_s`` (sim seconds)
    first; ``to_pandas(T)`` the same as a DataFrame. The arrays are read-only views. The log
    is read when a topic, the events or the topics' names are first asked for (``log`` may be
    a ``RunLog`` or a function giving one): a flight whose caller wants only its summary, as
    the CLI does, never reads its log back."""

    def __init__(
        self,
        summary: Summary | None,
        log: RunLog | Callable[[], RunLog | None] | None,
        out: Path | None = None,
        unwritten: tuple[str, ...] = (),
        fault: str | None = None,
    ):
        self.summary = summary
        self.out = out  # the run's folder (None: flown in memory)
        self.unwritten = unwritten  # what the flight could not write, one phrase each
        self.fault = fault  # "log writer" | "output folder": the machinery failed, not the flight
        self._read = log if callable(log) else None
        self._cache = None if callable(log) else _frozen(log)

    @property
    def _log(self) -> RunLog | None:
        if self._read is not None:
            self._cache, self._read = _frozen(self._read()), None
        return self._cache

    def __repr__(self) -> str:
        s = self.summary
        where = f", out={str(self.out)!r}" if self.out else ""
        if s is None:
            return f"Flight(no summary{where})"
        return f"Flight({s.scenario!r}, status={s.status!r}, tracking={s.tracking!r}{where})"

    def _summary(self) -> Summary:
        if self.summary is None:
            raise UserError(f"{self.out}: no {SUMMARY_FILE} beside the log (a run cut short?)")
        return self.summary

    @property
    def status(self) -> str:
        """Completed | diverged | interrupted | error."""
        return self._summary().status

    @property
    def tracking(self) -> str | None:
        """Converged | not_converged | lost (None: no control sample was taken)."""
        return self._summary().tracking

    @property
    def metrics(self) -> dict[str, Any]:
        """The same keys and values as summary.json's ``metrics`` (empty: no sample)."""
        m = self._summary().metrics
        return m.as_dict() if m is not None else {}

    @property
    def topics(self) -> tuple[str, ...]:
        """The topic names, as in run.mcap (its channels' order)."""
        return tuple(self._log.topics) if self._log else ()

    def topic(self, name: str) -> dict[str, np.ndarray]:
        """Every field of topic ``name`` as numpy arrays, ``t_s`` first; KeyError naming the
        topics when there is none of that name."""
        if self._log is None or name not in self._log.topics:
            near = did_you_mean(name, self.topics)
            raise KeyError(f"no topic {name!r}{near}; topics: {', '.join(self.topics) or 'none'}")
        return dict(self._log.topics[name])

    def to_pandas(self, name: str) -> pandas.DataFrame:
        """Topic ``name`` as a pandas DataFrame (pandas: the optional extra ``[pandas]``)."""
        pd = pandas_module()
        return pd.DataFrame(self.topic(name))

    @property
    def events(self) -> list[tuple[float, str, str]]:
        """(t_s, level, text) of every /events message, in the order written."""
        return list(self._log.events) if self._log else []

    @property
    def skipped(self) -> list[str]:
        """What of a damaged log could not be read, one phrase each (empty: all of it)."""
        return list(self._log.skipped) if self._log else []


def _frozen(log: RunLog | None) -> RunLog | None:
    """``log`` with every column read-only (the Flight's arrays are views of it)."""
    for cols in log.topics.values() if log else ():
        for a in cols.values():
            a.flags.writeable = False
    return log


class DesignWarning(UserWarning):
    """A design rule the scenario violates, or a margin under two gust sigmas, said before
    the flight (``tracker.fly``)."""


def _warn(line: str) -> None:
    warnings.warn(line, DesignWarning, stacklevel=4)


def fly(
    scn: ScenarioSource,
    *,
    seed: int | None = None,
    out: str | Path | None = None,
    progress: bool = False,
    force: bool = False,
    figure: bool = True,
    overrides: Overrides | None = None,
    on_warning: Callable[[str], None] | None = None,
) -> Flight:
    """Fly ``scn`` (a ``Scenario``, a file or a mapping; ``overrides`` and ``seed`` applied
    first). Without ``out`` nothing is written: the log is held in memory. With ``out`` the
    same three files as ``uavtrack-sim run`` (run.mcap, summary.json, fig5.png; ``force``
    replaces a previous run's files there). ``progress``: a bar on stderr. The design's
    warnings (a violated rule, a margin under two gust sigmas) are said BEFORE the flight:
    ``on_warning(line)`` for each, or a Python ``DesignWarning`` when it is None.

    Raises ``ScenarioError``/``UserError`` for bad input (nothing flown), ``FlightError``
    (its ``flight`` holds what was recorded) when the flight diverged, crashed, was
    interrupted or its files were not all written. A completed flight that lost its track
    returns normally: ``flight.tracking`` says so. A fleet (``vehicles:``) gives a
    ``tracker.api.fleet.FleetFlight`` (``flight.vehicles["uav1"].topic(...)``)."""
    pairs = list(overrides.items() if isinstance(overrides, Mapping) else overrides or ())
    if seed is not None:
        pairs.append(("seed", seed))
    scenario = load_scenario(scn, pairs)
    where = Path(out) if out is not None else None
    if where is not None and not str(out).strip():
        raise UserError("out: an empty path (give a folder, or None to fly in memory)")
    if scenario.vehicles is not None:  # a fleet: a FleetFlight (tracker.api.fleet)
        from tracker.api.fleet import fly_fleet

        return fly_fleet(scenario, where, progress, force, on_warning or _warn)
    try:
        res = run_scenario(
            scenario,
            where,
            progress=progress,
            figure=figure,
            force=force,
            memory_log=where is None,
            on_warning=on_warning or _warn,
        )
    except ScenarioError:
        raise
    except ValueError as exc:  # e.g. an untrimmable initial condition
        raise UserError(str(exc)) from None
    flight = _flight_of(res)
    if res.status != "completed" or res.unwritten:
        lost = f"; not written: {', '.join(res.unwritten)}" if res.unwritten else ""
        why = res.summary.reason or f"the flight {res.status}"
        status = res.status if res.status != "completed" else "error"
        raise FlightError(f"{why}{lost}", flight, status, res.exit_code or None)
    return flight


def _flight_of(res: RunResult) -> Flight:
    """The Flight of a run's result: its summary as summary.json gives it back, its log read
    by the one reader (from the file, or from the bytes held in memory) when first asked for."""
    source = res.log_bytes if res.out_dir is None else res.out_dir / LOG_FILE

    def log() -> RunLog | None:
        if source is None:
            return None
        try:
            return _read_mcap(source)
        except UserError:  # nothing readable (the writer died at once): the summary still is
            return None

    summary = Summary.of(res.summary)
    if res.out_dir is None and summary.log is not None:  # no file: the log was held in memory
        summary.log["file"] = None
    later = read_later(source, log) if isinstance(source, Path) else log
    return Flight(summary, later, res.out_dir, tuple(res.unwritten), res.fault)


def read_later(path: Path, read: Callable[[], T]) -> Callable[[], T]:
    """``read``, deferred to when it is called, refusing (UserError) a file at ``path`` that
    was replaced or changed since now: a flight's log read at the first look is the log that
    flight wrote, or nothing (another run in the same folder with ``force``)."""
    seen = _fingerprint(path)

    def later() -> T:
        if _fingerprint(path) != seen:
            raise UserError(
                f"{path}: replaced or changed since this flight wrote it (another run in that "
                "folder?); tracker.read_log reads what is there now"
            )
        return read()

    return later


def _fingerprint(path: Path) -> tuple[int, int, int] | None:
    """(inode, size, mtime) of the file at ``path``, None if there is none."""
    try:
        st = path.stat()
    except OSError:
        return None
    return st.st_ino, st.st_size, st.st_mtime_ns


def read_log(path: str | Path) -> Flight:
    """The Flight recorded in ``path`` (a run folder, or its run.mcap): every topic of
    run.mcap and summary.json beside it (``Flight.summary`` is None without one). A damaged
    log gives what can be read (``Flight.skipped``); UserError if it is not a uavtrack log."""
    path = Path(path)
    mcap = path / LOG_FILE if path.is_dir() else path
    if not mcap.exists():
        raise UserError(f"{path}: no {LOG_FILE} there (a folder of `uavtrack-sim run`?)")
    summary = None
    sj = mcap.parent / SUMMARY_FILE
    if sj.is_file():
        try:
            d = json.loads(sj.read_text())
        except (OSError, ValueError) as exc:
            raise UserError(f"{sj}: not readable JSON ({exc})") from None
        if "vehicles" in d:  # a fleet's folder: a FleetFlight (tracker.api.fleet)
            from tracker.api.fleet import read_fleet

            return read_fleet(mcap.parent, d)
        summary = Summary.from_dict(d, str(sj))
    log = _read_mcap(mcap)
    return Flight(summary, log, mcap.parent)
