# A pass of the paper study's beta_he sweep: the seeds that scenes.beta_he_sweep.more_seeds
# of config/paper.yaml adds to the B = 10 x the authors' lines (glass, 1/beta_he = 14) at
# mu = 0.25 (to 4 seeds) and 0.35 (to 7), whose 3-seed transition intervals were wider
# than +-0.1 d. Refined as in paper.yaml (the full study's run ids), in a results folder
# of its own; about 3 300 CPU-s, 30 min on 2 cores (an estimate from the lines' cost per
# seed, benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b10_low.yaml \
#     -- results/paper/passes/sweep_seeds_b10_low/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b10_low

scenes:
  beta_he_sweep:
    mu: [0.25, 0.35]       # [1]
    B: [0.838456]          # [J]
    seeds: [4]             # [1]
    more_seeds:
    - {mu: [0.35], seeds: [5, 6, 7]}
