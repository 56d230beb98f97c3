"""Replay MCAP logs into a Rerun recording (.rrd) laid out by a blueprint.

It reads the log, never the simulator, so any log can be replayed, including one cut short by
a killed run or with a damaged chunk (``tracker.log.scan``: every record that can be read).
Several runs go into one recording under ``/world/<run>`` and ``/plots/<run>`` so Monte-Carlo
runs can be overlaid, each flown path in its own colour; a ``compare`` folder gives one run per
variant, labelled by it (the law, or the key's value). Everything is sent as columns
(``rr.send_columns``), not one log call per row.

Viewer frame: ENU (x east, y north, z up), declared with ViewCoordinates; the log's NED
(x north, y east, z down) is converted here, at the edge.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from tracker.errors import UserError
from tracker.log.runlog import RunLog, read_logs
from tracker.outputs import check_out_file
from tracker.viz.planned import enu as _enu
from tracker.viz.planned import send_planned
from tracker.viz.rrd_out import refuse_a_log, save, writing

TIMELINE = "sim_time"
SERIES = {  # panel entity -> (view title, [(label, source, field)])
    "x_e": ("x_e [m]", [("measured", "tracker", "x_e_m"), ("true", "tracker", "x_e_true_m")]),
    "y_e": ("y_e [m]", [("measured", "tracker", "y_e_m"), ("true", "tracker", "y_e_true_m")]),
    "psi_e": (
        "psi_e [rad]",
        [("measured", "tracker", "psi_e_rad"), ("true", "tracker", "psi_e_true_rad")],
    ),
    "airspeed": (
        "airspeed [m/s]",
        [
            ("V", "state", "airspeed_mps"),
            ("V_c", "tracker", "v_cmd_mps"),
            ("V_r", "tracker", "v_r_mps"),
        ],
    ),
    "heading": (
        "heading [rad]",
        [
            ("psi", "state", "psi_rad"),
            ("psi_c", "tracker", "psi_cmd_rad"),
            ("psi_r", "tracker", "psi_r_rad"),
        ],
    ),
    "altitude": (
        "altitude [m]",
        [("h", "state", "altitude_m"), ("h_c", "state", "altitude_cmd_m")],
    ),
    "bank": ("bank [rad]", [("phi", "state", "phi_rad"), ("phi_c", "state", "bank_cmd_rad")]),
    "pitch": (
        "pitch [rad]",
        [("theta", "state", "theta_rad"), ("theta_c", "state", "pitch_cmd_rad")],
    ),
    "controls": (
        "controls [norm]",
        [
            ("throttle", "state", "throttle_norm"),
            ("elevator", "state", "elevator_norm"),
            ("aileron", "state", "aileron_norm"),
            ("rudder", "state", "rudder_norm"),
        ],
    ),
}


# flown-path colours, one per run of a recording (the first is a single run's blue)
PALETTE = (
    (40, 120, 230),
    (230, 120, 30),
    (40, 170, 70),
    (200, 50, 160),
    (130, 90, 200),
    (20, 170, 180),
    (170, 140, 20),
    (120, 120, 120),
)
COMPARE_FILE = "compare.json"  # marks a folder of ``uavtrack-sim compare``


def _quat_enu(phi, theta, psi) -> np.ndarray:
    """Body attitude (x fwd, y right, z down) expressed in ENU, as (x, y, z, w) quaternions."""
    from tracker.angles import quat_from_euler

    q_ned = np.array(
        [
            quat_from_euler(a, b, c)
            for a, b, c in zip(np.nan_to_num(phi), np.nan_to_num(theta), psi, strict=True)
        ]
    )
    # q_enu = q(NED->ENU) * q_ned, with q(NED->ENU) = (sqrt(1/2), sqrt(1/2), 0, 0)
    s = math.sqrt(0.5)
    x, y, z, w = q_ned.T
    return np.column_stack([s * (w + z), s * (w - z), s * (y - x), s * (-x - y)])


def send_run(rec, run: RunLog, altitude_fallback_m: float = 300.0, color=PALETTE[0]) -> None:
    """Send one run's log under ``/world/<run>``, ``/plots/<run>``, ``/events``, ``/scenario``;
    ``color`` is its flown path's."""
    t, st = run.tracker, run.state
    h_ref = np.full(
        t["t_s"].size, np.nanmedian(st["altitude_cmd_m"]) if st["t_s"].size else altitude_fallback_m
    )
    base = f"/world/{run.label}"
    _send_reference(rec, base, t, h_ref)
    if run.reference_path is not None:
        send_planned(rec, base, run.reference_path, float(h_ref[0]) if h_ref.size else 300.0)
    if st["t_s"].size:
        _send_aircraft(rec, base, st, color)
    _send_series(rec, f"/plots/{run.label}", run.label, t, st)
    _send_text(rec, run)


def _send_reference(rec, base: str, t: dict, h_ref: np.ndarray) -> None:
    """The reference path and moving point, and the GPS fixes, at the control samples."""
    import rerun as rr

    tt = rr.TimeColumn(TIMELINE, duration=t["t_s"])
    ref = _enu(t["x_r_m"], t["y_r_m"], h_ref)
    rec.log(f"{base}/reference_path", rr.LineStrips3D([ref], colors=[[80, 80, 80]]), static=True)
    rec.send_columns(
        f"{base}/reference", indexes=[tt], columns=rr.Transform3D.columns(translation=ref)
    )
    rec.log(
        f"{base}/reference/marker",
        rr.Points3D([[0, 0, 0]], radii=6.0, colors=[[230, 60, 60]]),
        static=True,
    )
    gps = _enu(t["x_meas_m"], t["y_meas_m"], h_ref)
    rec.send_columns(
        f"{base}/gps",
        indexes=[tt],
        columns=rr.Points3D.columns(positions=gps).partition([1] * len(gps)),
    )


def _send_aircraft(rec, base: str, st: dict, color) -> None:
    """The flown path and the posed body axes at the state samples."""
    import rerun as rr

    ts = rr.TimeColumn(TIMELINE, duration=st["t_s"])
    pos = _enu(st["x_m"], st["y_m"], st["altitude_m"])
    step = max(1, st["t_s"].size // 5000)
    rec.log(
        f"{base}/flown_path",
        rr.LineStrips3D([pos[::step]], colors=[list(color)]),
        static=True,
    )
    rec.send_columns(
        f"{base}/aircraft",
        indexes=[ts],
        columns=rr.Transform3D.columns(
            translation=pos, quaternion=_quat_enu(st["phi_rad"], st["theta_rad"], st["psi_rad"])
        ),
    )
    # body axes as an airframe outline: nose (x), right wing (y), down (z), 3x scale
    rec.log(
        f"{base}/aircraft/body",
        rr.Arrows3D(
            vectors=[[12, 0, 0], [0, 14, 0], [0, -14, 0], [0, 0, 5]],
            colors=[[230, 60, 60], [60, 200, 60], [60, 200, 60], [60, 60, 230]],
        ),
        static=True,
    )


def _send_series(rec, plots: str, label: str, t: dict, st: dict) -> None:
    """Every time-series panel of ``SERIES`` that the log has data for."""
    import rerun as rr

    for panel, (_title, series) in SERIES.items():
        for name_in_legend, source, name in series:
            cols = t if source == "tracker" else st
            if not cols["t_s"].size or np.all(np.isnan(cols[name])):
                continue
            values = np.unwrap(cols[name]) if name == "psi_rad" else cols[name]
            idx = rr.TimeColumn(TIMELINE, duration=cols["t_s"])
            path = f"{plots}/{panel}/{name_in_legend}"
            rec.log(path, rr.SeriesLines(names=f"{label} {name_in_legend}"), static=True)
            rec.send_columns(path, indexes=[idx], columns=rr.Scalars.columns(scalars=values))


def _send_text(rec, run: RunLog) -> None:
    """The scenario as a document and the /events as a text log."""
    import rerun as rr

    if run.scenario_yaml:
        rec.log(f"/scenario/{run.label}", rr.TextDocument(run.scenario_yaml), static=True)
    if run.events:
        et = rr.TimeColumn(TIMELINE, duration=[e[0] for e in run.events])
        rec.send_columns(
            f"/events/{run.label}",
            indexes=[et],
            columns=rr.TextLog.columns(
                text=[e[2] for e in run.events], level=[e[1] for e in run.events]
            ),
        )


def blueprint(labels: list[str]):
    import rerun.blueprint as rrb

    plots = [
        rrb.TimeSeriesView(
            name=panel, origin="/plots", contents=[f"/plots/{lb}/{panel}/**" for lb in labels]
        )
        for panel in SERIES
    ]
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial3DView(name="flight (ENU, z up)", origin="/world"),
                rrb.Tabs(
                    rrb.TextLogView(name="events", origin="/events"),
                    rrb.TextDocumentView(name="scenario", origin="/scenario"),
                ),
                row_shares=[3, 1],
            ),
            rrb.Grid(*plots),
            column_shares=[2, 3],
        ),
        collapse_panels=True,
    )


def find_logs(targets: list[Path]) -> list[tuple[str, Path]]:
    """(label, run.mcap) for each target: a .mcap, a run directory, or a directory of runs,
    where each run is labelled by its folder's path below the given one (``logs/run_00003``),
    so two runs of one directory never share a label."""
    out = []
    for t in targets:
        t = Path(t)
        if (t / COMPARE_FILE).is_file():
            out += compare_logs(t)
        elif t.is_file():
            out.append((t.parent.name if t.name == "run.mcap" else t.stem, t))
        elif (t / "run.mcap").is_file():
            out.append((t.absolute().name, t / "run.mcap"))
        elif t.is_dir() and (found := sorted(t.glob("**/run.mcap"))):
            out += [(p.parent.relative_to(t).as_posix(), p) for p in found]
        elif t.exists() and not t.is_dir():
            raise UserError(f"{t}: cannot read it (not a regular file)")
        else:
            raise UserError(f"{t}: no run.mcap there")
    return out


def default_rrd(targets: list[Path], found: list[tuple[str, Path]]) -> Path:
    """Where ``replay`` writes without ``--rrd``: a compare folder's ``compare.rrd``, a
    directory of runs' ``replay.rrd`` (in that directory), else next to the first log."""
    first = Path(targets[0])
    if (first / COMPARE_FILE).is_file():
        return first / "compare.rrd"
    if first.is_dir() and not (first / "run.mcap").is_file():
        return first / "replay.rrd"
    return found[0][1].with_suffix(".rrd")


def compare_logs(folder: Path) -> list[tuple[str, Path]]:
    """(variant, log) of each variant (law, value) of a ``compare`` folder: its run 0."""
    import json

    names = (t := json.loads((folder / COMPARE_FILE).read_text())).get("variants") or t["laws"]
    found = [(name, folder / name / "logs" / "run_00000" / "run.mcap") for name in names]
    found = [(name, p) for name, p in found if p.is_file()]
    if not found:
        raise UserError(f"{folder}: a compare folder without logs of run 0")
    return found


def replay(targets: list[Path], rrd: Path | None = None) -> tuple[Path, list[RunLog]]:
    """Write one .rrd with every run of ``targets`` (default: ``default_rrd``); a damaged log
    gives what can be read. UserError before writing, RrdNotWritten after (``rrd_out``)."""
    import rerun as rr

    if rrd is not None:
        check_out_file(Path(rrd), "--rrd")
    found = find_logs(targets)
    rrd = Path(rrd) if rrd is not None else default_rrd(targets, found)
    refuse_a_log(rrd, [p for _l, p in found])  # the same file under any name (hard link too)
    logs = [log for label, p in found for log in read_logs(p, label)]  # a fleet: each vehicle
    check_out_file(rrd, "--rrd")
    if len({log.label for log in logs}) != len(logs):  # two runs both called "out"
        for i, log in enumerate(logs):
            log.label = f"{i:03d}_{log.label}"
    rec = rr.RecordingStream("uavtrack", recording_id=f"replay-{rrd.stem}")
    save(rec, rrd, blueprint([log.label for log in logs]))  # one line if it is refused
    with writing(rrd):  # a write that fails: RrdNotWritten
        rec.log("/world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        for i, log in enumerate(logs):
            send_run(rec, log, color=PALETTE[i % len(PALETTE)])
        rec.flush()
        rec.disconnect()
    return rrd, logs
