"""Each kind of timed event (``events:``) ACTING: the physics moves as the fault predicts.

JSBSim (the aerosonde, short holds of one autopilot command) where the flight model is the
point: actuators, engine, the autopilot's airspeed sensor, gust, wind step; the kinematic
aircraft (eqs. 1-4) where the sensors and the estimators are: GPS dropout, jump, airspeed.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.helpers.scenarios import COL, KINEMATIC, STRAIGHT, hold, scenario
from tracker.messages import AutopilotCommand
from tracker.sim.build import build
from tracker.sim.loop import Observer

AT_S = 1.0


def _hold(events, seconds, dv_mps=0.0, dpsi_rad=0.0, changes=None):
    ch = {"duration_s": 60, "events": events, **(changes or {})}
    b = build(scenario(STRAIGHT, ch))
    s0 = b.initial
    cmd = AutopilotCommand(s0.airspeed_mps + dv_mps, s0.psi_rad + dpsi_rad, s0.altitude_m)
    st, outs = hold(b, seconds, cmd)
    return b, st, outs


def _steps(b, t_s: float) -> int:
    return round(t_s / (b.aircraft.dt_s * b.aircraft.ticks_per_step))


# --- actuators ------------------------------------------------------------------------------
def test_stuck_aileron_the_roll_no_longer_follows_the_command_and_the_heading_error_grows():
    """GIVEN a 30 deg heading step WHEN the aileron sticks at its position at t = 1 s THEN the
    surface stays put while the autopilot's aileron command swings, and the heading misses
    the step (nominal: it turns the 30 deg)."""
    step = math.radians(30.0)
    b0, nominal, _ = _hold([], 15.0, dpsi_rad=step)
    ev = [{"at_s": AT_S, "actuator": {"surface": "aileron", "mode": "stuck"}}]
    b, st, outs = _hold(ev, 15.0, dpsi_rad=step)
    k = _steps(b, AT_S) + 1
    surface = st[k:, COL["aileron_norm"]]
    commanded = np.array([o.aileron_norm for o in outs[k:]])
    assert np.ptp(surface) < 1e-3  # stuck where it was (the FCS actuator's lag settles)
    assert np.ptp(commanded) > 0.2  # the autopilot asks, nothing answers
    psi0 = st[0, COL["psi_rad"]]
    turned = (nominal[-1, COL["psi_rad"]] - psi0, st[-1, COL["psi_rad"]] - psi0)
    assert abs(turned[0] - step) < math.radians(2.0)
    err = [abs(math.remainder(step - d, 2 * math.pi)) for d in turned]
    assert err[1] > 5 * err[0] + math.radians(10.0)
    # the roll rate no longer follows: with the command swinging, |p| stays below nominal's
    assert np.abs(st[k:, COL["p_radps"]]).max() < np.abs(nominal[k:, COL["p_radps"]]).max()


@pytest.mark.parametrize(
    ("fault", "expect"),
    [
        (
            {"mode": "offset", "value_deg": 2.0},
            lambda cmd, rad_per_norm: cmd + math.radians(2.0) / rad_per_norm,
        ),
        ({"mode": "loss_of_effectiveness", "value": 0.5}, lambda cmd, rad_per_norm: 0.5 * cmd),
        ({"mode": "float"}, lambda cmd, rad_per_norm: 0.0),
    ],
)
def test_elevator_fault_modes_give_the_surface_what_the_mode_says(fault, expect):
    """GIVEN an elevator fault WHEN the surface settles (its actuator's lag, held commands)
    THEN its position is the mode's function of the autopilot's command."""
    ev = [{"at_s": AT_S, "actuator": {"surface": "elevator", **fault}}]
    b, st, outs = _hold(ev, 2.0)
    plant = b.aircraft.inner.plant
    rad_per_norm = plant.get("elevator_pos_rad") / plant.get("elevator_pos")
    assert rad_per_norm == pytest.approx(math.radians(30.0), rel=1e-6)  # the aerosonde's FCS
    cmd = outs[-1].elevator_norm
    # the FCS's actuator lags: compare with the command two steps back, held since
    assert st[-1, COL["elevator_norm"]] == pytest.approx(expect(cmd, rad_per_norm), abs=0.02)
    assert abs(expect(cmd, rad_per_norm) - cmd) > 0.01 or fault["mode"] == "float"


# --- engine ---------------------------------------------------------------------------------
FULL_THROTTLE = {"at_s": AT_S, "actuator": {"surface": "throttle", "mode": "stuck", "value": 1.0}}


def test_half_thrust_at_full_throttle_flies_where_half_the_thrust_curve_meets_the_drag():
    """GIVEN the throttle stuck at full WHEN the thrust falls to 0.5 THEN the level speed falls
    (43 -> 39 m/s on the aerosonde) to where 0.5 T_prop(V) equals the drag: the thrust a
    nominal flight at that speed needs (same speed, same lift: same drag)."""
    _, full, _ = _hold([FULL_THROTTLE], 40.0)
    half_ev = [FULL_THROTTLE, {"at_s": AT_S, "engine": {"thrust_fraction": 0.5}}]
    b, half, _ = _hold(half_ev, 40.0)
    v_full, v_half = full[-1, COL["airspeed_mps"]], half[-1, COL["airspeed_mps"]]
    assert v_half < v_full - 2.0
    plant = b.aircraft.inner.plant
    t_prop = plant.get("thrust")
    assert plant.thrust_loss.thrust_n() == pytest.approx(0.5 * t_prop, rel=0.01)
    # the nominal aircraft at v_half: its steady thrust is the drag there
    b2 = build(scenario(STRAIGHT, {"duration_s": 60, "initial.airspeed_mps": float(v_half)}))
    hold(b2, 10.0)
    drag = b2.aircraft.plant.get("thrust")
    assert 0.5 * t_prop == pytest.approx(drag, rel=0.05)


def test_engine_off_holds_the_motor_at_zero_while_the_autopilot_asks_for_power():
    """GIVEN an engine off at t = 1 s THEN the throttle reaching the motor is 0, the
    propeller gives no forward thrust, and the airspeed loop's command climbs."""
    b, st, outs = _hold([{"at_s": AT_S, "engine": {"off": True}}], 10.0)
    k = _steps(b, AT_S) + 2
    assert np.all(st[k:, COL["throttle_norm"]] == 0.0)
    assert outs[-1].throttle_norm > st[k - 3, COL["throttle_norm"]]
    assert b.aircraft.inner.plant.get("thrust") <= 0.0  # windmilling


# --- the autopilot's airspeed sensor --------------------------------------------------------
def test_stuck_airspeed_the_airspeed_loop_sees_a_frozen_value_and_overshoots():
    """GIVEN a 3 m/s airspeed step WHEN the pitot sticks at t = 1 s THEN the loop sees the
    old airspeed: its integrator winds, the throttle climbs, the aircraft flies far past the
    command (nominal: within 0.5 m/s of it)."""
    _, nominal, _ = _hold([], 20.0, dv_mps=3.0)
    b, st, _ = _hold([{"at_s": AT_S, "airspeed": {"stuck": True}}], 20.0, dv_mps=3.0)
    target = nominal[0, COL["airspeed_mps"]] + 3.0
    assert abs(nominal[-1, COL["airspeed_mps"]] - target) < 0.5
    assert st[-1, COL["airspeed_mps"]] > target + 5.0
    assert b.aircraft.stuck_airspeed_mps == pytest.approx(st[_steps(b, AT_S), COL["airspeed_mps"]])


# --- the atmosphere -------------------------------------------------------------------------
def test_wind_step_changes_the_ground_velocity_by_the_step():
    """GIVEN steady flight WHEN the wind steps to (3, -2) m/s THEN, once the airspeed and
    heading loops have the air velocity back, the ground velocity has changed by the step."""
    step = np.array([3.0, -2.0])
    ev = [{"at_s": AT_S, "wind": {"north_mps": 3.0, "east_mps": -2.0}}]
    b, st, _ = _hold(ev, 40.0)
    g = st[:, [COL["v_north_mps"], COL["v_east_mps"]]]
    assert b.aircraft.inner.plant.wind_ned_mps[:2] == (3.0, -2.0)
    assert g[-1] - g[0] == pytest.approx(step, abs=0.3)


def test_wind_step_on_the_kinematic_aircraft_acts_the_next_tick_and_ends_with_its_duration():
    """Eqs. (1)-(2) with the wind: x' = V cos psi + W_n at once; restored when it ends."""
    ev = [{"at_s": 2.0, "duration_s": 1.0, "wind": {"north_mps": 4.0, "east_mps": 1.0}}]
    b = build(scenario(KINEMATIC, {"events": ev}))
    st, _ = hold(b, 4.0)
    dt = b.aircraft.dt_s
    k = round(2.0 / dt)
    air = st[:, COL["airspeed_mps"]] * np.cos(st[:, COL["psi_rad"]])
    w_n = st[:, COL["v_north_mps"]] - air
    assert w_n[k - 1] == pytest.approx(0.0, abs=1e-9)
    assert w_n[k + 1] == pytest.approx(4.0, abs=1e-9)
    assert w_n[-1] == pytest.approx(0.0, abs=1e-9)
    assert [t.starts for t in b.faults.transitions] == [True, False]
    assert [t.t_s for t in b.faults.transitions] == pytest.approx([2.0, 3.0])


def test_gust_event_blows_the_1_minus_cos_gust_at_its_time():
    """GIVEN a 5 m/s east gust (1 s rise, 1 s hold) at t = 1 s THEN JSBSim's total wind is
    calm before it and 5 m/s east at its peak."""
    ev = [{"at_s": AT_S, "gust": {"rise_s": 1.0, "hold_s": 1.0, "decay_s": 1.0, "east_mps": 5.0}}]
    b = build(scenario(STRAIGHT, {"duration_s": 60, "events": ev}))
    plant = b.aircraft.inner.plant
    hold(b, 0.9)
    assert plant.total_wind_ned_mps()[1] == pytest.approx(0.0, abs=1e-6)
    hold(b, 1.5)  # t = 2.4 s: inside the hold
    assert plant.total_wind_ned_mps()[1] == pytest.approx(5.0, abs=0.05)


# --- GPS and the estimators -----------------------------------------------------------------
class _Nav(Observer):
    def __init__(self) -> None:
        self.rows = []

    def on_control(self, sample, state, nav) -> None:
        self.rows.append(
            (
                state.t_s,
                nav.x_m - state.x_m,
                nav.y_m - state.y_m,
                nav.std_x_m,
                nav.std_y_m,
                nav.std_wind_north_mps,
                nav.std_wind_east_mps,
                nav.airspeed_mps,
                state.airspeed_mps,
            )
        )


def _fly_nav(changes: dict) -> np.ndarray:
    scn = scenario(KINEMATIC, {"duration_s": 90, "t_settle_s": 20, **changes})
    rec = _Nav()
    build(scn).fly(scn.n_ticks, [rec])
    return np.array(rec.rows)


GM_GPS = {"model": "gauss_markov", "rate_hz": 1.0, "sigma_x_m": 4.93, "sigma_y_m": 4.93}
DROPOUT = [{"at_s": 40.0, "duration_s": 30.0, "gps": {"dropout": True}}]


@pytest.mark.parametrize("q", [0.2, 0.5])
def test_gps_dropout_the_ekf_covariance_grows_as_its_wind_walk_predicts_error_inside_3_sigma(q):
    """GIVEN the EKF on a 1 Hz GPS WHEN no fix comes for 30 s THEN its position variance grows
    as its process noise says: a random-walk wind w (walk q, variance s_w^2 at the start)
    integrated into position adds s_w^2 T^2 + q^2 T^3 / 3 per axis; the true error stays
    inside 3 sigma; the first fix after the outage pulls sigma back."""
    a = _fly_nav(
        {
            "navigation.estimator": "ekf",
            "navigation.gps": {**GM_GPS, "tau_s": 1100.0},
            "navigation.heading": {"sigma_rad": 0.1},
            "navigation.ekf.wind_walk_mps_per_sqrt_s": q,
            "events": DROPOUT,
        }
    )
    t = a[:, 0]
    i0, i1 = np.searchsorted(t, 40.0), np.searchsorted(t, 70.0) - 1
    var = a[:, 3] ** 2 + a[:, 4] ** 2
    big_t = t[i1] - t[i0]
    predicted = (a[i0, 5] ** 2 + a[i0, 6] ** 2) * big_t**2 + 2 * q * q * big_t**3 / 3
    assert var[i1] - var[i0] == pytest.approx(predicted, rel=0.12)
    err = np.hypot(a[:, 1], a[:, 2])
    assert np.all(err[i0:i1] < 3 * np.sqrt(var[i0:i1]))
    assert var[i1 + 10] < 0.2 * var[i1]


def test_gps_dropout_none_and_hold_keep_their_last_fix():
    """``none`` and ``hold``: no fix, the estimate is the last fix until the outage ends."""
    for estimator in ("none", "hold"):
        a = _fly_nav({"navigation.estimator": estimator, "events": DROPOUT})
        t = a[:, 0]
        inside = (t > 41.0) & (t < 69.5)
        est_x = a[inside, 1] + 0  # error = estimate - truth: the truth runs away from it
        assert np.ptp(est_x) > 100.0  # 28 s at 25 m/s on the circle
        assert np.abs(a[(t > 72) & (t < 90), 1]).max() < 30.0


@pytest.mark.parametrize("estimator", ["none", "ekf"])
def test_gps_jump_moves_the_estimate_by_the_jump_without_a_filter_and_by_less_with_the_ekf(
    estimator,
):
    """GIVEN noiseless fixes WHEN they jump 30 m north at t = 40 s THEN the raw estimate's
    error is the jump at the first fix after it; the EKF's is a fraction of it."""
    a = _fly_nav(
        {
            "navigation.estimator": estimator,
            "navigation.gps": {"sigma_x_m": 1e-6, "sigma_y_m": 1e-6, "rate_hz": 1.0},
            "events": [{"at_s": 40.0, "gps": {"jump_m": [30.0, 0.0]}}],
        }
    )
    t = a[:, 0]
    before, first = (a[np.argmin(np.abs(t - t_s)), 1] for t_s in (39.0, 40.0))  # fix instants
    shift = first - before
    if estimator == "none":
        assert shift == pytest.approx(30.0, abs=1e-3)
    else:
        assert 1.0 < shift < 25.0


def test_stuck_airspeed_the_estimators_see_a_frozen_airspeed():
    """GIVEN the kinematic circle (V_c varies) WHEN the airspeed sensor sticks THEN every
    airspeed the navigation hands the law is the true one at the start."""
    a = _fly_nav(
        {
            "navigation.airspeed": {"sigma_mps": 0.0},
            "events": [{"at_s": 5.0, "airspeed": {"stuck": True}}],
        }
    )
    t = a[:, 0]
    frozen = a[np.searchsorted(t, 5.0), 8]
    after = t > 5.0 + 1e-9
    assert np.all(a[after, 7] == frozen)
    assert np.ptp(a[after, 8]) > 0.5  # while the truth moves
