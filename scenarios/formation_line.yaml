# Three UAVs abreast on parallel lines 150 m apart, flying east, each line 2.4 km long (30 m/s) and ending
# on one north-south line at t = 80 s: a line-abreast formation held by timing alone. The
# middle one starts 600 m behind its reference; the ring graph (for three vehicles it is also
# the complete one) carries the virtual times at 2 Hz with 20 % loss and 0.2 s delay.
name: formation_line
description: Three UAVs line abreast on parallel offset lines, coordinated over a ring graph
aircraft: aerosonde
duration_s: 120
seed: 12
t_settle_s: 50
tracker: {gains: auto, fc_hz: 5, turn_rate_feedforward: true}
navigation: {gps: {sigma_x_m: 3.0, sigma_y_m: 3.0}, heading: {sigma_rad: 0.1}}  # the paper's
metrics: {converge_radius_m: 20.0}
trajectory:
  start: {x_m: 0.0, y_m: 0.0, psi_deg: 90.0}
  segments:
    - {duration_s: 80, v_r_mps: 30.0, omega_r_radps: 0.0}
vehicles:
  - id: left                # the north line
    altitude_m: 300
    initial: {tracking_error: {x_e_m: 0.0, y_e_m: 10.0, psi_e_rad: 0.0}}
    trajectory:
      start: {x_m: 150.0, y_m: 0.0, psi_deg: 90.0}
      segments:
        - {duration_s: 80, v_r_mps: 30.0, omega_r_radps: 0.0}
  - id: centre              # 600 m behind its reference: alone it cannot make it up
    altitude_m: 300
    initial: {tracking_error: {x_e_m: 600.0, y_e_m: 0.0, psi_e_rad: 0.0}}
  - id: right               # the south line
    altitude_m: 300
    initial: {tracking_error: {x_e_m: 0.0, y_e_m: -10.0, psi_e_rad: 0.0}}
    trajectory:
      start: {x_m: -150.0, y_m: 0.0, psi_deg: 90.0}
      segments:
        - {duration_s: 80, v_r_mps: 30.0, omega_r_radps: 0.0}
coordination:
  kind: virtual_time
  graph: ring
  rate_hz: 2
  delay_s: 0.2
  loss: 0.2
  arrival_tolerance_s: 0.5
