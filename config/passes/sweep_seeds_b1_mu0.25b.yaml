# A pass of the paper study's beta_he sweep: the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the authors' B line at
# mu = 0.25 (glass, 1/beta_he = 1.4), whose 5 seeds (sweep_seeds_b1_mu0.25 added 4-5)
# gave a transition interval of +-0.125 d with fit.n_boot 4000: seeds 6-9 (the
# 1/sqrt(seeds) estimate, 8, and one seed of margin).
# Refined as in paper.yaml (the full study's run ids), in a results folder of its own;
# about 3 250 CPU-s, 27 min on 2 cores (an estimate from the line's cost per seed,
# benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b1_mu0.25b.yaml \
#     -- results/paper/passes/sweep_seeds_b1_mu0.25b/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b1_mu0.25b

scenes:
  beta_he_sweep:
    mu: [0.25]   # [1]
    B: [0.0838456]   # [J]
    seeds: [6, 7, 8, 9]   # [1]
    more_seeds: []
