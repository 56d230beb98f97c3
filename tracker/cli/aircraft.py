"""CLI commands about the airframe: ``trim`` (and its one-line failures)."""

from __future__ import annotations

import argparse
import json
import math

from aircraft import DEFAULT_AIRCRAFT
from tracker.cli.args import AIRSPEED, ALTITUDE, add_trim_point_arguments, finite, within
from tracker.errors import UserError


def trim_settings(aircraft: str, profile: str | None, plant):
    """The trim's airframe data: the profile's (``--profile``, else the airframe's own if it
    has one), else the defaults with the rudder as an unknown only where it acts."""
    from pathlib import Path

    from aircraft.command_response import rudder_acts
    from aircraft.trim_spec import DEFAULT_SETTINGS
    from autopilot.profile import load_profile, profile_path

    path = Path(profile) if profile else profile_path(aircraft)
    if path.is_file():
        try:
            return load_profile(path).trim_settings()
        except (OSError, ValueError) as exc:
            raise UserError(f"profile: {str(exc).splitlines()[0]}") from None
    if profile:
        raise UserError(f"--profile: {profile} does not exist")
    return DEFAULT_SETTINGS.with_overrides(rudder=rudder_acts(plant, 30.0, 300.0))


def _cmd_trim(args: argparse.Namespace) -> int:
    from aircraft.jsbsim_load import held_notices
    from aircraft.jsbsim_plant import JSBSimError, JSBSimPlant
    from aircraft.trim import TrimError, trim
    from tracker.cli.text import table

    try:
        with held_notices():  # said only if it trims: a failure is one line
            plant = JSBSimPlant(args.aircraft)
            res = trim(
                plant,
                args.airspeed_mps,
                args.altitude_m,
                math.radians(args.heading_deg),
                bank_rad=None if args.bank_deg is None else math.radians(args.bank_deg),
                turn_rate_radps=(
                    None if args.turn_rate_deg_s is None else math.radians(args.turn_rate_deg_s)
                ),
                settings=trim_settings(args.aircraft, args.profile, plant),
            )
    except (TrimError, JSBSimError, ValueError) as exc:
        raise UserError(str(exc)) from None
    if args.json:
        print(json.dumps(res.as_dict(), indent=2))
        return 0
    rows = [
        ("airspeed / altitude", f"{res.airspeed_mps:g} m/s / {res.altitude_m:g} m"),
        ("throttle", f"{res.throttle:.4f}"),
        (
            "elevator / aileron / rudder",
            f"{res.elevator:+.4f} / {res.aileron:+.4f} / {res.rudder:+.4f} (norm)",
        ),
        (
            "alpha / beta",
            f"{math.degrees(res.alpha_rad):.3f} / {math.degrees(res.beta_rad):.3f} deg",
        ),
        (
            "theta / phi",
            f"{math.degrees(res.theta_rad):.3f} / {math.degrees(res.phi_rad):.3f} deg",
        ),
        ("turn rate", f"{math.degrees(res.turn_rate_radps):.3f} deg/s"),
        ("motor current / prop speed", f"{res.motor_current_a:.2f} A / {res.prop_rpm:.0f} rpm"),
        ("engine speed / settle", f"{res.engine_rpm:.0f} rpm / {res.settle_s:.1f} s"),
        ("thrust", f"{res.thrust_n:.2f} N"),
        ("residual_max", f"{res.residual_max:.2e} (m/s^2, rad/s^2)"),
    ]
    print(table(rows, f"Trim of {args.aircraft}"))
    return 0


def add_trim(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("trim", help="trim straight-and-level or a coordinated turn")
    p.add_argument(
        "--aircraft",
        default=DEFAULT_AIRCRAFT,
        help=f"ours, a bundled JSBSim name, or an .xml path (default: {DEFAULT_AIRCRAFT})",
    )
    p.add_argument("--airspeed-mps", type=AIRSPEED, required=True, help="airspeed, m/s (required)")
    p.add_argument("--altitude-m", type=ALTITUDE, default=300.0, help="altitude, m (default: 300)")
    p.add_argument(
        "--heading-deg", type=finite, default=0.0, help="heading, deg from north (default: 0)"
    )
    turn = p.add_mutually_exclusive_group()
    turn.add_argument(
        "--bank-deg",
        type=within(80.0, "the guard's bank limit"),
        help="coordinated level turn at this bank, deg (default: straight and level)",
    )
    turn.add_argument(
        "--turn-rate-deg-s",
        type=within(360.0, "one turn a second"),
        help="coordinated turn at this rate, deg/s (default: straight and level)",
    )
    p.add_argument("--profile", metavar="YAML", help="its trim data (default: the airframe's)")
    p.add_argument("--json", action="store_true", help="print a JSON object (default: a table)")
    p.set_defaults(func=_cmd_trim)


def _cmd_modes(args: argparse.Namespace) -> int:
    from aircraft.jsbsim_load import held_notices
    from aircraft.jsbsim_plant import JSBSimError, JSBSimPlant
    from aircraft.linear import classify_modes, linearize
    from aircraft.trim import TrimError, trim

    try:
        with held_notices():
            plant = JSBSimPlant(args.aircraft)
            settings = trim_settings(args.aircraft, None, plant)
            tr = trim(plant, args.airspeed_mps, args.altitude_m, settings=settings)
            modes = classify_modes(linearize(plant, tr, settings))
    except (TrimError, JSBSimError, ValueError) as exc:
        raise UserError(str(exc)) from None
    if args.json:
        rows = [
            {
                "mode": m.name,
                "re": m.eigenvalue.real,
                "im": m.eigenvalue.imag,
                "wn_radps": m.wn_radps,
                "zeta": m.zeta,
                "time_constant_s": m.time_constant_s,
                "stable": m.stable,
                "speed_pitch_share": m.speed_pitch_share,
            }
            for m in modes
        ]
        print(json.dumps(rows, indent=2))
        return 0
    print(f"Modes of {args.aircraft} at {args.airspeed_mps:g} m/s, {args.altitude_m:g} m")
    print(f"{'mode':<20} {'eigenvalue':>22} {'wn rad/s':>9} {'zeta':>7} {'T s':>8}  stable")
    for m in modes:
        ev = f"{m.eigenvalue.real:+.4f} {m.eigenvalue.imag:+.4f}j"
        tc = f"{m.time_constant_s:8.2f}" if m.time_constant_s is not None else " " * 8
        print(f"{m.name:<20} {ev:>22} {m.wn_radps:9.4f} {m.zeta:7.3f} {tc}  {m.stable}")
    return 0


def add_modes(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("modes", help="linearise at trim and list the classic modes")
    add_trim_point_arguments(p)
    p.add_argument("--json", action="store_true", help="print a JSON object (default: a table)")
    p.set_defaults(func=_cmd_modes)
