"""The fleet's radio: stamped messages, a fixed delay, random losses, a fixed send rate.

Every ``period_ticks`` each vehicle sends its coordination state to each neighbour (one message
per directed link of the graph), stamped with the tick it was sent at. A message is lost with
probability ``loss`` (drawn from the network's own generator, so losses never shift another
noise source), else it arrives ``delay_ticks`` later. A receiver keeps only the newest stamp it
has received from each neighbour. Everything is on the integer tick clock.

``down(k)``, when given, is a mask of the vehicles whose radio is out at send tick k (a link
outage, ``tracker.sim.fleet_events``): a message whose sender or receiver is out is lost
(counted in ``lost`` and, apart, in ``lost_link``). The random draws are made for every link
either way, so the losses outside an outage are those of the same network without it.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass
class Counts:
    sent: int = 0
    delivered: int = 0
    lost: int = 0
    lost_link: int = 0  # of ``lost``: to a link outage (``down``), not to the random loss


class Network:
    """Messages between the n vehicles of adjacency ``a`` (``tracker.coordination.graph``).

    ``last_stamp[i, j]`` and ``last_value[i, j]``: what receiver i last got from sender j
    (stamp -1: nothing yet)."""

    def __init__(
        self,
        a: np.ndarray,
        period_ticks: int,
        delay_ticks: int,
        loss: float,
        rng: np.random.Generator,
        down: Callable[[int], np.ndarray | None] | None = None,
    ):
        if period_ticks < 1 or delay_ticks < 0 or not 0.0 <= loss <= 1.0:
            raise ValueError(
                f"network needs period >= 1 tick, delay >= 0, 0 <= loss <= 1 (got "
                f"{period_ticks}, {delay_ticks}, {loss})"
            )
        self.n = a.shape[0]
        self.period_ticks, self.delay_ticks, self.loss = period_ticks, delay_ticks, loss
        self._rng = rng
        self._down = down
        self._recv, self._send = np.nonzero(a > 0)  # link l: sender _send[l] -> _recv[l]
        self.last_stamp = np.full((self.n, self.n), -1, dtype=np.int64)
        self.last_value = np.zeros((self.n, self.n))
        self._queue: deque[tuple[int, int, np.ndarray, np.ndarray, np.ndarray]] = deque()
        self.counts = Counts()

    def silence(self, i: int) -> None:
        """Vehicle i is gone: its links carry nothing more, and what it sent is forgotten."""
        keep = (self._send != i) & (self._recv != i)
        self._send, self._recv = self._send[keep], self._recv[keep]
        self.last_stamp[:, i] = -1
        self.last_stamp[i, :] = -1

    def due(self, k: int) -> bool:
        """True at a send tick."""
        return k % self.period_ticks == 0

    def send(self, k: int, values: np.ndarray) -> None:
        """Every vehicle sends ``values[i]`` (its state at tick k) on each of its links."""
        n_links = self._send.size
        if not n_links:
            return
        kept = self._rng.random(n_links) >= self.loss
        self.counts.sent += n_links
        out = self._down(k) if self._down is not None else None
        if out is not None:
            cut = out[self._send] | out[self._recv]
            self.counts.lost_link += int(cut.sum())
            kept &= ~cut
        self.counts.lost += int(n_links - kept.sum())
        if kept.any():
            s, r = self._send[kept], self._recv[kept]
            self._queue.append((k + self.delay_ticks, k, r, s, values[s].copy()))

    def deliver(self, k: int) -> int:
        """Hand over every message that has arrived by tick k; how many arrived."""
        got = 0
        q = self._queue
        while q and q[0][0] <= k:
            _, stamp, r, s, v = q.popleft()
            newer = stamp > self.last_stamp[r, s]
            self.last_stamp[r[newer], s[newer]] = stamp
            self.last_value[r[newer], s[newer]] = v[newer]
            got += int(r.size)
        self.counts.delivered += got
        return got
