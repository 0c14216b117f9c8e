# The paper's simulation study (its Fig. 2c) at the parameters of the authors' public input
# (sources.AUTHORS_INPUT), with a beta_he sweep at glass density that crosses from the
# bending branch of the theory to the friction branch. Units: SI, except S_i in units of d.
#   snakemake --cores 2 --configfile config/paper.yaml                  the authors' regime
#   snakemake --cores 2 beta_he_sweep --configfile config/paper.yaml    + the sweep and map
# Cost (docs/paper_study.md; benchmarks/paper_cost.py): at most about 34
# core-hours, 17 h on 2 cores with the more_seeds below, measured per column and
# extrapolated; a cluster profile is in workflow/profiles/slurm. It also runs in shards of
# about a session each, one a row of config/paper_shards.tsv (one mu line, three lines of
# the sweep or the rigid rings, or the seeds more_seeds adds): --config shard=<name> runs
# one, --config merge_shards=true merges those run (docs/paper_study.md).
# Snakemake deep-merges this file over config/config.yaml, so every block the default
# config switches on is set here too.

results_dir: results/paper # output folder
shard_sheet: config/paper_shards.tsv   # the study in shards: --config shard=<name>, or
                           # --config merge_shards=true (their merge; src/elastogranular/shards.py)
preset: standard           # the numerics the accuracy study kept (docs/numerics_and_cost.md)

grid:                      # the authors' regime: 70 kg/m3 grains, 1/beta_he = 50
  mu: [0.05, 0.15, 0.25, 0.35, 0.45, 0.55]   # [1] on the authors' 0.05-0.55 sweep: alpha
                           # from 2.9 to 28.8 deg, both ranges the paper simulated
  B: [0.0838456]           # [J] E_l pi h^3/64 at the authors' E_l = 0.5 GPa, h = 1.506 mm
  S_i: [0.5, 1.0, 1.5, 2.0, 2.5]   # start spacings [d]: theory 1.06-1.89 d in this regime
  seeds: [1, 2, 3]         # packing seeds [1]
  more_seeds:              # the lines whose 3 seeds gave a transition interval wider than
                           # +-0.1 d: the seeds that would narrow it to that if its half-width
                           # falls as 1/sqrt(seeds) (benchmarks/paper_passes.py; an estimate)
  - {mu: [0.15], seeds: [4, 5, 6]}       # +-0.141 d at 3 seeds (+-0.082 d at 6)
  - {mu: [0.45], seeds: [4, 5, 6, 7]}    # +-0.147 d at 3 seeds (+-0.173 d at 7: its packings
  - {mu: [0.45], seeds: [8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21]}  # switch
                           # from 1.44 to 2.06 d, so 21 seeds by the same estimate;
                           # +-0.093 d at 21)
  - {mu: [0.35], seeds: [4, 5]}          # +-0.102 d at 3 seeds with fit.n_boot 4000
                           # (+-0.0997 d on the 400-resample draw): 4 by the estimate, and
                           # one more seed as a margin for the new seeds' own scatter
                           # (+-0.0996 d at 5)

refine:                    # per (mu, B, seed) and in the sweep: bisect each seed's bracket
  design: staircase        # the design replay's cheaper design (docs/s_c_reading.md), with
  pilot_seeds: 39          # every committed seed a pilot (39: the most seeds a line holds,
                           # the beta_he sweep's mu 0.45, B x 0.1): they bisect as their
                           # committed runs did, and a seed added to a line (more_seeds) steps
                           # from the line's S_c (refine.step, config.yaml's 0.125 d)
  tolerance: 0.15          # [d]: two rounds from the 0.5 d start grid
  max_rounds: 3            # [1]

# The authors' input in its two public versions (sources.AUTHORS_INPUT_VERSIONS): both use
# angle_style cosine/shift, whose bending coefficient is U_min/2, with loops pre-bent to
# theta_0 = pi - pi/N, fix viscous on grains and loops, and a frictional mold removed at once.
#   437cc8b (2021-02-24): U_min = 0.5 E_l pi h^3/64, B = 0.02096 J (4x softer), 1/beta_he = 12.5
#   3f08202 (2021-02-25): U_min = 2 E_l pi h^3/64,   B = 0.08385 J (the paper's),  1/beta_he = 49.9
# (1/beta_he at 70 kg/m3, H_i 0.16 m, R 0.04 m, h 1.506 mm; tests/test_study.py checks them.)
# This study takes the second (grid.B); which one the paper's figures came from is not known.
scene:                     # the authors' input (LAMMPSStructures 1d/ColumnWithLoops, Feb 2021)
  d: 0.01143               # grain diameter [m]
  rho_g: 70.0              # grain density [kg/m3]
  nu_g: 0.35               # grain Poisson ratio [1]
  e_g: 0.4                 # restitution [1]
  k_r_ratio: 1.0           # rolling stiffness K_r / K_t [1] (its input: K_r = K_t)
  h: 0.001506075715629     # loop thickness = bead diameter [m]
  E_l: 5.0e+8              # loop Young's modulus [Pa]
  nu_l: 0.35               # loop Poisson ratio [1]
  rho_l: 500.0             # loop density [kg/m3]
                           # mu_mold stays 0 (a choice): the authors' mold had the grains'
                           # friction but vanished at once, while this lift moves it at
                           # 0.2 m/s, where wall friction would drag the column up with it

numerics:                  # the preset's, and two knobs for the light grains:
  ke_rest: 2.8e-8          # [J] at rest at the glass runs' mean speed: the default 1e-6 J
                           # x 70/2500 (1e-6 J is 0.19 m/s for these grains, 0.032 m/s for
                           # glass: their settles stopped while the columns still fell;
                           # docs/paper_study.md, "The rest criterion")
  max_overlap: 3.0e-4      # [d] grains no stiffer than the glass runs' under their own weight:
                           # E_g x 0.029 at 70 kg/m3 (dt 4.1e-6 s, not 7.0e-7 s: 5.9x fewer steps,
                           # benchmarks/paper_cost.py);
                           # glass at 1 GPa already overlaps 3.08e-4 d (the sweep sets 0).
                           # Scaling E_g with rho_g leaves the grains' own mechanics unchanged
                           # (tests/test_physics.py); what differs is only the grain-bead
                           # contact, stiffer relative to the load here than in the glass runs

run:
  ranks: 1                 # MPI ranks per run [1]
  timeout_s: 5400          # wall-time limit per run [s]: a light column near 0.5 d

fit:
  gamma: 0.9               # tolerance factor [1] (paper: 0.9)
  min_points: 3            # collapsed points needed [1]
  n_boot: 4000             # bootstrap resamples [1]: at 400 a 90 % half-width moves by
                           # up to +-0.015 d from one rng seed to the next, which decides
                           # lines near the +-0.1 d target; 4000 cuts that ~3x (a merge
                           # takes about 1 min a study longer)
  level: 0.9               # confidence level [1]
  measured_alpha: [beta_he_sweep]   # the sweep's fit joins its pile (scenes.beta_he_pile);
                           # the authors' regime's pile is not run yet: at 70 kg/m3 a pile
                           # took 564 s of wall time for 2.75 s of its 10.7 s lift (about
                           # 35 min a pile, 7 h for the 12), so its fit compares at arctan mu

snapshots:                 # final columns across S_i (the paper's Fig. 1a), from the grid's runs
  mu: 0.25                 # which runs: this mu [1], B [J] and seed, every S_i
  B: 0.0838456
  seed: 1
  renderer: auto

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

scenes:                    # the paper's other scenes in the same regime
  beta_he_sweep:           # glass density, B over two decades: 1/beta_he = 0.14, 1.4, 14
    mu: [0.05, 0.15, 0.25, 0.35, 0.45, 0.55]   # [1] the grid's
    B: [0.00838456, 0.0838456, 0.838456]       # [J] the authors' B x 0.1, 1, 10: friction
                           # branch at every mu, crossing at mu ~ 0.19, bending at every mu
    S_i: [0.5, 1.0, 1.5, 2.0, 2.5]   # start spacings [d]
    seeds: [1, 2, 3]       # [1]
    more_seeds:            # the lines whose 3 seeds gave a transition interval wider than
                           # +-0.1 d, brought to the seeds that would narrow it to that if its
                           # half-width falls as 1/sqrt(seeds) (benchmarks/paper_passes.py;
                           # an estimate from 3 seeds, to revisit as the seeds come in)
    - {mu: [0.25, 0.35, 0.45, 0.55], B: [0.00838456], seeds: [4]}   # B x 0.1: 0.137,
    - {mu: [0.25, 0.35, 0.55], B: [0.00838456], seeds: [5, 6]}      # 0.181, 0.107 and
    - {mu: [0.35, 0.55], B: [0.00838456], seeds: [7]}               # 0.144 d at mu =
    - {mu: [0.35], B: [0.00838456], seeds: [8, 9, 10]}              # 0.25-0.55
    - {mu: [0.45], B: [0.00838456], seeds: [5, 6]}                  # then +-0.105, 0.175
    - {mu: [0.25, 0.45], B: [0.00838456], seeds: [7]}               # and 0.175 d at 6, 4
    - {mu: [0.45, 0.55], B: [0.00838456], seeds: [8, 9, 10, 11, 12, 13]}   # and 7 seeds
    - {mu: [0.55], B: [0.00838456], seeds: [14, 15, 16, 17, 18, 19, 20, 21, 22]}
                           # (0.25, 0.45, 0.55; the new seeds widened the last two): 7, 13
                           # and 22 by the same estimate
    - {mu: [0.35], B: [0.00838456], seeds: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21,
                                             22, 23, 24, 25, 26, 27]}   # then +-0.162 d
                           # at 10 (0.35; they switch anywhere in 0.75-1.875 d): 27
    - {mu: [0.25], B: [0.00838456], seeds: [8, 9, 10]}             # then +-0.115 d at 7
                           # (0.25, the 7th widened it): 10 by the same estimate
    - {mu: [0.25], B: [0.00838456], seeds: [11, 12]}               # then +-0.109 d at 10
                           # (0.25): 12 by the same estimate
    - {mu: [0.25], B: [0.00838456], seeds: [13, 14]}               # then +-0.106 d at 12
                           # (0.25): 14 by the same estimate
    - {mu: [0.45], B: [0.00838456], seeds: [14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
                                             26, 27, 28, 29, 30, 31, 32, 33, 34, 35]}
                           # then +-0.201 d at 13 (0.45; they switch anywhere in 0.5-2.0 d):
                           # 53 by the same estimate; then +-0.138 d at 18: 35
    - {mu: [0.45], B: [0.00838456], seeds: [36, 37, 38, 39]}   # then +-0.106 d at 33
                           # (fit.n_boot 4000): 38 by the same estimate, and one of margin
    - {mu: [0.15, 0.35, 0.55], B: [0.0838456], seeds: [4]}          # B x 1: 0.105, 0.181
    - {mu: [0.35, 0.55], B: [0.0838456], seeds: [5, 6]}             # and 0.138 d at
    - {mu: [0.35], B: [0.0838456], seeds: [7, 8, 9, 10]}            # mu = 0.15, 0.35, 0.55
    - {mu: [0.15], B: [0.0838456], seeds: [5, 6]}                   # then +-0.116 d at 4
    - {mu: [0.35], B: [0.0838456], seeds: [11]}                     # (0.15) and 0.101 d at
                           # 10 seeds (0.35): 6 and 11 by the same estimate
    - {mu: [0.35], B: [0.0838456], seeds: [12, 13]}                 # then +-0.106 d at 11
                           # (0.35, the 11th widened it): 13 by the same estimate
    - {mu: [0.35], B: [0.0838456], seeds: [14, 15, 16]}             # then +-0.108 d at 13
                           # (the 12th switched at 1.0-1.125 d): 16 by the same estimate
    - {mu: [0.25, 0.35, 0.45, 0.55], B: [0.838456], seeds: [4]}     # B x 10: 0.102, 0.147,
    - {mu: [0.35, 0.45, 0.55], B: [0.838456], seeds: [5, 6, 7]}     # 0.223 and 0.228 d at
    - {mu: [0.45, 0.55], B: [0.838456], seeds: [8, 9, 10, 11, 12, 13, 14, 15]}   # mu =
    - {mu: [0.55], B: [0.838456], seeds: [16]}                      # 0.25-0.55
    - {mu: [0.45], B: [0.838456], seeds: [16]}   # then +-0.133 d at 9 (0.45): 16
    - {mu: [0.25], B: [0.0838456], seeds: [4, 5]}                   # with fit.n_boot
    - {mu: [0.55], B: [0.0838456], seeds: [7, 8]}                   # 4000: B x 1 at
    - {mu: [0.35], B: [0.00838456], seeds: [28, 29, 30]}            # +-0.101 d (3 and
                           # 6 seeds, mu = 0.25, 0.55), B x 0.1 at +-0.102 d (27, 0.35): 4,
                           # 7 and 29 by the same estimate, each with one seed more as a
                           # margin for the new seeds' own scatter
    - {mu: [0.25], B: [0.0838456], seeds: [6, 7, 8, 9]}             # then +-0.125 d at 5
                           # (B x 1, 0.25; seed 5 switched at 1.375-1.5 d): 8 by the same
                           # estimate, and one of margin
    - {mu: [0.55], B: [0.0838456], seeds: [9, 10, 11, 12, 13, 14, 15, 16]}   # then
                           # +-0.138 d at 8 (B x 1, 0.55; seed 7 switched at 2.0-2.125 d):
                           # 16 by the same estimate
    - {mu: [0.25], B: [0.0838456], seeds: [10, 11, 12, 13]}         # then +-0.112 d at 9
                           # (B x 1, 0.25): 12 by the same estimate, and one of margin
    - {mu: [0.55], B: [0.0838456], seeds: [17, 18, 19, 20, 21, 22]}   # then
                           # +-0.112 d at 16 (B x 1, 0.55): 21 by the same estimate, and
                           # one of margin
    scene:
      rho_g: 2500.0        # glass [kg/m3]; every other value is the authors' (scene: above)
    numerics:
      max_overlap: 0.0     # glass at 1 GPa already overlaps 3.08e-4 d: not softened
      ke_rest: 1.0e-6      # [J] the default, which is 0.032 m/s for glass
  rigid_rings:             # rigid rings (Fig. 2c squares): do they stand above strings?
    mu: [0.05, 0.15, 0.25, 0.35, 0.45, 0.55]   # [1]
    S_i: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]        # [d] the strings' start grid and 3 d: the
                           # same pours at the same spacings, so rings and strings pair
    refine: true           # refined as the strings (refine: above), to resolve the pair
    seeds: [1, 2, 3]       # [1]
    scene: {}
    numerics: {}
  pedestal:                # Fig. 5a-b: tall columns on a pedestal, S -> S_c for S_i > S_c:
                           # 18 runs on 9 tall pours
    mu: [0.25, 0.35, 0.55]   # [1] (in grid.mu)
    B: [0.0838456]         # [J] (in grid.B)
    S_i: [3.0, 4.5]        # [d]: 9 and 6 loops, 1.6-3.2 S_c (the paper: ~3.6 S_c)
    seeds: [1, 2, 3]       # [1]
    scene:
      H_i: 0.33            # [m] the paper's Fig. 5a columns (28.9 d), as config.yaml's
    numerics: {}
  pile:                    # angle of repose vs mu
    mu: [0.05, 0.15, 0.25, 0.35, 0.45, 0.55]   # [1]
    seeds: [1, 2]          # [1]
    more_seeds: []         # (config.yaml's name the default study's lines)
    scene:
      R_mold: 0.06         # [m] a wider mold, as the default study's
    protocol:
      lift_speed: 0.02     # [m/s] quasi-static lift
  beta_he_pile:            # the sweep's grains in a heap: the sweep's measured angle of
                           # repose (fit.measured_alpha below); mu 0.05 is left out (at
                           # mu 0.1 the default study's heaps already have no flank to fit)
    mu: [0.15, 0.25, 0.35, 0.45, 0.55]   # [1] the sweep's
    seeds: [1, 2]          # [1] the pilot: pooled seed-to-seed sd 1.50 deg, so +-1 deg
                           # takes 9 piles a line (python benchmarks/pile_seeds.py --repose
                           # results/paper/beta_he_sweep/repose.nc), 35 more (not run yet)
    more_seeds: []
    scene:
      rho_g: 2500.0        # [kg/m3] the sweep's glass, every other value the authors'
      R_mold: 0.06         # [m] a wider mold, as the default study's pile
    protocol:
      lift_speed: 0.02     # [m/s] quasi-static lift
    numerics:
      max_overlap: 0.0     # the sweep's numerics: glass is not softened
      ke_rest: 1.0e-6      # [J] the sweep's
  ring_compression:        # Appendix B, the authors' loop
    B: 0.0838456           # [J]
    scene: {}
    numerics: {}
  helix: null              # the default study's (config.yaml): not in this regime
  helix_uncoil: null
  compression: null        # the default study's (a plate load does not scale with these
                           # grains' density: their softening is refused under a plate)

loop_bending:              # the paper's Fig. 4a-e (y scaling) in the authors' regime
  mu: 0.25                 # [1]
  B: 0.0838456             # [J], fixed while h varies
  S_i: 0.6                 # [d]: below S_c, so the columns stand
  seeds: [1, 2]            # [1]
  base: {H_i: 0.16, R_mold: 0.04, d: 0.01143, h: 0.001506075715629}   # [m]
  vary:
    H_i: [0.08, 0.32]
    R_mold: [0.025, 0.06]
    d: [0.008, 0.016]
    h: [0.001, 0.0025]
  scene: {}
  numerics: {}

animation: null            # not part of this study
accuracy_cost: null        # the accuracy study runs from config/config.yaml
