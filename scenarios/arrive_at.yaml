# A line, a turn and a line to a point that must be reached at a set time: the paper's
# motivation (spatial-temporal missions). 1500 m north, a 90-degree right turn of 400 m radius,
# 1500 m east: 3628 m to arrive in 150 s, so V_r = 24.19 m/s (arrive_at_s gives the constant
# V_r that ends the path then). The paper's law tracks the time-stamped reference, so the
# aircraft crosses the end's normal on time; summary.json has the arrival-time error and each
# leg's, /events an entry per leg entered. After the end the reference goes on straight.
#   uavtrack-sim scenarios/arrive_at.yaml
name: arrive_at
description: Line-arc-line to a point at t = 150 s (arrive_at_s), paper noise
aircraft: aerosonde
duration_s: 170
seed: 29
initial:
  tracking_error: {x_e_m: 20.0, y_e_m: 20.0, psi_e_rad: 0.1}
trajectory:
  fs_hz: 5
  start: {x_m: 0.0, y_m: 0.0, psi_deg: 0.0}
  path:
    - {line: {length_m: 1500}}
    - {arc: {radius_m: 400, angle_deg: 90}}
    - {line: {length_m: 1500}}
  speed: {arrive_at_s: 150}
tracker: {gains: auto, fc_hz: 5, turn_rate_feedforward: true}
navigation: {gps: {sigma_x_m: 3.0, sigma_y_m: 3.0}, heading: {sigma_rad: 0.1}}
t_settle_s: 60
