"""results.sqlite across versions and the two kinds of failure:
a file from before ``wall_s`` and ``failure`` reads read-only unchanged and migrates when a
batch opens it, its old "worker process died" rows becoming infrastructure failures that a
resume flies again; which reasons are the flight's and which the infrastructure's."""

from __future__ import annotations

import json
import sqlite3

import pytest

from tracker.batch.results import FLIGHT, INFRA, Results, failure_kind

OLD = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE runs (
    idx INTEGER PRIMARY KEY, status TEXT NOT NULL, reason TEXT, params TEXT, metrics TEXT,
    series TEXT, chi0_m REAL, k_radps REAL, log_path TEXT, duration_s REAL, finished_at REAL,
    tracking TEXT
);
"""


@pytest.fixture
def old_db(tmp_path):
    path = tmp_path / "results.sqlite"
    c = sqlite3.connect(path)
    c.executescript(OLD)
    m = json.dumps({"rms_pos_err_m": 1.0})
    for idx, status, reason in (
        (0, "completed", ""),
        (1, "failed", "worker process died"),
        (2, "diverged", "diverged at t = 3.00 s: stall"),
        (3, "failed", "dask: KilledWorker: run-3"),
    ):
        c.execute(
            "INSERT INTO runs VALUES (?, ?, ?, '{}', ?, NULL, NULL, NULL, NULL, 2.5, 0.0, NULL)",
            (idx, status, reason, m),
        )
    c.commit()
    c.close()
    return path


def test_an_old_file_reads_read_only_without_a_change(old_db):
    before = (old_db.read_bytes(), old_db.stat().st_mtime_ns)
    rows = Results.open_read_only(old_db).rows()
    assert [r["wall_s"] for r in rows] == [2.5] * 4 and "duration_s" not in rows[0]
    assert [r["failure"] for r in rows] == [None, INFRA, FLIGHT, INFRA]
    assert (old_db.read_bytes(), old_db.stat().st_mtime_ns) == before


def test_a_batch_migrates_an_old_file_and_its_resume_retries_the_infrastructure_rows(old_db):
    db = Results(old_db)
    cols = [r[1] for r in db.db.execute("PRAGMA table_info(runs)")]
    assert "wall_s" in cols and "duration_s" not in cols and "failure" in cols
    assert db.done() == {0, 2}  # the diverged run is final, the two dead workers are not
    db.add({"idx": 1, "status": "completed", "params": {}, "wall_s": 1.0})
    assert db.done() == {0, 1, 2}


@pytest.mark.parametrize(
    "status, reason, kind",
    [
        ("completed", "", None),
        ("diverged", "diverged at t = 0.05 s: |x_e| over 1 km", FLIGHT),
        ("error", "RuntimeError: JSBSim failed", FLIGHT),
        ("failed", "UserError: cannot trim at 25 m/s", FLIGHT),
        ("failed", "ScenarioError: initial.tracking_error.x_e_m: too large", FLIGHT),
        ("failed", "LogWriterError: the MCAP writer for x failed (exit status -9)", INFRA),
        ("error", "LogWriterError: the MCAP writer for x failed", INFRA),
        ("error", "the MCAP writer died: summary written", INFRA),
        ("failed", "PermissionError: [Errno 13] Permission denied: 'x'", INFRA),
        ("failed", "OSError: [Errno 28] No space left on device", INFRA),
        ("failed", "MemoryError: ", INFRA),
        ("interrupted", "interrupted (Ctrl-C)", INFRA),
    ],
)
def test_which_failures_a_resume_flies_again(status, reason, kind):
    assert failure_kind(status, reason) == kind


@pytest.mark.parametrize(
    "status, fault",
    [("error", "log writer"), ("error", "output folder"), ("completed", "output folder")],
)
def test_a_fault_the_flight_names_is_infrastructure_whatever_its_reason(status, fault):
    """``RunResult.fault`` (the writer died, the folder went) decides, not the reason's words:
    a folder removed under a run says nothing of a writer."""
    assert failure_kind(status, "the output folder x was removed (t = 3.00 s)", fault) == INFRA
    assert failure_kind(status, "the output folder x was removed (t = 3.00 s)") != INFRA
