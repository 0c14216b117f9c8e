# A pass of the paper study's beta_he sweep: the seeds that scenes.beta_he_sweep.more_seeds
# of config/paper.yaml adds to three of the B = 0.1 x the authors' lines (glass,
# 1/beta_he = 0.14) whose 3-seed transition interval was wider than +-0.1 d: mu = 0.25 to
# 6 seeds, 0.45 to 4, 0.55 to 7 (mu = 0.35 to 10 is sweep_seeds_b0.1_mu0.35.yaml). Refined
# as in paper.yaml (the full study's run ids), in a results folder of its own; about
# 5 400 CPU-s, 45 min on 2 cores (an estimate from the lines' cost per seed,
# benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b0.1.yaml \
#     -- results/paper/passes/sweep_seeds_b0.1/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b0.1

scenes:
  beta_he_sweep:
    mu: [0.25, 0.45, 0.55] # [1]
    B: [0.00838456]        # [J]
    seeds: [4]             # [1]
    more_seeds:
    - {mu: [0.25, 0.55], seeds: [5, 6]}
    - {mu: [0.55], seeds: [7]}
