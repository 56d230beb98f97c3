# Autopilot profile of c172x, written by `uavtrack-sim tune` at 300 m (42 s).
# Envelope 27.63-64.45 m/s: 1.3 x the lowest trim speed to the fastest at <= 90 % throttle. Gains designed on the sampled linear
# models at the `tuned.speeds_mps` (phase margin >= 45 deg, gain margin >= 6 dB, overshoot <= 10 %), scheduled with airspeed
# about `schedule_mps`; `identified`: the bandwidths on JSBSim at the same airspeeds. `tuned.loops.*.limited_by` says what stops each loop.
# the airframe this profile was made for: a scenario flying it on another is refused
airframe: {name: c172x, xml_sha256: b736f4b7560d5aab4d2a69026798be1d369b2b2bb5ddcf627aebfd441ba71840}
envelope: {v_min_mps: 27.63, v_max_mps: 64.45}
guard: {min_height_agl_m: 2.0, max_bank_deg: 80.0, max_pitch_deg: 60.0, stall_alpha_rad: 0.3022,
  stall_hold_s: 2.0}
rate_hz: 20.0
trim: {alpha_min_rad: -0.2, alpha_max_rad: 0.45, alpha_guess_rad: 0.05, throttle_guess: 0.6,
  elevator_guess: -0.1, settle_min_s: 0.6, settle_max_s: 20.0, preload_s: null}
kind: python
schedule_mps: 46.039
signs: {elevator: 1, aileron: 1, rudder: 1}
actuators: {throttle_tau_s: 1.4715, elevator_tau_s: 0.0214, aileron_tau_s: 0.0, rudder_tau_s: 0.0}
airspeed: {kp: 0.19963546298206583, ki: 0.0019963546298206584, kd: 0.0, tau_d_s: 0.05,
  out_min: 0.0, out_max: 1.0, rate_max_per_s: 4.0}
heading: {kp: 1.7782794100389228, ki: 0.0, bank_limit_deg: 30.0}
roll: {kp: 1.3130324344878836, ki: 0.0, kd: 0.0009345357509333306, tau_d_s: 0.05,
  out_min: -1.0, out_max: 1.0, rate_max_per_s: .inf}
yaw: {k_beta: 1.584893192461114, k_r: 1.9905358527674863, washout_tau_s: 1.0, k_turn: -1.0656}
altitude:
  pid: {kp: 0.03166446975294948, ki: 0.001092424206476757, kd: 0.010267540917826033,
    tau_d_s: 0.05, out_min: -.inf, out_max: .inf, rate_max_per_s: .inf}
  pitch_limit_deg: 15.0
  k_bank: 0.0272
pitch: {kp: 4.488230070353619, ki: 1.5484393742719984, kd: 0.6041284758144075, tau_d_s: 0.05,
  out_min: -1.0, out_max: 1.0, rate_max_per_s: .inf}
identified:
- airspeed_mps: 27.625
  altitude_m: 300.0
  airspeed_bw_hz: 0.1051
  heading_bw_hz: 0.2539
  altitude_bw_hz: 0.2071
  airspeed_model:
    num: [0.07652242749599088]
    den: [1.0, 0.20555184225461143, 0.17561951661070738]
    delay_s: 0.13650460642232468
  heading_model:
    num: [0.008719389022505401, 0.05925142254273311]
    den: [1.0, 0.29356988625441316, 0.14240166366944557]
    delay_s: 0.0
  altitude_model:
    num: [2.0286302013779847]
    den: [1.0, 2.5135988311443977, 2.10008306316113]
    delay_s: 0.2966332847676654
- airspeed_mps: 46.039
  altitude_m: 300.0
  airspeed_bw_hz: 0.1349
  heading_bw_hz: 0.2234
  altitude_bw_hz: 0.3759
  airspeed_model:
    num: [0.10398896460279039]
    den: [1.0, 0.18634081111718448, 0.3057003716774643]
    delay_s: 0.13168150309392102
  heading_model:
    num: [0.021499894891034807, 0.12644481983336883]
    den: [1.0, 0.39774033187067687, 0.19977243657146046]
    delay_s: 0.0
  altitude_model:
    num: [4.300084945249933]
    den: [1.0, 2.391629851742072, 4.148490972491223]
    delay_s: 0.2751022161122109
- airspeed_mps: 64.454
  altitude_m: 300.0
  airspeed_bw_hz: 0.0799
  heading_bw_hz: 0.1851
  altitude_bw_hz: 0.4978
  airspeed_model:
    num: [0.03820047181318264]
    den: [1.0, 0.19843711533906297, 0.18327344236318263]
    delay_s: 0.1159114124531551
  heading_model:
    num: [0.03578293126447403, 0.1843301443518331]
    den: [1.0, 0.4399230299282448, 0.2285333404597414]
    delay_s: 0.0
  altitude_model:
    num: [4.862255090976528]
    den: [1.0, 1.7441140556677281, 4.894377809438015]
    delay_s: 0.27670937093086834
tuned:
  phase_margin_deg: 45.0
  gain_margin_db: 6.0
  overshoot_pct: 10.0
  speeds_mps: [27.625, 46.039, 64.454]
  stall_mps: 21.25
  envelope_note: null
  loops:
    roll:
      limited_by: resonance 1.3 dB at 27.6 m/s
      points:
      - {airspeed_mps: 27.625, bandwidth_hz: 0.5461, crossover_hz: 0.2203, phase_margin_deg: 47.0,
        gain_margin_db: 23.3, overshoot_pct: 5.4, damping: 0.423}
      - {airspeed_mps: 46.039, bandwidth_hz: 0.2468, crossover_hz: 0.1997, phase_margin_deg: 47.3,
        gain_margin_db: 28.8, overshoot_pct: 1.9, damping: 0.479}
      - {airspeed_mps: 64.454, bandwidth_hz: 0.1851, crossover_hz: 0.1632, phase_margin_deg: 53.6,
        gain_margin_db: 32.0, overshoot_pct: 0.0, damping: 0.401}
      identified_bw_hz: []
      identified_overshoot_pct: []
    yaw:
      limited_by: 'chosen for the heading bandwidth it allows; stretched: no target
        binds within +15% gain (its score is flat there)'
      points:
      - {airspeed_mps: 27.625, bandwidth_hz: null, crossover_hz: 0.2148, phase_margin_deg: 78.6,
        gain_margin_db: 99.0, overshoot_pct: null, damping: 0.423}
      - {airspeed_mps: 46.039, bandwidth_hz: null, crossover_hz: 0.3147, phase_margin_deg: 147.5,
        gain_margin_db: 99.0, overshoot_pct: null, damping: 0.479}
      - {airspeed_mps: 64.454, bandwidth_hz: null, crossover_hz: 0.0, phase_margin_deg: 180.0,
        gain_margin_db: 99.0, overshoot_pct: null, damping: 0.401}
      identified_bw_hz: []
      identified_overshoot_pct: []
    heading:
      limited_by: gain margin 5.8 dB at 27.6 m/s, overshoot 11 % at 27.6 m/s
      points:
      - {airspeed_mps: 27.625, bandwidth_hz: 0.2382, crossover_hz: 0.0861, phase_margin_deg: 82.8,
        gain_margin_db: 7.0, overshoot_pct: 4.1, damping: 0.198}
      - {airspeed_mps: 46.039, bandwidth_hz: 0.1603, crossover_hz: 0.0647, phase_margin_deg: 73.5,
        gain_margin_db: 8.8, overshoot_pct: 0.0, damping: 0.382}
      - {airspeed_mps: 64.454, bandwidth_hz: 0.1146, crossover_hz: 0.06, phase_margin_deg: 66.4,
        gain_margin_db: 11.5, overshoot_pct: 0.5, damping: 0.4}
      identified_bw_hz: [0.2539, 0.2234, 0.1851]
      identified_overshoot_pct: [21.0, 7.9, 7.9]
    pitch:
      limited_by: elevator effort 0.5 (> 0.5) at 27.6 m/s, overshoot 10 % at 64.5
        m/s; with every loop closed it misses overshoot 11 % at 64.5 m/s, resonance
        1.2 dB at 64.5 m/s
      points:
      - {airspeed_mps: 27.625, bandwidth_hz: 1.4683, crossover_hz: 1.2233, phase_margin_deg: 46.5,
        gain_margin_db: 18.9, overshoot_pct: 6.1, damping: 0.2}
      - {airspeed_mps: 46.039, bandwidth_hz: 0.6968, crossover_hz: 0.824, phase_margin_deg: 67.1,
        gain_margin_db: 21.7, overshoot_pct: 8.3, damping: 0.382}
      - {airspeed_mps: 64.454, bandwidth_hz: 0.4329, crossover_hz: 0.5975, phase_margin_deg: 61.2,
        gain_margin_db: 19.6, overshoot_pct: 11.2, damping: 0.428}
      identified_bw_hz: []
      identified_overshoot_pct: []
    altitude:
      limited_by: overshoot 11 % at 64.5 m/s
      points:
      - {airspeed_mps: 27.625, bandwidth_hz: 0.1711, crossover_hz: 0.132, phase_margin_deg: 79.1,
        gain_margin_db: 18.7, overshoot_pct: 5.9, damping: 0.198}
      - {airspeed_mps: 46.039, bandwidth_hz: 0.3243, crossover_hz: 0.2337, phase_margin_deg: 62.1,
        gain_margin_db: 14.8, overshoot_pct: 5.0, damping: 0.382}
      - {airspeed_mps: 64.454, bandwidth_hz: 0.4185, crossover_hz: 0.3027, phase_margin_deg: 53.5,
        gain_margin_db: 14.3, overshoot_pct: 9.9, damping: 0.4}
      identified_bw_hz: [0.2071, 0.3759, 0.4978]
      identified_overshoot_pct: [6.2, 11.2, 21.4]
    airspeed:
      limited_by: 'targets the airframe does not allow: overshoot 16 % at 27.6 m/s,
        overshoot 14 % at 46 m/s, overshoot 19 % at 64.5 m/s'
      points:
      - {airspeed_mps: 27.625, bandwidth_hz: 0.0903, crossover_hz: 0.0557, phase_margin_deg: 57.9,
        gain_margin_db: 25.7, overshoot_pct: 15.6, damping: 0.198}
      - {airspeed_mps: 46.039, bandwidth_hz: 0.142, crossover_hz: 0.0875, phase_margin_deg: 52.3,
        gain_margin_db: 37.4, overshoot_pct: 13.6, damping: 0.382}
      - {airspeed_mps: 64.454, bandwidth_hz: 0.1821, crossover_hz: 0.1134, phase_margin_deg: 45.6,
        gain_margin_db: 33.9, overshoot_pct: 19.4, damping: 0.4}
      identified_bw_hz: [0.1051, 0.1349, 0.0799]
      identified_overshoot_pct: [20.8, 30.8, 0.0]
  seconds: 42.3
