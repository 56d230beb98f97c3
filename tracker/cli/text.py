"""Plain-text tables for the terminal (no dependency: they must print in any CI log)."""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the design (and numpy behind it) only for the ``design`` command
    from tracker.laws.design import Design


def table(rows: Iterable[tuple[str, str]], title: str | None = None) -> str:
    rows = list(rows)
    w = max(len(k) for k, _ in rows)
    lines = [title, "-" * len(title)] if title else []
    lines += [f"{k:<{w}}  {v}" for k, v in rows]
    return "\n".join(lines)


def design_table(d: Design) -> str:
    rows = [
        ("B_v / B_psi", f"{d.airspeed_bw_hz:g} Hz / {d.heading_bw_hz:g} Hz"),
        ("V_r", f"{d.v_r_mps:g} m/s"),
        ("k_x_max = B_v/n (26)", f"{d.kx_max:.4g} 1/s"),
        ("k_y_max = B_psi/(n V_r) (27)", f"{d.ky_max:.4g} 1/m"),
        ("k_x", f"{d.kx:.4g} 1/s  ({d.kx_margin:.0%} of bound, {d.gains_source})"),
        ("k_y", f"{d.ky:.4g} 1/m  ({d.ky_margin:.0%} of bound)"),
        ("lateral bw k_y V_r (25)", f"{d.lateral_bw_radps:.4g} rad/s"),
        ("B_h = max(k_x, k_y V_r)", f"{d.bh_radps:.4g} rad/s"),
        ("f_c min (28)", f"{d.fc_min_hz:.4g} Hz"),
        ("f_c", f"{d.fc_hz:.4g} Hz"),
    ]
    if d.fs_hz is not None:
        rows.append(("f_s", f"{d.fs_hz:g} Hz"))
    if d.turn_bank_rad is not None:
        lim = "" if d.bank_limit_rad is None else f" (limit {math.degrees(d.bank_limit_rad):g} deg)"
        rows.append(
            ("turn bank atan(V_r w_r / g)", f"{math.degrees(d.turn_bank_rad):.1f} deg{lim}")
        )
    if d.airspeed_needed_mps is not None and d.envelope_mps is not None:
        lo, hi = d.airspeed_needed_mps
        rows.append(
            (
                "airspeed needed V_r -+ |W|",
                f"{lo:.3g} to {hi:.3g} m/s (envelope {d.envelope_mps[0]:g} to "
                f"{d.envelope_mps[1]:g} m/s)",
            )
        )
    out = table(rows, "Gain and rate design, eqs. (26)-(28)")
    if d.violations:
        out += "\n\nVIOLATIONS:\n" + "\n".join(f"  ! {v}" for v in d.violations)
    else:
        out += "\n\nall design rules hold"
    if d.marginal:
        out += "\n\nWARNINGS (margins under 2 sigma of the gusts):\n" + "\n".join(
            f"  ~ {v}" for v in d.marginal
        )
    return out
