"""Loops: flexible strings (bonds, cosine angles) or rigid rings, and their diagnostics.

Flexible loops: bond_style harmonic (stretching, EA kept at any bead spacing) and, when
B > 0, angle_style cosine (bending, EI = B h). Beads are integrated with ``fix nve``
(translation only): they never spin. Bonds and cosine angles carry no torque, so freely
spinning beads would act as ball bearings under the grains; a real string's surface
cannot roll independently of its neighbours. Contacts between beads of one loop are
excluded. Health: bond strain above STRAIN_BOUND means the string came apart.

Rigid rings: the beads of each ring form one rigid body (fix rigid molecule); no
bonds, no angles; molecule ids come from fix property/atom.
"""

from __future__ import annotations

from . import Block, Span

STRAIN_BOUND = 0.2


def stretching(lp, pair_cutoff: bool = True) -> Block:
    r0 = lp.r0
    styles = [f"bond_style harmonic\nbond_coeff 1 {lp.bond_k:.9g} {r0:.9g}",
              "neigh_modify exclude molecule/intra beads"]
    if not pair_cutoff:  # no pair style: ghost atoms must still reach bonded neighbours
        styles.append(f"comm_modify cutoff {4 * r0:.9g}")
    return Block("loop_stretching", atom_style=("bond",), styles=tuple(styles), setup=(
        "compute blen beads bond/local dist",
        "compute bmax beads reduce max c_blen inputs local",
        "compute bmin beads reduce min c_blen inputs local",
        f"variable strain equal ternary(c_bmax+c_bmin>{2 * r0:.9g},c_bmax-{r0:.9g},"
        f"{r0:.9g}-c_bmin)/{r0:.9g}"),
        series=(("bond_strain", "v_strain"),),
        health=(("health_strain", "v_strain", STRAIN_BOUND),))


def bending(lp) -> Block:
    """Bending, EI = B h: angle_style cosine (rest straight, E = B (1 + cos theta)) or, for
    a rod curved at rest (a helix, angle_theta0 < 180), cosine/shift at its rest angle with
    the same stiffness (E = -U_min/2 (1 + cos(theta - theta0)), curvature U_min/2 = B)."""
    if lp.angle_theta0 < 180.0:
        return Block("loop_bending", parts=("pre_curved",), atom_style=("angle",), styles=(
            f"angle_style cosine/shift\nangle_coeff 1 {2 * lp.angle_b:.9g} "
            f"{lp.angle_theta0:.9g}",))
    return Block("loop_bending", atom_style=("angle",),
                 styles=(f"angle_style cosine\nangle_coeff 1 {lp.angle_b:.9g}",))


def torsion(lp) -> Block:
    """A helix's torsion, resting at its own dihedral phi0 (scene.build_helix): dihedral_style
    fourier with one term, E = K_f (1 + cos(phi - (phi0 + 180))) = K_f (1 - cos(phi - phi0)),
    whose curvature K_f equals the quadratic 2 K (E = K (phi - phi0)^2 near phi0). The
    quadratic style itself divides by sin(phi): a near-planar helix (phi0 ~ 1 degree)
    makes its forces blow up."""
    return Block("rod_torsion", atom_style=("dihedral",), styles=(
        f"dihedral_style fourier\ndihedral_coeff 1 1 {2 * lp.dihedral_k:.9g} 1 "
        f"{lp.dihedral_phi0 + 180.0:.9g}",))


def bead_motion(phases) -> Block:
    return Block("loop_motion", spans=(Span(("ib",), ("fix ib beads nve",), frozenset(phases)),))


def rigid_rings(phases) -> Block:
    return Block("rigid_rings", atom_style=("mol",),
                 styles=("neigh_modify exclude molecule/intra beads",),
                 spans=(Span(("rings",), ("fix rings beads rigid molecule",),
                             frozenset(phases)),))


def tracking(every: int) -> Block:
    """Each loop's (a helix's turn's) centre of mass vs time (loops.txt): loop spacings
    during a collapse. The chunk count is fixed at the start (a released turn's chunk is
    then empty: its centre reads 0)."""
    return Block("loop_tracking", setup=(
        "compute lchunk beads chunk/atom molecule nchunk once",
        "compute lcom beads com/chunk lchunk",
        f"fix lcomout beads ave/time {every} 1 {every} c_lcom[3] mode vector "
        "file loops.txt"))


def release_turns(mols: list[int], ke_rest: float) -> Block:
    """Uncoiling a helix turn by turn: before phase release<j> the beads of molecule
    ``mols[j]`` (its j-th turn from the top) are written to release<j>.dump with the
    whole helix as it stands, then deleted with their bonds and angles (the turn is peeled
    off and taken away; atom ids are kept, so the other turns' groups and the loop
    tracking stay valid). Each release phase ends once the grains rest (mean KE below
    ke_rest, after at least 0.05 s), at most t_turn_max."""
    acts = []
    for j, m in enumerate(mols):
        ph = f"release{j}"
        acts += [(f"before:{ph}", f"write_dump beads custom {ph}.dump id mol x y z "
                                  "modify sort id"),
                 (f"before:{ph}", f"group turn{m} molecule {m}"),
                 (f"before:{ph}", f"delete_atoms group turn{m} bond yes compress no"),
                 (f"before:{ph}", "variable t_rel equal $(time)")]
    return Block("helix_release", setup=(
        "variable t_rel equal 0.0",
        f"variable released equal (time-v_t_rel>0.05)*(v_kepg<{ke_rest:.6g})"),
        actions=tuple(acts))
