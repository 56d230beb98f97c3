"""Every JSBSim property the adapter uses, with its JSBSim unit and the factor to SI.

Only ``aircraft/jsbsim_*`` know these names; every other module sees SI quantities.
"""

from __future__ import annotations

from dataclasses import dataclass

from tracker.units import DEG_RAD, FT_M, G_MPS2, LBF_N, SLUG_FT2_KG_M2, SLUG_FT3_KG_M3, SLUG_KG


@dataclass(frozen=True, slots=True)
class Prop:
    """A JSBSim property, its unit there, and the factor that takes it to SI."""

    name: str
    unit: str
    to_si: float = 1.0


PROPS: dict[str, Prop] = {
    # simulation
    "sim_time": Prop("simulation/sim-time-sec", "s"),
    "sim_seed": Prop("simulation/randomseed", "-"),
    "int_rot_rate": Prop("simulation/integrator/rate/rotational", "enum"),
    "int_trans_rate": Prop("simulation/integrator/rate/translational", "enum"),
    "int_rot_pos": Prop("simulation/integrator/position/rotational", "enum"),
    "int_trans_pos": Prop("simulation/integrator/position/translational", "enum"),
    # initial conditions
    "ic_lat": Prop("ic/lat-geod-deg", "deg", DEG_RAD),
    "ic_lon": Prop("ic/long-gc-deg", "deg", DEG_RAD),
    "ic_h": Prop("ic/h-sl-ft", "ft", FT_M),
    "ic_vt": Prop("ic/vt-fps", "ft/s", FT_M),
    "ic_alpha": Prop("ic/alpha-rad", "rad"),
    "ic_beta": Prop("ic/beta-rad", "rad"),
    "ic_gamma": Prop("ic/gamma-rad", "rad"),
    "ic_phi": Prop("ic/phi-rad", "rad"),
    "ic_psi": Prop("ic/psi-true-rad", "rad"),
    "ic_u": Prop("ic/u-fps", "ft/s", FT_M),
    "ic_v": Prop("ic/v-fps", "ft/s", FT_M),
    "ic_w": Prop("ic/w-fps", "ft/s", FT_M),
    "ic_theta": Prop("ic/theta-rad", "rad"),
    "ic_p": Prop("ic/p-rad_sec", "rad/s"),
    "ic_q": Prop("ic/q-rad_sec", "rad/s"),
    "ic_r": Prop("ic/r-rad_sec", "rad/s"),
    # state
    "lat": Prop("position/lat-geod-rad", "rad"),
    "lon": Prop("position/long-gc-rad", "rad"),
    "h": Prop("position/h-sl-ft", "ft", FT_M),
    "h_agl": Prop("position/h-agl-ft", "ft", FT_M),
    "terrain": Prop("position/terrain-elevation-asl-ft", "ft", FT_M),
    "vt": Prop("velocities/vt-fps", "ft/s", FT_M),
    "v_north": Prop("velocities/v-north-fps", "ft/s", FT_M),
    "v_east": Prop("velocities/v-east-fps", "ft/s", FT_M),
    "v_down": Prop("velocities/v-down-fps", "ft/s", FT_M),
    "phi": Prop("attitude/phi-rad", "rad"),
    "theta": Prop("attitude/theta-rad", "rad"),
    "psi": Prop("attitude/psi-rad", "rad"),
    "u": Prop("velocities/u-fps", "ft/s", FT_M),
    "v": Prop("velocities/v-fps", "ft/s", FT_M),
    "w": Prop("velocities/w-fps", "ft/s", FT_M),
    "p": Prop("velocities/p-rad_sec", "rad/s"),
    "q": Prop("velocities/q-rad_sec", "rad/s"),
    "r": Prop("velocities/r-rad_sec", "rad/s"),
    "alpha": Prop("aero/alpha-rad", "rad"),
    "beta": Prop("aero/beta-rad", "rad"),
    "udot": Prop("accelerations/udot-ft_sec2", "ft/s2", FT_M),
    "vdot": Prop("accelerations/vdot-ft_sec2", "ft/s2", FT_M),
    "wdot": Prop("accelerations/wdot-ft_sec2", "ft/s2", FT_M),
    "pdot": Prop("accelerations/pdot-rad_sec2", "rad/s2"),
    "qdot": Prop("accelerations/qdot-rad_sec2", "rad/s2"),
    "rdot": Prop("accelerations/rdot-rad_sec2", "rad/s2"),
    "gravity": Prop("accelerations/gravity-ft_sec2", "ft/s2", FT_M),
    # specific force at the CG (the IMU's accelerometers): FGAuxiliary's load factors, the
    # non-gravitational force over the mass divided by its sea-level gravity, 32.174049 ft/s^2
    # = G_MPS2 (measured: a-pilot-x-ft_sec2 / Nx in steady flight); Nz is positive UP (-z)
    "n_x": Prop("accelerations/Nx", "g0", G_MPS2),
    "n_y": Prop("accelerations/Ny", "g0", G_MPS2),
    "n_z": Prop("accelerations/Nz", "g0, up", -G_MPS2),
    "mass": Prop("inertia/mass-slugs", "slug", SLUG_KG),
    "wing_area": Prop("metrics/Sw-sqft", "ft2", FT_M * FT_M),
    # mass properties (FGMassBalance.h: ixx..izz and ixz are the elements of the inertia
    # tensor J itself, H = J omega; ixy and iyz are the NEGATED elements)
    "ixx": Prop("inertia/ixx-slugs_ft2", "slug*ft2", SLUG_FT2_KG_M2),
    "iyy": Prop("inertia/iyy-slugs_ft2", "slug*ft2", SLUG_FT2_KG_M2),
    "izz": Prop("inertia/izz-slugs_ft2", "slug*ft2", SLUG_FT2_KG_M2),
    "ixz": Prop("inertia/ixz-slugs_ft2", "slug*ft2", SLUG_FT2_KG_M2),
    "ixy": Prop("inertia/ixy-slugs_ft2", "slug*ft2", SLUG_FT2_KG_M2),
    "iyz": Prop("inertia/iyz-slugs_ft2", "slug*ft2", SLUG_FT2_KG_M2),
    # controls (normalised commands in, positions out)
    "throttle_cmd": Prop("fcs/throttle-cmd-norm", "norm"),
    "elevator_cmd": Prop("fcs/elevator-cmd-norm", "norm"),
    "aileron_cmd": Prop("fcs/aileron-cmd-norm", "norm"),
    "rudder_cmd": Prop("fcs/rudder-cmd-norm", "norm"),
    "gear_cmd": Prop("gear/gear-cmd-norm", "norm"),  # 0: retracted (retractable gear only)
    "gear_pos": Prop("gear/gear-pos-norm", "norm"),
    "pitch_trim_cmd": Prop("fcs/pitch-trim-cmd-norm", "norm"),  # JSBSim's own trim sets these
    "roll_trim_cmd": Prop("fcs/roll-trim-cmd-norm", "norm"),
    "yaw_trim_cmd": Prop("fcs/yaw-trim-cmd-norm", "norm"),
    "throttle_pos": Prop("fcs/throttle-pos-norm", "norm"),
    "elevator_pos": Prop("fcs/elevator-pos-norm", "norm"),
    "aileron_pos": Prop("fcs/aileron-pos-norm", "norm"),
    "left_aileron_pos": Prop("fcs/left-aileron-pos-norm", "norm"),
    "rudder_pos": Prop("fcs/rudder-pos-norm", "norm"),
    # surface deflections in radians (a fault's degrees become the normalised command by them)
    "elevator_pos_rad": Prop("fcs/elevator-pos-rad", "rad"),
    "aileron_pos_rad": Prop("fcs/aileron-pos-rad", "rad"),
    "left_aileron_pos_rad": Prop("fcs/left-aileron-pos-rad", "rad"),
    "rudder_pos_rad": Prop("fcs/rudder-pos-rad", "rad"),
    # propulsion (engine 0 by its unindexed name; every engine in ENGINE_PROPS)
    "set_running": Prop("propulsion/set-running", "enum"),  # -1: InitRunning of all engines
    "fuel_freeze": Prop("propulsion/fuel_freeze", "bool"),  # 1: no fuel burnt (the trim)
    "magneto_cmd": Prop("propulsion/magneto_cmd", "0-3"),  # piston engines: 3 = both magnetos
    "motor_current": Prop("propulsion/engine/current-amperes", "A"),
    "prop_rpm": Prop("propulsion/engine/propeller-rpm", "rpm"),
    "engine_rpm": Prop("propulsion/engine/engine-rpm", "rpm"),
    "thrust": Prop("propulsion/engine/thrust-lbs", "lbf", LBF_N),
    # atmosphere
    "wind_north": Prop("atmosphere/wind-north-fps", "ft/s", FT_M),
    "wind_east": Prop("atmosphere/wind-east-fps", "ft/s", FT_M),
    "wind_down": Prop("atmosphere/wind-down-fps", "ft/s", FT_M),
    "turb_type": Prop("atmosphere/turb-type", "enum"),
    "turb_wind20": Prop("atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps", "ft/s", FT_M),
    "turb_severity": Prop("atmosphere/turbulence/milspec/severity", "0-7"),
    "atmo_seed": Prop("atmosphere/randomseed", "-"),
    # the turbulence's velocity now and the total (steady + gust + turbulence), NED, read only
    "turb_north": Prop("atmosphere/turb-north-fps", "ft/s", FT_M),
    "turb_east": Prop("atmosphere/turb-east-fps", "ft/s", FT_M),
    "turb_down": Prop("atmosphere/turb-down-fps", "ft/s", FT_M),
    "total_wind_north": Prop("atmosphere/total-wind-north-fps", "ft/s", FT_M),
    "total_wind_east": Prop("atmosphere/total-wind-east-fps", "ft/s", FT_M),
    "total_wind_down": Prop("atmosphere/total-wind-down-fps", "ft/s", FT_M),
    # MIL-F-8785C's 1 - cos gust (write-only in JSBSim: they read 0)
    "gust_rise": Prop("atmosphere/cosine-gust/startup-duration-sec", "s"),
    "gust_hold": Prop("atmosphere/cosine-gust/steady-duration-sec", "s"),
    "gust_decay": Prop("atmosphere/cosine-gust/end-duration-sec", "s"),
    "gust_magnitude": Prop("atmosphere/cosine-gust/magnitude-ft_sec", "ft/s", FT_M),
    "gust_frame": Prop("atmosphere/cosine-gust/frame", "enum"),
    "gust_x": Prop("atmosphere/cosine-gust/X-velocity-ft_sec", "-"),  # a direction: normalised
    "gust_y": Prop("atmosphere/cosine-gust/Y-velocity-ft_sec", "-"),
    "gust_z": Prop("atmosphere/cosine-gust/Z-velocity-ft_sec", "-"),
    "gust_start": Prop("atmosphere/cosine-gust/start", "bool"),
    "rho": Prop("atmosphere/rho-slugs_ft3", "slug/ft3", SLUG_FT3_KG_M3),
}

# Per-engine properties: ``{i}`` is the engine's index (JSBSim's unindexed name is engine 0).
ENGINE_PROPS: dict[str, Prop] = {
    "throttle_cmd": Prop("fcs/throttle-cmd-norm[{i}]", "norm"),
    "thrust": Prop("propulsion/engine[{i}]/thrust-lbs", "lbf", LBF_N),
    "prop_rpm": Prop("propulsion/engine[{i}]/propeller-rpm", "rpm"),  # propellers only
    "engine_rpm": Prop("propulsion/engine[{i}]/engine-rpm", "rpm"),  # piston, electric, turboprop
    "running": Prop("propulsion/engine[{i}]/set-running", "bool"),
    "constant_speed": Prop("propulsion/engine[{i}]/constant-speed-mode", "bool"),  # governed prop
    "advance_cmd": Prop("fcs/advance-cmd-norm[{i}]", "norm"),  # governed: 0 min rpm, 1 max rpm
}


def engine_prop(key: str, i: int) -> Prop:
    """The property ``key`` of ENGINE_PROPS for engine ``i``."""
    p = ENGINE_PROPS[key]
    return Prop(p.name.format(i=i), p.unit, p.to_si)


# units an airframe's own properties (its autopilot's, named by its profile) may be given in
UNIT_TO_SI = {"rad": 1.0, "deg": DEG_RAD, "m": 1.0, "ft": FT_M, "norm": 1.0, "bool": 1.0}
READBACK_TOL = 1e-9  # |read - written| accepted for a JSBSim setting (SI units)
TURB_MILSPEC_DRYDEN = 3  # atmosphere/turb-type (the header comment in JSBSim is off by one)
TURB_TUSTIN = 4
GUST_FRAME_LOCAL = 3  # atmosphere/cosine-gust/frame: 1 body, 2 wind, 3 local (NED)
INTEGRATOR_NONE = 0
STATE_KEYS = (
    "lat",
    "lon",
    "h",
    "vt",
    "v_north",
    "v_east",
    "v_down",
    "phi",
    "theta",
    "psi",
    "p",
    "q",
    "r",
    "alpha",
    "beta",
    "throttle_pos",
    "elevator_pos",
    "aileron_pos",
    "rudder_pos",
    "motor_current",
)
