# Does the lift make the paper study's mu = 0.05 columns fall? Its 0.5 d columns (every
# seed, the same pours) with the mold removed at once, as the authors' input did, instead
# of lifted at 0.2 m/s. Merged over config/paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/paper_instant_removal.yaml

results_dir: results/paper/instant_removal   # output folder

grid:
  mu: [0.05]               # [1] the line that falls far below the theory
  S_i: [0.5]               # [d] its smallest spacing
  more_seeds: []           # (paper.yaml's name other lines)

numerics:
  ke_rest: 1.0e-6          # [J] the loose-rest pass's criterion: its pours, so these columns
                           # pair with its runs (results/paper/loose_rest/heights.nc)
  settle_early_stop: false # settle the full t_settle_max (1.5 s): a column at rest when
                           # the mold vanishes is not at rest when it starts to fall

protocol:
  name: instant            # the mold removed at once (lift_speed 0)

refine: null               # one spacing: nothing to refine
snapshots: null
scenes:
  pedestal:
    mu: [0.05]             # [1] must lie in grid.mu (not run here)
