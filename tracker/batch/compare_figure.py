"""``compare.png``: what ``compare`` measured, one colour per variant.

A single vehicle's variants: the true position and path errors over time (median and 10-90 %
band over the runs). A fleet's (its rows have no error series): each run's arrival spread
and coordination error (rms of max_ij |xi_i - xi_j| after t_settle), one column of dots per
variant with its median.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tracker.batch.report import load_rows
from tracker.batch.rows import metric

PERCENTILES = (10, 50, 90)
FLEET_PANELS = (
    ("arrival_spread_s", "arrival spread [s]"),
    ("coordination_rms_s", "coordination error, rms [s]"),
)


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


def figure(out: Path, table: dict) -> Path:
    """compare.png of the compare table ``table`` (its folder ``out``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tracker.batch.compare import variant_names

    names = variant_names(table)
    draw = _fleet if table.get("fleet") else _errors
    fig = draw(plt, out, names, table.get("key", "tracker.law"))
    path = out / "compare.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def _errors(plt, out: Path, names: list[str], key: str):
    fig, axes = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True)
    titles = ("true position error [m]", "true path error [m]")
    for i, name in enumerate(names):
        rows = load_rows(out / name)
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
            ax.semilogy(t, np.maximum(mid, floor), color=color, lw=1.0, label=name)
    for ax, title in zip(axes, titles, strict=True):
        ax.set(ylabel=title)
        ax.grid(alpha=0.3, which="both")
    axes[0].legend(ncol=3)
    axes[0].set_title("median over the runs, 10-90 % band")
    axes[1].set(xlabel="t [s]")
    fig.tight_layout()
    return fig


def _fleet(plt, out: Path, names: list[str], key: str):
    fig, axes = plt.subplots(1, len(FLEET_PANELS), figsize=(5 * len(FLEET_PANELS), 4.2))
    for i, name in enumerate(names):
        ok = [r for r in load_rows(out / name) if r["status"] == "completed"]
        for ax, (m, _) in zip(axes, FLEET_PANELS, strict=True):
            v = [x for r in ok if (x := metric(r, m)) is not None]
            jitter = np.linspace(-0.15, 0.15, len(v)) if len(v) > 1 else np.zeros(len(v))
            ax.plot(i + jitter, v, "o", color=f"C{i % 10}", alpha=0.6)
            if v:
                ax.plot([i - 0.25, i + 0.25], [np.median(v)] * 2, color="k", lw=1.5)
    for ax, (_, title) in zip(axes, FLEET_PANELS, strict=True):
        ax.set(ylabel=title, xticks=range(len(names)), xlabel=key)
        ax.set_xticklabels(names, rotation=20 if len(names) > 4 else 0)
        ax.set_yscale("symlog", linthresh=0.01)  # 0 to seconds: linear below 10 ms
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_title("each run (dots) and the median (bar)")
    fig.tight_layout()
    return fig
