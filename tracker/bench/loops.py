"""The bench's measured loops (``tracker.bench.closed_loop``): bare JSBSim, and the closed loop of
``low2010_auto`` with or without the MCAP log, each timed in wall and in this process's CPU."""

from __future__ import annotations

import time
from pathlib import Path

from aircraft import DEFAULT_AIRCRAFT

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "low2010_auto.yaml"

# steps per second of this process's CPU time (a, b, c, c with the EKF): what other processes
# on a loaded machine do not inflate; the MCAP writer's work, in its own process, is not in it
CPU: dict[str, list[float]] = {"a": [], "b": [], "c": [], "c_ekf": []}


def bare(seconds: float) -> float:
    from aircraft.jsbsim_plant import JSBSimPlant
    from aircraft.trim import trim

    plant = JSBSimPlant(DEFAULT_AIRCRAFT)
    r = trim(plant, 25.0, 300.0)
    plant.command(r.throttle, r.elevator, r.aileron, r.rudder)
    n = round(seconds * 120)
    run = plant.fdm.run
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(n):
        run()
    CPU["a"].append(n / (time.process_time() - c0))
    return n / (time.perf_counter() - t0)


def profile_at(rate_hz: float, tmp: Path) -> Path:
    """A copy of the aerosonde autopilot profile running at ``rate_hz``."""
    import yaml

    from autopilot.profile import profile_path

    raw = yaml.safe_load(profile_path(DEFAULT_AIRCRAFT).read_text())
    raw["rate_hz"] = rate_hz
    path = tmp / f"autopilot_{rate_hz:g}hz.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def loop(
    seconds: float,
    aircraft: str = DEFAULT_AIRCRAFT,
    log_dir: Path | None = None,
    profile: Path | None = None,
    overrides: tuple[tuple[str, object], ...] = (),
    cpu_key: str | None = None,
):
    from tracker.log.writer import McapLogger
    from tracker.sim.build import build
    from tracker.sim.scenario import load_scenario

    ov = [("duration_s", seconds), ("t_settle_s", 0.0), ("aircraft", aircraft)]  # no metrics
    if profile is not None:
        ov.append(("profile", str(profile)))
    ov += overrides
    scn = load_scenario(SCENARIO, ov)
    b = build(scn)
    observers = []
    if log_dir is not None:
        r = scn.rates
        observers.append(
            McapLogger(
                log_dir / "bench.mcap",
                r.sim_hz,
                1,
                round(r.sim_hz / scn.log.pose_hz),
                scn.altitude_m,
            )
        )
    for o in observers:
        o.wait_ready()  # the writer's start-up is a fixed cost, not a per-step one
    t0, c0 = time.perf_counter(), time.process_time()
    b.fly(scn.n_ticks, observers)
    for o in observers:
        o.close()  # counted: the log is done when the writer has finalised the file
    dt = time.perf_counter() - t0
    if cpu_key is not None:
        CPU[cpu_key].append(scn.n_ticks / (time.process_time() - c0))
    size = (log_dir / "bench.mcap").stat().st_size if log_dir is not None else 0
    return scn.n_ticks / dt, size / seconds
