# A pass of the paper study's beta_he sweep: the first half of the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the B = 10 x the authors'
# line at mu = 0.55 (glass, 1/beta_he = 14), whose 3 seeds switched up to 0.625 d apart
# (+-0.228 d): seeds 4-10 (11-16 are sweep_seeds_b10_mu0.55b.yaml). Refined as in
# paper.yaml (the full study's run ids), in a results folder of its own; about 3 800
# CPU-s, 35 min on 2 cores (an estimate from the line's cost per seed,
# benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b10_mu0.55.yaml \
#     -- results/paper/passes/sweep_seeds_b10_mu0.55/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b10_mu0.55

scenes:
  beta_he_sweep:
    mu: [0.55]             # [1]
    B: [0.838456]          # [J]
    seeds: [4, 5, 6, 7, 8, 9, 10]   # [1]
    more_seeds: []
