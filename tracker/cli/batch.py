"""``uavtrack-sim batch`` and ``uavtrack-sim report``."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from tracker.cli.args import add_set_argument


def _cmd_batch(args: argparse.Namespace) -> int:
    from tracker.batch.cluster import check_tls
    from tracker.batch.results import StorageError
    from tracker.batch.runner import check_jobs, run_batch
    from tracker.errors import UserError
    from tracker.sim.scenario import ScenarioError, parse_overrides

    check_jobs(args.jobs)
    if args.runs is not None and args.runs < 1:
        raise UserError(f"--runs: must be at least 1, got {args.runs}")
    security = check_tls(args.scheduler, args.tls_ca_file, args.tls_cert, args.tls_key)
    try:
        overrides = parse_overrides(args.set)
    except ScenarioError as exc:
        raise UserError(str(exc)) from None
    out = out_dir(args.out, "batch", args.scenario)
    try:
        res = run_batch(
            Path(args.scenario),
            out,
            runs=args.runs,
            seed=args.seed,
            jobs=args.jobs or os.cpu_count() or 1,
            scheduler=args.scheduler,
            security=security,
            logs=args.logs,
            overrides=overrides,
            progress=not args.quiet,
        )
    except KeyboardInterrupt:
        print(f"interrupted: the same command resumes the batch in {out}")
        return 130
    except StorageError as exc:
        print(f"uavtrack-sim: error: {exc}", file=sys.stderr)
        return 1
    verdicts = ", ".join(f"{k} {v}" for k, v in res["tracking"].items())
    infra = res["infrastructure"]
    again = f", {infra} of them infrastructure: the same command flies them again" if infra else ""
    print(
        f"{res['finished']}/{res['runs']} runs in {out}/results.sqlite ({res['ran_now']} run "
        f"now, {res['failed']} failed{again}; tracking: {verdicts}); "
        f"report: uavtrack-sim report {out}"
    )
    return 0


def out_dir(given: str | None, kind: str, scenario: str) -> Path:
    """``--out`` as given, or ``runs/<kind>_<scenario's stem>``; an empty one is refused."""
    from tracker.errors import UserError

    if given is None:
        return Path("runs") / f"{kind}_{Path(scenario).stem}"
    if not given.strip():
        raise UserError("--out: is empty (give a folder, or leave --out out for the default)")
    return Path(given)


def one_line_errors(p: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """A bad argument of this command is one line on stderr and exit 2 (no usage dump)."""
    name = p.prog.split()[-1]

    def error(message: str):
        print(f"uavtrack-sim: error: {name}: {message}", file=sys.stderr)
        sys.exit(2)

    def parse_known_args(args=None, namespace=None):  # unknown words: this command's error
        ns, extras = parse(args, namespace)
        if extras:
            error(f"unrecognized arguments: {' '.join(extras)}")
        return ns, extras

    parse = p.parse_known_args
    p.error = error  # type: ignore[method-assign]
    p.parse_known_args = parse_known_args  # type: ignore[method-assign]
    return p


def _cmd_report(args: argparse.Namespace) -> int:
    from tracker.batch.report import check_figures, figures, load_rows, print_summary, summarise
    from tracker.errors import UserError

    if not args.dir.strip():
        raise UserError("report: DIR is empty (give a batch folder)")
    out = Path(args.dir)
    rows = load_rows(out)  # read-only; exit 2 on anything that is not a batch database
    if not args.no_plots:  # refused before the table, not after it
        check_figures(out)
    s = summarise(rows)
    if args.json:
        print(json.dumps(s, indent=2))
    else:
        print_summary(s)
    if not args.no_plots:
        for p in figures(rows, out):
            if not args.json:
                print(f"wrote {p}")
    return 0


def add_workers_arguments(p: argparse.ArgumentParser) -> None:
    """``--jobs`` (local processes) or ``--scheduler`` (a Dask cluster) with its TLS files."""
    g = p.add_mutually_exclusive_group()
    g.add_argument("--jobs", type=int, help="local worker processes (default: cores)")
    g.add_argument(
        "--scheduler",
        metavar="tcp://HOST:PORT",
        help="a Dask distributed scheduler (trusted: tasks and results travel pickled)",
    )
    for flag, what in (
        ("--tls-ca-file", "the CA certificate of the cluster"),
        ("--tls-cert", "this client's certificate"),
        ("--tls-key", "this client's private key"),
    ):
        p.add_argument(flag, metavar="PEM", help=f"with --scheduler tls://...: {what}")


def add_batch(sub: argparse._SubParsersAction) -> None:
    p = one_line_errors(sub.add_parser("batch", help="Monte-Carlo batch of a scenario (resumable)"))
    p.add_argument("scenario")
    p.add_argument("--runs", type=int, help="number of runs (default: montecarlo.runs)")
    p.add_argument("--seed", type=int, help="root seed (default: the scenario's)")
    add_workers_arguments(p)
    p.add_argument("--out", help="batch directory (default: runs/batch_<scenario>)")
    p.add_argument(
        "--logs",
        default="failed",
        metavar="{none,failed,first,all}",
        help="which runs keep their MCAP log (default: failed; first: run 0 and the failed)",
    )
    add_set_argument(p)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_cmd_batch)
    r = one_line_errors(sub.add_parser("report", help="percentiles and figures of a batch"))
    r.add_argument("dir")
    r.add_argument("--json", action="store_true")
    r.add_argument("--no-plots", action="store_true")
    r.set_defaults(func=_cmd_report)
