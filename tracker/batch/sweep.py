"""A sweep inside a batch: the metrics against a parameter that takes a few values
(``dist: grid``, e.g. the wind speed of ``scenarios/wind_sweep.yaml``), one line per law.

A parameter is swept when the batch swept it (``dist: grid``: each run's ``params["grid"]``
names them) and it takes between 2 and ``MAX_LEVELS`` values over the completed runs; a
randomly drawn parameter is never a sweep (the wind speed is preferred when it qualifies).
The runs of each (law, value) cell are summarised by their verdicts and the 10th, 50th and 90th
percentiles of each metric over the finite values; the figure draws the median with the
10-90 % band. Runs without a dispersed law are one line, ``all runs``.
"""

from __future__ import annotations

import math
from collections import Counter

import numpy as np

from tracker.batch.rows import metric, verdict

MAX_LEVELS = 12
PREFERRED = "wind_speed_mps"
TABLE_METRICS = ("rms_pos_err_m", "rms_path_err_m", "max_along_err_m", "max_pos_err_m")
FIGURE_METRICS = (
    ("rms_pos_err_m", "rms position error [m]"),
    ("rms_path_err_m", "rms path error [m]"),
)
ALL_RUNS = "all runs"


def _num(x) -> float | None:
    if isinstance(x, bool) or not isinstance(x, int | float) or not math.isfinite(x):
        return None
    return float(x)


def _law(row: dict) -> str:
    law = (row.get("params") or {}).get("law")
    return law if isinstance(law, str) else ALL_RUNS


def swept_parameter(rows: list[dict]) -> str | None:
    """The swept parameter of the completed runs (module docstring), None without one."""
    levels: dict[str, set[float]] = {}
    for r in rows:
        if r.get("status") != "completed":
            continue
        params = r.get("params") or {}
        for k in params.get("grid") or ():
            if (x := _num(params.get(k))) is not None:
                levels.setdefault(k, set()).add(x)
    swept = sorted(k for k, v in levels.items() if 2 <= len(v) <= MAX_LEVELS)
    if not swept:
        return None
    return PREFERRED if PREFERRED in swept else swept[0]


def sweep_table(rows: list[dict], param: str) -> list[dict]:
    """One entry per (law, value) over every row with that value (failed runs counted)."""
    cells: dict[tuple[str, float], list[dict]] = {}
    for r in rows:
        x = _num((r.get("params") or {}).get(param))
        if x is not None:
            cells.setdefault((_law(r), x), []).append(r)
    out = []
    for (law, x), group in sorted(cells.items()):
        done = [r for r in group if r.get("status") == "completed"]
        entry = {
            "law": law,
            param: x,
            "runs": len(group),
            "completed": len(done),
            "tracking": dict(Counter(verdict(r) for r in group)),
        }
        for m in TABLE_METRICS:
            v = np.array([y for r in done if (y := metric(r, m)) is not None], float)
            q = np.percentile(v, [10, 50, 90]).tolist() if v.size else [None] * 3
            entry[m] = {"n": int(v.size), "p10": q[0], "p50": q[1], "p90": q[2]}
        out.append(entry)
    return out


def print_sweep(param: str, table: list[dict]) -> None:
    """The sweep table: per law and value, verdicts and p50 [p10, p90] of each metric."""

    def cell(d: dict) -> str:
        if d["p50"] is None:
            return "-"
        return f"{d['p50']:.3g} [{d['p10']:.3g}, {d['p90']:.3g}]"

    print(f"sweep over {param}: p50 [p10, p90]")
    head = ["law", param, "runs", "converged/late/not/lost", *TABLE_METRICS]
    print(" | ".join(head))
    for e in table:
        t = e["tracking"]
        verdicts = "/".join(
            str(t.get(v, 0)) for v in ("converged", "late", "not_converged", "lost")
        )
        row = [e["law"], f"{e[param]:g}", str(e["runs"]), verdicts]
        print(" | ".join(row + [cell(e[m]) for m in TABLE_METRICS]))


def sweep_figure(plt, param: str, table: list[dict]):
    """The rms position and path errors against ``param``, one line per law, 10-90 % bands."""
    from matplotlib.ticker import FuncFormatter  # here: matplotlib is slow to import

    plain = FuncFormatter(lambda v, _: f"{v:g}")

    fig, axes = plt.subplots(1, len(FIGURE_METRICS), figsize=(12, 4.5), squeeze=False)
    laws = sorted({e["law"] for e in table})
    for ax, (m, label) in zip(axes[0], FIGURE_METRICS, strict=True):
        ax.set(xlabel=param, ylabel=label)
        ax.grid(alpha=0.3, which="both")
        if not any(e[m]["p50"] is not None for e in table):
            ax.text(0.5, 0.5, "no finite values", ha="center", transform=ax.transAxes)
            continue
        for i, law in enumerate(laws):
            pts = [(e[param], e[m]) for e in table if e["law"] == law and e[m]["p50"] is not None]
            if not pts:
                continue
            x = [p for p, _ in pts]
            color = f"C{i}"
            ax.plot(x, [d["p50"] for _, d in pts], "o-", color=color, label=f"{law} (median)")
            lo, hi = [d["p10"] for _, d in pts], [d["p90"] for _, d in pts]
            ax.fill_between(x, lo, hi, color=color, alpha=0.2, label=f"{law} 10-90 %")
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(plain)
        ax.yaxis.set_minor_formatter(plain)
        ax.legend(fontsize=8)
    n = sum(e["runs"] for e in table)
    cells = len(laws) * len({e[param] for e in table})
    fig.suptitle(f"{n} runs, {len(laws)} law(s) x {cells // len(laws)} values of {param}")
    fig.tight_layout()
    return fig
