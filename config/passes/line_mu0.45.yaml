# A pass of the paper study (config/paper.yaml): its mu = 0.45 line in the authors'
# regime, all three seeds, refined as in paper.yaml (the same run ids as the full study's),
# in a results folder of its own; 20-60 min on 2 cores here. Merged over paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/line_mu0.45.yaml
# config/paper_passes.yaml merges the passes (docs/paper_study.md, "The authors' regime in passes").

results_dir: results/paper/passes/line_mu0.45

grid:
  mu: [0.45]               # [1]
  more_seeds: []           # seeds 1-3 (paper.yaml's more_seeds: passes/seeds_light.yaml)

snapshots:
  mu: 0.45                 # [1] the final columns of this line

scenes:
  pedestal:
    mu: [0.45]             # [1] must lie in grid.mu (this pass runs no pedestal)
