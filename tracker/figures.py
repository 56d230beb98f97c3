"""fig5.png: the paper's Fig. 5 panels from a run's control samples."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def plot_fig5(cols: dict[str, np.ndarray], path: Path, title: str = "") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    step = max(1, cols["t_s"].size // 5000)  # a long run: plot every step-th sample
    cols = {k: v[::step] for k, v in cols.items()}
    t = cols["t_s"]
    fig, ax = plt.subplots(3, 2, figsize=(11, 10))
    ax = ax.ravel()
    ax[0].plot(t, cols["x_e_m"], lw=0.5, alpha=0.5, label="measured")
    ax[0].plot(t, cols["x_e_true_m"], lw=1.0, label="true")
    ax[0].set(ylabel="x_e [m]", ylim=(-100, 100))
    ax[1].plot(t, cols["y_e_m"], lw=0.5, alpha=0.5, label="measured")
    ax[1].plot(t, cols["y_e_true_m"], lw=1.0, label="true")
    ax[1].set(ylabel="y_e [m]", ylim=(-100, 100))
    ax[2].plot(t, cols["psi_e_rad"], lw=0.5, alpha=0.5, label="measured")
    ax[2].plot(t, cols["psi_e_true_rad"], lw=1.0, label="true")
    ax[2].set(ylabel="psi_e [rad]")
    ax[3].plot(t, cols["v_cmd_mps"], lw=0.5, alpha=0.6, label="V_c")
    ax[3].plot(t, cols["airspeed_mps"], lw=1.0, label="V")
    ax[3].plot(t, cols["v_r_mps"], "k--", lw=0.8, label="V_r")
    ax[3].set(ylabel="airspeed [m/s]", ylim=(10, 40))
    ax[4].plot(t, cols["psi_cmd_rad"], lw=0.5, alpha=0.6, label="psi_c")
    ax[4].plot(t, np.unwrap(cols["psi_rad"]), lw=1.0, label="psi")
    ax[4].set(ylabel="heading [rad] (unwrapped)")
    ax[5].plot(cols["y_r_m"], cols["x_r_m"], "k--", lw=0.8, label="reference")
    ax[5].plot(cols["y_m"], cols["x_m"], lw=1.0, label="flown")
    ax[5].set(xlabel="east y [m]", ylabel="north x [m]", aspect="equal")
    for a in ax[:5]:
        a.set_xlabel("t [s]")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
