# A pass of the paper study's beta_he sweep: the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the authors' B line at
# mu = 0.55 (glass, 1/beta_he = 1.4), whose 16 seeds (sweep_seeds_b1_mu0.55b, _c added 9-16)
# gave a transition interval of +-0.112 d with fit.n_boot 4000: seeds 20-22 (part 2 of 2 of seeds 17-22,
# the 1/sqrt(seeds) estimate, 21, and one of margin).
# Refined as in paper.yaml (the full study's run ids), in a results folder of its own;
# about 2 150 CPU-s, 18 min on 2 cores (an estimate from the line's cost per seed,
# benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b1_mu0.55e.yaml \
#     -- results/paper/passes/sweep_seeds_b1_mu0.55e/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b1_mu0.55e

scenes:
  beta_he_sweep:
    mu: [0.55]   # [1]
    B: [0.0838456]   # [J]
    seeds: [20, 21, 22]   # [1]
    more_seeds: []
