"""The testbench from Python, notebook style: fly a scenario, plot it, compare two laws.

    python examples/python_api.py                  # the full 120 s flights
    python examples/python_api.py --duration-s 20 --runs 1  # short (the test suite's)

Writes into ``--out`` (default: runs/python_api): fly.png (the flown path over the reference
and the bank angle, from the log's topics), compare.png, and the compare folder. The same
steps, explained, are in docs/guide/python_api.md.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed; in a notebook, leave this out
import matplotlib.pyplot as plt

import tracker

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "low2010_auto.yaml"


def fly_and_plot(duration_s: float, out: Path) -> tracker.Flight:
    """One flight in memory (no file written), its path and bank angle drawn from the log."""
    scn = tracker.load_scenario(SCENARIO, {"duration_s": duration_s, "t_settle_s": duration_s / 2})
    flight = tracker.fly(scn, seed=3)
    print(
        f"{flight.summary.scenario}: tracking {flight.tracking}, "
        f"rms position error {flight.metrics['rms_pos_err_m']:.2f} m"
    )
    ref, state = flight.topic("/tracker"), flight.topic("/aircraft/state")
    fig, (path, bank) = plt.subplots(1, 2, figsize=(11, 4.5))
    path.plot(ref["y_r_m"], ref["x_r_m"], "k--", lw=1, label="reference")
    path.plot(state["y_m"], state["x_m"], lw=1.2, label="flown")
    path.set(xlabel="east [m]", ylabel="north [m]", aspect="equal", title="path")
    path.legend()
    bank.plot(state["t_s"], state["phi_rad"], lw=0.8, label="phi")
    bank.plot(state["t_s"], state["bank_cmd_rad"], lw=0.8, label="phi_c")
    bank.set(xlabel="t [s]", ylabel="bank [rad]", title="bank angle and its command")
    bank.legend()
    fig.tight_layout()
    fig.savefig(out / "fly.png", dpi=80)
    plt.close(fig)
    return flight


def compare_two_laws(duration_s: float, runs: int, out: Path) -> tracker.Comparison:
    """low2010 and npfg on the same runs (the same seeds), one row per (law, run)."""
    scn = tracker.load_scenario(SCENARIO, {"duration_s": duration_s, "t_settle_s": duration_s / 2})
    c = tracker.compare(scn, laws=["low2010", "npfg"], runs=runs, jobs=2, out=out / "compare")
    df = c.to_pandas()
    print(df[["law", "idx", "tracking", "rms_pos_err_m", "rms_path_err_m"]].to_string(index=False))
    fig, ax = plt.subplots(figsize=(6, 4))
    for law, rows in df.groupby("law", sort=False):
        ax.plot(rows["idx"], rows["rms_pos_err_m"], "o-", label=law)
    ax.set(xlabel="run", ylabel="rms position error [m]", title="two laws, the same runs")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "compare.png", dpi=80)
    plt.close(fig)
    return c


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration-s", type=float, default=120.0, help="sim time per flight, s")
    p.add_argument("--runs", type=int, default=2, help="runs per law in the comparison")
    p.add_argument("--out", type=Path, default=Path("runs/python_api"), help="output folder")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    fly_and_plot(args.duration_s, args.out)
    compare_two_laws(args.duration_s, args.runs, args.out)
    print(f"wrote {args.out / 'fly.png'} and {args.out / 'compare.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
