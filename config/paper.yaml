# Paper-scale study (the paper's Fig. 2c / 4f sweep). Hours on 2 cores; meant for a
# cluster (see README). Units: SI, except S_i in units of d.

results_dir: results/paper # output folder
preset: standard           # numerics preset: reference | standard | fast

grid:
  mu: [0.1, 0.19, 0.28, 0.37, 0.46, 0.55]          # sliding friction mu_s [1]
  B: [0.01, 0.05, 0.166, 0.5, 1.5]                  # bending coefficient [J]: friction- to bending-controlled
  S_i: [0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5]   # initial loop spacing [d]
  seeds: [1, 2, 3]         # packing seeds [1]

scene: {}                  # physical overrides [SI]
numerics: {}               # numerics overrides

run:
  ranks: 1                 # MPI ranks per run [1]
  timeout_s: 3600          # wall-time limit per run [s]

fit:
  gamma: 0.9               # tolerance factor [1]
  min_points: 3            # collapsed points needed [1]
  n_boot: 400              # bootstrap resamples [1]

snapshots:                 # final columns across S_i (the paper's Fig. 1a), from the grid's runs
  mu: 0.28                  # which runs: this mu [1], B [J] and seed, every S_i
  B: 0.166
  seed: 1
  renderer: auto           # auto (OVITO if installed, else matplotlib) | ovito | matplotlib

figures:
  common:
    width_in: 3.4          # [inch]
    height_in: 2.8         # [inch]
    dpi: 200               # [dpi]
    font_size: 8           # [pt]
    cmap: viridis          # colour map
  heights_vs_spacings: {}
  critical_vs_alpha: {}
  sim_vs_theory: {}

scenes:                    # the paper's other scenes at the same scale
  rigid_rings:             # acrylic-like rigid rings (Fig. 2c squares): 6 x 9 x 3 runs
    mu: [0.1, 0.19, 0.28, 0.37, 0.46, 0.55]          # [1]
    S_i: [0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 4.0]   # [d]
    seeds: [1, 2, 3]       # [1]
    scene: {}
    numerics: {}
  pedestal:                # Fig. 5b: S -> S_c for S_i > S_c
    mu: [0.28, 0.55]       # [1] (in grid.mu)
    B: [0.166]             # [J] (in grid.B)
    S_i: [4.0]             # [d]
    seeds: [1, 2, 3]       # [1]
    scene: {}
    numerics: {}
  pile:                    # angle of repose vs mu
    mu: [0.1, 0.19, 0.28, 0.37, 0.46, 0.55]          # [1]
    seeds: [1, 2, 3]       # [1]
    scene: {}
    numerics:
      lift_speed: 0.02     # [m/s] quasi-static lift
  ring_compression:        # Appendix B
    B: 0.166               # [J]
    scene: {}
    numerics: {}
