"""What a flight writes to ``/events`` and the metadata records beside its messages: the
design (gains, bandwidths, violations) at t = 0 and, after the flight, the findings of
``tracker.sim.metrics.analyse`` at the sim times they happened."""

from __future__ import annotations

import json
import math

from tracker.log.path_record import path_metadata, scene_update
from tracker.log.writer import McapLogger
from tracker.sim.build import Built
from tracker.sim.metrics import Analysis
from tracker.sim.registry import law_entry
from tracker.sim.scenario import Scenario
from tracker.sim.verdict import CONVERGED, LOST, SATURATION_HOLD_S


def log_setup(mcap: McapLogger, scn: Scenario, b: Built) -> None:
    """The metadata records ``scenario`` and ``law``, and the design at t = 0."""
    mcap.metadata("scenario", {"yaml": scn.to_yaml(), "seed": str(scn.seed), "name": scn.name})
    mcap.metadata("law", {"name": b.law.name, "params": json.dumps(dict(b.law.params()))})
    if b.mission is not None:
        m = b.mission
        x, y = m.polyline(m.drawn_to_m(scn.duration_s))
        labels = m.mark_points()
        scene = scene_update(x, y, -scn.altitude_m, labels)
        mcap.reference_path(scene, path_metadata(m.kind, x, y, labels))
    d = b.design
    for v in d.violations:
        mcap.event(0.0, "warning", f"design: {v}")
    mcap.event(
        0.0,
        "info",
        f"gains k_x = {d.kx:.4g} 1/s, k_y = {d.ky:.4g} 1/m ({d.gains_source}; "
        f"{d.kx_margin:.0%} of k_x_max = {d.kx_max:.4g}, {d.ky_margin:.0%} of k_y_max = "
        f"{d.ky_max:.4g}, f_c min {d.fc_min_hz:.3g} Hz); B_v = {b.bandwidths_hz[0]:g} Hz, "
        f"B_psi = {b.bandwidths_hz[1]:g} Hz ({b.bandwidth_source})",
    )
    if len(d.ends) > 1:  # a range of airspeeds: the margins at its ends
        mcap.event(
            0.0,
            "info",
            "margins at the ends of the airspeeds flown: "
            + "; ".join(
                f"{e.v_mps:.4g} m/s: k_x {e.kx_margin:.0%} of {e.kx_max:.4g}, k_y "
                f"{e.ky_margin:.0%} of {e.ky_max:.4g} (B_v {e.airspeed_bw_hz:.4g} Hz, B_psi "
                f"{e.heading_bw_hz:.4g} Hz)"
                for e in d.ends
            ),
        )


def saturation_names(b: Built) -> dict[str, str]:
    """How each kind of saturation reads in an event. A law whose registry entry has a
    ``saturation_note`` (what it does when the envelope clips its speed) has it added to the
    V_c events."""
    env = b.envelope
    lim = f"{math.degrees(b.bank_limit_rad):g}" if b.bank_limit_rad is not None else "?"
    note = law_entry(b.law.name).saturation_note
    return {
        "V_c": f"V_c at the airspeed envelope [{env.v_min_mps:g}, {env.v_max_mps:g}] m/s"
        + (f" ({note})" if note else ""),
        "bank": f"bank command at the autopilot's +-{lim} deg limit",
    }


def log_analysis(mcap: McapLogger, a: Analysis, t_end_s: float, what: dict[str, str]) -> None:
    """Write the findings of ``analyse`` to /events at their sim times: each saturation held
    longer than SATURATION_HOLD_S (a warning at its start, naming start and end), the moment
    the track was lost (an error), and the verdict at the end of the run."""
    for sat in a.saturations:
        until = ", still at the end of the run" if sat.ongoing else ""
        mcap.event(
            sat.start_s,
            "warning",
            f"{what[sat.what]} for more than {SATURATION_HOLD_S:g} s: from t = "
            f"{sat.start_s:.2f} s to {sat.end_s:.2f} s ({sat.end_s - sat.start_s:.2f} s{until})",
        )
    for p in a.marks:  # each leg entered, each waypoint passed, the path's end
        what = "entered" if p.kind == "leg" else "reached" if p.kind == "end" else "passed"
        if p.t_passed_s is None:
            mcap.event(
                t_end_s,
                "warning",
                f"{p.label}: not {what} (scheduled at t = {p.t_scheduled_s:.2f} s)",
            )
            continue
        mcap.event(
            p.t_passed_s,
            "info",
            f"{p.label} {what} at t = {p.t_passed_s:.2f} s (scheduled {p.t_scheduled_s:.2f} s: "
            f"{p.error_s:+.2f} s)",
        )
    tr = a.tracking
    if tr.verdict == LOST:
        mcap.event(tr.lost_at_s, "error", f"track lost: {tr.reason}")
    level = {CONVERGED: "info", LOST: "error"}.get(tr.verdict, "warning")
    mcap.event(t_end_s, level, f"tracking {tr.verdict}: {tr.reason}")
