# A pass of the paper study's beta_he sweep: the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the B = 0.1 x the authors'
# lines (glass, 1/beta_he = 0.14) after sweep_seeds_b0.1 had left them wider than +-0.1 d:
# seeds 10-13 at mu = 0.45. Refined as in paper.yaml (the full study's run ids), in a
# results folder of its own; about 2 500 CPU-s, 25 min on 2 cores (an estimate from the
# lines' cost per seed, benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b0.1c.yaml \
#     -- results/paper/passes/sweep_seeds_b0.1c/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b0.1c

scenes:
  beta_he_sweep:
    mu: [0.45]   # [1]
    B: [0.00838456]   # [J]
    seeds: [10, 11, 12, 13]   # [1]
    more_seeds: []
