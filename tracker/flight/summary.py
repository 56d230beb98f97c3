"""``summary.json``: how a flight ended and what it measured, as one typed record."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path

from tracker.outputs import write_json_whole
from tracker.sim.metrics import Analysis, Metrics


@dataclass(frozen=True)
class RunSummary:
    """Everything ``summary.json`` holds; ``to_dict`` is its JSON form, field for field."""

    scenario: str
    status: str  # completed | diverged | interrupted | error
    reason: str
    seed: int
    sim_time_s: float
    wall_time_s: float
    setup_s: float  # airframe load, trim and log set-up
    analysis: Analysis | None  # None: no control sample was taken
    law: dict  # {"name", "params"}
    gains: dict  # {"k_x", "k_y", "source"}
    bandwidths_hz: dict  # {"airspeed", "heading", "source"}
    design: dict  # tracker.laws.design.Design.as_dict()
    trim: dict | None
    log: dict | None  # {"file", "messages"}
    resolved_scenario: dict = field(repr=False)

    @property
    def metrics(self) -> Metrics | None:
        return self.analysis.metrics if self.analysis else None

    @property
    def tracking(self) -> str | None:
        return self.analysis.tracking.verdict if self.analysis else None

    @property
    def tracking_reason(self) -> str:
        return self.analysis.tracking.reason if self.analysis else "no control sample"

    @property
    def path_tracking_reason(self) -> str:
        """The path verdict's reason (tracker.sim.verdict): the path error, whatever the timing."""
        a = self.analysis
        return a.path.reason if a and a.path else "no control sample"

    def to_dict(self) -> dict:
        a = self.analysis
        d = {
            "scenario": self.scenario,
            "status": self.status,
            "reason": self.reason,
            "tracking": self.tracking,
            "tracking_reason": self.tracking_reason,
            "path_tracking": a.metrics.path_tracking if a else None,
            "path_tracking_reason": self.path_tracking_reason,
            "saturations": [asdict(x) for x in a.saturations] if a else [],
            "seed": self.seed,
            "sim_time_s": self.sim_time_s,
            "wall_time_s": self.wall_time_s,
            "setup_s": self.setup_s,
            "metrics": a.metrics.as_dict() if a else None,
            "marks": [asdict(x) for x in a.marks] if a else [],
        }
        for name in ("law", "gains", "bandwidths_hz", "design", "trim", "log"):
            d[name] = getattr(self, name)
        d["resolved_scenario"] = self.resolved_scenario
        return d

    def write(self, path: Path) -> None:
        """Whole or not at all: written to a temporary name beside ``path``, then renamed (a
        full disk leaves no empty or half summary.json)."""
        write_json_whole(path, self.to_dict())
