"""A fleet scenario as one single-vehicle scenario per vehicle.

Vehicle i flies the top level with its own keys merged in (``tracker.sim.fleet_sections``;
its events: ``tracker.sim.fleet_events``), named ``<scenario>/<id>``, with its own seed:
child i of ``SeedSequence(seed).spawn(n + 1)`` (child n seeds the network's losses), so each
vehicle has its own noise and turbulence streams and the same seed gives the same fleet.
"""

from __future__ import annotations

import numpy as np
from pydantic import ValidationError

from tracker.config import first_error
from tracker.sim.fleet_events import check_fleet_events, vehicle_events
from tracker.sim.kinds import aircraft_kind

SEED_BITS = 53  # a scenario seed is at most 2**53 (exact in JSON)


def fleet_seeds(seed: int, n: int) -> tuple[list[int], np.random.SeedSequence]:
    """(one integer seed per vehicle, the network's seed sequence)."""
    children = np.random.SeedSequence(seed).spawn(n + 1)
    ints = [int(c.generate_state(1, np.uint64)[0] >> np.uint64(64 - SEED_BITS)) for c in children]
    return ints[:n], children[n]


def _merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _merge(out[k], v)
        else:
            out[k] = v
    return out


def _raw_vehicle(scn, i: int, seed: int) -> dict:
    v = scn.vehicles[i]
    base = scn.model_dump(mode="json", exclude={"vehicles", "coordination", "montecarlo"})
    over = v.overrides()
    for section in ("initial", "trajectory"):  # a whole section: never half from the top
        if section in over:
            base.pop(section, None)
    own = over.pop("events", [])
    raw = _merge(base, over)
    raw["events"] = vehicle_events(base.get("events", []), own)
    kind = aircraft_kind(over["aircraft"]) if "aircraft" in over else None
    if kind is not None and kind.load_profile is None and "profile" not in over:
        raw.pop("profile", None)  # the top level's profile does not apply to a kind flying none
    raw["name"] = f"{scn.name}/{v.id}"[:200]
    raw["seed"] = seed
    return raw


def vehicle_scenarios(scn) -> list:
    """The scenario each vehicle flies, in the order of ``vehicles``."""
    from tracker.sim.scenario import Scenario

    seeds, _ = fleet_seeds(scn.seed, len(scn.vehicles))
    out = []
    for i, seed in enumerate(seeds):
        out.append(Scenario.model_validate(_raw_vehicle(scn, i, seed)))
    return out


def check_vehicles(scn) -> None:
    """Every vehicle's scenario validates; ValueError naming ``vehicles.<i>`` and the key."""
    from tracker.sim.fleet_sections import check_fleet

    check_fleet(scn.vehicles, scn.coordination, scn.sim_hz)
    check_fleet_events(scn)
    try:
        scns = vehicle_scenarios(scn)
    except ValidationError as exc:
        i = _failing(scn)
        raise ValueError(f"vehicles.{i} ({scn.vehicles[i].id}): {first_error(exc)}") from None
    mc = scn.montecarlo
    if mc is not None and mc.initial_error != type(mc.initial_error)():
        given = [v.id for v in scn.vehicles if v.initial is not None]
        if given:
            raise ValueError(
                f"montecarlo.initial_error: has no effect on the vehicles that give their own "
                f"initial ({', '.join(given)}): it disperses the top level's"
            )
    for i, vs in enumerate(scns):
        if vs.tracker.fc_hz != scn.tracker.fc_hz:
            raise ValueError(
                f"vehicles.{i}.tracker.fc_hz: a fleet shares one control rate (the top level's "
                f"{scn.tracker.fc_hz:g} Hz): the vehicles take their control samples together"
            )


def _failing(scn) -> int:
    from tracker.sim.scenario import Scenario

    seeds, _ = fleet_seeds(scn.seed, len(scn.vehicles))
    for i, seed in enumerate(seeds):
        try:
            Scenario.model_validate(_raw_vehicle(scn, i, seed))
        except ValidationError:
            return i
    return 0
