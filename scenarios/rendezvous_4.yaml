# Four UAVs from four directions meet over one point at one time. Each path (lines and arcs,
# 2.4 to 3.0 km long) ends at the origin at t = 100 s, V_r = length / 100 s; the vehicles hold
# 260-380 m, 40 m apart, so the meeting is a vertical stack. uav4 (the longest, V_r = 30 m/s,
# 5 m/s below the envelope's 35) starts 600 m behind its reference: flown uncoordinated
# (coordination.kind: none) it cannot make that up by t = 100 s and arrives late; on the
# virtual time the others slow down for it and the four arrive together (docs: Fleets).
name: rendezvous_4
description: Four-UAV rendezvous over a lossy, delayed network, one vehicle 600 m late
aircraft: aerosonde
duration_s: 160
seed: 11
t_settle_s: 60
metrics: {converge_radius_m: 20.0}   # light turbulence and the paper's 3 m GPS noise
tracker:
  law: low2010_wind        # ground-referenced: no standing along-track error in the wind
  gains: auto
  fc_hz: 5
  turn_rate_feedforward: true
navigation: {gps: {sigma_x_m: 3.0, sigma_y_m: 3.0}, heading: {sigma_rad: 0.1}}  # the paper's
wind: {north_mps: -5.0, east_mps: 0.0}   # 5 m/s toward the south
turbulence: {severity: 3, wind_at_20ft_mps: 5.0}   # light
vehicles:
  - id: uav1                # from the north, straight, 2.9 km (downwind)
    altitude_m: 260
    initial: {tracking_error: {x_e_m: 0.0, y_e_m: 20.0, psi_e_rad: 0.0}}
    trajectory:
      start: {x_m: 2900.0, y_m: 0.0, psi_deg: 180.0}
      segments:
        - {duration_s: 100, v_r_mps: 29.0, omega_r_radps: 0.0}
  - id: uav2                # from the east: a right turn, then straight, 2.6 km
    altitude_m: 300
    initial: {tracking_error: {x_e_m: 0.0, y_e_m: -20.0, psi_e_rad: 0.0}}
    trajectory:
      start: {x_m: 279.6, y_m: 2504.88, psi_deg: 212.7042}
      segments:
        - {duration_s: 23.0769231, v_r_mps: 26.0, omega_r_radps: 0.0433333333}
        - {duration_s: 76.9230769, v_r_mps: 26.0, omega_r_radps: 0.0}
  - id: uav3                # from the south-west: straight, a left quarter turn, straight, 2.4 km
    altitude_m: 340
    initial: {tracking_error: {x_e_m: 20.0, y_e_m: 0.0, psi_e_rad: 0.0}}
    trajectory:
      start: {x_m: -1414.60, y_m: -1202.56, psi_deg: 90.0}
      segments:
        - {duration_s: 29.1666667, v_r_mps: 24.0, omega_r_radps: 0.0}
        - {duration_s: 32.7249235, v_r_mps: 24.0, omega_r_radps: -0.048}
        - {duration_s: 38.1084099, v_r_mps: 24.0, omega_r_radps: 0.0}
  - id: uav4                # from the west: a right turn into the wind, then straight, 3.0 km
    altitude_m: 380         # and 600 m late
    initial: {tracking_error: {x_e_m: 600.0, y_e_m: 0.0, psi_e_rad: 0.0}}
    trajectory:
      start: {x_m: -318.5, y_m: -2889.03, psi_deg: 32.7042}
      segments:
        - {duration_s: 23.3333333, v_r_mps: 30.0, omega_r_radps: 0.0428571429}
        - {duration_s: 76.6666667, v_r_mps: 30.0, omega_r_radps: 0.0}
coordination:
  kind: virtual_time
  graph: complete
  rate_hz: 2
  delay_s: 0.2
  loss: 0.2
  gain_per_s: 0.3            # k lambda_max tau = 0.3 x 4 x (0.2 to 0.7 s) < pi/2
  progress_gain_per_s: 1.0
  max_rate: 0.3
  arrival_tolerance_s: 0.5
