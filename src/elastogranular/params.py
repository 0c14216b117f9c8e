"""Run parameters: one table of every key, its default, allowed range and units.

This table is the single source of truth for a run's parameters. The workflow's
JSON schema for the ``scene`` and ``numerics`` config blocks is generated from it
(``elastogranular schema``), and every run is validated against it before LAMMPS
starts, so a bad value fails with the key and its allowed range named.

SI units throughout, except ``S_i`` which is given in units of the grain
diameter ``d`` (the paper quotes spacings as S/d). Physical parameters and the
protocol (how the mold is removed) define a run's identity; numerics define how
faithfully it is simulated (its preset).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any


class ParameterError(ValueError):
    """A parameter is unknown, of the wrong type or out of its allowed range."""


@dataclass(frozen=True)
class Param:
    default: Any
    lo: float | None
    hi: float | None
    units: str
    doc: str
    kind: type = float
    lo_open: bool = False  # True: the bound lo itself is not allowed


def _p(default, lo, hi, units, doc, kind=float, lo_open=False):
    return Param(default, lo, hi, units, doc, kind, lo_open)


# Physical parameters of the column scene (where each default comes from: SOURCE).
PHYSICS: dict[str, Param] = {
    "mu": _p(0.4, 0.0, 2.0, "1", "grain sliding friction coefficient mu_s (also grain-loop)"),
    "B": _p(0.166, 0.0, 100.0, "J", "loop bending coefficient of angle_style cosine at bead "
            "spacing r0 = h (paper's B; ring EI = B*h)"),
    "S_i": _p(1.0, 0.0, 100.0, "d", "initial loop spacing in units of grain diameter d "
              "(helix: its pitch, the rise of one turn)",
              lo_open=True),
    "seed": _p(1, 0, 2**31 - 1, "1", "random seed of the grain packing", kind=int),
    "d": _p(0.0115, 1e-4, 0.1, "m", "grain diameter"),
    "E_g": _p(1e9, 1e5, 1e12, "Pa", "grain Young's modulus"),
    "nu_g": _p(0.4, 0.0, 0.49, "1", "grain Poisson ratio"),
    "e_g": _p(0.35, 0.01, 0.99, "1", "coefficient of restitution (grain-grain, grain-floor)"),
    "rho_g": _p(2500.0, 10.0, 2e4, "kg m-3", "grain density"),
    "mu_r_ratio": _p(1.0, 0.0, 10.0, "1", "rolling friction mu_r / mu_s (paper: 1)"),
    "k_r_ratio": _p(0.1, 0.0, 10.0, "1", "rolling stiffness K_r / K_t (paper: 0.1)"),
    "gamma_r": _p(1.0, 0.0, 100.0, "1", "rolling damping coefficient (paper: 1)"),
    "R_mold": _p(0.04, 0.005, 1.0, "m", "inner radius of the cylindrical mold"),
    "H_i": _p(0.16, 0.01, 5.0, "m", "target fill height of the column"),
    "mu_mold": _p(0.0, 0.0, 2.0, "1", "friction of grains and loops on the mold wall"),
    "h": _p(0.0015, 1e-5, 0.05, "m", "loop thickness (bead diameter)"),
    "E_l": _p(1e9, 1e5, 1e12, "Pa", "loop Young's modulus (sets bond stiffness Y = E_l*pi*h/8)"),
    "nu_l": _p(0.4, 0.0, 0.49, "1", "loop Poisson ratio (bead contacts)"),
    "rho_l": _p(1150.0, 10.0, 2e4, "kg m-3", "loop material density (string: nylon twine)"),
    "g": _p(9.81, 0.0, 100.0, "m s-2", "gravitational acceleration"),
    "ring_load_max": _p(250.0, 1.0, 300.0, "1", "ring_compression: largest point load as "
                        "F l^2/EI (l = circumference; the loaded points meet near 320)"),
    "ring_load_levels": _p(14, 2, 200, "1", "ring_compression: load levels, geometric from "
                           "F l^2/EI = 1", kind=int),
    "drop_height": _p(0.0, 0.0, 1.0, "m", "the filled mold is lifted by this much and dropped "
                      "onto the floor before the lift (impact scene; 0 = none)"),
    "uncoil_turns": _p(0, 0, 1000, "1", "helix: once the free column rests, this many turns "
                       "of its helix are released one at a time from the top (each turn's "
                       "beads leave at once, as a turn peeled off; the column settles between "
                       "releases); 0 = none", kind=int),
}


# The protocol: how the mold leaves the column (the experiment, not its numerics). Part of
# a run's identity, set by the config's protocol: block (protocols.py), never by a preset.
PROTOCOL: dict[str, Param] = {
    "lift_speed": _p(0.2, 0.0, 10.0, "m s-1", "mold lift speed; 0 = instant removal"),
    "lift_froude": _p(0.0, 0.0, 100.0, "1", "lift speed in physical terms: lift_speed = "
                      "lift_froude * sqrt(g d); 0 = lift_speed as given"),
    "lift_stage": _p(0.0, 0.0, 10.0, "d", "staged lift: the mold rises in steps of this many "
                     "d at lift_speed, each followed by a hold with the mold still for at "
                     "least t_hold_min, then until the grains' mean kinetic energy is below "
                     "ke_hold (at most t_hold_max): quasi-static, paying only for the "
                     "settling each step needs; 0 = a continuous lift"),
    "t_hold_min": _p(0.0, 0.0, 10.0, "s", "staged lift: the shortest hold after a step (the "
                     "grains a step leaves unsupported need about sqrt(d/g) to start to move; "
                     "a hold that ends at once lets the next step come before they do)"),
    "t_hold_max": _p(0.5, 0.0, 10.0, "s", "staged lift: the longest hold after a step",
                     lo_open=True),
    "ke_hold": _p(0.0, 0.0, 1.0, "J", "staged lift: a hold ends once the mean grain kinetic "
                  "energy is below this; 0 = ke_rest (a looser bound lets the last grains of "
                  "a flow finish during the next step)"),
    "t_in_mold": _p(0.0, 0.0, 5.0, "s", "how long loops and grains settle together in the "
                    "static mold before it leaves (the relax phase); 0 = the numerics' "
                    "t_relax"),
    "mold_as_grains": _p(False, None, None, "", "the mold has the grains' contact model "
                         "(sliding mu_s and rolling mu_r) while it holds and leaves the column, "
                         "as the authors' input's mold; false = mu_mold (the pour wall keeps "
                         "mu_mold either way)", kind=bool),
    "damp_grains": _p(0.0, 0.0, 1e3, "s-1", "viscous drag on each grain, as a rate: force = "
                      "-damp_grains m_grain v (fix viscous), from the loops' release on; 0 = "
                      "none"),
    "damp_loops": _p(0.0, 0.0, 1e4, "s-1", "viscous drag on the loops, as a rate on their "
                     "true mass: each bead's force = -damp_loops m_bead,true v, from their "
                     "release on; 0 = none"),
}


# Numerics: how the physics above is simulated. Not part of a run's physical identity.
NUMERICS: dict[str, Param] = {
    "dt_safety": _p(0.5, 0.0, 1.0, "1", "timestep as a fraction of the smallest critical "
                    "(stability) step of the scene's elements (see timestep.py)", lo_open=True),
    "dt": _p(0.0, 0.0, 1e-2, "s", "explicit timestep; 0 = automatic"),
    "dt_override": _p(False, None, None, "", "allow an explicit dt above the automatic stable "
                      "bound (recorded)", kind=bool),
    "E_g_scale": _p(1.0, 1e-4, 1.0, "1", "grain softening: contact modulus = E_g * E_g_scale"),
    "bead_spacing": _p(1.75, 1.0, 4.0, "h", "loop bead spacing r0 in units of h (EI, EA and "
                       "linear density are kept when r0 > h; at r0 >= 2h a bead of another "
                       "loop fits through the gap between two beads, so loops pass through "
                       "each other)"),
    "max_overlap": _p(0.0, 0.0, 0.1, "d", "grain softening in physical terms: E_g_scale is "
                      "set so that the Hertz overlap under the weight of a stack of H_i/d "
                      "grains is this fraction of d (softening only, E_g_scale <= 1); 0 = "
                      "E_g_scale as given"),
    "bead_mass_scale": _p(15.0, 1.0, 1e4, "1", "loop bead inertia multiplier (a larger dt); "
                          "gravity on the beads is divided by it, so the loops keep their "
                          "true weight"),
    "bead_mass_ratio": _p(0.0, 0.0, 10.0, "1", "bead inertia in physical terms: "
                          "bead_mass_scale is set so that a bead's inertia is this fraction of "
                          "a grain's mass (never below the bead's true mass); 0 = "
                          "bead_mass_scale as given"),
    "bond_stiffness_scale": _p(0.1, 1e-4, 1.0, "1", "bond stiffness relative to Y = E_l*pi*h/8"),
    "torsion_stiffness_scale": _p(0.01, 0.0, 1.0, "1", "helix: its torsional stiffness "
                                  "relative to GJ = EI/(1 + nu_l) (the rod's torsion locks "
                                  "its bending plane; at full GJ its near-straight dihedrals "
                                  "need an 11x smaller step than the loops'; 0 = no torsion)"),
    "rolling_stiffness_scale": _p(0.1, 1e-4, 1.0, "1", "rolling spring K_r relative to "
                                  "k_r_ratio*K_t (its Coulomb cap mu_r F_n is kept; only the "
                                  "elastic rolling before the cap grows)"),
    "t_pour_max": _p(0.6, 0.01, 20.0, "s", "maximum time for the poured grains to settle"),
    "t_relax": _p(0.05, 0.0, 5.0, "s", "settling after trimming to H_i, loops released"),
    "t_settle_max": _p(1.5, 0.01, 60.0, "s", "maximum settling time after the mold is gone"),
    "ke_rest": _p(1e-6, 0.0, 1.0, "J", "mean kinetic energy per grain below which the column "
                  "is at rest (early stop); 0 = never stop early"),
    "settle_early_stop": _p(True, None, None, "", "end the settle phase once the column is at "
                            "rest (mean grain KE below ke_rest); false = settle for "
                            "t_settle_max (the pour's early stop follows ke_rest alone)",
                            kind=bool),
    "fate_stop": _p(False, None, None, "", "stop a column (column, rigid_rings) once its fate "
                    "is decided: the mold has left its top and the top is below fate_height "
                    "H_i with fewer than fate_kept of its grains on the footprint; its heights "
                    "are then upper bounds (collapsed by any gamma >= fate_height and keep >= "
                    "fate_kept), and Appendix A leaves it out", kind=bool),
    "fate_height": _p(0.75, 0.0, 1.0, "1", "fate_stop: the top's bound, as a fraction of H_i",
                      lo_open=True),
    "fate_kept": _p(0.75, 0.0, 1.0, "1", "fate_stop: the grains' bound, as a fraction of the "
                    "column's", lo_open=True),
    "fill_overfill": _p(1.3, 1.0, 3.0, "1", "grains poured / grains needed to reach H_i"),
    "shared_pour": _p(True, None, None, "", "pour the grains once per (mu, seed, geometry, grain "
                      "numerics) without loops and start every loop spacing and loop, lift or "
                      "settle variant from that packing (a paired design); false = pour around "
                      "the held loops in every run (column, rigid_rings, pedestal; a pile always "
                      "pours in its own run)", kind=bool),
    "output_every": _p(0.01, 1e-5, 1.0, "s", "time-series cadence (not part of identity)"),
    "dump_every": _p(0.0, 0.0, 1.0, "s", "trajectory dump cadence for animations (traj.dump; "
                     "0 = none; not part of identity)"),
    "t_turn_max": _p(1.0, 0.01, 60.0, "s", "helix uncoiling: the longest settle after a "
                     "turn's release (it ends once the grains rest, after at least 0.05 s)"),
    "plate_speed": _p(0.01, 0.0, 1.0, "m s-1", "compression: the plate's constant downward "
                      "speed (quasi-static when the inertial number stays below 1e-3: "
                      "8e-4 at the paper's column's own weight)", lo_open=True),
    "strain_max": _p(0.15, 0.0, 0.9, "1", "compression: the plate stops at this strain "
                     "(plate displacement / H_f)", lo_open=True),
    "stress_max": _p(2e5, 0.0, 1e8, "Pa", "compression: the plate stops once its stress "
                     "(force / pi R_mold^2) reaches this; with the strings' hoop tension "
                     "p R_mold S_i it bounds the bond strain (checked before the run)",
                     lo_open=True),
}

ALL: dict[str, Param] = {**PHYSICS, **PROTOCOL, **NUMERICS}
SCENES = ("column", "rigid_rings", "pedestal", "pile", "ring_compression", "pour", "compression",
          "compression_rigid", "helix", "compression_helix")
# The compression scenes: the column (strings), the rigid-ring column or the helix column,
# loaded by a plate.
COMPRESSION_SCENES = ("compression", "compression_rigid", "compression_helix")
# The scenes wound in one helix (scene.build_helix) rather than loops.
HELIX_SCENES = ("helix", "compression_helix")
# Largest bond strain a compression may reach (the run stops there: "bound reached"); half
# the loops' health bound, so the strings' stretching stays in its linear range.
COMPRESSION_BOND_STRAIN = 0.1
SWEEP_KEYS = ("mu", "B", "S_i", "seed")
# Scenes that can start from a shared pour (their grains fill the loops from inside).
POURED_SCENES = ("column", "rigid_rings", "pedestal", "helix", *COMPRESSION_SCENES)
# What a pour depends on: the grains, their walls (the pour wall sits at R_mold - h), the
# fill and the grain numerics. Loops, the lift and the settle do not touch it.
POUR_KEYS = ("mu", "seed", "d", "E_g", "nu_g", "e_g", "rho_g", "mu_r_ratio", "k_r_ratio",
             "gamma_r", "R_mold", "H_i", "mu_mold", "h", "g", "dt_safety", "dt",
             "dt_override", "E_g_scale", "max_overlap", "rolling_stiffness_scale",
             "t_pour_max", "ke_rest", "fill_overfill")


# Pour keys added after pours were first recorded, with the value that reproduces what a
# pour recorded without them did (the knob did not exist: it was off).
POUR_KEYS_ADDED = {"max_overlap": 0.0}


def pour_values(p: dict[str, Any]) -> dict[str, Any]:
    """The complete parameters of the pour behind run ``p``: its POUR_KEYS values, every
    other key at its default (so every run that shares a pour resolves it identically)."""
    return {**defaults(), **{k: p[k] for k in POUR_KEYS}, "shared_pour": True}


def for_scene(p: dict[str, Any], scene: str) -> dict[str, Any]:
    """Validated parameters ``p`` as ``scene`` runs them: a pour's reduced to its POUR_KEYS
    (pour_values), so every run that shares a pour resolves it identically."""
    return validate(pour_values(p), "pour") if scene == "pour" else p


def uses_shared_pour(p: dict[str, Any], scene: str) -> bool:
    return scene in POURED_SCENES and bool(p["shared_pour"])


def defaults() -> dict[str, Any]:
    return {k: p.default for k, p in ALL.items()}


def _range_text(name: str, p: Param) -> str:
    lo = "" if p.lo is None else f"{p.lo:g} {'<' if p.lo_open else '<='} "
    hi = "" if p.hi is None else f" <= {p.hi:g}"
    units = f" [{p.units}]" if p.units not in ("", "1") else ""
    return f"{lo}{name}{hi}{units}"


def validate(values: dict[str, Any], scene: str = "column") -> dict[str, Any]:
    """Return a complete, checked parameter dict (defaults filled in).

    Raises ParameterError naming the key and its allowed range. Cross-parameter
    constraints (S_i >= h, d < R_mold, ...) are checked too, as far as ``scene`` uses
    them (a pile has no loops; a compressed ring has no grains).
    """
    if scene not in SCENES:
        raise ParameterError(f"scene = {scene!r} is unknown; allowed: {list(SCENES)}")
    unknown = sorted(set(values) - set(ALL))
    if unknown:
        raise ParameterError(f"unknown parameter(s) {unknown}; allowed: {sorted(ALL)}")
    out = defaults()
    for name, raw in values.items():
        p = ALL[name]
        out[name] = _coerce(name, p, raw)
    _check_cross(out, scene)
    out = physical_knobs(out)
    if scene in COMPRESSION_SCENES:
        _check_plate_overlap(out)
    return out


PLATE_OVERLAP = 0.02  # [d] largest Hertz overlap a compression may load grains to


def plate_overlap(p: dict[str, Any]) -> float:
    """Hertz overlap / d of a grain on the plate carrying stress_max over its d^2 of plate,
    at the simulated (softened) modulus E_g E_g_scale."""
    d = p["d"]
    F = p["stress_max"] * d**2
    E_star = p["E_g"] * p["E_g_scale"] / (2 * (1 - p["nu_g"] ** 2))
    return (3 * F / (4 * E_star * math.sqrt(d / 4))) ** (2 / 3) / d


def _check_plate_overlap(p: dict[str, Any]) -> None:
    """Grains softened for their own weight (max_overlap, E_g_scale) are far too soft for
    a plate load that does not scale with their density."""
    ov = plate_overlap(p)
    if ov > PLATE_OVERLAP:
        raise ParameterError(
            f"E_g_scale = {p['E_g_scale']:.3g} (max_overlap = {p['max_overlap']:g}): at "
            f"stress_max = {p['stress_max']:.3g} Pa a grain under the plate overlaps "
            f"{ov:.3g} d, above the compression bound {PLATE_OVERLAP:g} d; allowed: "
            f"E_g_scale >= {p['E_g_scale'] * (ov / PLATE_OVERLAP) ** 1.5:.3g} (max_overlap: 0 "
            "for unsoftened grains), or a lower stress_max")


def column_weight_force(p: dict[str, Any]) -> float:
    """The weight of a stack of H_i/d grains [N]: the load max_overlap is defined under."""
    m = p["rho_g"] * math.pi / 6 * p["d"] ** 3
    return p["H_i"] / p["d"] * m * p["g"]


def physical_knobs(p: dict[str, Any]) -> dict[str, Any]:
    """Numerics given in physical terms (max_overlap, bead_mass_ratio, lift_froude; 0 =
    off) set the knobs they stand for, so that they carry across parameter regimes (light
    grains get the same overlap, the same bead-to-grain inertia, the same Froude lift)."""
    out = dict(p)
    d = p["d"]
    if p["max_overlap"] > 0:
        F = column_weight_force(p)
        # Hertz, identical spheres: F = 4/3 E* sqrt(d/4) delta^1.5, E* = E / (2 (1 - nu^2))
        E_star = 3 * F / (4 * math.sqrt(d / 4) * (p["max_overlap"] * d) ** 1.5)
        E = E_star * 2 * (1 - p["nu_g"] ** 2)
        out["E_g_scale"] = float(min(1.0, max(E / p["E_g"], ALL["E_g_scale"].lo)))
    if p["bead_mass_ratio"] > 0:
        m_grain = p["rho_g"] * math.pi / 6 * d**3
        m_bead = p["rho_l"] * math.pi * p["h"] ** 2 / 4 * p["bead_spacing"] * p["h"]
        out["bead_mass_scale"] = float(max(1.0, p["bead_mass_ratio"] * m_grain / m_bead))
    if p["lift_froude"] > 0:
        out["lift_speed"] = float(p["lift_froude"] * math.sqrt(p["g"] * d))
    return out


def _coerce(name: str, p: Param, raw: Any) -> Any:
    if p.kind is bool:
        if isinstance(raw, bool):
            return raw
        raise ParameterError(f"{name} must be true or false, got {raw!r}")
    try:
        if isinstance(raw, bool):
            raise TypeError
        val = p.kind(raw)
        if p.kind is int and float(raw) != val:
            raise ValueError
    except (TypeError, ValueError):
        raise ParameterError(
            f"{name} must be a {p.kind.__name__}, got {raw!r}; allowed: {_range_text(name, p)}"
        ) from None
    if isinstance(val, float) and not math.isfinite(val):
        raise ParameterError(f"{name} = {raw!r} is not finite; allowed: {_range_text(name, p)}")
    bad_lo = p.lo is not None and (val <= p.lo if p.lo_open else val < p.lo)
    bad_hi = p.hi is not None and val > p.hi
    if bad_lo or bad_hi:
        raise ParameterError(f"{name} = {val!r} is out of range; allowed: {_range_text(name, p)}")
    return val


def _check_cross(v: dict[str, Any], scene: str = "column") -> None:
    d, h, R = v["d"], v["h"], v["R_mold"]
    if scene == "ring_compression":
        if v["B"] <= 0:
            raise ParameterError("B = 0 leaves nothing to compress: ring_compression needs "
                                 "0 < B <= 100 [J]")
        if 2 * h >= R:
            raise ParameterError(f"h = {h:g} m is too thick for a ring of radius R_mold = "
                                 f"{R:g} m: allowed h < R_mold/2")
        return
    lifted = v["lift_speed"] > 0 or v["lift_froude"] > 0
    if v["lift_stage"] > 0 and (not lifted or v["ke_rest"] <= 0):
        raise ParameterError(
            f"lift_stage = {v['lift_stage']:g} d needs a lift and a rest criterion: allowed "
            f"lift_speed > 0 (got {v['lift_speed']:g}) and ke_rest > 0 (got {v['ke_rest']:g}), "
            "or lift_stage = 0")
    if scene == "pile":
        if d >= R:
            raise ParameterError(f"d = {d:g} m does not fit in the mold: allowed d < R_mold")
        if v["H_i"] < 2 * d:
            raise ParameterError(f"H_i = {v['H_i']:g} m is too short: allowed H_i >= 2 d")
        return
    if d >= R - h:
        raise ParameterError(
            f"d = {d:g} m does not fit inside the loops: allowed d < R_mold - h = {R - h:.4g} m"
        )
    if h >= d:
        raise ParameterError(f"h = {h:g} m must be thinner than the grains: allowed h < d = {d:g}")
    if scene == "pour":  # no loops yet: no spacing to check
        if v["H_i"] < 2 * d:
            raise ParameterError(f"H_i = {v['H_i']:g} m is too short: allowed H_i >= 2 d = "
                                 f"{2 * d:g} m")
        return
    if v["S_i"] * d < h:
        raise ParameterError(
            f"S_i = {v['S_i']:g} d = {v['S_i'] * d:.4g} m is below the loop thickness h = {h:g} m;"
            f" allowed: S_i >= h/d = {h / d:.4g}"
        )
    if scene in HELIX_SCENES and v["S_i"] * d >= v["H_i"] - h:
        raise ParameterError(
            f"S_i = {v['S_i']:g} d: the helix's pitch leaves less than one turn below H_i = "
            f"{v['H_i']:g} m; allowed: S_i < (H_i - h)/d = {(v['H_i'] - h) / d:.4g}")
    if scene in HELIX_SCENES and v["S_i"] * d < 2 * h:
        raise ParameterError(
            f"S_i = {v['S_i']:g} d: a helix pitch below 2 h lets its turns overlap; allowed: "
            f"S_i >= 2 h/d = {2 * h / d:.4g}")
    if v["S_i"] * d >= v["H_i"]:
        raise ParameterError(
            f"S_i = {v['S_i']:g} d leaves no loop below H_i = {v['H_i']:g} m; allowed: "
            f"S_i < H_i/d = {v['H_i'] / d:.4g}"
        )
    if v["H_i"] < 2 * d:
        raise ParameterError(f"H_i = {v['H_i']:g} m is too short: allowed H_i >= 2 d = {2 * d:g} m")
    if scene in ("compression", "compression_helix"):
        _check_hoop_strain(v)


def hoop_strain(v: dict[str, Any]) -> float:
    """The strings' bond strain at the plate stress stress_max if the grains pushed on a
    loop with the full axial stress: tension p R_mold S_i over the bonds' EA (an upper
    bound: the grains' lateral stress is a fraction of the axial one)."""
    tension = v["stress_max"] * v["R_mold"] * v["S_i"] * v["d"]
    return tension / (v["E_l"] * math.pi * v["h"] ** 2 / 4 * v["bond_stiffness_scale"])


def _check_hoop_strain(v: dict[str, Any]) -> None:
    """Compression loads the strings in tension: softened bonds would stretch past the bound
    long before a real string does, and the column would fail by a numerics knob."""
    eps = hoop_strain(v)
    if eps <= COMPRESSION_BOND_STRAIN:
        return
    need = v["bond_stiffness_scale"] * eps / COMPRESSION_BOND_STRAIN
    stress_ok = v["stress_max"] * COMPRESSION_BOND_STRAIN / eps
    allowed = (f"bond_stiffness_scale >= {need:.3g}, or " if need <= 1 else "")
    raise ParameterError(
        f"bond_stiffness_scale = {v['bond_stiffness_scale']:g}: at stress_max = "
        f"{v['stress_max']:.3g} Pa a loop at S_i = {v['S_i']:g} d carries up to p R_mold S_i "
        f"= {v['stress_max'] * v['R_mold'] * v['S_i'] * v['d']:.3g} N, a bond strain of "
        f"{eps:.3g}, above the compression bound {COMPRESSION_BOND_STRAIN:g}; allowed: "
        f"{allowed}stress_max <= {stress_ok:.3g} Pa")


def run_id(mu: float, B: float, S_i: float, seed: int) -> str:
    """A column's sweep values as a string (the readable part of study.run_id, which is
    the one place a run's identity becomes a string; accuracy-study lookup keys).

    Values are rounded to the precision the grid is specified in, so float reprs never
    leak into paths; the workflow looks parameters up by run folder, never parses it.
    """
    return f"{case_id(mu, B, S_i)}_s{int(seed)}"


def case_id(mu: float, B: float, S_i: float) -> str:
    """A column's physical case without its seed (the accuracy study's cases)."""
    return f"mu{mu:.3f}_B{B:.3e}_S{S_i:.3f}"


def json_schema_properties(table: dict[str, Param]) -> dict[str, Any]:
    """JSON-schema properties for a parameter table (used for the workflow schema).

    Defaults are stated in the descriptions, not as schema defaults: the validator would
    otherwise fill them into the config, where numerics defaults would mask the preset.
    """
    props: dict[str, Any] = {}
    for name, p in table.items():
        if p.kind is bool:
            props[name] = {"type": "boolean", "description": f"{p.doc} (default {p.default})"}
            continue
        s: dict[str, Any] = {
            "type": "integer" if p.kind is int else "number",
            "description": f"{p.doc} [{p.units}] (default {p.default:g})",
        }
        if p.lo is not None:
            s["exclusiveMinimum" if p.lo_open else "minimum"] = p.lo
        if p.hi is not None:
            s["maximum"] = p.hi
        props[name] = s
    return props
