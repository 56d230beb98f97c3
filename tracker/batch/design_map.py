"""``uavtrack-sim design-map``: how conservative the design rules (26)-(28) are, measured.

The scenario is flown on a grid of gains given as multiples of the rules' bounds,
k_x / (B_v / 5) and k_y / (B_psi / (5 V_r)) (eqs. 26-27, the bandwidths the scenario's design
uses), with the scenario's f_c, and on a list of control rates f_c with the scenario's designed
gains (eq. 28), ``runs_per_cell`` runs per cell: run r of every cell flies noise seed r, so the
cells differ in nothing but the gains or the rate. It runs on the batch engine (one
``results.sqlite``, resumable: the same command flies only what is missing), and each run's
errors after t_settle are classified in its worker (``tracker.sim.limit_cycle``).

Measured boundary along an axis, per seed: the geometric midpoint between the last converged
cell and the first that is not, walking up in gain through the design's other gain (or down
in f_c). Conservatism: measured boundary / rule bound for k_x and k_y, rule bound / measured
boundary for f_c (each > 1 where the rule asks for less than the aircraft can give), with its
spread over the seeds. Beside it the linear boundary of ``tracker.laws.stability`` on the same
axes, from the inner-loop models the bandwidths came from.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tracker.batch.montecarlo import run_seed
from tracker.batch.runner import Job, Plan, execute, run_one
from tracker.errors import UserError
from tracker.outputs import check_out_dir

MAP_FILE, PNG_FILE = "map.json", "map.png"
MAX_CELLS = 2_500
RMS_WITHIN = 1.10  # a recommended design keeps the rms error within 10 % of its best
_GRID = re.compile(r"^\s*([0-9.eE+-]+)\s*:\s*([0-9.eE+-]+)\s*:\s*([0-9]+)\s*$")


@dataclass(frozen=True)
class Grid:
    """``START:STOP:COUNT``, geometrically spaced (multiples and rates span decades)."""

    start: float
    stop: float
    count: int

    def values(self) -> list[float]:
        if self.count == 1:
            return [self.start]
        return [float(v) for v in np.geomspace(self.start, self.stop, self.count)]

    def __str__(self) -> str:
        return f"{self.start:g}:{self.stop:g}:{self.count}"


def parse_grid(text: str, flag: str) -> Grid:
    """A grid flag; UserError naming ``flag`` unless START < STOP, both > 0, COUNT 1-60."""
    m = _GRID.match(text or "")
    try:
        g = Grid(float(m[1]), float(m[2]), int(m[3])) if m else None
    except ValueError:
        g = None
    if g is None or not (g.start > 0 and math.isfinite(g.stop) and 1 <= g.count <= 60):
        raise UserError(f"{flag}: expected START:STOP:COUNT (START > 0, COUNT 1-60), got {text!r}")
    if g.count > 1 and not g.start < g.stop:
        raise UserError(f"{flag}: START must be below STOP, got {text!r}")
    return g


@dataclass(frozen=True)
class RulePoint:
    """What the scenario's design says: the bounds of eqs. (26)-(28) and its own choice."""

    v_r_mps: float
    bandwidths_hz: tuple[float, float]
    kx_max: float
    ky_max: float
    kx: float
    ky: float
    fc_hz: float
    fc_min_hz: float  # eq. (28) at the design's gains
    omega_r_radps: float
    aircraft_step_hz: float  # f_c must be a whole number of aircraft steps

    @property
    def kx_factor(self) -> float:
        return self.kx / self.kx_max

    @property
    def ky_factor(self) -> float:
        return self.ky / self.ky_max


def snap_rates(grid: Grid, step_hz: float) -> list[float]:
    """The grid's rates moved to the nearest step_hz / n (a control period of whole aircraft
    steps), each once, ascending."""
    out = {step_hz / max(1, round(step_hz / f)) for f in grid.values()}
    return sorted(out)


@dataclass(frozen=True)
class Cell:
    kind: str  # "gain" (k_x, k_y at the scenario's f_c) or "rate" (f_c at the design gains)
    i: int  # index along k_x (gain) or f_c (rate)
    j: int  # index along k_y (gain); 0 for rate
    kx: float
    ky: float
    fc_hz: float


def cells(rule: RulePoint, kx_grid: Grid, ky_grid: Grid, fc: list[float]) -> list[Cell]:
    out = [
        Cell("gain", i, j, fx * rule.kx_max, fy * rule.ky_max, rule.fc_hz)
        for i, fx in enumerate(kx_grid.values())
        for j, fy in enumerate(ky_grid.values())
    ]
    out += [Cell("rate", m, 0, rule.kx, rule.ky, f) for m, f in enumerate(fc)]
    if len(out) > MAX_CELLS:
        raise UserError(f"design-map: {len(out)} cells, above the limit {MAX_CELLS}")
    return out


def limit_cycle_features(scn, res) -> dict:
    """The row's evidence (in the worker, from the flight's samples): its class."""
    from tracker.sim.limit_cycle import classify

    c = res.samples
    r_c, r_l = scn.verdict_radii_m  # the scenario's radii, as its verdict's
    b = classify(
        c["t_s"],
        c["x_e_true_m"],
        c["y_e_true_m"],
        scn.t_settle_s,
        r_c,
        r_l,
        res.summary.status == "completed",
    )
    return {"behaviour": b.as_dict()}


def plan_map(
    scenario: Path,
    out: Path,
    rule: RulePoint,
    base: dict,
    grid: tuple[Grid, Grid, Grid | None],
    runs_per_cell: int,
    root_seed: int,
    overrides: list,
) -> tuple[Plan, list[Cell]]:
    """The jobs of the map (cell-major, run r of a cell flying seed r), nothing created."""
    check_out_dir(out, "--out")
    if not 1 <= runs_per_cell <= 100:
        raise UserError(f"--runs-per-cell: must be 1 to 100, got {runs_per_cell}")
    fc = snap_rates(grid[2], rule.aircraft_step_hz) if grid[2] is not None else []
    cs = cells(rule, grid[0], grid[1], fc)
    jobs = []
    for c_idx, c in enumerate(cs):
        ov = list(overrides) + [("tracker.fc_hz", c.fc_hz), ("trajectory.fs_hz", c.fc_hz)]
        for r in range(runs_per_cell):
            params = {"seed": run_seed(root_seed, r), "k_x": c.kx, "k_y": c.ky, "cell": c_idx}
            idx = c_idx * runs_per_cell + r
            work = str(out / "work" / f"run_{idx:05d}")
            jobs.append(Job(idx, str(scenario), ov, params, base, work, None, "none"))
    text = json.dumps([base, [str(g) for g in grid], runs_per_cell, root_seed], sort_keys=True)
    meta = {"design_map_sha256": hashlib.sha256(text.encode()).hexdigest()}
    return Plan(out, jobs, meta, len(jobs)), cs


def fly_map(p: Plan, jobs: int, client=None, progress: bool = True) -> dict:
    """Fly (or resume) the map's runs; returns the batch counts."""
    run = functools.partial(run_one, features=limit_cycle_features)
    return execute(p, jobs=jobs, client=client, progress=progress, run=run)


def behaviour_of(row: dict) -> str:
    """A run's class: its worker's, or lost when it did not complete (diverged, crashed)."""
    b = (row.get("metrics") or {}).get("behaviour")
    if row.get("status") != "completed" or not b:
        return "lost"
    return b["cls"]


def axis_boundary(factors: list[float], converged: list[bool], upward: bool = True):
    """(boundary, kind) along one axis, walking up in gain (or down in f_c, ``upward=False``)
    from the first converged cell (the cells before it are too slow to converge in the
    window, not unstable): kind "between" (the geometric midpoint of the last converged cell
    and the first that is not), "above" (converged to the grid's end: the boundary lies beyond
    it) or "none" (no cell converged: nan)."""
    order = list(range(len(factors)) if upward else range(len(factors) - 1, -1, -1))
    first = next((k for k in order if converged[k]), None)
    if first is None:
        return math.nan, "none"
    prev = first
    for k in order[order.index(first) + 1 :]:
        if not converged[k]:
            return math.sqrt(factors[prev] * factors[k]), "between"
        prev = k
    return factors[prev], "above"


def design_lines(rule: RulePoint, kx_f: list[float], ky_f: list[float]) -> tuple[int, int]:
    """(i0, j0): the grid's k_x and k_y indices nearest the design's own factors, the lines
    the boundaries are measured along (k_x at k_y = ky_f[j0], k_y at k_x = kx_f[i0])."""

    def nearest(values: list[float], x: float) -> int:
        return int(np.argmin([abs(math.log(v / x)) for v in values]))

    return nearest(kx_f, rule.kx_factor), nearest(ky_f, rule.ky_factor)
