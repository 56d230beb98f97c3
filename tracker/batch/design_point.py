"""The scenario's design point for ``design-map``: the bounds of eqs. (26)-(28) it is built
with, and the inner-loop models its bandwidths came from (for the linear boundary)."""

from __future__ import annotations

from tracker.batch.design_map import RulePoint
from tracker.laws.stability import InnerLoop, TrackingLoop
from tracker.sim.kinds import aircraft_kind
from tracker.units import HZ_TO_RADPS


def rule_point(scn) -> RulePoint:
    """Build the scenario once (a JSBSim airframe trims) and read its design."""
    from tracker.sim.build import build

    b = build(scn)
    d = b.design
    return RulePoint(
        v_r_mps=d.v_r_mps,
        bandwidths_hz=(d.airspeed_bw_hz, d.heading_bw_hz),
        kx_max=d.kx_max,
        ky_max=d.ky_max,
        kx=d.kx,
        ky=d.ky,
        fc_hz=d.fc_hz,
        fc_min_hz=d.fc_min_hz,
        omega_r_radps=d.omega_r_max_radps,
        aircraft_step_hz=scn.sim_hz / b.aircraft.ticks_per_step,
    )


def inner_loops(scn, rule: RulePoint) -> tuple[InnerLoop, InnerLoop, str]:
    """(airspeed loop, heading loop, where they come from): the kinematic aircraft's own
    transfer functions; for JSBSim the profile's fitted models at the identified airspeed
    nearest V_r, else first-order loops of the design's bandwidths."""
    from aircraft.kinematic import inner_loop_tf

    if "kinematic" in aircraft_kind(scn.aircraft).acts_on:  # its own inner loops
        k = scn.kinematic
        loops = []
        for bw in (k.airspeed_bw_hz, k.heading_bw_hz):
            g = inner_loop_tf(bw, k.order, k.zeta, 0.0)
            loops.append(InnerLoop(tuple(g.num[0][0]), tuple(g.den[0][0]), k.delay_s))
        return loops[0], loops[1], f"kinematic inner loops (order {k.order})"
    from tracker.sim.jsbsim_checks import load_scenario_profile

    pts = load_scenario_profile(scn).identified_points
    fitted = [p for p in pts if p.airspeed_model is not None and p.heading_model is not None]
    if fitted:
        p = min(fitted, key=lambda p: abs(p.airspeed_mps - rule.v_r_mps))
        v, h = p.airspeed_model, p.heading_model
        return (
            InnerLoop(tuple(v.num), tuple(v.den), v.delay_s),
            InnerLoop(tuple(h.num), tuple(h.den), h.delay_s),
            f"the profile's fitted models at {p.airspeed_mps:g} m/s",
        )
    bv, bpsi = (HZ_TO_RADPS * b for b in rule.bandwidths_hz)
    return InnerLoop.first_order(bv), InnerLoop.first_order(bpsi), "first-order, B_v and B_psi"


def tracking_loop(scn, rule: RulePoint) -> tuple[TrackingLoop, str]:
    v, h, source = inner_loops(scn, rule)
    return TrackingLoop.of(v, h, rule.v_r_mps, rule.omega_r_radps), source
