"""The measured factors shipped with an airframe (``aircraft/models/<name>/design_map.json``,
written by ``python tools/design_maps.py``): what ``design --aircraft NAME`` prints beside the
rules' bounds, so "how far can I push" has an answer before a map is flown."""

from __future__ import annotations

import json
from pathlib import Path

from aircraft import MODELS_DIR

SHIPPED_FILE = "design_map.json"


def shipped_path(aircraft: str) -> Path:
    return MODELS_DIR / aircraft / SHIPPED_FILE


def digest(m: dict, *, noise: str, command: str) -> dict:
    """The part of a map.json an airframe ships: the boundaries and the recommendation."""
    meas = m["measured"]
    keep = ("kx_factor", "ky_factor", "fc_hz")
    return {
        "scenario": m["scenario"]["name"],
        "noise": noise,
        "command": command,
        "runs_per_cell": m["runs_per_cell"],
        "grid": m["grid"],
        "rule": m["rule"],
        "measured": {  # grid_end: the boundary lies beyond the grid (a lower bound)
            k: {s: meas[k][s] for s in ("median", "min", "max")}
            | {"grid_end": any(p["kind"] == "above" for p in meas[k]["per_seed"])}
            for k in keep
            if k in meas
        },
        "conservatism": m["conservatism"],
        "linear": m["linear"]["conservatism"] | {"inner_loops": m["linear"]["inner_loops"]},
        "recommended": m["recommended"],
    }


def shipped_lines(aircraft: str) -> list[str]:
    """The lines ``design`` prints for ``aircraft`` (a note when it ships no map)."""
    path = shipped_path(aircraft)
    if not path.is_file():
        return [f"no measured map is shipped for {aircraft!r} (uavtrack-sim design-map flies one)"]
    maps = json.loads(path.read_text())
    lines = [f"measured on {aircraft} (uavtrack-sim design-map, {path.name}):"]
    for d in maps["maps"]:
        c, r = d["conservatism"], d["recommended"]
        head = f"  {d['scenario']} at V_r {d['rule']['v_r_mps']:g} m/s, {d['noise']}:"
        parts = []
        for k, name in (("kx", "k_x"), ("ky", "k_y")):
            if c.get(k):
                s = d["measured"][f"{k}_factor"]
                rec = r.get(k) or {}
                keep = f", keep {rec['factor']:.2g}x for the best rms" if rec else ""
                least = "at least " if s.get("grid_end") else ""
                parts.append(
                    f"{name} converges up to {least}{c[k]:.2g}x its bound (seeds "
                    f"{s['min']:.2g}-{s['max']:.2g}){keep}"
                )
        if c.get("fc"):
            least = "at least " if d["measured"]["fc_hz"].get("grid_end") else ""
            parts.append(f"eq. (28) asks {least}{c['fc']:.2g}x the lowest f_c that converges")
        lines.append(head + " " + "; ".join(parts or ["no boundary inside the grid"]))
    return lines
