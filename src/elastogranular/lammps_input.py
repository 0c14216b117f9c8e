"""LAMMPS text for a scene: the data file, and the input script composed from its effects.

Nothing else writes LAMMPS text: the script is ``effects.compose`` of the blocks and
phases ``scenes.effects_and_phases`` lists for the scene (see scenes.py for the
protocols and effects/ for each effect's commands). Phases are printed as
``PHASE <name> <t_end>`` markers the runner follows. Run health is checked every 50 steps
(fix halt ... error hard); lost atoms are an error (thermo_modify lost error).
"""

from __future__ import annotations

import numpy as np

from . import effects, scenes
from .scene import BEAD, GRAIN, Scene


def data_file(sc: Scene, blocks) -> str:
    """The LAMMPS data file for the atom style the scene's effects need (see effects)."""
    style, flavour = effects.atom_style(blocks)
    p = sc.params
    d, h = p["d"], p["h"]
    g, lp = sc.grains, sc.loops
    ng, nb = len(g), len(lp.positions)
    L = max(4 * p["R_mold"], 2 * p["H_i"])
    zlo = -0.5 * h if scenes.boundary(sc).endswith("fm") else -L  # fixed floor at z = 0
    if sc.kind == "pedestal":
        # The box is shrink-wrapped ("m") with this box as its minimum, and the neighbour
        # bins fill all of it: down to the pedestal's foot (where fallen loops land; fallen
        # grains are removed well above it) and no wider than the column needs.
        L, zlo = 4 * p["R_mold"], -p["H_i"] - h
    zhi = g[:, 2].max() + d if ng else L
    bonds = flavour == "hybrid" and len(lp.bonds) > 0
    angles = bonds and len(lp.angles) > 0 and ("angle" in style or "molecular" in style)
    dihedrals = bonds and len(lp.dihedrals) > 0 and "molecular" in style
    lines = ["elastogranular " + sc.kind, "", f"{ng + nb} atoms", f"{n_types(sc)} atom types"]
    if bonds:
        lines += [f"{len(lp.bonds)} bonds", "1 bond types"]
    if angles:
        lines += [f"{len(lp.angles)} angles", "1 angle types"]
    if dihedrals:
        lines += [f"{len(lp.dihedrals)} dihedrals", "1 dihedral types"]
    lines += ["", f"{-L:.6g} {L:.6g} xlo xhi", f"{-L:.6g} {L:.6g} ylo yhi",
              f"{zlo:.6g} {zhi:.6g} zlo zhi", "", f"Atoms # {flavour}", ""]
    rho_g = p["rho_g"]
    packing = sc.extras.get("packing")
    rows = [(GRAIN, x, y, z, d, rho_g, 0) for x, y, z in g]
    rows += [(BEAD, x, y, z, h, lp.bead_density, k + 1)
             for (x, y, z), k in zip(lp.positions, lp.loop_index, strict=True)]
    # A shared pour's grains are written exactly (round-trip reprs): every run that starts
    # from it starts from the same bits.
    fx = ".17g" if packing is not None else ".9g"
    for i, (t, x, y, z, dia, rho, mol) in enumerate(rows, start=1):
        xyz = f"{x:{fx}} {y:{fx}} {z:{fx}}" if t == GRAIN else f"{x:.9g} {y:.9g} {z:.9g}"
        if flavour == "hybrid":
            lines.append(f"{i} {t} {xyz} {dia:.9g} {rho:.9g} {mol}")
        else:
            lines.append(f"{i} {t} {dia:.9g} {rho:.9g} {xyz}")
    if packing is not None:  # the pour's velocities (grains); beads start at rest
        vel = np.zeros((ng + nb, 6))
        vel[:ng, :3], vel[:ng, 3:] = packing.velocities, packing.omegas
        lines += ["", "Velocities", ""] + [
            f"{i} " + " ".join(f"{v:.17g}" for v in row) for i, row in enumerate(vel, start=1)]
    if flavour == "sphere" and nb:
        lines += ["", "Molecules", ""] + [f"{i} {r[6]}" for i, r in enumerate(rows, start=1)]
    if bonds:
        lines += ["", "Bonds", ""]
        lines += [f"{n} 1 {a + ng + 1} {b + ng + 1}" for n, (a, b) in enumerate(lp.bonds, 1)]
    if angles:
        lines += ["", "Angles", ""]
        lines += [f"{n} 1 {a + ng + 1} {b + ng + 1} {c + ng + 1}"
                  for n, (a, b, c) in enumerate(lp.angles, 1)]
    if dihedrals:
        lines += ["", "Dihedrals", ""]
        lines += [f"{n} 1 " + " ".join(str(i + ng + 1) for i in q)
                  for n, q in enumerate(lp.dihedrals, 1)]
    return "\n".join(lines) + "\n"


def n_types(sc: Scene) -> int:
    """Grains are type 1, loop beads type 2; a scene without loops has one type."""
    return 2 if sc.has_loops else 1


def build(sc: Scene, dt: float, everything: bool = False, data_name: str = "data.lmp"
          ) -> tuple[str, str, list[str], float]:
    """(data file, input script, effect names, longest simulated time [s]) at timestep dt."""
    blocks, phases = scenes.effects_and_phases(sc, dt, everything)
    p = sc.params
    skin = 0.1 * (p["d"] if sc.has_grains else p["h"])
    script = effects.compose(blocks, phases, dt, boundary=scenes.boundary(sc), skin=skin,
                             every=scenes.output_steps(p, dt), n_types=n_types(sc),
                             data_name=data_name,
                             title=f"elastogranular {sc.kind} scene")
    t_total = sum(ph.t_max for ph in phases)
    return data_file(sc, blocks), script, effects.names(blocks), t_total
