# A pass of the paper study (config/paper.yaml): the seeds 4-5 that grid.more_seeds adds
# to the mu = 0.35 line of the authors' regime, whose 3 seeds (line_mu0.35) gave a
# transition interval of +-0.102 d at fit.n_boot 4000; 4 seeds would narrow it to +-0.1 d
# if its half-width falls as 1/sqrt(seeds) (benchmarks/paper_passes.py; an estimate), and
# the fifth is a margin. Refined as in paper.yaml (the full study's run ids), in a results
# folder of its own; about 1 620 CPU-s, 14 min on 2 cores (the line's cost per seed).
# Merged over paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/seeds_light3.yaml
# config/paper_passes.yaml merges it with the line passes once it has run.

results_dir: results/paper/passes/seeds_light3

grid:
  mu: [0.35]               # [1]
  seeds: [4, 5]            # [1]
  more_seeds: []

snapshots:
  mu: 0.35                 # [1] the final columns of a new seed
  seed: 4

scenes:
  pedestal:
    mu: [0.35]             # [1] must lie in grid.mu (this pass runs no pedestal)
