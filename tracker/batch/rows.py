"""Reading one row of ``results.sqlite`` as the reports see it: a metric as a finite float
(or None), the tracking verdict (or "none").

Rows may hold anything a run could leave: no metrics (a run that failed before flying), NaN
metrics (a run stopped before t_settle_s), missing keys. ``tracker.batch.report``,
``tracker.batch.sweep`` and ``tracker.batch.compare`` all read rows through these helpers.
"""

from __future__ import annotations

import math

from tracker.sim.fleet_metrics import COORDINATED, LOST, NOT_COORDINATED


def finite(x) -> float | None:
    """``x`` as a float when it is a finite number (not a bool), else None."""
    if isinstance(x, bool) or not isinstance(x, int | float):
        return None
    return float(x) if math.isfinite(x) else None


def metric(row: dict, name: str) -> float | None:
    """The row's metric ``name`` when it is a finite number, else None."""
    m = row.get("metrics")
    return finite(m.get(name)) if isinstance(m, dict) else None


def verdict(row: dict) -> str:
    """The row's tracking verdict ("none" when the run has none)."""
    v = row.get("tracking")
    if v is None and isinstance(row.get("metrics"), dict):
        v = row["metrics"].get("tracking")
    return v if isinstance(v, str) else "none"


FLEET_VERDICTS = (COORDINATED, NOT_COORDINATED, LOST)  # a fleet's row: its fleet verdict


def is_fleet(rows: list[dict]) -> bool:
    """Whether the rows are a fleet's (their metrics count the vehicles)."""
    return any(isinstance(r.get("metrics"), dict) and "vehicles" in r["metrics"] for r in rows)
