import math

import numpy as np
import pytest

from elastogranular import theory

GEO = dict(rho=2500.0, g=9.81, H=0.16, R=0.04, h=0.0015)


def test_hand_computed_values():
    # mu = 0.3: alpha = 16.70 deg, sin = 0.28735; beta = 0.55*pi/192*2500*9.81*0.16*0.04^4/(B h)
    r = theory.critical_spacing(0.3, 0.166, **GEO)
    s = math.sin(math.atan(0.3))
    beta = 0.55 * math.pi / 192 * 2500 * 9.81 * 0.16 * 0.04**4 / (0.166 * 0.0015)
    assert beta == pytest.approx(0.36306, rel=1e-4)
    assert float(r["beta_he"]) == pytest.approx(beta)
    assert float(r["S_c_f_over_d"]) == pytest.approx(3 * s) == pytest.approx(0.86204, rel=1e-4)
    assert float(r["S_c_B_over_d"]) == pytest.approx((2 * s + 1) / (1 + 2 * beta))
    assert float(r["S_c_over_d"]) == pytest.approx(max(3 * s, (2 * s + 1) / (1 + 2 * beta)))
    assert float(r["S_c_B_over_d"]) == pytest.approx(0.91226, rel=1e-4)
    assert str(r["branch"]) == "bending"  # 0.9123 > 0.8620


def test_frictionless_limit():
    r = theory.critical_spacing(0.0, 0.166, **GEO)
    assert float(r["S_c_f_over_d"]) == 0.0
    assert float(r["S_c_over_d"]) == pytest.approx(1 / (1 + 2 * float(r["beta_he"])))


def test_rigid_loop_limit_beta_to_zero():
    r = theory.critical_spacing(0.4, 1e12, **GEO)
    s = math.sin(math.atan(0.4))
    assert float(r["beta_he"]) < 1e-12
    assert float(r["S_c_over_d"]) == pytest.approx(2 * s + 1)
    assert str(r["branch"]) == "bending"


def test_floppy_loop_limit_beta_to_infinity():
    r = theory.critical_spacing(0.4, 1e-12, **GEO)
    assert float(r["S_c_B_over_d"]) < 1e-6
    assert float(r["S_c_over_d"]) == pytest.approx(3 * math.sin(math.atan(0.4)))
    assert str(r["branch"]) == "friction"
    r0 = theory.critical_spacing(0.4, 0.0, **GEO)  # B = 0: beta infinite, no crash
    assert float(r0["S_c_B_over_d"]) == 0.0


def test_broadcasts_over_grids():
    r = theory.critical_spacing(np.array([[0.1], [0.5]]), np.array([[0.01, 1.0]]), **GEO)
    assert r["S_c_over_d"].shape == (2, 2)
    assert (np.diff(r["S_c_over_d"], axis=0) > 0).all()  # more friction, larger S_c
    assert (np.diff(r["S_c_B_over_d"], axis=1) > 0).all()  # stiffer loops, larger S_c^B
