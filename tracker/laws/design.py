"""Gain and sample-rate design, eqs. (26)-(28) of the paper.

Bounds (bandwidths B in rad/s):
  (26) 0 < k_x < B_v / n_sep            (27) 0 < k_y < B_psi / (n_sep V_r)
  (28) 2 pi f_c >= n_samp B_h,   B_h = max(k_x, k_y V_r)
with the paper's n_sep = 5 (two-loop separation) and n_samp = 30. The generator rate f_s must be
a natural multiple of f_c (eq. 29), and the reference turn rate max|omega_r| must stay below
B_psi. Violations are reported, never corrected.

The reference's feasibility for the aircraft (turn bank, envelope, wind) is checked here too
(``tracker.laws.feasibility``) and reported among the violations.

When no gains are proposed the designer chooses ``fraction`` (default 0.5) of each bound: half
the bound keeps the outer loop a factor 10 below the inner loop, twice the paper's minimum
separation, which leaves margin for an identified bandwidth that is optimistic.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

from tracker.laws.design_ends import EndMargin, end_margin, end_violations
from tracker.laws.feasibility import (
    BANK_FRACTION_MAX,
    ReferenceDemand,
    feasibility_margins,
    feasibility_violations,
)
from tracker.units import HZ_TO_RADPS

DEFAULT_FRACTION = 0.5
RATIO_ATOL = 1e-9


@dataclass(frozen=True)
class Design:
    """The result of the design: its inputs, the chosen gains and rates, and every violation
    (a tuple: built whole by ``design_gains``, never appended to). The bounds and margins are
    derived (properties), and ``as_dict`` lists them too."""

    airspeed_bw_hz: float
    heading_bw_hz: float
    v_r_mps: float
    kx: float  # 1/s
    ky: float  # 1/m
    fc_hz: float
    fs_hz: float | None
    separation: float
    sampling_factor: float
    gains_source: str  # "proposed" or "auto (fraction of bounds)"
    demand: ReferenceDemand  # the reference's worst cases checked
    violations: tuple[str, ...] = ()
    bank_limit_rad: float | None = None  # the autopilot's (None: no bank, not checked)
    envelope_mps: tuple[float, float] | None = None  # None: not checked
    wind_mps: float = 0.0  # steady horizontal wind speed |W|
    # the bounds and margins at each end of the airspeeds flown (bandwidths identified there)
    ends: tuple[EndMargin, ...] = ()
    # demands inside their limits by less than 2 sigma of the gusts: warnings, not violations
    marginal: tuple[str, ...] = ()

    @property
    def kx_max(self) -> float:
        """Eq. (26): B_v / n_sep, 1/s."""
        return kx_bound(self.airspeed_bw_hz, self.separation)

    @property
    def ky_max(self) -> float:
        """Eq. (27): B_psi / (n_sep V_r), 1/m."""
        return ky_bound(self.heading_bw_hz, self.v_r_mps, self.separation)

    @property
    def kx_margin(self) -> float:
        """k_x / k_x_max (< 1 satisfies eq. 26)."""
        return self.kx / self.kx_max

    @property
    def ky_margin(self) -> float:
        """k_y / k_y_max (< 1 satisfies eq. 27)."""
        return self.ky / self.ky_max

    @property
    def lateral_bw_radps(self) -> float:
        """k_y V_r, eq. (25)."""
        return self.ky * self.v_r_mps

    @property
    def bh_radps(self) -> float:
        """B_h = max(k_x, k_y V_r)."""
        return max(self.kx, self.lateral_bw_radps)

    @property
    def fc_min_hz(self) -> float:
        """Eq. (28): n_samp B_h / (2 pi)."""
        return fc_bound_hz(self.kx, self.ky, self.v_r_mps, self.sampling_factor)

    @property
    def omega_r_max_radps(self) -> float:
        return self.demand.omega_r_max_radps

    @property
    def turn_bank_rad(self) -> float:
        """atan(V_r omega_r / g) at the turn's worst point."""
        return self.demand.turn_bank_rad

    @property
    def airspeed_needed_mps(self) -> tuple[float, float]:
        """(V_r min - |W|, V_r max + |W|): the air-relative speeds the schedule needs."""
        return (self.demand.v_r_min_mps - self.wind_mps, self.demand.v_r_max_mps + self.wind_mps)

    DERIVED = (
        "kx_max",
        "ky_max",
        "kx_margin",
        "ky_margin",
        "lateral_bw_radps",
        "bh_radps",
        "fc_min_hz",
        "omega_r_max_radps",
        "turn_bank_rad",
        "airspeed_needed_mps",
    )

    def as_dict(self) -> dict:
        d = {k: v for k, v in asdict(self).items() if k != "demand"}
        d["ends"] = [asdict(e) for e in self.ends]
        d.update({name: getattr(self, name) for name in self.DERIVED})
        d["reference"] = self.demand.as_dict()
        return d


def design_gains(
    airspeed_bw_hz: float,
    heading_bw_hz: float,
    v_r_mps: float,
    *,
    kx: float | None = None,
    ky: float | None = None,
    fc_hz: float | None = None,
    fs_hz: float | None = None,
    omega_r_max_radps: float = 0.0,
    separation: float = 5.0,
    sampling_factor: float = 30.0,
    fraction: float = DEFAULT_FRACTION,
    demand: ReferenceDemand | None = None,
    envelope_mps: tuple[float, float] | None = None,
    bank_limit_rad: float | None = None,
    wind_mps: float = 0.0,
    bank_fraction_max: float = BANK_FRACTION_MAX,
    ends: tuple[tuple[float, float, float], ...] = (),
    notes: tuple[str, ...] = (),
    gust_sigma_mps: float = 0.0,
) -> Design:
    """Design (or check) k_x, k_y and f_c from the inner-loop bandwidths [Hz], eqs. (26)-(28),
    and the reference's feasibility. Proposed gains are kept and checked; missing ones are
    ``fraction`` of their bound; no ``fc_hz`` proposes eq. (28)'s minimum. ``demand``: the
    reference's worst cases (default: V_r = ``v_r_mps`` at ``omega_r_max_radps``); the bank is
    checked with a ``bank_limit_rad``, the airspeeds with an ``envelope_mps`` (v_min, v_max).
    ``ends``: (V, B_v, B_psi [Hz]) at each end of the airspeeds flown (a gain at or above its
    bound there a violation); ``notes``: the caller's; ``gust_sigma_mps``: for ``marginal``."""
    _check_inputs(
        airspeed_bw_hz, heading_bw_hz, v_r_mps, separation, sampling_factor, fraction, wind_mps
    )
    _check_limits(envelope_mps, bank_limit_rad)
    proposed = kx is not None or ky is not None
    demand = demand or ReferenceDemand.constant(v_r_mps, omega_r_max_radps)
    lims = (envelope_mps, bank_limit_rad, wind_mps)
    kx = fraction * kx_bound(airspeed_bw_hz, separation) if kx is None else kx
    ky = fraction * ky_bound(heading_bw_hz, v_r_mps, separation) if ky is None else ky
    d = Design(
        airspeed_bw_hz=airspeed_bw_hz,
        heading_bw_hz=heading_bw_hz,
        v_r_mps=v_r_mps,
        kx=kx,
        ky=ky,
        fc_hz=fc_bound_hz(kx, ky, v_r_mps, sampling_factor) if fc_hz is None else fc_hz,
        fs_hz=fs_hz,
        separation=separation,
        sampling_factor=sampling_factor,
        gains_source="proposed" if proposed else f"auto ({fraction:g} of each bound)",
        demand=demand,
        bank_limit_rad=bank_limit_rad,
        envelope_mps=None if envelope_mps is None else tuple(envelope_mps),
        wind_mps=wind_mps,
        ends=tuple(end_margin(kx, ky, v, bv, bp, separation) for v, bv, bp in ends),
        marginal=tuple(feasibility_margins(demand, *lims, gust_sigma_mps, bank_fraction_max)),
    )
    found = _gain_violations(d) + _rate_violations(d, fc_hz) + end_violations(d.ends)
    found += feasibility_violations(demand, *lims, bank_fraction_max)
    found += _turn_rate_violations(d)
    return replace(d, violations=(*found, *notes))


def _turn_rate_violations(d: Design) -> list[str]:
    """The reference's turn rate against B_psi."""
    bpsi_radps = d.heading_bw_hz * HZ_TO_RADPS
    if d.omega_r_max_radps >= bpsi_radps:
        return [
            f"max|omega_r| = {d.omega_r_max_radps:g} rad/s >= B_psi = {bpsi_radps:.4g} rad/s: "
            "the reference turns faster than the heading autopilot can follow"
        ]
    return []


def kx_bound(airspeed_bw_hz: float, separation: float) -> float:
    """Eq. (26): k_x < B_v / n_sep [1/s], B_v in rad/s."""
    return airspeed_bw_hz * HZ_TO_RADPS / separation


def ky_bound(heading_bw_hz: float, v_r_mps: float, separation: float) -> float:
    """Eq. (27): k_y < B_psi / (n_sep V_r) [1/m], B_psi in rad/s."""
    return heading_bw_hz * HZ_TO_RADPS / (separation * v_r_mps)


def fc_bound_hz(kx: float, ky: float, v_r_mps: float, sampling_factor: float) -> float:
    """Eq. (28): 2 pi f_c >= n_samp B_h, B_h = max(k_x, k_y V_r)."""
    return sampling_factor * max(kx, ky * v_r_mps) / HZ_TO_RADPS


def _check_limits(envelope_mps, bank_limit_rad) -> None:
    if envelope_mps is not None and not 0 < envelope_mps[0] < envelope_mps[1]:
        raise ValueError(f"envelope_mps must be 0 < v_min < v_max, got {tuple(envelope_mps)}")
    if bank_limit_rad is not None and not 0 < bank_limit_rad < math.pi / 2:
        raise ValueError(f"bank_limit_rad must be in (0, pi/2), got {bank_limit_rad}")


def _check_inputs(
    airspeed_bw_hz, heading_bw_hz, v_r_mps, separation, sampling_factor, fraction, wind_mps
) -> None:
    """ValueError naming the first design input that is not a usable number."""
    for name, value in (
        ("airspeed_bw_hz", airspeed_bw_hz),
        ("heading_bw_hz", heading_bw_hz),
        ("v_r_mps", v_r_mps),
        ("separation", separation),
        ("sampling_factor", sampling_factor),
    ):
        if not 0 < value < math.inf:
            raise ValueError(f"{name} must be positive and finite, got {value}")
    if not 0 < fraction < 1:
        raise ValueError(f"fraction must be in (0, 1), got {fraction}")
    if not (math.isfinite(wind_mps) and wind_mps >= 0):
        raise ValueError(f"wind_mps must be a finite speed >= 0, got {wind_mps}")


def _gain_violations(d: Design) -> list[str]:
    """Eqs. (26)-(27): each gain positive and below its separation bound."""
    out: list[str] = []
    n = d.separation
    if not d.kx > 0:
        out.append(f"k_x = {d.kx:g} must be positive (eq. 26)")
    elif d.kx >= d.kx_max:
        out.append(
            f"k_x = {d.kx:g} 1/s >= k_x_max = B_v/{n:g} = {d.kx_max:.4g} 1/s (eq. 26): "
            f"the longitudinal loop is only {d.kx_max * n / d.kx:.2f}x slower than the "
            f"airspeed autopilot, not {n:g}x"
        )
    if not d.ky > 0:
        out.append(f"k_y = {d.ky:g} must be positive (eq. 27)")
    elif d.ky >= d.ky_max:
        out.append(
            f"k_y = {d.ky:g} 1/m >= k_y_max = B_psi/({n:g} V_r) = {d.ky_max:.4g} 1/m "
            f"(eq. 27): the lateral loop is only {d.ky_max * n / d.ky:.2f}x slower "
            f"than the heading autopilot, not {n:g}x"
        )
    return out


def _rate_violations(d: Design, fc_proposed_hz: float | None) -> list[str]:
    """Eq. (28): f_c fast enough for B_h; eq. (29): f_s a natural multiple of f_c."""
    out: list[str] = []
    if fc_proposed_hz is not None and fc_proposed_hz < d.fc_min_hz:
        out.append(
            f"f_c = {fc_proposed_hz:g} Hz < {d.sampling_factor:g} B_h / (2 pi) = "
            f"{d.fc_min_hz:.4g} Hz (eq. 28)"
        )
    if d.fs_hz is not None:
        ratio = d.fs_hz / d.fc_hz
        if ratio < 1 - RATIO_ATOL or abs(ratio - round(ratio)) > RATIO_ATOL:
            out.append(
                f"f_s / f_c = {d.fs_hz:g} / {d.fc_hz:g} = {ratio:.4g} is not a natural "
                "number (eq. 29): reference poses would not align with control samples"
            )
    return out
