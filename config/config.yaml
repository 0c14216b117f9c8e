# Default study: a real, small sweep (54 columns on 9 shared pours, then bisection of each
# seed's standing/collapsed bracket), sized for one session on 2 cores (see README.md). Units:
# SI, except S_i in units of the grain diameter d. Every key is checked
# against workflow/schemas/config.schema.yaml (ranges and defaults live there and in
# src/elastogranular/params.py).

results_dir: results       # output folder (relative to the working directory)
preset: standard           # numerics preset: reference | standard | fast (presets.py)

grid:                      # every combination is one LAMMPS run
  mu: [0.1, 0.3, 0.55]     # grain sliding friction mu_s [1]; rolling mu_r = mu_s
  B: [0.166]               # loop bending coefficient [J] (E_l*pi*h^3/64 for E_l = 1 GPa)
  S_i: [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]   # initial loop spacing [d]: both sides of S_c
                           # (the start grid when refine: is on)
  seeds: [1, 2, 3]         # packing seeds [1]

refine:                    # per (mu, B, seed): find the bracket where the column switches
                           # from standing (H_f >= gamma H_i) to collapsed; false = fixed grid
  design: staircase        # each line's first pilot_seeds seeds (the pilot) run the start
                           # grid and bisect; the others step from the pilot's S_c (about half
                           # bisection's columns at the same half-width: docs/s_c_reading.md,
                           # the design replay); bisect = every seed as the pilot does
  pilot_seeds: 3           # [1]: with seeds [1, 2, 3] every seed is the pilot's
  step: 0.125              # the other seeds' step and final bracket width [d]
  tolerance: 0.1           # the pilot's bisection: stop once the bracket is this wide [d]
  max_rounds: 4            # bisection rounds after the start grid [1]

scene: {}                  # physical overrides of the paper defaults [SI], e.g. H_i: 0.16 (m)

protocol: {}               # how the mold leaves the column (protocols.py): name: lift (the
                           # default: a continuous lift at lift_speed 0.2 m/s) | staged |
                           # quasi_static | instant | authors, and overrides of its keys, e.g.
                           # lift_speed: 0.1 (m/s)

numerics: {}               # overrides of the preset, e.g. ke_rest: 1.0e-7 (J);
                           # shared_pour: false pours around the loops in every run

run:
  ranks: 1                 # MPI ranks per run [1]; runs already fill the cores in parallel
  timeout_s: 1800          # wall-time limit per run [s]

fit:                       # how S_c is read (docs/s_c_reading.md)
  gamma: 0.9               # fixed gamma [1] (paper's simulations: 0.9): what the refinement
                           # bisects by, the transition and Appendix-A estimates, and the
                           # fallback of a line with no plateau
  gamma_rule: plateau      # each line's own gamma by the paper's rule: plateau | fixed
  gamma_quantile: 0.1      # ... the 10 % quantile of H_f/H_i on the line's plateau [1]
  plateau_fraction: 0.6    # ... the plateau: columns at S_i <= 0.6 x S_c by escape [1]
  keep: 0.9                # escape criterion: a column stands while it keeps 90 % of its
                           # grains on its footprint [1]
  measured_alpha: true     # join the pile's measured angle of repose (runs the pile first)
  min_points: 3            # collapsed points (H_f < gamma H_i) needed for a fit [1]
  n_boot: 400              # seed-bootstrap resamples for the transition intervals [1]
  level: 0.9               # confidence level of the S_c intervals [1]

snapshots:                 # final columns across S_i (the paper's Fig. 1a), from the grid's runs
  mu: 0.3                  # which runs: this mu [1], B [J] and seed, every S_i
  B: 0.166
  seed: 1
  renderer: auto           # auto (OVITO if installed, else matplotlib) | ovito | matplotlib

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

scenes:                    # side studies; each is its own target: snakemake --cores 2 <name>;
                           # each may set its own preset: (default: the top-level preset)
  rigid_rings:             # the column with rigid rings (the paper's acrylic rings): 36 runs
    mu: [0.1, 0.3, 0.55]   # sliding friction [1]
    S_i: [1.0, 1.5, 2.0, 2.5, 3.0, 4.0]   # initial ring spacing [d]
    seeds: [1, 2]          # packing seeds [1]
    scene: {}              # physical overrides for this scene only [SI]
    numerics: {}           # numerics overrides for this scene only
  pedestal:                # tall columns on a pedestal of their diameter, S_i > S_c (the
                           # paper's Fig. 5a-b): 18 runs on 9 tall pours
    mu: [0.1, 0.3, 0.55]   # [1]; each also in grid.mu (S_c comes from the main study)
    B: [0.166]             # [J]; each also in grid.B
    S_i: [3.0, 4.5]        # initial loop spacing [d]: 9 and 6 loops, 1.7-2.8 S_c at mu 0.3
                           # and 0.55 (the paper: ~3.6 S_c)
    seeds: [1, 2, 3]       # [1]
    scene:
      H_i: 0.33            # [m] the paper's Fig. 5a columns (28.7 d)
    numerics: {}
  helix:                   # the column wound in one helix of pitch S_i (the paper's Fig. 5c):
                           # its critical pitch against the strings' S_c; 24 runs on the
                           # main study's pours
    mu: [0.3, 0.55]        # [1]; each also in grid.mu (the strings it is read against)
    B: [1.66]              # [J] the helix's bending coefficient (EI = B h): a printed rod,
                           # 10x the strings' (at the strings' B it does not hold at 1 d)
    S_i: [1.0, 1.25, 1.5, 1.75, 2.0, 2.5]   # pitches [d]
    seeds: [1, 2]          # [1]
    refine: false          # the pitch grid alone
    scene: {}
    numerics: {}
  helix_uncoil:            # a standing helix column uncoiled turn by turn (Fig. 5c): 4 runs
    mu: [0.3, 0.55]        # [1]
    B: [1.66]              # [J] the helix's (as helix:)
    S_i: [1.0]             # pitch [d]: below both lines' S_c, so the column stands first
    seeds: [1, 2]          # [1]
    scene:
      uncoil_turns: 100    # [1] every turn (a column has (H_i - h)/P of them)
    numerics:
      dump_every: 0.02     # [s] a trajectory for the snapshots and the GIF (not identity)
  pile:                    # no loops: angle of repose vs mu (mu_r = mu_s): 16 runs
    mu: [0.1, 0.2, 0.3, 0.4, 0.55]   # [1]
    seeds: [1, 2]          # [1] the pilot
    more_seeds:            # the lines fit.measured_alpha compares (mu 0.1 heaps have no
                           # flank): 5 seeds, fixed from the pilot's pooled spread
                           # (python benchmarks/pile_seeds.py: for +-1 deg at 90 %)
    - {mu: [0.3, 0.55], seeds: [3, 4, 5]}
    scene:
      R_mold: 0.06         # [m] a wider mold: 2.25x the grains, a heap with a longer flank
    protocol:
      lift_speed: 0.02     # [m/s] the paper's quasi-static lift: a heaped pile, not a slump
  ring_compression:        # one loop pinched by two point forces (Appendix B): 1 run
    B: 0.166               # loop bending coefficient [J]
    scene: {}              # e.g. ring_load_max: 150 (largest F l^2/EI [1])
    numerics: {}
  compression:             # standing columns under a plate (the paper's Fig. 1b): 24 runs
    mu: [0.3, 0.55]        # [1]; each also in grid.mu (S_i / S_c from the main study)
    B: [0.166]             # [J]; each also in grid.B
    S_i: [0.8, 1.2, 1.5]   # strings [d]: 0.49-0.91 S_c at mu = 0.3, 0.47-0.87 at 0.55
    rigid_S_i: [0.8, 1.2, 1.5]   # rigid rings too [d], on the same pours: do they bear more?
    helix: null            # a helix column on the same pours: {mu, seeds, S_i, B, numerics}
                           # (config/compression_helix.yaml: 16-21 core-min a helix run)
    seeds: [1, 2]          # [1]
    scene: {}
    numerics:              # the plate: plate_speed, strain_max, stress_max (params.py)
      bond_stiffness_scale: 1.0   # the strings' true EA: at stress_max = 2e5 Pa a loop at
                           # 1.5 d carries up to p R S = 138 N, 7.8 % strain (EA/10 is refused)

loop_bending:              # the paper's Fig. 4a-e: loop bending vs H, R, d, h, one at a time
  mu: 0.3                  # sliding friction [1] (alpha ~ 17 deg)
  B: 0.166                 # bending coefficient [J], fixed while h varies
  S_i: 0.6                 # loop spacing [d]: below S_c, so the columns stand
  seeds: [1, 2]            # packing seeds [1]
  base: {H_i: 0.16, R_mold: 0.04, d: 0.0115, h: 0.0015}   # the paper's geometry [m]
  vary:                    # each moved alone from the base [m]: 9 geometries x 2 seeds
    H_i: [0.08, 0.32]
    R_mold: [0.025, 0.06]
    d: [0.008, 0.016]
    h: [0.001, 0.0025]
  scene: {}
  numerics: {}

animation:                 # a GIF of one mold lift (target: animation), from a trajectory dump
  mu: [0.3]                # [1]
  B: [0.166]               # [J]
  S_i: [3.0]               # [d]: above S_c, so grains escape
  seeds: [1]               # [1]
  scene: {}
  numerics:
    dump_every: 0.02       # frame cadence [s]

accuracy_cost:             # what S_c's accuracy costs (target: accuracy_cost): paired, full size
  lines:                   # S_c of every variant on each (mu [1], B [J]) line; S_i: the base's
    - {mu: 0.1, B: 0.166, S_i: [0.5, 1.0, 1.5]}   # start grid [d] (then bisected)
    - {mu: 0.3, B: 0.166, S_i: [1.0, 1.5, 2.0]}
  seeds: [1, 2, 3, 4]      # packings, shared by every variant with the base's grain numerics [1]
  refine:                  # per chain: its bracket width [d] and rounds after its first runs
    tolerance: 0.25        # (the base's from its start grid; every other variant's from
    max_rounds: 4          # the base's bracket, which it may first have to step out of).
    max_rounds_started: 3  # 0.25 d: the brackets ~8 core-hours buy (docs/numerics_and_cost.md); a finer
                           # tolerance refines every chain further on the next run
  min_S_i: 0.35            # a chain stepping down stops here [d] (below: ~50+ loops a column)
  base: standard           # the preset under test: its chains bisect from the start grids;
                           # every other variant starts from its final brackets
  reference:               # (a) numerics: every numerics variant is scored against this:
    name: reference_loops  # its variant id
    preset: reference      # the paper-faithful loops (beads at h, true mass, full EA) ...
    numerics:              # ... on the base's grains and lift, so that it lifts the same
      ke_rest: 1.0e-6      # the base's at-rest threshold (it also ends the pour) [J]
      rolling_stiffness_scale: 0.1   # the base's rolling spring (a pour key) [1]
      t_settle_max: 1.5    # the base's settle (the preset's 3 s is protocol, part b) [s]
    seeds: [1, 2, 3]       # [1] (19-22 core-min a column at mu 0.3, measured)
    lines: [1]             # mu 0.3 only: at mu 0.1 a column near S_c (27 loops at 0.5 d)
                           # takes 3300-4400 s a simulated second (two stopped runs' logs),
                           # 1-3 core-hours a column: ~9-19 for its chains (estimated)
  protocol_reference:      # (b) protocol: the base at the paper's lift [m/s], on line 1 only
    lift_speed: 0.02       # (mu 0.3) with two seeds: 11-15 core-min a column (measured),
    lines: [1]             # about 4x the base (line indices into lines; default: all)
    seeds: [1, 2]          # (default: seeds)
  presets: [fast]          # other presets, scored in (a)
  knobs:                   # the base with one numerics or protocol key moved (units in
                           # params.NUMERICS, params.PROTOCOL);
                           # lift/settle keys are part (b), the others part (a)
    bead_mass_scale: [1.0, 50.0]        # loop bead inertia (their weight stays true) [1]
                           # (bead_spacing [1.0], bond_stiffness_scale [1.0] and
                           # rolling_stiffness_scale [1.0] each cost ~3x the base a run:
                           # the numerics reference moves all three at once)
    lift_speed: [0.5, 0.05, 0.0]        # [m/s]; 0 = instant removal; 0.05: between the
                           # base's 0.2 and the paper's 0.02 (Froude 0.15 against 0.6)
    settle_early_stop: [false]          # settle the full t_settle_max: what the early stop saves
  full_reference: null     # paper numerics and protocol (20 mm/s lift) at the numerics
                           # reference's brackets, to check that (a) and (b) add up, e.g.
                           # {preset: reference, mu: 0.3, B: 0.166, seeds: [1, 2]}: 1.8-2.7
                           # core-hours a column here (estimated), so not in the default
  scene: {}                # physical overrides for this study only [SI]
  timeout_s: 10800         # wall-time limit per run [s]
