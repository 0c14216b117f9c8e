# The paper study's first pass: three of its six mu lines in the authors' regime, all three
# seeds, refined as in config/paper.yaml (the runs are the full study's: the same ids, so
# the full study reuses them). Merged over config/paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/paper_first_lines.yaml
# Its 57 columns took 2.68 core-hours of CPU here (the cpu_seconds of
# results/paper/heights.nc; README, "First pass").

grid:
  mu: [0.05, 0.25, 0.55]   # [1] the two ends of the authors' sweep and its middle
