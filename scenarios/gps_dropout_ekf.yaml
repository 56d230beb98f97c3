# A 30 s GPS outage on the 1 Hz Gauss-Markov GPS with the EKF (gps_1hz_ekf's navigation):
# from t = 100 s no fix arrives, the filter coasts on the IMU, the heading sensor and the
# airspeed, its position covariance grows as its process noise says, and the estimate drifts
# from the truth; the first fix after the outage pulls it back. The drift measured against the
# covariance: tests/e2e/test_fault_scenarios.py.
name: gps_dropout_ekf
description: Low (2010) circle, 1 Hz Gauss-Markov GPS, IMU + EKF, a 30 s GPS outage from t = 100 s
aircraft: aerosonde
duration_s: 200
seed: 1
altitude_m: 300
t_settle_s: 60
initial:
  tracking_error: {x_e_m: 0.0, y_e_m: 0.0, psi_e_rad: 0.0}
trajectory:
  fs_hz: 5
  start: {x_m: 0.0, y_m: 0.0, psi_deg: 0.0}
  segments:
    - {duration_s: 200, v_r_mps: 25.0, omega_r_radps: 0.05}
tracker:
  gains: auto
  fc_hz: 5
  turn_rate_feedforward: true
navigation:
  gps: {model: gauss_markov, rate_hz: 1.0, latency_s: 0.2, sigma_x_m: 4.93, sigma_y_m: 4.93, tau_s: 1100.0}
  heading: {sigma_rad: 0.1}
  estimator: ekf
events:
  - at_s: 100.0
    duration_s: 30.0
    gps: {dropout: true}
