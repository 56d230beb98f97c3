# A stuck aileron on the paper's circle: at t = 120 s the aileron freezes where it is (near its
# trim, the bank of the circle's turn) and the autopilot's roll command goes out to a surface
# that no longer moves. The heading loop's error grows, its integrator winds, the rudder alone
# cannot hold the turn: the verdict says whether the track is lost. /events logs the fault,
# fig5.png shades it.
name: fault_stuck_aileron
description: Low (2010) circle on the aerosonde, aileron stuck at its position from t = 120 s
aircraft: aerosonde
duration_s: 300
seed: 2
altitude_m: 300
t_settle_s: 60
initial:
  tracking_error: {x_e_m: 0.0, y_e_m: 0.0, psi_e_rad: 0.0}
trajectory:
  fs_hz: 5
  start: {x_m: 0.0, y_m: 0.0, psi_deg: 0.0}
  segments:
    - {duration_s: 300, v_r_mps: 25.0, omega_r_radps: 0.05}
tracker:
  gains: auto
  fc_hz: 5
  turn_rate_feedforward: true
events:
  - at_s: 120.0
    actuator: {surface: aileron, mode: stuck}
