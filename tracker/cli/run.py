"""``uavtrack-sim run scenario.yaml`` (or just ``uavtrack-sim scenario.yaml``)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from tracker.cli.args import add_set_argument, parse_overrides
from tracker.cli.stdout import silence
from tracker.cli.text import table
from tracker.errors import ExitStatus, FlightError, UserError

if TYPE_CHECKING:  # the parser imports this module: the flight's modules only to fly
    from tracker.api.summary import Summary


def _cmd_run(args: argparse.Namespace) -> int:
    # the scenario is read before the flight's modules are imported: a bad one is refused
    # without importing JSBSim, the log writer or the figure's helper; a mistyped file name or
    # --set before the scenario's models are built
    from tracker.api.scenario_files import existing_file

    if args.out is not None and not args.out.strip():
        raise UserError("--out: an empty path (give a folder, or leave --out out for the default)")
    overrides = parse_overrides(args.set) + ([("seed", args.seed)] if args.seed is not None else [])
    existing_file(args.scenario)
    from tracker.api.scenarios import load_scenario

    scn = load_scenario(args.scenario, overrides)
    out = Path(args.out) if args.out else Path("runs") / Path(args.scenario).stem
    if scn.vehicles is not None:  # a fleet: one row per vehicle
        return _run_fleet(args, scn, out)
    from tracker.viz.fig5 import prestart

    prestart()  # the figure's helper imports matplotlib while the flight's modules load
    from tracker.api.flight import fly

    try:
        flight = fly(
            scn,
            out=out,
            progress=not args.quiet,
            force=args.force,
            on_warning=_warn,
        )
        status = ExitStatus.OK
    except FlightError as exc:  # it flew, and did not end as asked: its table still prints
        flight, status = exc.flight, exc.exit_status
    s = flight.summary
    if not args.quiet:  # the files are written: a console that fails loses only the text
        say(table(_rows(s, out), f"{s.scenario} (seed {s.seed})"), sys.stdout)
        say(verdict_line(s), sys.stdout)
    if flight.unwritten or flight.fault:  # the log or the folder failed: one line, whatever --quiet
        lost = f"; not written: {', '.join(flight.unwritten)}" if flight.unwritten else ""
        what = s.reason or f"the flight {s.status}, but not all its files were written"
        say(f"uavtrack-sim: error: {what}{lost}", sys.stderr)
    return status


def _warn(line: str) -> None:
    """A design warning, said on stderr before the flight."""
    say(f"uavtrack-sim: warning: {line}", sys.stderr)


def _run_fleet(args: argparse.Namespace, scn, out: Path) -> int:
    """A fleet scenario (``vehicles:``), flown by ``tracker.fly`` as a single flight is: its
    table has one row per vehicle."""
    from tracker.api.flight import fly

    try:
        flight = fly(scn, out=out, progress=not args.quiet, force=args.force, on_warning=_warn)
        status = ExitStatus.OK
    except FlightError as exc:  # it flew, and did not end as asked: its table still prints
        flight, status = exc.flight, exc.exit_status
    if not args.quiet:
        say(flight.text(), sys.stdout)
    if flight.unwritten or flight.fault:  # the log or the folder failed: one line, whatever --quiet
        lost = f"; not written: {', '.join(flight.unwritten)}" if flight.unwritten else ""
        what = flight.summary["reason"] or (
            f"the flight {flight.status}, but not all its files were written"
        )
        say(f"uavtrack-sim: error: {what}{lost}", sys.stderr)
    return status


def say(text: str, stream) -> None:
    """Print a line to ``stream`` if it takes it. A closed stream (None), a full disk or a
    reader gone (EPIPE) is not an outcome of the flight: the text is dropped, and the stream
    is pointed at /dev/null so that the flush at exit does not fail either."""
    if stream is None:
        return
    try:
        print(text, file=stream, flush=True)
    except (OSError, ValueError):
        silence(stream)


def _rows(s: Summary, out: Path) -> list[tuple[str, str]]:
    """The metrics table printed after a run."""
    m = s.metrics
    nan = float("nan")
    get = (lambda name: getattr(m, name)) if m else (lambda name: nan)
    conv = m.time_to_converge_s if m else None
    r_c = m.converge_radius_m if m else float("nan")
    d, g = s.design, s.gains
    rows = [
        ("status", s.status + (f" ({s.reason})" if s.reason else "")),
        ("gains k_x / k_y", f"{g['k_x']:.4g} 1/s / {g['k_y']:.4g} 1/m ({g['source']})"),
        (
            "design margins (26)-(28)",
            f"k_x {d['kx_margin']:.0%} of {d['kx_max']:.4g}, k_y {d['ky_margin']:.0%} of "
            f"{d['ky_max']:.4g}, f_c {d['fc_hz']:g} Hz >= {d['fc_min_hz']:.3g} Hz",
        ),
        (
            f"rms position error (t >= {s.resolved_scenario['t_settle_s']:g} s)",
            f"{get('rms_pos_err_m'):.3f} m",
        ),
        ("rms / max path error", f"{get('rms_path_err_m'):.3f} / {get('max_path_err_m'):.2f} m"),
        (
            "rms / max along-track error",
            f"{get('rms_along_err_m'):.3f} / {get('max_along_err_m'):.2f} m",
        ),
        ("rms x_e / y_e", f"{get('rms_xe_m'):.3f} / {get('rms_ye_m'):.3f} m"),
        ("mean y_e", f"{get('mean_ye_m'):+.3f} m"),
        ("rms psi_e", f"{get('rms_psie_rad'):.4f} rad"),
        ("max position error", f"{get('max_pos_err_m'):.2f} m"),
        (
            "navigation rms error",
            f"position {get('rms_nav_pos_err_m'):.3f} m, heading "
            f"{get('rms_nav_psi_err_rad'):.4f} rad",
        ),
        (f"time to converge (< {r_c:g} m)", "never" if conv is None else f"{conv:.1f} s"),
        ("V_c saturated", f"{get('vc_saturated_frac'):.1%}"),
        ("bank command saturated", _bank_frac(get("bank_saturated_frac"))),
        ("sim / wall time", f"{s.sim_time_s:.0f} s / {s.wall_time_s:.2f} s"),
        ("output", f"{out}/run.mcap, summary.json, fig5.png"),
    ]
    rows += [("design warning", v) for v in d["violations"]]
    rows += [("design warning", v) for v in d.get("marginal", ())]
    for sat in s.saturations:
        end = "end of run" if sat.ongoing else f"{sat.end_s:.1f} s"
        rows.append((f"{sat.what} saturated", f"from {sat.start_s:.1f} s to {end}"))
    return rows


def verdict_line(s: Summary) -> str:
    """The tracking verdict on its own line (the exit status does not carry it)."""
    path = s.metrics.path_tracking if s.metrics else None
    return (  # the trajectory verdict last: the run's verdict
        f"path: {(path or 'unknown').upper()} ({s.path_tracking_reason})\n"
        f"tracking: {(s.tracking or 'unknown').upper()} ({s.tracking_reason})"
    )


def _bank_frac(frac: float) -> str:
    return "- (no bank command: kinematic aircraft)" if frac != frac else f"{frac:.1%}"


def add_run(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="fly a scenario (also: uavtrack-sim scenario.yaml)")
    p.add_argument("scenario", help="scenario YAML file (required)")
    p.add_argument("--out", help="output folder (default: runs/<scenario file stem>)")
    p.add_argument("--seed", type=int, help="the run's seed (default: the scenario's seed)")
    add_set_argument(p)
    p.add_argument(
        "--quiet",
        action="store_true",
        help="no progress bar, no table, no verdict line (default: all shown)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="replace a previous run's files in --out (refused if it holds anything else; "
        "default: refuse a folder that is not empty)",
    )
    p.set_defaults(func=_cmd_run, fast_exit=True)  # one flight: no thread outlives it
