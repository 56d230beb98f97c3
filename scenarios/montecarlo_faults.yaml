# A Monte-Carlo over a fault: in how many flights does an aileron stuck at +-5 deg, at a time
# between t = 100 and 400 s, lose the track? Each run draws the fault's time, its size and
# (a bernoulli, p = 0.5) whether it happens at all, so the same batch holds its own nominal
# cases. `uavtrack-sim batch scenarios/montecarlo_faults.yaml --runs 100 --jobs 2`, then
# `uavtrack-sim report <out>`: verdict_vs_params.png shows the verdict against the drawn size.
name: montecarlo_faults
description: Low (2010) circle on the aerosonde, an aileron stuck at a drawn time and size
aircraft: aerosonde
duration_s: 420
seed: 26
t_settle_s: 60
initial:
  tracking_error: {x_e_m: 0.0, y_e_m: 0.0, psi_e_rad: 0.0}
trajectory:
  fs_hz: 5
  start: {x_m: 0.0, y_m: 0.0, psi_deg: 0.0}
  segments:
    - {duration_s: 420, v_r_mps: 25.0, omega_r_radps: 0.05}
tracker: {gains: auto, fc_hz: 5, turn_rate_feedforward: true}
navigation: {gps: {sigma_x_m: 3.0, sigma_y_m: 3.0}, heading: {sigma_rad: 0.1}}
events:
  - at_s: 200.0
    actuator: {surface: aileron, mode: stuck, value_deg: 0.0}
montecarlo:
  runs: 100
  events:
    - event: 0
      at_s: {dist: uniform, low: 100.0, high: 400.0}
      happens: {dist: bernoulli, p: 0.5}
      values:
        - {key: actuator.value_deg, draw: {dist: uniform, low: -5.0, high: 5.0}}
