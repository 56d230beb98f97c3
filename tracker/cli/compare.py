"""``uavtrack-sim compare SCENARIO --laws a,b,c`` (every law on the same runs, one table) or
``--over KEY=V1,V2`` (the values of any scenario key, e.g. ``coordination.kind=none,
virtual_time``)."""

from __future__ import annotations

import argparse
import json

from tracker.cli.args import add_set_argument, parse_overrides
from tracker.cli.batch import one_line_errors, out_dir, resumable
from tracker.errors import ExitStatus


def _cmd_compare(args: argparse.Namespace) -> int:
    import tracker.api as api
    from tracker.batch.compare import print_table
    from tracker.batch.runner import check_jobs
    from tracker.batch.variants import parse_over

    check_jobs(args.jobs)
    overrides = parse_overrides(args.set)
    over = parse_over(args.over) if args.over is not None else None
    out = out_dir(args.out, "compare", args.scenario)
    c, stopped = resumable(
        lambda: api.compare(
            args.scenario,
            out=out,
            laws=args.laws.split(",") if args.laws else None,
            over=over,
            runs=args.runs,
            seed=args.seed,
            jobs=args.jobs,
            overrides=overrides,
            progress=not (args.quiet or args.json),
        ),
        out,
        "comparison",
    )
    if stopped is not None:
        return stopped
    if args.json:
        print(json.dumps(c.table, indent=2))
    else:
        print_table(c.table)
        rrd = c.recording
        print(f"wrote {out / 'compare.json'}, {c.figure} and {rrd} (open it with: rerun {rrd})")
    return ExitStatus.OK


def add_compare(sub: argparse._SubParsersAction) -> None:
    p = one_line_errors(
        sub.add_parser(
            "compare",
            help="fly several laws, or several values of one scenario key, on the same runs",
        )
    )
    p.add_argument("scenario", help="scenario YAML file (required)")
    what = p.add_mutually_exclusive_group()
    what.add_argument(
        "--laws",
        help="comma-separated registered law names (default: every registered law)",
    )
    what.add_argument(
        "--over",
        metavar="KEY=V1,V2,...",
        help="compare the values of one scenario key instead of the laws, each read as YAML, "
        "e.g. coordination.kind=none,virtual_time or coordination.loss=0,0.3,0.6 (default: "
        "the laws)",
    )
    p.add_argument(
        "--runs", type=int, help="runs per variant (default: the scenario's montecarlo.runs)"
    )
    p.add_argument("--seed", type=int, help="root seed (default: the scenario's seed)")
    p.add_argument("--jobs", type=int, help="local worker processes (default: one per core)")
    p.add_argument("--out", help="folder (default: runs/compare_<scenario file stem>)")
    p.add_argument(
        "--json", action="store_true", help="print the table as one JSON object (default: text)"
    )
    add_set_argument(p)
    p.add_argument("--quiet", action="store_true", help="no progress (default: shown)")
    p.set_defaults(func=_cmd_compare)
