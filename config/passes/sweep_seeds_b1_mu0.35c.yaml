# A pass of the paper study's beta_he sweep: the seeds that scenes.beta_he_sweep.more_seeds
# of config/paper.yaml adds to the authors' B at mu = 0.35 (glass, 1/beta_he = 1.4) after
# sweep_seeds_b1_mu0.35b had brought it to 13 seeds and +-0.108 d: seeds 14-16.
# Refined as in paper.yaml (the full study's run ids), in a results folder of its own;
# about 2 600 CPU-s, 25 min on 2 cores (an estimate from the line's cost per seed,
# benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b1_mu0.35c.yaml \
#     -- results/paper/passes/sweep_seeds_b1_mu0.35c/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b1_mu0.35c

scenes:
  beta_he_sweep:
    mu: [0.35]             # [1]
    B: [0.0838456]         # [J]
    seeds: [14, 15, 16]    # [1]
    more_seeds: []
