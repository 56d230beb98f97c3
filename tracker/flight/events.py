"""What a flight writes to ``/events`` and the metadata records beside its messages: the
design (gains, bandwidths, violations) at t = 0 and, after the flight, the findings of
``tracker.sim.metrics.analyse`` at the sim times they happened."""

from __future__ import annotations

import json
import math

import numpy as np

from tracker.log.path_record import path_metadata
from tracker.log.writer import McapLogger
from tracker.messages import ReferencePose
from tracker.sim.build import Built
from tracker.sim.loop import Observer
from tracker.sim.metrics import Analysis
from tracker.sim.registry import law_entry
from tracker.sim.scenario import Scenario
from tracker.sim.verdict import CONVERGED, LOST, SATURATION_HOLD_S, held_episodes


def log_setup(mcap: McapLogger, scn: Scenario, b: Built) -> None:
    """The metadata records ``scenario`` and ``law``, and the design at t = 0."""
    mcap.metadata("scenario", {"yaml": scn.to_yaml(), "seed": str(scn.seed), "name": scn.name})
    mcap.metadata("law", {"name": b.law.name, "params": json.dumps(dict(b.law.params()))})
    if b.mission is not None:
        m = b.mission
        x, y = m.polyline(m.drawn_to_m(scn.duration_s))
        labels = m.mark_points()
        mcap.reference_path(path_metadata(m.kind, x, y, labels), -scn.altitude_m)
    d = b.design
    for v in design_warnings(d):
        mcap.event(0.0, "warning", v)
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


def design_warnings(d) -> list[str]:
    """The design's warnings, one line each, as /events and the console (before the flight)
    say them: every violation, then every ``marginal`` demand (the gusts' margin)."""
    return [f"design: {v}" for v in d.violations] + [f"design: {v}" for v in d.marginal]


def say_design_warnings(d, say) -> None:
    """``say(line)`` for each of ``design_warnings`` (nothing if ``say`` is None)."""
    for line in design_warnings(d) if say is not None else ():
        say(line)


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
    levels = {CONVERGED: "info", LOST: "error"}
    if a.path is not None:  # the path verdict beside it (the path error, whatever the timing)
        mcap.event(
            t_end_s,
            levels.get(a.path.verdict, "warning"),
            f"path {a.path.verdict}: {a.path.reason}",
        )
    mcap.event(t_end_s, levels.get(tr.verdict, "warning"), f"tracking {tr.verdict}: {tr.reason}")


class HeldRecorder(Observer):
    """At every control sample, whether a law that says so (a ``held(ref, nav)`` method, as
    ``low2010_wind``'s) held its course and its ground speed: the wind can beat the aircraft,
    and the law then flies the least drift or the least ground speed (its docstring)."""

    def __init__(self, held) -> None:
        self._held = held
        self.t_s: list[float] = []
        self.flags: list[tuple[bool, bool]] = []

    def on_control(self, s, state, nav=None) -> None:
        ref = ReferencePose(s.t_s, s.x_r_m, s.y_r_m, s.psi_r_rad, s.v_r_mps, s.omega_r_radps)
        self.t_s.append(s.t_s)
        self.flags.append(self._held(ref, nav))


def held_recorder(law) -> HeldRecorder | None:
    """A ``HeldRecorder`` for a law whose registry entry says it reports ``held``; None for
    the others."""
    return HeldRecorder(law.held) if law_entry(law.name).reports_held else None


HELD_WHAT = (
    "the course cannot be held: no airspeed of the envelope makes progress along it (the "
    "wind beats the aircraft), so the law heads into the wind at v_max, the least drift",
    "the ground speed cannot be held: the tail wind is stronger than the slowest the "
    "envelope flies (or the wind beats v_max), so the law flies the least ground speed",
)


def held_lines(rec: HeldRecorder) -> list[tuple[float, str]]:
    """(time, line) for each stretch of more than SATURATION_HOLD_S without course or
    ground speed held, and the total time spent so."""
    t = np.asarray(rec.t_s, float)
    flags = np.asarray(rec.flags, bool).reshape(-1, 2)
    out = []
    for col, what in enumerate(HELD_WHAT):
        lost = ~flags[:, col]
        if not lost.any():
            continue
        eps = held_episodes(t, lost)
        total_s = float(np.sum(lost[:-1] * np.diff(t))) if t.size > 1 else 0.0
        for ep in eps:
            until = ", still at the end of the run" if ep.ongoing else ""
            out.append(
                (
                    ep.start_s,
                    f"{what}: from t = {ep.start_s:.2f} s to {ep.end_s:.2f} s "
                    f"({ep.duration_s:.2f} s{until})",
                )
            )
        if eps:
            out.append((float(t[-1]), f"{what}: {total_s:.1f} s of the {t[-1] - t[0]:.1f} s"))
    return out


def log_held(mcap: McapLogger, rec: HeldRecorder | None) -> None:
    """Write ``held_lines`` to /events as warnings at their sim times."""
    if rec is None:
        return
    for t_s, line in held_lines(rec):
        mcap.event(t_s, "warning", line)


def log_faults(mcap: McapLogger, faults) -> None:
    """Each timed event's start and end on /events at its sim time (name ``fault``)."""
    if faults is None:
        return
    for tr in faults.transitions:
        mcap.event(tr.t_s, "warning", f"event {tr.index} {tr.text}", name="fault")


def fault_spans(faults) -> dict[str, np.ndarray]:
    """The events' (start, end) times for fig5.png (end NaN: it lasts past the flight)."""
    if faults is None or not faults.transitions:
        return {}
    spans: dict[int, list[float]] = {}
    for tr in faults.transitions:
        spans.setdefault(tr.index, [math.nan, math.nan])[0 if tr.starts else 1] = tr.t_s
    starts, ends = zip(*spans.values(), strict=True)
    return {"event_start_s": np.array(starts), "event_end_s": np.array(ends)}


def log_fleet_faults(fleet, views: list, writer, coordination: list) -> None:
    """A fleet's timed events on /events at their sim times: each vehicle's (its view, name
    ``<id>/fault``) and the network's link outages (the fleet's, name ``fault``; the end says
    how many messages the outage lost), each named by its key in the fleet's scenario
    (``events.2``, ``vehicles.1.events.0``: ``tracker.sim.fleet_events``). ``coordination``:
    the control samples flown (``fleet.CoordinationSample``)."""
    from tracker.sim.fleet_events import event_labels, link_gate, lost_during

    scn = fleet.scenario
    for i, (v, view) in enumerate(zip(fleet.vehicles, views, strict=True)):
        faults = v.built.faults
        labels = event_labels(scn, i)
        for tr in faults.transitions if faults is not None else ():
            view.event(tr.t_s, "warning", f"{labels[tr.index]} {tr.text}", name="fault")
    gate = link_gate(scn, fleet.ids) if coordination else None
    if gate is None:
        return
    n_c, dt = scn.rates.ticks_per_control, scn.rates.dt_s
    flown = min(scn.n_ticks, len(coordination) * n_c)
    lost = np.array([c.lost_link for c in coordination])
    for s in gate.plan:
        text = s.event.describe()
        if s.start_tick < flown:
            writer.event(s.start_tick * dt, "warning", f"events.{s.index} starts: {text}", "fault")
        if s.end_tick <= flown:
            n = lost_during(s, n_c, lost)
            line = f"events.{s.index} ends: {text}: {n} messages lost to the outage"
            writer.event(s.end_tick * dt, "warning", line, "fault")
