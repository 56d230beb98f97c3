"""What a user waits for: ``uavtrack-sim run`` as whole processes, against bare JSBSim.

The end-to-end ratio is the MARGINAL cost of a whole process per simulated second (the slope
between two flight lengths, so start-up and the fixed work after the flight cancel) against
bare JSBSim's cost per simulated second measured in the same bench run: 1.0 would be a whole
run, log and figure included, as fast as JSBSim's own ``run()`` loop. The fixed cost is the
intercept of the same line (imports, airframe load, trim, the helpers' start, the work after
the flight that does not grow with it). The post-flight share is the part of a run's wall time
between the last step and the process's exit (the metrics, the log's finalisation, the figure
and the summary), measured in the run's own process by timing the end of its flight.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from tracker import peak_rss

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "low2010_auto.yaml"
# the two flight lengths of the slope: both long enough that the helpers' start-up (the figure's
# process imports matplotlib while the flight runs) is over before the flight is (a shorter
# first run would carry more of it into its fixed cost and bias the slope low)
DURATIONS_S = (500.0, 1500.0)
_ROLES = ("flight", "mcap_sink", "fig5")  # the processes of a run, as they report themselves

# The child: ``uavtrack-sim run`` as the CLI runs it, with the moment its flight ended noted
# (the end of tracker.flight.run._fly) for the post-flight share.
_CHILD = """\
import json, sys, time
from tracker.peak_rss import report_at_exit
report_at_exit('flight')
import tracker.flight.run as fr
marks = {}
fly = getattr(fr, '_fly', None)
if fly is not None:
    def timed(*args, **kwargs):
        try:
            return fly(*args, **kwargs)
        finally:
            marks['flown'] = time.time()
    fr._fly = timed
from tracker.cli.main import main
rc = main(sys.argv[3:])
with open(sys.argv[1], 'w') as f:
    json.dump(marks, f)
sys.exit(rc)
"""


def timed_run(duration_s: float) -> dict:
    """One ``uavtrack-sim run`` of low2010_auto in a fresh process: {"wall_s", "post_flight_s"
    (NaN if the flight's end could not be timed), "peaks_mb": {process: its own peak RSS}}."""
    with tempfile.TemporaryDirectory() as tmp:
        report, marks = Path(tmp) / "peak_rss.txt", Path(tmp) / "marks.json"
        argv = ["run", str(SCENARIO), "--out", f"{tmp}/out", "--quiet", "--set"]
        argv += [f"duration_s={duration_s}", f"t_settle_s={min(100.0, duration_s / 2)}"]
        t0 = time.perf_counter()
        subprocess.run(
            [sys.executable, "-c", _CHILD, str(marks), "-", *argv],
            capture_output=True,
            check=True,
            env={**os.environ, peak_rss.ENV: str(report)},
        )
        t_end = time.time()
        wall = time.perf_counter() - t0
        flown = json.loads(marks.read_text()).get("flown")
        peaks = {role: kb / 1024 for role, _pid, kb in peak_rss.read_report(report)}
    return {
        "wall_s": wall,
        "post_flight_s": t_end - flown if flown is not None else math.nan,
        "peaks_mb": dict(sorted(peaks.items(), key=lambda kv: _ROLES.index(kv[0]))),
    }


def end_to_end(bare_steps_per_s: float, sim_hz: float = 120.0, repeats: int = 2) -> dict:
    """The end-to-end figures (module docstring) from the best of ``repeats`` runs at each of
    DURATIONS_S, against ``bare_steps_per_s`` measured in the same bench run."""
    runs = {d: min((timed_run(d) for _ in range(repeats)), key=lambda r: r["wall_s"]) for d in
            DURATIONS_S}  # fmt: skip
    (d1, r1), (d2, r2) = sorted(runs.items())
    marginal = (r2["wall_s"] - r1["wall_s"]) / (d2 - d1)  # wall s per simulated s
    bare = sim_hz / bare_steps_per_s
    res = {
        "end_to_end_marginal_s_per_1000_sim_s": 1000.0 * marginal,
        "bare_jsbsim_s_per_1000_sim_s": 1000.0 * bare,
        "ratio_end_to_end_over_a": bare / marginal if marginal > 0 else math.nan,
        "end_to_end_fixed_s": r1["wall_s"] - marginal * d1,
    }
    for d, r in runs.items():
        res[f"end_to_end_{d:g}s_wall_s"] = r["wall_s"]
        res[f"end_to_end_{d:g}s_peak_rss_mb"] = r["peaks_mb"]
        res[f"end_to_end_{d:g}s_post_flight_s"] = r["post_flight_s"]
        res[f"end_to_end_{d:g}s_post_flight_share"] = r["post_flight_s"] / r["wall_s"]
    return res


def rows(res: dict) -> list[tuple[str, str]]:
    """The report's lines."""
    d1 = f"{min(DURATIONS_S):g}"
    per_1000 = res["end_to_end_marginal_s_per_1000_sim_s"]
    return [
        (
            "end to end / bare (marginal)",
            f"{res['ratio_end_to_end_over_a']:.3f} ({per_1000:.2f} s per 1000 simulated s; "
            f"bare JSBSim {res['bare_jsbsim_s_per_1000_sim_s']:.2f} s)",
        ),
        ("end to end, fixed cost per run", f"{res['end_to_end_fixed_s']:.2f} s"),
        (
            f"{d1} s run: after the last step",
            f"{res[f'end_to_end_{d1}s_post_flight_s']:.2f} s "
            f"({res[f'end_to_end_{d1}s_post_flight_share']:.0%} of its wall time)",
        ),
    ]
