# The paper study's mu lines merged from its passes (each a session's worth, run with its
# own config and committed as its heights.nc): heights.nc is their merge, then fitted,
# tabulated and drawn as the full study would be. Runs nothing; merged over
# config/paper.yaml:
#   snakemake --cores 1 --configfile config/paper.yaml config/paper_passes.yaml
# (the full study, config/paper.yaml alone, runs the same columns at once).

passes:
  main:
  - results/paper/passes/first_lines    # config/passes/first_lines.yaml: 0.05, 0.25, 0.55
  - results/paper/passes/second_lines   # config/passes/second_lines.yaml: 0.15, 0.35, 0.45

snapshots: null            # the snapshots are each pass's (they draw runs)
