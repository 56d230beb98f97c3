"""The arrival spread of a fleet scenario against packet loss and delay, by batch sweeps.

    python tools/fleet_figure.py scenarios/rendezvous_4.yaml --runs 3 --out runs/fleet_sweep \
        --png docs/img/fleet_spread.png

For each kind (none, virtual_time) and each loss (0-60 %, at 0.2 s delay) and delay (0-1 s, at
20 % loss) one ``uavtrack-sim batch`` of ``--runs`` runs (each its own seed: the batch's
``run_seed``) is flown into ``OUT/<kind>_loss<L>_delay<D>/results.sqlite`` (resumable: a batch
already there only flies what is missing); the figure shows each point's median and largest
``arrival_spread_s`` from those rows, and the table is printed.
"""

from __future__ import annotations

import argparse
import json
import sqlite3
import sys
from pathlib import Path

LOSSES = (0.0, 0.2, 0.4, 0.6)
DELAYS_S = (0.0, 0.2, 0.5, 1.0)
KINDS = ("none", "virtual_time")


def _batch(scenario: str, out: Path, runs: int, kind: str, loss: float, delay_s: float) -> list:
    from tracker.cli.main import main

    d = out / f"{kind}_loss{loss:g}_delay{delay_s:g}"
    sets = [f"coordination.kind={kind}", f"coordination.loss={loss}"]
    sets += [f"coordination.delay_s={delay_s}"]
    args = ["batch", scenario, "--runs", str(runs), "--out", str(d), "--quiet"]
    for s in sets:
        args += ["--set", s]
    if main(args) != 0:
        raise SystemExit(f"the batch {d} failed")
    rows = sqlite3.connect(d / "results.sqlite").execute("select metrics from runs").fetchall()
    return [json.loads(m)["arrival_spread_s"] for (m,) in rows if m]


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario")
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--out", default="runs/fleet_sweep")
    p.add_argument("--png", default="fleet_spread.png")
    a = p.parse_args(argv)
    out = Path(a.out)
    points = {}  # (kind, axis, value) -> spreads
    for kind in KINDS:
        for loss in LOSSES:
            points[kind, "loss", loss] = _batch(a.scenario, out, a.runs, kind, loss, 0.2)
        for delay in DELAYS_S:
            points[kind, "delay", delay] = (
                points[kind, "loss", 0.2]
                if delay == 0.2
                else _batch(a.scenario, out, a.runs, kind, 0.2, delay)
            )
    print("kind          axis   value  runs  median_s   max_s")
    for (kind, axis, v), s in points.items():
        s = sorted(x for x in s if x is not None)
        med = s[len(s) // 2] if s else float("nan")
        top = max(s, default=float("nan"))
        print(f"{kind:12s}  {axis:5s}  {v:5.2f}  {len(s):4d}  {med:8.3f}  {top:6.3f}")
    _draw(points, Path(a.png), a.runs)
    return 0


def _draw(points: dict, png: Path, runs: int) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharey=True)
    for ax, axis, values, label in (
        (axes[0], "loss", LOSSES, "packet loss (delay 0.2 s)"),
        (axes[1], "delay", DELAYS_S, "delay [s] (loss 20 %)"),
    ):
        for kind, colour in zip(KINDS, ("tab:orange", "tab:blue"), strict=True):
            med, top = [], []
            for v in values:
                s = sorted(x for x in points[kind, axis, v] if x is not None)
                med.append(s[len(s) // 2] if s else float("nan"))
                top.append(max(s, default=float("nan")))
            ax.plot(values, med, "o-", color=colour, label=f"{kind} (median)")
            ax.plot(values, top, "v:", color=colour, label=f"{kind} (largest)")
        ax.set_xlabel(label)
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("arrival spread [s]")
    axes[0].legend(fontsize=7)
    fig.suptitle(f"rendezvous_4: arrival spread, {runs} seeds per point", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
