"""MIL-F-8785C's atmosphere as the scenario's keys use it (pure functions, SI): the Dryden
turbulence intensities at a height, the severity levels, and the log profile of wind shear.

Turbulence intensity (MIL-F-8785C 3.7.2, as JSBSim's Milspec model computes it; h in ft):

- at or below 1000 ft: sigma_w = 0.1 W20 and sigma_u = sigma_v = sigma_w / (0.177 +
  0.000823 h)^0.4, W20 the wind at 20 ft (the spec's Fig. 11);
- from 2000 ft up: sigma_u = sigma_v = sigma_w from the probability-of-exceedance curve of
  the severity index (the spec's Fig. 7, the table below);
- in between: linear in h from the 1000 ft value to the curve's.

The spec names the low-altitude levels by W20: light 15 kt, moderate 30 kt, severe 45 kt,
and the high-altitude ones by the curves 10^-2, 10^-3 and 10^-5 (JSBSim's indices 3, 4 and
6). A level therefore sets BOTH: the index for the heights above 2000 ft and W20 below 1000
ft, so a severity means what it says at every height. The other indices (1, 2, 5, 7) have no
W20 of their own in the spec: they need ``wind_at_20ft_mps``.

Wind shear (MIL-F-8785C 3.7.3): the mean wind grows with the height above ground h as
u(h) = u_ref ln(h / z0) / ln(h_ref / z0), z0 = 0.15 ft in terminal flight phases and 2 ft
otherwise (the default here), h_ref = 20 ft.
"""

from __future__ import annotations

import math

import numpy as np

FT_M = 0.3048
KT_MPS = 1852.0 / 3600.0
LEVELS = {"light": 3, "moderate": 4, "severe": 6}  # name -> probability-of-exceedance index
W20_KT = {3: 15.0, 4: 30.0, 6: 45.0}  # the spec's low-altitude levels, by index
LOW_FT, HIGH_FT = 1000.0, 2000.0
SHEAR_REF_HEIGHT_M = 20.0 * FT_M  # h_ref: where the scenario's wind is measured with shear
SHEAR_ROUGHNESS_M = 2.0 * FT_M  # z0 outside terminal flight phases
SHEAR_MIN_HEIGHT_M = 10.0 * FT_M  # below it the log profile is clipped (as JSBSim's turbulence)

# MIL-F-8785C Fig. 7: sigma [ft/s] by index (rows 1-7) and altitude [ft] (the columns)
_POE_ALT_FT = (500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0)
_POE_FPS = {
    1: (3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    2: (4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0),
    3: (6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0),
    4: (8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7),
    5: (11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9),
    6: (15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1),
    7: (18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5),
}


def severity_index(severity: int | str) -> int:
    """The probability-of-exceedance index (0 off, 1-7) of a level name or an index."""
    return LEVELS[severity] if isinstance(severity, str) else int(severity)


def level_wind_at_20ft_mps(index: int) -> float | None:
    """The spec's W20 of a level index (light, moderate, severe), None for the others."""
    kt = W20_KT.get(index)
    return None if kt is None else kt * KT_MPS


def turbulence_sigmas_mps(
    index: int, wind_at_20ft_mps: float, height_m: float
) -> tuple[float, float, float]:
    """(sigma_u, sigma_v, sigma_w) [m/s] of the Dryden turbulence at ``height_m`` (module
    docstring); zeros with the index 0."""
    if index == 0:
        return 0.0, 0.0, 0.0
    h = max(height_m / FT_M, 10.0)
    sw_low = 0.1 * wind_at_20ft_mps
    su_low = sw_low / (0.177 + 0.000823 * min(h, LOW_FT)) ** 0.4
    if h <= LOW_FT:
        return su_low, su_low, sw_low
    high = float(np.interp(h, _POE_ALT_FT, _POE_FPS[index])) * FT_M
    if h >= HIGH_FT:
        return high, high, high
    f = (h - LOW_FT) / (HIGH_FT - LOW_FT)  # JSBSim blends from sigma_w = 0.1 W20
    s = sw_low + f * (high - sw_low)
    return s, s, s


def shear_factor(
    height_m: float,
    reference_height_m: float = SHEAR_REF_HEIGHT_M,
    roughness_m: float = SHEAR_ROUGHNESS_M,
) -> float:
    """u(h) / u(h_ref) of the log profile (module docstring), h clipped at 10 ft."""
    h = max(height_m, SHEAR_MIN_HEIGHT_M, roughness_m * 1.0001)
    return math.log(h / roughness_m) / math.log(reference_height_m / roughness_m)
