# Default study: a real, small sweep (54 columns) sized to finish in under 20 minutes on
# 2 cores. Units: SI, except S_i in units of the grain diameter d. Every key is checked
# against workflow/schemas/config.schema.yaml (ranges and defaults live there and in
# src/elastogranular/params.py).

results_dir: results       # output folder (relative to the working directory)
preset: standard           # numerics preset: reference | standard | fast (presets.py)

grid:                      # every combination is one LAMMPS run
  mu: [0.1, 0.3, 0.55]     # grain sliding friction mu_s [1]; rolling mu_r = mu_s
  B: [0.166]               # loop bending coefficient [J] (E_l*pi*h^3/64 for E_l = 1 GPa)
  S_i: [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]   # initial loop spacing [d]: both sides of S_c
  seeds: [1, 2, 3]         # packing seeds [1]

scene: {}                  # physical overrides of the paper defaults [SI], e.g. H_i: 0.16 (m)

numerics: {}               # overrides of the preset, e.g. lift_speed: 0.1 (m/s)

run:
  ranks: 1                 # MPI ranks per run [1]; runs already fill the cores in parallel
  timeout_s: 1800          # wall-time limit per run [s]

fit:
  gamma: 0.9               # S_c is where the fit reaches H_f = gamma*H_i [1] (paper: 0.9)
  min_points: 3            # collapsed points (H_f < gamma H_i) needed for a fit [1]
  n_boot: 400              # seed-bootstrap resamples for the S_c interval [1]

figures:
  common:                  # style shared by every figure
    width_in: 3.4          # figure width [inch] (one journal column)
    height_in: 2.8         # figure height [inch]
    dpi: 200               # PNG resolution [dots per inch]
    font_size: 8           # [pt]
    cmap: viridis          # matplotlib colour map
  heights_vs_spacings: {}  # per-figure overrides of common
  critical_vs_alpha: {}
  sim_vs_theory: {}
