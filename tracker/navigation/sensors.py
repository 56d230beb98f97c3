"""White-noise sensors and the run's noise generators.

Each noise source draws from its own ``numpy.random.Generator`` (split from the run's root seed
by the caller), so changing one channel's noise never changes another's realisation, and a
channel added later (ground velocity, airspeed) leaves the earlier ones' streams as they were.
"""

from __future__ import annotations

import numpy as np

BLOCK = 256  # deviates drawn at a time: numpy gives the same stream in blocks or one by one


class Deviates:
    """Standard normal deviates from one generator, drawn ``block`` at a time (``next``)."""

    def __init__(self, rng: np.random.Generator, block: int):
        self._rng, self._block = rng, block
        self._buf: list[float] = []
        self._i = 0

    def next(self) -> float:
        if self._i == len(self._buf):
            self._buf, self._i = self._rng.standard_normal(self._block).tolist(), 0
        self._i += 1
        return self._buf[self._i - 1]

    def take(self, n: int) -> list[float]:
        """The next ``n`` deviates: those ``n`` calls of ``next`` would give."""
        i, buf = self._i, self._buf
        if i + n <= len(buf):
            self._i = i + n
            return buf[i : i + n]
        out = buf[i:]
        while len(out) < n:
            self._buf, self._i = self._rng.standard_normal(self._block).tolist(), 0
            out += self.take(min(n - len(out), self._block))
        return out


def split_seed(seed: int, names: tuple[str, ...]) -> dict[str, np.random.Generator]:
    """One independent generator per named noise source, from one root seed.

    The order of ``names`` fixes which child goes to which source: append, never reorder.
    """
    children = np.random.SeedSequence(seed).spawn(len(names))
    return {name: np.random.default_rng(child) for name, child in zip(names, children, strict=True)}


class WhiteSensor:
    """A scalar sensor: truth + bias + sigma * white noise, from its own generator."""

    def __init__(self, sigma: float, bias: float, rng: np.random.Generator):
        self.sigma, self.bias = sigma, bias
        self._dev = Deviates(rng, BLOCK)

    def measure(self, truth: float) -> float:
        return truth + self.bias + self.sigma * self._dev.next()

    def take(self, n: int) -> list[float]:
        """The standard deviates of the next ``n`` measurements (``measure`` of a truth t is
        t + bias + sigma * deviate): for a caller that measures ``n`` truths at once."""
        return self._dev.take(n)
