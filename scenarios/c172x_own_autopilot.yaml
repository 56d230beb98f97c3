# The paper's point: the law needs only an autopilot's airspeed and heading inputs. Here the
# heading and altitude holds are the c172x's own JSBSim autopilot (c172ap.xml), which nobody
# here wrote; Python supplies the airspeed loop it lacks. The turn-rate feedforward reaches it
# as a heading lead (its heading hold commands a bank equal to the heading error). Its
# identified bandwidths (aircraft/models/c172x/own_autopilot.yaml) design the gains. At
# 52 m/s (JSBSim's own trim speed for the c172x) rather than c172x_circle's 46:
# its altitude hold limit-cycles on the elevator's free play and trades height for speed,
# less so faster (rms 7.6 m at 46 m/s, 6.2 m at 52).
name: c172x_own_autopilot
description: "The law on the c172x's OWN JSBSim autopilot (c172ap.xml: heading and altitude holds; Python flies only the throttle), gains from its identified bandwidths"
aircraft: c172x
autopilot: jsbsim            # the c172x's own JSBSim autopilot (c172ap.xml) holds heading and altitude
duration_s: 500
seed: 1
altitude_m: 300
initial:
  tracking_error: {x_e_m: 20.0, y_e_m: 20.0, psi_e_rad: 0.1}
trajectory:
  method: rk4
  fs_hz: 5
  segments:
    - {duration_s: 500, v_r_mps: 52.0, omega_r_radps: 0.0505}
tracker:
  gains: auto
  fc_hz: 5
  turn_rate_feedforward: true
navigation: {gps: {sigma_x_m: 3.0, sigma_y_m: 3.0}, heading: {sigma_rad: 0.1}}
t_settle_s: 100
