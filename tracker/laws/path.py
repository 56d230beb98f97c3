"""The reference PATH a path-following law follows: the mission's exact geometry.

The laws (``l1``, ``npfg``, ``vector_field``) read the foot of the perpendicular from the
aircraft to the path (``PathPoint``: position, the path's course and curvature there, the signed
cross-track distance, positive right of the path, and the arc length) and, for L1, the point of
the path at a given distance ahead, from ``tracker.reference.mission.Mission``: lines and arcs in
closed form (a ``segments`` reference's path drawn once from its own V_r(t), omega_r(t)), never
sampled. The search for the foot is kept within +-``window_s`` of flight around the point the
schedule has reached: the time-stamped reference tells a law which part of a path that crosses
or laps itself it is on. Frames: x north, y east; courses clockwise from north (eqs. 1-2).
"""

from __future__ import annotations

from tracker.reference.geometry import PathPoint
from tracker.reference.mission import Mission

ReferencePath = Mission  # what the laws are given: geometry + timing

__all__ = ["PathPoint", "ReferencePath"]
