"""How a flight's tracking error behaves after t_settle: converged, oscillating (a sustained
limit cycle), not converged, or lost, from the true errors x_e, y_e of eq. (8).

A limit cycle is told apart from noise and from a decaying transient by three numbers of each
error after t_settle (its mean and linear trend removed): the share of its variance in the
spectrum's peak band (a sinusoid puts nearly all of it there, white noise spreads it), the
amplitude of that band (a sinusoid of amplitude A has variance A^2 / 2) and the envelope's
growth (rms over the last third of the window over the rms over the first third: a decaying
response falls well below 1). Pure numpy: tested on synthetic signals.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

CLASSES = ("converged", "oscillating", "not_converged", "lost")
PEAK_FRACTION_MIN = 0.5  # of the variance in the peak band: a periodic signal
PEAK_HALF_WIDTH_BINS = 2  # the band: the peak's bin and two either side (Hann leakage)
AMPLITUDE_MIN_FRACTION = (
    0.1  # of the converge radius (1 m of 10 m): a smaller cycle is lost in GPS noise
)
GROWTH_MIN = 0.5  # an envelope that falls below half over the window is decaying
INSIDE_MIN = 0.95  # of the window within the converge radius: converged
MIN_SAMPLES = 16


@dataclass(frozen=True)
class Oscillation:
    """The dominant periodic component of one error signal."""

    freq_hz: float
    amplitude_m: float
    peak_fraction: float  # of the signal's variance in the peak band
    growth: float  # rms over the last third / rms over the first third

    def sustained(self, converge_radius_m: float) -> bool:
        return (
            self.peak_fraction >= PEAK_FRACTION_MIN
            and self.amplitude_m >= AMPLITUDE_MIN_FRACTION * converge_radius_m
            and self.growth >= GROWTH_MIN
        )


def oscillation(t_s: np.ndarray, e: np.ndarray) -> Oscillation:
    """The peak of ``e``'s spectrum on its uniform time base ``t_s`` (mean and trend removed,
    Hann window; the lowest bin, a drift over the window, is not a cycle)."""
    n = e.size
    if n < MIN_SAMPLES:
        return Oscillation(math.nan, math.nan, math.nan, math.nan)
    dt = (t_s[-1] - t_s[0]) / (n - 1)
    x = e - np.polyval(np.polyfit(t_s - t_s[0], e, 1), t_s - t_s[0])
    var = float(np.mean(x * x))
    third = n // 3
    first, last = x[:third], x[-third:]
    growth = float(np.sqrt(np.mean(last * last) / max(np.mean(first * first), 1e-300)))
    if var <= 0.0:
        return Oscillation(math.nan, 0.0, 0.0, growth)
    p = np.abs(np.fft.rfft(x * np.hanning(n))) ** 2
    p[:2] = 0.0  # the mean and the window's slowest drift
    k = int(np.argmax(p))
    band = p[max(0, k - PEAK_HALF_WIDTH_BINS) : k + PEAK_HALF_WIDTH_BINS + 1].sum()
    frac = float(band / p.sum()) if p.sum() > 0 else 0.0
    return Oscillation(float(k / (n * dt)), math.sqrt(2.0 * frac * var), frac, growth)


@dataclass(frozen=True)
class Behaviour:
    """The class of a flight's error after t_settle, with the evidence."""

    cls: str  # one of CLASSES
    inside_fraction: float  # of the window within the converge radius
    x_e: Oscillation
    y_e: Oscillation

    def as_dict(self) -> dict:
        return asdict(self)


def classify(
    t_s: np.ndarray,
    x_e_m: np.ndarray,
    y_e_m: np.ndarray,
    t_settle_s: float,
    converge_radius_m: float,
    lost_radius_m: float,
    completed: bool = True,
) -> Behaviour:
    """Lost (the flight did not complete, or left the lost radius after t_settle),
    oscillating (a sustained cycle in x_e or y_e), converged (within the converge radius for
    ``INSIDE_MIN`` of the window) or not converged."""
    w = t_s >= t_settle_s
    t, xe, ye = t_s[w], x_e_m[w], y_e_m[w]
    pos = np.hypot(xe, ye)
    nan = Oscillation(math.nan, math.nan, math.nan, math.nan)
    if not completed or not t.size or not np.all(np.isfinite(pos)) or pos.max() > lost_radius_m:
        inside = float(np.mean(pos <= converge_radius_m)) if t.size else 0.0
        return Behaviour("lost", inside, nan, nan)
    ox, oy = oscillation(t, xe), oscillation(t, ye)
    inside = float(np.mean(pos <= converge_radius_m))
    if ox.sustained(converge_radius_m) or oy.sustained(converge_radius_m):
        cls = "oscillating"
    else:
        cls = "converged" if inside >= INSIDE_MIN else "not_converged"
    return Behaviour(cls, inside, ox, oy)
