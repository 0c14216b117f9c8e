# The accuracy-cost study at CI size (used with config/test.yaml or alone):
#   snakemake --cores 2 accuracy_cost --configfile config/accuracy_cost_test.yaml
# One line on a reduced geometry, two seeds, the standard preset as the base, its loops at
# true bead mass as a stand-in numerics reference (the reference preset would cost ~5
# core-min a column here), a faster lift as the protocol reference, two knobs. Snakemake merges this over
# config/config.yaml key by key, so every knob is listed ([] = not moved) and the
# reference's numerics name every key config.yaml's reference moves.

results_dir: results/accuracy_test   # output folder

accuracy_cost:
  lines:
    - {mu: 0.3, B: 0.166, S_i: [0.6, 2.0]}   # [1], [J], start grid [d]: stands, collapses
  seeds: [1, 2]                      # [1]
  refine: {tolerance: 1.0, max_rounds: 1, max_rounds_started: 1}   # [d], [1], [1]
  base: standard
  reference:                         # standard's loops at true bead mass (the same pours)
    name: true_mass_loops
    preset: standard
    numerics: {bead_mass_scale: 1.0, ke_rest: 1.0e-6,
               rolling_stiffness_scale: 0.1, t_settle_max: 1.5}
    seeds: [1, 2]
    lines: [0]                       # its one line
  protocol_reference: {lift_speed: 0.5, lines: [0], seeds: [1, 2]}   # [m/s], line, seeds
  presets: []
  knobs:                             # units as in params.NUMERICS, params.PROTOCOL
    bead_mass_scale: []
    bead_spacing: []
    bond_stiffness_scale: []
    rolling_stiffness_scale: []
    lift_speed: [0.0]                # instant removal
    settle_early_stop: [false]       # no early stop after the lift
  full_reference: null
  scene: {R_mold: 0.025, H_i: 0.06}  # reduced geometry [m]
  timeout_s: 600                     # [s]
