"""The keys of the path-following laws under ``tracker.law`` (``{kind: l1, ...}``): the
pydantic models of ``tracker.laws.l1``, ``npfg``, ``vector_field`` and ``kanayama``, here apart
from the laws' code so that validating a scenario builds them without importing any law (the
registry, ``tracker.sim.registry``, imports a law when a flight makes it). Each law's module
says how a key left out (None) is derived from the design; the laws re-export their model.
"""

from __future__ import annotations

import math

from pydantic import Field

from tracker.config import Frozen


class L1Params(Frozen):
    """``tracker.law: {kind: l1, ...}``; None: derived from the design (``tracker.laws.l1``)."""

    period_s: float | None = Field(None, gt=0, le=600)  # ArduPilot's range is 1-60 s
    damping: float = Field(1.0 / math.sqrt(2.0), ge=0.3, le=1.0)  # ArduPilot: 0.6-1.0
    speed_loop: bool = True  # the along-track speed loop; False: V_c = V_r
    k_s_per_s: float | None = Field(None, gt=0, le=10)  # default: the design's k_x, eq. (26)
    window_s: float = Field(60.0, gt=0, le=3600)  # path search around the reference time


class NpfgParams(Frozen):
    """``tracker.law: {kind: npfg, ...}``; None: derived from the design (``tracker.laws.npfg``)."""

    period_s: float | None = Field(None, gt=0, le=600)
    damping: float = Field(0.7071, gt=0, le=1.0)  # PX4 constrains it to (0, 1]
    roll_time_constant_s: float | None = Field(None, ge=0, le=10)  # 0: no lower bound
    speed_loop: bool = True  # the along-track speed loop; False: V_c = V_r
    k_s_per_s: float | None = Field(None, gt=0, le=10)  # default: the design's k_x, eq. (26)
    window_s: float = Field(60.0, gt=0, le=3600)  # path search around the reference time


class VectorFieldParams(Frozen):
    """``tracker.law: {kind: vector_field, ...}``; None: derived (``tracker.laws.vector_field``)."""

    chi_inf_rad: float = Field(math.pi / 2, gt=0, le=math.pi / 2)  # Nelson: (0, pi/2]
    k_path_per_m: float | None = Field(None, gt=0, le=10)
    # the heading rate of the path's turn to the heading autopilot; None: the scenario's
    # tracker.turn_rate_feedforward
    turn_rate_feedforward: bool | None = None
    speed_loop: bool = True  # the along-track speed loop; False: V_c = V_r
    k_s_per_s: float | None = Field(None, gt=0, le=10)  # default: the design's k_x, eq. (26)
    window_s: float = Field(60.0, gt=0, le=3600)  # path search around the reference time


class KanayamaParams(Frozen):
    """``tracker.law: {kind: kanayama, ...}``; None: derived (``tracker.laws.kanayama``)."""

    k_x_per_s: float | None = Field(None, gt=0, le=10)
    k_y_per_m2: float | None = Field(None, gt=0, le=1)
    k_psi_per_m: float | None = Field(None, gt=0, le=1)
    zeta: float = Field(1.0, gt=0, le=2)  # damping of the defaults (Kanayama: critical)
