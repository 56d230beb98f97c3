"""Identify a profile's loops on JSBSim and put the result beside the linearised prediction;
write the identified section into a copy of the profile (never into the package's own)."""

from __future__ import annotations

from pathlib import Path

from autopilot.kinds import AUTOPILOTS
from tracker.errors import UserError
from tracker.units import HZ_TO_RADPS


def run_identification(
    aircraft: str, v_mps: float, h_m: float, profile_file: Path | None = None
) -> tuple[dict, dict]:
    """(results per loop, summary dict with identified and linearised bandwidths) of the
    profile in ``profile_file`` (default: the airframe's own)."""
    from aircraft.jsbsim_plant import JSBSimPlant
    from aircraft.linear import linearize
    from aircraft.trim import trim
    from autopilot.identify.experiments import identify_all
    from autopilot.identify.linear_check import predicted_bandwidths_hz
    from autopilot.profile import load_profile, profile_path

    path = profile_file or profile_path(aircraft)
    if not path.is_file():
        raise UserError(f"no autopilot profile for {aircraft!r} (expected {path})")
    try:
        profile = load_profile(path)
    except (OSError, ValueError) as exc:
        raise UserError(f"profile: {str(exc).splitlines()[0]}") from None
    results = identify_all(aircraft, profile, v_mps, h_m)
    if not AUTOPILOTS.get(profile.kind).own_autopilot:
        plant = JSBSimPlant(aircraft)
        tr = trim(plant, v_mps, h_m, settings=profile.trim_settings())
        lin = predicted_bandwidths_hz(linearize(plant, tr, profile.trim_settings()), tr, profile)
    else:  # an airframe's own autopilot: no linear model of it here
        nan = float("nan")
        lin = {"stable": None} | {
            f"{pre}{n}_bw_hz": nan
            for n in ("airspeed", "heading", "altitude")
            for pre in ("", "continuous_")
        }
    return results, _summary(aircraft, path, v_mps, h_m, profile, results, lin)


def _summary(aircraft, path, v_mps, h_m, profile, results, lin) -> dict:
    """The identified and linearised bandwidths, fitted models and step metrics, by name."""
    summary: dict = {
        "aircraft": aircraft,
        "profile": str(path),
        "airspeed_mps": v_mps,
        "altitude_m": h_m,
        "rate_hz": profile.rate_hz,
    }
    for name, r in results.items():
        summary[f"{name}_bw_hz"] = r.bandwidth_hz
        summary[f"{name}_bw_radps"] = HZ_TO_RADPS * r.bandwidth_hz
        summary[f"{name}_fit_bw_hz"] = r.fit_bandwidth_hz
        summary[f"{name}_model"] = {
            "order": r.model.order,
            "gain": r.model.gain,
            "wn_radps": r.model.wn_radps,
            "zeta": r.model.zeta,
            "zero_radps": r.model.zero_radps,
            "delay_s": r.model.delay_s,
        }
        summary[f"{name}_step"] = {
            "size": r.spec.step,
            "unit": r.spec.unit,
            "rise_time_s": r.step.rise_time_s,
            "overshoot_pct": r.step.overshoot_pct,
            "settling_time_s": r.step.settling_time_s,
        }
    for name in ("airspeed", "heading", "altitude"):
        summary[f"linearized_{name}_bw_hz"] = lin[f"{name}_bw_hz"]  # sampled at rate_hz
        summary[f"linearized_continuous_{name}_bw_hz"] = lin[f"continuous_{name}_bw_hz"]
        summary[f"linearized_vs_identified_{name}"] = (
            lin[f"{name}_bw_hz"] / results[name].bandwidth_hz - 1.0
        )
    summary["linearized_stable"] = lin["stable"]
    return summary


def refuse_package_path(target: Path, option: str = "--write-profile") -> None:
    """UserError for a path inside the package's own data (its shipped profiles)."""
    from aircraft import DATA_DIR

    if target.resolve().is_relative_to(DATA_DIR.resolve()):
        raise UserError(
            f"{option}: {target} is inside the package ({DATA_DIR}); its profiles are "
            "regenerated deliberately with python tools/identify_profile.py or "
            "tools/tune_profile.py: give another path"
        )


def write_identified_profile(
    results: dict, source: Path, target: Path, v_mps: float, h_m: float
) -> str:
    """Write ``source`` with the ``identified`` point at ``v_mps`` replaced by ``results`` (the
    points at other airspeeds kept) to ``target``; returns the line saying what was written.
    The package's own profiles are refused: they are regenerated deliberately
    (tools/identify_profile.py)."""
    from autopilot.identify.experiments import to_identified
    from autopilot.profile import load_profile, write_identified

    refuse_package_path(target)
    ident = to_identified(results, v_mps, h_m)
    # the point at this airspeed replaced (or added), the others kept
    others = [p for p in load_profile(source).identified_points if p.airspeed_mps != v_mps]
    points = tuple(sorted([*others, ident], key=lambda p: p.airspeed_mps))
    write_identified(source, points if len(points) > 1 else ident, target)
    return (
        f"wrote the identified section (B_v {ident.airspeed_bw_hz:g} Hz, B_psi "
        f"{ident.heading_bw_hz:g} Hz, altitude {ident.altitude_bw_hz or float('nan'):g} Hz at "
        f"{v_mps:g} m/s, "
        f"{h_m:g} m) of {source} to {target}"
    )
