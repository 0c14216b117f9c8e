# A pass of the paper study (config/paper.yaml): the seeds 8-21 that grid.more_seeds adds
# to the mu = 0.45 line of the authors' regime, whose 7 seeds (line_mu0.45, seeds_light)
# switch from 1.44 to 2.06 d and gave a transition interval of +-0.173 d; 21 seeds would
# narrow it to +-0.1 d if its half-width falls as 1/sqrt(seeds) (benchmarks/paper_passes.py;
# an estimate). Refined as in paper.yaml (the full study's run ids), in a results folder of
# its own; about 9 800 CPU-s, 1 h 25 min on 2 cores (the line's cost per seed). Merged over
# paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/seeds_light2.yaml
# config/paper_passes.yaml merges it with the line passes once it has run.

results_dir: results/paper/passes/seeds_light2

grid:
  mu: [0.45]               # [1]
  seeds: [8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]   # [1]
  more_seeds: []

snapshots:
  mu: 0.45                 # [1] the final columns of a new seed
  seed: 8

scenes:
  pedestal:
    mu: [0.45]             # [1] must lie in grid.mu (this pass runs no pedestal)
