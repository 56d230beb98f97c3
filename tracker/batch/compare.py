"""``uavtrack-sim compare``: the values of one scenario key on the same runs, one table.

What is compared is a key's variants (``tracker.batch.variants``): the laws by default
(``--laws``, each with its documented defaults), or any key (``--over coordination.kind=none,
virtual_time``, ``--over coordination.loss=0,0.3,0.6``). A batch per variant
(``DIR/<name>/results.sqlite``, resumable like ``batch``: the same command runs only what is
missing), each flying the scenario with the variant's override; ``--set`` overrides apply
after it, to every variant (``--set tracker.law.speed_loop=false`` switches the
path-following laws' speed loop off). Each row's params carry the variant (``compared``: the
key, and the key with its value).
Run i of every variant draws the same dispersions and noise seed, which follow from (root
seed, i) alone, so the variants differ in nothing but the key. Run 0 of each keeps its log
(``DIR/<name>/logs/run_00000/run.mcap``) for the overlay recording ``DIR/compare.rrd``;
``DIR/compare.json`` holds the table, ``DIR/compare.png`` the figure (``compare_figure``). A
fleet's table has the fleet's metrics (arrival spread, coordination error, separation,
messages) and verdicts; a single vehicle's the tracking errors and verdicts.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np

from tracker.batch.compare_figure import figure
from tracker.batch.lock import FolderLock
from tracker.batch.report import load_rows
from tracker.batch.rows import FLEET_VERDICTS, is_fleet, metric, verdict
from tracker.batch.runner import Plan, execute, plan
from tracker.batch.variants import Variants
from tracker.errors import UserError
from tracker.outputs import check_out_dir, make_out_dir
from tracker.viz.replay import COMPARE_FILE

STATS = (  # (metric of summary.json, column heading)
    ("rms_pos_err_m", "rms pos [m]"),
    ("max_pos_err_m", "max pos [m]"),
    ("rms_path_err_m", "rms path [m]"),
    ("time_to_converge_s", "converge [s]"),
    ("rms_bank_rate_radps", "bank rate [rad/s]"),
    ("throttle_std_norm", "throttle std"),
)
FLEET_STATS = (  # a fleet's row: its metrics, and its vehicles' worst errors
    ("arrival_spread_s", "arrival spread [s]"),
    ("coordination_rms_s", "coord. rms [s]"),
    ("min_separation_m", "min sep. [m]"),
    ("rms_path_err_m", "worst rms path [m]"),
    ("max_pos_err_m", "worst max pos [m]"),
    ("messages_lost", "lost msgs"),
)
PERCENTILES = (10, 50, 90)


def _tagged(p: Plan, key: str, value) -> Plan:
    """The plan with each run's params carrying the variant: ``{"compared": key, key:
    value}`` (``overrides_for`` realises none of them: the variant's override does)."""
    tag = {"compared": key, key: value}
    jobs = [dataclasses.replace(j, params={**j.params, **tag}) for j in p.jobs]
    return dataclasses.replace(p, jobs=jobs)


def _variant_plan(scenario, out: Path, v, variants: Variants, runs, seed, overrides) -> Plan:
    """The batch of variant ``v`` (validated: UserError naming the variant for a value the
    scenario refuses)."""
    try:
        p = plan(scenario, out / v.name, runs, seed, "first", [v.override, *overrides])
    except UserError as exc:
        if variants.is_laws:
            raise
        raise UserError(f"--over {variants.key}={v.name}: {exc}") from None
    return _tagged(p, variants.key, v.value)


def run_compare(
    scenario: Path,
    out: Path,
    variants: Variants,
    *,
    runs: int | None = None,
    seed: int | None = None,
    jobs: int = 1,
    overrides: list = (),
    progress: bool = True,
) -> tuple[dict, Path, Path]:
    """Fly (or resume) a batch per variant, then write compare.json, compare.png and
    compare.rrd; returns the table and the two paths. Every variant's batch is validated
    before anything is created, and the folder is locked against any other batch or compare."""
    from tracker.viz.replay import replay

    if any(k == variants.key for k, _ in overrides):
        raise UserError(f"--set {variants.key}: it is the key compared (give its values once)")
    check_out_dir(out, "--out")
    plans = [
        _variant_plan(scenario, out, v, variants, runs, seed, overrides) for v in variants.items
    ]
    make_out_dir(out, "--out")
    with FolderLock(out):
        for v, p in zip(variants.items, plans, strict=True):
            if progress:
                print(f"{'law' if variants.is_laws else variants.key} {v.name}:", flush=True)
            execute(p, jobs=jobs, progress=progress)
        table = compare_table(out, variants)
        (out / COMPARE_FILE).write_text(json.dumps(table, indent=2))
        png = figure(out, table)
        rrd, _ = replay([out])
    return table, png, rrd


def variant_summary(rows: list[dict], fleet: bool) -> dict:
    """Runs per verdict and the 10/50/90th percentiles and maximum of each metric over the
    finite values of the completed runs (with their count)."""
    from tracker.sim.verdict import VERDICTS

    ok = [r for r in rows if r["status"] == "completed"]
    metrics = {}
    for name, _ in FLEET_STATS if fleet else STATS:
        v = np.array([x for r in ok if (x := metric(r, name)) is not None], float)
        d: dict = {"n": int(v.size)}
        for q in PERCENTILES:
            d[f"p{q}"] = float(np.percentile(v, q)) if v.size else None
        d["max"] = float(v.max()) if v.size else None
        metrics[name] = d
    counts = {k: 0 for k in (FLEET_VERDICTS if fleet else VERDICTS)}
    path = {k: 0 for k in VERDICTS}
    for r in rows:
        counts[verdict(r)] = counts.get(verdict(r), 0) + 1
        pv = (r.get("metrics") or {}).get("path_tracking") or "none"
        path[pv] = path.get(pv, 0) + 1
    failures: dict[str, int] = {}
    for r in rows:
        if r["status"] != "completed":
            reason = f"{r['status']}: {r.get('reason') or ''}"[:120]
            failures[reason] = failures.get(reason, 0) + 1
    out = {"runs": len(rows), "completed": len(ok), "tracking": counts}
    if not fleet:  # a fleet's rows have no path verdict: their vehicles each have theirs
        out["path_tracking"] = path
    return out | {"metrics": metrics, "failures": failures}


def compare_table(out: Path, variants: Variants) -> dict:
    """The table of every variant's batch in ``out``: the key, the variants' names (and, for
    the laws, ``laws``) and values, whether they are fleets, then one summary per name."""
    rows = {v.name: load_rows(out / v.name) for v in variants.items}
    fleet = any(is_fleet(r) for r in rows.values())
    head: dict = {"key": variants.key, "variants": variants.names}
    if variants.is_laws:
        head["laws"] = variants.names
    head |= {"values": [v.value for v in variants.items], "fleet": fleet}
    return head | {name: variant_summary(r, fleet) for name, r in rows.items()}


def variant_names(table: dict) -> list[str]:
    """The variants of a compare table (``laws`` in a table of the laws only)."""
    return list(table.get("variants") or table["laws"])


def print_table(table: dict) -> None:
    """One line per variant: the median (and 90th percentile) of each metric, verdict counts."""

    def cell(d: dict) -> str:
        if d["p50"] is None:
            return "-"
        return f"{d['p50']:.3g} ({d['p90']:.3g})"

    fleet = table.get("fleet", False)
    stats = FLEET_STATS if fleet else STATS
    first = "law" if "laws" in table else table["key"]
    heads = [first, "runs"] + (["coordinated"] if fleet else ["converged", "path conv."])
    heads += [h for _, h in stats]
    rows = []
    for name in variant_names(table):
        s = table[name]
        t, n = s["tracking"], s["runs"]
        counts = [f"{t.get('coordinated', 0)}/{n}"] if fleet else [
            f"{t.get('converged', 0)}/{n}",
            f"{s.get('path_tracking', {}).get('converged', 0)}/{n}",
        ]  # fmt: skip
        rows.append([name, str(n), *counts] + [cell(s["metrics"][m]) for m, _ in stats])
    widths = [max(len(r[i]) for r in [heads, *rows]) for i in range(len(heads))]
    print("  ".join(h.ljust(w) for h, w in zip(heads, widths, strict=True)))
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)))
    print(
        "cells: median over the runs (90th percentile); "
        + (
            "coordinated: runs with that fleet verdict; worst: the worst vehicle of each run"
            if fleet
            else "converged: runs with that verdict on the trajectory (the true position "
            "error), path conv.: on the path (its error)"
        )
    )
    for name in variant_names(table):
        t, pt = table[name]["tracking"], table[name].get("path_tracking")
        print(f"  {name}: " + ", ".join(f"{k} {v}" for k, v in t.items()))
        if pt is not None:
            print(f"  {name} path: " + ", ".join(f"{k} {v}" for k, v in pt.items()))
        for reason, k in table[name].get("failures", {}).items():
            print(f"    {k} x {reason}")
