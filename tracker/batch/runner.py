"""Monte-Carlo batches: runs in local worker processes (default) or on a Dask cluster, each
finished run committed as a row of ``DIR/results.sqlite``; the same command resumes.

Everything is validated before anything is created (``plan``), and one command at a time
holds the folder (``lock.py``). A run that raises, diverges or whose worker dies is a row with
its reason and the batch goes on; the row's ``failure`` keeps the flight's outcomes (diverged,
crashed, trim failed: final) apart from infrastructure failures (the worker, the log writer or
the scheduler lost, Ctrl-C: the resume flies them again). Each row carries the run's tracking
verdict (converged | not_converged | lost; NULL when the run has no samples) and a 1 Hz series
of its true position and path errors. Results depend only on (root seed, run index), never
on workers or engine.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from tqdm import tqdm

from tracker.batch.cluster import connect, quiet_logs, run_dask
from tracker.batch.lock import FolderLock
from tracker.batch.montecarlo import draw_params, overrides_for
from tracker.batch.pool import Pool
from tracker.batch.results import INFRA, Results, failure_kind
from tracker.errors import UserError
from tracker.flight.run import run_scenario
from tracker.outputs import check_out_dir, make_out_dir
from tracker.sim.build import build
from tracker.sim.dispersions import MAX_RUNS, MonteCarloSpec
from tracker.sim.kinds import aircraft_kind
from tracker.sim.path_error import path_errors
from tracker.sim.registry import law_entry
from tracker.sim.scenario import MAX_SEED, ScenarioError, load_scenario
from tracker.sim.verdict import VERDICTS

SERIES_HZ = 1.0  # decimation of the stored true position error series
MAX_JOBS_PER_CORE = 4  # each worker is a process of ~60 MB with JSBSim


def check_jobs(jobs: int | None) -> None:
    """``--jobs`` between 1 and MAX_JOBS_PER_CORE per core (more only thrash memory)."""
    most = MAX_JOBS_PER_CORE * (os.cpu_count() or 1)
    if jobs is not None and not 1 <= jobs <= most:
        raise UserError(f"--jobs: must be 1 to {most} ({MAX_JOBS_PER_CORE} per core), got {jobs}")


LOGS = ("none", "failed", "first", "all")


@dataclass(frozen=True)
class Job:
    index: int
    scenario: str | dict  # a file, or a resolved scenario (``tracker.batch`` of a Scenario)
    overrides: list  # the command's (``--set``, compare's law), before the dispersions'
    params: dict
    base: dict  # the resolved base scenario, which the dispersions' overrides start from
    work_dir: str  # where a run's scaled airframe or profile is written
    log_dir: str | None
    keep_log: str  # none | failed | all (``plan`` turns first into all for run 0, else failed)


def run_one(job: Job, features=None) -> dict:
    """Fly one run (in a worker). Never raises: failures come back as a status.
    ``features(scn, result)``, a module-level function (sent to the workers), adds its dict
    to the row's metrics (``design-map``'s limit-cycle evidence)."""
    t0 = time.perf_counter()
    row = {
        "idx": job.index,
        "params": job.params,
        "metrics": None,
        "tracking": None,
        "series": None,
        "chi0_m": None,
        "k_radps": None,
        "log_path": None,
    }
    fault = None  # what stopped a flight that was not the flight: the log writer, the folder
    try:
        if job.log_dir:  # the batch's own folder: failing to make it is infrastructure
            fault = "output folder"
            make_out_dir(Path(job.log_dir), "--out")
            fault = None
        ov = list(job.overrides) + overrides_for(job.params, job.base, Path(job.work_dir))
        scn = load_scenario(job.scenario, ov)
        out = Path(job.log_dir) if job.log_dir else None
        res = run_scenario(scn, out, progress=False, figure=False, force=True, keep_samples=True)
        _fill(row, job, scn, res, out)
        if features is not None and row["metrics"] is not None:
            row["metrics"].update(features(scn, res))
        fault = res.fault
    except Exception as exc:  # noqa: BLE001  (a failing run must not stop the batch)
        row.update(status="failed", reason=f"{type(exc).__name__}: {exc}".splitlines()[0])
    row["failure"] = failure_kind(row["status"], row["reason"], fault)
    row["wall_s"] = time.perf_counter() - t0
    return row


def _fill(row: dict, job: Job, scn, res, out: Path | None) -> None:
    """The row of a flown run, from its result; its log kept or removed."""
    s = res.summary
    m = s.metrics
    row.update(
        status=s.status, reason=s.reason, metrics=m.as_dict() if m else None, tracking=s.tracking
    )
    row["setup_s"] = s.setup_s
    cols = res.samples
    if cols is not None and cols["t_s"].size:
        row["series"] = _series(cols, max(1, round(scn.tracker.fc_hz / SERIES_HZ)), scn)
        pos = np.hypot(cols["x_e_true_m"], cols["y_e_true_m"])
        row["chi0_m"] = float(pos[0])
        if law_entry(s.law["name"]).prop2_bound:  # Proposition 2's bound: the paper's law's
            row["k_radps"] = min(s.gains["k_x"], s.gains["k_y"] * float(cols["v_r_mps"][0]))
    if out is not None:
        if job.keep_log == "all" or (job.keep_log == "failed" and s.status != "completed"):
            row["log_path"] = str(out / "run.mcap")
        else:
            shutil.rmtree(out, ignore_errors=True)


def _series(cols: dict, step: int, scn) -> list[list[float]]:
    """[t, true position error, true path error] every ``step`` control samples."""
    pos = np.hypot(cols["x_e_true_m"], cols["y_e_true_m"])[::step]
    x, y, t = cols["x_m"][::step], cols["y_m"][::step], cols["t_s"][::step]
    path = np.abs(path_errors(scn.mission(), t, x, y).cross_m)
    return [cols["t_s"][::step].tolist(), pos.tolist(), path.tolist()]


@dataclass(frozen=True)
class Plan:
    """A validated batch: nothing of it exists on disk yet."""

    out: Path
    jobs: list[Job]
    meta: dict[str, str]
    runs: int


def plan(
    scenario: Path, out: Path, runs: int | None, seed: int | None, logs: str, overrides: list
) -> Plan:
    """Validate everything and build the jobs, before anything is created: the scenario, its
    dispersions, --runs, --logs, --out and any results.sqlite already there."""
    if logs not in LOGS:
        raise UserError(f"--logs: must be one of {', '.join(LOGS)}, not {logs!r}")
    for d in (out, out / "logs", out / "work"):  # a run's folders are made below these
        check_out_dir(d, "--out")
    try:
        base = load_scenario(scenario, overrides)
        spec = base.montecarlo or MonteCarloSpec()
        n = spec.runs if runs is None else runs
        flag = "montecarlo.runs" if runs is None else "--runs"
        if not 1 <= n <= MAX_RUNS:
            raise ScenarioError(f"{flag}: must be 1 to {MAX_RUNS} runs per batch, got {n}")
        root = base.seed if seed is None else seed
        if not 0 <= root <= MAX_SEED:
            what = "seed" if seed is None else "--seed"
            raise ScenarioError(f"{what}: must be 0 to 2**53 ({MAX_SEED}), got {root}")
        raw = base.model_dump(mode="json")
        source = scenario if isinstance(scenario, dict) else str(scenario)  # a file, or a mapping
        jobs = []
        for i in range(n):
            params = draw_params(spec, raw, root, i)
            log_dir = None if logs == "none" else str(out / "logs" / f"run_{i:05d}")
            keep = logs if logs != "first" else "all" if i == 0 else "failed"
            work = str(out / "work" / f"run_{i:05d}")
            jobs.append(Job(i, source, list(overrides), params, raw, work, log_dir, keep))
        _check_jobs(scenario, jobs, raw)
    except (ScenarioError, ValueError) as exc:
        raise UserError(str(exc)) from None
    text = yaml.safe_dump(raw, sort_keys=True)  # the scenario with its overrides applied
    meta = {  # the content decides a resume, not how the scenario's path is spelled
        "scenario_sha256": hashlib.sha256(text.encode()).hexdigest(),
        "root_seed": str(root),
    }
    db = out / "results.sqlite"
    if db.exists():  # a resume: the file must be a batch of this scenario and seed
        if not db.is_file():
            raise UserError(f"{db}: is not a file")
        if db.stat().st_size:
            existing = Results.open_read_only(db)
            existing.check_meta(meta)
            existing.rows()  # every row readable
    return Plan(out, jobs, meta, n)


def _check_jobs(scenario: Path, jobs: list[Job], raw: dict) -> None:
    """The first run of each law loads (the dispersions' overrides are valid); on an aircraft
    kind whose build costs nothing and cannot fail to trim (``built_at_plan``: the kinematic
    aircraft), it also builds (a law the aircraft cannot fly is refused here, not in every
    run)."""
    firsts = {}
    for j in jobs:
        firsts.setdefault(j.params.get("law"), j)
    for j in firsts.values():  # nothing written: the unscaled airframe stands in
        ov = overrides_for(j.params, raw, Path(j.work_dir), write=False)
        scn = load_scenario(scenario, list(j.overrides) + ov)
        if aircraft_kind(scn.aircraft).built_at_plan:
            build(scn)


def run_batch(
    scenario: Path,
    out: Path,
    *,
    runs: int | None = None,
    seed: int | None = None,
    jobs: int = 1,
    scheduler: str | None = None,
    security=None,
    logs: str = "failed",
    overrides: list = (),
    progress: bool = True,
) -> dict:
    """Run (or resume) a batch; returns counts. Ctrl-C stops it: the same call resumes.
    Everything is validated (the scheduler reached) before anything is created."""
    p = plan(scenario, out, runs, seed, logs, list(overrides))
    if not scheduler:
        return execute(p, jobs=jobs, progress=progress)

    client = connect(scheduler, security)
    with quiet_logs():
        try:
            return execute(p, client=client, progress=progress)
        finally:
            client.close()


def execute(p: Plan, *, jobs: int = 1, client=None, progress: bool = True, run=run_one) -> dict:
    """Fly the runs of ``p`` that have no row yet (or only an infrastructure failure), the
    folder locked against any other batch. ``run(job) -> row``: ``run_one`` or a partial."""
    make_out_dir(p.out, "--out")
    with FolderLock(p.out):
        db = Results(p.out / "results.sqlite")
        db.check_meta(p.meta)
        done = db.done()
        todo = [j for j in p.jobs if j.index not in done]
        bar = None
        if progress:
            bar = tqdm(total=p.runs, initial=len(done), unit="run", dynamic_ncols=True)

        def record(row: dict) -> None:
            db.add(row)
            if bar is not None:
                bar.update(1)

        def died(job: Job, reason: str) -> None:
            record(
                {
                    "idx": job.index,
                    "params": job.params,
                    "status": "failed",
                    "reason": reason,
                    "failure": INFRA,
                }
            )

        try:
            if client is not None:
                run_dask(client, todo, run, record, died)
            elif todo:
                Pool(min(jobs, len(todo)), run).run(todo, record, died)
        finally:
            if bar is not None:
                bar.close()
        rows = db.rows()
    return {
        "runs": p.runs,
        "finished": len(rows),
        "ran_now": len(todo),
        "failed": sum(r["status"] != "completed" for r in rows),
        "infrastructure": sum(r["failure"] == INFRA for r in rows),
        "tracking": tracking_counts(rows),
    }


def tracking_counts(rows: list[dict]) -> dict[str, int]:
    """Runs per tracking verdict, every verdict listed; "none" for runs without one."""
    c = Counter(r.get("tracking") or "none" for r in rows)
    return {v: c.get(v, 0) for v in VERDICTS} | ({"none": c["none"]} if c["none"] else {})
