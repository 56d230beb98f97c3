"""Did the run track? The verdict and the saturation episodes, as pure functions of the
recorded time series (no JSBSim, no I/O).

Verdicts, on the true position error e(t) = ||(x_e, y_e)|| at the control samples:

- ``lost``: e exceeds the lost radius R_l after having been within it (e <= R_l at some earlier
  sample; a run that starts farther out is judged by the growth rule alone), or e grows
  without bound over the evaluation window t >= t_settle_s (below).
- ``converged``: not lost, e below the convergence radius R_c at the end, and inside it for
  (nearly) all of the evaluation window t >= t_settle_s, the entry time the scenario states:
  at least ``INSIDE_FRACTION_MIN`` (95 %) of its samples. A count of ``converged`` runs is
  then a count of runs that tracked within R_c over the window, as a reader takes it.
- ``late``: not lost, and e stays below R_c from some time on to the end, but entered it too
  late in the window to be ``converged`` (the reason says from when, and the share of the
  window spent outside).
- ``not_converged``: none of these (bounded, but not inside R_c at the end: e.g. a steady
  cross-track offset).

The same rules judge the PATH error (the distance to the reference path whatever the
timing, ``tracker.sim.path_error``) with the same radii: the path verdict, beside the
trajectory verdict, so a path-following law that holds the path and lets the schedule go
reads as what it is (path ``converged``, trajectory ``lost``).

"Grows without bound" cannot be seen in a finite record; the stand-in used here: split the
evaluation window into three equal spans of time with mean errors m1, m2, m3 (each span needs
``MIN_SAMPLES_PER_SPAN`` samples). The error grows when it rose by more than R_c
(m3 - m1 > R_c) and the rise is not dying out: the last span rose by at least half as much as
the one before (m3 - m2 >= (m2 - m1) / 2), so linear or faster growth qualifies, while an
error settling exponentially onto a larger but constant offset does not (each span's rise
then shrinks by more than half once the window is longer than ~2 time constants). The track is
then lost from the first sample of the window at which e exceeds m1 + R_c.

A lost track stays lost: a run that loses the track and recovers is still ``lost`` (the
summary's time to converge tells the recovery).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

CONVERGED, LATE, NOT_CONVERGED, LOST = "converged", "late", "not_converged", "lost"
VERDICTS = (CONVERGED, LATE, NOT_CONVERGED, LOST)
INSIDE_FRACTION_MIN = 0.95  # "nearly all" of the window inside R_c: converged
TRUE_POSITION, PATH = "true position error", "path error"  # what a verdict judges
MIN_SAMPLES_PER_SPAN = 2
SATURATION_HOLD_S = 2.0  # a saturation held longer than this is reported as an event


@dataclass(frozen=True)
class Tracking:
    """The verdict on a run, and why."""

    verdict: str  # one of VERDICTS
    reason: str  # one line, for the CLI and /events
    lost_at_s: float | None  # when the track was lost (None unless lost)
    lost_by: str | None  # "radius" (left R_l after being inside) or "growth"
    time_to_converge_s: float | None  # from when e stays < R_c to the end (None: never)
    span_means_m: tuple[float, float, float] | None  # m1, m2, m3 (None: window too short)

    def as_dict(self) -> dict:
        return asdict(self)


def time_to_converge(t_s: np.ndarray, err_m: np.ndarray, radius_m: float) -> float | None:
    """The first sample time from which ``err_m`` stays below ``radius_m``; None if the last
    sample is not below it."""
    above = np.nonzero(~(err_m < radius_m))[0]  # NaN counts as not converged
    if above.size == 0:
        return float(t_s[0]) if t_s.size else None
    if above[-1] + 1 < t_s.size:
        return float(t_s[above[-1] + 1])
    return None


def left_radius(t_s: np.ndarray, err_m: np.ndarray, radius_m: float) -> float | None:
    """The first sample time at which ``err_m`` > ``radius_m`` after an earlier sample with
    ``err_m`` <= ``radius_m``; None if that never happens."""
    inside = np.nonzero(err_m <= radius_m)[0]
    if inside.size == 0:
        return None
    out = np.nonzero(err_m[inside[0] :] > radius_m)[0]
    return float(t_s[inside[0] + out[0]]) if out.size else None


def span_means(t_s: np.ndarray, err_m: np.ndarray) -> tuple[float, float, float] | None:
    """Mean of ``err_m`` over three equal spans of time of the record (None if a span has
    fewer than MIN_SAMPLES_PER_SPAN samples)."""
    if t_s.size == 0:
        return None
    t0, t1 = float(t_s[0]), float(t_s[-1])
    edges = t0 + (t1 - t0) * np.array([1.0 / 3.0, 2.0 / 3.0])
    span = np.searchsorted(edges, t_s, side="right")  # 0, 1, 2
    means = []
    for i in range(3):
        e = err_m[span == i]
        if e.size < MIN_SAMPLES_PER_SPAN:
            return None
        means.append(float(e.mean()))
    return means[0], means[1], means[2]


def grows(means: tuple[float, float, float] | None, radius_m: float) -> bool:
    """The growth rule of the module docstring on (m1, m2, m3)."""
    if means is None:
        return False
    m1, m2, m3 = means
    return m3 - m1 > radius_m and m3 - m2 >= 0.5 * (m2 - m1)


def tracking_verdict(
    t_s: np.ndarray,
    err_m: np.ndarray,
    t_settle_s: float,
    converge_radius_m: float,
    lost_radius_m: float,
    what: str = TRUE_POSITION,
) -> Tracking:
    """The verdict on a run from its error ``err_m`` at times ``t_s``: the true position
    error (the trajectory verdict) or the path error (``what = PATH``)."""
    t_s, err_m = np.asarray(t_s, float), np.asarray(err_m, float)
    t_conv = time_to_converge(t_s, err_m, converge_radius_m)
    w = t_s >= t_settle_s
    tw, ew = t_s[w], err_m[w]
    means = span_means(tw, ew)
    t_left = left_radius(t_s, err_m, lost_radius_m)
    if t_left is not None:
        reason = (
            f"{what} above the lost radius {lost_radius_m:g} m from t = "
            f"{t_left:.2f} s, after being inside it"
        )
        return Tracking(LOST, reason, t_left, "radius", t_conv, means)
    if grows(means, converge_radius_m):
        m1, m2, m3 = means
        level_m = m1 + converge_radius_m
        i = int(np.argmax(ew > level_m))
        reason = (
            f"{what} grows without bound over t >= {t_settle_s:g} s (mean "
            f"{m1:.1f} -> {m2:.1f} -> {m3:.1f} m over its thirds); above {level_m:.1f} m "
            f"from t = {tw[i]:.2f} s"
        )
        return Tracking(LOST, reason, float(tw[i]), "growth", t_conv, means)
    inside = float(np.mean(ew < converge_radius_m)) if ew.size else 0.0  # NaN: outside
    if t_conv is not None and inside >= INSIDE_FRACTION_MIN:
        reason = (
            f"{what} below {converge_radius_m:g} m for {inside:.1%} of t >= {t_settle_s:g} s "
            f"(inside for good from t = {t_conv:.2f} s on)"
        )
        return Tracking(CONVERGED, reason, None, None, t_conv, means)
    if t_conv is not None:
        reason = (
            f"{what} below {converge_radius_m:g} m only from t = {t_conv:.2f} s: outside it for "
            f"{1.0 - inside:.0%} of t >= {t_settle_s:g} s"
        )
        return Tracking(LATE, reason, None, None, t_conv, means)
    finite = ew[np.isfinite(ew)] if ew.size else err_m[np.isfinite(err_m)]
    tail = f", {finite.min():.1f} to {finite.max():.1f} m" if finite.size else ""
    reason = (
        f"{what} bounded but not below {converge_radius_m:g} m at the end "
        f"(t >= {t_settle_s:g} s{tail})"
    )
    return Tracking(NOT_CONVERGED, reason, None, None, t_conv, means)


@dataclass(frozen=True)
class Episode:
    """A stretch of time during which a flag (a saturation) held: [start_s, end_s)."""

    start_s: float
    end_s: float
    ongoing: bool  # still held when the record ended (end_s is the last sample)

    @property
    def duration_s(self) -> float:
        return self.end_s - self.start_s


def held_episodes(
    t_s: np.ndarray, flag: np.ndarray, min_s: float = SATURATION_HOLD_S
) -> list[Episode]:
    """The episodes during which ``flag`` held for more than ``min_s``.

    A sample holds from its time to the next sample's (zero-order hold): an episode starts at
    the first flagged sample and ends at the first unflagged sample after it, or at the last
    sample if the record ends flagged (``ongoing``)."""
    t_s, flag = np.asarray(t_s, float), np.asarray(flag, bool)
    if t_s.size == 0:
        return []
    edges = np.diff(np.concatenate([[False], flag, [False]]).astype(np.int8))
    starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
    out = []
    for i0, i1 in zip(starts, ends, strict=True):
        ongoing = i1 >= t_s.size
        end_s = float(t_s[-1] if ongoing else t_s[i1])
        ep = Episode(float(t_s[i0]), end_s, bool(ongoing))
        if ep.duration_s > min_s:
            out.append(ep)
    return out


def window_fraction(t_s: np.ndarray, flag: np.ndarray, t_from_s: float) -> float:
    """Fraction of the samples with t >= t_from_s at which ``flag`` holds (NaN if none)."""
    w = np.asarray(t_s) >= t_from_s
    return float(np.asarray(flag)[w].mean()) if w.any() else math.nan
