"""``uavtrack-sim compare SCENARIO --laws a,b,c``: every law on the same runs, one table."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from tracker.cli.args import add_set_argument
from tracker.cli.batch import one_line_errors, out_dir


def _cmd_compare(args: argparse.Namespace) -> int:
    from tracker.batch.compare import check_laws, print_table, registered_laws, run_compare
    from tracker.batch.results import StorageError
    from tracker.batch.runner import check_jobs
    from tracker.errors import UserError
    from tracker.sim.scenario import ScenarioError, parse_overrides

    check_jobs(args.jobs)
    laws = check_laws(args.laws.split(",")) if args.laws else registered_laws()
    try:
        overrides = parse_overrides(args.set)
    except ScenarioError as exc:
        raise UserError(str(exc)) from None
    out = out_dir(args.out, "compare", args.scenario)
    if args.runs is not None and args.runs < 1:
        raise UserError(f"--runs: must be at least 1, got {args.runs}")
    try:
        table, png, rrd = run_compare(
            Path(args.scenario),
            out,
            laws,
            runs=args.runs,
            seed=args.seed,
            jobs=args.jobs or os.cpu_count() or 1,
            overrides=overrides,
            progress=not (args.quiet or args.json),
        )
    except KeyboardInterrupt as exc:  # Ctrl-C, SIGTERM or SIGHUP: 128 + the signal
        from tracker.flight.signals import exit_code

        print(f"interrupted: the same command resumes the comparison in {out}")
        return exit_code(exc)
    except StorageError as exc:
        print(f"uavtrack-sim: error: {exc}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(table, indent=2))
    else:
        print_table(table)
        print(f"wrote {out / 'compare.json'}, {png} and {rrd} (open it with: rerun {rrd})")
    return 0


def add_compare(sub: argparse._SubParsersAction) -> None:
    p = one_line_errors(
        sub.add_parser("compare", help="fly several laws on the same runs of a scenario")
    )
    p.add_argument("scenario")
    p.add_argument(
        "--laws",
        help="comma-separated registered law names (default: every registered law)",
    )
    p.add_argument("--runs", type=int, help="runs per law (default: montecarlo.runs)")
    p.add_argument("--seed", type=int, help="root seed (default: the scenario's)")
    p.add_argument("--jobs", type=int, help="local worker processes (default: cores)")
    p.add_argument("--out", help="folder (default: runs/compare_<scenario>)")
    p.add_argument("--json", action="store_true", help="print the table as one JSON object")
    add_set_argument(p)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_cmd_compare)
