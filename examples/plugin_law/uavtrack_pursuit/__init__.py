"""Pure pursuit of a carrot on the reference: a tracking law registered from another package.

The carrot is the point ``lookahead_m`` ahead of the reference pose along its heading; the law
steers the aircraft's heading straight at it and corrects the along-track error with the
designed k_x (eq. 26 of Low (2010) bounds it):

    psi_c = atan2(y_r + L sin psi_r - y, x_r + L cos psi_r - x)
    V_c   = V_r + k_x x_e                     (x_e along-track, eq. 8; clipped to the envelope)

On the reference (x_e = y_e = 0) the carrot is dead ahead: psi_c = psi_r and V_c = V_r. A
cross-track error y_e (aircraft on the reference's heading) turns the heading by atan(y_e / L)
towards the reference. It reads the navigation estimate's position and heading only, and flies
any aircraft with a heading loop (no bank command, ``needs_bank`` False).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pydantic import Field

from tracker.angles import unwrap_near
from tracker.config import Frozen
from tracker.laws.base import Envelope, LawOutput
from tracker.laws.error import tracking_error
from tracker.messages import NavEstimate, ReferencePose
from tracker.sim.registry import LawContext, LawEntry


class PursuitParams(Frozen):
    """``tracker.law: {kind: pure_pursuit, lookahead_m: ...}``."""

    lookahead_m: float = Field(80.0, gt=0, le=10_000)  # the carrot's distance ahead


@dataclass(frozen=True)
class PurePursuit:
    """The law: a pure function of the reference, the estimate and the last heading command."""

    lookahead_m: float
    k_x_per_s: float
    envelope: Envelope
    name: str = "pure_pursuit"

    def __call__(
        self, ref: ReferencePose, nav: NavEstimate, psi_cmd_prev_rad: float | None
    ) -> LawOutput:
        err = tracking_error(ref, nav)
        cx = ref.x_m + self.lookahead_m * math.cos(ref.psi_rad)
        cy = ref.y_m + self.lookahead_m * math.sin(ref.psi_rad)
        psi_c = math.atan2(cy - nav.y_m, cx - nav.x_m)
        near = nav.psi_rad if psi_cmd_prev_rad is None else psi_cmd_prev_rad
        v_unsat = ref.v_mps + self.k_x_per_s * err.x_e_m
        return LawOutput(err, self.envelope.clip(v_unsat), v_unsat, unwrap_near(psi_c, near))

    def params(self) -> dict[str, float]:
        return {"lookahead_m": self.lookahead_m, "k_x": self.k_x_per_s}


def make(params: PursuitParams, ctx: LawContext) -> PurePursuit:
    """The law with the run's designed k_x and airspeed envelope."""
    return PurePursuit(params.lookahead_m, ctx.design.kx, ctx.envelope)


ENTRY = LawEntry(
    name="pure_pursuit",
    params=PursuitParams,
    make=make,
    summary="pure pursuit of a carrot lookahead_m ahead on the reference; V_c = V_r + k_x x_e",
    turn_rate_feedforward=False,  # it has no turn-rate term: the switch cannot act on it
)
