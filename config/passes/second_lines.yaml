# A pass of the paper study (config/paper.yaml): the other three of its six mu lines in
# the authors' regime, as config/passes/first_lines.yaml. Merged over config/paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/second_lines.yaml

results_dir: results/paper/passes/second_lines   # output folder of this pass

grid:
  mu: [0.15, 0.35, 0.45]   # [1] the three lines between the first pass's

snapshots:
  mu: 0.35                 # [1] the final columns of its middle line

scenes:
  pedestal:
    mu: [0.35]             # [1] must lie in grid.mu (this pass runs no pedestal)
