# Autopilot profile of J3Cub, written by `uavtrack-sim tune` at 300 m (29 s).
# Envelope 22.41-44.13 m/s: 1.3 x the lowest trim speed to the fastest at <= 90 % throttle. Gains designed on the sampled linear
# models at the `tuned.speeds_mps` (phase margin >= 45 deg, gain margin >= 6 dB, overshoot <= 10 %), scheduled with airspeed
# about `schedule_mps`; `identified`: the bandwidths on JSBSim at the same airspeeds. `tuned.loops.*.limited_by` says what stops each loop.
# the airframe this profile was made for: a scenario flying it on another is refused
airframe: {name: J3Cub, xml_sha256: a0a0a59d7f914243ffa7dd84f4399fdc2b98f78175f39faf030489612ddd7ce5}
envelope: {v_min_mps: 22.41, v_max_mps: 44.13}
guard: {min_height_agl_m: 2.0, max_bank_deg: 80.0, max_pitch_deg: 60.0, stall_alpha_rad: 0.1673,
  stall_hold_s: 2.0}
rate_hz: 20.0
trim: {alpha_min_rad: -0.2, alpha_max_rad: 0.45, alpha_guess_rad: 0.05, throttle_guess: 0.6,
  elevator_guess: -0.1, settle_min_s: 0.6, settle_max_s: 20.0, preload_s: null}
kind: python
schedule_mps: 33.27
signs: {elevator: 1, aileron: 1, rudder: 1}
actuators: {throttle_tau_s: 0.9711, elevator_tau_s: 0.0, aileron_tau_s: 0.0, rudder_tau_s: 0.0}
airspeed: {kp: 0.1915017519672894, ki: 0.001915017519672894, kd: 0.0, tau_d_s: 0.05,
  out_min: 0.0, out_max: 1.0, rate_max_per_s: 4.0}
heading: {kp: 2.045021321544761, ki: 0.0, bank_limit_deg: 30.0}
roll: {kp: 2.2637390492987746, ki: 0.0, kd: 0.0009345357509333306, tau_d_s: 0.05,
  out_min: -1.0, out_max: 1.0, rate_max_per_s: .inf}
yaw: {k_beta: 0.251188643150958, k_r: 0.7924465962305569, washout_tau_s: 1.0, k_turn: -0.3022}
altitude:
  pid: {kp: 0.08353211093179995, ki: 0.0033141365012191626, kd: 0.1693813980096453,
    tau_d_s: 0.05, out_min: -.inf, out_max: .inf, rate_max_per_s: .inf}
  pitch_limit_deg: 15.0
  k_bank: 0.0882
pitch: {kp: 0.7615958096191475, ki: 0.22847874288574424, kd: 0.0009345357509333306,
  tau_d_s: 0.05, out_min: -1.0, out_max: 1.0, rate_max_per_s: .inf}
identified:
- airspeed_mps: 22.408
  altitude_m: 300.0
  airspeed_bw_hz: 0.0634
  heading_bw_hz: 0.3246
  altitude_bw_hz: 0.0874
  airspeed_model:
    num: [0.2729767593045428]
    den: [1.0, 0.9056127867050521, 0.2462768690266704]
    delay_s: 0.09268925147965015
  heading_model:
    num: [0.16402188659350175, 2.3569843462239723]
    den: [1.0, 1.4116946527123349, 2.447111499312287]
    delay_s: 0.4123674882317266
  altitude_model:
    num: [0.7471316567852352]
    den: [1.0, 1.6727068285402695, 0.7929968824530074]
    delay_s: 0.2588102468395639
- airspeed_mps: 33.27
  altitude_m: 300.0
  airspeed_bw_hz: 0.129
  heading_bw_hz: 0.2388
  altitude_bw_hz: 0.1113
  airspeed_model:
    num: [0.45188628152815086]
    den: [1.0, 0.9637871765804168, 0.5919291989515164]
    delay_s: 0.09734898127172517
  heading_model:
    num: [1.2957910001124782]
    den: [1.0, 1.427711142776403, 1.4347402103148221]
    delay_s: 0.2771919130223643
  altitude_model:
    num: [0.6058513309073156]
    den: [1.0, 1.203132393708285, 0.662372568090037]
    delay_s: 0.22522742934270115
- airspeed_mps: 44.133
  altitude_m: 300.0
  airspeed_bw_hz: 0.0831
  heading_bw_hz: 0.235
  altitude_bw_hz: 0.1267
  airspeed_model:
    num: [0.27356234053877587]
    den: [1.0, 1.018114304985599, 0.4832604364840285]
    delay_s: 0.09645375999185851
  heading_model:
    num: [0.520192977020613]
    den: [1.0, 0.6393342501262407, 0.6570577519346036]
    delay_s: 0.23957142526250672
  altitude_model:
    num: [0.6793110381390471]
    den: [1.0, 1.2766484964707827, 0.7364364385137855]
    delay_s: 0.19980941084233328
tuned:
  phase_margin_deg: 45.0
  gain_margin_db: 6.0
  overshoot_pct: 10.0
  speeds_mps: [22.408, 33.27, 44.133]
  stall_mps: 17.237
  envelope_note: null
  loops:
    roll:
      limited_by: aileron effort 0.5 (> 0.5) at 22.4 m/s
      points:
      - {airspeed_mps: 22.408, bandwidth_hz: 0.9625, crossover_hz: 0.4496, phase_margin_deg: 64.3,
        gain_margin_db: 21.2, overshoot_pct: 1.2, damping: 0.508}
      - {airspeed_mps: 33.27, bandwidth_hz: 0.6344, crossover_hz: 0.3783, phase_margin_deg: 65.0,
        gain_margin_db: 24.2, overshoot_pct: 0.0, damping: 0.699}
      - {airspeed_mps: 44.133, bandwidth_hz: 0.4294, crossover_hz: 0.2716, phase_margin_deg: 65.1,
        gain_margin_db: 26.9, overshoot_pct: 0.0, damping: 0.764}
      identified_bw_hz: []
      identified_overshoot_pct: []
    yaw:
      limited_by: 'chosen for the heading bandwidth it allows; stretched: no target
        binds within +15% gain (its score is flat there)'
      points:
      - {airspeed_mps: 22.408, bandwidth_hz: null, crossover_hz: 0.4076, phase_margin_deg: 95.2,
        gain_margin_db: 18.6, overshoot_pct: null, damping: 0.508}
      - {airspeed_mps: 33.27, bandwidth_hz: null, crossover_hz: 0.5061, phase_margin_deg: 114.3,
        gain_margin_db: 99.0, overshoot_pct: null, damping: 0.699}
      - {airspeed_mps: 44.133, bandwidth_hz: null, crossover_hz: 0.5387, phase_margin_deg: 164.6,
        gain_margin_db: 99.0, overshoot_pct: null, damping: 0.764}
      identified_bw_hz: []
      identified_overshoot_pct: []
    heading:
      limited_by: phase margin 44 deg at 22.4 m/s, overshoot 18 % at 22.4 m/s, overshoot
        12 % at 44.1 m/s
      points:
      - {airspeed_mps: 22.408, bandwidth_hz: 0.3115, crossover_hz: 0.1572, phase_margin_deg: 52.5,
        gain_margin_db: 8.7, overshoot_pct: 9.7, damping: 0.351}
      - {airspeed_mps: 33.27, bandwidth_hz: 0.2057, crossover_hz: 0.1001, phase_margin_deg: 70.3,
        gain_margin_db: 13.0, overshoot_pct: 0.0, damping: 0.505}
      - {airspeed_mps: 44.133, bandwidth_hz: 0.199, crossover_hz: 0.0948, phase_margin_deg: 60.9,
        gain_margin_db: 11.0, overshoot_pct: 6.5, damping: 0.588}
      identified_bw_hz: [0.3246, 0.2388, 0.235]
      identified_overshoot_pct: [10.9, 0.0, 6.4]
    pitch:
      limited_by: resonance 1.1 dB at 22.4 m/s, resonance 1.5 dB at 33.3 m/s, resonance
        1.5 dB at 44.1 m/s
      points:
      - {airspeed_mps: 22.408, bandwidth_hz: 0.1017, crossover_hz: 0.3236, phase_margin_deg: 46.8,
        gain_margin_db: 19.1, overshoot_pct: 6.1, damping: 0.356}
      - {airspeed_mps: 33.27, bandwidth_hz: 0.0333, crossover_hz: 0.2481, phase_margin_deg: 45.5,
        gain_margin_db: 23.8, overshoot_pct: 1.2, damping: 0.498}
      - {airspeed_mps: 44.133, bandwidth_hz: 0.02, crossover_hz: 0.2498, phase_margin_deg: 46.4,
        gain_margin_db: 24.2, overshoot_pct: 1.0, damping: 0.581}
      identified_bw_hz: []
      identified_overshoot_pct: []
    altitude:
      limited_by: no target binds within +15% gain (its score is flat there)
      points:
      - {airspeed_mps: 22.408, bandwidth_hz: 0.0803, crossover_hz: 0.2795, phase_margin_deg: 56.4,
        gain_margin_db: 16.4, overshoot_pct: 7.9, damping: 0.351}
      - {airspeed_mps: 33.27, bandwidth_hz: 0.0888, crossover_hz: 0.2281, phase_margin_deg: 49.4,
        gain_margin_db: 21.0, overshoot_pct: 8.8, damping: 0.505}
      - {airspeed_mps: 44.133, bandwidth_hz: 0.0923, crossover_hz: 0.2345, phase_margin_deg: 49.1,
        gain_margin_db: 22.2, overshoot_pct: 8.8, damping: 0.588}
      identified_bw_hz: [0.0874, 0.1113, 0.1267]
      identified_overshoot_pct: [6.3, 7.3, 7.9]
    airspeed:
      limited_by: overshoot 11 % at 22.4 m/s
      points:
      - {airspeed_mps: 22.408, bandwidth_hz: 0.0747, crossover_hz: 0.0491, phase_margin_deg: 63.6,
        gain_margin_db: 35.5, overshoot_pct: 9.8, damping: 0.351}
      - {airspeed_mps: 33.27, bandwidth_hz: 0.0937, crossover_hz: 0.0689, phase_margin_deg: 77.2,
        gain_margin_db: 36.9, overshoot_pct: 0.0, damping: 0.505}
      - {airspeed_mps: 44.133, bandwidth_hz: 0.0702, crossover_hz: 0.0601, phase_margin_deg: 83.8,
        gain_margin_db: 37.6, overshoot_pct: 0.0, damping: 0.588}
      identified_bw_hz: [0.0634, 0.129, 0.0831]
      identified_overshoot_pct: [9.3, 0.0, 0.0]
  seconds: 29.2
