# The accuracy-cost study at CI size (used with config/test.yaml or alone):
#   snakemake --cores 2 accuracy_cost --configfile config/accuracy_cost_test.yaml
# Two cases on the study's reduced geometry, the standard preset as the reference (a
# paper-faithful reference costs ~5 core-min a case), three knobs. Snakemake merges this
# over config/config.yaml key by key, so every knob is listed ([] = not moved).

results_dir: results/accuracy_test   # output folder

accuracy_cost:
  scene: {R_mold: 0.025, H_i: 0.06}  # reduced geometry [m]
  cases:                             # seed 1
    - {mu: 0.3, B: 0.166, S_i: 1.0}  # stands
    - {mu: 0.3, B: 0.166, S_i: 3.0}  # collapses
  critical_line: {mu: 0.3, B: 0.166} # S_c between the two spacings
  reference_seeds: null              # no extra reference seeds
  presets: [standard, fast]
  reference: standard
  base: standard
  knobs:                             # units as in params.NUMERICS
    dt_safety: []
    E_g_scale: []
    bead_spacing: []
    bead_mass_scale: []
    bond_stiffness_scale: []
    lift_speed: [0.5]                # [m/s]
    ke_rest: []
    settle_early_stop: [false]       # no early stop after the lift
    t_settle_max: []
    seeds: [2]                       # [1]
  full_size: null                    # no full-size check
  timeout_s: 600                     # [s]
