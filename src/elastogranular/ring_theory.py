"""An elastic ring pinched by two opposite point forces F: Euler-Bernoulli theory. Pure.

Dimensionless: load f = F l^2 / EI, shortening of the loaded diameter Delta / l, with l
the circumference (l = 2 pi R).

- Small deflection (Castigliano): Delta = (pi/4 - 2/pi) F R^3 / EI, i.e.
  Delta/l = (pi/4 - 2/pi) f / (2 pi)^3.
- Large deflection (the planar elastica, inextensible): by symmetry one quarter of the
  ring, from the unloaded point B (tangent perpendicular to the load) to the loaded point
  A (tangent along the load), carries a constant internal force F/2 along the load and a
  moment M(s) = M_B + (F/2) Y(s), Y being the distance from B across the load line; so
  theta'(s) = M(s)/EI with theta(0) = 0 and theta(l/4) = -pi/2 fixes M_B (shooting).
  A rod straight at rest bent into the ring (the discrete loop's cosine angles) and a
  naturally circular ring obey the same equations: the rest curvature only shifts M_B.
  Delta = 2R - 2 X(l/4), X measured along the load from B.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

SMALL = math.pi / 4 - 2 / math.pi


def small_deflection(f):
    """Delta/l of the linear theory at load f = F l^2/EI."""
    return SMALL * np.asarray(f, float) / (2 * math.pi) ** 3


def _quarter(m_B: float, f: float):
    def rhs(s, u):
        theta, X, Y = u
        return [m_B - 0.5 * f * Y, math.cos(theta), math.sin(theta)]

    return solve_ivp(rhs, (0.0, 0.25), [0.0, 0.0, 0.0], rtol=1e-10, atol=1e-12)


def elastica(f: float) -> float:
    """Delta/l of the inextensible elastica at load f = F l^2/EI (f >= 0)."""
    if f == 0:
        return 0.0

    def miss(m_B):
        return _quarter(m_B, f).y[0, -1] + math.pi / 2

    m0 = -2 * math.pi  # the unloaded ring's curvature -1/R in units of 1/l
    lo, hi = m0 - 1.0, m0 + 1.0
    while miss(lo) * miss(hi) > 0:
        lo, hi = lo - (hi - lo), hi + (hi - lo)
        if hi - lo > 1e4:
            raise ValueError(f"no elastica equilibrium found at f = {f:g}")
    m_B = brentq(miss, lo, hi, xtol=1e-13)
    X = _quarter(m_B, f).y[1, -1]
    return 1 / math.pi - 2 * X


def elastica_curve(f) -> np.ndarray:
    return np.array([elastica(float(x)) for x in np.atleast_1d(f)])
