# Is the paper study's settle long enough? Its columns end the settle once the mean grain
# KE is below ke_rest (1e-6 J), which for its 70 kg/m3 grains is a mean speed of about
# 0.19 m/s (0.032 m/s for glass). These columns settle the full t_settle_max instead, on
# the same pours at the same spacings, to pair with the early-stopped runs. Merged over
# config/paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/paper_settle_check.yaml

results_dir: results/paper/settle_check   # output folder

grid:
  mu: [0.25, 0.55]         # [1] two lines of the first pass
  S_i: [1.5]               # [d] where their seeds stand or fall (first pass)
  more_seeds: []           # (paper.yaml's name other lines)

numerics:
  ke_rest: 1.0e-6          # [J] the loose-rest pass's criterion: its pours, so these columns
                           # pair with its runs (results/paper/loose_rest/heights.nc)
  settle_early_stop: false   # settle the full t_settle_max (1.5 s)

refine: null               # one spacing: nothing to refine
snapshots: null
scenes:
  pedestal:
    mu: [0.25, 0.55]       # [1] must lie in grid.mu (not run here)
