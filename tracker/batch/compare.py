"""``uavtrack-sim compare``: several laws on the same scenario and the same seeds, one table.

A batch per law (``DIR/<law>/results.sqlite``, resumable like ``batch``: the same command runs
only what is missing), each flying the scenario with ``tracker.law: {kind: <law>}`` and that
law's documented defaults; ``--set`` overrides apply after it, to every law (``--set
tracker.law.speed_loop=false`` switches the path-following laws' speed loop off). Run i of
every law draws the same dispersions and noise seed, which follow from (root seed, i) alone,
so the laws differ in nothing but the law. Run 0 of each keeps its log
(``DIR/<law>/logs/run_00000/run.mcap``) for the overlay recording ``DIR/compare.rrd``;
``DIR/compare.json`` holds the table, ``DIR/compare.png`` the errors over time (median and
10-90 % band over the runs, one colour per law).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from tracker.batch.lock import FolderLock
from tracker.batch.report import load_rows
from tracker.batch.rows import metric, verdict
from tracker.batch.runner import execute, plan
from tracker.errors import UserError, did_you_mean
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
PERCENTILES = (10, 50, 90)


def registered_laws() -> list[str]:
    """Every registered law, in registration order (the default of ``--laws``)."""
    from tracker.sim.registry import LAWS

    return list(LAWS)


def check_laws(names: list[str]) -> list[str]:
    """The laws by name, each registered (one line naming the unknown one otherwise), once."""
    from tracker.sim.registry import law_entry

    out: list[str] = []
    for name in (n.strip() for n in names):
        if not name:
            continue
        try:
            law_entry(name)
        except ValueError as exc:
            raise UserError(f"--laws: {exc}{did_you_mean(name, registered_laws())}") from None
        if name not in out:
            out.append(name)
    if not out:
        raise UserError("--laws: name at least one law")
    return out


def run_compare(
    scenario: Path,
    out: Path,
    laws: list[str],
    *,
    runs: int | None = None,
    seed: int | None = None,
    jobs: int = 1,
    overrides: list = (),
    progress: bool = True,
) -> tuple[dict, Path, Path]:
    """Fly (or resume) a batch per law, then write compare.json, compare.png and compare.rrd;
    returns the table and the two paths. Every law's batch is validated before anything is
    created, and the folder is locked against any other batch or compare."""
    from tracker.viz.replay import replay

    laws = check_laws(laws)
    check_out_dir(out, "--out")
    plans = [
        plan(
            scenario,
            out / law,
            runs,
            seed,
            "first",
            [("tracker.law", {"kind": law})] + list(overrides),
        )
        for law in laws
    ]
    make_out_dir(out, "--out")
    with FolderLock(out):
        for law, p in zip(laws, plans, strict=True):
            if progress:
                print(f"law {law}:", flush=True)
            execute(p, jobs=jobs, progress=progress)
        table = compare_table(out, laws)
        (out / COMPARE_FILE).write_text(json.dumps(table, indent=2))
        png = figure(out, laws)
        rrd, _ = replay([out])
    return table, png, rrd


def law_summary(rows: list[dict]) -> dict:
    """Runs per verdict and the 10/50/90th percentiles and maximum of each metric over the
    finite values of the completed runs (with their count)."""
    from tracker.sim.verdict import VERDICTS

    ok = [r for r in rows if r["status"] == "completed"]
    metrics = {}
    for name, _ in STATS:
        v = np.array([x for r in ok if (x := metric(r, name)) is not None], float)
        d: dict = {"n": int(v.size)}
        for q in PERCENTILES:
            d[f"p{q}"] = float(np.percentile(v, q)) if v.size else None
        d["max"] = float(v.max()) if v.size else None
        metrics[name] = d
    counts = {k: 0 for k in VERDICTS}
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
    return {
        "runs": len(rows),
        "completed": len(ok),
        "tracking": counts,
        "path_tracking": path,
        "metrics": metrics,
        "failures": failures,
    }


def compare_table(out: Path, laws: list[str]) -> dict:
    """The table of every law's batch in ``out``, keyed by law name (and ``laws``, in order)."""
    return {"laws": laws, **{law: law_summary(load_rows(out / law)) for law in laws}}


def print_table(table: dict) -> None:
    """One line per law: the median (and 90th percentile) of each metric, verdict counts."""

    def cell(d: dict) -> str:
        if d["p50"] is None:
            return "-"
        return f"{d['p50']:.3g} ({d['p90']:.3g})"

    heads = ["law", "runs", "converged", "path conv."] + [h for _, h in STATS]
    rows = []
    for law in table["laws"]:
        s = table[law]
        t = s["tracking"]
        conv = f"{t.get('converged', 0)}/{s['runs']}"
        path = f"{s.get('path_tracking', {}).get('converged', 0)}/{s['runs']}"
        rows.append([law, str(s["runs"]), conv, path] + [cell(s["metrics"][m]) for m, _ in STATS])
    widths = [max(len(r[i]) for r in [heads, *rows]) for i in range(len(heads))]
    print("  ".join(h.ljust(w) for h, w in zip(heads, widths, strict=True)))
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)))
    print(
        "cells: median over the runs (90th percentile); converged: runs with that verdict on "
        "the trajectory (the true position error), path conv.: on the path (its error)"
    )
    for law in table["laws"]:
        t, pt = table[law]["tracking"], table[law].get("path_tracking", {})
        print(f"  {law}: " + ", ".join(f"{k} {v}" for k, v in t.items()))
        print(f"  {law} path: " + ", ".join(f"{k} {v}" for k, v in pt.items()))
        for reason, n in table[law].get("failures", {}).items():
            print(f"    {n} x {reason}")


def _bands(rows: list[dict], column: int) -> tuple[np.ndarray, np.ndarray] | None:
    """(t, percentiles 10/50/90 per time) of series column ``column`` over the completed runs
    (their common length: runs of one scenario share the time base)."""
    series = [r["series"] for r in rows if r["status"] == "completed" and r.get("series")]
    series = [s for s in series if len(s) > column]
    if not series:
        return None
    n = min(len(s[0]) for s in series)
    t = np.asarray(series[0][0][:n], float)
    v = np.array([np.asarray(s[column][:n], float) for s in series])
    return t, np.nanpercentile(v, PERCENTILES, axis=0)


def figure(out: Path, laws: list[str]) -> Path:
    """compare.png: true position and path errors over time, one colour per law."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True)
    titles = ("true position error [m]", "true path error [m]")
    for i, law in enumerate(laws):
        rows = load_rows(out / law)
        color = f"C{i % 10}"
        for ax, column in zip(axes, (1, 2), strict=True):
            b = _bands(rows, column)
            if b is None:
                continue
            t, (lo, mid, hi) = b
            floor = 1e-2
            ax.fill_between(
                t, np.maximum(lo, floor), np.maximum(hi, floor), color=color, alpha=0.15, lw=0
            )
            ax.semilogy(t, np.maximum(mid, floor), color=color, lw=1.0, label=law)
    for ax, title in zip(axes, titles, strict=True):
        ax.set(ylabel=title)
        ax.grid(alpha=0.3, which="both")
    axes[0].legend(ncol=3)
    axes[0].set_title("median over the runs, 10-90 % band")
    axes[1].set(xlabel="t [s]")
    fig.tight_layout()
    path = out / "compare.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path
