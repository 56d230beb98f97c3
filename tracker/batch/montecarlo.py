"""Monte-Carlo dispersions: the ``montecarlo:`` section and the per-run parameters.

Each run's parameters follow from (root seed, run index) alone: run i draws from
``SeedSequence(root_seed, spawn_key=(i,))`` in a fixed order, so results do not depend on the
number of workers, their order, or the engine. A run is the base scenario plus overrides.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import yaml

from aircraft import DEFAULT_AIRCRAFT, MODELS_DIR
from tracker.sim.atmosphere import level_wind_at_20ft_mps
from tracker.sim.dispersions import Grid, MonteCarloSpec
from tracker.sim.kinds import aircraft_kind

ORDER = (
    "x_e_m",
    "y_e_m",
    "psi_e_rad",
    "wind_speed_mps",
    "wind_from_deg",
    "turbulence_severity",
    "mass_scale",
    "inertia_scale",
    "pid_gain_scale",
    "inner_bw_scale",
)  # append only: the draw order fixes every run
MC_KEYS = {
    "x_e_m": "initial_error.x_e_m",
    "y_e_m": "initial_error.y_e_m",
    "psi_e_rad": "initial_error.psi_e_rad",
    "wind_speed_mps": "wind.speed_mps",
    "wind_from_deg": "wind.from_deg",
}  # the montecarlo keys of the parameters whose names differ
GRID_ORDER = ("law", *ORDER)  # the axes of a sweep (``dist: grid``), the first varying slowest


def run_seed(root_seed: int, index: int) -> int:
    """The noise seed of run ``index``: independent of workers and order."""
    ss = np.random.SeedSequence(root_seed, spawn_key=(index, 1))
    return int(ss.generate_state(1, dtype=np.uint32)[0])


def draw_params(spec: MonteCarloSpec, base: dict, root_seed: int, index: int) -> dict:
    """The dispersed parameters of run ``index`` (only those the spec disperses): floats, and
    the law's registry name under ``law`` when the law is dispersed; ``grid`` lists the
    parameters swept by a ``grid`` (the law's aside)."""
    rng = np.random.default_rng(np.random.SeedSequence(root_seed, spawn_key=(index, 0)))
    e = spec.initial_error
    sources = {
        "x_e_m": e.x_e_m,
        "y_e_m": e.y_e_m,
        "psi_e_rad": e.psi_e_rad,
        "wind_speed_mps": spec.wind.speed_mps if spec.wind else None,
        "wind_from_deg": spec.wind.from_deg if spec.wind else None,
        "turbulence_severity": spec.turbulence_severity,
        "mass_scale": spec.mass_scale,
        "inertia_scale": spec.inertia_scale,
        "pid_gain_scale": spec.pid_gain_scale,
        "inner_bw_scale": spec.inner_bw_scale,
    }
    swept = grid_cell({"law": spec.law, **sources}, index)
    out: dict = {}
    for name in ORDER:
        d = sources[name]
        if isinstance(d, Grid):
            out[name] = swept[name]  # nothing drawn: the order of the draws is unchanged
            continue
        try:
            value = d.draw(rng) if d is not None else None  # draw even when unused: stable order
        except (OverflowError, ValueError) as exc:  # e.g. an infinite bound
            raise ValueError(f"montecarlo.{MC_KEYS.get(name, name)}: cannot draw ({exc})") from None
        if d is not None:
            out[name] = value
    for name, v in out.items():  # before any rounding: a NaN or infinite draw is a bad spec
        if not math.isfinite(v):
            key = MC_KEYS.get(name, name)
            raise ValueError(f"montecarlo.{key}: run {index} draws {v} (must be finite)")
    if "turbulence_severity" in out:
        out["turbulence_severity"] = float(min(7, max(0, round(out["turbulence_severity"]))))
    if spec.gains is not None:
        g = spec.gains
        i = index % (len(g.k_x) * len(g.k_y))
        out["k_x"], out["k_y"] = g.k_x[i // len(g.k_y)], g.k_y[i % len(g.k_y)]
    if spec.law is not None:
        vals = spec.law.values
        out["law"] = swept["law"] if spec.law.dist == "grid" else vals[int(rng.integers(len(vals)))]
    out.update(_event_draws(spec, base, rng, index))  # last: the earlier draws are unchanged
    out["seed"] = run_seed(root_seed, index)
    grids = [name for name in ORDER if isinstance(sources[name], Grid)]
    grids += ["k_x", "k_y"] if spec.gains is not None else []
    if grids:  # what the report may sweep over: the grids only, never a random draw
        out["grid"] = grids
    return out


def _event_draws(spec: MonteCarloSpec, base: dict, rng: np.random.Generator, index: int) -> dict:
    """The timed events' draws (``montecarlo.events``), as ``event<i>.<key>`` parameters."""
    out: dict = {}
    n = len(base.get("events") or ())
    for e in spec.events:
        if e.event >= n:  # at the batch's plan, before any run (``run`` ignores montecarlo)
            raise ValueError(f"montecarlo.events: event {e.event} is not in events ({n} given)")
        values = [(v.key, v.draw) for v in e.values]
        for key, d in (("at_s", e.at_s), ("happens", e.happens), *values):
            if d is None:
                continue
            v = d.draw(rng)
            if not math.isfinite(v):
                raise ValueError(f"montecarlo.events: run {index} draws {v} for {key}")
            out[f"event{e.event}.{key}"] = v
    return out


def event_overrides(params: dict) -> list[tuple[str, object]]:
    """The scenario overrides of the events' draws: ``events.<i>.<key>``."""
    ov: list[tuple[str, object]] = []
    for name, v in params.items():
        if (m := re.fullmatch(r"event([0-9]+)\.(.+)", name)) is not None:
            key = m.group(2)
            ov.append((f"events.{m.group(1)}.{key}", bool(v) if key == "happens" else v))
    return ov


def grid_cell(sources: dict, index: int) -> dict:
    """The values of every ``grid`` among ``sources`` for run ``index``: cell index mod the
    number of cells of their product, in GRID_ORDER (the first varying slowest)."""
    axes = [
        (name, d.values)
        for name in GRID_ORDER
        if (d := sources.get(name)) is not None and d.dist == "grid"
    ]
    cell = index % math.prod(len(v) for _, v in axes) if axes else 0
    out = {}
    for name, values in reversed(axes):
        cell, j = divmod(cell, len(values))
        out[name] = values[j]
    return out


def _turbulence(sev: int, base: dict) -> list[tuple[str, object]]:
    """A drawn severity index: a level (3, 4, 6) brings its own wind at 20 ft
    (``tracker.sim.atmosphere``); the others fly 5 m/s unless the scenario gives one."""
    ov: list[tuple[str, object]] = [("turbulence.severity", sev)]
    given = base.get("turbulence", {}).get("wind_at_20ft_mps")
    if sev and not given and level_wind_at_20ft_mps(sev) is None:
        ov.append(("turbulence.wind_at_20ft_mps", 5.0))
    return ov


def overrides_for(
    params: dict, base: dict, work_dir: Path, write: bool = True
) -> list[tuple[str, object]]:
    """Scenario overrides (dotted keys) that realise ``params``; may write files in work_dir
    (``write=False``: nothing is written, the unscaled airframe and profile stand in for the
    scaled copies, so the overrides can be validated before the batch creates anything)."""
    ov: list[tuple[str, object]] = [("seed", int(params["seed"]))]
    init = base.get("initial", {})
    for key in ("x_e_m", "y_e_m", "psi_e_rad"):
        if key in params:
            if "tracking_error" not in init:
                raise ValueError("montecarlo.initial_error needs initial.tracking_error")
            ov.append((f"initial.tracking_error.{key}", params[key]))
    if "wind_speed_mps" in params:
        frm = math.radians(params.get("wind_from_deg", 270.0))
        v = params["wind_speed_mps"]
        # FROM frm means the air moves TOWARD frm + 180 deg
        ov += [("wind.north_mps", -v * math.cos(frm)), ("wind.east_mps", -v * math.sin(frm))]
    if "turbulence_severity" in params:
        ov += _turbulence(int(params["turbulence_severity"]), base)
    if "k_x" in params:
        ov.append(("tracker.gains", {"k_x": params["k_x"], "k_y": params["k_y"]}))
    if "law" in params:
        ov.append(("tracker.law", params["law"]))
    return ov + event_overrides(params) + _aircraft_overrides(params, base, work_dir, write)


def _aircraft_overrides(
    params: dict, base: dict, work_dir: Path, write: bool
) -> list[tuple[str, object]]:
    """The overrides of the dispersions that act on the aircraft, as its kind allows."""
    ov: list[tuple[str, object]] = []
    aircraft = base.get("aircraft", DEFAULT_AIRCRAFT)
    kind = aircraft_kind(aircraft)
    if "inner_bw_scale" in params:
        if "kinematic" not in kind.acts_on:  # the kinematic section's inner loops
            raise ValueError("montecarlo.inner_bw_scale applies to aircraft: kinematic")
        k = base.get("kinematic", {})
        s = params["inner_bw_scale"]
        ov += [
            ("kinematic.airspeed_bw_hz", k.get("airspeed_bw_hz", 0.3) * s),
            ("kinematic.heading_bw_hz", k.get("heading_bw_hz", 0.2) * s),
        ]
    if "mass_scale" in params or "inertia_scale" in params:
        xml = scaled_airframe(
            aircraft,
            params.get("mass_scale", 1.0),
            params.get("inertia_scale", 1.0),
            work_dir,
            write,
        )
        ov.append(("aircraft", str(xml)))
        if not base.get("profile"):
            ov.append(("profile", str(MODELS_DIR / aircraft / "autopilot.yaml")))
    if "pid_gain_scale" in params:
        if kind.load_profile is None:  # no autopilot profile, no PIDs to scale
            raise ValueError(
                "montecarlo.pid_gain_scale applies to JSBSim aircraft (autopilot PIDs)"
            )
        ov.append(
            (
                "profile",
                str(scaled_profile(base, aircraft, params["pid_gain_scale"], work_dir, write)),
            )
        )
    return ov


def scaled_airframe(
    aircraft: str, mass_scale: float, inertia_scale: float, work: Path, write: bool = True
) -> Path:
    """A copy of our airframe with mass and inertia scaled (model name kept); without
    ``write``, the airframe itself."""
    src = MODELS_DIR / aircraft / f"{aircraft}.xml"
    if not src.is_file():
        raise ValueError(f"mass/inertia dispersion needs one of our airframes, not {aircraft!r}")
    text = src.read_text()

    def scale(tag: str, factor: float, t: str) -> str:
        pat = re.compile(rf"(<{tag} unit=\"[^\"]+\">)([-0-9.eE+]+)(</{tag}>)")
        return pat.sub(lambda m: f"{m.group(1)}{float(m.group(2)) * factor:.6g}{m.group(3)}", t)

    text = scale("emptywt", mass_scale, text)
    for tag in ("ixx", "iyy", "izz", "ixz"):
        text = scale(tag, inertia_scale, text)
    if not write:
        return src
    text = _mark_derived(text, src)
    dst = work / "models" / aircraft / f"{aircraft}.xml"
    dst.parent.mkdir(parents=True, exist_ok=True)
    dst.write_text(text)
    return dst


def _mark_derived(text: str, src: Path) -> str:
    """``text`` with a comment naming the SHA-256 of the airframe it was derived from: the
    source's profile (its ``airframe`` record) still belongs to the scaled copy."""
    import hashlib

    from autopilot.profile import DERIVED_MARK

    mark = f"<!-- {DERIVED_MARK}{hashlib.sha256(src.read_bytes()).hexdigest()} -->\n"
    head, sep, rest = text.partition("?>\n") if text.startswith("<?xml") else ("", "", text)
    return head + sep + mark + rest


def scaled_profile(base: dict, aircraft: str, factor: float, work: Path, write: bool = True):
    """The autopilot profile with every PID gain scaled, written into ``work``; without
    ``write``, the profile itself (its gains checked)."""
    src = Path(base["profile"]) if base.get("profile") else MODELS_DIR / aircraft / "autopilot.yaml"
    try:
        raw = yaml.safe_load(src.read_text())
        for key in ("airspeed", "roll", "pitch"):
            for g in ("kp", "ki", "kd"):
                if g in raw[key]:
                    raw[key][g] *= factor
        raw["heading"]["kp"] *= factor
        for g in ("kp", "ki", "kd"):
            raw["altitude"]["pid"][g] = raw["altitude"]["pid"].get(g, 0.0) * factor
    except (OSError, yaml.YAMLError, LookupError, TypeError, AttributeError) as exc:
        raise ValueError(
            f"montecarlo.pid_gain_scale: cannot scale the gains of the profile {src} ({exc!r})"
        ) from None
    if not write:
        return src
    dst = work / "autopilot.yaml"
    dst.parent.mkdir(parents=True, exist_ok=True)
    dst.write_text(yaml.safe_dump(raw, sort_keys=False))
    return dst
