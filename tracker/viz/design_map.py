"""map.png of ``design-map``: the cells' classes over (k_x / k_x,max, k_y / k_y,max), the rules'
boundary at 1, the measured boundary, the linear one, rms position error contours; and a
second panel over f_c (rms error per seed, the rule's f_c bound, the measured and linear ones)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

COLOURS = {  # class -> colour (colour-blind safe: Okabe-Ito)
    "converged": "#009E73",
    "oscillating": "#E69F00",
    "not_converged": "#56B4E9",
    "lost": "#D55E00",
}


def _edges(v: list[float]) -> np.ndarray:
    """Cell edges on a log axis: geometric midpoints, extended by half a step at the ends."""
    lv = np.log(np.asarray(v))
    if lv.size == 1:
        return np.exp([lv[0] - 0.1, lv[0] + 0.1])
    mid = (lv[1:] + lv[:-1]) / 2
    return np.exp(np.concatenate([[2 * lv[0] - mid[0]], mid, [2 * lv[-1] - mid[-1]]]))


def draw_map(m: dict, path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kx_f, ky_f = m["axes"]["kx_factors"], m["axes"]["ky_factors"]
    gain = [c for c in m["cells"] if c["kind"] == "gain"]
    rate = [c for c in m["cells"] if c["kind"] == "rate"]
    names = list(COLOURS)
    z = np.full((len(ky_f), len(kx_f)), np.nan)
    rms = np.full_like(z, np.nan)
    for c in gain:
        if c["class"] is not None:
            z[c["j"], c["i"]] = names.index(c["class"])
        if c["mean_rms_pos_err_m"] is not None:
            rms[c["j"], c["i"]] = c["mean_rms_pos_err_m"]
    fig, axes = plt.subplots(1, 2 if rate else 1, figsize=(13 if rate else 7, 5.6), squeeze=False)
    m = dict(m, title=title)
    _draw_gains(axes[0][0], m, z, rms)
    if rate:
        _draw_rate(axes[0][1], m, rate)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _draw_gains(ax, m: dict, z: np.ndarray, rms: np.ndarray) -> None:
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    kx_f, ky_f = m["axes"]["kx_factors"], m["axes"]["ky_factors"]
    ax.pcolormesh(
        _edges(kx_f),
        _edges(ky_f),
        z,
        cmap=ListedColormap(list(COLOURS.values())),
        vmin=-0.5,
        vmax=3.5,
        alpha=0.75,
    )
    if np.isfinite(rms).sum() >= 4:
        cs = ax.contour(kx_f, ky_f, rms, colors="k", linewidths=0.7, levels=6)
        ax.clabel(cs, fmt="%.1f m", fontsize=7)
    ax.axvline(1.0, color="k", ls=":", lw=1.5)
    ax.axhline(1.0, color="k", ls=":", lw=1.5)
    step = [np.nan if b is None else b for b in m["measured"]["kx_factor_per_ky"]]
    ax.step(step, ky_f, where="mid", color="crimson", lw=2, label="measured boundary")
    g = m["linear"]["grid"]
    rho = np.asarray(g["spectral_radius"]).T
    if np.nanmin(rho) < 1.0 < np.nanmax(rho):
        ax.contour(
            g["kx_factors"],
            g["ky_factors"],
            rho,
            levels=[1.0],
            colors="navy",
            linestyles="--",
            linewidths=1.8,
        )
    ax.plot([], [], color="navy", ls="--", label="linear boundary (|z| = 1)")
    ax.plot([], [], color="k", ls=":", label="rule bound, eqs. (26)-(27)")
    ax.set(xscale="log", yscale="log", xlabel="k_x / (B_v / 5)", ylabel="k_y / (B_psi / (5 V_r))")
    _plain_ticks(ax, kx_f, ky_f)
    handles, _ = ax.get_legend_handles_labels()
    handles += [Patch(color=c, label=n) for n, c in COLOURS.items()]
    ax.legend(handles=handles, fontsize=7, loc="lower left")
    ax.set_title(f"{m['title']}: gains, f_c = {m['rule']['design']['fc_hz']:g} Hz", fontsize=10)


def _draw_rate(ax, m: dict, rate: list[dict]) -> None:
    fc = [c["fc_hz"] for c in rate]
    runs = m["runs_per_cell"]
    for r in range(runs):
        y = [c["rms_pos_err_m"][r] if r < len(c["rms_pos_err_m"]) else None for c in rate]
        y = [np.nan if v is None else v for v in y]
        ax.plot(fc, y, color="0.5", lw=0.8)
        for f, v, c in zip(fc, y, rate, strict=True):
            if r < len(c["classes"]):
                ax.scatter([f], [v], color=COLOURS[c["classes"][r]], s=22, zorder=3)
    ax.axvline(m["rule"]["fc_min_hz"], color="k", ls=":", lw=1.5, label="rule bound, eq. (28)")
    fc_meas = m["measured"].get("fc_hz", {})
    if fc_meas.get("median"):
        low = {p["kind"] for p in fc_meas["per_seed"]} == {"above"}
        what = "measured (a bound: converged to the lowest f_c)" if low else "measured"
        ax.axvline(fc_meas["median"], color="crimson", lw=2, label=what)
    if m["linear"]["fc_hz"]:
        ax.axvline(m["linear"]["fc_hz"], color="navy", ls="--", lw=1.8, label="linear")
    ax.set(xscale="log", yscale="log", xlabel="f_c [Hz]", ylabel="rms position error [m]")
    ax.set_title("control rate at the design gains", fontsize=10)
    ax.legend(fontsize=7)


def _plain_ticks(ax, kx_f: list[float], ky_f: list[float]) -> None:
    """Ticks at about five of the grid's own factors, written plainly (0.2, 0.5, 1, 2, 4)."""
    from matplotlib.ticker import FixedLocator, NullLocator

    for axis, v in ((ax.xaxis, kx_f), (ax.yaxis, ky_f)):
        ticks = sorted({float(f"{x:.2g}") for x in v[:: max(1, len(v) // 5)]} | {1.0})
        axis.set_major_locator(FixedLocator(ticks))
        axis.set_minor_locator(NullLocator())
        axis.set_ticklabels([f"{t:g}" for t in ticks])
