"""Fly (or resume) a design map and write map.json and map.png (``tracker.batch.design_map``)."""

from __future__ import annotations

import json
from pathlib import Path

from tracker.batch.design_map import MAP_FILE, PNG_FILE, Grid, fly_map, plan_map
from tracker.batch.design_map_result import assemble, linear_boundaries
from tracker.batch.design_point import rule_point, tracking_loop
from tracker.batch.results import Results
from tracker.errors import UserError


def run_design_map(
    scenario: Path,
    out: Path,
    kx: Grid,
    ky: Grid,
    fc: Grid | None,
    *,
    runs_per_cell: int = 2,
    seed: int | None = None,
    jobs: int = 1,
    client=None,
    overrides: list = (),
    progress: bool = True,
) -> tuple[dict, dict, Path, Path]:
    """The map of ``scenario`` (its design point built once), resumable in ``out``; returns
    (map, the batch's counts, map.json, map.png). Ctrl-C (KeyboardInterrupt) leaves the
    finished runs committed: the same call flies only the rest."""
    from tracker.sim.scenario import ScenarioError, load_scenario

    try:
        scn = load_scenario(scenario, list(overrides))
    except ScenarioError as exc:
        raise UserError(str(exc)) from None
    root = scn.seed if seed is None else seed
    rule = rule_point(scn)
    loop, source = tracking_loop(scn, rule)
    base = scn.model_dump(mode="json")
    p, cs = plan_map(scenario, out, rule, base, (kx, ky, fc), runs_per_cell, root, list(overrides))
    counts = fly_map(p, jobs, client, progress)
    rows = Results.open_read_only(out / "results.sqlite").rows()
    if len(rows) < p.runs:
        raise UserError(f"{out}: {p.runs - len(rows)} runs have no row: run the command again")
    linear = linear_boundaries(loop, rule, kx.values(), ky.values())
    linear["inner_loops"] = source
    m = assemble(rows, cs, rule, kx.values(), ky.values(), runs_per_cell, linear)
    m["scenario"] = {"name": scn.name, "aircraft": scn.aircraft, "path": str(scenario)}
    m["grid"] = {"kx_factors": str(kx), "ky_factors": str(ky), "fc_hz": str(fc) if fc else None}
    js, png = out / MAP_FILE, out / PNG_FILE
    js.write_text(json.dumps(m, indent=1, allow_nan=False) + "\n")
    from tracker.viz.design_map import draw_map

    draw_map(m, png, scn.name)
    return m, counts, js, png


def summary_lines(m: dict) -> list[str]:
    """What the command prints: the factor of each rule, measured and linear."""
    meas, lin, rec = m["measured"], m["linear"]["conservatism"], m["recommended"]

    def spread(s: dict, unit: str = "x") -> str:
        if s["median"] is None:
            return "not found (no cell converged along the design's line)"
        kinds = {p["kind"] for p in s["per_seed"]}
        bound = " (a lower bound: converged to the grid's end)" if "above" in kinds else ""
        return f"{s['median']:.3g}{unit} (seeds {s['min']:.3g}-{s['max']:.3g}){bound}"

    def lin_text(v) -> str:
        return "stable over the whole search" if v is None else f"{v:.2f}x"

    lines = [
        f"k_x: measured boundary {spread(meas['kx_factor'])} the rule's B_v/5, "
        f"linear {lin_text(lin['kx'])}",
        f"k_y: measured boundary {spread(meas['ky_factor'])} the rule's B_psi/(5 V_r), "
        f"linear {lin_text(lin['ky'])}",
    ]
    if "fc_hz" in meas:
        c = m["conservatism"]["fc"]
        asks = f": the rule asks {c:.3g}x what is needed" if c else ""
        lines.append(
            f"f_c: measured boundary {spread(meas['fc_hz'], ' Hz')} against the rule's "
            f"{m['rule']['fc_min_hz']:.3g} Hz{asks}; linear {lin_text(lin['fc'])}"
        )
    for k in ("kx", "ky"):
        if rec.get(k):
            lines.append(
                f"recommended {k}: {rec[k]['factor']:.2f}x the rule's bound "
                f"({rec[k]['fraction_of_boundary']:.2f} of the measured boundary)"
            )
    return lines
