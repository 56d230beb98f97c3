"""Benchmark: the closed loop against bare JSBSim on the same airframe, in one process.

(a) bare JSBSim: trim, then ``run()`` in a tight loop;  (b) the full closed loop of
``low2010_auto`` without logging;  (c) the same with the MCAP log (and again with the
navigation EKF);  plus the kinematic aircraft, the autopilot at 40 Hz and (b) with the EKF
(``tracker.bench.nav_cost``).
Interleaved (a, b, c, k, a, b, c, k, ...) and repeated. On a shared machine
interference only ever slows a repeat, so the rates are the best of the repeats and b/a, c/a
their ratios; the median of each repeat's own ratio is printed beside them. Also: MCAP bytes
per simulated second, the peak RSS of this process, the time from process start to the first
simulated step and its phases (``tracker.bench.start_up``), whole runs end to end
(``tracker.bench.end_to_end``: the marginal cost per simulated second against bare JSBSim,
the fixed cost, the share after the flight, and the peak RSS of each process of a 500 s run:
the flight, the MCAP writer, the fig5 helper, each its own, see ``tracker.peak_rss``), and a
fixed Python loop's time to read it all against. Nothing here asserts a time: the figures
are printed.
"""

from __future__ import annotations

import json
import math
import os
import statistics
import tempfile
import time
from pathlib import Path

from aircraft import DEFAULT_AIRCRAFT
from tracker import peak_rss
from tracker.bench import EXTRA, bounded, end_to_end, loops, nav_cost, start_up

SCENARIO = loops.SCENARIO
FAST_AUTOPILOT_HZ = 40.0  # shows what the Python autopilot's rate costs


def _end_to_end_s(duration_s: float) -> tuple[float, dict[str, float]]:
    """(wall s, {process: its own peak RSS in MB}) of ``uavtrack-sim run`` flying
    low2010_auto in a fresh process: the flight and its helpers (the MCAP writer, fig5).
    Each reads its own VmHWM as it exits (``tracker.peak_rss``): ``ru_maxrss`` of a child
    would carry this process's peak over."""
    r = end_to_end.timed_run(duration_s)
    return r["wall_s"], r["peaks_mb"]


def bench(seconds: float = 500.0, repeats: int = 7, long_run: bool = False) -> dict:
    os.environ.setdefault("MPLCONFIGDIR", tempfile.mkdtemp())
    for xs in loops.CPU.values():
        xs.clear()
    a, b, c, c_ekf, k, bytes_per_s, b_fast = [], [], [], [], [], [], []
    b_ekf: dict[str, list[float]] = {name: [] for name in nav_cost.EKF}
    with tempfile.TemporaryDirectory() as tmp:
        fast = loops.profile_at(FAST_AUTOPILOT_HZ, Path(tmp))
        for _ in range(repeats):
            a.append(loops.bare(seconds))
            b.append(loops.loop(seconds, cpu_key="b")[0])
            steps, bps = loops.loop(seconds, log_dir=Path(tmp), cpu_key="c")
            c.append(steps)
            bytes_per_s.append(bps)
            ekf = nav_cost.EKF["ekf"]
            c_ekf.append(loops.loop(seconds, log_dir=Path(tmp), overrides=ekf, cpu_key="c_ekf")[0])
            b_fast.append(loops.loop(seconds, profile=fast)[0])
            for name, overrides in nav_cost.EKF.items():
                b_ekf[name].append(loops.loop(seconds, overrides=overrides)[0])
            k.append(loops.loop(seconds, aircraft="kinematic")[0])
    med, cpu = statistics.median, loops.CPU

    def ratio(xs: list[float]) -> float:
        """Best against best: on a shared machine interference only ever slows a repeat."""
        return max(xs) / max(a)

    def paired(xs: list[float]) -> float:
        """The median of each repeat's own ratio (neighbours in time), for comparison."""
        return med(x / y for x, y in zip(xs, a, strict=True))

    res = {
        "python_loop_5M_s": _python_loop_s(),
        "sim_seconds_per_repeat": seconds,
        "repeats": repeats,
        "autopilot_hz": _autopilot_hz(),
        "bare_jsbsim_steps_per_s": max(a),
        "loop_no_log_steps_per_s": max(b),
        "loop_mcap_steps_per_s": max(c),
        "kinematic_steps_per_s": max(k),
        "ratio_b_over_a": ratio(b),
        "ratio_c_over_a": ratio(c),
        "loop_mcap_ekf_steps_per_s": max(c_ekf),
        "ratio_c_ekf_over_a": ratio(c_ekf),
        "ratio_b_over_a_autopilot_fast": ratio(b_fast),
        **(nav_cost.ratios(b_ekf, b, a) | _path_cost().result()),
        **{f"ratio_{k}_over_a_cpu": max(cpu[k]) / max(cpu["a"]) for k in ("b", "c", "c_ekf")},
        "ratio_b_over_a_paired_median": paired(b),
        "ratio_c_over_a_paired_median": paired(c),
        "mcap_bytes_per_sim_s": med(bytes_per_s),  # the same every repeat (same seed)
        "peak_rss_mb_this_process": _mb(peak_rss.peak_rss_kb()),
        **start_up.first_step(SCENARIO),
    }
    res.update(end_to_end.end_to_end(max(a)))  # the 500 s and 1500 s runs, end to end
    if long_run:
        wall, peaks = _end_to_end_s(5000.0)
        res["end_to_end_5000s_wall_s"] = wall
        res["end_to_end_5000s_peak_rss_mb"] = peaks  # each process its own
    for measure, _rows in EXTRA:  # figures other parts of the package add (tracker.bench)
        res.update(measure(res))
    return res


def _mb(kb: int | None) -> float:
    return math.nan if kb is None else kb / 1024


def _python_loop_s(n: int = 5_000_000) -> float:
    """Wall time of a fixed pure-Python loop: how fast this machine runs Python right now (a
    shared machine varies by 2-3x), to read the other figures against."""
    t0 = time.perf_counter()
    x = 0
    for i in range(n):
        x += i
    return time.perf_counter() - t0


def _autopilot_hz() -> float:
    from autopilot.profile import load_profile, profile_path

    return load_profile(profile_path(DEFAULT_AIRCRAFT)).rate_hz


def print_report(res: dict) -> None:
    print(
        f"closed loop vs bare JSBSim on aerosonde ({res['repeats']} interleaved repeats of "
        f"{res['sim_seconds_per_repeat']:g} s simulated, the best of each; autopilot at "
        f"{res['autopilot_hz']:g} Hz)"
    )
    rows = [
        ("(a) bare JSBSim run()", f"{res['bare_jsbsim_steps_per_s']:,.0f} steps/s"),
        ("(b) closed loop, no log", f"{res['loop_no_log_steps_per_s']:,.0f} steps/s"),
        ("(c) closed loop + MCAP", f"{res['loop_mcap_steps_per_s']:,.0f} steps/s"),
        ("kinematic aircraft loop", f"{res['kinematic_steps_per_s']:,.0f} steps/s"),
        (
            "b/a",
            f"{res['ratio_b_over_a']:.3f} (paired: {res['ratio_b_over_a_paired_median']:.3f})",
        ),
        (
            "c/a",
            f"{res['ratio_c_over_a']:.3f} (paired: {res['ratio_c_over_a_paired_median']:.3f})",
        ),
        ("c/a with the EKF, a fix every sample", f"{res['ratio_c_ekf_over_a']:.3f}"),
        (
            "the same in this process's CPU time",
            f"b/a {res['ratio_b_over_a_cpu']:.3f}, c/a {res['ratio_c_over_a_cpu']:.3f}, "
            f"c/a with the EKF {res['ratio_c_ekf_over_a_cpu']:.3f} (not the writer's process)",
        ),
        (
            f"b/a, autopilot at {FAST_AUTOPILOT_HZ:g} Hz",
            f"{res['ratio_b_over_a_autopilot_fast']:.3f}",
        ),
        *(nav_cost.rows(res) + _path_cost().rows(res)),
        ("MCAP bytes per simulated s", f"{res['mcap_bytes_per_sim_s']:,.0f}"),
        ("peak RSS (this process)", f"{res['peak_rss_mb_this_process']:.0f} MB"),
        ("process start -> first step", start_up.text(res)),
        ("machine: 5M-step Python loop", f"{res['python_loop_5M_s']:.2f} s"),
        *end_to_end.rows(res),
    ]
    for seconds_run in (500, 1500, 5000):
        if f"end_to_end_{seconds_run}s_wall_s" in res:
            peaks = res[f"end_to_end_{seconds_run}s_peak_rss_mb"]
            each = ", ".join(f"{role} {mb:.0f} MB" for role, mb in peaks.items()) or "not measured"
            rows.append(
                (
                    f"{seconds_run} s low2010_auto end to end",
                    f"{res[f'end_to_end_{seconds_run}s_wall_s']:.2f} s wall; "
                    f"peak RSS of each process: {each}",
                )
            )
    rows += [row for _measure, more in EXTRA for row in more(res)]
    w = max(len(r[0]) for r in rows)
    for name, value in rows:
        print(f"  {name:<{w}}  {value}")


def main(argv: list[str] | None = None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="bench", description=__doc__.splitlines()[0])
    add_arguments(p)
    return run(p.parse_args(argv))


def add_arguments(p) -> None:
    p.add_argument(
        "--seconds",
        type=bounded(float, 1.0, 36_000),  # below 1 s a rate is noise (and may be 0)
        default=500.0,
        help="simulated seconds per repeat, s (default: 500, low2010_auto's)",
    )
    p.add_argument(
        "--repeats",
        type=bounded(int, 1, 1000),
        default=7,
        help="interleaved repeats, the best of each (default: 7)",
    )
    p.add_argument("--long", action="store_true", help="also a 5000 s run (default: not)")
    p.add_argument("--json", action="store_true", help="print JSON (default: a table)")


def run(args) -> int:
    res = bench(args.seconds, args.repeats, args.long)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print_report(res)
    return 0


def _path_cost():
    """``tracker.bench.path_cost`` (numpy and the mission geometry: imported when the bench
    runs, not when the command line's parser is built)."""
    from tracker.bench import path_cost

    return path_cost
