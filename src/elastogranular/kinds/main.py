"""The main study: the config's grid: of columns with loops, refined per (mu, B, seed),
gathered into heights.nc and read for S_c (fit.py, estimates.py), with the theory."""

from . import Figure, Kind

CAPTION_HEIGHTS_VS_SPACINGS = """\
Final over initial column height H_f/H_i against the number of loop spacings N_S = H_i/S_i,
one panel per B, every run a point (filled: collapsed, H_f < gamma H_i); the line is the
fit of the collapsed branch (Appendix A) extrapolated to H_f = gamma H_i
(gamma = {{ snakemake.config["fit"]["gamma"] }}), drawn only where its S_c lies inside the
sampled spacings; the star is the transition S_c (mean of the seeds' bracketed switches)
with its seed-bootstrap interval. Start grid: mu = {{ snakemake.config["grid"]["mu"] }},
B = {{ snakemake.config["grid"]["B"] }} J, S_i = {{ snakemake.config["grid"]["S_i"] }} d,
seeds {{ snakemake.config["grid"]["seeds"] }}, refined by bisection
({{ snakemake.config.get("refine") }}); preset {{ snakemake.config["preset"] }}.
"""

CAPTION_CRITICAL_VS_ALPHA = """\
Critical spacing S_c/d against the angle alpha = arctan(mu) (the paper's Fig. 2c): the
transition estimate (diamonds) and the Appendix-A fit (open circles), each with its
seed-bootstrap interval (level {{ snakemake.config["fit"].get("level", 0.9) }}); a bound is an
arrow from it. Lines: the reduced-order theory's friction branch 3 sin alpha and bending
branch (2 sin alpha + 1)/(1 + 2 beta_he), coloured by B/rho
(B = {{ snakemake.config["grid"]["B"] }} J). Preset {{ snakemake.config["preset"] }}, seeds
{{ snakemake.config["grid"]["seeds"] }}.
"""

CAPTION_SIM_VS_THEORY = """\
Simulated S_c/d against the theory's S_c/d. The paper's Fig. 4f plots experiments; this
plots these simulations: the transition estimate (diamonds) and Appendix A (circles) with
their intervals, bounds as arrows; filled markers where the friction branch controls, open
where bending does; the dashed line is y = x. Grid: mu = {{ snakemake.config["grid"]["mu"] }},
B = {{ snakemake.config["grid"]["B"] }} J.
"""

CAPTION_COLUMN_SNAPSHOTS = """\
Final columns across S_i, from standing to collapsed (the paper's Fig. 1a), rendered
headless from each run's final dump; grains sand-coloured, loop beads red. Runs of the
main study at mu = {{ snakemake.config["snapshots"]["mu"] }},
B = {{ snakemake.config["snapshots"]["B"] }} J,
seed {{ snakemake.config["snapshots"]["seed"] }};
renderer {{ snakemake.config["snapshots"]["renderer"] }}.
"""

_BOTH = {"heights": "heights.nc", "critical": "critical_spacing.nc"}

KIND = Kind(
    name="main", scene="column", collect="gather", block="grid", order=0,
    outputs=("heights.nc", "critical_spacing.nc", "critical_spacing_table.md"),
    figures={"heights_vs_spacings": Figure(_BOTH, CAPTION_HEIGHTS_VS_SPACINGS),
             "critical_vs_alpha": Figure(_BOTH, CAPTION_CRITICAL_VS_ALPHA),
             "sim_vs_theory": Figure(_BOTH, CAPTION_SIM_VS_THEORY),
             "column_snapshots": Figure({}, CAPTION_COLUMN_SNAPSHOTS, records=True)},
    titles={"heights.nc": "elastogranular column heights per (mu, B, S_i, seed)",
            "critical_spacing.nc": "elastogranular critical loop spacing S_c per (mu, B), "
                                   "read every way, with the reduced-order theory"},
    refined="always", more_seeds=True, repose_from="pile",
)
