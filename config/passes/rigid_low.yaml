# A pass of the paper study's rigid rings (scenes.rigid_rings of config/paper.yaml): three
# of its six mu lines in the authors' regime, all three seeds, refined, in a results folder
# of its own, on the same pours as the strings' passes. Its target is its fit alone:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/rigid_low.yaml \
#     -- results/paper/passes/rigid_low/rigid_rings/critical_spacing.nc

results_dir: results/paper/passes/rigid_low

scenes:
  rigid_rings:
    mu: [0.05, 0.15, 0.25]   # [1]
