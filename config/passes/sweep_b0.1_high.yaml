# A pass of the paper study's beta_he sweep (scenes.beta_he_sweep of config/paper.yaml):
# glass grains at B = 0.1 x the authors',
# 1/beta_he = 0.14: the theory's friction branch at every mu.
# Three of its six mu lines, all three seeds, refined, in a results folder of its own; its
# target is the sweep's fit alone (the map needs every pass: config/paper_passes.yaml):
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_b0.1_high.yaml \
#     -- results/paper/passes/sweep_b0.1_high/beta_he_sweep/critical_spacing.nc

results_dir: results/paper/passes/sweep_b0.1_high

scenes:
  beta_he_sweep:
    mu: [0.35, 0.45, 0.55]   # [1]
    B: [0.00838456]   # [J]
    more_seeds: []   # the full study's are in config/passes/sweep_seeds_*.yaml
