"""Batch throughput: runs per minute with --jobs 1 and --jobs 2 on montecarlo_fig5 (500 s
runs), the time a 1000-run Monte-Carlo with --jobs 2 would take at that rate, and the per-run
overhead (worker start, airframe load, trim) as a fraction of a run.

    python tools/bench_batch.py [--runs-per-job 2]   (--runs-per-job 50: the 1000-run figure
                                                       extrapolated from 100 runs)
Prints its figures; asserts nothing.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from tracker.batch.runner import Job, plan, run_batch, run_one

ROOT = Path(__file__).resolve().parents[1]

SCENARIO = ROOT / "scenarios" / "montecarlo_fig5.yaml"


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs-per-job", type=int, default=2)
    args = p.parse_args()
    rates = {}
    with tempfile.TemporaryDirectory() as tmp:
        for jobs in (1, 2):
            n = args.runs_per_job * jobs
            t0 = time.perf_counter()
            run_batch(
                SCENARIO, Path(tmp) / f"j{jobs}", runs=n, jobs=jobs, logs="none", progress=False
            )
            rates[jobs] = n / (time.perf_counter() - t0) * 60.0
        # per-run overhead inside a worker: airframe load + trim + log set-up, and a fresh
        # process's imports, against the whole run
        job: Job = plan(SCENARIO, Path(tmp) / "o", 1, None, "none", []).jobs[0]
        t0 = time.perf_counter()
        import subprocess

        subprocess.run(
            [
                sys.executable,
                "-c",
                "import tracker.batch.runner, tracker.flight.run, aircraft.trim",
            ],
            check=True,
        )
        spawn_s = time.perf_counter() - t0
        rows = [run_one(job) for _ in range(4)]  # the first is cold (one-time imports)
    cold_setup_s = rows[0]["setup_s"]
    run_s = statistics.median(r["wall_s"] for r in rows[1:])
    setup_s = statistics.median(r["setup_s"] for r in rows[1:])
    print("batch throughput, montecarlo_fig5 (500 s simulated per run), logs none")
    print(f"  jobs 1: {rates[1]:.2f} runs/min")
    print(f"  jobs 2: {rates[2]:.2f} runs/min  ({rates[2] / rates[1]:.2f}x jobs 1)")
    print(
        f"  1000 runs with --jobs 2: {1000 / rates[2]:.1f} min, extrapolated from "
        f"{2 * args.runs_per_job} runs"
    )
    print(
        f"  one run: {run_s:.2f} s wall, of which airframe load + trim + set-up {setup_s:.2f} s "
        f"({setup_s / run_s:.1%})"
    )
    print(f"  a worker's first run also imports JSBSim and the loop: set-up {cold_setup_s:.2f} s")
    print(
        f"  worker start (fresh interpreter + imports, once per worker): {spawn_s:.2f} s "
        f"({spawn_s / run_s:.1%} of one run; amortised over the runs a worker takes)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
