"""results.sqlite and the two kinds of failure: a file in another format than this version's
is refused in one line, never migrated (nothing older was released); which reasons are the
flight's and which the infrastructure's, and a resume flies only the latter again."""

from __future__ import annotations

import json
import sqlite3

import pytest

from tracker.batch.results import FLIGHT, INFRA, Results, failure_kind
from tracker.errors import UserError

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


def test_a_file_of_another_format_is_refused_read_only_and_unchanged(old_db):
    before = (old_db.read_bytes(), old_db.stat().st_mtime_ns)
    with pytest.raises(UserError, match=r"not a batch database \(runs has no wall_s, failure\)"):
        Results.open_read_only(old_db)
    with pytest.raises(UserError, match="not a batch database"):
        Results(old_db)  # a batch opening it for writing: refused, not altered
    assert (old_db.read_bytes(), old_db.stat().st_mtime_ns) == before


def test_a_resume_flies_again_only_the_infrastructure_failures(tmp_path):
    db = Results(tmp_path / "results.sqlite")
    db.add({"idx": 0, "status": "completed", "params": {}, "wall_s": 1.0})
    db.add({"idx": 1, "status": "failed", "reason": "worker died", "failure": INFRA})
    db.add({"idx": 2, "status": "diverged", "reason": "diverged at t = 3 s"})
    assert [r["failure"] for r in db.rows()] == [None, INFRA, FLIGHT]
    assert db.done() == {0, 2}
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
