"""Pareto fronts for "lower is better" objectives."""

from typing import List, Sequence


def pareto_front(points: Sequence[Sequence[float]]) -> List[int]:
    """Indices of the points no other point dominates (every objective minimised), sorted
    by the first objective. NaN points are never on the front."""
    idx = [i for i, p in enumerate(points) if all(v == v for v in p)]
    front = []
    for i in idx:
        dominated = False
        for j in idx:
            if j == i:
                continue
            pj, pi = points[j], points[i]
            if all(a <= b for a, b in zip(pj, pi)) and any(a < b for a, b in zip(pj, pi)):
                dominated = True
                break
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: tuple(points[i]))
