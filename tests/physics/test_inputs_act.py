"""Every scenario input acts where the physics says it must.

Key -> the test that changes it and sees its effect (file::test):

  name, description            test_labels_reach_the_summary_and_the_logs_metadata
  aircraft                     test_the_aircraft_key_chooses_the_plant
  profile                      test_a_profile_with_twice_the_heading_gain_banks_twice_as_hard
  autopilot                    test_the_autopilot_key_chooses_who_flies_the_inner_loops
  kinematic.airspeed_bw_hz,    test_kinematic_inner_loops_have_the_step_response_of_their_keys
    heading_bw_hz, order, zeta, delay_s
  origin.{lat_deg, lon_deg}    test_the_origin_is_jsbsims_geodetic_position_at_x_y_zero
  sim_hz                       test_sim_hz_is_jsbsims_step (JSBSim), test_each_rate_key_sets_the_
                               spacing_of_its_log (kinematic)
  duration_s                   test_closed_loop::test_every_shipped_scenario_runs_end_to_end
  seed                         test_closed_loop::test_same_seed_same_payloads_and_different_seed_
                               different_noise; test_wind::test_the_seed_draws_the_turbulence
  altitude_m                   test_the_altitude_is_trimmed_and_held
  initial.tracking_error       test_the_initial_error_pose_and_airspeed_are_the_first_logged_state
  initial.pose, airspeed_mps   same test (and test_the_altitude_is_trimmed_and_held for JSBSim)
  trajectory.method, fs_hz     test_the_generators_method_and_rate_give_eulers_closed_form_error
  trajectory.start, segments   test_the_reference_starts_at_its_pose_and_ramps_through_segments
  tracker.gains                test_explicit_gains_are_the_ones_the_law_uses
  tracker.fc_hz                test_each_rate_key_sets_the_spacing_of_its_log
  tracker.envelope             test_v_c_is_clipped_to_the_scenarios_envelope
  tracker.turn_rate_feedforward test_turn_rate_feedforward_banks_atan_v_omega_over_g_at_t_0
  tracker.law                  test_low2010_wind_feeds_forward_the_ground_turns_heading_rate
                               (and tests/e2e/test_wind_law.py, test_law_registry.py)
  tracker.wind_estimate        test_navigation_wind (truth, tau_s)
  tracker.design_fraction      test_auto_gains_scale_with_the_design_fraction
  navigation.gps.sigma_{x,y}_m, heading.sigma_rad
                               test_noise_sigmas_and_biases_move_the_measurement_std_and_mean
  navigation.gps.bias_{x,y}_m, heading.bias_rad  same test
  navigation.gps.rate_hz       test_a_gps_fix_is_held_for_fc_over_gps_hz_samples
  navigation.*                 tests/physics/test_navigation_keys.py (its own table)
  wind.{north,east,down}_mps   test_wind (wind triangle in the log, drift, trim, kinematic form)
  turbulence.severity,         test_wind::test_below_1000_ft_..., test_above_2000_ft_...;
    wind_at_20ft_mps           test_atmosphere::test_at_300_m_the_severity_sets_sigma_u_v_w_...
  turbulence.gust.*            test_atmosphere::test_a_discrete_gust_adds_its_1_minus_cos_...
  wind.shear.*                 test_atmosphere::test_wind_shear_scales_the_wind_by_the_log_...
  metrics.*                    test_verdict (radii, 95 % rule), e2e/test_wind_edges (path verdict)
  t_settle_s                   test_t_settle_is_the_start_of_the_metrics_window
  log.state_hz, log.pose_hz    test_each_rate_key_sets_the_spacing_of_its_log
  montecarlo.*                 tests/test_montecarlo_act.py (its own table)

Keys that cannot act on the chosen aircraft are refused at load
(test_a_key_that_cannot_act_on_the_aircraft_is_refused_at_load, test_wind).

Over 300 lines: one test per scenario key, the table above is its index.
"""

import math

import numpy as np
import pytest
import yaml

from aircraft.kinematic import KinematicAircraft
from autopilot.profile import profile_path
from tests.helpers.scenarios import COL, KINEMATIC, STRAIGHT, hold, samples, scenario
from tracker.flight.run import run_scenario
from tracker.log.reader import columns, metadata
from tracker.messages import AutopilotCommand
from tracker.sim.build import build
from tracker.sim.loop import Observer
from tracker.sim.scenario import ScenarioError, load_scenario

G = 9.80665
LINE_KIN = {  # the kinematic aircraft on a straight line (fast, closed forms)
    **KINEMATIC,
    "trajectory": {"segments": [{"duration_s": 30, "v_r_mps": 25.0}]},
}


class Ticks(Observer):
    """Observer: the state, command and autopilot output at every aircraft step."""

    per_tick = True

    def __init__(self):
        self.rows = []

    def on_tick(self, k, state, cmd, surfaces):
        self.rows.append((state, cmd, surfaces))


def first_bank_cmd(changes: dict, base=STRAIGHT) -> float:
    b = build(scenario(base, changes))
    ticks = Ticks()
    b.fly(2 * b.aircraft.ticks_per_step, [ticks])
    return ticks.rows[1][2].bank_cmd_rad  # the autopilot's first output


def test_labels_reach_the_summary_and_the_logs_metadata(tmp_path):
    scn = scenario(LINE_KIN, {"name": "my_label", "description": "why", "duration_s": 2})
    res = run_scenario(scn, tmp_path / "o", progress=False, figure=False)
    assert res.summary.scenario == "my_label"
    assert res.summary.resolved_scenario["description"] == "why"
    assert metadata(tmp_path / "o" / "run.mcap")["scenario"]["name"] == "my_label"


@pytest.mark.jsbsim
def test_the_aircraft_key_chooses_the_plant():
    kin = build(scenario(LINE_KIN))
    jsb = build(scenario(STRAIGHT))
    assert isinstance(kin.aircraft, KinematicAircraft)
    assert math.isnan(kin.initial.alpha_rad)  # a unicycle has no angle of attack
    assert jsb.aircraft.plant.aircraft == "aerosonde"
    assert 0.0 < jsb.initial.alpha_rad < 0.2  # a wing does


@pytest.mark.jsbsim
def test_the_autopilot_key_chooses_who_flies_the_inner_loops():
    from autopilot.jsbsim_aircraft import JSBSimAircraft
    from autopilot.jsbsim_own import OwnAutopilotAircraft

    base = {**STRAIGHT, "aircraft": "c172x"}
    base["trajectory"] = {"segments": [{"duration_s": 30, "v_r_mps": 46.0}]}
    assert isinstance(build(scenario(base)).aircraft, JSBSimAircraft)
    own = build(scenario(base, {"autopilot": "jsbsim"})).aircraft
    assert isinstance(own, OwnAutopilotAircraft)
    assert own.plant.fdm["ap/heading_hold"] == 1.0 and own.plant.fdm["ap/altitude_hold"] == 1.0
    # a profile of the other kind is refused, naming both
    with pytest.raises(ValueError, match="kind 'python'.*autopilot: jsbsim"):  # at load
        scenario(base, {"autopilot": "jsbsim", "profile": str(profile_path("c172x"))})


@pytest.mark.jsbsim
def test_a_profile_with_twice_the_heading_gain_banks_twice_as_hard(tmp_path):
    from autopilot.profile import profile_path

    raw = yaml.safe_load(profile_path("aerosonde").read_text())
    raw["heading"]["kp"] *= 2.0
    raw["heading"]["ki"] = raw["heading"].get("ki", 0.0) * 2.0
    path = tmp_path / "autopilot.yaml"
    path.write_text(yaml.safe_dump(raw))
    err = {"initial.tracking_error.psi_e_rad": 0.03}
    base = first_bank_cmd(err)
    doubled = first_bank_cmd({**err, "profile": str(path)})
    assert abs(base) > 1e-3
    assert doubled == pytest.approx(2.0 * base, rel=1e-9)


def test_the_profiles_guard_limits_stop_the_flight_where_they_say(tmp_path):
    from autopilot.profile import profile_path
    from tracker.sim.loop import Diverged

    raw = yaml.safe_load(profile_path("aerosonde").read_text())
    raw["guard"] = {"max_bank_deg": 10.0}  # tighter than the 35 deg the heading loop may use
    path = tmp_path / "autopilot.yaml"
    path.write_text(yaml.safe_dump(raw))
    turn = {"initial.tracking_error.psi_e_rad": 0.5}  # a 29 deg heading error: it banks hard
    build(scenario(STRAIGHT, turn)).fly(round(10 * 120))  # the default limits: flies on
    with pytest.raises(Diverged, match="bank 1[0-9] deg beyond 10 deg"):
        build(scenario(STRAIGHT, {**turn, "profile": str(path)})).fly(round(10 * 120))


def _rise_time_s(t, y, y0, y1, frac):
    """First time the response crosses frac of its step from y0 to y1."""
    return float(t[np.argmax((y - y0) / (y1 - y0) >= frac)])


def test_kinematic_inner_loops_have_the_step_response_of_their_keys():
    def step(changes, which):
        b = build(scenario(LINE_KIN, changes))
        s0 = b.initial
        dv, dpsi = (1.0, 0.0) if which == "v" else (0.0, 0.1)
        cmd = AutopilotCommand(s0.airspeed_mps + dv, s0.psi_rad + dpsi, s0.altitude_m)
        s, _ = hold(b, 10.0, cmd)
        col = COL["airspeed_mps"] if which == "v" else COL["psi_rad"]
        y0 = s0.airspeed_mps if which == "v" else s0.psi_rad
        return s[:, COL["t_s"]], s[:, col], y0, y0 + dv + dpsi

    # first order: 63.2 % at the time constant 1 / (2 pi B)
    for key, which in (("kinematic.airspeed_bw_hz", "v"), ("kinematic.heading_bw_hz", "psi")):
        t, y, y0, y1 = step({key: 0.5}, which)
        tau = _rise_time_s(t, y, y0, y1, 1.0 - math.exp(-1.0))
        assert tau == pytest.approx(1.0 / (2 * math.pi * 0.5), abs=0.01), key  # dt = 1/120 s
    # second order, zeta 0.5: overshoot exp(-pi zeta / sqrt(1 - zeta^2)) = 16.3 %
    t, y, y0, y1 = step({"kinematic.order": 2, "kinematic.zeta": 0.5}, "v")
    overshoot = (y.max() - y1) / (y1 - y0)
    assert overshoot == pytest.approx(math.exp(-math.pi * 0.5 / math.sqrt(0.75)), abs=0.005)
    # a delay shifts the response by itself (3rd-order Pade: the 50 % crossing moves by it)
    t, y, y0, y1 = step({}, "v")
    t_d, y_d, _, _ = step({"kinematic.delay_s": 0.5}, "v")
    shift = _rise_time_s(t_d, y_d, y0, y1, 0.5) - _rise_time_s(t, y, y0, y1, 0.5)
    assert shift == pytest.approx(0.5, abs=0.02)


@pytest.mark.jsbsim
def test_the_origin_is_jsbsims_geodetic_position_at_x_y_zero():
    pose0 = {"initial": {"pose": {"x_m": 0.0, "y_m": 0.0, "psi_deg": 30.0}}}
    for lat, lon in ((47.0, 8.0), (-33.9, 151.2)):
        b = build(scenario({**STRAIGHT, **pose0}, {"origin": {"lat_deg": lat, "lon_deg": lon}}))
        plant = b.aircraft.plant
        assert math.hypot(b.initial.x_m, b.initial.y_m) < 0.5  # placed at x = y = 0
        # 1e-7 rad is 0.6 m on the ground
        assert plant.get("lat") == pytest.approx(math.radians(lat), abs=1e-7)
        assert plant.get("lon") == pytest.approx(math.radians(lon), abs=1e-7)


@pytest.mark.jsbsim
def test_sim_hz_is_jsbsims_step():
    b = build(scenario(STRAIGHT, {"sim_hz": 240}))
    assert b.aircraft.plant.fdm.get_delta_t() == pytest.approx(1 / 240, rel=1e-12)
    assert b.aircraft.ticks_per_step == 12  # the autopilot keeps its own 20 Hz


def test_each_rate_key_sets_the_spacing_of_its_log(tmp_path):
    rates = {
        "sim_hz": 100,
        "tracker.fc_hz": 10,
        "trajectory.fs_hz": 20,
        "log.state_hz": 25,
        "log.pose_hz": 5,
        "duration_s": 4,
    }
    run_scenario(scenario(LINE_KIN, rates), tmp_path / "o", progress=False, figure=False)
    mcap = tmp_path / "o" / "run.mcap"
    for topic, hz in (("/aircraft/state", 25), ("/aircraft/pose", 5), ("/tracker", 10)):
        ns = columns(mcap, topic, [])["log_time_ns"]
        assert np.all(np.diff(ns) == round(1e9 / hz)), topic
        assert ns.size == 4 * hz + 1, topic
    # the kinematic aircraft steps at sim_hz: its state log at sim_hz by default
    run_scenario(
        scenario(LINE_KIN, {"sim_hz": 50, "duration_s": 1}),
        tmp_path / "d",
        progress=False,
        figure=False,
    )
    ns = columns(tmp_path / "d" / "run.mcap", "/aircraft/state", [])["log_time_ns"]
    assert np.all(np.diff(ns) == 20_000_000)


@pytest.mark.jsbsim
def test_the_altitude_is_trimmed_and_held():
    b = build(scenario(STRAIGHT, {"altitude_m": 500.0, "initial.airspeed_mps": 30.0}))
    assert b.trim["altitude_m"] == 500.0 and b.trim["airspeed_mps"] == 30.0
    s, _ = hold(b, 10.0, AutopilotCommand(30.0, b.initial.psi_rad, 500.0))
    assert np.max(np.abs(s[:, COL["altitude_m"]] - 500.0)) < 0.5
    assert s[0, COL["airspeed_mps"]] == pytest.approx(30.0, abs=1e-6)
    kin, _ = hold(build(scenario(LINE_KIN, {"altitude_m": 500.0})), 1.0)
    assert np.all(kin[:, COL["altitude_m"]] == 500.0)


def test_the_initial_error_pose_and_airspeed_are_the_first_logged_state():
    c = samples(scenario(LINE_KIN, {"duration_s": 1, "initial.airspeed_mps": 22.0}))
    assert (c["x_e_true_m"][0], c["y_e_true_m"][0], c["psi_e_true_rad"][0]) == pytest.approx(
        (20.0, 20.0, 0.1), abs=1e-9
    )
    assert c["airspeed_mps"][0] == pytest.approx(22.0, abs=1e-9)
    pose = {"initial": {"pose": {"x_m": -40.0, "y_m": 15.0, "psi_deg": 90.0}}}
    c = samples(scenario({**LINE_KIN, **pose}, {"duration_s": 1}))
    assert (c["x_m"][0], c["y_m"][0], c["psi_rad"][0]) == pytest.approx(
        (-40.0, 15.0, math.pi / 2), abs=1e-9
    )


def _euler_circle_error_m(v, w, h, n):
    """|Euler - exact| after n steps of eqs. (5)-(7) on a circle from the origin, heading 0:
    Euler sums V h e^{i w h j}, j < n (a geometric series), the exact path integrates it."""
    euler = v * h * (np.exp(1j * w * h * n) - 1) / (np.exp(1j * w * h) - 1)
    exact = v / (1j * w) * (np.exp(1j * w * h * n) - 1)
    return abs(euler - exact)


def test_the_generators_method_and_rate_give_eulers_closed_form_error():
    circle = {"trajectory.segments": [{"duration_s": 100, "v_r_mps": 25.0, "omega_r_radps": 0.05}]}

    def error_after_60_s(changes):
        gen = build(scenario(KINEMATIC, {**circle, **changes})).generator
        n = round(60 * gen.fs_hz)
        ref = gen.advance(n)
        exact = 25.0 / (1j * 0.05) * (np.exp(1j * 0.05 * 60.0) - 1)
        return abs(complex(ref.x_m, ref.y_m) - exact), gen.dt_s, n

    for fs in (5.0, 10.0):
        err, h, n = error_after_60_s({"trajectory.method": "euler", "trajectory.fs_hz": fs})
        assert err == pytest.approx(_euler_circle_error_m(25.0, 0.05, h, n), rel=1e-6)
    e5 = error_after_60_s({"trajectory.method": "euler", "trajectory.fs_hz": 5.0})[0]
    e10 = error_after_60_s({"trajectory.method": "euler", "trajectory.fs_hz": 10.0})[0]
    assert e10 == pytest.approx(e5 / 2, rel=0.01)  # first order in the step
    assert error_after_60_s({"trajectory.method": "rk4"})[0] < 1e-6 * e5


def test_the_reference_starts_at_its_pose_and_ramps_through_segments():
    segs = [
        {"duration_s": 10, "v_r_mps": 20.0, "v_r_end_mps": 30.0},
        {"duration_s": 10, "v_r_mps": 30.0, "omega_r_radps": 0.0, "omega_r_end_radps": 0.1},
    ]
    start = {"x_m": 100.0, "y_m": -50.0, "psi_deg": 45.0}
    gen = build(
        scenario(
            KINEMATIC,
            {"trajectory.start": start, "trajectory.segments": segs, "tracker.envelope": None},
        )
    ).generator
    r0 = gen.pose()
    assert (r0.x_m, r0.y_m, r0.psi_rad) == pytest.approx((100.0, -50.0, math.pi / 4))
    poses = [r0] + [gen.advance(1) for _ in range(round(25 * gen.fs_hz))]
    at = {round(p.t_s, 6): p for p in poses}
    assert at[5.0].v_mps == pytest.approx(25.0) and at[10.0].v_mps == pytest.approx(30.0)
    assert at[15.0].omega_radps == pytest.approx(0.05) and at[15.0].v_mps == pytest.approx(30.0)
    assert at[25.0].omega_radps == pytest.approx(0.1)  # held after the last segment


def test_explicit_gains_are_the_ones_the_law_uses():
    c = samples(scenario(LINE_KIN, {"duration_s": 2, "tracker.gains": {"k_x": 0.2, "k_y": 0.003}}))
    assert np.all(c["k_x"] == 0.2) and np.all(c["k_y"] == 0.003)
    # eq. (22) at t = 0: V_c = k_x x_e + V_r cos(psi_e)
    assert c["v_cmd_unsat_mps"][0] == pytest.approx(0.2 * 20.0 + 25.0 * math.cos(0.1), abs=1e-6)


def test_v_c_is_clipped_to_the_scenarios_envelope():
    env = {"tracker.envelope": {"v_min_mps": 24.0, "v_max_mps": 26.0}, "duration_s": 5}
    c = samples(scenario(LINE_KIN, env))
    assert c["v_cmd_unsat_mps"][0] > 26.0  # eq. (22) asks for more (x_e = 20 m ahead)
    assert np.all((c["v_cmd_mps"] >= 24.0) & (c["v_cmd_mps"] <= 26.0))
    assert c["v_cmd_mps"][0] == 26.0


@pytest.mark.jsbsim
def test_turn_rate_feedforward_banks_atan_v_omega_over_g_at_t_0():
    turn = {"trajectory.segments": [{"duration_s": 30, "v_r_mps": 25.0, "omega_r_radps": 0.05}]}
    off = first_bank_cmd(turn)
    on = first_bank_cmd({**turn, "tracker.turn_rate_feedforward": True})
    assert off == pytest.approx(0.0, abs=1e-6)  # no error yet, and no feedforward
    assert on == pytest.approx(math.atan(25.0 * 0.05 / G), abs=1e-4)


@pytest.mark.jsbsim
def test_low2010_wind_feeds_forward_the_ground_turns_heading_rate():
    """GIVEN a 5 m/s head wind along the reference start, no error, the wind known, WHEN the
    turn starts, THEN low2010_wind asks 30 m/s of air for 25 m/s over the ground, and the
    heading rate of a ground track turning at omega_r, omega_r (v_a . v_g) / V_a^2 =
    omega_r 25 / 30: the autopilot banks atan(V omega_r 25/30 / g) at its 25 m/s, where the
    paper's law banks atan(V omega_r / g)."""
    frm = math.radians(30.0)  # STRAIGHT flies from psi = 30 deg: the wind blows from ahead
    turn = {
        "trajectory.segments": [{"duration_s": 30, "v_r_mps": 25.0, "omega_r_radps": 0.05}],
        "tracker.turn_rate_feedforward": True,
        "tracker.wind_estimate": "truth",
        "wind.north_mps": -5.0 * math.cos(frm),
        "wind.east_mps": -5.0 * math.sin(frm),
    }
    ground = first_bank_cmd({**turn, "tracker.law": "low2010_wind"})
    assert ground == pytest.approx(math.atan(25.0 * 0.05 * 25.0 / 30.0 / G), abs=1e-4)
    assert first_bank_cmd(turn) == pytest.approx(math.atan(25.0 * 0.05 / G), abs=1e-4)


def test_auto_gains_scale_with_the_design_fraction():
    half = build(scenario(LINE_KIN, {"tracker.gains": "auto"})).design
    third = build(
        scenario(LINE_KIN, {"tracker.gains": "auto", "tracker.design_fraction": 0.3})
    ).design
    assert third.kx == pytest.approx(0.6 * half.kx) and third.ky == pytest.approx(0.6 * half.ky)
    assert half.kx == pytest.approx(0.5 * half.kx_max)


def test_noise_sigmas_and_biases_move_the_measurement_std_and_mean():
    noise = {
        "navigation": {
            "gps": {"sigma_x_m": 2.0, "sigma_y_m": 4.0, "bias_x_m": 5.0, "bias_y_m": -3.0},
            "heading": {"sigma_rad": 0.05, "bias_rad": 0.02},
        },
        "duration_s": 400,
    }
    c = samples(scenario(LINE_KIN, noise))
    n = c["t_s"].size
    for meas, true, sigma, bias in (
        ("x_meas_m", "x_m", 2.0, 5.0),
        ("y_meas_m", "y_m", 4.0, -3.0),
        ("psi_meas_rad", "psi_rad", 0.05, 0.02),
    ):
        d = c[meas] - c[true]
        assert np.mean(d) == pytest.approx(bias, abs=4 * sigma / math.sqrt(n)), meas
        assert np.std(d) == pytest.approx(sigma, rel=4 * math.sqrt(0.5 / n)), meas


def test_a_gps_fix_is_held_for_fc_over_gps_hz_samples():
    c = samples(
        scenario(
            LINE_KIN, {"navigation": {"gps": {"sigma_x_m": 3.0, "rate_hz": 1.0}}, "duration_s": 20}
        )
    )
    x = c["x_meas_m"]
    starts = np.flatnonzero(np.diff(x) != 0) + 1  # a new fix
    assert np.all(np.diff(starts) == 5)  # f_c / gps_hz = 5 Hz / 1 Hz
    fixes = np.r_[0, starts]
    assert np.all(x[fixes] != c["x_m"][fixes])  # noisy at the fix, then held


def test_t_settle_is_the_start_of_the_metrics_window():
    scn = scenario(LINE_KIN, {"duration_s": 20, "t_settle_s": 12})
    res = run_scenario(scn, None, progress=False, figure=False, keep_samples=True)
    m, c = res.summary.to_dict()["metrics"], res.samples
    w = c["t_s"] >= 12.0
    assert m["n_samples"] == int(w.sum()) == 8 * 5 + 1
    pos = np.hypot(c["x_e_true_m"][w], c["y_e_true_m"][w])
    assert m["max_pos_err_m"] == pytest.approx(pos.max())
    assert m["rms_pos_err_m"] == pytest.approx(math.sqrt(np.mean(pos**2)))


@pytest.mark.parametrize(
    "aircraft, key, value",
    [
        ("kinematic", "profile", "some/autopilot.yaml"),
        ("kinematic", "origin", {"lat_deg": 10.0, "lon_deg": 20.0}),
        ("kinematic", "autopilot", "jsbsim"),
        ("aerosonde", "kinematic", {"heading_bw_hz": 0.5}),
    ],
)
def test_a_key_that_cannot_act_on_the_aircraft_is_refused_at_load(tmp_path, aircraft, key, value):
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({**LINE_KIN, "aircraft": aircraft}))
    with pytest.raises(ScenarioError) as err:
        load_scenario(path, [(key, value)])
    assert "\n" not in str(err.value) and f"{key}: has no effect" in str(err.value)
    load_scenario(path)  # the defaults themselves load


def test_a_resolved_scenario_loads_again(tmp_path):
    """The refusals above pass every default, so a logged resolved scenario loads again."""
    for base in (LINE_KIN, STRAIGHT):
        path = tmp_path / "r.yaml"
        path.write_text(scenario(base).to_yaml())
        assert load_scenario(path) == scenario(base)
