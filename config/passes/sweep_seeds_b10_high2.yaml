# A pass of the paper study's beta_he sweep: the second half of the seeds that
# scenes.beta_he_sweep.more_seeds of config/paper.yaml adds to the B = 10 x the authors'
# line at mu = 0.45 (glass, 1/beta_he = 14), to 16 seeds: seeds 10-16 (4-9 are
# sweep_seeds_b10_high.yaml, which left it at +-0.133 d). Refined as in paper.yaml (the
# full study's run ids), in a results folder of its own; about 3 600 CPU-s, 35 min on 2
# cores (an estimate from the line's cost per seed, benchmarks/paper_passes.py). Its
# target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b10_high2.yaml \
#     -- results/paper/passes/sweep_seeds_b10_high2/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b10_high2

scenes:
  beta_he_sweep:
    mu: [0.45]             # [1]
    B: [0.838456]          # [J]
    seeds: [10, 11, 12, 13, 14, 15, 16]   # [1]
    more_seeds: []
