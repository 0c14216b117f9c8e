"""Measurements on particle data. Pure functions of positions.

Column height H (the paper's H_i and H_f): the highest grain top, z + d/2, among the
grains whose centre lies on the column's footprint, i.e. at a radial distance
r <= R_mold from the mold axis. Grains that escaped into the pile around the column
lie outside the footprint and do not count; a fully collapsed column leaves a heap
whose apex is on the footprint, so H_f is then the heap's apex height. The same
definition gives H_i after the fill is trimmed and has settled inside the mold.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def footprint_mask(xyz: np.ndarray, R: float) -> np.ndarray:
    return np.hypot(xyz[:, 0], xyz[:, 1]) <= R


def column_height(grains_xyz: np.ndarray, d: float, R: float) -> float:
    on = footprint_mask(grains_xyz, R)
    if not on.any():
        return 0.0
    return float(grains_xyz[on, 2].max() + d / 2)


def loop_heights(bead_xyz: np.ndarray, loop: np.ndarray) -> np.ndarray:
    """Mean height of each loop's beads, ordered by loop index."""
    ids = np.unique(loop)
    return np.array([bead_xyz[loop == k, 2].mean() for k in ids])


def max_overlap(xyz: np.ndarray, radius: np.ndarray) -> float:
    """Largest overlap (r_i + r_j - |x_i - x_j|) of any contact, in metres (0 if none)."""
    if len(xyz) < 2:
        return 0.0
    pairs = cKDTree(xyz).query_pairs(2 * radius.max(), output_type="ndarray")
    if len(pairs) == 0:
        return 0.0
    dist = np.linalg.norm(xyz[pairs[:, 0]] - xyz[pairs[:, 1]], axis=1)
    ov = radius[pairs[:, 0]] + radius[pairs[:, 1]] - dist
    return float(max(ov.max(), 0.0))
