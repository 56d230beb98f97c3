"""fig5.png: the paper's Fig. 5 panels from a run's control samples.

Drawing costs about a second, half of it importing matplotlib and most of the rest laying out
the panels' text and ticks, so a run starts a ``Fig5Process`` before it flies: it imports
matplotlib and draws the empty figure (``skeleton``) on another core while the flight runs,
then fills in the columns it is handed at the end (``python -m tracker.viz.fig5``; stdin: one JSON
line {"path", "title"}, then the columns as .npz; an empty stdin draws nothing). A figure the
file system refuses is removed, and the process exits EXIT_UNWRITTEN with the reason on stdout.
"""

from __future__ import annotations

import atexit
import contextlib
import io
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

from tracker.peak_rss import report_at_exit
from tracker.subproc import exit_now, spawn_module, write_all

EXIT_UNWRITTEN = 3  # the figure could not be written (its strerror on stdout; no traceback)


_PRESTARTED: list[subprocess.Popen] = []  # started by ``prestart``, for the next Fig5Process


def _spawn() -> subprocess.Popen:
    return spawn_module("tracker.viz.fig5", stdout=subprocess.PIPE)


def prestart() -> None:
    """Start the figure's process now, before the flight's own modules are imported: the next
    ``Fig5Process()`` of this process adopts it (the CLI calls this once the scenario is read,
    which gives the helper the flight's import time as a head start). One that no flight adopts
    is ended when this process exits (it draws nothing)."""
    if not _PRESTARTED:
        _PRESTARTED.append(_spawn())
        atexit.register(_end_unadopted)


def _end_unadopted() -> None:
    for proc in _PRESTARTED:
        with contextlib.suppress(OSError):
            proc.kill()
            proc.wait()
    _PRESTARTED.clear()


class Fig5Process:
    """fig5.png drawn by a process started ahead of the flight (see the module docstring)."""

    def __init__(self) -> None:
        self._proc = _PRESTARTED.pop() if _PRESTARTED else _spawn()
        self.sent = False  # the columns were handed over (``send``)

    def draw(self, cols: dict[str, np.ndarray], path: Path, title: str) -> None:
        """Hand over the columns and wait for the figure; RuntimeError if it was not drawn."""
        self.send(cols, path, title)
        self.finish()

    def send(self, cols: dict[str, np.ndarray], path: Path, title: str) -> None:
        """Hand over the columns: the figure is drawn on another core from here on, while the
        caller goes on (``finish`` waits for it). Only the plotted samples of the plotted
        columns travel, so the helper's memory does not grow with the run."""
        buf = io.BytesIO()
        np.savez(buf, **_plotted(cols))
        # absolute: a helper started earlier (``prestart``) may have another working folder
        head = json.dumps({"path": str(Path(path).absolute()), "title": title}).encode() + b"\n"
        with contextlib.suppress(BrokenPipeError):  # the exit status below says what happened
            write_all(self._proc.stdin, head + buf.getvalue())
        self.sent = True

    def finish(self) -> None:
        """Wait for the figure handed over by ``send``; RuntimeError if it was not drawn
        (nothing, if nothing was handed over)."""
        why = self.close()
        if self._proc.returncode == EXIT_UNWRITTEN:
            raise RuntimeError(f"not drawn: {why or 'an OS error'}")
        if self._proc.returncode != 0:
            raise RuntimeError(f"not drawn: status {self._proc.returncode}")

    def close(self) -> str:
        """End the process (without a ``send`` before, nothing is drawn); what it said."""
        if self._proc.stdout.closed:  # closed already
            return ""
        self._proc.stdin.close()
        try:
            said = self._proc.stdout.read().decode(errors="replace").strip()
        except (OSError, ValueError):
            said = ""
        self._proc.wait()
        self._proc.stdout.close()
        return said


def main() -> int:
    report_at_exit("fig5")  # for `uavtrack-sim bench` (only with its variable set)
    drawn = skeleton()  # what this process is started early for: its fixed cost, while we fly
    data = sys.stdin.buffer.read()
    if not data:
        return 0
    head, npz = data.split(b"\n", 1)
    spec = json.loads(head)
    path = Path(spec["path"])
    try:
        with np.load(io.BytesIO(npz)) as z:
            fill(*drawn, {k: z[k] for k in z.files}, path, spec["title"])
    except OSError as exc:  # a full disk, a folder gone: no traceback, no half-written file
        with contextlib.suppress(OSError):
            path.unlink(missing_ok=True)
        with contextlib.suppress(OSError):
            sys.stdout.write(str(exc.strerror or exc))
            sys.stdout.flush()
        return EXIT_UNWRITTEN
    return 0


PLOTTED = (
    "t_s",
    "x_e_m",
    "x_e_true_m",
    "y_e_m",
    "y_e_true_m",
    "psi_e_rad",
    "psi_e_true_rad",
    "v_cmd_mps",
    "airspeed_mps",
    "v_r_mps",
    "psi_cmd_rad",
    "psi_rad",
    "x_r_m",
    "y_r_m",
    "x_m",
    "y_m",
)
MAX_POINTS = 5000
EVENT_KEYS = ("event_start_s", "event_end_s")  # the timed events, not subsampled


def _plotted(cols: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The columns the figure draws, every step-th sample of a long run (<= 2 MAX_POINTS)."""
    step = max(1, cols["t_s"].size // MAX_POINTS)
    out = {k: cols[k][::step] for k in PLOTTED}
    for k in EVENT_KEYS:  # the timed events' spans (tracker.flight.events.fault_spans)
        if k in cols:
            out[k] = cols[k]
    return out


def mark_events(axes, cols: dict[str, np.ndarray]) -> int:
    """A shaded span (or a line, for one lasting to the end) per timed event on the time
    panels; the number of events marked."""
    starts, ends = cols.get("event_start_s"), cols.get("event_end_s")
    if starts is None:
        return 0
    for i, (t0, t1) in enumerate(zip(starts, ends, strict=True)):
        for a in axes:
            label = "event" if i == 0 and a is axes[0] else None
            if np.isnan(t1):
                a.axvline(t0, color="tab:red", lw=1.0, ls=":", label=label)
            else:
                a.axvspan(t0, t1, color="tab:red", alpha=0.12, label=label)
    return len(starts)


# (panel, column, style, label) of every line; the panels' y labels and fixed limits below
LINES = (
    (0, "x_e_m", {"lw": 0.5, "alpha": 0.5}, "measured"),
    (0, "x_e_true_m", {"lw": 1.0}, "true"),
    (1, "y_e_m", {"lw": 0.5, "alpha": 0.5}, "measured"),
    (1, "y_e_true_m", {"lw": 1.0}, "true"),
    (2, "psi_e_rad", {"lw": 0.5, "alpha": 0.5}, "measured"),
    (2, "psi_e_true_rad", {"lw": 1.0}, "true"),
    (3, "v_cmd_mps", {"lw": 0.5, "alpha": 0.6}, "V_c"),
    (3, "airspeed_mps", {"lw": 1.0}, "V"),
    (3, "v_r_mps", {"color": "k", "ls": "--", "lw": 0.8}, "V_r"),
    (4, "psi_cmd_rad", {"lw": 0.5, "alpha": 0.6}, "psi_c"),
    (4, "psi_rad", {"lw": 1.0}, "psi"),
    (5, "x_r_m", {"color": "k", "ls": "--", "lw": 0.8}, "reference"),
    (5, "x_m", {"lw": 1.0}, "flown"),
)
Y_LABELS = ("x_e [m]", "y_e [m]", "psi_e [rad]", "airspeed [m/s]", "heading [rad] (unwrapped)")
Y_LIMITS = {0: (-100, 100), 1: (-100, 100), 3: (10, 40)}
EAST_OF = {"x_r_m": "y_r_m", "x_m": "y_m"}  # the map panel draws north against east


def skeleton():
    """The figure without its data: panels, labels, legends and one empty line per column,
    drawn once so that a process started ahead of the flight has laid out the text and made
    the ticks (the figure's fixed cost) before the columns arrive. (figure, axes, lines)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 2, figsize=(11, 10))
    ax = ax.ravel()
    lines = {col: ax[i].plot([], [], label=label, **style)[0] for i, col, style, label in LINES}
    for i, a in enumerate(ax):
        if i < 5:
            a.set(xlabel="t [s]", ylabel=Y_LABELS[i])
        a.grid(alpha=0.3)
        a.legend(fontsize=8, loc="upper left" if i == 4 else "upper right")  # heading grows
    ax[5].set(xlabel="east y [m]", ylabel="north x [m]", aspect="equal")
    # fixed margins: tight_layout would draw the figure once more (a third of the time)
    fig.subplots_adjust(left=0.08, right=0.98, top=0.94, bottom=0.055, hspace=0.28, wspace=0.22)
    fig.canvas.draw()
    return fig, ax, lines


def fill(fig, ax, lines, cols: dict[str, np.ndarray], path: Path, title: str = "") -> None:
    """Draw ``cols`` into a ``skeleton`` and write it to ``path``."""
    import matplotlib.pyplot as plt

    cols = _plotted(cols)
    t = cols["t_s"]
    for col, line in lines.items():
        if col in EAST_OF:
            line.set_data(cols[EAST_OF[col]], cols[col])
        else:
            line.set_data(t, np.unwrap(cols[col]) if col == "psi_rad" else cols[col])
    for i, a in enumerate(ax):
        a.relim()
        a.autoscale_view()
        if i in Y_LIMITS:
            a.set_ylim(Y_LIMITS[i])
    mark_events(ax[:5], cols)
    if cols.get("event_start_s") is not None and len(cols["event_start_s"]):
        ax[0].legend(fontsize=8, loc="upper right")  # with the event's entry
    fig.suptitle(title)
    # zlib's fastest level: the PNG encoder was a fifth of the figure's time at the default
    fig.savefig(path, dpi=100, pil_kwargs={"compress_level": 1})
    plt.close(fig)


def plot_fig5(cols: dict[str, np.ndarray], path: Path, title: str = "") -> None:
    """fig5.png of ``cols`` at ``path``, in one call."""
    fill(*skeleton(), cols, path, title)


if __name__ == "__main__":
    exit_now(main())  # its file is closed: the one waiting for it need not wait more
