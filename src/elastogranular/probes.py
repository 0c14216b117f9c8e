"""Small LAMMPS scenes that check the column's physics against known answers.

They reuse the column's own contact model (effects.contact.model); their scripts are
effects/probes.py:
- restitution: a grain hits the floor at v0 without gravity; e = -v_after/v0;
- hertz: two grains held at overlap delta; the normal force vs (4/3) E* sqrt(R*) delta^1.5.
The loops are checked by the ring_compression scene against the elastica (ring_theory).
"""

from __future__ import annotations

import math

from . import runner, scene
from .effects import probes as fx_probes
from .effects.contact import model as contact_model


def _grain_model(p: dict) -> str:
    E, _, K_r = scene.grain_stiffness(p)
    return contact_model(E, p["e_g"], p["nu_g"], p["mu"], K_r, p["gamma_r"],
                         p["mu"] * p["mu_r_ratio"])


def restitution(p: dict, v0: float, dt: float, workdir) -> float:
    """Measured coefficient of restitution of a grain-floor impact at speed v0."""
    script = fx_probes.restitution(_grain_model(p), p["d"], p["rho_g"], v0, dt)
    return runner.run_script(script, workdir)["vz"] / v0


def hertz_force(p: dict, delta: float, workdir) -> float:
    """Normal force [N] between two grains at overlap delta (static, no damping)."""
    script = fx_probes.hertz(_grain_model(p), p["d"], p["rho_g"], delta)
    return runner.run_script(script, workdir)["fx"]


def hertz_theory(p: dict, delta: float) -> float:
    E = p["E_g"] * p["E_g_scale"]
    E_star = E / (2 * (1 - p["nu_g"] ** 2))
    return 4 / 3 * E_star * math.sqrt(p["d"] / 4) * delta**1.5
