# Tiny real study for the test suite: narrow, short columns (R = 2.5 cm, H_i = 6 cm),
# a few seconds each. Units: SI, except S_i in units of d.

results_dir: results/test  # output folder
preset: standard           # numerics preset

grid:
  mu: [0.5]                # sliding friction [1]
  B: [0.166]               # bending coefficient [J]
  S_i: [1.0, 1.5, 2.0, 3.0]   # initial loop spacing [d]: stands at 1 d, collapses at 1.5 d
  seeds: [1, 2]            # packing seeds [1]

scene:
  R_mold: 0.025            # mold radius [m]
  H_i: 0.06                # fill height [m]

numerics:
  t_settle_max: 1.0        # maximum settling time [s]

refine:                    # bisect each seed's standing/collapsed bracket
  tolerance: 0.15          # [d] stop once narrower
  max_rounds: 2            # [1] rounds after the grid

run:
  ranks: 1                 # MPI ranks per run [1]
  timeout_s: 600           # wall-time limit per run [s]

fit:
  gamma: 0.9               # tolerance factor [1]
  min_points: 2            # collapsed points needed [1]
  n_boot: 50               # bootstrap resamples [1]
  measured_alpha: false    # no pile in the test study

snapshots:                 # final columns across S_i (the paper's Fig. 1a), from the grid's runs
  mu: 0.5                  # which runs: this mu [1], B [J] and seed, every S_i
  B: 0.166
  seed: 1
  renderer: auto           # auto (OVITO if installed, else matplotlib) | ovito | matplotlib

figures:
  common:
    width_in: 3.4          # [inch]
    height_in: 2.8         # [inch]
    dpi: 100               # [dpi]
    font_size: 8           # [pt]
    cmap: viridis          # colour map
  heights_vs_spacings: {}
  critical_vs_alpha: {}
  sim_vs_theory: {}

scenes:                    # tiny side studies (each its own target)
  rigid_rings:
    mu: [0.5]              # [1]
    S_i: [1.0, 3.0]        # [d]: refined between (the main grid stands at 1 d)
    refine: true           # bisected like the main study
    seeds: [1]             # [1]
    scene: {}
    numerics: {}
  pedestal:
    mu: [0.5]              # [1] (in grid.mu)
    B: [0.166]             # [J] (in grid.B)
    S_i: [2.0]             # [d]
    seeds: [1]             # [1]
    scene: {H_i: 0.06}     # [m] (config.yaml's columns are tall: set it here)
    numerics: {}
  helix:                   # one helix column that stands and one that does not
    mu: [0.5]              # [1] (in grid.mu)
    B: [1.66]              # [J] (a stiff rod, as config.yaml's)
    S_i: [1.0, 3.0]        # pitches [d]
    seeds: [1]             # [1]
    refine: false
  helix_uncoil:            # the standing one, uncoiled
    mu: [0.5]              # [1]
    B: [1.66]              # [J]
    S_i: [1.0]             # pitch [d]
    seeds: [1]             # [1]
    scene: {uncoil_turns: 3}   # [1]
  pile:                    # (nested keys merge into config.yaml's: set them here)
    mu: [0.5]              # [1]
    seeds: [1]             # [1]
    more_seeds: []         # (config.yaml's name its own lines)
    scene: {R_mold: 0.025} # [m]
    protocol: {lift_speed: 0.2}   # [m/s]
  ring_compression:
    B: 0.166               # [J]
    scene: {ring_load_levels: 6}   # load levels [1]
    numerics: {}
  compression:             # one standing column under a plate, strings and rigid rings
    mu: [0.5]              # [1] (in grid.mu)
    B: [0.166]             # [J] (in grid.B)
    S_i: [1.0]             # [d]
    rigid_S_i: [1.0]       # [d]
    helix:                 # a stiff helix of pitch 1 d, at the standard torsion
      mu: [0.5]            # [1]
      seeds: [1]           # [1]
      S_i: [1.0]           # [d]
      B: [1.66]            # [J]
      numerics: {torsion_stiffness_scale: 0.01, strain_max: 0.05}
    seeds: [1]             # [1]
    scene: {}
    numerics: {bond_stiffness_scale: 1.0, plate_speed: 0.02, strain_max: 0.05}

loop_bending:              # tiny bending study: H varied only
  mu: 0.5                  # [1]
  B: 0.166                 # [J]
  S_i: 0.75                # [d]
  seeds: [1, 2]            # [1]
  base: {H_i: 0.06, R_mold: 0.025, d: 0.0115, h: 0.0015}   # [m]
  vary:
    H_i: [0.04]            # [m] (shorter: a taller narrow column may collapse)
    R_mold: []             # (the default study's lists are merged in otherwise)
    d: []
    h: []
  scene: {}
  numerics: {}
