"""Benchmark: a fleet of N vehicles in one process against one vehicle's flight.

``uavtrack-sim bench --vehicles N [--seconds S]``: (a) one vehicle of ``low2010_auto`` (JSBSim,
its Python autopilot, the paper's law, the paper's noise) flown by ``run_loop``; (f) N such
vehicles on circles 3 km apart flown in lock-step by ``tracker.sim.fleet`` with the
virtual-time coordination over a complete graph (2 Hz, 0.2 s delay, 20 % loss). No log in
either: the cost of the loop itself. Interleaved (a, f, a, f, ...) and repeated; the best of
the repeats (interference only ever slows one) gives the time per vehicle-second of each and
their ratio, f/a: what flying together costs beyond flying alone, in wall time and in this
process's CPU time (which other processes on a loaded machine do not inflate; the 1-minute
load average is printed). Also the fleet loop's whole time for N x S vehicle-seconds, set-up
(N trims) apart. Nothing asserts a time.
"""

from __future__ import annotations

import copy
import os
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


def _timed(fn) -> tuple[float, float]:
    """(wall, CPU) seconds of ``fn()``: the CPU time of this process is what a loaded machine
    (other processes on its cores) does not inflate."""
    w0, c0 = time.perf_counter(), time.process_time()
    fn()
    return time.perf_counter() - w0, time.process_time() - c0


def _single(seconds: float) -> tuple[float, float]:
    """(wall, CPU) seconds of one vehicle's loop over ``seconds`` of flight."""
    from tracker.sim.build import build
    from tracker.sim.scenario import Scenario

    scn = Scenario.model_validate(_raw(seconds))
    b = build(scn)
    return _timed(lambda: b.fly(scn.n_ticks))


def _fleet(n: int, seconds: float) -> tuple[tuple[float, float], float]:
    """((wall, CPU) seconds of the fleet's loop, wall seconds of its set-up) for n vehicles."""
    from tracker.sim.fleet import build_fleet, fly_fleet
    from tracker.sim.scenario import Scenario

    t0 = time.perf_counter()
    scn = Scenario.model_validate(fleet_raw(n, seconds))
    fl = build_fleet(scn)
    t1 = time.perf_counter()
    return _timed(lambda: fly_fleet(fl, scn.n_ticks)), t1 - t0


def bench_fleet(n: int, seconds: float, repeats: int) -> dict:
    singles, fleets, setups = [], [], []
    for _ in range(repeats):
        singles.append(_single(seconds))
        f, s = _fleet(n, seconds)
        fleets.append(f)
        setups.append(s)
    out = {"vehicles": n, "sim_seconds": seconds, "repeats": repeats}
    for i, clock in enumerate(("wall", "cpu")):
        one = min(x[i] for x in singles) / seconds
        many = min(x[i] for x in fleets) / (n * seconds)
        out[f"single_{clock}_per_vehicle_s"] = one
        out[f"fleet_{clock}_per_vehicle_s"] = many
        out[f"ratio_{clock}"] = many / one
        out[f"fleet_loop_{clock}_s"] = min(x[i] for x in fleets)
    out["fleet_setup_wall_s"] = min(setups)
    out["load_average_1min"] = os.getloadavg()[0]
    return out


def print_fleet(r: dict) -> None:
    n, s = r["vehicles"], r["sim_seconds"]
    load = f"load average {r['load_average_1min']:.1f} on {os.cpu_count()} cores"
    print(f"fleet of {n} x {s:g} s (low2010_auto vehicles, virtual_time, no log), best of "
          f"{r['repeats']}, {load}:")  # fmt: skip
    print("                        wall                CPU (this process)")
    for what, key in (("one vehicle alone", "single"), ("in the fleet", "fleet")):
        w, c = 1000 * r[f"{key}_wall_per_vehicle_s"], 1000 * r[f"{key}_cpu_per_vehicle_s"]
        print(f"  {what:20s}  {w:7.3f} ms/vehicle-s   {c:7.3f} ms/vehicle-s")
    print(f"  ratio fleet / alone   {r['ratio_wall']:7.3f}             {r['ratio_cpu']:7.3f}")
    print(f"  the fleet's loop      {r['fleet_loop_wall_s']:7.2f} s            "
          f"{r['fleet_loop_cpu_s']:7.2f} s   for {n} x {s:g} s "
          f"(+ {r['fleet_setup_wall_s']:.2f} s set-up: {n} trims)")  # fmt: skip


def add_arguments(p) -> None:
    from tracker.bench import bounded

    p.add_argument(
        "--vehicles",
        type=bounded(int, 1, 64),
        help="benchmark a fleet of N vehicles against one alone (tracker.bench.fleet_cost; "
        "default: none)",
    )


def run(args) -> int:
    import json

    res = bench_fleet(args.vehicles, args.seconds, args.repeats)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print_fleet(res)
    return 0
