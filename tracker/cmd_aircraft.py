"""CLI commands about the airframe: ``trim`` (and its one-line failures)."""

from __future__ import annotations

import argparse
import json
import math

from tracker.errors import UserError


def _cmd_trim(args: argparse.Namespace) -> int:
    from aircraft.jsbsim_plant import JSBSimError, JSBSimPlant
    from aircraft.trim import TrimError, trim
    from tracker.report_text import table

    try:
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
        )
    except (TrimError, JSBSimError, ValueError) as exc:
        raise UserError(str(exc)) from None
    if args.json:
        print(json.dumps(res.as_dict(), indent=2))
        return 0
    rows = [
        ("airspeed / altitude", f"{res.airspeed_mps:g} m/s / {res.altitude_m:g} m"),
        ("throttle", f"{res.throttle:.4f}"),
        ("elevator / aileron / rudder", f"{res.elevator:+.4f} / {res.aileron:+.4f} / "
         f"{res.rudder:+.4f} (norm)"),  # fmt: skip
        ("alpha / beta", f"{math.degrees(res.alpha_rad):.3f} / "
         f"{math.degrees(res.beta_rad):.3f} deg"),  # fmt: skip
        ("theta / phi", f"{math.degrees(res.theta_rad):.3f} / "
         f"{math.degrees(res.phi_rad):.3f} deg"),  # fmt: skip
        ("turn rate", f"{math.degrees(res.turn_rate_radps):.3f} deg/s"),
        ("motor current / prop speed", f"{res.motor_current_a:.2f} A / {res.prop_rpm:.0f} rpm"),
        ("thrust", f"{res.thrust_n:.2f} N"),
        ("residual_max", f"{res.residual_max:.2e} (m/s^2, rad/s^2)"),
    ]
    print(table(rows, f"Trim of {args.aircraft}"))
    return 0


def add_trim(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("trim", help="trim straight-and-level or a coordinated turn")
    p.add_argument("--aircraft", default="aerosonde", help="ours, a bundled JSBSim name, or .xml")
    p.add_argument("--airspeed-mps", type=float, required=True)
    p.add_argument("--altitude-m", type=float, default=300.0)
    p.add_argument("--heading-deg", type=float, default=0.0)
    turn = p.add_mutually_exclusive_group()
    turn.add_argument("--bank-deg", type=float, help="coordinated level turn at this bank")
    turn.add_argument("--turn-rate-deg-s", type=float, help="coordinated turn at this rate")
    p.add_argument("--json", action="store_true", help="print a JSON object")
    p.set_defaults(func=_cmd_trim)
