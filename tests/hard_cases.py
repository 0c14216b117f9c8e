"""The hard-case matrix: where DEM runs of this scene blow up if the numerics are wrong.

Small geometry (R = 2.5 cm, H_i = 6 cm) so each case runs in seconds. Shared by
tests/test_hard_cases.py and benchmarks/stability_margin.py.
"""

SMALL = {"R_mold": 0.025, "H_i": 0.06, "seed": 1}
BASE = {**SMALL, "mu": 0.4, "B": 0.166, "S_i": 1.0}

CASES = {
    "stiffest_B": {**BASE, "B": 1.5},  # the paper config's stiffest loops
    "frictionless": {**BASE, "mu": 0.0},  # grains squeeze out between the loops
    "full_collapse": {**BASE, "S_i": 4.5},  # largest spacing: grains spread on the floor
    "stiff_grains": {**BASE, "E_g": 1e9, "E_g_scale": 1.0},  # un-softened grains, auto dt
    "thin_loops": {**BASE, "h": 0.0005, "B": 0.166 / 27},  # h = 0.5 mm, B ~ h^3
    "coarse_beads": {**BASE, "bead_spacing": 4.0},  # largest allowed r0
    "impact": {**BASE, "drop_height": 0.02},  # the filled mold dropped 2 cm onto the floor
}
