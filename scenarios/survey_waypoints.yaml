# A lawnmower survey over waypoints: four 1 km legs north and south, 300 m apart, joined by
# 150 m fillets (each 300 m transit is two quarter turns, a half circle), flown at V_r = 25 m/s
# in a 5 m/s crosswind from the west (the air moves east) with the paper's sensor noise, by
# the ground-frame law (low2010_wind: course and ground speed through the wind triangle, so the
# crab is held without a standing error). The path is 5.41 km: 217 s on schedule.
#   uavtrack-sim scenarios/survey_waypoints.yaml
name: survey_waypoints
description: Lawnmower survey, 4 legs of 1 km, 150 m fillets, 5 m/s crosswind, low2010_wind
aircraft: aerosonde
duration_s: 240
seed: 23
initial:
  tracking_error: {x_e_m: 20.0, y_e_m: 20.0, psi_e_rad: 0.1}
trajectory:
  fs_hz: 5
  waypoints:
    points: [[0, 0], [1000, 0], [1000, 300], [0, 300], [0, 600], [1000, 600], [1000, 900], [0, 900]]
    fillet_radius_m: 150
  speed: {v_r_mps: 25}
tracker: {law: low2010_wind, gains: auto, fc_hz: 5, turn_rate_feedforward: true}
navigation: {gps: {sigma_x_m: 3.0, sigma_y_m: 3.0}, heading: {sigma_rad: 0.1}}
wind: {north_mps: 0.0, east_mps: 5.0}
t_settle_s: 60
