"""Regenerate the design maps shipped with the airframes (``aircraft/models/<name>/
design_map.json``) and their figures (``docs/img/design_map_<name>_<noise>.png``).

    python tools/design_maps.py [--jobs 2] [--work runs/design_maps] [--only aerosonde]

Each map is ``uavtrack-sim design-map SCENARIO --set duration_s=300`` with the default grids
(12 x 12 gain cells and 10 control rates, 2 runs a cell), with the scenario's noise (the
paper's) and without it; resumable like the command (the work folder keeps the runs).
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
from pathlib import Path

from tracker.batch.design_map import parse_grid
from tracker.batch.design_map_run import run_design_map, summary_lines
from tracker.batch.design_map_shipped import digest, shipped_path

ROOT = Path(__file__).resolve().parent.parent
NO_NOISE = (
    "navigation",
    {"gps": {"sigma_x_m": 0.0, "sigma_y_m": 0.0}, "heading": {"sigma_rad": 0.0}},
)
MAPS = {  # airframe -> its scenario (a circle mid-envelope, gains auto, the paper's noise)
    "aerosonde": "scenarios/low2010_auto.yaml",
    "J3Cub": "scenarios/J3Cub_circle.yaml",
}
NOISES = {"the paper's noise": [], "no noise": [NO_NOISE]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--work", type=Path, default=ROOT / "runs" / "design_maps")
    ap.add_argument("--only", choices=sorted(MAPS), help="one airframe")
    ap.add_argument("--runs-per-cell", type=int, default=2)
    a = ap.parse_args()
    commit = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True
    ).stdout.strip()
    for aircraft, scenario in MAPS.items():
        if a.only and aircraft != a.only:
            continue
        shipped = []
        for noise, extra in NOISES.items():
            tag = "noise" if extra == [] else "clean"
            out = a.work / f"{aircraft}_{tag}"
            ov = [("duration_s", 300.0), *extra]
            m, _, _, png = run_design_map(
                ROOT / scenario,
                out,
                parse_grid("0.2:4:12", "kx"),
                parse_grid("0.2:4:12", "ky"),
                parse_grid("0.5:10:10", "fc"),
                runs_per_cell=a.runs_per_cell,
                jobs=a.jobs,
                overrides=ov,
            )
            cmd = f"uavtrack-sim design-map {scenario} --set duration_s=300" + (
                ""
                if not extra
                else " 'navigation={gps: {sigma_x_m: 0, sigma_y_m: 0}, heading: {sigma_rad: 0}}'"
            )
            shipped.append(digest(m, noise=noise, command=f"{cmd} (commit {commit})"))
            shutil.copy(png, ROOT / "docs" / "img" / f"design_map_{aircraft}_{tag}.png")
            print(f"{aircraft}, {noise}:")
            for line in summary_lines(m):
                print("  " + line)
        path = shipped_path(aircraft)
        path.write_text(json.dumps({"maps": shipped}, indent=1) + "\n")
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
