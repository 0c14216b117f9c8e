# A pass of the paper study's beta_he sweep (scenes.beta_he_sweep of config/paper.yaml):
# glass grains at B = 10 x the authors',
# 1/beta_he = 14: the theory's bending branch at every mu.
# Three of its six mu lines, all three seeds, refined, in a results folder of its own; its
# target is the sweep's fit alone (the map needs every pass: config/paper_passes.yaml):
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/sweep_b10_low.yaml \
#     -- results/paper/passes/sweep_b10_low/beta_he_sweep/critical_spacing.nc

results_dir: results/paper/passes/sweep_b10_low

scenes:
  beta_he_sweep:
    mu: [0.05, 0.15, 0.25]   # [1]
    B: [0.838456]   # [J]
    more_seeds: []   # the full study's are in config/passes/sweep_seeds_*.yaml
