"""The registry of study kinds: each study's scene, how its records become a dataset,
the files it writes, its figures and its runs' folder; which config block switches each
on; and each figure's input files. The planner (study), the rules, the CLI and the report
read it from here.
"""

from __future__ import annotations

from dataclasses import dataclass, field

GEOMETRY_KEYS = ("H_i", "R_mold", "d", "h")


@dataclass(frozen=True)
class Study:
    scene: str  # the scene its runs simulate
    collect: str  # how its records become a dataset: gather (+ fit), repose, ring, ...
    outputs: tuple[str, ...]  # files it writes under the results folder
    figures: tuple[str, ...] = ()  # figure modules (src/elastogranular/figures/)
    prefix: str = field(default="")  # its runs' folder below the results folder


# Every study: its scene, its outputs and its figures. "main" is the config's grid:.
STUDIES: dict[str, Study] = {
    "main": Study("column", "gather", ("heights.nc", "critical_spacing.nc",
                                       "critical_spacing_table.md"),
                  ("heights_vs_spacings", "critical_vs_alpha", "sim_vs_theory",
                   "column_snapshots")),
    "rigid_rings": Study("rigid_rings", "gather", ("rigid_rings/heights.nc",
                                                    "rigid_rings/critical_spacing.nc"),
                         ("rigid_vs_strings",), "rigid_rings/"),
    "pedestal": Study("pedestal", "pedestal", ("pedestal.nc",), ("pedestal_spacings",),
                      "pedestal/"),
    "pile": Study("pile", "repose", ("repose.nc",), ("repose_angle",), "pile/"),
    "ring_compression": Study("ring_compression", "ring", ("ring_compression.nc",),
                              ("ring_compression",), "ring_compression/"),
    "loop_bending": Study("column", "loop_bending", ("loop_bending.nc",), ("loop_bending",),
                          "loop_bending/"),
    "animation": Study("column", "", (), ("lift_animation",), "animation/"),
    "accuracy_cost": Study("column", "accuracy", ("accuracy_cost.nc", "accuracy_cost_table.md"),
                           ("accuracy_cost",), "accuracy_cost/"),
    # Standing columns under a plate (strings; rigid rings at rigid_S_i, on the same pours)
    "compression": Study("compression", "compression", ("compression.nc",
                                                         "compression_table.md"),
                         ("compression_curves", "compression_peak"), "compression/"),
    # The main study's columns at other (B, rho_g): its own grid, refined like the main
    # one; with the main study it maps S_c over (alpha, beta_he) (the s_c_map figures).
    "beta_he_sweep": Study("column", "gather", ("beta_he_sweep/heights.nc",
                                                "beta_he_sweep/critical_spacing.nc",
                                                "s_c_map_table.md"),
                           ("s_c_map", "s_c_map_theory"), "beta_he_sweep/"),
}


SIDE_BLOCKS = ("rigid_rings", "pedestal", "pile", "ring_compression", "beta_he_sweep",
               "compression")


# Side studies whose spacings can be refined by the config's refine: block, like the main
# one: the sweep always, the rigid rings with their block's refine: true.
REFINED_SIDE = ("beta_he_sweep", "rigid_rings")


OPT_IN_REFINED = ("rigid_rings",)


TOP_BLOCKS = ("loop_bending", "animation", "accuracy_cost")  # top-level blocks


# Figure -> input files (keyword of the figure module's render -> file below results/).
# column_snapshots and lift_animation take run records instead (figure_records).
FIGURE_INPUTS: dict[str, dict[str, str]] = {
    "heights_vs_spacings": {"heights": "heights.nc", "critical": "critical_spacing.nc"},
    "critical_vs_alpha": {"heights": "heights.nc", "critical": "critical_spacing.nc"},
    "sim_vs_theory": {"heights": "heights.nc", "critical": "critical_spacing.nc"},
    "ring_compression": {"data": "ring_compression.nc"},
    "repose_angle": {"data": "repose.nc"},
    "loop_bending": {"data": "loop_bending.nc"},
    "pedestal_spacings": {"data": "pedestal.nc", "critical": "critical_spacing.nc"},
    "accuracy_cost": {"data": "accuracy_cost.nc"},
    "rigid_vs_strings": {"critical": "critical_spacing.nc",
                         "rigid": "rigid_rings/critical_spacing.nc"},
    "s_c_map": {"critical": "critical_spacing.nc", "sweep": "beta_he_sweep/critical_spacing.nc"},
    "s_c_map_theory": {"critical": "critical_spacing.nc",
                       "sweep": "beta_he_sweep/critical_spacing.nc"},
    "compression_curves": {"data": "compression.nc", "critical": "critical_spacing.nc"},
    "compression_peak": {"data": "compression.nc", "critical": "critical_spacing.nc"},
}


FIGURE_FORMATS = {"lift_animation": ("gif",)}  # others: png and pdf


def figure_files(name: str) -> list[str]:
    return [f"figures/{name}.{e}" for e in FIGURE_FORMATS.get(name, ("png", "pdf"))]


def study_blocks(cfg: dict) -> dict[str, dict]:
    """Study name -> its config block, for every study the config switches on."""
    out = {"main": {"grid": cfg["grid"]}}
    for name in SIDE_BLOCKS:
        if (cfg.get("scenes") or {}).get(name):
            out[name] = cfg["scenes"][name]
    for name in TOP_BLOCKS:
        if cfg.get(name):
            out[name] = cfg[name]
    return out


# Blocks whose lines can take seeds of their own (more_seeds): the refined, gathered ones.
MORE_SEEDS = ("main", "beta_he_sweep", "rigid_rings", "pile")
