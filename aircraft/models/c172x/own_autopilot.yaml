# The c172x flown by its OWN JSBSim autopilot (c172ap.xml, bundled with JSBSim): its heading
# hold and altitude hold fly the tracking law's heading and the altitude; Python closes only
# the airspeed loop (throttle), which the c172ap lacks. `autopilot: jsbsim` in a scenario.
# Its interface, read from c172ap.xml: the heading setpoint in degrees and the altitude
# setpoint in feet, each with a hold switch; its heading hold commands a bank equal to the
# heading error (rad per rad, clipped at +-30 deg, lagged: fcs/heading-roll-error-lag).
# The envelope is the c172x's (uavtrack-sim tune); the airspeed gains were chosen on JSBSim,
# by identification, with this autopilot's altitude hold closed (kp 0.1, ki/kp 0.02: B_v 0.21
# Hz, 6 % overshoot at 46 m/s; kp 0.1, ki/kp 0.1 overshot 21 %). `identified` is written by
# `python tools/identify_profile.py --aircraft c172x --autopilot jsbsim --speeds ...`.
# the airframe this profile was made for: a scenario flying it on another is refused
airframe: {name: c172x, xml_sha256: b736f4b7560d5aab4d2a69026798be1d369b2b2bb5ddcf627aebfd441ba71840}
kind: jsbsim
envelope: {v_min_mps: 27.63, v_max_mps: 64.45}
rate_hz: 20.0
guard: {stall_alpha_rad: 0.302}
airspeed: {kp: 0.1, ki: 0.002, out_min: 0.0, out_max: 1.0, rate_max_per_s: 4.0}
own:
  heading_setpoint: {property: ap/heading_setpoint, unit: deg}
  heading_hold: {property: ap/heading_hold, unit: bool}
  altitude_setpoint: {property: ap/altitude_setpoint, unit: ft}
  altitude_hold: {property: ap/altitude_hold, unit: bool}
  bank_command: {property: fcs/heading-roll-error-lag, unit: rad}
  bank_per_heading_error: 1.0
  bank_limit_deg: 30.0
identified:
- airspeed_mps: 27.63
  altitude_m: 300.0
  airspeed_bw_hz: 0.0251
  heading_bw_hz: 0.1092
  altitude_bw_hz: 0.0715
  airspeed_model:
    num: [0.049974217165722305]
    den: [1.0, 0.17795509687142436, 0.419271468469096]
    delay_s: 0.3197586051719652
  heading_model:
    num: [0.004943884137896236, 4.943884138440131e-05]
    den: [1.0, 1.5561128366791777, 10.872799042012302]
    delay_s: 0.0
  altitude_model:
    num: [1.1409642994444476e-09]
    den: [1.0, 0.0010000007501803365]
    delay_s: 0.0
- airspeed_mps: 46.04
  altitude_m: 300.0
  airspeed_bw_hz: 0.0717
  heading_bw_hz: 0.0582
  altitude_bw_hz: 0.0451
  airspeed_model:
    num: [0.025398112402858764]
    den: [1.0, 0.08670271931855389, 0.3621814650694622]
    delay_s: 0.21135807790390895
  heading_model:
    num: [0.00644553659479871, 0.023720581898531316]
    den: [1.0, 0.13836865464448297, 0.05284269617803003]
    delay_s: 0.0
  altitude_model:
    num: [0.018456953748617486]
    den: [1.0, 0.03146767916417158, 0.006173034812726934]
    delay_s: 0.0
- airspeed_mps: 64.45
  altitude_m: 300.0
  airspeed_bw_hz: 0.0785
  heading_bw_hz: 0.0492
  altitude_bw_hz: 0.0242
  airspeed_model:
    num: [0.04555992492782368]
    den: [1.0, 0.3391775308257975, 0.41352449503237715]
    delay_s: 0.18850605360155367
  heading_model:
    num: [0.006984170854261883, 0.03733761403595399]
    den: [1.0, 0.23604092621657982, 0.05063360140587077]
    delay_s: 0.0
  altitude_model:
    num: [0.006733487012368367]
    den: [1.0, 0.011669486505046808, 0.013617691529146951]
    delay_s: 0.356603457386018
