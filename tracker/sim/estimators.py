"""The estimators a scenario selects (``navigation.estimator``): one ``EstimatorEntry`` each, in
the ``ESTIMATORS`` registry.

An estimator turns the aircraft's sensors into the ``NavEstimate`` the law sees. Its entry
declares what it needs (an IMU: the aircraft kind must have one) and offers (its own wind
estimate, which ``tracker.wind_estimate`` then cannot replace except by ``truth``), the
``navigation`` sections that act only with it (``imu``, ``ekf``), and its factory
``(scenario, rngs, aircraft) -> Navigation`` as a ``"module:name"`` reference (the builders are
in ``tracker.sim.nav_build``; validating a scenario imports none of them).

Adding an estimator is one module with its factory and one ``ESTIMATORS.register`` call here;
one from another package registers through the entry-point group ``uavtrack_sim.estimators``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from tracker.plugins import Registry

SECTIONS = ("imu", "ekf")  # the navigation sections that act with some estimators only


@dataclass(frozen=True)
class EstimatorEntry:
    """One estimator: its factory, and what it needs and offers."""

    name: str
    make: str | Callable  # "module:name" or (scn, rngs, aircraft) -> Navigation
    summary: str
    needs_imu: bool = False  # propagates with the aircraft's inertial_body() (kind.has_imu)
    estimates_wind: bool = False  # its estimate carries its own wind
    sections: frozenset[str] = frozenset()  # of SECTIONS: the ones that act with it


ESTIMATORS: Registry[EstimatorEntry] = Registry(
    "estimator", EstimatorEntry, "uavtrack_sim.estimators"
)
ESTIMATORS.register(
    EstimatorEntry(
        "none",
        "tracker.sim.nav_build:raw_fixes",
        "the raw measurements as they arrive: the law runs at each new GPS fix",
    )
)
ESTIMATORS.register(
    EstimatorEntry(
        "hold",
        "tracker.sim.nav_build:held_fixes",
        "the last GPS fix held, heading and airspeed sampled afresh at every control sample",
    )
)
ESTIMATORS.register(
    EstimatorEntry(
        "ekf",
        "tracker.sim.nav_build:ekf_navigation",
        "an EKF: IMU-propagated position, velocity, heading, gyro bias and wind, GPS updates",
        needs_imu=True,
        estimates_wind=True,
        sections=frozenset(SECTIONS),
    )
)


def estimator_entry(name: str) -> EstimatorEntry:
    """The registered estimator ``name``; ValueError (``UnknownName``) listing the known ones."""
    return ESTIMATORS.get(name)
