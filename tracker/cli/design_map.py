"""``uavtrack-sim design-map SCENARIO``: the measured stability map of the gains and f_c."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from tracker.cli.args import add_set_argument, parse_overrides
from tracker.cli.batch import add_workers_arguments, one_line_errors, out_dir, resumable
from tracker.errors import ExitStatus


def _cmd_design_map(args: argparse.Namespace) -> int:
    from tracker.batch.cluster import check_tls, connect, quiet_logs
    from tracker.batch.design_map import parse_grid
    from tracker.batch.design_map_run import run_design_map, summary_lines
    from tracker.batch.runner import check_jobs

    check_jobs(args.jobs)
    kx = parse_grid(args.kx_factors, "--kx-factors")
    ky = parse_grid(args.ky_factors, "--ky-factors")
    fc = None if args.fc_hz == "none" else parse_grid(args.fc_hz, "--fc-hz")
    security = check_tls(args.scheduler, args.tls_ca_file, args.tls_cert, args.tls_key)
    overrides = parse_overrides(args.set)
    out = out_dir(args.out, "design_map", args.scenario)
    client = connect(args.scheduler, security) if args.scheduler else None

    def work():
        with quiet_logs():
            return run_design_map(
                Path(args.scenario),
                out,
                kx,
                ky,
                fc,
                runs_per_cell=args.runs_per_cell,
                seed=args.seed,
                jobs=args.jobs or os.cpu_count() or 1,
                client=client,
                overrides=overrides,
                progress=not args.quiet,
            )

    try:
        got, stopped = resumable(work, out, "map")
    finally:
        if client is not None:
            client.close()
    if stopped is not None:
        return stopped
    m, counts, js, png = got
    print(
        f"{counts['finished']} runs in {out}/results.sqlite ({counts['ran_now']} flown now, "
        f"the rest resumed)"
    )
    for line in summary_lines(m):
        print(line)
    print(f"wrote {js} and {png}")
    return ExitStatus.OK


def add_design_map(sub: argparse._SubParsersAction) -> None:
    p = one_line_errors(
        sub.add_parser(
            "design-map",
            help="measure how far the gains and f_c can go past eqs. (26)-(28)",
            description="Fly a grid of gains (multiples of the bounds of eqs. 26-27) and of "
            "control rates, classify each run (converged, oscillating, not_converged, lost), "
            "and write map.json and map.png with the measured and linear boundaries.",
        )
    )
    p.add_argument("scenario", help="the scenario YAML file whose design is mapped (required)")
    p.add_argument(
        "--kx-factors",
        default="0.2:4:12",
        help="k_x grid, START:STOP:COUNT multiples of B_v/5, geometric (default 0.2:4:12)",
    )
    p.add_argument(
        "--ky-factors",
        default="0.2:4:12",
        help="k_y grid, multiples of B_psi/(5 V_r), geometric (default 0.2:4:12)",
    )
    p.add_argument(
        "--fc-hz",
        default="0.5:10:10",
        help="f_c grid [Hz], START:STOP:COUNT geometric, each moved to a whole number of "
        "aircraft steps; 'none' skips it (default 0.5:10:10)",
    )
    p.add_argument(
        "--runs-per-cell", type=int, default=2, help="runs (noise seeds) per cell (default 2)"
    )
    p.add_argument("--seed", type=int, help="root seed of the noise (default: the scenario's)")
    add_workers_arguments(p)
    p.add_argument("--out", help="folder (default: runs/design_map_<scenario>)")
    add_set_argument(p)
    p.add_argument("--quiet", action="store_true", help="no progress bar (default: shown)")
    p.set_defaults(func=_cmd_design_map)
