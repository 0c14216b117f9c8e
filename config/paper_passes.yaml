# The paper study's mu lines merged from its passes (config/passes/line_mu*.yaml, each run
# in a session and committed as its heights.nc): heights.nc is their merge, then fitted,
# tabulated and drawn as the full study would be. Runs nothing; merged over
# config/paper.yaml:
#   snakemake --cores 1 --configfile config/paper.yaml config/paper_passes.yaml
# (the full study, config/paper.yaml alone, runs the same columns at once). A pass is
# listed once it has run.

passes:
  main:
  - results/paper/passes/line_mu0.05
  - results/paper/passes/line_mu0.15
  - results/paper/passes/line_mu0.25
  - results/paper/passes/line_mu0.35
  - results/paper/passes/line_mu0.45
  - results/paper/passes/line_mu0.55

snapshots: null            # the snapshots are each pass's (they draw runs)
