"""Arrival spread of a fleet scenario over seeds, for each coordination kind and network.

    python tools/fleet_sweep.py scenarios/rendezvous_4.yaml --seeds 1-10 \
        --set coordination.loss=0.2 --set coordination.delay_s=0.2

prints one row per (kind, seed): the arrival spread, the coordination error, the verdict and
the largest rms path error, then the worst spread per kind and, with both kinds, the largest
ratio of a vehicle's rms path error coordinated to the same vehicle's uncoordinated (same
seed). Every flight is a real one (JSBSim for a JSBSim scenario), one after another.
"""

from __future__ import annotations

import argparse
import sys
import time

from tracker.flight.run import run_scenario
from tracker.sim.scenario import load_scenario, parse_overrides


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario")
    p.add_argument("--seeds", default="1-10", help="first-last")
    p.add_argument("--set", action="append", default=[], help="dotted.key=value")
    p.add_argument("--kinds", default="virtual_time,none")
    a = p.parse_args(argv)
    first, last = (int(x) for x in a.seeds.split("-"))
    worst: dict[str, float] = {}
    paths: dict[tuple[str, int], dict[str, float]] = {}
    print("kind          seed  spread_s  coord_rms_s  verdict          max_rms_path_m  wall_s")
    for kind in a.kinds.split(","):
        for seed in range(first, last + 1):
            sets = parse_overrides([*a.set, f"coordination.kind={kind}", f"seed={seed}"])
            scn = load_scenario(a.scenario, sets)
            t0 = time.perf_counter()
            f = run_scenario(scn, None, progress=False).summary
            fm = f.fleet
            spread = fm.arrival_spread_s if fm.arrival_spread_s is not None else float("inf")
            worst[kind] = max(worst.get(kind, 0.0), spread)
            paths[kind, seed] = {v.id: v.metrics.rms_path_err_m for v in f.vehicles if v.metrics}
            path = max(paths[kind, seed].values())
            print(
                f"{kind:12s}  {seed:4d}  {spread:8.3f}  {fm.coordination_rms_s:11.3f}  "
                f"{fm.verdict:15s}  {path:14.2f}  {time.perf_counter() - t0:6.1f}",
                flush=True,
            )
    for kind, s in worst.items():
        print(f"worst arrival spread, {kind}: {s:.3f} s")
    ratios = [
        (c / paths["none", seed][v], seed, v)
        for (kind, seed), row in paths.items()
        if kind == "virtual_time" and ("none", seed) in paths
        for v, c in row.items()
    ]
    if ratios:
        r, seed, v = max(ratios)
        print(f"largest rms path error coordinated / alone: {r:.3f} ({v}, seed {seed})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
