# The paper study's mu lines and beta_he sweep merged from its passes (config/passes/*.yaml,
# each run in a session and committed as its heights.nc): heights.nc is their merge, then fitted,
# tabulated and drawn as the full study would be. Runs nothing; merged over
# config/paper.yaml:
#   snakemake --cores 1 --configfile config/paper.yaml config/paper_passes.yaml
#   snakemake --cores 1 beta_he_sweep --configfile config/paper.yaml config/paper_passes.yaml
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
  - results/paper/passes/seeds_light   # grid.more_seeds: mu = 0.15, 0.45 to 6 and 7 seeds
  - results/paper/passes/seeds_light2  # grid.more_seeds: mu = 0.45 to 21 seeds
  - results/paper/passes/seeds_light3  # grid.more_seeds: mu = 0.35 to 5 seeds
  beta_he_sweep:            # the map's glass lines (s_c_map_table.md, figures/s_c_map*)
  - results/paper/passes/sweep_b0.1_low
  - results/paper/passes/sweep_b0.1_high
  - results/paper/passes/sweep_b1_low
  - results/paper/passes/sweep_b1_high
  - results/paper/passes/sweep_b10_low
  - results/paper/passes/sweep_b10_high
  - results/paper/passes/sweep_seeds_b10_low   # more_seeds: B x 10, mu = 0.25 to 4, 0.35 to 7 seeds
  - results/paper/passes/sweep_seeds_b1        # more_seeds: B x 1, mu = 0.15 to 4, 0.35 to 10, 0.55 to 6
  - results/paper/passes/sweep_seeds_b1_mu0.35 # more_seeds: B x 1, mu = 0.35 to 11 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.15 # more_seeds: B x 1, mu = 0.15 to 6 seeds
  - results/paper/passes/sweep_seeds_b0.1      # more_seeds: B x 0.1, mu = 0.25 to 6, 0.45 to 4, 0.55 to 7 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.35b # more_seeds: B x 1, mu = 0.35 to 13 seeds
  - results/paper/passes/sweep_seeds_b0.1_mu0.35 # more_seeds: B x 0.1, mu = 0.35 to 10 seeds
  - results/paper/passes/sweep_seeds_b10_high  # more_seeds: B x 10, mu = 0.45 to 9 seeds
  - results/paper/passes/sweep_seeds_b0.1c     # more_seeds: B x 0.1, mu = 0.45 seeds 10-13
  - results/paper/passes/sweep_seeds_b1_mu0.35c # more_seeds: B x 1, mu = 0.35 to 16 seeds
  - results/paper/passes/sweep_seeds_b10_high2 # more_seeds: B x 10, mu = 0.45 to 16 seeds
  - results/paper/passes/sweep_seeds_b0.1b     # more_seeds: B x 0.1, mu = 0.25 to 7, 0.45 seeds 5-9
  - results/paper/passes/sweep_seeds_b0.1_mu0.25 # more_seeds: B x 0.1, mu = 0.25 to 10 seeds
  - results/paper/passes/sweep_seeds_b10_mu0.55 # more_seeds: B x 10, mu = 0.55 to 10 seeds
  - results/paper/passes/sweep_seeds_b0.1_mu0.55 # more_seeds: B x 0.1, mu = 0.55 to 15 seeds
  - results/paper/passes/sweep_seeds_b0.1_mu0.25b # more_seeds: B x 0.1, mu = 0.25 to 12 seeds
  - results/paper/passes/sweep_seeds_b0.1_mu0.35b # more_seeds: B x 0.1, mu = 0.35 seeds 11-19
  - results/paper/passes/sweep_seeds_b0.1_mu0.35c # more_seeds: B x 0.1, mu = 0.35 to 27 seeds
  - results/paper/passes/sweep_seeds_b0.1_mu0.25c # more_seeds: B x 0.1, mu = 0.25 to 14 seeds
  - results/paper/passes/sweep_seeds_b0.1_mu0.45 # more_seeds: B x 0.1, mu = 0.45 seeds 14-18
  - results/paper/passes/sweep_seeds_b0.1_mu0.45e # more_seeds: B x 0.1, mu = 0.45 seeds 19-23
  - results/paper/passes/sweep_seeds_b0.1_mu0.45b # more_seeds: B x 0.1, mu = 0.45 seeds 24-33
  - results/paper/passes/sweep_seeds_b0.1_mu0.45c # more_seeds: B x 0.1, mu = 0.45 seeds 34-35
  - results/paper/passes/sweep_seeds_b0.1_mu0.45f # more_seeds: B x 0.1, mu = 0.45 seeds 36-39
  - results/paper/passes/sweep_seeds_b1_mu0.25 # more_seeds: B x 1, mu = 0.25 to 5 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.55 # more_seeds: B x 1, mu = 0.55 to 8 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.25b # more_seeds: B x 1, mu = 0.25 to 9 seeds
  - results/paper/passes/sweep_seeds_b0.1_mu0.35d # more_seeds: B x 0.1, mu = 0.35 to 30 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.25c # more_seeds: B x 1, mu = 0.25 to 13 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.55b # more_seeds: B x 1, mu = 0.55 to 12 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.55c # more_seeds: B x 1, mu = 0.55 to 16 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.55d # more_seeds: B x 1, mu = 0.55 to 19 seeds
  - results/paper/passes/sweep_seeds_b1_mu0.55e # more_seeds: B x 1, mu = 0.55 to 22 seeds

  rigid_rings:              # the rigid rings, on the light strings' pours
  - results/paper/passes/rigid_low
  - results/paper/passes/rigid_high

snapshots: null            # the snapshots are each pass's (they draw runs)
