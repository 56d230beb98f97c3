"""``uavtrack-sim identify``: bandwidths of the autopilot loops from time responses, the
linearised prediction beside them, a Bode/step figure, and the profile update."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tracker.cli.args import add_trim_point_arguments
from tracker.errors import UserError
from tracker.outputs import check_out_file
from tracker.units import HZ_TO_RADPS


def _check_outputs(args: argparse.Namespace) -> Path | None:
    """--write-profile (never the package's own) and --plot can be written; the target."""
    from autopilot.identify.report import refuse_package_path

    target = Path(args.write_profile) if args.write_profile else None
    if target is not None:
        refuse_package_path(target)
        check_out_file(target, "--write-profile")
    if args.plot:
        check_out_file(Path(args.plot), "--plot")
        _check_figure_format(Path(args.plot))
    return target


def _check_figure_format(path: Path) -> None:
    """The format is the suffix's (matplotlib's rule): one it cannot write is refused now,
    not after the identification."""
    from matplotlib.backend_bases import FigureCanvasBase

    formats = FigureCanvasBase.get_supported_filetypes()
    suffix = path.suffix.lstrip(".").lower()
    if suffix not in formats:
        raise UserError(
            f"--plot {path}: a figure is written as one of {', '.join(sorted(formats))} "
            f"(by its suffix), not {suffix or 'a file without a suffix'}"
        )


def _cmd_identify(args: argparse.Namespace) -> int:
    from aircraft.jsbsim_load import held_notices
    from aircraft.jsbsim_plant import JSBSimError
    from aircraft.trim import TrimError
    from autopilot.identify.report import run_identification, write_identified_profile
    from autopilot.profile import profile_path
    from tracker.viz.identify import plot_identification

    source = Path(args.profile) if args.profile else profile_path(args.aircraft, args.autopilot)
    target = _check_outputs(args)  # before the flights: nothing is flown, nothing written
    try:
        with held_notices():  # said only if it identifies: a failure is one line
            results, summary = run_identification(
                args.aircraft, args.airspeed_mps, args.altitude_m, source
            )
    except (TrimError, JSBSimError, ValueError) as exc:
        raise UserError(str(exc)) from None
    if args.plot:
        plot_identification(results, Path(args.plot))
    written = None
    if target is not None:
        written = write_identified_profile(
            results, source, target, args.airspeed_mps, args.altitude_m
        )
        summary["written_to"] = str(target)
    if args.json:
        print(json.dumps(summary, indent=2))
        if written:
            print(written, file=sys.stderr)
        return 0
    print(
        f"Identified loops of {args.aircraft} at {args.airspeed_mps:g} m/s, {args.altitude_m:g} m"
    )
    print(
        f"{'loop':<9} {'B [Hz]':>7} {'B [rad/s]':>9} {'linearised':>10} {'diff':>6} "
        f"{'fit B':>6} {'fitted model':>30} {'rise s':>7} {'overshoot':>9} {'settle s':>8}"
    )
    for name, r in results.items():
        print(
            f"{name:<9} {r.bandwidth_hz:7.3f} {HZ_TO_RADPS * r.bandwidth_hz:9.3f} "
            f"{summary[f'linearized_{name}_bw_hz']:10.3f} "
            f"{100 * summary[f'linearized_vs_identified_{name}']:+5.1f}% "
            f"{r.fit_bandwidth_hz:6.3f} {r.model.describe():>30} {r.step.rise_time_s:7.2f} "
            f"{r.step.overshoot_pct:8.1f}% {r.step.settling_time_s:8.2f}"
        )
    print(
        f"B: -3 dB of the measured response; linearised: the same gains on the linear model, "
        f"sampled and held at the autopilot's {summary['rate_hz']:g} Hz"
    )
    if written:
        print(written)
    return 0


def add_identify(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("identify", help="identify the autopilot bandwidths from time responses")
    add_trim_point_arguments(p)
    p.add_argument(
        "--plot", metavar="PNG", help="write the Bode and step figure here (default: none)"
    )
    p.add_argument(
        "--profile", metavar="YAML", help="the profile to identify (default: the airframe's)"
    )
    p.add_argument(
        "--autopilot",
        choices=("python", "jsbsim"),
        default="python",
        help="whose loops: the profile's Python ones, or the airframe's own JSBSim autopilot "
        "(its own_autopilot.yaml by default; default: python)",
    )
    p.add_argument("--json", action="store_true", help="print a JSON object (default: a table)")
    p.add_argument(
        "--write-profile",
        metavar="PATH",
        help="write the profile with its identified section replaced to PATH (not the "
        "package's own: python tools/identify_profile.py regenerates that; default: write nothing)",
    )
    p.set_defaults(func=_cmd_identify)
