"""LAMMPS text for the column scene: the data file and the input script. Pure functions.

Protocol (phases are printed as ``PHASE <name> <t_end>`` markers the runner follows):
1. pour    grains fall from a loose lattice onto the floor inside the loops (a wall at
           R_mold - h keeps them there, as the experiment fills the loops from inside);
           loops are held in place (not integrated) against the mold wall so grains
           settle around them; stops early once the mean grain KE is below ke_rest.
2. trim    grains whose top lies above H_i are deleted (the experiment's levelled fill).
3. relax   loops are released and everything settles briefly inside the mold (R_mold).
4. lift    the mold (a moving open cylinder, fix wall/gran/region) rises at lift_speed
           until its rim clears the column top; lift_speed = 0 removes it at once.
5. settle  the free column comes to rest (fix halt on mean grain KE) or t_settle_max.
(With drop_height > 0 the settled, filled column is first raised and falls onto the floor
inside the mold: the impact scene.)

Run health is checked every 50 steps in every phase (fix halt ... error hard): NaN in the
diagnostics, mean grain kinetic energy above the largest potential energy a grain starts
with (energy from nowhere), bond strain above STRAIN_BOUND, grain overlap above
OVERLAP_BOUND * d; lost atoms are an error (thermo_modify lost error).

Contact model (pair_style granular, same model on floor and mold walls):
  hertz/material E e nu, damping coeff_restitution (the damping that LAMMPS maps to a
  restitution coefficient for Hertz contacts, so the configured e is what a collision
  gives), tangential mindlin NULL 1 mu (k_t = 8 G* a: the paper's K_t = 4E/(2(2-nu)(1+nu))
  per unit contact radius), rolling sds K_r gamma_r mu_r, twisting marshall.

Loop beads are integrated with ``fix nve`` (translation only): they never spin. Bonds
and cosine angles carry no torque, so freely spinning beads would act as ball bearings
under the grains; a real string's surface cannot roll independently of its neighbours.
Contacts between beads of one loop are excluded (neigh_modify exclude molecule/intra).
"""

from __future__ import annotations

import math

import numpy as np

from .scene import ColumnScene

GRAIN, BEAD = 1, 2
STRAIN_BOUND = 0.2  # a loop bond stretched by 20 % means the string has come apart
OVERLAP_BOUND = 0.1  # grain overlap of 10 % of d: far outside Hertz theory (dt or stiffness)


def data_file(scene: ColumnScene) -> str:
    p = scene.params
    d, h = p["d"], p["h"]
    g, lp = scene.grains, scene.loops
    ng, nb = len(g), len(lp.positions)
    L = max(4 * p["R_mold"], 2 * p["H_i"])
    zhi = g[:, 2].max() + d if ng else p["H_i"] * 2
    lines = [
        "elastogranular column",
        "",
        f"{ng + nb} atoms",
        "2 atom types",
        f"{len(lp.bonds)} bonds",
        "1 bond types",
        f"{len(lp.angles)} angles",
        "1 angle types",
        "",
        f"{-L:.6g} {L:.6g} xlo xhi",
        f"{-L:.6g} {L:.6g} ylo yhi",
        f"{-0.5 * h:.6g} {zhi:.6g} zlo zhi",
        "",
        "Atoms # hybrid",
        "",
    ]
    rho_g = p["rho_g"]
    for i, (x, y, z) in enumerate(g, start=1):
        lines.append(f"{i} {GRAIN} {x:.9g} {y:.9g} {z:.9g} {d:.9g} {rho_g:.9g} 0")
    for j, ((x, y, z), k) in enumerate(zip(lp.positions, lp.loop_index, strict=True), start=1):
        lines.append(
            f"{ng + j} {BEAD} {x:.9g} {y:.9g} {z:.9g} {h:.9g} {lp.bead_density:.9g} {k + 1}"
        )
    if nb:
        lines += ["", "Bonds", ""]
        lines += [f"{n} 1 {a + ng + 1} {b + ng + 1}" for n, (a, b) in enumerate(lp.bonds, 1)]
        lines += ["", "Angles", ""]
        lines += [
            f"{n} 1 {a + ng + 1} {b + ng + 1} {c + ng + 1}"
            for n, (a, b, c) in enumerate(lp.angles, 1)
        ]
    return "\n".join(lines) + "\n"


def contact_model(E: float, e: float, nu: float, mu: float, k_r: float, gamma_r: float,
                  mu_r: float) -> str:
    s = f"hertz/material {E:.6g} {e:.6g} {nu:.6g} tangential mindlin NULL 1.0 {mu:.6g}"
    if mu_r > 0 and k_r > 0:
        s += f" rolling sds {k_r:.6g} {gamma_r:.6g} {mu_r:.6g}"
    if mu > 0:
        s += " twisting marshall"
    return s + " damping coeff_restitution"


def _steps(t: float, dt: float) -> int:
    return max(1, int(math.ceil(t / dt)))


def input_script(scene: ColumnScene, dt: float, data_name: str = "data.lmp") -> str:
    p = scene.params
    d, R, mu = p["d"], p["R_mold"], p["mu"]
    mu_r = mu * p["mu_r_ratio"]
    E, e = scene.E_contact, p["e_g"]
    lp = scene.loops
    grain_model = contact_model(E, e, p["nu_g"], mu, scene.K_r, p["gamma_r"], mu_r)
    bead_model = contact_model(p["E_l"], e, p["nu_l"], mu, scene.K_r, p["gamma_r"], mu_r)
    mold_model = contact_model(E, e, p["nu_g"], p["mu_mold"], 0.0, 0.0, 0.0)
    every = _steps(p["output_every"], dt)
    thermo_every = max(every, _steps(0.05, dt))
    ke = p["ke_rest"]
    H_col = p["H_i"] + d  # mold lift ends when its rim clears this height
    # Energy bound: with gravity the only source (and the mold's slow push), the mean grain
    # kinetic energy cannot exceed the largest potential energy any grain starts with.
    z_top = float(scene.grains[:, 2].max()) + p["drop_height"] + d
    ke_bound = scene.grain_mass * (p["g"] * z_top + p["lift_speed"] ** 2)
    out = [
        "# elastogranular column scene (generated; do not edit)",
        "units si",
        "atom_style hybrid sphere angle",
        "atom_modify map array",
        "boundary m m fm",
        "newton off",
        "comm_modify vel yes",
        f"read_data {data_name}",
        f"neighbor {0.1 * d:.6g} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"group grains type {GRAIN}",
        f"group beads type {BEAD}",
        "neigh_modify exclude molecule/intra beads",
        "pair_style granular",
        f"pair_coeff {GRAIN} {GRAIN} {grain_model}",
        f"pair_coeff {BEAD} {BEAD} {bead_model}",
        f"bond_style harmonic\nbond_coeff 1 {lp.bond_k:.9g} {lp.r0:.9g}",
        f"angle_style cosine\nangle_coeff 1 {lp.angle_b:.9g}",
        f"timestep {dt:.9g}",
        f"fix grav all gravity {p['g']:.6g} vector 0 0 -1",
        f"fix floor all wall/gran granular {grain_model} zplane 0.0 NULL",
        # During the pour the grains are kept inside the loops (a wall at R - h), as the
        # experiment fills the loops from inside; no grain can wedge between loops.
        f"fix moldgrains grains wall/gran granular {mold_model} zcylinder {R - p['h']:.9g}",
        "fix ig grains nve/sphere",
        # Diagnostics: column top on the footprint, grains there, energy, bond lengths.
        f"region footprint cylinder z 0 0 {R:.9g} INF INF units box",
        "variable ngr equal count(grains)",
        "variable nfp equal count(grains,footprint)",
        f"variable Htop equal (v_nfp>0)*(bound(grains,zmax,footprint)+{d / 2:.9g})",
        "compute ktr grains ke",
        "compute krot grains erotate/sphere",
        "variable kepg equal (c_ktr+c_krot)/(v_ngr+(v_ngr==0))",
        "compute blen beads bond/local dist",
        "compute bmax beads reduce max c_blen inputs local",
        "compute bmin beads reduce min c_blen inputs local",
        f"variable strain equal ternary(c_bmax+c_bmin>{2 * lp.r0:.9g},c_bmax-{lp.r0:.9g},"
        f"{lp.r0:.9g}-c_bmin)/{lp.r0:.9g}",
        "compute gpair grains pair/local dist",
        "compute dmin grains reduce min c_gpair inputs local",
        f"variable overlap equal ({d:.9g}-c_dmin)/{d:.9g}",
        "variable nanflag equal (v_kepg!=v_kepg)+(v_strain!=v_strain)+(v_Htop!=v_Htop)",
        # Run health, checked every 50 steps in every phase: a breach stops LAMMPS with an
        # error naming the fix (health_<what>), the step and the value.
        "fix health_nan all halt 50 v_nanflag > 0.5 error hard message yes",
        f"fix health_ke all halt 50 v_kepg > {ke_bound:.6g} error hard message yes",
        f"fix health_strain all halt 50 v_strain > {STRAIN_BOUND:g} error hard message yes",
        f"fix health_overlap all halt 50 v_overlap > {OVERLAP_BOUND:g} error hard message yes",
        "thermo_style custom step time atoms v_kepg v_Htop v_nfp v_strain",
        "thermo_modify lost error norm no flush yes",
        f"thermo {thermo_every}",
        f'fix ts all print {every} "$(time:%.6f) $(v_Htop:%.6g) $(v_nfp) $(v_kepg:%.6g) '
        f'$(v_strain:%.6g) $(v_overlap:%.6g)" file timeseries.txt screen no title "time H_top '
        'n_footprint ke_per_grain bond_strain overlap_over_d"',
        # 1. pour
        f"variable poured equal (time>{0.15:.6g})*(v_kepg<{ke:.6g})",
        f'print "PHASE pour {p["t_pour_max"]:.6g}"',
        f"fix stop all halt {every} v_poured > 0.5 error continue",
        f"run {_steps(p['t_pour_max'], dt)}",
        "unfix stop",
        # 2. trim
        f"region above block INF INF INF INF {p['H_i'] - d / 2:.9g} INF units box",
        "group above region above",
        "group trim intersect above grains",
        "delete_atoms group trim compress no",
        "group above delete",
        "group trim delete",
        # 3. relax with loops free, grains and loops inside the mold
        "unfix moldgrains",
        f"fix moldstatic all wall/gran granular {mold_model} zcylinder {R:.9g}",
        "fix ib beads nve",
        f'print "PHASE relax {p["t_relax"]:.6g}"',
        f"run {_steps(p['t_relax'], dt) if p['t_relax'] > 0 else 0}",
        "write_dump all custom initial.dump id type mol x y z radius modify sort id",
        "unfix moldstatic",
    ]
    if p["drop_height"] > 0:  # impact: the filled column, in its mold, falls onto the floor
        out.insert(out.index("unfix moldstatic"),
                   f"displace_atoms all move 0 0 {p['drop_height']:.9g} units box")
    if p["lift_speed"] > 0:
        t_lift = H_col / p["lift_speed"]
        out += [
            "variable t0 equal $(time)",
            f"variable mdz equal {p['lift_speed']:.9g}*(time-v_t0)",
            f"region mold cylinder z 0 0 {R:.9g} 0 {3 * p['H_i']:.9g} side in open 1 open 2 "
            "move NULL NULL v_mdz units box",
            f"fix mold all wall/gran/region granular {mold_model} region mold",
            f'print "PHASE lift {t_lift:.6g}"',
            f"run {_steps(t_lift, dt)}",
            "unfix mold",
        ]
    out += [
        "variable t1 equal $(time)",
        f"variable rested equal (time-v_t1>{0.05:.6g})*(v_kepg<{ke:.6g})",
        f'print "PHASE settle {p["t_settle_max"]:.6g}"',
        f"fix stop all halt {every} v_rested > 0.5 error continue",
        f"run {_steps(p['t_settle_max'], dt)}",
        "unfix stop",
        "write_dump all custom final.dump id type mol x y z radius vx vy vz omegax omegay "
        "omegaz modify sort id",
        'print "PHASE done 0"',
    ]
    return "\n".join(out) + "\n"


def read_dump(path) -> dict[str, np.ndarray]:
    """Columns of a LAMMPS custom dump (single snapshot) as arrays keyed by name."""
    with open(path) as f:
        lines = f.read().splitlines()
    i = next(k for k, s in enumerate(lines) if s.startswith("ITEM: ATOMS"))
    names = lines[i].split()[2:]
    rows = [r.split() for r in lines[i + 1:] if r.strip()]
    arr = np.array(rows, dtype=float) if rows else np.zeros((0, len(names)))
    return {n: arr[:, k] for k, n in enumerate(names)}
