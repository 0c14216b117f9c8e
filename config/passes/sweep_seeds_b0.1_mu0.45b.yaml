# A pass of the paper study's beta_he sweep: the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the B = 0.1 x the authors'
# line at mu = 0.45 (glass, 1/beta_he = 0.14) after sweep_seeds_b0.1b had left it at
# +-0.201 d with 13 seeds: seeds 24-33 (part 3 of 4 of seeds 14-35). Refined as in
# paper.yaml (the full study's run ids), in a results folder of its own; about 5 301
# CPU-s, 44 min on 2 cores (an estimate from the line's cost per seed,
# benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b0.1_mu0.45b.yaml \
#     -- results/paper/passes/sweep_seeds_b0.1_mu0.45b/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b0.1_mu0.45b

scenes:
  beta_he_sweep:
    mu: [0.45]   # [1]
    B: [0.00838456]   # [J]
    seeds: [24, 25, 26, 27, 28, 29, 30, 31, 32, 33]   # [1]
    more_seeds: []
