"""``uavtrack-sim design``: the tracking gains and control rate from the inner loops'
bandwidths, eqs. (26)-(28), with the reference's feasibility and, for an airframe that ships
one, the measured design map beside the bounds."""

from __future__ import annotations

import argparse
import json
import math

from tracker.cli.args import AIRSPEED, BANDWIDTH, RATE, UsageError, positive_up_to, scenario_key
from tracker.errors import UserError, did_you_mean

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


def add_design(sub: argparse._SubParsersAction) -> None:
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
