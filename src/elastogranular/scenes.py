"""Which effects each scene simulates, and its protocol (phases). Pure functions.

A scene is its geometry (scene.py) plus the list of effects below; ``everything=True``
switches every effect of the grain scenes on at physically equivalent settings (zero
friction written as friction models with mu = 0, an angle style at B = 0, the floor
under a pedestal, no removal of fallen grains): the baseline a write-everything input
generator pays for (benchmarks/effects_cost.py).

Column protocol (phases ``pour``, ``relax``, ``lift``, ``settle``):
1. pour    grains fall from a loose lattice onto the floor inside the loops (a pour wall
           at R_mold - h keeps them there); loops are held in place (not integrated) so
           grains settle around them; stops early once the mean grain KE is below ke_rest.
2. trim    grains whose top lies above H_i are deleted (the experiment's levelled fill).
3. relax   loops are released and everything settles briefly inside the mold (R_mold):
           t_in_mold (a protocol key), else t_relax; with damp_grains / damp_loops a
           viscous drag acts from here on (effects/drag.py), with mold_as_grains the
           mold has the grains' friction.
4. lift    the mold (an open cylinder moving at lift_speed) rises until its rim clears
           the column top; lift_speed = 0 removes it at once (no lift phase). A staged
           lift (lift_stage > 0) rises in steps of lift_stage d (phases lift0, lift1,
           ...), each followed by a hold (hold0, ...) with the mold still for at least
           t_hold_min and then until the grains' mean KE is below ke_hold (or ke_rest;
           checked every 50 steps), at most t_hold_max: the mold waits while grains
           move and goes on as soon as none do. The protocol (protocols.py) sets these.
5. settle  the free column comes to rest (mean grain KE below ke_rest) or t_settle_max
           (all of it with settle_early_stop false).
With fate_stop, from the lift on the run ends once the column's fate is decided
(effects/settle.fate_stop).
With drop_height > 0 the settled, filled column is raised and falls onto the floor inside
the mold before the lift (the impact scene).

Shared pour (``shared_pour``, the default): steps 1-2 run once, without loops, as the
``pour`` scene (phases ``pour`` and ``trimmed``, a zero-step phase after the trim that
writes the packing at full precision, packing.dump); every column, rigid-ring and
pedestal run with that (mu, seed, geometry, grain numerics) then starts from it
(phases ``relax``, ``lift``, ``settle``): the loops are placed around the packing and
released with it. Without loops the pour wall at R_mold - h is all that holds the grains,
as the held loops' inner surface is in the inline pour.

Compression (``compression``, ``compression_rigid``, ``compression_helix``): the column's
phases (the helix's: no uncoiling), then
``compress``: once the free column rests, a rigid plate PLATE_GAP d above its top comes down
at plate_speed until strain_max, stress_max or the bond-strain bound (walls.plate); the
floor keeps its contact forces so that force balance can be checked. settled.dump holds
the standing column, final.dump the compressed one.

Helix (``helix``): the column's phases with one continuous rod wound around the grains
(scene.build_helix) instead of loops; with uncoil_turns > 0, after the settle, phases
``release0``, ``release1``, ...: before each, the helix's top remaining turn is released
(effects/loops.release_turns), and the column settles until at rest (at most t_turn_max).
settled.dump holds the column before the first release, final.dump after the last.

Ring compression (Appendix B): one loop, no grains, no gravity, no walls; point loads
raised level by level (phases ``load0``, ``load1``, ...) under viscous damping.
"""

from __future__ import annotations

import math

import numpy as np

from . import effects as fx
from .effects import Phase, contact, drag, grains, gravity, loads, loops, removal, settle, walls
from .params import COMPRESSION_SCENES
from .scene import Scene, helix_turns


def output_steps(p: dict, dt: float) -> int:
    return fx.steps(p["output_every"], dt)


def _ke_bound(sc: Scene) -> float:
    """Mean grain KE cannot exceed the largest potential energy a grain starts with (with
    gravity the only source, plus the mold's slow push)."""
    p = sc.params
    z_top = float(sc.grains[:, 2].max()) + p["drop_height"] + p["d"]
    return sc.grain_mass * (p["g"] * z_top + p["lift_speed"] ** 2)


def _grain_blocks(sc: Scene, dt: float, everything: bool) -> list:
    p = sc.params
    kind = sc.kind
    lift = p["lift_speed"] > 0
    compressed = kind in COMPRESSION_SCENES
    post = ("relax", *walls.lift_phases(p), "settle") + (("compress",) if compressed
                                                          else ())  # loops move
    releases = helix_releases(sc)
    post += tuple(f"release{j}" for j in range(len(releases)))
    poured = "packing" in sc.extras  # starts from a shared pour: no pour, no trim
    b = []
    if p["g"] > 0 or everything:
        flexible = sc.has_loops and not sc.rigid_rings
        b.append(gravity.gravity(p["g"], p["bead_mass_scale"] if flexible else 1.0))
    if kind == "pour":
        return _pour_blocks(sc, b)
    b.append(contact.grain_contact(sc, beads=sc.has_loops, everything=everything))
    if kind == "pedestal":
        b.append(walls.pedestal(sc, everything))
        if everything:
            # the ground at the pedestal's foot: fallen grains pile up there and stay simulated
            b.append(walls.floor(sc, everything, z=-p["H_i"]))
        else:
            b.append(removal.fallen_grains(p["d"], output_steps(p, dt), p["seed"]))
            if sc.has_loops:
                b.append(walls.floor(sc, everything, z=-p["H_i"], group="beads"))
    else:
        b.append(walls.floor(sc, everything, contacts=compressed))
    if not poured:
        inner = p["R_mold"] - (p["h"] if sc.has_loops else 0.0)
        b.append(walls.pour_wall(sc, inner, everything=everything))
    b.append(walls.mold_static(sc, everything=everything))
    if lift:
        b.append(walls.mold_lift(sc, everything))
        if p["lift_stage"] > 0:
            b.append(walls.lift_holds(p))
    b.append(grains.grains(sc, _ke_bound(sc)))
    if (p["ke_rest"] > 0 or everything) and not poured:
        b.append(settle.pour_stop(p["ke_rest"]))
    if (p["ke_rest"] > 0 and p["settle_early_stop"]) or everything:
        b.append(settle.settle_stop(p["ke_rest"]))
    if not poured:
        b.append(grains.trim(p["H_i"], p["d"]))
    if p["drop_height"] > 0:
        b.append(grains.drop(p["drop_height"], walls.lift_phases(p)[0] if lift else "settle"))
    if p["damp_grains"] > 0 or (p["damp_loops"] > 0 and sc.has_loops):
        b.append(drag.drag(sc, post))
    if sc.rigid_rings:
        b.append(loops.rigid_rings(post))
    elif sc.has_loops:
        b.append(loops.stretching(sc.loops))
        if sc.loops.angle_b > 0 or everything:
            b.append(loops.bending(sc.loops))
        if sc.loops.dihedral_k > 0:
            b.append(loops.torsion(sc.loops))
        b.append(loops.bead_motion(post))
    if kind in ("pedestal", "helix"):
        b.append(loops.tracking(output_steps(p, dt)))
    if releases:
        b.append(loops.release_turns(releases, p["ke_rest"]))
    if p["fate_stop"] and kind in ("column", "rigid_rings"):
        # before the snapshots: its label must come before the final dump it jumps to
        b.append(settle.fate_stop((*walls.lift_phases(p), "settle"), p["d"],
                                  p["fate_height"], p["fate_kept"], lift))
    if compressed:
        b += [walls.plate(sc, output_steps(p, dt), bond_strain=not sc.rigid_rings),
              grains.snapshot("settle", "settled.dump"),
              grains.snapshots("relax", "compress", mol=sc.has_loops)]
    elif releases:
        b += [grains.snapshot("settle", "settled.dump"),
              grains.snapshots("relax", f"release{len(releases) - 1}")]
    else:
        b.append(grains.snapshots("relax", "settle", mol=sc.has_loops))
    if p["dump_every"] > 0:
        b.append(grains.trajectory(fx.steps(p["dump_every"], dt), mol=sc.has_loops))
    return b


def _pour_blocks(sc: Scene, b: list) -> list:
    """The shared pour: grains fall inside the pour wall at R_mold - h onto the floor,
    come to rest (or t_pour_max), are trimmed to H_i; the packing is written exactly."""
    p = sc.params
    b += [contact.grain_contact(sc, beads=False), walls.floor(sc),
          walls.pour_wall(sc, p["R_mold"] - p["h"]), grains.grains(sc, _ke_bound(sc))]
    if p["ke_rest"] > 0:
        b.append(settle.pour_stop(p["ke_rest"]))
    return b + [grains.trim(p["H_i"], p["d"], before="trimmed"), grains.packing("trimmed")]


def _grain_phases(sc: Scene) -> list[Phase]:
    p = sc.params
    stop = p["ke_rest"] > 0
    rest = stop and p["settle_early_stop"]
    pour = Phase("pour", p["t_pour_max"], "poured" if stop else None)
    if sc.kind == "pour":
        return [pour, Phase("trimmed", 0.0)]
    ph = [] if "packing" in sc.extras else [pour]
    ph.append(Phase("relax", p["t_in_mold"] or p["t_relax"]))
    ph += walls.lift_phase_list(p, fx.HEALTH_EVERY)
    ph.append(Phase("settle", p["t_settle_max"], "rested" if rest else None))
    if sc.kind in COMPRESSION_SCENES:
        ph.append(Phase("compress", walls.compress_time(p)))  # the plate's cstop ends it
    ph += [Phase(f"release{j}", p["t_turn_max"], "released" if stop else None)
           for j in range(len(helix_releases(sc)))]
    return ph


def helix_releases(sc: Scene) -> list[int]:
    """The molecule ids of the helix turns an uncoiling releases, top first: uncoil_turns
    of them (at most every turn)."""
    if sc.kind != "helix" or sc.params["uncoil_turns"] <= 0:
        return []
    n = helix_turns(sc.loops)
    return [n - j for j in range(min(int(sc.params["uncoil_turns"]), n))]


def ring_loads(sc: Scene) -> np.ndarray:
    """Point-load levels F [N]: geometric from F l^2/EI = 1 up to ring_load_max."""
    p = sc.params
    EI = p["B"] * p["h"]
    length = 2 * math.pi * sc.loops.ring_radius
    f = np.geomspace(1.0, p["ring_load_max"], int(p["ring_load_levels"]))
    return f * EI / length**2


def ring_loaded_beads(sc: Scene) -> tuple[int, int]:
    """LAMMPS ids of the two opposite beads at phi = 0 (x = +R) and phi = pi (x = -R)."""
    n = len(sc.loops.positions)
    return 1, n // 2 + 1


def ring_settle_time(sc: Scene) -> tuple[float, float]:
    """(viscous drag coefficient [kg/s], time per load level [s]) for the ring.

    The drag damps the ring's lowest (ovalisation) mode critically,
    omega_2^2 = 36 EI / (5 m_l R^4); each level runs 40 / omega_2 (the slowest mode's
    amplitude decays by e^-40 at critical damping).
    """
    p, lp = sc.params, sc.loops
    m_line = lp.bead_mass / lp.r0
    om2 = math.sqrt(36 * p["B"] * p["h"] / (5 * m_line * lp.ring_radius**4))
    return 2 * om2 * lp.bead_mass, 40.0 / om2


def _ring(sc: Scene) -> tuple[list, list[Phase]]:
    F = ring_loads(sc)
    gamma, t_level = ring_settle_time(sc)
    i0, i1 = ring_loaded_beads(sc)
    b = [loops.stretching(sc.loops, pair_cutoff=False)]
    if sc.loops.angle_b > 0:
        b.append(loops.bending(sc.loops))
    b += [loops.bead_motion([f"load{k}" for k in range(len(F))]),
          loads.viscous(gamma), loads.pinch(i0, i1, F),
          grains.snapshots(None, f"load{len(F) - 1}")]
    return b, [Phase(f"load{k}", t_level) for k in range(len(F))]


def effects_and_phases(sc: Scene, dt: float, everything: bool = False):
    if sc.kind == "ring_compression":
        return _ring(sc)
    return _grain_blocks(sc, dt, everything), _grain_phases(sc)


def boundary(sc: Scene) -> str:
    # Fixed floor (grains never go below z = 0) unless grains fall off a pedestal.
    grounded = ("column", "rigid_rings", "pile", "pour", "helix", *COMPRESSION_SCENES)
    return "m m fm" if sc.kind in grounded else "m m m"
