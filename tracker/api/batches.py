"""``tracker.batch`` and ``tracker.compare``: Monte-Carlo runs of a scenario, and the values of
one key (the laws, ``coordination.kind``, ...) on the same runs, into the same results.sqlite
as ``uavtrack-sim batch`` and ``compare`` (resumable: the same call flies only what is
missing)."""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tracker.api.scenarios import Overrides, ScenarioSource, existing_file
from tracker.api.summary import pandas_module
from tracker.batch.compare import run_compare
from tracker.batch.report import load_rows
from tracker.batch.runner import run_batch
from tracker.batch.variants import Variants, key_variants, law_variants, registered_laws
from tracker.errors import UserError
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
    """A compare folder: one batch per variant (``batch(name)``), the table (compare.json),
    the figure (compare.png) and the Rerun recording of run 0 of every variant (compare.rrd).
    ``key`` is the scenario key compared (``tracker.law`` for the laws), ``variants`` the
    variants' names (their folders), ``values`` the key's values."""

    out: Path
    key: str
    variants: tuple[str, ...]
    values: tuple
    table: dict
    figure: Path
    recording: Path

    @property
    def laws(self) -> tuple[str, ...]:
        """The laws compared (empty when the key is another)."""
        return self.variants if self.key == "tracker.law" else ()

    def batch(self, name: str) -> Batch:
        if name not in self.variants:
            raise KeyError(f"no variant {name!r} in this comparison; {', '.join(self.variants)}")
        return Batch(self.out / name, {})

    def to_pandas(self) -> pandas.DataFrame:
        """One row per (variant, run): ``variant`` (its name; ``law`` too for the laws), then
        the columns of ``Batch.to_pandas`` (the key among its parameters, with its value)."""
        pd = pandas_module()
        recs = []
        for name in self.variants:
            first = {"variant": name} | ({"law": name} if self.laws else {})
            recs += _frame_rows(load_rows(self.out / name), first)
        return pd.DataFrame(recs)


def _variants(laws, over) -> Variants:
    if laws is not None and over is not None:
        raise UserError("laws and over: compare the laws or another key's values, not both")
    if over is None:
        return law_variants(list(laws)) if laws is not None else law_variants(registered_laws())
    pairs = list(over.items()) if isinstance(over, Mapping) else [tuple(over)]
    if len(pairs) != 1:
        raise UserError("over: one key and its values, e.g. {'coordination.kind': ['none', ...]}")
    key, values = pairs[0]
    if isinstance(values, str) or not isinstance(values, Iterable):
        raise UserError(f"over: {key}'s values are a list, e.g. ['none', 'virtual_time']")
    return key_variants(key, list(values))


def compare(
    scn: ScenarioSource,
    *,
    out: str | Path,
    laws: Sequence[str] | None = None,
    over: Mapping[str, Sequence] | tuple[str, Sequence] | Variants | None = None,
    runs: int | None = None,
    jobs: int | None = None,
    seed: int | None = None,
    overrides: Overrides | None = None,
    progress: bool = False,
) -> Comparison:
    """Fly (or resume) every variant on the same runs of ``scn`` in ``out``
    (``out/<name>/results.sqlite``): the laws of ``laws`` (default: every registered one), or
    the values of one key, ``over={"coordination.kind": ["none", "virtual_time"]}``. Run i of
    every variant draws the same dispersions and noise seed. ``overrides`` apply after the
    variant (``tracker.law.speed_loop`` reaches every law's own parameter). UserError for an
    unknown law ("did you mean ...?"), a value that cannot name a folder, or a bad key."""
    variants = over if isinstance(over, Variants) else _variants(laws, over)
    where = Path(out)
    table, png, rrd = run_compare(
        _source(scn),
        where,
        variants,
        runs=runs,
        seed=seed,
        jobs=_jobs(jobs),
        overrides=_pairs(overrides),
        progress=progress,
    )
    values = tuple(v.value for v in variants.items)
    return Comparison(where, variants.key, tuple(variants.names), values, table, png, rrd)
