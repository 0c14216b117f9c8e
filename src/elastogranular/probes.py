"""Small LAMMPS scenes that check the column's physics against known answers.

They reuse the column's own contact model (lammps_input.contact_model) and loop
construction (scene.build_loops), so a change there is what they test:
- restitution: a grain hits the floor at v0 without gravity; e = -v_after/v0;
- hertz: two grains held at overlap delta; the normal force vs (4/3) E* sqrt(R*) delta^1.5;
- ring: one loop pinched by two opposite point forces F (no grains, no gravity); the
  shortening of the loaded diameter vs the Euler-Bernoulli ring,
  Delta = (pi/4 - 2/pi) F R^3 / EI for small deflection.
"""

from __future__ import annotations

import math

from . import lammps_input, runner, scene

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
    return lammps_input.contact_model(E, p["e_g"], p["nu_g"], p["mu"], K_r, p["gamma_r"],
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


def ring_pinch(p: dict, F: float, workdir, t_run: float = 0.2, damping: float | None = None
               ) -> dict:
    """One loop pinched by +-F along x at two opposite beads; returns geometry and Delta.

    The loop is built by scene.build_loops (one ring at z = 0); a viscous drag takes it
    to static equilibrium. Returns {'Delta': shortening of the loaded diameter [m],
    'D0': initial loaded diameter, 'R': ring radius, 'l': circumference, 'EI': B*h}.
    """
    q = dict(p, H_i=p["S_i"] * p["d"] * 1.5)  # exactly one loop
    lp = scene.build_loops(q)
    n = len(lp.positions)
    pos = lp.positions.copy()
    pos[:, 2] = 0.0
    R = lp.ring_radius
    L = 3 * R
    lines = ["probe ring", "", f"{n} atoms", "1 atom types", f"{n} bonds", "1 bond types",
             f"{n} angles", "1 angle types", "", f"{-L} {L} xlo xhi", f"{-L} {L} ylo yhi",
             f"{-L} {L} zlo zhi", "", "Atoms # hybrid", ""]
    lines += [f"{i + 1} 1 {x:.12g} {y:.12g} {z:.12g} {p['h']} {lp.bead_density:.9g} 1"
              for i, (x, y, z) in enumerate(pos)]
    lines += ["", "Bonds", ""] + [f"{k + 1} 1 {a + 1} {b + 1}" for k, (a, b) in enumerate(lp.bonds)]
    lines += ["", "Angles", ""] + [f"{k + 1} 1 {a + 1} {b + 1} {c + 1}"
                                   for k, (a, b, c) in enumerate(lp.angles)]
    i0, i1 = 1, n // 2 + 1  # beads at phi = 0 (x = +R) and phi = pi (x = -R); n is even
    mass = lp.bead_mass
    k_bend = 16 * lp.angle_b / lp.r0**2
    omega = math.sqrt(max(8 * lp.bond_k, k_bend) / mass)
    dt = 0.1 * 2 * math.pi / omega
    # Critical damping of the ring's lowest (ovalisation) mode: omega_2^2 ~ 36 EI/(5 m_l R^4)
    m_line = mass / lp.r0
    om2 = math.sqrt(36 * p["B"] * p["h"] / (5 * m_line * R**4))
    gamma = damping if damping is not None else 2 * om2 * mass
    script = f"""units si
atom_style hybrid sphere angle
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
read_data ring.data
pair_style zero {2 * p['h']}
pair_coeff * *
bond_style harmonic
bond_coeff 1 {lp.bond_k:.12g} {lp.r0:.12g}
angle_style cosine
angle_coeff 1 {lp.angle_b:.12g}
group a id {i0}
group b id {i1}
variable x0 equal $(x[{i0}]-x[{i1}])
fix i all nve
fix visc all viscous {gamma:.12g}
fix fa a addforce {-F:.12g} 0 0
fix fb b addforce {F:.12g} 0 0
timestep {dt:.12g}
run {int(math.ceil(t_run / dt))}
print "RESULT D0 $(v_x0:%.15g)"
print "RESULT D1 $(x[{i0}]-x[{i1}]:%.15g)"
"""
    out = runner.run_script(script, workdir, {"ring.data": "\n".join(lines) + "\n"})
    return {"Delta": out["D0"] - out["D1"], "D0": out["D0"], "R": R, "l": 2 * math.pi * R,
            "EI": p["B"] * p["h"], "n_beads": n}


def ring_small_deflection(F: float, R: float, EI: float) -> float:
    """Euler-Bernoulli ring, diametral point loads: shortening of the loaded diameter."""
    return (math.pi / 4 - 2 / math.pi) * F * R**3 / EI
