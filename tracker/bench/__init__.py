"""Benchmarks: the closed loop against bare JSBSim, measured in one process (figures, never
assertions)."""

import argparse
import math
from collections.abc import Callable

# Figures other parts of the package add to ``uavtrack-sim bench`` (e.g. the cost per
# vehicle-second of a fleet's flight): (measure(res) -> more figures, rows(res) -> report lines);
# ``measure`` sees the figures so far (``bare_jsbsim_steps_per_s`` among them) to take ratios.
EXTRA: list[tuple[Callable[[dict], dict], Callable[[dict], list[tuple[str, str]]]]] = []


def bounded(kind, lo: float, hi: float):
    """Argparse type: a ``kind`` (float, int) in [lo, hi] (a nan is refused)."""

    def check(text: str):
        try:
            x = kind(text)
        except ValueError:
            x = math.nan
        if not lo <= x <= hi:  # argparse names the flag: "argument --seconds: ..."
            raise argparse.ArgumentTypeError(
                f"{text!r} is not a {kind.__name__} in [{lo:g}, {hi:g}]"
            )
        return x

    return check
