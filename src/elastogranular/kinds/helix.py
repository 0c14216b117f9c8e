"""A helix column (the paper's Fig. 5c, claim (i)): the column wound in one continuous
rod of pitch P (the scene's S_i) instead of loops, on the loops' pours, gathered and
read like the main study (its "S_c" is the critical pitch), so that it compares with the
strings' S_c line by line (the strings of the main study, at grid.B; the helix at its own
B); refined by the config's refine: with its block's refine: true."""

from . import (
    MORE_SEEDS_REF,
    Figure,
    Kind,
    block_schema,
    mu_list,
    numbers,
    overrides,
    refine_flag,
    seeds,
    spacings,
)

CAPTION_HELIX_VS_LOOPS = """\
The helix column's critical pitch against the loops' critical spacing (the paper's Fig.
5c: a helix column stands while its pitch is below S_c): S_c/d by escape (filled) and by
height at each line's gamma (open), 90 % profile intervals, bounds as arrows; bars:
each helix seed's bracket by escape (the pitch it stood at to the one it fell at). Helix:
mu = {{ snakemake.config["scenes"]["helix"]["mu"] }},
B = {{ snakemake.config["scenes"]["helix"]["B"] }} J,
pitches {{ snakemake.config["scenes"]["helix"]["S_i"] }} d, seeds
{{ snakemake.config["scenes"]["helix"]["seeds"] }}.
"""

SCHEMA = block_schema(
    "the column wound in one helix of pitch S_i (the paper's Fig. 5c): its critical pitch, "
    "read as the main study's S_c", ["mu", "B", "S_i", "seeds"],
    {"mu": mu_list("sliding friction coefficients [1] (each in grid.mu, whose strings it "
                   "is read against)"),
     "B": numbers("the helix's bending coefficients [J] (EI = B h; a printed helix is "
                  "stiffer than a string)", exclusive=True),
     "S_i": spacings("the helix's pitches [d] (the start grid when refine is on)"),
     "refine": refine_flag("(mu, B, seed)'s pitch"),
     "seeds": seeds(), "more_seeds": MORE_SEEDS_REF, **overrides()})

KIND = Kind(
    name="helix", scene="helix", collect="gather", prefix="helix/", order=60,
    outputs=("helix/heights.nc", "helix/critical_spacing.nc"),
    figures={"helix_vs_loops": Figure({"critical": "critical_spacing.nc",
                                       "helix": "helix/critical_spacing.nc"},
                                      CAPTION_HELIX_VS_LOOPS)},
    schema=SCHEMA, refined="opt_in", more_seeds=True, repose_from="pile",
)
