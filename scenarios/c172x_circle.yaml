# The paper's circle scaled to the bundled JSBSim c172x and its tuned autopilot
# (aircraft/models/c172x/autopilot.yaml, by uavtrack-sim tune): V_r mid-envelope, omega_r for
# 15 deg of bank (g tan 15 deg / V_r), the paper's initial error and noise, gains designed
# from the lowest identified bandwidths over V_r, the turn rate fed forward.
name: c172x_circle
description: "The scaled circle on the bundled c172x: V_r mid-envelope, omega_r for 15 deg of bank, the paper's noise, auto gains, feedforward"
aircraft: c172x
duration_s: 500
seed: 1
altitude_m: 300
initial:
  tracking_error: {x_e_m: 20.0, y_e_m: 20.0, psi_e_rad: 0.1}
trajectory:
  method: rk4
  fs_hz: 5
  segments:
    - {duration_s: 500, v_r_mps: 46.0, omega_r_radps: 0.0571}
tracker:
  gains: auto
  fc_hz: 5
  turn_rate_feedforward: true
navigation: {gps: {sigma_x_m: 3.0, sigma_y_m: 3.0}, heading: {sigma_rad: 0.1}}
t_settle_s: 100
