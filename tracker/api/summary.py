"""What summary.json holds, typed (``Summary``), and the optional pandas extra: the parts of a
``tracker.Flight`` that need neither its log nor the flight's modules."""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields
from typing import Any

from tracker.errors import TrackerError, UserError
from tracker.flight.summary import RunSummary
from tracker.sim.metrics import Metrics, Saturation

SUMMARY_FILE = "summary.json"


class MissingDependency(TrackerError, ImportError):
    """An optional extra is not installed (``to_pandas`` needs ``uavtrack-sim[pandas]``)."""


def pandas_module():
    """pandas, or MissingDependency saying how to install it."""
    try:
        import pandas
    except ImportError:
        raise MissingDependency(
            "to_pandas needs pandas, an optional extra: pip install 'uavtrack-sim[pandas]' "
            "(or pip install pandas); .topic() and .rows give the same data without it"
        ) from None
    return pandas


@dataclass(frozen=True)
class Summary:
    """How a flight ended and what it measured: summary.json, field for field, typed.

    ``metrics`` is the typed ``tracker.sim.metrics.Metrics`` (None when no control sample was
    taken); ``to_dict()`` is the JSON form (``Flight.metrics`` is its ``metrics`` mapping)."""

    scenario: str
    status: str  # completed | diverged | interrupted | error
    reason: str
    tracking: str | None  # converged | late | not_converged | lost (None: no control sample)
    tracking_reason: str
    path_tracking: str | None  # the path verdict: the cross-track error, whatever the timing
    path_tracking_reason: str
    saturations: tuple[Saturation, ...]
    seed: int
    sim_time_s: float
    wall_time_s: float
    setup_s: float  # airframe load, trim and log set-up
    metrics: Metrics | None
    law: dict  # {"name", "params"}
    gains: dict  # {"k_x", "k_y", "source"}
    bandwidths_hz: dict  # {"airspeed", "heading", "source"}
    design: dict  # tracker.laws.design.Design.as_dict()
    trim: dict | None
    log: dict | None  # {"file", "messages"}; file None: the log was held in memory
    resolved_scenario: dict = field(repr=False)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], where: str = SUMMARY_FILE) -> Summary:
        """From summary.json's mapping; UserError (one line) if it is not one of ours."""
        names = {f.name for f in fields(cls)}
        try:
            values = {k: d[k] for k in names}
            values["saturations"] = tuple(Saturation(**s) for s in d["saturations"])
            values["metrics"] = Metrics(**d["metrics"]) if d["metrics"] is not None else None
        except (KeyError, TypeError) as exc:
            raise UserError(
                f"{where}: not a uavtrack summary ({type(exc).__name__}: {exc})"
            ) from None
        return cls(**values)

    @classmethod
    def of(cls, s: RunSummary) -> Summary:
        """The summary of a flight just flown, exactly as summary.json gives it back."""
        return cls.from_dict(json.loads(json.dumps(s.to_dict(), default=float)), "summary")

    def to_dict(self) -> dict:
        """summary.json's JSON form."""
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d["saturations"] = [asdict(s) for s in self.saturations]
        d["metrics"] = self.metrics.as_dict() if self.metrics is not None else None
        return d
