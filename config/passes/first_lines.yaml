# A pass of the paper study (config/paper.yaml): three of its six mu lines in the authors'
# regime, all three seeds, refined as in paper.yaml (the same run ids as the full study's),
# written to a results folder of its own. Merged over config/paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/passes/first_lines.yaml
# Its 57 columns took 2.68 core-hours of CPU here (the cpu_seconds of its heights.nc).
# config/paper_passes.yaml merges the passes (README, "The authors' regime in passes").

results_dir: results/paper/passes/first_lines   # output folder of this pass

grid:
  mu: [0.05, 0.25, 0.55]   # [1] the two ends of the authors' sweep and its middle
