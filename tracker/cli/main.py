"""The ``uavtrack-sim`` command line.

``uavtrack-sim scenario.yaml`` is short for ``uavtrack-sim run scenario.yaml``. Every user
error ends in one line on stderr and exit status 2, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import warnings
from collections.abc import Callable, Sequence

from tracker.cli.aircraft import add_modes, add_trim
from tracker.cli.args import (
    AIRSPEED,
    BANDWIDTH,
    RATE,
    OneLineParser,
    UsageError,
    positive_up_to,
    scenario_key,
    split_set_values,
)
from tracker.cli.batch import add_batch
from tracker.cli.compare import add_compare
from tracker.cli.design_map import add_design_map
from tracker.cli.identify import add_identify
from tracker.cli.recover import add_recover
from tracker.cli.replay import add_replay
from tracker.cli.run import add_run
from tracker.cli.schema import add_schema
from tracker.cli.stdout import StdoutError, guarded_stdout
from tracker.cli.tune import add_tune
from tracker.errors import ExitStatus, UserError, did_you_mean, one_line
from tracker.flight.signals import exit_code

EXIT_FAILED = ExitStatus.FAILED  # a fault that is not bad input: stdout could not take the output
EXIT_USAGE = ExitStatus.USAGE
EXIT_INTERRUPTED = ExitStatus.INTERRUPTED
MAX_FACTOR = 1000.0  # design's loop separation and sampling factors


def _cmd_design(args: argparse.Namespace) -> int:
    try:
        text = _design_text(args)
    except ValueError as exc:
        raise UserError(str(exc)) from None
    except (ZeroDivisionError, OverflowError):  # in range, yet too small or large to compute
        raise UserError(
            "design: the numbers are too close to 0 or too large to compute with "
            f"(--airspeed-bw-hz {args.airspeed_bw_hz:g}, --heading-bw-hz {args.heading_bw_hz:g}, "
            f"--separation {args.separation:g}, --sampling-factor {args.sampling_factor:g})"
        ) from None
    print(text)
    return 0


def _design_text(args: argparse.Namespace) -> str:
    """The design of eqs. (26)-(28) as the table, or as JSON with ``--json``."""
    from tracker.cli.text import design_table
    from tracker.laws.design import design_gains

    d = design_gains(
        args.airspeed_bw_hz,
        args.heading_bw_hz,
        args.vr_mps,
        kx=args.kx,
        ky=args.ky,
        fc_hz=args.fc_hz,
        fs_hz=args.fs_hz,
        omega_r_max_radps=args.omega_r_max_radps,
        separation=args.separation,
        sampling_factor=args.sampling_factor,
        fraction=args.fraction,
        envelope_mps=tuple(args.envelope_mps) if args.envelope_mps else None,
        bank_limit_rad=None if args.bank_limit_deg is None else math.radians(args.bank_limit_deg),
        wind_mps=args.wind_mps,
        gust_sigma_mps=args.gust_sigma_mps,
    )
    if args.json:
        out = d.as_dict()
        if args.aircraft:
            from tracker.batch.design_map_shipped import shipped_path

            p = shipped_path(args.aircraft)
            out["measured_map"] = json.loads(p.read_text()) if p.is_file() else None
        return json.dumps(out, indent=2)
    text = design_table(d)
    if args.aircraft:
        from tracker.batch.design_map_shipped import shipped_lines

        text += "\n\n" + "\n".join(shipped_lines(args.aircraft))
    return text


def _add_design(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("design", help="tracking gains and control rate from bandwidths, eqs. 26-28")
    p.add_argument(
        "--airspeed-bw-hz",
        type=BANDWIDTH,
        required=True,
        help="B_v, the airspeed autopilot's bandwidth, Hz (required)",
    )
    p.add_argument(
        "--heading-bw-hz",
        type=BANDWIDTH,
        required=True,
        help="B_psi, the heading autopilot's bandwidth, Hz (required)",
    )
    p.add_argument(
        "--vr-mps", type=AIRSPEED, required=True, help="reference airspeed V_r, m/s (required)"
    )
    p.add_argument(
        "--kx",
        type=scenario_key("tracker.gains.k_x"),
        help="proposed k_x, 1/s (default: --fraction of the bound of eq. 26)",
    )
    p.add_argument(
        "--ky",
        type=scenario_key("tracker.gains.k_y"),
        help="proposed k_y, 1/m (default: --fraction of the bound of eq. 27)",
    )
    p.add_argument("--fc-hz", type=RATE, help="proposed control rate f_c, Hz (default: eq. 28)")
    p.add_argument(
        "--fs-hz", type=RATE, help="proposed generator rate f_s, Hz (default: none checked)"
    )
    p.add_argument(
        "--omega-r-max-radps",
        type=scenario_key("trajectory.segments.omega_r_radps", non_negative=True),
        default=0.0,
        help="the reference's largest |omega_r|, rad/s (default: 0, straight)",
    )
    _add_design_rules(p)
    p.add_argument(
        "--aircraft",
        type=_known_airframe,
        help="an airframe whose shipped design map (the measured boundaries) to print beside "
        "the bounds (default: none)",
    )
    p.add_argument("--json", action="store_true", help="print a JSON object (default: a table)")
    p.set_defaults(func=_cmd_design)


def _known_airframe(name: str) -> str:
    """An airframe with a folder of its own data here (ours, or a profiled bundled one)."""
    from aircraft import MODELS_DIR

    known = sorted(p.name for p in MODELS_DIR.iterdir() if p.is_dir())
    if name not in known:
        raise UsageError(
            f"--aircraft: no data for {name!r} here{did_you_mean(name, known)} "
            f"(known: {', '.join(known)})"
        )
    return name


def _add_design_rules(p: argparse.ArgumentParser) -> None:
    """The design's factors and the checks it makes (bank, envelope, wind)."""
    p.add_argument(
        "--separation",
        type=positive_up_to(MAX_FACTOR, "a loop 1000x slower than the autopilot is none"),
        default=5.0,
        help="loop separation factor n of eqs. 26-27, dimensionless (default: 5)",
    )
    p.add_argument(
        "--sampling-factor",
        type=positive_up_to(MAX_FACTOR, "a control rate 1000x the loop's is a continuous one"),
        default=30.0,
        help="f_c / B_h factor of eq. 28, dimensionless (default: 30)",
    )
    p.add_argument(
        "--fraction",
        type=scenario_key("tracker.design_fraction"),
        default=0.5,
        help="automatic gains: the fraction of each bound, dimensionless (default: 0.5)",
    )
    p.add_argument(
        "--bank-limit-deg",
        type=positive_up_to(89.0, "a level turn"),
        help="bank limit, deg: check the turn's bank against 70 %% of it (default: unchecked)",
    )
    p.add_argument(
        "--envelope-mps",
        type=AIRSPEED,
        nargs=2,
        metavar=("V_MIN", "V_MAX"),
        help="airspeed envelope, m/s: check V_r (and V_r +- wind) against it (default: none)",
    )
    p.add_argument(
        "--wind-mps",
        type=scenario_key("wind.north_mps", non_negative=True),
        default=0.0,
        help="steady wind speed |W|, m/s (default: 0)",
    )
    p.add_argument(
        "--gust-sigma-mps",
        type=scenario_key("wind.north_mps", non_negative=True),  # a wind speed's range
        default=0.0,
        help="the turbulence's horizontal sigma, m/s: a margin under 2 sigma is marginal "
        "(default: 0)",
    )


def _add_bench(sub: argparse._SubParsersAction) -> None:
    from tracker.bench import closed_loop as bench
    from tracker.bench import fleet_cost

    p = sub.add_parser("bench", help="benchmark the closed loop against bare JSBSim")
    bench.add_arguments(p)
    fleet_cost.add_arguments(p)  # --vehicles N: a fleet against one vehicle alone instead
    p.set_defaults(func=lambda a: fleet_cost.run(a) if a.vehicles else bench.run(a))


ADDERS: list[Callable[[argparse._SubParsersAction], None]] = [
    add_run,
    _add_design,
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


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="uavtrack-sim",
        description="Trajectory tracking testbench for fixed-wing UAVs (Low, IEEE CCA 2010).",
    )
    parser.add_argument(
        "--version", action="version", version=f"%(prog)s {_version()}", help="print the version"
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in ADDERS:
        add(sub)
    return parser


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
