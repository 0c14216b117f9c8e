"""Rigid rings (the paper's Fig. 2c squares): the column with rings that do not bend, on
the strings' pours at the strings' spacings, so that rings and strings pair; refined like
the main study with its block's refine: true."""

from . import (
    MORE_SEEDS_REF,
    Figure,
    Kind,
    block_schema,
    mu_list,
    overrides,
    refine_flag,
    seeds,
    spacings,
)

CAPTION_RIGID_VS_STRINGS = """\
Critical spacing S_c/d (transition estimate, with its seed-bootstrap interval; bounds as
arrows) against alpha for flexible strings (main study) and rigid rings (the paper's
acrylic rings, Fig. 2c squares), with the theory dashed (rigid rings: the theory's
beta_he = 0). Rigid-ring grid: mu = {{ snakemake.config["scenes"]["rigid_rings"]["mu"] }},
S_i = {{ snakemake.config["scenes"]["rigid_rings"]["S_i"] }} d, seeds
{{ snakemake.config["scenes"]["rigid_rings"]["seeds"] }}.
"""

SCHEMA = block_schema(
    "the column with rigid rings: S_c sweep comparable to strings", ["mu", "S_i", "seeds"],
    {"mu": mu_list(), "S_i": spacings("initial ring spacings [d]"),
     "refine": refine_flag("(mu, seed)'s spacings from S_i"),
     "seeds": seeds(), "more_seeds": MORE_SEEDS_REF, **overrides()})

KIND = Kind(
    name="rigid_rings", scene="rigid_rings", collect="gather", prefix="rigid_rings/", order=10,
    outputs=("rigid_rings/heights.nc", "rigid_rings/critical_spacing.nc"),
    figures={"rigid_vs_strings": Figure({"critical": "critical_spacing.nc",
                                         "rigid": "rigid_rings/critical_spacing.nc"},
                                        CAPTION_RIGID_VS_STRINGS)},
    schema=SCHEMA, refined="opt_in", more_seeds=True, repose_from="pile",
)
