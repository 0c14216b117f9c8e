# A pass of the paper study (config/paper.yaml): the seeds that grid.more_seeds adds to
# the mu = 0.15 and 0.45 lines of the authors' regime (4-6 and 4-7: their 3-seed intervals
# were +-0.141 and +-0.147 d), refined as in paper.yaml (the full study's run ids), in a
# results folder of its own; about 5 200 CPU-s, 45 min on 2 cores (an estimate from the two
# lines' cost per seed, benchmarks/paper_passes.py). Merged over paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/seeds_light.yaml
# config/paper_passes.yaml merges it with the line passes (the lines then have 6 and 7 seeds).

results_dir: results/paper/passes/seeds_light

grid:
  mu: [0.15, 0.45]         # [1]
  seeds: [4, 5, 6]         # [1] both lines'
  more_seeds:
  - {mu: [0.45], seeds: [7]}

snapshots:
  mu: 0.45                 # [1] the final columns of a new seed
  seed: 4

scenes:
  pedestal:
    mu: [0.45]             # [1] must lie in grid.mu (this pass runs no pedestal)
