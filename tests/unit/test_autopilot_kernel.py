"""GIVEN the inner loops compiled (``autopilot/_apc.c``) and their Python reference
(``Autopilot.step_py``), WHEN both fly the same sequence of states and commands from the same
start (every shipped profile: gain schedules, rudderless airframes, rate limits; heading
commands with and without the turn-rate feedforward, direct bank commands, limits hit), THEN
every output of every period is the same float, bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from autopilot import loops
from autopilot.loops import Autopilot, Trim
from autopilot.profile import load_profile
from tests.helpers.paths import ROOT
from tracker.messages import AircraftState, AutopilotCommand

pytestmark = pytest.mark.skipif(not loops.COMPILED, reason="the kernel was not built")
PROFILES = sorted((ROOT / "aircraft" / "models").glob("*/autopilot.yaml"))
PROFILES = [p for p in PROFILES if load_profile(p).kind == "python"]


def _states(rng: np.random.Generator, n: int):
    base = np.array([0.0] * len(AircraftState._fields))
    for k in range(n):
        x = base.copy()
        x[0] = k * 0.05
        x[3] = 300.0 + 40.0 * rng.standard_normal()  # altitude: far enough to saturate pitch
        x[4] = 25.0 + 6.0 * rng.standard_normal() if k % 50 else 0.5  # below 1 m/s once
        x[8] = 2.0 * rng.standard_normal()
        x[9:12] = rng.uniform(-1.2, 1.2, 3) * (1.0, 0.4, 3.0)
        x[12:15] = 0.5 * rng.standard_normal(3)
        x[16] = 0.1 * rng.standard_normal()
        yield AircraftState(*map(float, x))


def _commands(rng: np.random.Generator, n: int):
    for k in range(n):
        bank = float(rng.uniform(-1.5, 1.5)) if k % 7 == 3 else math.nan
        w_ff = 0.0 if k % 3 == 0 else float(rng.uniform(-0.2, 0.2))
        yield AutopilotCommand(
            float(25.0 + 8.0 * rng.standard_normal()),
            float(rng.uniform(-10.0, 10.0)),
            float(300.0 + 30.0 * rng.standard_normal()),
            w_ff,
            bank,
        )


@pytest.mark.parametrize("path", PROFILES, ids=lambda p: p.parent.name)
def test_compiled_inner_loops_match_the_python_reference_bit_for_bit(path):
    profile = load_profile(path)
    trim = Trim(0.45, -0.03, 0.01, -0.005, 0.04)
    py, c = Autopilot(profile, trim, compiled=False), Autopilot(profile, trim, compiled=True)
    assert c.step != c.step_py and py.step == py.step_py
    rng = np.random.default_rng(11)
    states = list(_states(rng, 600))
    for ap in (py, c):
        ap.start(states[0])
    for cmd, s in zip(_commands(rng, 600), states, strict=True):
        a, b = py.step(cmd, s), c.step(cmd, s)
        assert tuple(a) == tuple(b), (cmd, s)
        assert [x.hex() for x in a] == [x.hex() for x in b]  # the same bits (-0.0, NaN)


def test_kernel_outputs_move_with_its_state():
    """The kernel keeps its integrators: the same input twice gives a different throttle
    when the airspeed error is integrated (the test above could pass on a stateless kernel
    only if the Python step were stateless too)."""
    profile = load_profile(PROFILES[0])
    c = Autopilot(profile, Trim(0.45, -0.03, 0.01, -0.005, 0.04), compiled=True)
    s = AircraftState(*([0.0] * 4 + [25.0] + [0.0] * 17))
    c.start(s)
    cmd = AutopilotCommand(30.0, 0.0, 0.0)
    first, second = c.step(cmd, s), c.step(cmd, s)
    assert first.throttle_norm != second.throttle_norm
