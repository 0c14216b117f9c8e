"""Walls: the floor, a pedestal, the pour wall, the mold (static and lifted).

All are granular walls with the grains' contact model (the mold with mu_mold). The pour
wall (radius R_mold - h, grains only) keeps the poured grains inside the loops, as the
experiment fills the loops from inside; the static mold (R_mold) holds grains and loops
while they relax; the lifted mold is an open cylinder (region moving at lift_speed,
fix wall/gran/region) that rises until its rim clears the column top.
"""

from __future__ import annotations

from . import Block, Span
from .contact import wall_model


def floor(sc, everything: bool = False, z: float = 0.0) -> Block:
    m = wall_model(sc, everything=everything)
    return Block("floor", setup=(f"fix floor all wall/gran granular {m} zplane {z:.9g} NULL",))


def pedestal(sc, everything: bool = False) -> Block:
    """A cylinder of the mold's radius under the column: z <= 0, r <= R_mold."""
    p = sc.params
    m = wall_model(sc, everything=everything)
    return Block("pedestal", setup=(
        f"region pedestal cylinder z 0 0 {p['R_mold']:.9g} {-p['H_i']:.9g} 0 side out "
        "units box",
        f"fix pedestal all wall/gran/region granular {m} region pedestal"))


def pour_wall(sc, radius: float, phases=("pour",), everything: bool = False) -> Block:
    m = wall_model(sc, sc.params["mu_mold"], everything)
    return Block("pour_wall", spans=(Span(("pourwall",), (
        f"fix pourwall grains wall/gran granular {m} zcylinder {radius:.9g}",),
        frozenset(phases)),))


def mold_static(sc, phases=("relax",), everything: bool = False) -> Block:
    p = sc.params
    m = wall_model(sc, p["mu_mold"], everything)
    return Block("mold_static", spans=(Span(("moldstatic",), (
        f"fix moldstatic all wall/gran granular {m} zcylinder {p['R_mold']:.9g}",),
        frozenset(phases)),))


def mold_lift(sc, everything: bool = False) -> Block:
    p = sc.params
    m = wall_model(sc, p["mu_mold"], everything)
    cmds = ("variable t0 equal $(time)",
            f"variable mdz equal {p['lift_speed']:.9g}*(time-v_t0)",
            f"region mold cylinder z 0 0 {p['R_mold']:.9g} 0 {3 * p['H_i']:.9g} side in open 1 "
            "open 2 move NULL NULL v_mdz units box",
            f"fix mold all wall/gran/region granular {m} region mold")
    # All-on: the lifted mold stays a wall above the column while it settles (no contact,
    # but its cost is paid every step), as a generator that never removes a fix would.
    phases = {"lift", "settle"} if everything else {"lift"}
    return Block("mold_lift", spans=(Span(("mold",), cmds, frozenset(phases)),))


def lift_time(p: dict) -> float:
    """Time for the mold rim to clear the column top (H_i + d) at lift_speed."""
    return (p["H_i"] + p["d"]) / p["lift_speed"] if p["lift_speed"] > 0 else 0.0
