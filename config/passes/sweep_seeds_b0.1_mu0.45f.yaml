# A pass of the paper study's beta_he sweep: the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the B = 0.1 x the authors'
# line at mu = 0.45 (glass, 1/beta_he = 0.14), whose 33 seeds gave a transition interval
# of +-0.106 d with fit.n_boot 4000: seeds 36-39 (the 1/sqrt(seeds) estimate, 38, and one
# seed of margin; seeds 34-35 are sweep_seeds_b0.1_mu0.45c).
# Refined as in paper.yaml (the full study's run ids), in a results folder of its own;
# about 2 334 CPU-s, 20 min on 2 cores (an estimate from the line's cost per seed,
# benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b0.1_mu0.45f.yaml \
#     -- results/paper/passes/sweep_seeds_b0.1_mu0.45f/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b0.1_mu0.45f

scenes:
  beta_he_sweep:
    mu: [0.45]   # [1]
    B: [0.00838456]   # [J]
    seeds: [36, 37, 38, 39]   # [1]
    more_seeds: []
