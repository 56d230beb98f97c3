"""``uavtrack-sim tune``: an autopilot profile for any JSBSim fixed-wing (autopilot/tune/)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tracker.cli.args import ALTITUDE, scenario_key, whole_in
from tracker.errors import UserError
from tracker.outputs import check_out_file

EXIT_MISSED = 1  # a profile whose loops miss their targets, written but not accepted


def _cmd_tune(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from aircraft.airframe_files import JSBSimError, check_airframe
    from aircraft.trim import TrimError
    from autopilot.identify.report import refuse_package_path
    from autopilot.tune.design import DesignError
    from autopilot.tune.envelope import EnvelopeError
    from autopilot.tune.pipeline import TuneSettings, n_steps, tune, write_tuned

    out = Path(args.out)
    refuse_package_path(out, "--out")
    check_out_file(out, "--out")
    try:
        settings = TuneSettings(
            altitude_m=args.altitude_m,
            rate_hz=args.rate_hz,
            n_speeds=args.speeds,
            fine=not args.coarse,
            identify=not args.no_identify,
        )
    except ValueError as exc:
        raise UserError(str(exc)) from None
    try:
        xml = check_airframe(args.aircraft)  # before the progress bar: one line, nothing else
    except JSBSimError as exc:
        raise UserError(f"--aircraft: {exc}") from None
    if out.exists() and out.samefile(xml):
        raise UserError(f"--out {out}: is the airframe's own file ({xml}), which tune reads")
    bar = tqdm(
        total=n_steps(settings), desc=f"tune {args.aircraft}", unit="step", disable=args.quiet
    )

    def step(what: str) -> None:
        bar.set_postfix_str(what)
        bar.update(1)

    try:
        tuned = tune(args.aircraft, settings, step)
    except (EnvelopeError, TrimError, DesignError, JSBSimError) as exc:
        raise UserError(f"cannot tune {args.aircraft}: {exc}") from None
    finally:
        bar.close()
    write_tuned(tuned, args.aircraft, out)
    if args.json:
        print(json.dumps(tuned.profile.model_dump(mode="json"), indent=2))
    elif not args.quiet:
        print(tune_table(tuned, args.aircraft))
    print(f"wrote {out}", file=sys.stderr if args.json else sys.stdout)
    return _verdict(tuned.profile.tuned, out, args.accept)


def _verdict(rep, out: Path, accept: bool) -> int:
    """0 when every loop meets its targets; else a warning line per loop that misses them
    (whatever --quiet or --json: a poor profile is never silent) and exit 1 unless --accept."""
    if rep.targets_met:
        return 0
    for miss in rep.misses():
        print(f"uavtrack-sim: warning: {miss} (with every loop closed)", file=sys.stderr)
    if accept:
        print(
            f"uavtrack-sim: warning: {out} written with targets_met: false (--accept); a run "
            "with it says so at its start",
            file=sys.stderr,
        )
        return 0
    print(
        f"uavtrack-sim: error: {out} misses its targets (written with targets_met: false); "
        "--accept to take it as it is",
        file=sys.stderr,
    )
    return EXIT_MISSED


def tune_table(tuned, aircraft: str) -> str:
    """Each loop: linear bandwidth and identified one per airspeed, the worst margins, and
    what limits it."""
    p, env = tuned.profile, tuned.envelope
    rep = p.tuned
    speeds = ", ".join(f"{v:.4g}" for v in rep.speeds_mps)
    lines = [
        f"{aircraft}: envelope {p.envelope.v_min_mps:g}-{p.envelope.v_max_mps:g} m/s at "
        f"{tuned.altitude_m:g} m (lowest trim {env.stall_mps:.3g} m/s: {env.stall_reason}; "
        f"fastest at <= 90 % throttle: {env.v_max_reason}); designed at {speeds} m/s in "
        f"{tuned.seconds:.0f} s",
        f"{'loop':<9} {'linear B [Hz]':<20} {'JSBSim B [Hz]':<20} {'JSBSim step %':<16} "
        f"{'PM':>4} {'GM dB':>6}  limited by",
    ]
    for name, r in rep.loops.items():
        lin = " ".join(f"{x.bandwidth_hz:.3g}" if x.bandwidth_hz else "-" for x in r.points)
        ide = " ".join(f"{b:.3g}" for b in r.identified_bw_hz) or "-"
        over = " ".join(f"{o:.0f}" for o in r.identified_overshoot_pct) or "-"
        pm = min(x.phase_margin_deg for x in r.points)
        gm = min(x.gain_margin_db for x in r.points)
        lines.append(
            f"{name:<9} {lin:<20} {ide:<20} {over:<16} {pm:4.0f} {gm:6.1f}  {r.limited_by}"
        )
    if rep.envelope_note:
        lines.append(rep.envelope_note)
    lines += [f"warning: {miss} with every loop closed" for miss in rep.misses()]
    return "\n".join(lines)


def add_tune(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "tune",
        help="find the envelope, design and identify the autopilot of any JSBSim fixed-wing",
    )
    p.add_argument(
        "--aircraft",
        required=True,
        help="ours, a bundled JSBSim aircraft name, or an .xml path (required)",
    )
    p.add_argument(
        "--altitude-m", type=ALTITUDE, default=300.0, help="design altitude, m (default: 300)"
    )
    p.add_argument(
        "--out", required=True, metavar="PROFILE.yaml", help="the profile to write (required)"
    )
    p.add_argument(
        "--rate-hz",
        type=scenario_key("rate_hz", model="profile"),
        default=20.0,
        help="the autopilot's rate, Hz (default: 20)",
    )
    p.add_argument(
        "--speeds", type=whole_in(3, 20), default=3, help="airspeeds designed at, >= 3 (default: 3)"
    )
    p.add_argument(
        "--coarse", action="store_true", help="coarser design grids, faster (default: fine)"
    )
    p.add_argument(
        "--no-identify",
        action="store_true",
        help="skip the identification on JSBSim (default: identify)",
    )
    p.add_argument(
        "--json", action="store_true", help="print the profile as JSON (default: a table)"
    )
    p.add_argument(
        "--quiet", action="store_true", help="no progress bar, no table (default: both shown)"
    )
    p.add_argument(
        "--accept",
        action="store_true",
        help="exit 0 with a profile whose loops miss their targets (default: exit 1)",
    )
    p.set_defaults(func=_cmd_tune)
