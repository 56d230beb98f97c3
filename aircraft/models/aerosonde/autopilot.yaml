# Autopilot profile of the Aerosonde-class airframe: PID gains and limits (normalised surface
# commands: 1 = full deflection; positive elevator = nose down, aileron = roll right,
# rudder = yaw left). Angles in rad, altitude in m, airspeed in m/s. Derivative terms act on
# measured rates: roll kd on p, pitch kd on q, altitude kd on the climb rate.
# Tuned on the linear model at 25 m/s, 300 m sampled and held at rate_hz (aircraft/linear.py,
# autopilot/identify/linear_check.py): steps with <= 2 % overshoot and no resonance peak, and every
# loop still damped with one more period of delay or 0.6-1.6x the control effectiveness;
# then checked on JSBSim (`uavtrack-sim identify`). `identified` is written by
# `python tools/identify_profile.py` (a test fails when it goes stale by > 5 %).
# rate_hz 20: at 40 Hz the identified bandwidths are 4-7 % lower (the 20 Hz hold adds a little
# peaking) and the steps alike, at twice the Python work per simulated second.
# the airframe data: its command conventions are the loops' own; its servos lag 0.05 s
# (tools/make_airframe.py) and the throttle acts at once (the propeller's ~0.02 s is left to
# the trim's settle); where the trim looks (alpha between -0.2 and 0.45 rad)
# the airframe this profile was made for: a scenario flying it on another is refused
airframe: {name: aerosonde, xml_sha256: 0f07d14488e68f704c28a8702c59c718dc420a00eaf96db683a55458d8ffbdb8}
envelope: {v_min_mps: 20.0, v_max_mps: 35.0}
rate_hz: 20.0
signs: {elevator: 1, aileron: 1, rudder: 1}
actuators: {throttle_tau_s: 0.0, elevator_tau_s: 0.05, aileron_tau_s: 0.05, rudder_tau_s: 0.05}
trim: {alpha_min_rad: -0.2, alpha_max_rad: 0.45, alpha_guess_rad: 0.05, throttle_guess: 0.6,
  elevator_guess: -0.1, settle_min_s: 0.6, settle_max_s: 40.0}
airspeed: {kp: 0.3, ki: 0.1, kd: 0.0, out_min: 0.0, out_max: 1.0, rate_max_per_s: 4.0}
heading: {kp: 3.0, ki: 0.0, bank_limit_deg: 35.0}
roll: {kp: 2.0, ki: 0.0, kd: 0.4, out_min: -1.0, out_max: 1.0}
yaw: {k_beta: 6.0, k_r: 1.2, washout_tau_s: 0.4}
altitude:
  pid: {kp: 0.15, ki: 0.004, kd: 0.08}
  pitch_limit_deg: 15.0
  k_bank: 0.4
pitch: {kp: 3.0, ki: 0.5, kd: 0.15, out_min: -1.0, out_max: 1.0}
identified:
- airspeed_mps: 20.0
  altitude_m: 300.0
  airspeed_bw_hz: 0.4785
  heading_bw_hz: 0.888
  altitude_bw_hz: 0.2846
  airspeed_model:
    num: [45.43188818007614]
    den: [1.0, 18.267290126195757, 45.44620442617507]
    delay_s: 0.0
  heading_model:
    num: [1.3586172993157997, 13.475941969357535]
    den: [1.0, 2.7215630632483916, 13.551392084577186]
    delay_s: 0.4006666947702205
  altitude_model:
    num: [3.0701892229031995]
    den: [1.0, 2.572759684306337, 3.3282262222339534]
    delay_s: 0.20858332309493655
- airspeed_mps: 25.0
  altitude_m: 300.0
  airspeed_bw_hz: 0.6362
  heading_bw_hz: 0.6796
  altitude_bw_hz: 0.3537
  airspeed_model:
    num: [86.77438905710581]
    den: [1.0, 24.647480331258794, 87.19297931904111]
    delay_s: 0.01594241608727734
  heading_model:
    num: [2.182620014360545, 11.144486932693646]
    den: [1.0, 5.341935561275518, 10.82574871271566]
    delay_s: 0.3974484197936158
  altitude_model:
    num: [7.224785865527679]
    den: [1.0, 4.676125116482497, 7.397504159516158]
    delay_s: 0.1688399268224245
- airspeed_mps: 30.0
  altitude_m: 300.0
  airspeed_bw_hz: 0.7963
  heading_bw_hz: 0.2969
  altitude_bw_hz: 0.329
  airspeed_model:
    num: [101.33939729823508]
    den: [1.0, 23.66993856651365, 102.94614191290053]
    delay_s: 0.016050952548640446
  heading_model:
    num: [1.944136108431259]
    den: [1.0, 1.8276483336145608]
    delay_s: 0.37042199056134445
  altitude_model:
    num: [12.987711586369393]
    den: [1.0, 7.663411323085779, 13.082418528994246]
    delay_s: 0.14957197162692146
- airspeed_mps: 35.0
  altitude_m: 300.0
  airspeed_bw_hz: 0.91
  heading_bw_hz: 0.2055
  altitude_bw_hz: 0.3111
  airspeed_model:
    num: [76.42055752254265]
    den: [1.0, 17.170655856680277, 79.90475673114321]
    delay_s: 0.0
  heading_model:
    num: [1.4219038128908794]
    den: [1.0, 1.318538578388795]
    delay_s: 0.3422171220217508
  altitude_model:
    num: [23.578039051018433]
    den: [1.0, 13.129110935252703, 23.66449478690133]
    delay_s: 0.14091124050286183
