# Autopilot profile of aerosonde_elevon, written by `uavtrack-sim tune` at 300 m (16 s).
# Envelope 21.13-38.37 m/s: 1.3 x the lowest trim speed to the fastest at <= 90 % throttle. Gains designed on the sampled linear
# models at the `tuned.speeds_mps` (phase margin >= 45 deg, gain margin >= 6 dB, overshoot <= 10 %), scheduled with airspeed
# about `schedule_mps`; `identified`: the bandwidths on JSBSim at the same airspeeds. `tuned.loops.*.limited_by` says what stops each loop.
# the airframe this profile was made for: a scenario flying it on another is refused
airframe: {name: aerosonde_elevon, xml_sha256: 16a50469f30a67c41269395a758843ba9304d4776cf546083e568480bf1f520a}
envelope: {v_min_mps: 21.13, v_max_mps: 38.37}
guard: {min_height_agl_m: 2.0, max_bank_deg: 80.0, max_pitch_deg: 60.0, stall_alpha_rad: 0.2251,
  stall_hold_s: 2.0}
rate_hz: 20.0
trim: {alpha_min_rad: -0.2, alpha_max_rad: 0.45, alpha_guess_rad: 0.05, throttle_guess: 0.6,
  elevator_guess: -0.1, settle_min_s: 0.6, settle_max_s: 20.0, preload_s: null}
kind: python
schedule_mps: 29.752
signs: {elevator: 1, aileron: 1, rudder: 1}
actuators: {throttle_tau_s: 0.0224, elevator_tau_s: 0.0544, aileron_tau_s: 0.0544,
  rudder_tau_s: 0.0499}
airspeed: {kp: 0.22958078242937568, ki: 0.16061528933954725, kd: 0.0, tau_d_s: 0.05,
  out_min: 0.0, out_max: 1.0, rate_max_per_s: 4.0}
heading: {kp: 0.8254041852680184, ki: 0.08254041852680184, bank_limit_deg: 30.0}
roll: {kp: 2.2637390492987746, ki: 0.0, kd: 0.08394337951666303, tau_d_s: 0.05, out_min: -1.0,
  out_max: 1.0, rate_max_per_s: .inf}
yaw: null
altitude:
  pid: {kp: 0.05538135550084458, ki: 0.002905870107133471, kd: 0.02869005799170186,
    tau_d_s: 0.05, out_min: -.inf, out_max: .inf, rate_max_per_s: .inf}
  pitch_limit_deg: 15.0
  k_bank: 0.0578
pitch: {kp: 2.2637390492987746, ki: 0.8981384678092886, kd: 0.09653488644416247, tau_d_s: 0.05,
  out_min: -1.0, out_max: 1.0, rate_max_per_s: .inf}
identified:
- airspeed_mps: 21.132
  altitude_m: 300.0
  airspeed_bw_hz: 0.4799
  heading_bw_hz: 0.038
  altitude_bw_hz: 0.1894
  airspeed_model:
    num: [2.421959900565265, 0.9816471024056623]
    den: [1.0, 2.4610843057931344, 1.0119178056549174]
    delay_s: 0.049744380287817726
  heading_model:
    num: [1.0142157916136185, 0.9445991574902984]
    den: [1.0, 3.276661428083803, 0.6522284700377592]
    delay_s: 0.5615473733908707
  altitude_model:
    num: [0.43992777448315135, 1.671958699059681]
    den: [1.0, 1.997883339603388, 1.622363809930754]
    delay_s: 0.28925221165287596
- airspeed_mps: 29.752
  altitude_m: 300.0
  airspeed_bw_hz: 0.6541
  heading_bw_hz: 0.0377
  altitude_bw_hz: 0.2565
  airspeed_model:
    num: [3.478151461821628, 2.2104158322840006]
    den: [1.0, 3.709101037116762, 2.2309475676112807]
    delay_s: 0.05003845375886215
  heading_model:
    num: [1.703521394796466, 2.743886801209044]
    den: [1.0, 7.878485639130095, 1.8132981300018984]
    delay_s: 0.5736076696341555
  altitude_model:
    num: [0.3047156303307639, 2.63275511738855]
    den: [1.0, 2.2874121067886803, 2.554038240864037]
    delay_s: 0.23353400525325588
- airspeed_mps: 38.372
  altitude_m: 300.0
  airspeed_bw_hz: 0.6434
  heading_bw_hz: 0.039
  altitude_bw_hz: 0.3057
  airspeed_model:
    num: [64.52474747209882]
    den: [1.0, 19.29248300022603, 66.24423098404263]
    delay_s: 0.0
  heading_model:
    num: [1.5134630008280614, 3.4528558386899006]
    den: [1.0, 9.011234723495944, 2.2556208678326137]
    delay_s: 0.5587671967538688
  altitude_model:
    num: [0.17969979861360716, 2.9956195563836143]
    den: [1.0, 2.155799590220021, 2.9308706199066252]
    delay_s: 0.1891692627572633
tuned:
  phase_margin_deg: 45.0
  gain_margin_db: 6.0
  overshoot_pct: 10.0
  speeds_mps: [21.132, 29.752, 38.372]
  stall_mps: 16.256
  envelope_note: null
  loops:
    roll:
      limited_by: phase margin 45 deg at 21.1 m/s, resonance 1.8 dB at 21.1 m/s
      points:
      - {airspeed_mps: 21.132, bandwidth_hz: 2.2954, crossover_hz: 1.4912, phase_margin_deg: 54.3,
        gain_margin_db: 12.5, overshoot_pct: 6.2, damping: 0.333}
      - {airspeed_mps: 29.752, bandwidth_hz: 1.7928, crossover_hz: 1.273, phase_margin_deg: 57.8,
        gain_margin_db: 16.5, overshoot_pct: 6.2, damping: 0.503}
      - {airspeed_mps: 38.372, bandwidth_hz: 0.6094, crossover_hz: 0.4715, phase_margin_deg: 62.7,
        gain_margin_db: 19.5, overshoot_pct: 1.9, damping: 0.353}
      identified_bw_hz: []
      identified_overshoot_pct: []
    heading:
      limited_by: gain margin 5.6 dB at 21.1 m/s
      points:
      - {airspeed_mps: 21.132, bandwidth_hz: 0.0455, crossover_hz: 0.0426, phase_margin_deg: 86.6,
        gain_margin_db: 6.7, overshoot_pct: 0.0, damping: 0.175}
      - {airspeed_mps: 29.752, bandwidth_hz: 0.0483, crossover_hz: 0.0422, phase_margin_deg: 83.5,
        gain_margin_db: 9.2, overshoot_pct: 0.0, damping: 0.323}
      - {airspeed_mps: 38.372, bandwidth_hz: 0.0513, crossover_hz: 0.0421, phase_margin_deg: 80.9,
        gain_margin_db: 11.3, overshoot_pct: 0.0, damping: 0.518}
      identified_bw_hz: [0.038, 0.0377, 0.039]
      identified_overshoot_pct: [17.8, 18.7, 19.4]
    pitch:
      limited_by: resonance 2.2 dB at 21.1 m/s, overshoot 10 % at 38.4 m/s; with every
        loop closed it misses overshoot 12 % at 29.8 m/s, resonance 1.2 dB at 29.8
        m/s, overshoot 15 % at 38.4 m/s, resonance 1.4 dB at 38.4 m/s
      points:
      - {airspeed_mps: 21.132, bandwidth_hz: 1.9551, crossover_hz: 0.9575, phase_margin_deg: 71.2,
        gain_margin_db: 8.4, overshoot_pct: 8.7, damping: 0.176}
      - {airspeed_mps: 29.752, bandwidth_hz: 0.3018, crossover_hz: 0.4828, phase_margin_deg: 64.0,
        gain_margin_db: 12.7, overshoot_pct: 12.2, damping: 0.324}
      - {airspeed_mps: 38.372, bandwidth_hz: 0.2503, crossover_hz: 0.425, phase_margin_deg: 54.6,
        gain_margin_db: 16.2, overshoot_pct: 15.1, damping: 0.517}
      identified_bw_hz: []
      identified_overshoot_pct: []
    altitude:
      limited_by: no target binds within +15% gain (its score is flat there)
      points:
      - {airspeed_mps: 21.132, bandwidth_hz: 0.1961, crossover_hz: 0.1852, phase_margin_deg: 72.3,
        gain_margin_db: 12.8, overshoot_pct: 6.3, damping: 0.175}
      - {airspeed_mps: 29.752, bandwidth_hz: 0.2651, crossover_hz: 0.2476, phase_margin_deg: 63.2,
        gain_margin_db: 15.2, overshoot_pct: 6.8, damping: 0.323}
      - {airspeed_mps: 38.372, bandwidth_hz: 0.3112, crossover_hz: 0.2797, phase_margin_deg: 55.7,
        gain_margin_db: 17.0, overshoot_pct: 9.9, damping: 0.518}
      identified_bw_hz: [0.1894, 0.2565, 0.3057]
      identified_overshoot_pct: [2.9, 5.3, 8.8]
    airspeed:
      limited_by: throttle effort 0.26 (> 0.25) at 21.1 m/s, throttle effort 0.26
        (> 0.25) at 29.8 m/s, throttle effort 0.26 (> 0.25) at 38.4 m/s
      points:
      - {airspeed_mps: 21.132, bandwidth_hz: 0.4934, crossover_hz: 0.3885, phase_margin_deg: 76.5,
        gain_margin_db: 28.2, overshoot_pct: 8.6, damping: 0.175}
      - {airspeed_mps: 29.752, bandwidth_hz: 0.6701, crossover_hz: 0.5167, phase_margin_deg: 75.8,
        gain_margin_db: 25.6, overshoot_pct: 5.8, damping: 0.323}
      - {airspeed_mps: 38.372, bandwidth_hz: 0.8593, crossover_hz: 0.6453, phase_margin_deg: 75.3,
        gain_margin_db: 23.6, overshoot_pct: 3.7, damping: 0.518}
      identified_bw_hz: [0.4799, 0.6541, 0.6434]
      identified_overshoot_pct: [5.8, 3.4, 0.0]
  seconds: 16.3
