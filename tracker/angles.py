"""Angle helpers. Radians throughout; headings clockwise from north (paper eqs. 1-2)."""

from __future__ import annotations

import math

TWO_PI = 2.0 * math.pi


def wrap_pi(angle_rad: float) -> float:
    """Wrap an angle to [-pi, pi)."""
    return (angle_rad + math.pi) % TWO_PI - math.pi


def unwrap_near(angle_rad: float, near_rad: float) -> float:
    """The representative of ``angle_rad`` (mod 2 pi) closest to ``near_rad``.

    Used to keep commanded headings continuous across laps: the result differs from
    ``near_rad`` by at most pi.
    """
    return near_rad + wrap_pi(angle_rad - near_rad)
