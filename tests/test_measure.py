import numpy as np
import pytest

from elastogranular import measure

D, R = 0.01, 0.04


def test_column_height_counts_only_the_footprint():
    grains = np.array([[0.0, 0.0, 0.005], [0.0, 0.0, 0.015], [0.039, 0.0, 0.025],  # on it
                       [0.05, 0.0, 0.2], [0.0, -0.041, 0.3]])  # escaped: off the footprint
    assert measure.column_height(grains, D, R) == pytest.approx(0.025 + D / 2)
    assert measure.footprint_mask(grains, R).tolist() == [True, True, True, False, False]
    assert measure.column_height(grains[3:], D, R) == 0.0  # nothing left on the footprint


def test_max_overlap_and_loop_heights():
    xyz = np.array([[0, 0, 0], [0.0099, 0, 0], [0.05, 0, 0]], float)
    assert measure.max_overlap(xyz, np.full(3, D / 2)) == pytest.approx(1e-4)
    assert measure.max_overlap(xyz[[0, 2]], np.full(2, D / 2)) == 0.0
    beads = np.array([[0, 0, 1.0], [0, 0, 3.0], [0, 0, 5.0], [0, 0, 7.0]])
    np.testing.assert_allclose(measure.loop_heights(beads, np.array([0, 0, 1, 1])), [2.0, 6.0])
