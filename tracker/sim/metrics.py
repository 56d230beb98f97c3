"""In-memory recorders of the loop's samples, and the run metrics computed from them (the
tracking verdict and the saturation episodes are in ``tracker.sim.verdict``)."""

from __future__ import annotations

import math
from array import array
from dataclasses import asdict, dataclass, field

import numpy as np

from tracker.messages import AircraftState, TrackerSample
from tracker.reference.mission import Mission
from tracker.sim.loop import Observer
from tracker.sim.path_error import MarkPass, arrival_error_s, mark_passes, path_errors
from tracker.sim.verdict import (
    PATH,
    SATURATION_HOLD_S,
    Episode,
    Tracking,
    held_episodes,
    tracking_verdict,
    window_fraction,
)

TRACKER_FIELDS = TrackerSample._fields
COLUMNS = TRACKER_FIELDS + ("airspeed_mps", "altitude_m")
CONVERGE_RADIUS_M = 10.0  # defaults of the scenario's metrics section
LOST_RADIUS_M = 100.0
LIMIT_RTOL = 1e-9  # a command "at its limit" is within this of it (the PID clamps exactly)


class Recorder(Observer):
    """Keeps every control sample, and airspeed and altitude at the control instants, as
    float64 columns: 25 doubles a sample appended to one ``array.array`` (a numpy row
    assignment costs ~5x more per sample), 5 MB for a 5000 s run at 5 Hz.
    """

    def __init__(self, expected_samples: int = 1024):
        self._data = array("d")
        self._extend = self._data.extend
        self.n = 0
        self.last: TrackerSample | None = None

    def on_control(self, sample: TrackerSample, state: AircraftState, nav=None) -> None:
        self._extend(sample)
        self._extend((state.airspeed_mps, state.altitude_m))
        self.n += 1
        self.last = sample

    def arrays(self) -> dict[str, np.ndarray]:
        """Column arrays keyed by the ``/tracker`` field names, plus airspeed and altitude."""
        d = np.array(self._data, dtype=float).reshape(self.n, len(COLUMNS))
        return {name: d[:, i] for i, name in enumerate(COLUMNS)}  # views of one copy


class BankRecorder(Observer):
    """Keeps the autopilot's bank command, the bank angle and the throttle at every aircraft
    step, on the tick clock t = k / sim_hz (the command logged in ``/aircraft/state``: held
    over the step that led to that state). Added to the loop only for aircraft with an
    autopilot. Hot path (every aircraft step): a sample is four doubles appended to one
    ``array.array`` (a numpy row assignment costs ~5x more); ``arrays`` makes the columns."""

    per_tick = True

    def __init__(self, sim_hz: float, expected_samples: int = 1024):
        self._sim_hz = sim_hz
        self._data = array("d")
        self._extend = self._data.extend
        self.n = 0

    def on_tick(self, k: int, state: AircraftState, cmd, surfaces) -> None:
        if surfaces is None:
            return
        self._extend((k / self._sim_hz, surfaces.bank_cmd_rad, state.phi_rad, state.throttle_norm))
        self.n += 1

    def arrays(self) -> dict[str, np.ndarray]:
        d = np.array(self._data, dtype=float).reshape(self.n, 4)  # a copy: the array may grow
        return {
            "t_s": d[:, 0],
            "bank_cmd_rad": d[:, 1],
            "phi_rad": d[:, 2],
            "throttle_norm": d[:, 3],
        }


@dataclass(frozen=True)
class Saturation:
    """A command held at its limit for more than SATURATION_HOLD_S."""

    what: str  # "V_c" or "bank"
    start_s: float
    end_s: float
    ongoing: bool

    @classmethod
    def of(cls, what: str, ep: Episode) -> Saturation:
        return cls(what, ep.start_s, ep.end_s, ep.ongoing)


@dataclass(frozen=True)
class Metrics:
    """Run metrics over t >= t_settle_s (true errors), as in ``summary.json``."""

    t_settle_s: float
    rms_pos_err_m: float  # to the reference point (eq. 8)
    rms_path_err_m: float  # cross-track, to the exact path (tracker.sim.path_error)
    max_path_err_m: float
    rms_along_err_m: float  # arc length from the aircraft's foot to the scheduled point
    max_along_err_m: float  # of max |.|
    rms_xe_m: float
    rms_ye_m: float
    rms_psie_rad: float
    max_pos_err_m: float
    mean_ye_m: float
    time_to_converge_s: float | None  # None: never stays below converge_radius_m
    vc_saturated_frac: float
    bank_saturated_frac: float  # NaN: the aircraft has no bank command (kinematic)
    rms_bank_rate_radps: (
        float  # d(phi)/dt at the autopilot's steps: a cost of tracking (NaN: no bank)
    )
    throttle_std_norm: float  # standard deviation of the throttle (NaN: no throttle)
    n_samples: int
    converge_radius_m: float
    lost_radius_m: float
    tracking: str  # converged | not_converged | lost (tracker.sim.verdict)
    lost_at_s: float | None
    # navigation: what the law was given against the truth (the estimate's error)
    rms_nav_pos_err_m: float = math.nan
    rms_nav_psi_err_rad: float = math.nan
    # the time the aircraft passed the path's end minus the schedule's (NaN: no end, or not
    # reached); each leg and waypoint in Analysis.marks
    arrival_err_s: float = math.nan
    # the path verdict: the same rules on the path error (tracker.sim.verdict)
    path_tracking: str | None = None

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Analysis:
    """Everything the summary says about a flight, computed from its samples."""

    metrics: Metrics
    tracking: Tracking
    saturations: list[Saturation]
    marks: list[MarkPass] = field(default_factory=list)  # legs entered, waypoints passed
    path: Tracking | None = None  # the path verdict


def _wrap(a: np.ndarray) -> np.ndarray:
    """Angles wrapped to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _rms(a: np.ndarray) -> float:
    return float(np.sqrt(np.mean(a * a))) if a.size else math.nan


def path_columns(cols: dict[str, np.ndarray], mission: Mission | None):
    """(|cross-track| [m], along-track [m], mark passes) of the true positions against the
    mission's exact path (``tracker.sim.path_error``); NaN columns without a mission."""
    if mission is None:
        nan = np.full(cols["t_s"].shape, math.nan)
        return nan, nan, []
    e = path_errors(mission, cols["t_s"], cols["x_m"], cols["y_m"])
    return np.abs(e.cross_m), e.along_m, mark_passes(mission, cols["t_s"], e.s_foot_m)


def control_activity(bank: dict[str, np.ndarray] | None, t_settle_s: float) -> tuple[float, float]:
    """(rms bank rate [rad/s], throttle standard deviation) over t >= t_settle_s, from the
    autopilot-rate samples of ``BankRecorder``: what tracking costs the aircraft. NaN for an
    aircraft without them."""
    if bank is None or "phi_rad" not in bank:
        return math.nan, math.nan
    w = bank["t_s"] >= t_settle_s
    t, phi, thr = bank["t_s"][w], bank["phi_rad"][w], bank["throttle_norm"][w]
    if t.size < 2:
        return math.nan, math.nan
    rate = np.diff(phi) / np.diff(t)
    return _rms(rate), float(np.std(thr))


def _max(a: np.ndarray, w: np.ndarray) -> float:
    return float(a[w].max()) if w.any() else math.nan


def _saturations(t, vc_sat, bank, bank_limit_rad, t_settle_s, hold_s):
    """(saturations held longer than hold_s, sorted by start; the bank command's saturated
    fraction over t >= t_settle_s, NaN without a bank command)."""
    sats = [Saturation.of("V_c", e) for e in held_episodes(t, vc_sat, hold_s)]
    bank_frac = math.nan
    if bank is not None and bank_limit_rad is not None and bank["t_s"].size:
        b_sat = np.abs(bank["bank_cmd_rad"]) >= bank_limit_rad * (1.0 - LIMIT_RTOL)
        bank_frac = window_fraction(bank["t_s"], b_sat, t_settle_s)
        sats += [Saturation.of("bank", e) for e in held_episodes(bank["t_s"], b_sat, hold_s)]
    sats.sort(key=lambda s: s.start_s)
    return sats, bank_frac


def analyse(
    cols: dict[str, np.ndarray],
    t_settle_s: float = 100.0,
    *,
    converge_radius_m: float = CONVERGE_RADIUS_M,
    lost_radius_m: float = LOST_RADIUS_M,
    bank: dict[str, np.ndarray] | None = None,
    bank_limit_rad: float | None = None,
    hold_s: float = SATURATION_HOLD_S,
    mission: Mission | None = None,
) -> Analysis:
    """Metrics, tracking verdict and saturation episodes of one flight.

    ``cols`` are the control-rate columns (``Recorder.arrays``); ``bank`` the autopilot-rate
    bank commands (``BankRecorder.arrays``) with the autopilot's ``bank_limit_rad``, both None
    for an aircraft without a bank command (its bank fraction is NaN, it has no bank
    episodes). V_c is saturated when the envelope clipped eq. (22); the bank command when it
    is at its limit. Fractions count the samples with t >= t_settle_s; episodes held longer
    than ``hold_s`` are reported over the whole flight. The path metrics are against
    ``mission``'s exact path (NaN without one)."""
    t = cols["t_s"]
    xe, ye, pe = cols["x_e_true_m"], cols["y_e_true_m"], cols["psi_e_true_rad"]
    pos = np.hypot(xe, ye)
    path, along, marks = path_columns(cols, mission)
    w = t >= t_settle_s
    tr = tracking_verdict(t, pos, t_settle_s, converge_radius_m, lost_radius_m)
    pt = tracking_verdict(t, path, t_settle_s, converge_radius_m, lost_radius_m, PATH)
    vc_sat = cols["v_cmd_mps"] != cols["v_cmd_unsat_mps"]
    sats, bank_frac = _saturations(t, vc_sat, bank, bank_limit_rad, t_settle_s, hold_s)
    bank_rate, throttle_std = control_activity(bank, t_settle_s)
    m = Metrics(
        t_settle_s=t_settle_s,
        rms_pos_err_m=_rms(pos[w]),
        rms_path_err_m=_rms(path[w]),
        max_path_err_m=_max(path, w),
        rms_along_err_m=_rms(along[w]),
        max_along_err_m=_max(np.abs(along), w),
        rms_xe_m=_rms(xe[w]),
        rms_ye_m=_rms(ye[w]),
        rms_psie_rad=_rms(pe[w]),
        max_pos_err_m=_max(pos, w),
        mean_ye_m=float(ye[w].mean()) if w.any() else math.nan,
        time_to_converge_s=tr.time_to_converge_s,
        vc_saturated_frac=window_fraction(t, vc_sat, t_settle_s),
        bank_saturated_frac=bank_frac,
        rms_bank_rate_radps=bank_rate,
        throttle_std_norm=throttle_std,
        n_samples=int(w.sum()),
        converge_radius_m=converge_radius_m,
        lost_radius_m=lost_radius_m,
        tracking=tr.verdict,
        lost_at_s=tr.lost_at_s,
        rms_nav_pos_err_m=_rms(
            np.hypot(cols["x_meas_m"] - cols["x_m"], cols["y_meas_m"] - cols["y_m"])[w]
        ),
        rms_nav_psi_err_rad=_rms(_wrap(cols["psi_meas_rad"] - cols["psi_rad"])[w]),
        arrival_err_s=arrival_error_s(mission, marks) if mission is not None else math.nan,
        path_tracking=pt.verdict,
    )
    return Analysis(m, tr, sats, marks, pt)
