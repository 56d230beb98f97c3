"""The progress bar of a flight: simulated seconds on stderr (tqdm), never fatal."""

from __future__ import annotations

import contextlib

from tracker.messages import TrackerSample
from tracker.sim.loop import Observer


class Progress(Observer):
    """A progress bar over simulated time (tqdm on stderr), updated every control sample. It
    never ends a flight: a stderr that cannot be written (closed, a full disk, a reader gone)
    turns the bar off and the flight goes on."""

    def __init__(self, duration_s: float, enabled: bool):
        self._bar = None
        self._shown = 0
        if enabled:
            from tqdm import tqdm

            self._bar = self._guard(
                lambda: tqdm(
                    total=round(duration_s),
                    unit="sim s",
                    mininterval=0.5,
                    dynamic_ncols=True,
                    leave=False,
                )
            )

    def _guard(self, call):
        """``call()``; if the stream fails, the bar is dropped (None) and stays off."""
        try:
            return call()
        except (OSError, ValueError, AttributeError):  # closed, full, or no stderr at all
            _quiet_close(self._bar)
            self._bar = None
            return None

    def on_control(self, s: TrackerSample, state, nav=None) -> None:
        if self._bar is not None and int(s.t_s) > self._shown:
            step, self._shown = int(s.t_s) - self._shown, int(s.t_s)
            self._guard(lambda: self._bar.update(step))

    def close(self) -> None:
        if self._bar is not None:
            self._guard(self._bar.close)
            self._bar = None


def _quiet_close(bar) -> None:
    """Drop a tqdm bar whose stream failed without writing to it again."""
    if bar is None:
        return
    bar.disable = True  # close() of a disabled bar writes nothing
    with contextlib.suppress(OSError, ValueError, AttributeError):
        bar.close()
