# What each key MEANS, for the generated reference pages (docs/_ext/keyref.py). The type, the
# default, the range and the unit are read from the pydantic models; a pydantic
# Field(description=...) wins over the text here, and a key neither has falls back to its
# source comment. tests/unit/test_docs_reference.py fails on a key with no meaning and on an
# entry here that names no key.
scenario:
  name: "label; titles figures and tables"
  description: "free text about the scenario"
  aircraft: >-
    our airframe, a bundled JSBSim aircraft name, an `.xml` path, or `kinematic`; the file's
    own `<output>` and `<input>` directives are removed before JSBSim loads it (the testbench
    writes no file and opens no socket but its own)
  profile: >-
    autopilot profile (gains, limits, envelope, the airframe's conventions and trim data,
    identified bandwidths at one or more airspeeds); default the airframe's `autopilot.yaml`
    (`own_autopilot.yaml` with `autopilot: jsbsim`); for an `.xml` path, the file beside it
  autopilot: >-
    who flies the inner loops of a JSBSim airframe: `python` (the profile's PID loops) or
    `jsbsim` (the airframe's own JSBSim autopilot, its heading and altitude holds, Python
    closing only the airspeed loop; needs a `kind: jsbsim` profile: the c172x ships one).
    Refused on the kinematic aircraft
  profile_check: >-
    refuse a profile made for another airframe (its record: name and XML hash); false flies it
    anyway, with a warning
  vehicles: >-
    a fleet: one entry per vehicle, flown in one process on one tick clock; each key not given
    is the top level's (a vehicle's `initial` and `trajectory` are whole sections)
  vehicles[].id: "the vehicle's name: its topics are `/<id>/...` and its rows are named by it"
  vehicles[].events: >-
    this vehicle's own timed events (an actuator, engine, GPS or airspeed fault), flown after
    the top level's, which act on every vehicle; wind, gust and link events are the fleet's and
    are given at the top level only (the faults guide)
  coordination.kind: >-
    `none`: every vehicle flies its reference on t; `virtual_time`: each on its own virtual
    time gamma_i, a consensus over the network (the fleets guide)
  coordination.graph: "who hears whom: `complete`, `ring`, `line`, or a list of undirected edges `[a, b]`"
  coordination.delay_s: "how long a message travels (stamped when sent, used when it arrives)"
  kinematic: "inner loops of the kinematic aircraft, eqs. (3)-(4)"
  kinematic.airspeed_bw_hz: "bandwidth of the kinematic aircraft's airspeed loop"
  kinematic.heading_bw_hz: "bandwidth of the kinematic aircraft's heading loop"
  kinematic.order: "order of the inner loops (1 or 2)"
  kinematic.zeta: "damping ratio of a second-order inner loop"
  kinematic.delay_s: "a dead time of the inner loops"
  origin: "geodetic position of x = y = 0 (JSBSim aircraft only)"
  origin.lat_deg: "latitude of the origin"
  origin.lon_deg: "longitude of the origin"
  sim_hz: "base rate: JSBSim and the autopilots step at it"
  duration_s: "flight time"
  seed: >-
    root seed; split per noise source with `SeedSequence.spawn` (GPS, heading, JSBSim, GPS
    velocity, airspeed, IMU)
  altitude_m: "altitude held by the altitude autopilot (and the trim altitude)"
  initial: "the initial condition; exactly one of `tracking_error` and `pose`"
  initial.tracking_error: "the paper's initial condition: error to the reference start, eq. (8)"
  initial.tracking_error.x_e_m: "along-track error to the reference start, eq. (8)"
  initial.tracking_error.y_e_m: "cross-track error to the reference start, eq. (8)"
  initial.tracking_error.psi_e_rad: "heading error psi_r - psi at the start, eq. (8)"
  initial.pose: "or an absolute start pose (exactly one of the two)"
  initial.pose.x_m: "start position north of the origin"
  initial.pose.y_m: "start position east of the origin"
  initial.pose.psi_deg: "start heading, clockwise from north"
  initial.airspeed_mps: "trim airspeed; default V_r at t = 0"
  trajectory: "the reference, generated at f_s by eq. (29) from eqs. (5)-(7)"
  trajectory.method: "`euler`, `heun` or `rk4`, eq. (29)"
  trajectory.fs_hz: "generator rate f_s, a natural multiple of `tracker.fc_hz`"
  trajectory.start: "reference start pose"
  trajectory.start.x_m: "reference start, north"
  trajectory.start.y_m: "reference start, east"
  trajectory.start.psi_deg: "reference start heading, clockwise from north"
  trajectory.segments: >-
    pieces of V_r(t), omega_r(t), constant or ramping linearly; the last values are held
    after the end
  trajectory.segments[].duration_s: "the segment's length in time"
  trajectory.segments[].v_r_mps: "reference speed V_r at the segment's start"
  trajectory.segments[].omega_r_radps: "reference turn rate omega_r at the segment's start (positive turns right)"
  trajectory.segments[].v_r_end_mps: "V_r at the segment's end (a linear ramp); default constant"
  trajectory.segments[].omega_r_end_radps: "omega_r at the segment's end (a linear ramp); default constant"
  trajectory.path[].line: "a straight piece, in the heading the last piece ended with"
  trajectory.path[].line.length_m: "the line's length"
  trajectory.path[].arc.radius_m: "the arc's radius"
  trajectory.path[].arc.angle_deg: "the angle the arc turns through; positive turns right (clockwise seen from above), as omega_r > 0"
  trajectory.waypoints: "the path as points joined by lines and tangent arcs (fillets); the start pose is the first point, heading to the second"
  trajectory.waypoints.points: "the points `[x_m, y_m]` (north, east) in the order flown"
  trajectory.waypoints.fillet_radius_m: "radius of the tangent arc at each inner waypoint; one that does not fit between its legs is refused naming the waypoint"
  trajectory.speed.v_r_mps: "a constant reference speed V_r along the path"
  trajectory.speed.arrive_at_s: "the time the path's end is reached: the constant V_r that does so (refused when outside the envelope)"
  trajectory.speed.profile: "a speed schedule along the path, linear in the arc length s between its points"
  trajectory.speed.profile[].s_m: "arc length along the path where this speed holds"
  trajectory.speed.profile[].v_r_mps: "the reference speed V_r at that arc length"
  tracker: "the outer loop: the law, its gains and rate, the envelope"
  tracker.law: >-
    the tracking law, by its registry name, or `{kind: NAME, ...its own keys}` (the law
    tables below; how to add one: the how-to pages). `l1`, `npfg` and `kanayama` command
    bank, so they fly JSBSim aircraft only (the kinematic aircraft refuses them at load)
  tracker.law.kind: "the law's registry name"
  tracker.wind_estimate: >-
    the wind a ground-referenced law is given: a first-order low-pass (time constant `tau_s`,
    whatever f_c) of GPS ground velocity minus the measured airspeed along the measured
    heading, or `truth` (the scenario's steady wind). The paper's law does not use it. With
    `navigation.estimator: ekf` the wind is the filter's (a `tau_s` is refused there; `truth`
    still replaces it)
  tracker.wind_estimate.tau_s: "time constant of the wind estimate's low-pass"
  tracker.gains: >-
    `auto` (designed from the bandwidths, eqs. 26-28: the lowest identified over the
    reference's V_r range) or `{k_x, k_y}`
  tracker.gains.k_x: "the along-track gain k_x of eq. (22), 1/s"
  tracker.gains.k_y: "the cross-track gain k_y of eq. (23), 1/m"
  tracker.fc_hz: "control rate f_c"
  tracker.envelope: >-
    airspeed envelope applied to V_c; default the profile's (20, 35); a reference V_r outside
    it is a design violation (reported, flown, V_c clipped). An initial airspeed that does not
    trim still fails at load (exit 2)
  tracker.envelope.v_min_mps: "lowest airspeed command"
  tracker.envelope.v_max_mps: "highest airspeed command"
  tracker.turn_rate_feedforward: >-
    feed the reference's turn to the heading autopilot (bank = atan(V psi' / g) there):
    `low2010` sends psi' = omega_r, `low2010_wind` the heading rate of a ground track turning
    at omega_r in the estimated wind, omega_r (v_a . v_g) / V_a^2; false is the paper's
    interface
  tracker.design_fraction: "`gains: auto` takes this fraction of each bound"
  navigation: "sensors, their error models and the estimator the law sees through"
  navigation.gps: "a fix's error model, its rate and its age"
  navigation.gps.model: >-
    the error of a fix: `white` (independent each fix: the paper's) or `gauss_markov` (a
    first-order Gauss-Markov wander, the navigation theory page)
  navigation.gps.sigma_x_m: >-
    north: `white`: each fix's standard deviation (the paper: 3 m); `gauss_markov`: the
    stationary one (Beard and McLain: 4.93 m)
  navigation.gps.sigma_y_m: "east, as `sigma_x_m`"
  navigation.gps.tau_s: "`gauss_markov` only: the correlation time (Beard and McLain)"
  navigation.gps.sigma_white_m: "`gauss_markov` only: white noise added to each fix on top of the wander"
  navigation.gps.rate_hz: >-
    fix rate; default every control sample; sim_hz / rate_hz an integer, fixes on the
    aircraft's steps (JSBSim: 20 Hz), the first at t = 0
  navigation.gps.latency_s: >-
    a fix taken at t describes the aircraft at t - latency_s (a whole number of aircraft
    steps); before t = 0 the aircraft was at its initial state
  navigation.gps.bias_x_m: "constant fix bias, north (not estimated by the EKF)"
  navigation.gps.bias_y_m: "constant fix bias, east (not estimated by the EKF)"
  navigation.gps.sigma_v_mps: "ground velocity noise, north and east, white, from the same fix (and the same latency)"
  navigation.heading: "the magnetometer-like heading sample at every control sample"
  navigation.heading.sigma_rad: "its white noise (the paper: 0.1 rad)"
  navigation.heading.bias_rad: "its constant bias"
  navigation.airspeed: "the airspeed sensor"
  navigation.airspeed.sigma_mps: "airspeed sensor noise, white (each control sample; with `ekf`, each aircraft step)"
  navigation.imu: "`ekf` only: the IMU's noise; defaults the ADIS16448 MEMS IMU (the navigation theory page)"
  navigation.imu.gyro_noise_radps_per_sqrt_hz: "the gyros' white noise density, each axis"
  navigation.imu.gyro_bias_walk_radps_per_sqrt_s: "the gyros' bias random walk, each axis"
  navigation.imu.gyro_turn_on_bias_radps: "the gyros' turn-on bias sigma, each axis"
  navigation.imu.accel_noise_mps2_per_sqrt_hz: "the accelerometers' white noise density, each axis"
  navigation.imu.accel_bias_walk_mps2_per_sqrt_s: "the accelerometers' bias random walk, each axis"
  navigation.imu.accel_turn_on_bias_mps2: "the accelerometers' turn-on bias sigma, each axis"
  navigation.estimator: >-
    what the law sees: `none` (the raw measurement: a pose at each fix, the law runs when one
    arrives and holds its command between; the paper's setup when the fix comes every control
    sample), `hold` (the last fix at every control sample with a fresh heading) or `ekf` (see
    Navigation)
  navigation.ekf: "`ekf` only: what the filter assumes beyond the sensors' own noise"
  navigation.ekf.wind_walk_mps_per_sqrt_s: "the filter's random walk of the wind (gusts, drift)"
  navigation.ekf.wind_prior_mps: "the filter's wind sigma at t = 0"
  wind: >-
    steady wind, the direction the air moves toward (NED), acting from t = 0: the trim is
    air-relative and the aircraft starts in the moving air (ground velocity = air velocity +
    wind, no transient). Kinematic aircraft: x' = V cos psi + W_n, y' = V sin psi + W_e
  wind.north_mps: "steady wind toward the north"
  wind.east_mps: "steady wind toward the east"
  wind.down_mps: >-
    steady wind downward; trimmed as a climb through the air, asin(W_down / V), so the start
    is level over the ground (refused on the kinematic aircraft: it holds its altitude exactly)
  turbulence: >-
    JSBSim's Milspec Dryden turbulence (MIL-F-8785C), JSBSim aircraft only. The intensity
    depends on the altitude: at or below 1000 ft (304.8 m) MSL sigma_w = 0.1
    `wind_at_20ft_mps` and the severity only switches it on; from 2000 ft (609.6 m) the
    severity alone sets it; blended between
  turbulence.severity: "0 is off, 1-7 the probability-of-exceedance curve (3 light, 4 moderate, 6 severe)"
  turbulence.gust.start_s: "when the discrete 1 - cos gust (MIL-F-8785C) starts, on the tick clock"
  turbulence.gust.hold_s: "how long the gust holds its peak"
  turbulence.gust.decay_s: "how long the gust takes to fall back (1 - cos)"
  turbulence.gust.north_mps: "peak gust velocity toward north, added to the steady wind"
  turbulence.gust.east_mps: "peak gust velocity toward east, added to the steady wind"
  turbulence.gust.down_mps: "peak gust velocity downward, added to the steady wind"
  turbulence.wind_at_20ft_mps: "the wind at 20 ft that sets the intensity at low altitude; > 0 when severity > 0"
  t_settle_s: "metrics are taken over t >= t_settle_s; must be below `duration_s` (checked at load)"
  metrics: "how a run is judged (see the verdict)"
  metrics.converge_radius_m: "the run has converged when its true position error stays below this"
  metrics.lost_radius_m: >-
    the track is lost when the error exceeds this after having been inside it; above
    `converge_radius_m`
  log: "the rates of the log's topics"
  log.state_hz: >-
    rate of `/aircraft/state`; default the aircraft's step rate: JSBSim the autopilot's rate
    (20 Hz, where the state is sampled), kinematic `sim_hz`
  log.pose_hz: "rate of `/aircraft/pose` and the aircraft `/tf`"
  montecarlo: "dispersions for `uavtrack-sim batch` and `compare` (ignored by `run`), see the batch tutorial"
  montecarlo.runs: "default number of runs"
  montecarlo.initial_error: "the initial tracking error (needs `initial.tracking_error`)"
  montecarlo.initial_error.x_e_m: "initial along-track error"
  montecarlo.initial_error.y_e_m: "initial cross-track error"
  montecarlo.initial_error.psi_e_rad: "initial heading error"
  montecarlo.wind: "steady wind of a dispersed speed, FROM a dispersed direction"
  montecarlo.wind.speed_mps: "steady wind speed"
  montecarlo.wind.from_deg: "the direction the wind blows FROM (deg clockwise from north)"
  montecarlo.turbulence_severity: >-
    Dryden severity (rounded to 0-7; `turbulence.wind_at_20ft_mps` 5 m/s unless the scenario
    sets it). Below 1000 ft MSL it only switches turbulence on and off
  montecarlo.mass_scale: "our airframe's mass (a scaled copy of the XML per run)"
  montecarlo.inertia_scale: "our airframe's inertia tensor (a scaled copy of the XML per run)"
  montecarlo.pid_gain_scale: "every kp, ki, kd of the autopilot profile (JSBSim aircraft)"
  montecarlo.inner_bw_scale: "both inner-loop bandwidths of the kinematic aircraft"
  montecarlo.gains: "a sweep: run i flies grid point i mod (len k_x * len k_y)"
  montecarlo.gains.k_x: "the k_x values of the sweep, 1/s"
  montecarlo.gains.k_y: "the k_y values of the sweep, 1/m"
  montecarlo.law: >-
    the tracking law by registry name, `{dist: choice, values: [low2010, low2010_wind]}`
    (drawn per run) or `{dist: grid, values: [...]}` (swept, first among the grids); an
    unknown name is refused before any run. The run's `params` hold the name
  montecarlo.law.dist: "`choice` (drawn per run) or `grid` (swept)"
  montecarlo.law.values: "the laws' registry names"
distributions:
  dist: "the distribution: `fixed`, `normal`, `uniform`, `choice` or `grid`"
  value: "`fixed`: the value every run takes"
  mean: "`normal`: its mean"
  std: "`normal`: its standard deviation"
  low: "`uniform`: the lower bound"
  high: "`uniform`: the upper bound"
  values: >-
    `choice`: the values drawn from, each equally likely; `grid`: a sweep, nothing drawn: run
    i flies one cell of the product of every grid of the section, cell i mod the number of
    cells, the grids in the table's order with the first varying slowest
laws:
  l1.period_s: "the L1 period P; default 2 pi / omega_lat from the design (14.7 s for the Aerosonde)"
  l1.damping: "zeta; 1/sqrt(2) is Park's 2 V^2 sin(eta) / L1"
  l1.speed_loop: "the along-track speed loop; false: V_c = V_r (pure path following)"
  l1.k_s_per_s: "the speed loop's gain k_s; default the design's k_x, eq. (26)"
  l1.window_s: "the path search window around the reference's own time"
  npfg.period_s: "the NPFG period P; default 14.7 s, at least PX4's 1.5 x max(pi tau / zeta, 4 pi tau zeta)"
  npfg.damping: "zeta (0.7071, PX4's)"
  npfg.roll_time_constant_s: "the roll loop's time constant tau; default 1 / B_psi (0.234 s); 0 sets no lower bound on the period"
  npfg.speed_loop: "the along-track speed loop; false: V_c = V_r (pure path following)"
  npfg.k_s_per_s: "the speed loop's gain k_s; default the design's k_x, eq. (26)"
  npfg.window_s: "the path search window around the reference's own time"
  vector_field.chi_inf_rad: "the approach angle far from the path chi_inf (pi/2)"
  vector_field.k_path_per_m: "the field's gain k; default (pi/2) k_y / chi_inf: the bandwidth V chi_inf (2/pi) k = omega_lat"
  vector_field.turn_rate_feedforward: "the heading rate of the path's turn to the heading autopilot; default the scenario's `tracker.turn_rate_feedforward`"
  vector_field.speed_loop: "the along-track speed loop; false: V_c = V_r (pure path following)"
  vector_field.k_s_per_s: "the speed loop's gain k_s; default the design's k_x, eq. (26)"
  vector_field.window_s: "the path search window around the reference's own time"
  kanayama.k_x_per_s: "k_x; default the design's k_x"
  kanayama.k_y_per_m2: "k_y; default the design's k_y^2: omega_n = V_r sqrt(k_y) = omega_lat"
  kanayama.k_psi_per_m: "k_psi; default 2 zeta sqrt(k_y): Kanayama's critical damping"
  kanayama.zeta: "the damping of the defaults (Kanayama's critical damping is 1)"
profile:
  # a key of a section that appears in several places is given once, as Model.key
  PIDSpec.kp: "proportional gain"
  PIDSpec.ki: "integral gain, per s (anti-windup by clamping)"
  PIDSpec.kd: "derivative gain, s"
  PIDSpec.tau_d_s: "time constant of the derivative's low-pass filter"
  PIDSpec.out_min: "lower output limit (`.inf` spelled `-.inf`: none)"
  PIDSpec.out_max: "upper output limit (`.inf`: none)"
  PIDSpec.rate_max_per_s: "largest change of the output per second (`.inf`: none)"
  EnvelopeSpec.v_min_mps: "lowest airspeed the tracker may command"
  EnvelopeSpec.v_max_mps: "highest airspeed the tracker may command"
  FittedModel.num: "numerator coefficients in s, descending powers"
  FittedModel.den: "denominator coefficients in s, descending powers"
  FittedModel.delay_s: "the fitted model's pure delay"
  APProperty.property: "the JSBSim property name"
  APProperty.unit: "its unit in JSBSim (the adapter converts)"
  LoopPoint.airspeed_mps: "the airspeed of this design point"
  LoopPoint.phase_margin_deg: "the loop's phase margin there"
  LoopPoint.gain_margin_db: "the loop's gain margin there"
  LoopPoint.overshoot_pct: "its step's overshoot on the linear model"
  airframe.name: "the airframe this profile was made for (a scenario flying it on another is refused unless `profile_check: false`)"
  airframe.xml_sha256: "SHA-256 of that airframe's XML when the profile was made"
  kind: "which autopilot flies the airframe: `python` (the profile's PID loops) or `jsbsim` (its own JSBSim autopilot)"
  envelope: "the airspeed envelope: the tracker's V_c is clipped to it"
  guard.max_bank_deg: "a bank beyond this declares the flight diverged"
  guard.max_pitch_deg: "a pitch beyond this declares the flight diverged"
  rate_hz: "the autopilot's own rate; sim_hz / rate_hz an integer (period_s = 1 / rate_hz)"
  trim.alpha_min_rad: "the trim's lower bound on the angle of attack"
  trim.alpha_max_rad: "the trim's upper bound on the angle of attack"
  trim.alpha_guess_rad: "the trim's first guess of the angle of attack"
  trim.throttle_guess: "the trim's first guess of the throttle"
  trim.elevator_guess: "the trim's first guess of the elevator"
  trim.settle_min_s: "the frozen evaluation lets the engines settle at least this long"
  trim.settle_max_s: "and at most this long"
  trim.preload_s: "how long the trim first holds the surfaces at their lower limits, so free play is taken up from below; none: a fixed preload where an actuator has free play (hysteresis), else 0"
  identified: "the identified bandwidths: one point, or one per airspeed (`tune` identifies at three or more; linear between them)"
  identified[].airspeed_mps: "the trim airspeed of the point"
  identified[].altitude_m: "the trim altitude of the point"
  identified[].airspeed_bw_hz: "B_v, the airspeed loop's -3 dB bandwidth (eqs. 26-28)"
  identified[].heading_bw_hz: "B_psi, the heading loop's -3 dB bandwidth (eqs. 26-28)"
  identified[].airspeed_model: "the fitted low-order model of the airspeed loop"
  identified[].heading_model: "the fitted low-order model of the heading loop"
  identified[].altitude_model: "the fitted low-order model of the altitude loop"
  tuned.phase_margin_deg: "the phase margin target"
  tuned.gain_margin_db: "the gain margin target"
  tuned.overshoot_pct: "the overshoot target"
  tuned.speeds_mps: "the airspeeds the gains were designed at"
  tuned.stall_mps: "the lowest airspeed that trims"
  tuned.loops: "each loop's report, by loop name"
  tuned.loops.<name>.missed: "the design targets this loop missed (empty: all met)"
  tuned.loops.<name>.limited_by: "what stopped its bandwidth from going higher"
  tuned.loops.<name>.points: "the designed loop at each airspeed"
  signs.elevator: "+1: a positive elevator command pitches the nose down, as the loops assume; -1 reversed"
  signs.aileron: "+1: a positive aileron command rolls right, as the loops assume; -1 reversed"
  signs.rudder: "+1: a positive rudder command yaws left, as the loops assume; -1 reversed"
  actuators.throttle_tau_s: "lag from the throttle command to thrust (engine and propeller)"
  actuators.elevator_tau_s: "the elevator servo's lag"
  actuators.aileron_tau_s: "the aileron servo's lag"
  actuators.rudder_tau_s: "the rudder servo's lag"
  airspeed: "airspeed -> throttle (PI with trim feedforward)"
  heading.ki: "integral gain of the heading loop (optional)"
  heading.bank_limit_deg: "the largest bank the heading loop commands"
  roll: "bank -> aileron (P with roll-rate damping)"
  yaw.k_beta: "rudder per rad of sideslip (coordination)"
  yaw.k_r: "rudder per rad/s of washed-out yaw rate about the turn's rate (yaw damping)"
  yaw.washout_tau_s: "the washout's time constant"
  yaw.k_turn: "rudder per rad/s of the turn's yaw rate, fed forward (from a trimmed turn)"
  altitude.pid: "altitude -> pitch PID (derivative on climb rate; its output limit is the pitch limit)"
  altitude.pitch_limit_deg: "the largest pitch command"
  altitude.k_bank: "bank compensation: adds k_bank (1/cos(phi) - 1) to the pitch command"
  pitch: "pitch -> elevator (PI with pitch-rate damping)"
  own: "the airframe's own autopilot: its setpoint and hold properties and two numbers from its XML"
  own.heading_setpoint: "the property of its heading setpoint"
  own.heading_hold: "the switch of its heading hold"
  own.altitude_setpoint: "the property of its altitude setpoint"
  own.altitude_hold: "the switch of its altitude hold"
metrics:
  # summary.json "metrics": over t >= t_settle_s from the true errors, unless said otherwise
  t_settle_s: "the metrics are taken over t >= t_settle_s"
  rms_pos_err_m: "rms of the true position error to the reference point (eq. 8)"
  rms_path_err_m: "rms distance to the reference path whatever the timing: to its exact lines and arcs, the search kept near the scheduled point (`tracker/sim/path_error.py`)"
  max_path_err_m: "largest distance to the reference path"
  rms_along_err_m: "rms of the position error's component along the reference's direction psi_r: the lag or lead on the schedule, whatever the aircraft's heading or crab"
  max_along_err_m: "largest magnitude of that along-track component"
  rms_xe_m: "rms of x_e (eq. 8)"
  rms_ye_m: "rms of y_e (eq. 8)"
  rms_psie_rad: "rms of psi_e (eq. 8)"
  max_pos_err_m: "largest true position error"
  mean_ye_m: "mean of y_e: a standing cross-track offset"
  time_to_converge_s: "over the whole run: the time after which the true position error stays below `converge_radius_m` (null: never)"
  vc_saturated_frac: "the share of control samples with V_c clipped by the envelope"
  bank_saturated_frac: "the share of autopilot steps with the bank command at its limit (NaN for the kinematic aircraft, which has no bank)"
  rms_bank_rate_radps: "the cost of tracking: rms of d(phi)/dt between autopilot steps (NaN for the kinematic aircraft)"
  throttle_std_norm: "the cost of tracking: standard deviation of the throttle (NaN for the kinematic aircraft)"
  n_samples: "the control samples the metrics are taken over"
  converge_radius_m: "the scenario's `metrics.converge_radius_m`"
  lost_radius_m: "the scenario's `metrics.lost_radius_m`"
  tracking: "the verdict: `converged`, `not_converged` or `lost`"
  lost_at_s: "over the whole run: when the track was lost (null: never)"
  rms_nav_pos_err_m: "the error of what the law was given against the truth: the navigation block's (raw measurement or estimate), position"
  rms_nav_psi_err_rad: "the same for the heading"
summary:
  # the top-level keys of summary.json (tracker.flight.summary.RunSummary.to_dict)
  scenario: "the scenario's name"
  status: "how the flight ended: `completed`, `diverged`, `interrupted` or `error`"
  reason: "why, in one line"
  tracking: "the trajectory verdict: `converged`, `late`, `not_converged`, `lost`; null if the flight has no control sample"
  tracking_reason: "the verdict's reason, one line"
  path_tracking: "the path verdict: the same rules on the path error (the cross-track distance to the path, whatever the timing)"
  path_tracking_reason: "the path verdict's reason, one line"
  marks: "each leg entered and waypoint passed: its label, the time it was passed and the time scheduled (also on /events)"
  saturations: "each saturation held longer than 2 s: `what` (`V_c` or `bank`), `start_s`, `end_s`, `ongoing` when still held at the end"
  seed: "the root seed the flight ran with"
  sim_time_s: "the simulated time flown"
  wall_time_s: "the wall time the flight took"
  metrics: "the metrics (the table below; null without a control sample)"
  law: "the law's `name` and its `params`"
  gains: "the gains `k_x`, `k_y` and where they came from (`source`)"
  bandwidths_hz: "the inner-loop bandwidths used (`airspeed`, `heading`) and their `source`"
  design: "the whole design report (eqs. 26-28), with the reference's worst cases under `reference`, `turn_bank_rad`, `bank_limit_rad`, `envelope_mps`, `wind_mps`, `airspeed_needed_mps`, and its `violations`"
  trim: "the trim point (JSBSim aircraft; null for the kinematic one)"
  log: "the log's `file` and its message count (`messages`)"
  resolved_scenario: "the scenario as flown, every default filled in (it loads again)"
