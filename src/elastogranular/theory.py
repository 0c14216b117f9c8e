"""The paper's reduced-order theory of the critical spacing. Pure functions.

alpha = arctan(mu) (ideal Coulomb grains); friction branch S_c^f/d = 3 sin(alpha);
hydroelastic scale beta_he = (phi_rlp*pi/192) * rho g H R^4 / (B h);
bending branch S_c^B/d = (2 sin(alpha) + 1) / (1 + 2 beta_he);
S_c/d = max of the two; the larger one is the controlling branch.
"""

from __future__ import annotations

import numpy as np

PHI_RLP = 0.55


def repose_angle(mu):
    return np.arctan(np.asarray(mu, float))


def beta_he(B, rho, g, H, R, h, phi_rlp=PHI_RLP):
    B = np.asarray(B, float)
    with np.errstate(divide="ignore"):
        return (phi_rlp * np.pi / 192) * rho * g * H * R**4 / (B * h)


def critical_spacing(mu, B, rho, g, H, R, h, phi_rlp=PHI_RLP) -> dict:
    """S_c/d of both branches, their max and the controlling branch ('friction'/'bending'),
    at alpha = arctan(mu)."""
    return branches(repose_angle(mu), B, rho, g, H, R, h, phi_rlp)


def critical_spacing_at_alpha(alpha, B, rho, g, H, R, h, phi_rlp=PHI_RLP) -> np.ndarray:
    """The theory's S_c/d at a given angle of repose ``alpha`` [rad] (e.g. a measured one,
    as the paper plots it); NaN where alpha is NaN."""
    return branches(np.asarray(alpha, float), B, rho, g, H, R, h, phi_rlp)["S_c_over_d"]


def branches(alpha, B, rho, g, H, R, h, phi_rlp=PHI_RLP) -> dict:
    """Both branches, their max and the controlling one at the angle ``alpha`` [rad]."""
    s = np.sin(alpha)
    beta = beta_he(B, rho, g, H, R, h, phi_rlp)
    f = 3 * s
    b = (2 * s + 1) / (1 + 2 * beta)
    return {
        "alpha": alpha,
        "beta_he": beta,
        "S_c_f_over_d": f,
        "S_c_B_over_d": b,
        "S_c_over_d": np.maximum(f, b),
        "branch": np.where(b > f, "bending", "friction"),
    }
