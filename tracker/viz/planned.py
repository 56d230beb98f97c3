"""The planned path in a replay: the log's ``/reference/path`` (``tracker.log.path_record``)
drawn under the flown track, with its waypoints labelled. Viewer frame ENU, as ``replay``."""

from __future__ import annotations

import numpy as np


def enu(x_n: np.ndarray, y_e: np.ndarray, h: np.ndarray) -> np.ndarray:
    """NED north/east and a height up to ENU points (x east, y north, z up)."""
    return np.column_stack([y_e, x_n, h])


def send_planned(rec, base: str, planned: tuple, h_m: float) -> None:
    """The planned path of the log's /reference/path under the flown one (a little below, so
    the flown track draws over it), its waypoints (or pieces) labelled."""
    import rerun as rr

    x, y, labels = planned
    pts = enu(np.asarray(x, float), np.asarray(y, float), np.full(len(x), h_m - 1.0))
    rec.log(f"{base}/planned_path", rr.LineStrips3D([pts], colors=[[150, 150, 150]]), static=True)
    if labels:
        lx = np.array([p[1] for p in labels], float)
        ly = np.array([p[2] for p in labels], float)
        rec.log(
            f"{base}/planned_path/marks",
            rr.Points3D(
                enu(lx, ly, np.full(lx.size, h_m)),
                radii=8.0,
                colors=[[240, 200, 60]],
                labels=[p[0] for p in labels],
                show_labels=True,
            ),
            static=True,
        )
