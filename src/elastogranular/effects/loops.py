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
    return Block("loop_bending", atom_style=("angle",),
                 styles=(f"angle_style cosine\nangle_coeff 1 {lp.angle_b:.9g}",))


def bead_motion(phases) -> Block:
    return Block("loop_motion", spans=(Span(("ib",), ("fix ib beads nve",), frozenset(phases)),))


def rigid_rings(phases) -> Block:
    return Block("rigid_rings", atom_style=("mol",),
                 styles=("neigh_modify exclude molecule/intra beads",),
                 spans=(Span(("rings",), ("fix rings beads rigid molecule",),
                             frozenset(phases)),))


def tracking(every: int) -> Block:
    """Each loop's centre of mass vs time (loops.txt): loop spacings during a collapse."""
    return Block("loop_tracking", setup=(
        "compute lchunk beads chunk/atom molecule",
        "compute lcom beads com/chunk lchunk",
        f"fix lcomout beads ave/time {every} 1 {every} c_lcom[3] mode vector "
        "file loops.txt"))
