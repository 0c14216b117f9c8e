# A pass of the paper study's beta_he sweep: the seeds that scenes.beta_he_sweep.more_seeds
# of config/paper.yaml adds to the authors' B at mu = 0.35 (glass, 1/beta_he = 1.4) after
# sweep_seeds_b1_mu0.35 had brought it to 11 seeds and +-0.106 d: seeds 12 and 13.
# Refined as in paper.yaml (the full study's run ids), in a results folder of its own;
# about 1 900 CPU-s, 20 min on 2 cores (an estimate from the line's cost per seed,
# benchmarks/paper_passes.py). Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_seeds_b1_mu0.35b.yaml \
#     -- results/paper/passes/sweep_seeds_b1_mu0.35b/beta_he_sweep/critical_spacing.nc
# config/paper_passes.yaml merges it with the sweep's line passes once it has run.

results_dir: results/paper/passes/sweep_seeds_b1_mu0.35b

scenes:
  beta_he_sweep:
    mu: [0.35]             # [1]
    B: [0.0838456]         # [J]
    seeds: [12, 13]        # [1]
    more_seeds: []
