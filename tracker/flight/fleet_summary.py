"""A fleet's ``summary.json``: how the fleet flight ended, the fleet metrics and, per vehicle,
what a single flight's summary says (``tracker.flight.summary``)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path

from tracker.outputs import write_json_whole
from tracker.sim.fleet_metrics import FleetMetrics


@dataclass(frozen=True)
class VehicleSummary:
    id: str
    status: str  # completed | diverged | error (its own flight)
    reason: str
    seed: int
    analysis: object | None  # tracker.sim.metrics.Analysis
    law: dict
    gains: dict
    design: dict
    arrival_s: float | None

    @property
    def metrics(self):
        return self.analysis.metrics if self.analysis else None

    @property
    def tracking(self) -> str | None:
        return self.analysis.tracking.verdict if self.analysis else None

    def to_dict(self) -> dict:
        a = self.analysis
        return {
            "id": self.id,
            "status": self.status,
            "reason": self.reason,
            "seed": self.seed,
            "arrival_s": self.arrival_s,
            "tracking": self.tracking,
            "tracking_reason": a.tracking.reason if a else "no control sample",
            "saturations": [asdict(x) for x in a.saturations] if a else [],
            "metrics": a.metrics.as_dict() if a else None,
            "law": self.law,
            "gains": self.gains,
            "design": self.design,
        }


@dataclass(frozen=True)
class FleetSummary:
    scenario: str
    status: str  # completed | diverged (a vehicle ended early) | interrupted | error
    reason: str
    seed: int
    sim_time_s: float
    wall_time_s: float
    setup_s: float
    coordination: dict  # the scenario's coordination section
    fleet: FleetMetrics | None
    vehicles: list[VehicleSummary]
    log: dict | None
    resolved_scenario: dict = field(repr=False)

    @property
    def tracking(self) -> str | None:  # the fleet's verdict, where a flight has its tracking
        return self.fleet.verdict if self.fleet else None

    @property
    def tracking_reason(self) -> str:
        return self.fleet.reason if self.fleet else "no control sample"

    @property
    def metrics(self) -> FleetRow | None:
        """The fleet's metrics with every vehicle's worst, as one flat row (a batch's row)."""
        return FleetRow(self) if self.fleet else None

    @property
    def law(self) -> dict:  # a batch labels a run by its law: the first vehicle's
        return self.vehicles[0].law if self.vehicles else {"name": "", "params": {}}

    @property
    def gains(self) -> dict:
        return self.vehicles[0].gains if self.vehicles else {}

    def vehicle(self, vid: str) -> VehicleSummary:
        return next(v for v in self.vehicles if v.id == vid)

    def to_dict(self) -> dict:
        return {
            "scenario": self.scenario,
            "status": self.status,
            "reason": self.reason,
            "verdict": self.tracking,
            "verdict_reason": self.tracking_reason,
            "seed": self.seed,
            "sim_time_s": self.sim_time_s,
            "wall_time_s": self.wall_time_s,
            "setup_s": self.setup_s,
            "coordination": self.coordination,
            "fleet": self.fleet.as_dict() if self.fleet else None,
            "vehicles": [v.to_dict() for v in self.vehicles],
            "log": self.log,
            "resolved_scenario": self.resolved_scenario,
        }

    def write(self, path: Path) -> None:
        """Whole or not at all (a temporary name, then renamed), as a flight's summary."""
        write_json_whole(path, self.to_dict())


def fleet_rows(summary: dict) -> list[tuple[str, ...]]:
    """One row per vehicle of a fleet's summary.json mapping (its heading first)."""
    out = [("vehicle", "status", "tracking", "arrival", "rms path", "rms pos", "max pos")]
    for v in summary["vehicles"]:
        m = v["metrics"]
        arr = "never" if v["arrival_s"] is None else f"{v['arrival_s']:.2f} s"
        out.append(
            (
                v["id"],
                v["status"],
                v["tracking"] or "-",
                arr,
                f"{m['rms_path_err_m']:.2f} m" if m else "-",
                f"{m['rms_pos_err_m']:.2f} m" if m else "-",
                f"{m['max_pos_err_m']:.2f} m" if m else "-",
            )
        )
    return out


def fleet_text(summary: dict) -> str:
    """The table printed after a fleet flight, from its summary.json mapping: a row per
    vehicle, then the fleet's arrival spread, coordination error, separation, messages and
    verdict."""
    rows = fleet_rows(summary)
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
    f = summary["fleet"]
    if f is not None:
        spread = "-" if f["arrival_spread_s"] is None else f"{f['arrival_spread_s']:.2f} s"
        sep = "-"
        if f["min_separation_m"] is not None:
            pair = "/".join(f["min_separation_pair"] or ())
            sep = f"{f['min_separation_m']:.1f} m ({pair} at {f['min_separation_t_s']:.1f} s)"
        link = f" ({f['messages_lost_link']} to link outages)" if f["messages_lost_link"] else ""
        lines += [
            f"arrival spread {spread}; coordination error rms {f['coordination_rms_s']:.3f} s, "
            f"max {f['coordination_max_s']:.3f} s; min separation {sep}",
            f"messages sent {f['messages_sent']}, delivered {f['messages_delivered']}, lost "
            f"{f['messages_lost']}{link}; wall time {summary['wall_time_s']:.2f} s",
            f"fleet: {f['verdict'].upper()} ({f['reason']})",
        ]
    head = f"{summary['scenario']} (seed {summary['seed']}, {summary['coordination']['kind']})"
    return "\n".join([head] + lines)


WORST = ("rms_pos_err_m", "max_pos_err_m", "rms_path_err_m", "max_path_err_m", "rms_along_err_m")


class FleetRow:
    """``as_dict``: the fleet metrics and, for each of WORST, the largest over the vehicles."""

    def __init__(self, s: FleetSummary):
        self._s = s

    def as_dict(self) -> dict:
        d = self._s.fleet.as_dict()
        d.pop("arrival_s")
        d["min_separation_pair"] = "/".join(d["min_separation_pair"] or ())
        ms = [v.metrics for v in self._s.vehicles if v.metrics]
        for name in WORST:
            d[name] = max((getattr(m, name) for m in ms), default=float("nan"))
        d["vehicles"] = len(self._s.vehicles)
        return d
