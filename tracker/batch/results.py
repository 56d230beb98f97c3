"""``results.sqlite``: one committed row per finished run of a batch (the resume point).

A row's ``failure`` says why a run did not complete: ``flight`` (an outcome of the flight:
diverged, crashed, trim failed; a resume never flies it again) or ``infrastructure`` (the
worker died, the log writer died, the scheduler was lost, Ctrl-C: a resume flies it again);
NULL for a completed run. ``wall_s`` is the run's wall time. A file without every column of
``COLUMNS`` is not a batch database of this version (nothing older was released: no migration).

``Results.read_only`` (``report``, ``compare``'s table) opens the file with sqlite's
``mode=ro`` and checks it is a batch database before reading anything: it never writes.
"""

from __future__ import annotations

import builtins
import json
import sqlite3
import time
from contextlib import contextmanager
from pathlib import Path

from tracker.errors import TrackerError, UserError

SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE IF NOT EXISTS runs (
    idx INTEGER PRIMARY KEY, status TEXT NOT NULL, reason TEXT, params TEXT, metrics TEXT,
    series TEXT, chi0_m REAL, k_radps REAL, log_path TEXT, wall_s REAL, finished_at REAL,
    tracking TEXT, failure TEXT
);
"""
COLUMNS = tuple(
    "idx status reason params metrics series chi0_m k_radps log_path wall_s finished_at "
    "tracking failure".split()
)  # of runs, in order
FLIGHT, INFRA = "flight", "infrastructure"
JSON_TYPES = {"params": dict, "metrics": dict, "series": list}
INFRA_ERRORS = ("LogWriterError",)  # besides OSError and MemoryError: the log writer died
INFRA_WORDS = ("LogWriterError", "MCAP writer", "log writer")  # anywhere in a flight's reason


class StorageError(TrackerError):
    """``results.sqlite`` could not be written (the disk is full, the file went read-only):
    the batch stops (exit 1); the rows committed before stay, and the same command resumes."""


def _check_schema(db: sqlite3.Connection, path: Path) -> set[str]:
    """The runs table's columns; UserError unless this is a batch database (or empty)."""
    try:
        tables = {n for (n,) in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.DatabaseError as exc:
        raise UserError(f"{path}: not a readable sqlite database ({exc})") from None
    if not tables:
        return set()
    if not {"meta", "runs"} <= tables:
        raise UserError(f"{path}: not a batch database (no meta and runs tables)")
    have = {r[1] for r in db.execute("PRAGMA table_info(runs)")}
    if missing := [c for c in COLUMNS if c not in have]:
        raise UserError(f"{path}: not a batch database (runs has no {', '.join(missing)})")
    return have


class Results:
    """``results.sqlite``: one committed row per finished run."""

    def __init__(self, path: Path, *, read_only: bool = False):
        self.path = Path(path)
        self.read_only = read_only
        try:
            if read_only:
                self.db = sqlite3.connect(f"{self.path.absolute().as_uri()}?mode=ro", uri=True)
            else:
                self.db = sqlite3.connect(self.path)
            self.columns = _check_schema(self.db, self.path)
            if not read_only:
                self.db.executescript(SCHEMA)
                self.db.commit()
                self.columns = set(COLUMNS)
        except sqlite3.Error as exc:
            raise UserError(f"{self.path}: cannot open ({exc})") from None

    @classmethod
    def open_read_only(cls, path: Path) -> Results:
        if not Path(path).is_file():
            raise UserError(f"{path}: no such batch database (run uavtrack-sim batch first)")
        r = cls(path, read_only=True)
        if not r.columns:
            raise UserError(f"{path}: not a batch database (no tables)")
        return r

    def meta(self) -> dict[str, str]:
        return dict(self.db.execute("SELECT key, value FROM meta")) if self.columns else {}

    def check_meta(self, meta: dict[str, str]) -> None:
        """UserError when the file was made by another scenario or seed; else store it."""
        stored = self.meta()
        for k, v in meta.items():
            if k in stored and stored[k] != v:
                raise UserError(
                    f"{self.path} was made with a different {k} ({stored[k]!r} != {v!r}): "
                    "use another --out directory"
                )
        if not self.read_only:
            with self._writing():
                self.db.executemany("INSERT OR REPLACE INTO meta VALUES (?, ?)", meta.items())
                self.db.commit()

    @contextmanager
    def _writing(self):
        """A failed write is a StorageError: one line, not sqlite's traceback."""
        try:
            yield
        except sqlite3.Error as exc:
            raise StorageError(
                f"{self.path}: the database could not be written ({exc}): "
                "free space or fix the folder, then the same command resumes the batch"
            ) from None

    def done(self) -> set[int]:
        """The runs a resume does not fly again: all but the infrastructure failures."""
        if not self.columns:
            return set()
        return {r["idx"] for r in self.rows() if r["failure"] != INFRA}

    def add(self, row: dict) -> None:
        failure = None if row["status"] == "completed" else row.get("failure", FLIGHT)
        values = dict(row, failure=failure, finished_at=time.time())
        for k in JSON_TYPES:
            values[k] = json.dumps(row.get(k))
        with self._writing():
            self.db.execute(
                f"INSERT OR REPLACE INTO runs ({', '.join(COLUMNS)}) "
                f"VALUES ({', '.join('?' * len(COLUMNS))})",
                tuple(values.get(c) for c in COLUMNS),
            )
            self.db.commit()

    def rows(self) -> list[dict]:
        """Every row, JSON decoded; UserError (one line naming the run) on a damaged one."""
        if not self.columns:
            return []
        try:
            cur = self.db.execute("SELECT * FROM runs ORDER BY idx")
            names = [d[0] for d in cur.description]
            return [self._decode(dict(zip(names, r, strict=True))) for r in cur]
        except sqlite3.Error as exc:
            raise UserError(f"{self.path}: cannot read the runs ({exc})") from None

    def _decode(self, d: dict) -> dict:
        if not isinstance(d["idx"], int) or not isinstance(d["status"], str):
            raise UserError(f"{self.path}: run {d['idx']!r}: no integer idx and text status")
        for k, kind in JSON_TYPES.items():
            try:
                d[k] = json.loads(d[k]) if d[k] else None
            except (TypeError, ValueError):
                raise UserError(f"{self.path}: run {d['idx']}: {k} is not valid JSON") from None
            if d[k] is not None and not isinstance(d[k], kind):
                raise UserError(f"{self.path}: run {d['idx']}: {k} is not a JSON {kind.__name__}")
        return d


def failure_kind(status: str, reason: str, fault: str | None = None) -> str | None:
    """None for a completed run; ``infrastructure`` when what stopped it was not the flight
    (interrupted; ``fault``: the flight's own word that its log writer or output folder
    failed, ``RunResult.fault``; the disk, memory), else ``flight``."""
    if status == "completed" and fault is None:
        return None
    if status == "interrupted" or fault is not None:
        return INFRA
    name = (reason or "").split(":", 1)[0].strip()
    cls = getattr(builtins, name, None)
    infra = isinstance(cls, type) and issubclass(cls, OSError | MemoryError)
    infra = infra or name in INFRA_ERRORS or any(w in (reason or "") for w in INFRA_WORDS)
    return INFRA if infra else FLIGHT
