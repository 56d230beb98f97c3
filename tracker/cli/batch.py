"""``uavtrack-sim batch`` and ``uavtrack-sim report``."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from tracker.cli.args import add_set_argument, parse_overrides
from tracker.errors import ExitStatus

T = TypeVar("T")


def _cmd_batch(args: argparse.Namespace) -> int:
    import tracker.api as api
    from tracker.batch.cluster import check_tls
    from tracker.batch.runner import check_jobs

    check_jobs(args.jobs)
    security = check_tls(args.scheduler, args.tls_ca_file, args.tls_cert, args.tls_key)
    overrides = parse_overrides(args.set)
    out = out_dir(args.out, "batch", args.scenario)
    b, stopped = resumable(
        lambda: api.batch(
            args.scenario,
            out=out,
            runs=args.runs,
            seed=args.seed,
            jobs=args.jobs,
            scheduler=args.scheduler,
            security=security,
            logs=args.logs,
            overrides=overrides,
            progress=not args.quiet,
        ),
        out,
        "batch",
    )
    if stopped is not None:
        return stopped
    res = b.counts
    verdicts = ", ".join(f"{k} {v}" for k, v in res["tracking"].items())
    infra = res["infrastructure"]
    again = f", {infra} of them infrastructure: the same command flies them again" if infra else ""
    print(
        f"{res['finished']}/{res['runs']} runs in {out}/results.sqlite ({res['ran_now']} run "
        f"now, {res['failed']} failed{again}; tracking: {verdicts}); "
        f"report: uavtrack-sim report {out}"
    )
    return ExitStatus.OK


def resumable(work: Callable[[], T], out: Path, what: str) -> tuple[T | None, int | None]:
    """``(work(), None)``, or ``(None, exit status)`` when it was stopped: Ctrl-C, SIGTERM or
    SIGHUP (128 + the signal; the same command resumes ``what`` in ``out``) or a results file
    that cannot be written (one line, exit 1). The batch, compare and design-map commands'."""
    from tracker.batch.results import StorageError
    from tracker.flight.signals import exit_code

    try:
        return work(), None
    except KeyboardInterrupt as exc:
        print(f"interrupted: the same command resumes the {what} in {out}")
        return None, exit_code(exc)
    except StorageError as exc:
        print(f"uavtrack-sim: error: {exc}", file=sys.stderr)
        return None, ExitStatus.FAILED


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
        sys.exit(ExitStatus.USAGE)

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
    from tracker.viz.replay import COMPARE_FILE

    if not args.dir.strip():
        raise UserError("report: DIR is empty (give a batch folder)")
    out = Path(args.dir)
    table = out / COMPARE_FILE
    key, names = _compare_variants(table) if table.is_file() else (None, None)
    folders = [out / name for name in names] if names else [out]
    rows = [load_rows(d) for d in folders]  # read-only; exit 2 unless each is a batch database
    if not args.no_plots:  # refused before the table, not after it
        for d in folders:
            check_figures(d)
    summaries = [summarise(r) for r in rows]
    if args.json:
        print(
            json.dumps(
                dict(zip(names, summaries, strict=True)) if names else summaries[0], indent=2
            )
        )
    for i, (d, r, s) in enumerate(zip(folders, rows, summaries, strict=True)):
        if not args.json:
            if names:
                what = "law" if key == "tracker.law" else key
                print(f"{'' if i == 0 else chr(10)}{what} {names[i]} ({d}):")
            print_summary(s)
        for p in figures(r, d) if not args.no_plots else ():
            if not args.json:
                print(f"wrote {p}")
    return ExitStatus.OK


def _compare_variants(path: Path) -> tuple[str, list[str]]:
    """(the key, its variants' names) of a compare folder, in order (its compare.json; a
    table of the laws only: ``tracker.law`` and its ``laws``); UserError if unreadable."""
    from tracker.errors import UserError

    try:
        table = json.loads(path.read_text())
        names = table.get("variants") or table["laws"]
        key = table.get("key", "tracker.law")
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise UserError(f"{path}: not a compare table ({type(exc).__name__})") from None
    if not isinstance(names, list) or not all(isinstance(x, str) for x in names):
        raise UserError(f"{path}: not a compare table (its variants are not a list of names)")
    if not isinstance(key, str):
        raise UserError(f"{path}: not a compare table (its key is not a name)")
    return key, names


def add_workers_arguments(p: argparse.ArgumentParser) -> None:
    """``--jobs`` (local processes) or ``--scheduler`` (a Dask cluster) with its TLS files."""
    g = p.add_mutually_exclusive_group()
    g.add_argument("--jobs", type=int, help="local worker processes (default: one per core)")
    g.add_argument(
        "--scheduler",
        metavar="tcp://HOST:PORT",
        help="a Dask distributed scheduler (trusted: tasks and results travel pickled; "
        "default: local processes)",
    )
    for flag, what in (
        ("--tls-ca-file", "the CA certificate of the cluster"),
        ("--tls-cert", "this client's certificate"),
        ("--tls-key", "this client's private key"),
    ):
        p.add_argument(
            flag, metavar="PEM", help=f"with --scheduler tls://...: {what} (default: none)"
        )


def add_batch(sub: argparse._SubParsersAction) -> None:
    p = one_line_errors(sub.add_parser("batch", help="Monte-Carlo batch of a scenario (resumable)"))
    p.add_argument("scenario", help="scenario YAML file, with its montecarlo section (required)")
    p.add_argument(
        "--runs", type=int, help="number of runs (default: the scenario's montecarlo.runs)"
    )
    p.add_argument(
        "--seed", type=int, help="root seed of the dispersions (default: the scenario's seed)"
    )
    add_workers_arguments(p)
    p.add_argument("--out", help="batch folder (default: runs/batch_<scenario file stem>)")
    p.add_argument(
        "--logs",
        default="failed",
        metavar="{none,failed,first,all}",
        help="which runs keep their run.mcap: none, failed, first (run 0 and the failed) or "
        "all (default: failed)",
    )
    add_set_argument(p)
    p.add_argument("--quiet", action="store_true", help="no progress bar (default: shown)")
    p.set_defaults(func=_cmd_batch)
    r = one_line_errors(sub.add_parser("report", help="percentiles and figures of a batch"))
    r.add_argument(
        "dir",
        help="a batch folder (its results.sqlite) or a compare folder (every variant's); required",
    )
    r.add_argument("--json", action="store_true", help="print JSON (default: tables)")
    r.add_argument(
        "--no-plots", action="store_true", help="write no figure (default: write the PNGs)"
    )
    r.set_defaults(func=_cmd_report)
