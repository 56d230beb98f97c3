"""``uavtrack-sim report DIR``: percentiles, tracking verdicts, failures, and figures.

Rows may hold anything a run could leave: no metrics (a run that failed before flying), NaN
metrics (a run stopped before t_settle_s), missing keys (a results.sqlite from an older
version): every statistic uses the finite values only and says how many there were.
"""

from __future__ import annotations

import os
from collections import Counter
from pathlib import Path

import numpy as np

from tracker.batch.results import Results
from tracker.batch.rows import FLEET_VERDICTS, finite, is_fleet, metric, verdict
from tracker.batch.sweep import print_sweep, sweep_figure, sweep_table, swept_parameter
from tracker.errors import UserError
from tracker.sim.verdict import CONVERGED, VERDICTS

METRICS = (
    "rms_pos_err_m",
    "rms_path_err_m",
    "max_path_err_m",
    "rms_along_err_m",
    "max_along_err_m",
    "rms_xe_m",
    "rms_ye_m",
    "rms_psie_rad",
    "max_pos_err_m",
    "time_to_converge_s",
    "vc_saturated_frac",
    "bank_saturated_frac",
    "rms_bank_rate_radps",
    "throttle_std_norm",
)


def load_rows(out: Path) -> list[dict]:
    """The rows of ``out/results.sqlite``, opened read-only; UserError (one line) unless it
    is a readable batch database."""
    db = out / "results.sqlite"
    if not out.is_dir():
        raise UserError(f"{out}: {'not a folder' if out.exists() else 'no such batch folder'}")
    if not db.is_file():
        raise UserError(f"{out}: no results.sqlite (run uavtrack-sim batch first)")
    return Results.open_read_only(db).rows()


FLEET_METRICS = (  # a fleet's row: the fleet's metrics, and its vehicles' worst errors
    "arrival_spread_s",
    "coordination_rms_s",
    "coordination_max_s",
    "min_separation_m",
    "messages_lost",
    "messages_lost_link",
    "rms_pos_err_m",
    "max_pos_err_m",
    "rms_path_err_m",
    "max_path_err_m",
    "rms_along_err_m",
)


def summarise(rows: list[dict]) -> dict:
    """Percentiles of each metric (a fleet's: ``FLEET_METRICS``), runs per verdict (a fleet's:
    coordinated, not_coordinated, lost), failures."""
    ok = [r for r in rows if r["status"] == "completed"]
    fleet = is_fleet(rows)
    table = {}
    for m in FLEET_METRICS if fleet else METRICS:
        v = np.array([x for r in ok if (x := metric(r, m)) is not None], float)
        table[m] = {
            "n": int(v.size),
            "p50": float(np.percentile(v, 50)) if v.size else None,
            "p95": float(np.percentile(v, 95)) if v.size else None,
            "max": float(v.max()) if v.size else None,
        }
    counts = Counter(verdict(r) for r in rows)
    tracking = {v: counts.get(v, 0) for v in (FLEET_VERDICTS if fleet else VERDICTS)}
    if counts.get("none"):
        tracking["none"] = counts["none"]
    reasons = Counter(
        f"{r['status']}: {r.get('reason') or ''}"[:100] for r in rows if r["status"] != "completed"
    )
    out = {
        "runs": len(rows),
        "completed": len(ok),
        "tracking": tracking,
        "converged": tracking.get(CONVERGED, 0),
        "convergence_rate": tracking.get(CONVERGED, 0) / len(rows) if rows else 0.0,
        "metrics": table,
        "failures": dict(reasons),
        "infrastructure_failures": sum(r.get("failure") == "infrastructure" for r in rows),
    }
    if (param := swept_parameter(rows)) is not None:
        out["sweep"] = {"parameter": param, "cells": sweep_table(rows, param)}
    return out


def print_summary(s: dict) -> None:
    n = s["runs"] or 1
    verdicts = ", ".join(f"{k} {v} ({v / n:.0%})" for k, v in s["tracking"].items())
    print(f"runs {s['runs']}, completed {s['completed']}; tracking: {verdicts}")
    print(f"{'metric':<22} {'n':>5} {'p50':>10} {'p95':>10} {'max':>10}")
    for m, d in s["metrics"].items():

        def f(x):
            return f"{x:10.4g}" if x is not None else f"{'-':>10}"

        print(f"{m:<22} {d['n']:5d} {f(d['p50'])} {f(d['p95'])} {f(d['max'])}")
    if "sweep" in s:
        print_sweep(s["sweep"]["parameter"], s["sweep"]["cells"])
    if s["failures"]:
        infra = s.get("infrastructure_failures", 0)
        note = f" ({infra} infrastructure: the same batch command flies them again)"
        print("failures:" + (note if infra else ""))
        for reason, k in sorted(s["failures"].items(), key=lambda kv: -kv[1]):
            print(f"  {k:4d}  {reason}")


FIGURES = (
    "position_error.png",
    "histograms.png",
    "metric_vs_params.png",
    "verdict_vs_params.png",
)


def check_figures(out: Path) -> None:
    """The figures can be written in ``out`` (UserError, one line, before any table)."""
    bad = None if os.access(out, os.W_OK | os.X_OK) else out
    for name in FIGURES:
        p = out / name
        if bad is None and (p.is_dir() or (p.exists() and not os.access(p, os.W_OK))):
            bad = p
    if bad is not None:
        raise UserError(f"report {out}: {bad} is not writable: --no-plots prints the table only")


def figures(rows: list[dict], out: Path) -> list[Path]:
    """position_error.png, histograms.png, (when parameters are dispersed)
    metric_vs_params.png and (when one is swept) sweep_<parameter>.png in ``out``; returns
    the paths written."""
    import matplotlib  # here, not at the top: matplotlib costs a second of start-up

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    done = [r for r in rows if r["status"] == "completed" and isinstance(r.get("metrics"), dict)]
    paths = []
    for name, draw in (
        ("position_error.png", _error_figure),
        ("histograms.png", _histograms),
        ("metric_vs_params.png", _params_figure),
        ("verdict_vs_params.png", _verdict_figure),
        ("sweep", _sweep_figure),
    ):
        if name == "sweep":
            name = f"sweep_{swept_parameter(rows)}.png"
        fig = draw(plt, rows, done)
        if fig is not None:
            paths.append(out / name)
            try:
                fig.savefig(paths[-1], dpi=100)
            except OSError as exc:
                raise UserError(f"report {out}: cannot write {name} ({exc.strerror})") from None
            finally:
                plt.close(fig)
    return paths


def _error_figure(plt, rows: list[dict], done: list[dict]):
    """Every run's true position error on a log axis, with its Proposition 2 bound."""
    ok = [r for r in rows if r["status"] == "completed" and r.get("series")]
    if not ok and is_fleet(rows):  # a fleet's rows have no error series: its vehicles do
        return None
    fig, ax = plt.subplots(figsize=(9, 5))
    top = 1.0
    for r in ok:
        t, e = (np.asarray(a, float) for a in r["series"][:2])  # None (JSON null) -> NaN
        if t.shape != e.shape:
            continue
        ax.semilogy(t, np.maximum(e, 1e-3), lw=0.6, alpha=0.5, color="tab:blue")
        if np.isfinite(e).any():
            top = max(top, float(e[np.isfinite(e)].max()))
        if finite(r.get("chi0_m")) and finite(r.get("k_radps")):
            bound = r["chi0_m"] * np.exp(-r["k_radps"] * t)
            ax.semilogy(t, bound, lw=0.5, ls="--", alpha=0.4, color="tab:red")
    ax.plot([], [], color="tab:blue", label="true position error, each run")
    ax.plot([], [], color="tab:red", ls="--", label="Prop. 2 bound ||chi0|| exp(-k t)")
    ax.set(
        xlabel="t [s]", ylabel="||(x_e, y_e)|| [m]", ylim=(1e-2, 2 * top), title=f"{len(ok)} runs"
    )
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    return fig


HISTOGRAMS = ("rms_pos_err_m", "rms_ye_m", "rms_psie_rad")
FLEET_HISTOGRAMS = ("arrival_spread_s", "coordination_rms_s", "rms_path_err_m")


def _histograms(plt, rows: list[dict], done: list[dict]):
    """The RMS errors of the completed runs (a fleet's: its arrival spread, coordination
    error and worst rms path error)."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    names = FLEET_HISTOGRAMS if is_fleet(rows) else HISTOGRAMS
    for ax, m in zip(axes, names, strict=True):
        v = [x for r in done if (x := metric(r, m)) is not None]
        if v:
            ax.hist(v, bins=20)
        else:
            ax.text(0.5, 0.5, "no finite values", ha="center", transform=ax.transAxes)
        ax.set(xlabel=m, ylabel="runs")
    fig.tight_layout()
    return fig


def _sweep_figure(plt, rows: list[dict], done: list[dict]):
    """The sweep's metrics against its parameter, one line per law (None: no sweep)."""
    param = swept_parameter(rows)
    return None if param is None else sweep_figure(plt, param, sweep_table(rows, param))


def _params_figure(plt, rows: list[dict], done: list[dict]):
    """RMS position error against each dispersed numeric parameter (None: nothing is; a
    compare's variant, the key its params name ``compared``, is not dispersed)."""
    keys = sorted(
        {
            k
            for r in done
            for k, v in (r.get("params") or {}).items()
            if k not in ("seed", r["params"].get("compared")) and finite(v) is not None
        }
    )
    if not keys:
        return None
    fig, axes = plt.subplots(1, len(keys), figsize=(3.6 * len(keys), 3.6), squeeze=False)
    for ax, k in zip(axes[0], keys, strict=True):
        pts = [
            (p, y)
            for r in done
            if (p := finite((r.get("params") or {}).get(k))) is not None
            and (y := metric(r, "rms_pos_err_m")) is not None
        ]
        ax.plot([p for p, _ in pts], [y for _, y in pts], ".")
        ax.set(xlabel=k, ylabel="rms_pos_err_m")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def outcome(row: dict) -> str:
    """A run's outcome: its tracking verdict when it completed, else its status (diverged)."""
    return verdict(row) if row["status"] == "completed" else row["status"]


def _verdict_figure(plt, rows: list[dict], done: list[dict]):
    """Each run's outcome against each drawn number of a timed event (``event<i>.<key>``, the
    fault's time, size, whether it happened); None when no event is dispersed."""
    keys = sorted(
        {
            k
            for r in rows
            for k, v in (r.get("params") or {}).items()
            if k.startswith("event") and finite(v) is not None
        }
    )
    if not keys:
        return None
    cats = sorted({outcome(r) for r in rows})
    fig, axes = plt.subplots(1, len(keys), figsize=(3.8 * len(keys), 3.4), squeeze=False)
    for ax, k in zip(axes[0], keys, strict=True):
        for c in cats:
            pts = [
                p
                for r in rows
                if outcome(r) == c and (p := finite((r.get("params") or {}).get(k))) is not None
            ]
            ax.plot(pts, [cats.index(c)] * len(pts), "o", alpha=0.5, label=f"{c} ({len(pts)})")
        ax.set(xlabel=k, yticks=range(len(cats)), yticklabels=cats, ylim=(-0.5, len(cats) - 0.5))
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7, loc="best")
    fig.tight_layout()
    return fig
