"""``tracker.batch`` and ``tracker.compare``: Monte-Carlo runs of a scenario, and several laws
on the same runs, into the same results.sqlite as ``uavtrack-sim batch`` and ``compare``
(resumable: the same call flies only what is missing)."""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tracker.api.scenarios import Overrides, ScenarioSource, existing_file
from tracker.api.summary import pandas_module
from tracker.batch.compare import check_laws, registered_laws, run_compare
from tracker.batch.report import load_rows
from tracker.batch.runner import run_batch
from tracker.sim.scenario import Scenario

if TYPE_CHECKING:
    import pandas

ROW_COLUMNS = ("idx", "status", "reason", "tracking", "failure", "wall_s", "log_path")


def _source(scn: ScenarioSource) -> Path | Mapping:
    """What the batch planner loads: a file as it is (its overrides apply on top, as the
    CLI's), a Scenario as its resolved mapping (the batch's resume key is the same either way:
    the resolved scenario's hash)."""
    if isinstance(scn, Scenario):
        return scn.model_dump(mode="json")
    return scn if isinstance(scn, Mapping) else existing_file(scn)


def _pairs(overrides: Overrides | None) -> list[tuple[str, object]]:
    return list(overrides.items() if isinstance(overrides, Mapping) else overrides or ())


def _jobs(jobs: int | None) -> int:
    from tracker.batch.runner import check_jobs

    check_jobs(jobs)
    return jobs or os.cpu_count() or 1


def _frame_rows(rows: Iterable[dict], first: dict | None = None) -> list[dict]:
    """One flat record per run: ``first`` (e.g. the law), the row's columns, its dispersed
    parameters (by name; ``seed`` is the run's noise seed) and its metrics."""
    out = []
    for r in rows:
        rec: dict[str, Any] = dict(first or {})
        rec.update({c: r.get(c) for c in ROW_COLUMNS})
        for k, v in (r.get("params") or {}).items():
            if k != "grid":  # which parameters are swept: the same for every row
                rec.setdefault(k, v)
        for k, v in (r.get("metrics") or {}).items():
            rec.setdefault(k, v)
        out.append(rec)
    return out


@dataclass(frozen=True)
class Batch:
    """A batch folder: ``rows`` are results.sqlite's (read when asked: a resumed batch reads
    its latest), ``counts`` what the last call flew."""

    out: Path
    counts: dict

    @property
    def rows(self) -> list[dict]:
        """Every run's row of results.sqlite, in run order (params, metrics, series decoded)."""
        return load_rows(self.out)

    def to_pandas(self) -> pandas.DataFrame:
        """One row per run of results.sqlite: idx, status, reason, tracking (the verdict),
        failure, wall_s, log_path, then its dispersed parameters and its metrics."""
        pd = pandas_module()
        return pd.DataFrame(_frame_rows(self.rows))


def batch(
    scn: ScenarioSource,
    *,
    out: str | Path,
    runs: int | None = None,
    jobs: int | None = None,
    seed: int | None = None,
    logs: str = "failed",
    overrides: Overrides | None = None,
    progress: bool = False,
    scheduler: str | None = None,
    security=None,
) -> Batch:
    """Fly (or resume) a Monte-Carlo batch of ``scn`` in ``out`` (results.sqlite, one row per
    run): ``runs`` (default: the scenario's ``montecarlo.runs``), ``jobs`` worker processes
    (default: the cores), ``seed`` the root seed (default: the scenario's), ``logs`` which runs
    keep their run.mcap (none | failed | first | all), ``overrides`` applied to a scenario
    file as ``--set`` is. The same call again flies only the runs still missing.
    UserError for bad input (nothing created); KeyboardInterrupt stops it (resumable)."""
    where = Path(out)
    counts = run_batch(
        _source(scn),
        where,
        runs=runs,
        seed=seed,
        jobs=_jobs(jobs) if scheduler is None else 1,
        scheduler=scheduler,
        security=security,
        logs=logs,
        overrides=_pairs(overrides),
        progress=progress,
    )
    return Batch(where, counts)


@dataclass(frozen=True)
class Comparison:
    """A compare folder: one batch per law (``batch(law)``), the table (compare.json), the
    figure (compare.png) and the Rerun recording of run 0 of every law (compare.rrd)."""

    out: Path
    laws: tuple[str, ...]
    table: dict
    figure: Path
    recording: Path

    def batch(self, law: str) -> Batch:
        if law not in self.laws:
            raise KeyError(f"no law {law!r} in this comparison; laws: {', '.join(self.laws)}")
        return Batch(self.out / law, {})

    def to_pandas(self) -> pandas.DataFrame:
        """One row per (law, run): law, then the columns of ``Batch.to_pandas``."""
        pd = pandas_module()
        recs = [
            r for law in self.laws for r in _frame_rows(load_rows(self.out / law), {"law": law})
        ]
        return pd.DataFrame(recs)


def compare(
    scn: ScenarioSource,
    *,
    out: str | Path,
    laws: Sequence[str] | None = None,
    runs: int | None = None,
    jobs: int | None = None,
    seed: int | None = None,
    overrides: Overrides | None = None,
    progress: bool = False,
) -> Comparison:
    """Fly (or resume) every law of ``laws`` (default: every registered one) on the same runs
    of ``scn`` in ``out`` (``out/<law>/results.sqlite``): run i of every law draws the same
    dispersions and noise seed. ``overrides`` apply after the law (``tracker.law.speed_loop``
    reaches every law's own parameter). UserError for an unknown law ("did you mean ...?")."""
    names = check_laws(list(laws)) if laws is not None else registered_laws()
    where = Path(out)
    table, png, rrd = run_compare(
        _source(scn),
        where,
        names,
        runs=runs,
        seed=seed,
        jobs=_jobs(jobs),
        overrides=_pairs(overrides),
        progress=progress,
    )
    return Comparison(where, tuple(names), table, png, rrd)
