"""A GIF of one mold lift (the first run of its grid), from a trajectory dump."""

from . import Figure, Kind, block_schema, mu_list, numbers, overrides, seeds, spacings

CAPTION_LIFT_ANIMATION = """\
One mold lift, from the trimmed, filled mold to rest (a trajectory dump every
{{ snakemake.config["animation"]["numerics"]["dump_every"] }} s): mu =
{{ snakemake.config["animation"]["mu"] }}, B = {{ snakemake.config["animation"]["B"] }} J,
S_i = {{ snakemake.config["animation"]["S_i"] }} d; the black lines are the mold's wall
while its rim rises.
"""

SCHEMA = block_schema(
    "a GIF of one mold lift (the first run of this grid), from a trajectory dump",
    ["mu", "B", "S_i", "seeds"],
    {"mu": mu_list(), "B": numbers("loop bending coefficients [J]"), "S_i": spacings(),
     "seeds": seeds(), **overrides()})

KIND = Kind(
    name="animation", scene="column", collect="", prefix="animation/", block="top", order=80,
    outputs=(), schema=SCHEMA,
    figures={"lift_animation": Figure({}, CAPTION_LIFT_ANIMATION, records=True, trajectory=True,
                                       formats=("gif",))},
)
