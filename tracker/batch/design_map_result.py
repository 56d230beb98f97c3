"""The flown design map as ``map.json``: every cell's class and metrics, the measured and the
linear boundaries, the conservatism of each rule with its spread over seeds and a
recommended design fraction (``tracker.batch.design_map`` explains each)."""

from __future__ import annotations

import math
from collections import Counter

import numpy as np

from tracker.batch.design_map import (
    RMS_WITHIN,
    Cell,
    RulePoint,
    axis_boundary,
    behaviour_of,
    design_lines,
)
from tracker.laws.stability import TrackingLoop, fc_boundary_hz, kx_boundary, ky_boundary
from tracker.sim.limit_cycle import CLASSES

LINEAR_GRID = 40  # points per axis of the linear spectral-radius map
LINEAR_SPAN = 100.0  # the linear boundaries are searched over 1/100 to 100x the rule bound


def _finite(x) -> float | None:
    return float(x) if x is not None and math.isfinite(x) else None


def cell_class(classes: list[str]) -> str:
    """The most common class of a cell's runs; a tie goes to the worse class."""
    c = Counter(classes)
    return max(c, key=lambda k: (c[k], CLASSES.index(k)))


def _spread(per_seed: list[tuple[float, str]]) -> dict:
    """The boundary's statistics over seeds (as a factor of the rule's bound)."""
    vals = [v for v, _ in per_seed if math.isfinite(v)] or [math.nan]
    return {
        "median": _finite(float(np.median(vals))),
        "min": _finite(min(vals)),
        "max": _finite(max(vals)),
        "per_seed": [{"factor": _finite(v), "kind": k} for v, k in per_seed],
    }


def _recommended(factors: list[float], rms: list[float | None], boundary: float) -> dict | None:
    """The largest factor (of the rule's bound) whose rms error is within RMS_WITHIN of the
    best along the axis, and its fraction of the measured boundary."""
    ok = [(f, r) for f, r in zip(factors, rms, strict=True) if r is not None]
    if not ok or boundary is None:
        return None
    best = min(r for _, r in ok)
    f = max(f for f, r in ok if r <= RMS_WITHIN * best)
    return {"factor": f, "fraction_of_boundary": f / boundary, "best_rms_pos_err_m": best}


def linear_boundaries(loop: TrackingLoop, rule: RulePoint, kx_f, ky_f) -> dict:
    """The linear model's boundaries on the map's axes (factors of the rule's bounds) along
    the lines the measured ones are taken on (``design_lines``), its f_c boundary at the
    design gains, and the spectral radius over the map for the figure's contour."""
    kxm, kym = rule.kx_max, rule.ky_max
    lo, hi = 1.0 / LINEAR_SPAN, LINEAR_SPAN
    i0, j0 = design_lines(rule, kx_f, ky_f)
    kx_b = kx_boundary(loop, ky_f[j0] * kym, rule.fc_hz, lo * kxm, hi * kxm) / kxm
    ky_b = ky_boundary(loop, kx_f[i0] * kxm, rule.fc_hz, lo * kym, hi * kym) / kym
    fc_b = fc_boundary_hz(loop, rule.kx, rule.ky, rule.fc_min_hz / LINEAR_SPAN, 1e3)
    gx = np.geomspace(min(kx_f), max(kx_f), LINEAR_GRID)
    gy = np.geomspace(min(ky_f), max(ky_f), LINEAR_GRID)
    rho = [[loop.spectral_radius(x * kxm, y * kym, rule.fc_hz) for y in gy] for x in gx]
    return {
        "kx_factor": _finite(kx_b),
        "ky_factor": _finite(ky_b),
        "fc_hz": _finite(fc_b),
        "conservatism": {
            "kx": _finite(kx_b),
            "ky": _finite(ky_b),
            "fc": _finite(rule.fc_min_hz / fc_b) if fc_b and math.isfinite(fc_b) else None,
        },
        "grid": {"kx_factors": gx.tolist(), "ky_factors": gy.tolist(), "spectral_radius": rho},
    }


def map_cells(rows: list[dict], cs: list[Cell], rule: RulePoint) -> list[dict]:
    """Every cell with its runs' classes and rms position errors (run r: seed r)."""
    by_cell: dict[int, list[dict]] = {}
    for r in sorted(rows, key=lambda r: r["idx"]):
        by_cell.setdefault(r["params"]["cell"], []).append(r)
    out = []
    for k, c in enumerate(cs):
        rs = by_cell.get(k, [])
        classes = [behaviour_of(r) for r in rs]
        rms = [(r.get("metrics") or {}).get("rms_pos_err_m") for r in rs]
        conv = all(x == "converged" for x in classes) and bool(classes)
        out.append(
            {
                "kind": c.kind,
                "i": c.i,
                "j": c.j,
                "k_x": c.kx,
                "k_y": c.ky,
                "fc_hz": c.fc_hz,
                "kx_factor": c.kx / rule.kx_max,
                "ky_factor": c.ky / rule.ky_max,
                "class": cell_class(classes) if classes else None,
                "classes": classes,
                "rms_pos_err_m": [_finite(x) for x in rms],
                "mean_rms_pos_err_m": _finite(float(np.mean(rms))) if conv else None,
            }
        )
    return out


def _per_seed(cells_along: list[dict], factors: list[float], runs: int, upward=True) -> dict:
    """The boundary along a line of cells for each seed, and its spread."""
    return _spread(
        [
            axis_boundary(factors, [c["classes"][r] == "converged" for c in cells_along], upward)
            for r in range(runs)
        ]
    )


def _rate(rate: list[dict], rule: RulePoint, runs: int) -> tuple[dict, float | None, dict | None]:
    """(measured f_c boundary, its conservatism, the recommended f_c): the lowest rate whose
    rms error is within RMS_WITHIN of the best."""
    fcs = [c["fc_hz"] for c in rate]
    fc_s = _per_seed(rate, fcs, runs, upward=False)
    cons = rule.fc_min_hz / fc_s["median"] if fc_s["median"] else None
    ok = [(f, c["mean_rms_pos_err_m"]) for f, c in zip(fcs, rate, strict=True)]
    ok = [(f, r) for f, r in ok if r is not None]
    if not ok:
        return fc_s, cons, None
    best = min(r for _, r in ok)
    f = min(f for f, r in ok if r <= RMS_WITHIN * best)
    return fc_s, cons, {"fc_hz": f, "rule_fraction": f / rule.fc_min_hz, "best_rms_pos_err_m": best}


def assemble(
    rows: list[dict],
    cs: list[Cell],
    rule: RulePoint,
    kx_f: list[float],
    ky_f: list[float],
    runs: int,
    linear: dict,
) -> dict:
    """map.json's content from the batch rows (every run must have a row)."""
    cells = map_cells(rows, cs, rule)
    gain = {(c["i"], c["j"]): c for c in cells if c["kind"] == "gain"}
    rate = [c for c in cells if c["kind"] == "rate"]
    i0, j0 = design_lines(rule, kx_f, ky_f)
    ix = range(len(kx_f))
    col = [gain[(i, j0)] for i in ix]
    row = [gain[(i0, j)] for j in range(len(ky_f))]
    kx_s, ky_s = _per_seed(col, kx_f, runs), _per_seed(row, ky_f, runs)
    result = {
        "rule": {
            "v_r_mps": rule.v_r_mps,
            "bandwidths_hz": list(rule.bandwidths_hz),
            "kx_max": rule.kx_max,
            "ky_max": rule.ky_max,
            "fc_min_hz": rule.fc_min_hz,
            "design": {"k_x": rule.kx, "k_y": rule.ky, "fc_hz": rule.fc_hz},
        },
        "axes": {"kx_factors": kx_f, "ky_factors": ky_f, "fc_hz": [c["fc_hz"] for c in rate]},
        "runs_per_cell": runs,
        "cells": cells,
        "measured": {
            "kx_factor": kx_s,
            "ky_factor": ky_s,
            "kx_factor_per_ky": [
                _finite(axis_boundary(kx_f, [gain[(i, j)]["class"] == "converged" for i in ix])[0])
                for j in range(len(ky_f))
            ],
            "along": {"kx_at_ky_factor": ky_f[j0], "ky_at_kx_factor": kx_f[i0]},
        },
        "linear": linear,
        "conservatism": {"kx": kx_s["median"], "ky": ky_s["median"]},
        "recommended": {
            "kx": _recommended(kx_f, [c["mean_rms_pos_err_m"] for c in col], kx_s["median"]),
            "ky": _recommended(ky_f, [c["mean_rms_pos_err_m"] for c in row], ky_s["median"]),
        },
    }
    if rate:
        fc_s, cons, rec = _rate(rate, rule, runs)
        result["measured"]["fc_hz"] = fc_s
        result["conservatism"]["fc"] = cons
        if rec:
            result["recommended"]["fc"] = rec
    return result
