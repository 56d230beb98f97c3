"""A point-mass aircraft at constant speed in calm air, for the laws' closed forms.

Bank-commanding laws turn it at g tan(phi_c) / V (the coordinated turn, the roll taken as
instantaneous); heading-commanding laws through a first-order heading loop of bandwidth
``heading_bw_radps`` plus their turn-rate feedforward. The law is called every ``dt_s`` with
the reference pose of that time (straight from the path's samples) and a NavEstimate of the
true state (no noise, calm air: zero wind estimate).
"""

from __future__ import annotations

import math

import numpy as np

from tracker.laws.path import ReferencePath
from tracker.messages import NavEstimate, ReferencePose
from tracker.reference.generator import Segment
from tracker.reference.mission import MARGIN_S, segments_mission
from tracker.units import G_MPS2


def line_path(v_mps: float = 25.0, duration_s: float = 200.0, fs_hz: float = 50.0):
    """A straight path north from the origin at V_r = v_mps."""
    return segments_mission((0.0, 0.0, 0.0), [Segment(duration_s, v_mps, 0.0)], duration_s)


def circle_path(v_mps=25.0, omega_radps=0.05, duration_s=300.0, fs_hz=50.0) -> ReferencePath:
    """The paper's circle (radius v / omega), starting north from the origin."""
    segs = [Segment(duration_s, v_mps, omega_radps)]
    return segments_mission((0.0, 0.0, 0.0), segs, duration_s + MARGIN_S)


def ref_at(path: ReferencePath, t_s: float) -> ReferencePose:
    return path.pose_at_t(t_s)


def nav(x_m: float, y_m: float, chi_rad: float, v_mps: float) -> NavEstimate:
    """The true state as the navigation block would give it in calm air."""
    return NavEstimate(
        x_m, y_m, chi_rad, v_mps * math.cos(chi_rad), v_mps * math.sin(chi_rad), v_mps, 0.0, 0.0
    )


def fly(law, path, x0, y0, chi0, v_mps, t_end_s, dt_s=0.01, heading_bw_radps=None):
    """Columns t, x, y, chi of the closed loop (Euler steps of dt_s; the law at every one)."""
    n = round(t_end_s / dt_s)
    out = np.empty((n + 1, 4))
    x, y, chi, prev = x0, y0, chi0, chi0
    for k in range(n + 1):
        t = k * dt_s
        out[k] = (t, x, y, chi)
        o = law(ref_at(path, t), nav(x, y, chi, v_mps), prev)
        prev = o.psi_cmd_rad
        if math.isfinite(o.bank_cmd_rad):
            rate = G_MPS2 * math.tan(o.bank_cmd_rad) / v_mps
        else:
            rate = o.turn_rate_ff_radps + heading_bw_radps * (o.psi_cmd_rad - chi)
        x += dt_s * v_mps * math.cos(chi)
        y += dt_s * v_mps * math.sin(chi)
        chi += dt_s * rate
    return {"t_s": out[:, 0], "x_m": out[:, 1], "y_m": out[:, 2], "chi_rad": out[:, 3]}
