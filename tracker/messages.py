"""One typed message per interface (immutable, SI units, radians).

Every message here is made on the hot path (every aircraft step or control sample), so all are
NamedTuples: immutable like frozen dataclasses, but they construct ~5x faster. Compare them by
field, not with ``==`` across types (a NamedTuple equals any tuple with the same values).

Frames: x north, y east in metres from the scenario origin; heading psi clockwise from north,
exactly the paper's eqs. (1)-(2).

No ``from __future__ import annotations`` here: a NamedTuple's string annotations are each
compiled by ``typing`` when its class is made (~100 of them, every process), its real ones not.
"""

import math
from typing import NamedTuple


class ReferencePose(NamedTuple):
    """A sample of the reference trajectory, eqs. (5)-(7)."""

    t_s: float
    x_m: float
    y_m: float
    psi_rad: float  # unwrapped (continuous over laps)
    v_mps: float
    omega_radps: float


class PoseMeasurement(NamedTuple):
    """What the tracker sees of the aircraft: a (possibly noisy) horizontal pose."""

    x_m: float
    y_m: float
    psi_rad: float


class NavEstimate(NamedTuple):
    """What the tracker knows of the aircraft at a control sample: the navigation block's
    output, measured or estimated. A quantity the block does not provide is NaN (the paper's
    pose sensor gives x, y and psi only). The ``std_*`` fields are an estimator's own
    standard deviations (the square roots of its covariance diagonal), NaN without one."""

    x_m: float  # north
    y_m: float  # east
    psi_rad: float  # heading
    v_north_mps: float = math.nan  # ground velocity
    v_east_mps: float = math.nan
    airspeed_mps: float = math.nan
    wind_north_mps: float = math.nan  # wind estimate, the direction the air moves toward
    wind_east_mps: float = math.nan
    std_x_m: float = math.nan
    std_y_m: float = math.nan
    std_psi_rad: float = math.nan
    std_v_north_mps: float = math.nan
    std_v_east_mps: float = math.nan
    std_wind_north_mps: float = math.nan
    std_wind_east_mps: float = math.nan
    yaw_rate_bias_radps: float = math.nan  # the estimated bias of the gyros' vertical rate
    std_yaw_rate_bias_radps: float = math.nan


NAV_ESTIMATE_HEAD = 8  # NavEstimate's first fields, the ones NavigationSample puts before the truth


class NavigationSample(NamedTuple):
    """One control sample of the navigation block: its estimate beside the truth (the
    ``/navigation`` log message, field for field), then the estimator's standard deviations.
    The true wind is the air mass's motion over the ground: ground velocity minus the
    air-relative velocity of the state."""

    t_s: float
    x_m: float
    y_m: float
    psi_rad: float
    v_north_mps: float
    v_east_mps: float
    airspeed_mps: float
    wind_north_mps: float
    wind_east_mps: float
    x_true_m: float
    y_true_m: float
    psi_true_rad: float
    v_north_true_mps: float
    v_east_true_mps: float
    airspeed_true_mps: float
    wind_north_true_mps: float
    wind_east_true_mps: float
    std_x_m: float  # the estimator's standard deviations (NavEstimate's std_* fields)
    std_y_m: float
    std_psi_rad: float
    std_v_north_mps: float
    std_v_east_mps: float
    std_wind_north_mps: float
    std_wind_east_mps: float
    yaw_rate_bias_radps: float
    std_yaw_rate_bias_radps: float


class TrackingError(NamedTuple):
    """Tracking error in the UAV body frame, eq. (8)."""

    x_e_m: float  # along-track
    y_e_m: float  # cross-track
    psi_e_rad: float  # heading error, wrapped to [-pi, pi)


class AutopilotCommand(NamedTuple):
    """What the outer loop sends to the inner loops (the paper's accessible inputs Vc, psic).

    ``turn_rate_ff_radps`` is an optional reference turn-rate feedforward; 0 reproduces the
    paper's interface, where only Vc and psic reach the autopilot. ``bank_rad``, when finite,
    is a bank command that replaces the heading loop's (heading and feedforward are then
    unused): the interface of guidance laws that command a lateral acceleration
    (bank = atan(a / g)); NaN, the default, leaves the heading loop in charge.
    """

    airspeed_mps: float
    heading_rad: float  # continuous (unwrapped)
    altitude_m: float
    turn_rate_ff_radps: float = 0.0
    bank_rad: float = math.nan


class AircraftState(NamedTuple):
    """Aircraft state in SI. Fields a plant does not model are NaN."""

    t_s: float
    x_m: float  # north
    y_m: float  # east
    altitude_m: float
    airspeed_mps: float
    ground_speed_mps: float
    v_north_mps: float
    v_east_mps: float
    v_down_mps: float
    phi_rad: float
    theta_rad: float
    psi_rad: float  # wrapped to [-pi, pi)
    p_radps: float
    q_radps: float
    r_radps: float
    alpha_rad: float
    beta_rad: float
    throttle_norm: float
    elevator_norm: float
    aileron_norm: float
    rudder_norm: float
    motor_current_a: float


class TrackerSample(NamedTuple):
    """One control sample of the outer loop: the ``/tracker`` log message, field for field."""

    t_s: float
    x_r_m: float
    y_r_m: float
    psi_r_rad: float
    v_r_mps: float
    omega_r_radps: float
    x_meas_m: float
    y_meas_m: float
    psi_meas_rad: float
    x_m: float
    y_m: float
    psi_rad: float
    x_e_m: float
    y_e_m: float
    psi_e_rad: float
    x_e_true_m: float
    y_e_true_m: float
    psi_e_true_rad: float
    v_cmd_mps: float
    v_cmd_unsat_mps: float
    psi_cmd_rad: float
    k_x: float
    k_y: float
