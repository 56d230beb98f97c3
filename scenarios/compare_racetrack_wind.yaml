# A racetrack in wind for `uavtrack-sim compare`, written as a path: 1080 m straights joined by
# 180-degree turns of 270 m radius flown at V_r = 27 m/s (omega_r = V_r / R = 0.1 rad/s: bank
# atan(V_r omega_r / g) = 15.4 deg; 23 deg at the largest ground speed V_r + |W| + 2 sigma),
# 3.5 laps in 500 s, in a steady 5 m/s wind from the south-west with light Milspec Dryden
# turbulence (severity 3 switches it on below 1000 ft; sigma = 0.1 x 7.7 m/s, the 15 kt
# wind at 20 ft of MIL-F-8785C's light turbulence) and the paper's sensor noise. V_r +- |W|
# = 22-32 m/s stays inside the 20-35 m/s envelope. The wind acts on every leg: head, tail
# and cross components on the straights, all of them in turn through each 180-degree turn.
# Its own law (`uavtrack-sim run`) is the ground-frame low2010_wind; `compare` flies each law.
#   uavtrack-sim compare scenarios/compare_racetrack_wind.yaml --runs 10 --out runs/compare_racetrack_wind
name: compare_racetrack_wind
description: Racetrack (straights and 180-degree turns) in 5 m/s wind with light turbulence
aircraft: aerosonde
duration_s: 500
seed: 19
initial:
  tracking_error: {x_e_m: 20.0, y_e_m: 20.0, psi_e_rad: 0.1}
trajectory:
  fs_hz: 5
  start: {x_m: 0.0, y_m: 0.0, psi_deg: 0.0}
  path:  # a closed circuit, flown until duration_s: 40 s straights, pi / 0.1 s turns
    - {line: {length_m: 1080}}
    - {arc: {radius_m: 270, angle_deg: 180}}
    - {line: {length_m: 1080}}
    - {arc: {radius_m: 270, angle_deg: 180}}
  repeat: true
  speed: {v_r_mps: 27}
tracker: {law: low2010_wind, gains: auto, fc_hz: 5, turn_rate_feedforward: true}
navigation: {gps: {sigma_x_m: 3.0, sigma_y_m: 3.0}, heading: {sigma_rad: 0.1}}
wind: {north_mps: 3.5355339059327378, east_mps: 3.5355339059327378}
turbulence: {severity: 3, wind_at_20ft_mps: 7.7}
montecarlo:
  runs: 10
  initial_error:
    x_e_m: {dist: normal, mean: 20.0, std: 10.0}
    y_e_m: {dist: normal, mean: 20.0, std: 10.0}
    psi_e_rad: {dist: uniform, low: -0.3, high: 0.3}
