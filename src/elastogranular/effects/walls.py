"""Walls: the floor, a pedestal, the pour wall, the mold (static and lifted).

All are granular walls with the grains' contact model (the mold with mu_mold). The pour
wall (radius R_mold - h, grains only) keeps the poured grains inside the loops, as the
experiment fills the loops from inside; the static mold (R_mold) holds grains and loops
while they relax; the lifted mold is an open cylinder (region moving at lift_speed,
fix wall/gran/region) that rises until its rim clears the column top. The plate (the
compression scenes) is a rigid horizontal plane with the grains' contact model that comes
down on the standing column at a constant speed (plate_speed).
"""

from __future__ import annotations

import math

from . import HEALTH_EVERY, Block, Phase, Span
from .contact import wall_model


def floor(sc, everything: bool = False, z: float = 0.0, contacts: bool = False,
          group: str = "all") -> Block:
    """The ground; with ``contacts`` its per-atom contact forces are kept (f_floor[4] is the
    z force on each particle), so the force it carries can be read. With ``group`` only
    that group meets it (``beads``: the loops that fall off a pedestal land at its foot
    rather than falling on, which would stretch the shrink-wrapped box and its neighbour
    bins without bound)."""
    m = wall_model(sc, everything=everything)
    name = "floor" if group == "all" else f"floor_{group}"
    return Block(name, setup=(f"fix {name} {group} wall/gran granular {m} zplane {z:.9g} NULL"
                              + (" contacts" if contacts else ""),))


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


def mold_model(sc, everything: bool = False) -> str:
    """The mold's contact model while it holds and leaves the column: the grains' own
    (sliding and rolling friction) with mold_as_grains, as the authors' mold; else
    mu_mold."""
    if sc.params["mold_as_grains"]:
        return wall_model(sc, everything=everything)
    return wall_model(sc, sc.params["mu_mold"], everything)


def mold_static(sc, phases=("relax",), everything: bool = False) -> Block:
    m = mold_model(sc, everything)
    p = sc.params
    return Block("mold_static", spans=(Span(("moldstatic",), (
        f"fix moldstatic all wall/gran granular {m} zcylinder {p['R_mold']:.9g}",),
        frozenset(phases)),))


def mold_lift(sc, everything: bool = False) -> Block:
    """The mold lifted at lift_speed: continuously, or (lift_stage > 0) in steps of
    lift_stage d, each followed by a hold with the mold still (lift_holds)."""
    p = sc.params
    m = mold_model(sc, everything)
    # The rim's height mdz is redefined at each phase boundary from its current value, so
    # it is continuous across a step and its hold whatever a phase's step rounding.
    moving = f"variable mdz equal v_mz0+{p['lift_speed']:.9g}*(time-v_t0)"
    acts = []
    for k, name in enumerate(lift_phases(p)):
        start = "variable mz0 equal 0.0" if k == 0 else "variable mz0 equal $(v_mdz)"
        if name.startswith("hold"):
            acts += [(f"before:{name}", start), (f"before:{name}", "variable mdz equal v_mz0")]
        else:
            acts += [(f"before:{name}", c) for c in (start, "variable t0 equal $(time)", moving)]
    if not everything:  # the rim's record stops where the mold left the column
        acts += [("before:settle", "variable mz0 equal $(v_mdz)"),
                 ("before:settle", "variable mdz equal v_mz0")]
    cmds = (f"region mold cylinder z 0 0 {p['R_mold']:.9g} 0 {3 * p['H_i']:.9g} side in open 1 "
            "open 2 move NULL NULL v_mdz units box",
            f"fix mold all wall/gran/region granular {m} region mold")
    # All-on: the lifted mold stays a wall above the column while it settles (no contact,
    # but its cost is paid every step), as a generator that never removes a fix would.
    phases = set(lift_phases(p)) | ({"settle"} if everything else set())
    return Block("mold_lift", parts=("staged",) if p["lift_stage"] > 0 else (),
                 setup=("variable mdz equal 0.0",), series=(("z_mold", "v_mdz"),),
                 spans=(Span(("mold",), cmds, frozenset(phases)),), actions=tuple(acts))


def lift_holds(p: dict) -> Block:
    """A staged lift's holds end once, after at least t_hold_min, the mean grain KE is
    below ke_hold (or ke_rest): the mold waits while grains move, and goes on as soon as
    none do."""
    ke = p["ke_hold"] or p["ke_rest"]
    holds = [n for n in lift_phases(p) if n.startswith("hold")]
    return Block("lift_holds", setup=(
        "variable th equal 0.0",
        f"variable still equal (time-v_th>={p['t_hold_min']:.9g})*(v_kepg<{ke:.6g})"),
        actions=tuple((f"before:{n}", "variable th equal $(time)") for n in holds))


def lift_time(p: dict) -> float:
    """Time for the mold rim to clear the column top (H_i + d) at lift_speed."""
    return (p["H_i"] + p["d"]) / p["lift_speed"] if p["lift_speed"] > 0 else 0.0


def lift_stages(p: dict) -> int:
    """Steps of lift_stage d a staged lift takes for its rim to clear H_i + d."""
    return math.ceil((p["H_i"] + p["d"]) / (p["lift_stage"] * p["d"]) - 1e-9)


def lift_phases(p: dict) -> tuple[str, ...]:
    """The lift's phases: ``lift`` (continuous), or ``lift0, hold0, ..., lift<n-1>``
    (staged: the last step clears the column, and the settle is its hold); none when the
    mold is removed at once (lift_speed = 0)."""
    if p["lift_speed"] <= 0:
        return ()
    if p["lift_stage"] <= 0:
        return ("lift",)
    return tuple(f"{w}{k}" for k in range(lift_stages(p)) for w in ("lift", "hold"))[:-1]


def lift_phase_list(p: dict, check: int) -> list:
    """The lift's Phases: a staged lift's steps take lift_stage d / lift_speed each; its
    holds last until the grains are still (checked every ``check`` steps), at most
    t_hold_max."""
    if p["lift_stage"] <= 0:
        return [Phase(n, lift_time(p)) for n in lift_phases(p)]
    step = p["lift_stage"] * p["d"] / p["lift_speed"]
    return [Phase(n, step) if n.startswith("lift") else
            Phase(n, p["t_hold_max"], "still", check=check) for n in lift_phases(p)]


PLATE_GAP = 0.02  # [d] the plate starts this far above the column top


def plate(sc, every: int, bond_strain: bool) -> Block:
    """The compression plate, held during phase ``compress``: it starts PLATE_GAP d above
    the highest grain or loop bead and moves down at plate_speed; strain is measured from
    the column's height H_c (its top grain, read when the phase begins), so it is negative
    until the plate reaches the grains. It has the grains' contact model with grains and
    beads alike. Each
    ``every`` steps plate.txt gets the plate height, the force the grains push it with
    (the sum of the per-atom contact forces, ``contacts``), the floor's force, the largest
    bond strain and the grains on the footprint (ten times per output interval). The phase
    stops (``cstop``, checked every HEALTH_EVERY steps) at strain_max, at stress_max, or
    once a bond reaches params.COMPRESSION_BOND_STRAIN."""
    from ..params import COMPRESSION_BOND_STRAIN

    p = sc.params
    m = wall_model(sc)
    area = math.pi * p["R_mold"] ** 2
    strain = "v_strain" if bond_strain else "0"
    cols = ("time", "z_plate", "F_plate", "F_floor", "bond_strain", "n_footprint", "H_c")
    vals = ("time", "v_zplate", "v_Fplate", "v_Ffloor", strain, "v_nfp", "v_Hc")
    line = " ".join(f"$({v}:%.10g)" for v in vals)
    cmds = (
        "variable tc0 equal $(time)",
        # the strain's reference: the standing column's height (its top grain), as H_f
        "variable Hc equal $(v_Htop)",
        # the plate starts above whatever is highest, a grain or a loop lying on the grains
        f"variable Hbead equal bound(beads,zmax)+{p['h'] / 2:.9g}",
        f"variable zp0 equal $(ternary(v_Htop>v_Hbead,v_Htop,v_Hbead)+{PLATE_GAP * p['d']:.9g})",
        f"variable pdz equal -{p['plate_speed']:.9g}*(time-v_tc0)",
        "variable zplate equal v_zp0+v_pdz",
        # the region starts where the plate does and moves by pdz from there
        "region plate plane 0 0 ${zp0} 0 0 -1 move NULL NULL v_pdz units box",
        f"fix plate all wall/gran/region granular {m} region plate contacts",
        # contact flag x force: atoms off the wall count zero whatever their array holds
        "variable pfz atom f_plate[1]*f_plate[4]",
        "variable ffz atom f_floor[1]*f_floor[4]",
        "compute platef all reduce sum v_pfz",
        "compute floorf all reduce sum v_ffz",
        "variable Fplate equal -c_platef",
        "variable Ffloor equal c_floorf",
        "variable pstrain equal (v_Hc-v_zplate)/v_Hc",
        f"variable pstress equal v_Fplate/{area:.9g}",
        f"variable cstop equal (v_pstrain>={p['strain_max']:.9g})+(v_pstress>="
        f"{p['stress_max']:.9g})+({strain}>={COMPRESSION_BOND_STRAIN:.9g})",
        # ten rows per output interval, and the stop checked as often as the health: the
        # stress may climb steeply, and stress_max bounds the strings' strain
        f'fix plateout all print {max(1, every // 10)} "{line}" file plate.txt screen no '
        f'title "{" ".join(cols)}"',
        f"fix cstop all halt {HEALTH_EVERY} v_cstop > 0.5 error continue")
    return Block("plate", spans=(Span(("plate", "plateout", "cstop"), cmds,
                                      frozenset({"compress"})),))


def compress_time(p: dict) -> float:
    """Longest the plate may need: the gap, a loop lying up to 0.1 H_i above the grains,
    then strain_max of the fill height H_i (the standing column is no taller); the phase
    normally ends at strain_max (cstop)."""
    return (PLATE_GAP * p["d"] + (p["strain_max"] + 0.1) * p["H_i"]) / p["plate_speed"]
