"""The physics probes' LAMMPS scripts: one or two grains with the column's contact model.

Each script prints its result as ``RESULT <name> <value>`` (lammps_process.run_script reads it):
- ``restitution``: a grain hits the floor at v0 without gravity; prints its final vz;
- ``hertz``: two grains held at overlap delta (no motion, no damping); prints the normal
  force on the second.
``model`` is the pair_coeff text of effects.contact.model, so a change to the column's
contact model is what the probes test.
"""

from __future__ import annotations

import math

_HEAD = """units si
atom_style sphere
atom_modify map array
boundary m m m
newton off
comm_modify vel yes
region box block -{L} {L} -{L} {L} -{L} {L} units box
create_box 1 box
"""


def restitution(model: str, d: float, rho: float, v0: float, dt: float) -> str:
    t_run = 20 * d / v0
    return _HEAD.format(L=10 * d + v0 * t_run) + f"""
create_atoms 1 single 0 0 {0.5 * d + 0.05 * d} units box
set atom 1 diameter {d} density {rho}
pair_style granular
pair_coeff * * {model}
fix floor all wall/gran granular {model} zplane 0.0 NULL
fix i all nve/sphere
velocity all set 0 0 {-v0} units box
timestep {dt}
run {int(math.ceil(t_run / dt))}
print "RESULT vz $(vz[1]:%.12g)"
"""


def _pair(model: str, d: float, rho: float, delta: float) -> str:
    """Two grains on the x axis at overlap delta, with the column's contact model."""
    return _HEAD.format(L=5 * d) + f"""
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {d - delta:.15g} 0 0 units box
set group all diameter {d} density {rho}
pair_style granular
pair_coeff * * {model}
"""


def hertz(model: str, d: float, rho: float, delta: float) -> str:
    return _pair(model, d, rho, delta) + """timestep 1e-9
run 0
print "RESULT fx $(fx[2]:%.12g)"
"""


def rolling(model: str, d: float, rho: float, delta: float, omega0: float, dt: float,
            steps: int) -> str:
    """Two grains held at overlap delta, counter-spun at +-omega0 about y: pure rolling,
    no slip, so only the rolling spring acts. Writes the largest |omega_y| / omega0 at every
    step of the run's second half to ``omega.txt`` (<= 1 when the spring is integrated
    stably: it only oscillates and damps)."""
    half = steps // 2
    return _pair(model, d, rho, delta) + f"""fix hold all setforce 0.0 0.0 0.0
fix i all nve/sphere
set atom 1 omega 0 {omega0:.15g} 0
set atom 2 omega 0 {-omega0:.15g} 0
compute om all property/atom omegay
variable a atom abs(c_om)/{omega0:.15g}
compute w all reduce max v_a
timestep {dt:.15g}
run {half}
fix out all ave/time 1 1 1 c_w file omega.txt
run {steps - half}
"""
