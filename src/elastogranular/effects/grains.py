"""The grains: integration, diagnostics and health, the trim to H_i, snapshots.

Diagnostics (time-series columns): column top on the footprint (r <= R_mold), grains
there, mean grain kinetic energy (translation + rotation) and the largest grain overlap
/ d. Health (checked every 50 steps, stops the run with the fix named): the mean grain
kinetic energy above the largest potential energy a grain starts with (energy from
nowhere), and overlap above OVERLAP_BOUND * d (outside Hertz theory: dt or stiffness).
"""

from __future__ import annotations

from . import Block

OVERLAP_BOUND = 0.1


def grains(sc, ke_bound: float) -> Block:
    p = sc.params
    d, R = p["d"], p["R_mold"]
    return Block("grain_motion", setup=(
        "fix ig grains nve/sphere",
        f"region footprint cylinder z 0 0 {R:.9g} INF INF units box",
        "variable ngr equal count(grains)",
        "variable nfp equal count(grains,footprint)",
        f"variable Htop equal (v_nfp>0)*(bound(grains,zmax,footprint)+{d / 2:.9g})",
        "compute ktr grains ke",
        "compute krot grains erotate/sphere",
        "variable kepg equal (c_ktr+c_krot)/(v_ngr+(v_ngr==0))",
        "compute gpair grains pair/local dist",
        "compute dmin grains reduce min c_gpair inputs local",
        f"variable overlap equal (count(grains)>1)*({d:.9g}-c_dmin)/{d:.9g}"),
        series=(("H_top", "v_Htop"), ("n_footprint", "v_nfp"), ("ke_per_grain", "v_kepg"),
                ("overlap_over_d", "v_overlap")),
        health=(("health_ke", "v_kepg", ke_bound),
                ("health_overlap", "v_overlap", OVERLAP_BOUND)))


def trim(H_i: float, d: float, before: str = "relax") -> Block:
    """Grains whose top lies above H_i are deleted (the experiment's levelled fill)."""
    return Block("trim_to_height", actions=tuple((f"before:{before}", c) for c in (
        f"region above block INF INF INF INF {H_i - d / 2:.9g} INF units box",
        "group above region above",
        "group trim intersect above grains",
        "delete_atoms group trim compress no",
        "group above delete",
        "group trim delete")))


def snapshots(initial_after: str | None, final_after: str, mol: bool = True) -> Block:
    """Dumps (OVITO/LAMMPS custom format, sorted by id): initial.dump and final.dump."""
    acts = []
    cols = "id type mol x y z radius" if mol else "id type x y z radius"
    if initial_after:
        acts.append((f"after:{initial_after}",
                     f"write_dump all custom initial.dump {cols} modify sort id"))
    acts.append((f"after:{final_after}", f"write_dump all custom final.dump {cols} vx vy vz "
                 "omegax omegay omegaz modify sort id"))
    return Block("snapshots", actions=tuple(acts))


def snapshot(after: str, name: str) -> Block:
    """One more full dump (as final.dump: with velocities) after phase ``after``."""
    return Block("snapshot_" + after, actions=((f"after:{after}",
                                                f"write_dump all custom {name} id type mol x "
                                                "y z radius vx vy vz omegax omegay omegaz "
                                                "modify sort id"),))


def drop(height: float, before: str) -> Block:
    """Impact: the settled, filled column is raised by ``height`` and falls (in its mold)."""
    return Block("drop_impact", actions=((f"before:{before}",
                                          f"displace_atoms all move 0 0 {height:.9g} units box"),))


def trajectory(every: int, mol: bool = True) -> Block:
    """Every ``every`` steps a frame of every particle (traj.dump): for animations."""
    cols = "id type mol x y z radius" if mol else "id type x y z radius"
    return Block("trajectory", setup=(f"dump traj all custom {every} traj.dump {cols}",
                                      "dump_modify traj sort id"))


def packing(after: str) -> Block:
    """The pour's result at full precision (packing.dump, sorted by id): a column that
    starts from it sees the very grain positions and velocities the pour ended with."""
    return Block("packing", actions=((f"after:{after}",
                                      "write_dump grains custom packing.dump id x y z vx vy vz "
                                      "omegax omegay omegaz radius modify sort id format float "
                                      "%.17g"),))
