"""The registries: a new aircraft kind or estimator is one registration, and what its entry
declares acts (a kind without an IMU refuses the ekf; an estimator is what the law sees); the
built-in entries declare what the package used to keep beside them (Proposition 2's laws, the
saturation note, the keys that act on each kind)."""

from __future__ import annotations

import numpy as np
import pytest

from aircraft.kinematic import KinematicAircraft
from tests.helpers.scenarios import KINEMATIC, samples, scenario
from tracker.messages import AircraftState, NavEstimate
from tracker.sim.build import build
from tracker.sim.estimators import ESTIMATORS, EstimatorEntry
from tracker.sim.kinds import AIRCRAFT, KIND_KEYS, AircraftKind, aircraft_kind
from tracker.sim.plants import build_kinematic
from tracker.sim.registry import LAWS

NO_IMU = "kinematic_without_imu"


class TrueNav:
    """Perfect navigation: the law sees the true pose, ground velocity and airspeed."""

    per_step = False

    def on_step(self, state: AircraftState) -> None:
        pass

    def measure(self, s: AircraftState) -> NavEstimate:
        return NavEstimate(s.x_m, s.y_m, s.psi_rad, s.v_north_mps, s.v_east_mps, s.airspeed_mps)


@pytest.fixture
def registered():
    AIRCRAFT.register(
        AircraftKind(
            NO_IMU,
            build_kinematic,
            "the kinematic aircraft, declared without an IMU",
            acts_on=frozenset({"kinematic"}),
            has_imu=False,
        )
    )
    ESTIMATORS.register(
        EstimatorEntry("truth_test", lambda scn, rngs, ac: TrueNav(), "the true state")
    )
    yield
    del AIRCRAFT[NO_IMU]
    del ESTIMATORS["truth_test"]


def test_a_registered_aircraft_kind_is_selected_by_name_and_flies(registered):
    b = build(scenario(KINEMATIC, {"aircraft": NO_IMU}))
    assert isinstance(b.aircraft, KinematicAircraft)
    assert aircraft_kind("aerosonde").name == "jsbsim"  # any other name: a JSBSim airframe


def test_an_aircraft_kind_without_an_imu_refuses_the_ekf_at_load(registered):
    scenario(KINEMATIC, {"navigation.estimator": "ekf"})  # the kinematic kind has one
    with pytest.raises(ValueError, match=f"ekf needs an IMU, and aircraft '{NO_IMU}' has none"):
        scenario(KINEMATIC, {"aircraft": NO_IMU, "navigation.estimator": "ekf"})


def test_a_registered_estimator_is_what_the_law_sees(registered):
    noisy = {"navigation.gps.sigma_x_m": 5.0, "navigation.heading.sigma_rad": 0.1}
    raw = samples(scenario(KINEMATIC, noisy))
    assert np.std(raw["x_meas_m"] - raw["x_m"]) == pytest.approx(5.0, rel=0.2)
    c = samples(scenario(KINEMATIC, {**noisy, "navigation.estimator": "truth_test"}))
    assert np.array_equal(c["x_meas_m"], c["x_m"]) and np.array_equal(
        c["psi_meas_rad"], c["psi_rad"]
    )


CHANGES = {  # a change of each kind key away from its default
    "turbulence.severity": {"turbulence": {"severity": 3, "wind_at_20ft_mps": 5.0}},
    "wind.down_mps": {"wind.down_mps": 1.0},
    "profile": {"profile": "x.yaml"},
    "autopilot": {"autopilot": "jsbsim"},
    "origin": {"origin": {"lat_deg": 10.0, "lon_deg": 10.0}},
    "kinematic": {"kinematic": {"order": 2}},
    "profile_check": {"profile_check": False},
    "turbulence.gust": {
        "turbulence.gust": {"start_s": 10.0, "rise_s": 1.0, "decay_s": 1.0, "east_mps": 5.0}
    },
    "wind.shear": {"wind.shear": {}},
}


@pytest.mark.parametrize("key", sorted(KIND_KEYS))
def test_each_kind_key_acts_on_the_kinds_that_declare_it_and_is_refused_elsewhere(key):
    kinematic = AIRCRAFT.get("kinematic")
    assert (key in kinematic.acts_on) == (key == "kinematic")
    assert (key in AIRCRAFT.get("jsbsim").acts_on) == (key != "kinematic")
    if key not in kinematic.acts_on:
        with pytest.raises(ValueError, match=f"{key}: has no effect on aircraft 'kinematic'"):
            scenario(KINEMATIC, CHANGES[key])
    else:
        assert scenario(KINEMATIC, CHANGES[key]).kinematic.order == 2


def test_the_law_entries_declare_bank_proposition_2_and_the_saturation_note():
    bank = {n for n in LAWS if LAWS.get(n).needs_bank}
    prop2 = {n for n in LAWS if LAWS.get(n).prop2_bound}
    assert bank == {"l1", "npfg", "kanayama"} and prop2 == {"low2010", "low2010_wind"}
    assert LAWS.get("low2010_wind").saturation_note.startswith("the course is held")
    assert all(LAWS.get(n).saturation_note == "" for n in LAWS if n != "low2010_wind")


def test_a_name_taken_is_refused():
    with pytest.raises(ValueError, match="a law named 'low2010' is registered already"):
        LAWS.register(LAWS.get("low2010"))
