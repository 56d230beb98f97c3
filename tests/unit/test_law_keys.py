"""Every key of every registered guidance law, given in a scenario, reaches the law it builds,
and a key left out takes the default its source's rule derives from the design (README, Law
catalogue); a law that commands bank is refused by an aircraft without a bank loop."""

import math

import pytest

from tests.helpers.unicycle import line_path
from tracker.laws.base import Envelope
from tracker.laws.design import design_gains
from tracker.sim.registry import LawContext, law_entry

pytestmark = pytest.mark.unit
DESIGN = design_gains(0.6362, 0.6796, 25.0, fc_hz=5.0, fs_hz=5.0)
CTX = LawContext(DESIGN, Envelope(20.0, 35.0), (0.6362, 0.6796), False, line_path(), 0.61)
GIVEN = {
    "l1": {"period_s": 21.0, "damping": 0.8, "speed_loop": False, "k_s_per_s": 0.2, "window_s": 30},
    "npfg": {
        "period_s": 22.0,
        "damping": 0.6,
        "roll_time_constant_s": 0.3,
        "speed_loop": False,
        "k_s_per_s": 0.25,
        "window_s": 40,
    },
    "vector_field": {
        "chi_inf_rad": 1.0,
        "k_path_per_m": 0.03,
        "turn_rate_feedforward": False,
        "speed_loop": False,
        "k_s_per_s": 0.3,
        "window_s": 50,
    },
    "kanayama": {"k_x_per_s": 0.3, "k_y_per_m2": 1e-4, "k_psi_per_m": 0.05},
}


def build(name, raw):
    entry = law_entry(name)
    return entry.make(entry.params.model_validate(raw), CTX)


@pytest.mark.parametrize("name", sorted(GIVEN))
def test_each_given_key_reaches_the_law(name):
    law = build(name, GIVEN[name])
    assert law.name == name
    for key, value in GIVEN[name].items():
        assert law.params()[key] == pytest.approx(float(value)), key


def test_left_out_keys_take_the_designs_bandwidths():
    lat, kx, ky = DESIGN.lateral_bw_radps, DESIGN.kx, DESIGN.ky
    assert lat == pytest.approx(0.5 * 2 * math.pi * 0.6796 / 5)  # half of B_psi / 5, eq. (27)
    assert build("l1", {}).params()["period_s"] == pytest.approx(2 * math.pi / lat)
    assert build("npfg", {}).params()["period_s"] == pytest.approx(2 * math.pi / lat)
    assert build("vector_field", {}).params()["k_path_per_m"] == pytest.approx(ky)
    k = build("kanayama", {}).params()
    assert (k["k_x_per_s"], k["k_y_per_m2"], k["k_psi_per_m"]) == pytest.approx((kx, ky**2, 2 * ky))
    for name in ("l1", "npfg", "vector_field"):
        assert build(name, {}).params()["k_s_per_s"] == kx


@pytest.mark.parametrize("name", ["l1", "npfg", "kanayama"])
def test_a_law_that_commands_bank_needs_an_aircraft_with_a_bank_loop(name):
    entry = law_entry(name)
    assert entry.needs_bank  # declared by its registry entry
    no_bank = LawContext(DESIGN, CTX.envelope, CTX.bandwidths_hz, False, CTX.path, None)
    with pytest.raises(ValueError, match="commands bank"):
        entry.build(entry.params(), no_bank)
    assert entry.build(entry.params(), CTX).name == name  # with a bank loop it is made
    vf = law_entry("vector_field")
    assert not vf.needs_bank
    assert vf.build(vf.params(), no_bank).name == "vector_field"  # a heading law flies anywhere
