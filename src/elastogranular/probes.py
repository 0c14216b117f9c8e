"""Small LAMMPS scenes that check the column's physics against known answers.

They reuse the column's own contact model (effects.contact.model), so a change there is
what they test:
- restitution: a grain hits the floor at v0 without gravity; e = -v_after/v0;
- hertz: two grains held at overlap delta; the normal force vs (4/3) E* sqrt(R*) delta^1.5.
The loops are checked by the ring_compression scene against the elastica (ring_theory).
"""

from __future__ import annotations

import math

from . import runner, scene
from .effects.contact import model as contact_model

_HEAD = """units si
atom_style sphere
atom_modify map array
boundary m m m
newton off
comm_modify vel yes
region box block -{L} {L} -{L} {L} -{L} {L} units box
create_box 1 box
"""


def _grain_model(p: dict) -> str:
    E, _, K_r = scene.grain_stiffness(p)
    return contact_model(E, p["e_g"], p["nu_g"], p["mu"], K_r, p["gamma_r"],
                                      p["mu"] * p["mu_r_ratio"])


def restitution(p: dict, v0: float, dt: float, workdir) -> float:
    """Measured coefficient of restitution of a grain-floor impact at speed v0."""
    d = p["d"]
    model = _grain_model(p)
    t_run = 20 * d / v0
    script = _HEAD.format(L=10 * d + v0 * t_run) + f"""
create_atoms 1 single 0 0 {0.5 * d + 0.05 * d} units box
set atom 1 diameter {d} density {p['rho_g']}
pair_style granular
pair_coeff * * {model}
fix floor all wall/gran granular {model} zplane 0.0 NULL
fix i all nve/sphere
velocity all set 0 0 {-v0} units box
timestep {dt}
run {int(math.ceil(t_run / dt))}
print "RESULT vz $(vz[1]:%.12g)"
"""
    out = runner.run_script(script, workdir)
    return out["vz"] / v0


def hertz_force(p: dict, delta: float, workdir) -> float:
    """Normal force [N] between two grains at overlap delta (static, no damping)."""
    d = p["d"]
    script = _HEAD.format(L=5 * d) + f"""
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {d - delta:.15g} 0 0 units box
set group all diameter {d} density {p['rho_g']}
pair_style granular
pair_coeff * * {_grain_model(p)}
timestep 1e-9
run 0
print "RESULT fx $(fx[2]:%.12g)"
"""
    return runner.run_script(script, workdir)["fx"]


def hertz_theory(p: dict, delta: float) -> float:
    E = p["E_g"] * p["E_g_scale"]
    E_star = E / (2 * (1 - p["nu_g"] ** 2))
    return 4 / 3 * E_star * math.sqrt(p["d"] / 4) * delta**1.5
