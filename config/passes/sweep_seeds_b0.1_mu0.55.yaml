# A pass of the paper study's beta_he sweep: the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the B = 0.1 x the authors'
# lines (glass, 1/beta_he = 0.14) after sweep_seeds_b0.1 had left them wider than +-0.1 d:
# seeds 8-15 at mu = 0.55. Refined as in paper.yaml (the full study's run ids), in a
# results folder of its own; about 4 200 CPU-s, 40 min on 2 cores (an estimate from the
# lines' cost per seed, benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b0.1_mu0.55.yaml \
#     -- results/paper/passes/sweep_seeds_b0.1_mu0.55/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b0.1_mu0.55

scenes:
  beta_he_sweep:
    mu: [0.55]   # [1]
    B: [0.00838456]   # [J]
    seeds: [8, 9, 10, 11, 12, 13, 14, 15]   # [1]
    more_seeds: []
