"""Communication graphs of a fleet: who hears whom (undirected, unweighted).

``complete``, ``ring`` and ``line`` over the vehicles in their listed order, or an explicit
list of undirected edges between vehicle ids. The graph Laplacian L = D - A fixes how fast the
consensus of ``tracker.coordination.virtual_time`` agrees: the disagreement decays as
exp(-k lambda_2(L) t) without delay (lambda_2: the algebraic connectivity, Fiedler 1973), and a
delay tau must keep k lambda_max(L) tau < pi/2 (Olfati-Saber and Murray, IEEE TAC 2004).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

NAMED = ("complete", "ring", "line")


def adjacency(ids: Sequence[str], graph: str | Sequence[Sequence[str]]) -> np.ndarray:
    """The n x n 0/1 adjacency matrix of ``graph`` over ``ids``; ValueError naming the problem
    (an unknown name or id, a self-loop)."""
    n = len(ids)
    a = np.zeros((n, n))
    if isinstance(graph, str):
        if graph not in NAMED:
            raise ValueError(f"unknown graph {graph!r}; choose one of {NAMED} or a list of edges")
        if graph == "complete":
            a[:] = 1.0
            np.fill_diagonal(a, 0.0)
        else:
            for i in range(n - 1):
                a[i, i + 1] = a[i + 1, i] = 1.0
            if graph == "ring" and n > 2:
                a[0, n - 1] = a[n - 1, 0] = 1.0
        return a
    index = {v: i for i, v in enumerate(ids)}
    for edge in graph:
        if len(edge) != 2:
            raise ValueError(f"an edge is a pair of vehicle ids, got {list(edge)}")
        u, v = edge
        for end in (u, v):
            if end not in index:
                raise ValueError(f"edge {list(edge)}: no vehicle {end!r} (vehicles: {list(ids)})")
        if u == v:
            raise ValueError(f"edge {list(edge)}: a vehicle does not message itself")
        a[index[u], index[v]] = a[index[v], index[u]] = 1.0
    return a


def laplacian(a: np.ndarray) -> np.ndarray:
    """L = D - A."""
    return np.diag(a.sum(axis=1)) - a


def spectrum(a: np.ndarray) -> tuple[float, float]:
    """(lambda_2, lambda_max) of the Laplacian: the algebraic connectivity (0: the graph is not
    connected) and the largest eigenvalue."""
    w = np.linalg.eigvalsh(laplacian(a))
    if w.size < 2:
        return 0.0, 0.0
    return float(max(w[1], 0.0)), float(w[-1])


def connected(a: np.ndarray) -> bool:
    return a.shape[0] < 2 or spectrum(a)[0] > 1e-9
