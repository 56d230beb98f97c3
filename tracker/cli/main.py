"""The ``uavtrack-sim`` command line.

``uavtrack-sim scenario.yaml`` is short for ``uavtrack-sim run scenario.yaml``. Every user
error ends in one line on stderr and exit status 2, never a traceback.
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Callable, Sequence

from tracker.cli.aircraft import add_modes, add_trim
from tracker.cli.args import (
    OneLineParser,
    UsageError,
    split_set_values,
)
from tracker.cli.batch import add_batch
from tracker.cli.compare import add_compare
from tracker.cli.design import add_design
from tracker.cli.design_map import add_design_map
from tracker.cli.identify import add_identify
from tracker.cli.recover import add_recover
from tracker.cli.replay import add_replay
from tracker.cli.run import add_run
from tracker.cli.schema import add_schema
from tracker.cli.stdout import StdoutError, guarded_stdout
from tracker.cli.tune import add_tune
from tracker.errors import ExitStatus, UserError, one_line
from tracker.flight.signals import exit_code

EXIT_FAILED = ExitStatus.FAILED  # a fault that is not bad input: stdout could not take the output
EXIT_USAGE = ExitStatus.USAGE
EXIT_INTERRUPTED = ExitStatus.INTERRUPTED


def _add_bench(sub: argparse._SubParsersAction) -> None:
    from tracker.bench import closed_loop as bench
    from tracker.bench import fleet_cost

    p = sub.add_parser("bench", help="benchmark the closed loop against bare JSBSim")
    bench.add_arguments(p)
    fleet_cost.add_arguments(p)  # --vehicles N: a fleet against one vehicle alone instead
    p.set_defaults(func=lambda a: fleet_cost.run(a) if a.vehicles else bench.run(a))


ADDERS: list[Callable[[argparse._SubParsersAction], None]] = [
    add_run,
    add_design,
    add_trim,
    add_modes,
    add_identify,
    add_tune,
    add_replay,
    add_recover,
    add_batch,
    add_compare,
    add_design_map,
    _add_bench,
    add_schema,
]


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("uavtrack-sim")
    except PackageNotFoundError:  # a source tree never installed
        return "0+unknown"


class _Version(argparse._VersionAction):
    """``--version``, the version looked up when asked: importing ``importlib.metadata`` would
    cost every command ~20 ms of its start (``--help``, a one-line error)."""

    def __call__(self, parser, namespace, values, option_string=None):
        self.version = f"%(prog)s {_version()}"
        super().__call__(parser, namespace, values, option_string)


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="uavtrack-sim",
        description="Trajectory tracking testbench for fixed-wing UAVs (Low, IEEE CCA 2010).",
    )
    parser.add_argument("--version", action=_Version, help="print the version")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in ADDERS:
        add(sub)
    return parser


_FAST_EXIT = [False]  # the parsed command lets its process end without the teardown (``entry``)


def entry() -> None:
    """The ``uavtrack-sim`` program: ``main``, then exit. A command that declares
    ``fast_exit`` (one flight: every file closed and every helper process waited for when it
    returns, no thread left) skips the interpreter's teardown (``tracker.subproc.exit_now``:
    ~60 ms of every run on this project's machine)."""
    rc = main()
    if not _FAST_EXIT[0]:
        sys.exit(rc)
    from tracker.subproc import exit_now

    exit_now(rc)


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        os.getcwd()
    except FileNotFoundError:  # every default output path is relative to it
        print("uavtrack-sim: error: the current folder no longer exists", file=sys.stderr)
        return EXIT_USAGE
    parser = build_parser()
    commands = set(parser._subparsers._group_actions[0].choices)  # type: ignore[union-attr]
    if argv and argv[0] not in commands and not argv[0].startswith("-"):
        argv.insert(0, "run")  # `uavtrack-sim scenario.yaml`
    try:
        args = parser.parse_args(split_set_values(argv))
    except UsageError as exc:
        print(f"uavtrack-sim: error: {one_line(str(exc))}", file=sys.stderr)
        return EXIT_USAGE
    except SystemExit as exc:  # --help (0) prints and exits
        return int(exc.code or 0)
    _FAST_EXIT[0] = bool(getattr(args, "fast_exit", False))
    if not getattr(args, "func", None):
        parser.print_help()
        print(
            "uavtrack-sim: error: give a command or a scenario file (the list above)",
            file=sys.stderr,
        )
        return EXIT_USAGE
    try:
        with guarded_stdout():
            return _call(args)
    except StdoutError as exc:  # stdout closed (`| head`) or full (`> /dev/full`): one line
        print(f"uavtrack-sim: error: stdout: cannot write ({exc.strerror})", file=sys.stderr)
        return EXIT_FAILED


def _call(args: argparse.Namespace) -> int:
    """The command, its UserError as one line (exit 2) and the warnings held back."""
    with warnings.catch_warnings(record=True) as held:  # Python's warnings, held back
        try:
            rc = int(args.func(args) or 0)
        except UserError as exc:  # one line, whatever it echoes (a key, a file name), and not
            print(f"uavtrack-sim: error: {one_line(str(exc))}", file=sys.stderr)
            return EXIT_USAGE  # the warnings of the work it abandoned
        except KeyboardInterrupt as exc:  # outside a flight (which finalises its own log)...
            print("uavtrack-sim: interrupted", file=sys.stderr)
            rc = exit_code(exc)  # 128 + the signal: Ctrl-C 130, SIGTERM 143, SIGHUP 129
    for w in held:  # said after a command that did not end in bad input
        warnings.warn_explicit(w.message, w.category, w.filename, w.lineno, registry={})
    return rc


if __name__ == "__main__":
    sys.exit(main())
