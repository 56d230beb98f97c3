"""Benchmark: a fleet of N vehicles in one process against one vehicle's flight.

``uavtrack-sim bench --vehicles N [--seconds S]``: (a) one vehicle of ``low2010_auto`` (JSBSim,
its Python autopilot, the paper's law, the paper's noise) flown by ``run_loop``; (f) N such
vehicles on circles 3 km apart flown in lock-step by ``tracker.sim.fleet`` with the
virtual-time coordination over a complete graph (2 Hz, 0.2 s delay, 20 % loss). No log in
either: the cost of the loop itself. Interleaved (a, f, a, f, ...) and repeated; the best of
the repeats (interference only ever slows one) gives the wall time per vehicle-second of each
and their ratio, f/a: what flying together costs beyond flying alone. Also the fleet's
whole wall time for N x S vehicle-seconds, set-up (N trims) apart. Nothing asserts a time.
"""

from __future__ import annotations

import copy
import time

ROOT_SCENARIO = "low2010_auto.yaml"
SPACING_M = 3000.0  # between the vehicles' circles (radius 500 m): they never meet


def _raw(seconds: float) -> dict:
    from tracker.bench.closed_loop import SCENARIO
    from tracker.config import read_config_mapping

    raw = read_config_mapping(SCENARIO, "scenario")
    raw.update(duration_s=seconds, t_settle_s=0.0)
    return raw


def fleet_raw(n: int, seconds: float) -> dict:
    raw = _raw(seconds)
    start = raw["trajectory"].get("start", {})
    vehicles = []
    for i in range(n):
        traj = copy.deepcopy(raw["trajectory"])
        traj["start"] = {**start, "x_m": SPACING_M * (i % 4), "y_m": SPACING_M * (i // 4)}
        vehicles.append({"id": f"uav{i + 1}", "trajectory": traj})
    raw["vehicles"] = vehicles
    raw["coordination"] = {"kind": "virtual_time", "rate_hz": 2, "delay_s": 0.2, "loss": 0.2}
    return raw


def _single(seconds: float) -> float:
    """Wall seconds of one vehicle's loop over ``seconds`` of flight."""
    from tracker.sim.build import build
    from tracker.sim.scenario import Scenario

    scn = Scenario.model_validate(_raw(seconds))
    b = build(scn)
    t0 = time.perf_counter()
    b.fly(scn.n_ticks)
    return time.perf_counter() - t0


def _fleet(n: int, seconds: float) -> tuple[float, float]:
    """(wall seconds of the fleet's loop, of its set-up) for n vehicles."""
    from tracker.sim.fleet import build_fleet, fly_fleet
    from tracker.sim.scenario import Scenario

    t0 = time.perf_counter()
    scn = Scenario.model_validate(fleet_raw(n, seconds))
    fl = build_fleet(scn)
    t1 = time.perf_counter()
    fly_fleet(fl, scn.n_ticks)
    return time.perf_counter() - t1, t1 - t0


def bench_fleet(n: int, seconds: float, repeats: int) -> dict:
    singles, fleets, setups = [], [], []
    for _ in range(repeats):
        singles.append(_single(seconds))
        f, s = _fleet(n, seconds)
        fleets.append(f)
        setups.append(s)
    per_single = min(singles) / seconds
    per_fleet = min(fleets) / (n * seconds)
    return {
        "vehicles": n,
        "sim_seconds": seconds,
        "repeats": repeats,
        "single_wall_per_vehicle_s": per_single,
        "fleet_wall_per_vehicle_s": per_fleet,
        "ratio": per_fleet / per_single,
        "fleet_loop_wall_s": min(fleets),
        "fleet_setup_wall_s": min(setups),
        "median_ratio": sorted(f / (n * s) for f, s in zip(fleets, singles, strict=True))[
            repeats // 2
        ],
    }


def print_fleet(r: dict) -> None:
    n, s = r["vehicles"], r["sim_seconds"]
    print(f"fleet of {n} x {s:g} s (low2010_auto vehicles, virtual_time, no log), best of "
          f"{r['repeats']}:")  # fmt: skip
    print(
        f"  one vehicle alone     {1000 * r['single_wall_per_vehicle_s']:.3f} ms per vehicle-second"
    )
    print(
        f"  in the fleet          {1000 * r['fleet_wall_per_vehicle_s']:.3f} ms per vehicle-second"
    )
    print(
        f"  ratio fleet / alone   {r['ratio']:.3f}  (median of the repeats {r['median_ratio']:.3f})"
    )
    print(f"  the fleet's loop      {r['fleet_loop_wall_s']:.2f} s wall for {n} x {s:g} s "
          f"(+ {r['fleet_setup_wall_s']:.2f} s set-up: {n} trims)")  # fmt: skip


def add_arguments(p) -> None:
    from tracker.bench import bounded

    p.add_argument(
        "--vehicles",
        type=bounded(int, 1, 64),
        help="benchmark a fleet of N vehicles against one alone (tracker.bench.fleet_cost)",
    )


def run(args) -> int:
    import json

    res = bench_fleet(args.vehicles, args.seconds, args.repeats)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print_fleet(res)
    return 0
