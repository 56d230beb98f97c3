"""The paper's tracking design (C. B. Low, IEEE CCA 2010) as a testbench you can program.

    import tracker
    scn = tracker.load_scenario("scenarios/low2010_auto.yaml", {"duration_s": 120})
    flight = tracker.fly(scn, seed=3)
    flight.metrics["rms_pos_err_m"], flight.topic("/aircraft/state")["phi_rad"]

The names of the public API (``tracker.api``: ``load_scenario``, ``fly``, ``read_log``,
``batch``, ``compare``, ``Flight``, ``Summary``, the errors) are imported on first use, so
``import tracker`` costs nothing: no JSBSim, matplotlib, scipy or Rerun. ``tracker.batch`` is
both the subpackage of the batch machinery and, called, ``tracker.api.batch``.

The pure-numerics modules (angles, messages, error, law, design, generator, kinematic) do not
import JSBSim.
"""

from __future__ import annotations

import types

import tracker.batch as _batch_package  # its __init__ imports nothing

TYPE_CHECKING = False  # typing's own costs an import; checkers know the name

if TYPE_CHECKING:
    from tracker.api import (
        Batch,
        Comparison,
        ExitStatus,
        Flight,
        FlightError,
        MissingDependency,
        Scenario,
        ScenarioError,
        Summary,
        TrackerError,
        UserError,
        compare,
        fly,
        load_scenario,
        read_log,
    )

__all__ = [
    "Batch",
    "Comparison",
    "ExitStatus",
    "Flight",
    "FlightError",
    "MissingDependency",
    "Scenario",
    "ScenarioError",
    "Summary",
    "TrackerError",
    "UserError",
    "__version__",
    "batch",
    "compare",
    "fly",
    "load_scenario",
    "read_log",
]
_API = frozenset(__all__) - {"batch", "__version__"}  # from tracker.api, on first use


def __getattr__(name: str):
    if name in _API:
        import tracker.api

        value = getattr(tracker.api, name)
        globals()[name] = value  # once: the next access is a plain attribute
        return value
    if name == "__version__":
        from importlib.metadata import PackageNotFoundError, version

        try:
            return version("uavtrack-sim")
        except PackageNotFoundError:  # run from a source tree that was never installed
            return "0+unknown"
    raise AttributeError(f"module 'tracker' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})


class _BatchPackage(types.ModuleType):
    """``tracker.batch``: the subpackage, and callable as ``tracker.api.batch``."""

    def __call__(self, scn, **kwargs):
        """``tracker.batch(scn, runs=, jobs=, out=, ...)``: ``tracker.api.batch``."""
        import tracker.api

        return tracker.api.batch(scn, **kwargs)


_batch_package.__class__ = _BatchPackage
