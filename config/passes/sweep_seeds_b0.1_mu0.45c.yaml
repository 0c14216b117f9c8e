# A pass of the paper study's beta_he sweep: the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the B = 0.1 x the authors'
# line at mu = 0.45 (glass, 1/beta_he = 0.14) after sweep_seeds_b0.1b had left it at
# +-0.201 d with 13 seeds, and sweep_seeds_b0.1_mu0.45 at +-0.138 d with 18: seeds 34-35
# (part 4 of 4 of seeds 14-35). Refined as in paper.yaml (the full study's run ids), in a
# results folder of its own; about 1 167 CPU-s, 10 min on 2 cores (an estimate from the
# line's cost per seed, benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b0.1_mu0.45c.yaml \
#     -- results/paper/passes/sweep_seeds_b0.1_mu0.45c/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b0.1_mu0.45c

scenes:
  beta_he_sweep:
    mu: [0.45]   # [1]
    B: [0.00838456]   # [J]
    seeds: [34, 35]   # [1]
    more_seeds: []
