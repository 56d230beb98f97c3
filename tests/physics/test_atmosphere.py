"""MIL-F-8785C's atmosphere acting in JSBSim as the scenario keys say: the turbulence
severity's intensity at 300 m (measured from JSBSim's turbulence velocities over a flight),
the 1 - cos discrete gust (the total wind against its closed form, and the airspeed it
kicks), and the log-profile wind shear (the steady wind JSBSim holds at the aircraft's
height, and the drift it causes)."""

import math

import numpy as np
import pytest
import yaml

from tests.helpers.scenarios import COL, STRAIGHT, hold, scenario
from tracker.sim.atmosphere import FT_M, KT_MPS, shear_factor, turbulence_sigmas_mps
from tracker.sim.build import build
from tracker.sim.loop import Observer
from tracker.sim.scenario import ScenarioError, load_scenario

pytestmark = pytest.mark.jsbsim


class _Air(Observer):
    """At every aircraft step: JSBSim's turbulence velocity, total wind and steady wind."""

    per_tick = True

    def __init__(self, plant):
        self.plant = plant
        self.k, self.turb, self.total, self.steady, self.h = [], [], [], [], []

    def on_tick(self, k, state, cmd, surfaces):
        p = self.plant
        self.k.append(k)
        self.turb.append(p.turbulence_ned_mps())
        self.total.append(p.total_wind_ned_mps())
        self.steady.append((p.get("wind_north"), p.get("wind_east"), p.get("wind_down")))
        self.h.append(p.get("h") - p.terrain_m())


def _fly(changes: dict, seconds: float):
    """Fly STRAIGHT with ``changes`` for ``seconds`` under the tracking law, watching the air."""
    scn = scenario(STRAIGHT, {"duration_s": seconds, "t_settle_s": 1.0, **changes})
    b = build(scn)
    air = _Air(b.aircraft.plant)
    b.fly(scn.n_ticks, [air])
    return scn, b, air


def test_at_300_m_the_severity_sets_sigma_u_v_w_as_the_specs_low_altitude_curves_say():
    """GIVEN the aircraft at 300 m (984 ft, below the 1000 ft where the severity index alone
    does nothing), WHEN it flies 400 s in light and in severe turbulence, THEN the
    standard deviations of JSBSim's turbulence velocities (north, east, down) are the spec's
    at that height: sigma_w = 0.1 W20 with W20 = 15, 30, 45 kt, sigma_u = sigma_v =
    sigma_w / (0.177 + 0.000823 h)^0.4 (within the 12 % a 400 s record of a ~12 s correlated
    process allows), growing 1 : 3 as W20 does (the same seed: one realisation scaled;
    measured with moderate too: 1 : 2.0 : 3.0)."""
    h_ft = 300.0 / FT_M
    measured = {}
    for level, kt in (("light", 15.0), ("severe", 45.0)):  # moderate: 30 kt, in between
        scn, _, air = _fly({"turbulence.severity": level}, 400.0)
        sd = np.std(np.array(air.turb), axis=0)
        sw = 0.1 * kt * KT_MPS  # the closed form, written out
        su = sw / (0.177 + 0.000823 * h_ft) ** 0.4
        assert turbulence_sigmas_mps(scn.turbulence.index, scn.turbulence.w20_mps, 300.0) == (
            pytest.approx((su, su, sw), rel=1e-12)
        )
        np.testing.assert_allclose(sd, (su, su, sw), rtol=0.12)
        measured[level] = sd
    np.testing.assert_allclose(measured["severe"] / measured["light"], 3.0, rtol=0.05)


def test_wind_at_20ft_overrides_the_levels_wind_and_an_index_without_one_needs_it(tmp_path):
    """``wind_at_20ft_mps`` is the level's W20 overridden; indices 1, 2, 5, 7 have none in
    the spec and are refused without it, naming the key."""
    s = scenario(STRAIGHT, {"turbulence.severity": "severe", "turbulence.wind_at_20ft_mps": 5.0})
    assert s.turbulence.index == 6 and s.turbulence.sigmas_mps(300.0)[2] == pytest.approx(0.5)
    assert scenario(STRAIGHT, {"turbulence.severity": 4}).turbulence.w20_mps == 30 * KT_MPS
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(STRAIGHT))
    with pytest.raises(ScenarioError, match="turbulence.*wind_at_20ft_mps") as err:
        load_scenario(path, [("turbulence.severity", 5)])
    assert "\n" not in str(err.value)


def _cosine_gust(t_s: np.ndarray, rise: float, hold_s: float, decay: float) -> np.ndarray:
    """MIL-F-8785C's 1 - cos shape from t = 0: rise, hold, decay (JSBSim's profile)."""
    out = np.zeros_like(t_s)
    up = (t_s >= 0) & (t_s <= rise)
    out[up] = (1 - np.cos(np.pi * t_s[up] / rise)) / 2
    out[(t_s > rise) & (t_s <= rise + hold_s)] = 1.0
    down = (t_s > rise + hold_s) & (t_s <= rise + hold_s + decay)
    out[down] = (1 - np.cos(np.pi * (1 - (t_s[down] - rise - hold_s) / decay))) / 2
    return out


def test_a_discrete_gust_adds_its_1_minus_cos_profile_to_the_wind_from_its_start_time():
    """GIVEN a 6 m/s gust head-on (the air moving against the 30 deg course) starting at
    t = 10 s, rising 2 s, held 3 s, decaying 2 s, WHEN flown, THEN JSBSim's total wind minus
    its steady wind is the closed-form profile on the tick clock (zero at the start tick,
    computed from the tick after it), zero before 10 s and after 17 s, and the head-on gust
    raises the airspeed over the same flight without it by more than 2 m/s while it rises,
    until the airspeed autopilot takes it out."""
    gust = {
        "start_s": 10.0,
        "rise_s": 2.0,
        "hold_s": 3.0,
        "decay_s": 2.0,
        "north_mps": -6.0 * math.cos(math.radians(30.0)),
        "east_mps": -6.0 * math.sin(math.radians(30.0)),
    }
    scn, b, air = _fly({"turbulence.gust": gust}, 25.0)
    dt = scn.rates.dt_s
    t = np.array(air.k) * dt
    g = np.array(air.total) - np.array(air.steady)
    shape = _cosine_gust(t - 10.0 - dt, 2.0, 3.0, 2.0)  # the tick after the start computes 0
    # 1e-3: at the last tick JSBSim's summed elapsed time may end the gust one tick early
    np.testing.assert_allclose(g[:, 0], gust["north_mps"] * shape, atol=1e-3)
    np.testing.assert_allclose(g[:, 1], gust["east_mps"] * shape, atol=1e-3)
    inner = (t < 16.9) | (t > 17.1)
    np.testing.assert_allclose(g[inner, 0], gust["north_mps"] * shape[inner], atol=1e-9)
    assert np.all(g[t < 10.0] == 0.0) and np.all(g[t > 17.1] == 0.0)
    with_gust, _ = hold(build(scn), 20.0)
    calm, _ = hold(build(scenario(STRAIGHT, {"duration_s": 25.0, "t_settle_s": 1.0})), 20.0)
    ts, d_air = (
        with_gust[:, COL["t_s"]],
        with_gust[:, COL["airspeed_mps"]] - calm[:, COL["airspeed_mps"]],
    )
    assert np.all(d_air[ts <= 10.0] == 0.0)  # the same flight until the gust starts
    assert 2.0 < d_air[(ts > 10.0) & (ts < 17.0)].max() < 6.0  # measured: 3.3 m/s at 11.85 s


def test_wind_shear_scales_the_wind_by_the_log_profile_at_the_aircrafts_height():
    """GIVEN 4 m/s east at the 20 ft reference height and MIL-F-8785C's log profile (z0 = 2
    ft), WHEN the aircraft flies at 300 m, THEN the steady wind JSBSim holds at every step is
    4 ln(h / z0) / ln(20 ft / z0) at the aircraft's height h (2.7x: 10.7 m/s), the design
    checks that wind, and the ground track drifts east by it, not by 4 m/s."""
    changes = {"wind.east_mps": 4.0, "wind.shear": {}}
    scn, b, air = _fly(changes, 20.0)
    h = np.array(air.h)
    z0, ref = 2.0 * FT_M, 20.0 * FT_M
    expect = 4.0 * np.log(h / z0) / np.log(ref / z0)
    steady = np.array(air.steady)
    np.testing.assert_allclose(steady[:, 1], expect, rtol=1e-4)  # set before each tick
    assert expect.mean() == pytest.approx(4.0 * shear_factor(300.0), rel=1e-3)
    assert b.design.wind_mps == pytest.approx(4.0 * shear_factor(300.0), rel=1e-9)
    # the drift: holding a heading north, the track moves east at the sheared wind
    s, _ = hold(build(scenario(STRAIGHT, {**changes, "trajectory.start.psi_deg": 0.0})), 10.0)
    v_e = np.diff(s[:, COL["y_m"]]) / np.diff(s[:, COL["t_s"]])
    assert v_e[-20:].mean() == pytest.approx(4.0 * shear_factor(300.0), abs=0.7)
