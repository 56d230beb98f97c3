"""The tracking laws a scenario selects by name (``tracker.law``): one ``LawEntry`` each.

Adding a law is one module under ``tracker/laws/`` and one ``register_law`` call here: its
name, the pydantic model of its own parameters (validated with the scenario: unknown keys are
errors), a factory from those parameters and the run's ``LawContext`` (the designed gains, the
envelope, the identified bandwidths) to the law object, and what the law declares: whether it
commands bank (``needs_bank``), whether Proposition 2's exponential bound holds for it
(``prop2_bound``), what it does when the envelope clips its speed (``saturation_note``).
A law from another package registers through the entry-point group ``uavtrack_sim.laws``
(``tracker.plugins``; docs/guide/extending.md). The package's own laws are imported by their
factories, when a flight makes one: validating a scenario needs only their parameters' models
(``tracker.laws.params``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from tracker.config import Frozen
from tracker.laws.params import KanayamaParams, L1Params, NpfgParams, VectorFieldParams
from tracker.plugins import Registry
from tracker.units import HZ_TO_RADPS

if TYPE_CHECKING:  # the laws' own modules: imported by the factories below
    from tracker.laws.base import Envelope, TrackingLaw
    from tracker.laws.design import Design
    from tracker.laws.path import ReferencePath


@dataclass(frozen=True)
class LawContext:
    """What the builder knows when it makes a law: the design of eqs. (26)-(28) (gains
    ``auto`` or given), the airspeed envelope, the identified inner-loop bandwidths [Hz] and
    the scenario's turn-rate feedforward switch; for the path-following laws the reference
    path (``tracker.laws.path``) and the autopilot's bank limit (None: the aircraft has no
    bank command, so a law that commands bank cannot fly it)."""

    design: Design
    envelope: Envelope
    bandwidths_hz: tuple[float, float]
    turn_rate_feedforward: bool
    path: ReferencePath | None = None
    bank_limit_rad: float | None = None

    def the_path(self, law: str) -> ReferencePath:
        if self.path is None:
            raise ValueError(f"tracker.law: {law} follows the reference path, and none was given")
        return self.path


@dataclass(frozen=True)
class LawEntry:
    """A law as the registry knows it: its name, its own keys under ``tracker.law``, its
    factory, a one-line summary (catalogue, error messages), and what it declares."""

    name: str
    params: type[Frozen]  # the law's own keys under tracker.law
    make: Callable[[Frozen, LawContext], TrackingLaw]
    summary: str
    turn_rate_feedforward: bool = True  # reads tracker.turn_rate_feedforward (else: no effect)
    needs_bank: bool = False  # commands bank: needs an aircraft with a bank loop
    prop2_bound: bool = False  # its error obeys Proposition 2's bound ||chi0|| exp(-k t)
    saturation_note: str = ""  # what it does when the envelope clips its speed (events)
    # the law offers ``held(ref, nav) -> (course held, ground speed held)`` (events report
    # the stretches where either is lost)
    reports_held: bool = False

    def build(self, params: Frozen, ctx: LawContext) -> TrackingLaw:
        """The law, checked against what the aircraft offers (a bank command)."""
        if self.needs_bank and ctx.bank_limit_rad is None:
            raise ValueError(
                f"tracker.law: {self.name} commands bank; this aircraft has no bank command "
                "(the kinematic aircraft flies heading commands only)"
            )
        return self.make(params, ctx)


LAWS: Registry[LawEntry] = Registry("law", LawEntry, "uavtrack_sim.laws")


def register_law(
    name: str,
    params: type[Frozen],
    make: Callable[[Frozen, LawContext], TrackingLaw],
    summary: str,
    turn_rate_feedforward: bool = True,
    *,
    needs_bank: bool = False,
    prop2_bound: bool = False,
    saturation_note: str = "",
    reports_held: bool = False,
) -> LawEntry:
    """Make a law selectable as ``tracker.law: NAME`` (or ``{kind: NAME, ...params}``).
    ``turn_rate_feedforward``: whether the law reads ``tracker.turn_rate_feedforward`` (a law
    that commands bank has its own curvature term, or none, and says so with False)."""
    entry = LawEntry(
        name,
        params,
        make,
        summary,
        turn_rate_feedforward,
        needs_bank,
        prop2_bound,
        saturation_note,
        reports_held,
    )
    return LAWS.register(entry)


def law_entry(name: str) -> LawEntry:
    """The registered law ``name``; ValueError (``UnknownName``) listing the known ones."""
    return LAWS.get(name)


class Low2010Params(Frozen):
    """The paper's law has no parameters of its own: its gains come from ``tracker.gains``
    (designed by eqs. 26-28 or given) and its feedforward from ``tracker.turn_rate_feedforward``."""


def _make_low2010(params: Frozen, ctx: LawContext) -> TrackingLaw:
    from tracker.laws.low2010 import Gains, Low2010

    return Low2010(Gains(ctx.design.kx, ctx.design.ky), ctx.envelope, ctx.turn_rate_feedforward)


register_law(
    "low2010",
    Low2010Params,
    _make_low2010,
    "Low (2010) eqs. (8), (22)-(23): V_c = k_x x_e + V_r cos psi_e, psi_c = psi_r + atan(k_y y_e)",
    prop2_bound=True,
)


class Low2010WindParams(Frozen):
    """No keys of its own either: the gains and the feedforward switch are the paper's law's
    (``tracker.gains``, ``tracker.turn_rate_feedforward``), the wind comes from the navigation
    (``tracker.wind_estimate``)."""


def _make_low2010_wind(params: Frozen, ctx: LawContext) -> TrackingLaw:
    from tracker.laws.low2010 import Gains
    from tracker.laws.low2010_wind import Low2010Wind

    return Low2010Wind(Gains(ctx.design.kx, ctx.design.ky), ctx.envelope, ctx.turn_rate_feedforward)


register_law(
    "low2010_wind",
    Low2010WindParams,
    _make_low2010_wind,
    "eqs. (22)-(23) in the ground frame (course, ground speed) through the wind triangle with "
    "the wind estimate; the envelope holds the path first (our extension)",
    prop2_bound=True,
    saturation_note="the course is held where the envelope allows it and the ground speed along "
    "it clipped: the along-track error absorbs what the envelope cannot give",
    reports_held=True,
)


def _make_l1(p: Frozen, ctx: LawContext) -> TrackingLaw:
    from tracker.laws.l1 import make_l1

    d = ctx.design
    return make_l1(p, ctx.the_path("l1"), ctx.envelope, d.lateral_bw_radps, d.kx)


def _make_npfg(p: Frozen, ctx: LawContext) -> TrackingLaw:
    from tracker.laws.npfg import make_npfg

    d, b_psi = ctx.design, HZ_TO_RADPS * ctx.bandwidths_hz[1]
    return make_npfg(p, ctx.the_path("npfg"), ctx.envelope, d.lateral_bw_radps, d.kx, b_psi)


def _make_vector_field(p: Frozen, ctx: LawContext) -> TrackingLaw:
    from tracker.laws.vector_field import make_vector_field

    path = ctx.the_path("vector_field")
    d = ctx.design
    return make_vector_field(p, path, ctx.envelope, d.ky, d.kx, ctx.turn_rate_feedforward)


def _make_kanayama(p: Frozen, ctx: LawContext) -> TrackingLaw:
    from tracker.laws.kanayama import make_kanayama

    return make_kanayama(p, ctx.envelope, ctx.design.ky, ctx.design.kx)


register_law(
    "l1",
    L1Params,
    _make_l1,
    "Park, Deyst and How (2004), as ArduPilot's AP_L1_Control: a = 4 zeta^2 V_g^2 sin(eta) / L1,"
    " L1 = zeta P V_g / pi, bank = atan(a / g), on the reference path",
    turn_rate_feedforward=False,
    needs_bank=True,
)
register_law(
    "npfg",
    NpfgParams,
    _make_npfg,
    "Stastny and Siegwart (2019), as PX4's npfg: look-ahead bearing inside the track-error bound,"
    " wind-triangle feasibility, curvature feed-forward, bank = atan(a / g)",
    turn_rate_feedforward=False,
    needs_bank=True,
)
register_law(
    "vector_field",
    VectorFieldParams,
    _make_vector_field,
    "Nelson, Barber, McLain and Beard (2007): chi_d = chi_p - chi_inf (2/pi) atan(k e) about the"
    " nearest point, flown as a heading through the wind triangle",
)
register_law(
    "kanayama",
    KanayamaParams,
    _make_kanayama,
    "Kanayama et al. (1990): v = V_r cos th_e + k_x x_e, omega = omega_r + V_r (k_y y_e"
    " + k_psi sin th_e), on the ground track",
    turn_rate_feedforward=False,
    needs_bank=True,
)
