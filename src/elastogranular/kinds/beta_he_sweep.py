"""The main study's columns at other loop stiffness B and grain density (its scene:),
refined like the main one; with it, S_c over (alpha, beta_he) (the s_c_map figures)."""

from . import (
               MORE_SEEDS_REF,
               Figure,
               Kind,
               block_schema,
               mu_list,
               numbers,
               overrides,
               seeds,
               spacings,
)

CAPTION_S_C_MAP = """\
Simulated critical spacing S_c/d against the repose angle α = arctan μ, in the form of the
paper's Fig. 2c: the main study and the β_he sweep, each (B, ρ_g) line coloured by B/ρ. The
black line is the friction branch 3 sin α, each coloured line that line's bending branch
(2 sin α + 1)/(1 + 2β_he). Diamonds: the transition estimate; open circles: Appendix A;
bars: 90 % seed-bootstrap intervals; arrows: bounds.
"""

CAPTION_S_C_MAP_THEORY = """\
Simulated critical spacing (transition estimate) against the theory's
max(3 sin α, (2 sin α + 1)/(1 + 2β_he)), over the main study and the β_he sweep, coloured
by 1/β_he; filled where the friction branch controls, open where bending does. The paper's
Fig. 4f shows experiments in this form; this figure shows simulations. Bars: 90 %
seed-bootstrap intervals; arrows: bounds.
"""

SCHEMA = block_schema(
    "the main study's columns at other loop stiffness B and grain density (its scene:), "
    "refined by refine: like the main study; with it, S_c over (alpha, beta_he)",
    ["mu", "B", "S_i", "seeds"],
    {"mu": mu_list(), "B": numbers("loop bending coefficients [J]", exclusive=True),
     "S_i": spacings("initial loop spacings [d] (the start grid when refine is on)"),
     "seeds": seeds(), "more_seeds": MORE_SEEDS_REF, **overrides("study")})

_MAP = {"critical": "critical_spacing.nc", "sweep": "beta_he_sweep/critical_spacing.nc"}

KIND = Kind(
    name="beta_he_sweep", scene="column", collect="gather", prefix="beta_he_sweep/", order=50,
    outputs=("beta_he_sweep/heights.nc", "beta_he_sweep/critical_spacing.nc",
             "s_c_map_table.md"),
    figures={"s_c_map": Figure(_MAP, CAPTION_S_C_MAP),
             "s_c_map_theory": Figure(_MAP, CAPTION_S_C_MAP_THEORY)},
    schema=SCHEMA, refined="always", more_seeds=True, repose_from="beta_he_pile",
)
