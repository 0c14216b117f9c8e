"""Grains that fell off the pedestal leave the simulation: no cost for grains that left.

Every ``every`` steps, grains below z = -2 d (past the pedestal's top) are deleted
(fix evaporate); the count removed so far is a time-series column.
"""

from __future__ import annotations

from . import Block


def fallen_grains(d: float, every: int, seed: int) -> Block:
    return Block("fallen_grain_removal", setup=(
        f"region fallen block INF INF INF INF INF {-2 * d:.9g} units box",
        f"fix removal grains evaporate {every} 1000000 fallen {1000 + seed}"),
        series=(("grains_removed", "f_removal"),))
