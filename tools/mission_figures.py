"""The missions guide's figures: each shipped mission flown, its planned path (the log's
/reference/path) under the flown track, waypoints labelled, and its errors against time.

    python tools/mission_figures.py [OUT_DIR]     (default docs/img; flies each in a temp dir)
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MISSIONS = ("survey_waypoints", "arrive_at", "compare_racetrack_wind")


def figure(name: str, out_png: Path, tmp: Path) -> dict:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tracker.flight.run import run_scenario
    from tracker.log.runlog import read_log
    from tracker.sim.path_error import path_errors
    from tracker.sim.scenario import load_scenario

    scn = load_scenario(ROOT / "scenarios" / f"{name}.yaml")
    res = run_scenario(scn, tmp / name, progress=False, figure=False, force=True)
    log = read_log(tmp / name / "run.mcap")
    t = log.tracker
    px, py, labels = log.reference_path
    e = path_errors(scn.mission(), t["t_s"], t["x_m"], t["y_m"])
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [1.2, 1]})
    ax.plot(py, px, color="0.6", lw=4, label="planned (/reference/path)")
    ax.plot(t["y_m"], t["x_m"], color="C0", lw=1, label="flown (true)")
    for text, x, y in labels:
        ax.plot(y, x, "o", color="C1", ms=4)
        ax.annotate(text, (y, x), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xlabel("east y [m]")
    ax.set_ylabel("north x [m]")
    ax.set_aspect("equal")
    ax.legend(loc="best", fontsize=8)
    m = res.summary.metrics
    ax.set_title(f"{name} ({res.summary.law['name']})")
    ax2.plot(t["t_s"], e.cross_m, label="cross-track [m] (positive right)")
    ax2.plot(t["t_s"], e.along_m, label="along-track [m] (positive late)")
    ax2.axvline(scn.t_settle_s, color="0.7", ls=":")
    ax2.set_xlabel("t [s]")
    ax2.set_ylim(-25, 25)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=8)
    arr = "" if not np.isfinite(m.arrival_err_s) else f", arrival {m.arrival_err_s:+.2f} s"
    ax2.set_title(f"rms path {m.rms_path_err_m:.2f} m, rms along {m.rms_along_err_m:.2f} m{arr}")
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
    return {"metrics": m, "design": res.summary.design["violations"], "marks": res.summary}


def main(argv: list[str]) -> int:
    out = Path(argv[0]) if argv else ROOT / "docs" / "img"
    os.environ.setdefault("MPLCONFIGDIR", tempfile.mkdtemp())
    with tempfile.TemporaryDirectory() as tmp:
        for name in MISSIONS:
            r = figure(name, out / f"mission_{name}.png", Path(tmp))
            m = r["metrics"]
            print(
                f"{name}: {m.tracking}, rms pos {m.rms_pos_err_m:.2f} m, rms path "
                f"{m.rms_path_err_m:.2f} m (max {m.max_path_err_m:.2f}), rms along "
                f"{m.rms_along_err_m:.2f} m, arrival {m.arrival_err_s:+.2f} s"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
