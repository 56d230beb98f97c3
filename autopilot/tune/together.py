"""Every designed loop judged with all the others closed (``tune``'s step 5): a loop that
misses a hard target (stability, margins) there has the loops around it turned down, or
itself when none is; the soft targets it then misses are named in its report (``missed``:
every target it misses there, which makes the profile's ``targets_met`` false)."""

from __future__ import annotations

from autopilot.profile import AutopilotProfile
from autopilot.tune import design as d

TURN_DOWN = 0.85  # a loop that misses its targets with the others closed is turned down so
TURN_DOWN_STEPS = 8


_GAINS = {
    "roll": lambda p, f: {
        "roll": p.roll.model_copy(update={"kp": p.roll.kp * f, "kd": p.roll.kd * f})
    },
    "yaw": lambda p, f: {
        "yaw": p.yaw.model_copy(update={"k_beta": p.yaw.k_beta * f, "k_r": p.yaw.k_r * f})
    },
    "heading": lambda p, f: {"heading": p.heading.model_copy(update={"kp": p.heading.kp * f})},
    "pitch": lambda p, f: {"pitch": _scaled(p.pitch, f)},
    "altitude": lambda p, f: {
        "altitude": p.altitude.model_copy(update={"pid": _scaled(p.altitude.pid, f)})
    },
    "airspeed": lambda p, f: {"airspeed": _scaled(p.airspeed, f)},
}


def _scaled(pid, f):
    return pid.model_copy(update={"kp": pid.kp * f, "ki": pid.ki * f, "kd": pid.kd * f})


# the loops that pass through each loop's signal (an outer loop can spoil its inner's margin)
OUTERS = {
    "roll": ("heading",),
    "yaw": ("heading",),
    "heading": (),
    "pitch": ("altitude",),
    "altitude": ("airspeed",),
    "airspeed": ("altitude",),
}


def together(points, p: AutopilotProfile, defs, reports):
    """Every loop judged with all the others closed. While one misses a hard target
    (stability, margins), the loops around it are turned down (``TURN_DOWN`` at a time), or
    itself when none is; the soft targets it then misses are named in its report."""
    turned = dict.fromkeys(reports, 0)
    for _ in range(TURN_DOWN_STEPS * len(reports)):
        failing = [n for n in reports if _hard_miss(points, p, defs, n)]
        if not failing:
            break
        name = failing[0]
        outers = [o for o in OUTERS[name] if o in reports and turned[o] < TURN_DOWN_STEPS]
        target = outers[0] if outers else name
        if turned[target] >= TURN_DOWN_STEPS:
            c = d.judge(points, p, defs[name], name == "yaw")
            hard = [v for v in c.violations if d.is_hard(v)]
            raise d.DesignError(f"the {name} loop, with the others closed: {hard[0]}")
        p = p.model_copy(update=_GAINS[target](p, TURN_DOWN))
        turned[target] += 1
    out = {}
    for name, rep in reports.items():
        c = d.judge(points, p, defs[name], name == "yaw")
        limit = rep.limited_by
        if turned[name]:
            limit += f"; turned down to {TURN_DOWN ** turned[name]:.2f}x with the others closed"
        missed = [v for v in c.violations if v not in rep.limited_by]
        if missed:
            limit += f"; with every loop closed it misses {', '.join(missed)}"
        rep_out = d.report(points, c, limit, name == "yaw")
        out[name] = rep_out.model_copy(update={"missed": tuple(dict.fromkeys(c.violations))})
    return p, out


def _hard_miss(points, p, defs, name: str) -> bool:
    c = d.judge(points, p, defs[name], name == "yaw")
    return any(d.is_hard(v) for v in c.violations)
