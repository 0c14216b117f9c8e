$schema: https://json-schema.org/draft/2020-12/schema
description: 'elastogranular study configuration: the blocks every study shares. Units: SI, except S_i
  in units of the grain diameter d. The scene, protocol and numerics properties are generated from src/elastogranular/params.py
  (elastogranular schema); each study kind adds its own block (src/elastogranular/kinds/<name>.py, under
  scenes: or at the top level): the schema the workflow validates against is this one with those blocks,
  printed by elastogranular schema --workflow. Tests check both agree.'
$defs:
  more_seeds:
    type: array
    items:
      type: object
      additionalProperties: false
      required:
      - seeds
      properties:
        mu:
          type: array
          minItems: 1
          items:
            type: number
          description: which of the block's mu lines [1] (default all)
        B:
          type: array
          minItems: 1
          items:
            type: number
          description: which of the block's B lines [J] (default all; not for rigid rings)
        seeds:
          type: array
          minItems: 1
          uniqueItems: true
          items:
            type: integer
            minimum: 0
          description: packing seeds beyond the block's own
    description: lines that take more seeds than the block's (where their seeds spread most), at the block's
      start spacings and refined alike
type: object
additionalProperties: false
properties:
  results_dir:
    type: string
    default: results
    description: where the study's outputs go
  shard_sheet:
    type: string
    description: a study split into shards, one a row (config/paper_shards.tsv; columns in src/elastogranular/shards.py);
      each shard's results go to <results_dir>/passes/<shard>
  shard:
    type: string
    description: run one shard of the shard_sheet (snakemake --config shard=<name>)
  merge_shards:
    type: boolean
    default: false
    description: merge every merged shard of the shard_sheet into the study, running nothing (snakemake
      --config merge_shards=true)
  passes:
    type: object
    additionalProperties: false
    properties:
      main:
        type: array
        items:
          type: string
      rigid_rings:
        type: array
        items:
          type: string
      beta_he_sweep:
        type: array
        items:
          type: string
    description: a gathered study split into passes, each run with a results_dir of its own (e.g. a few
      mu lines per session); this study then runs nothing, and merges the passes' heights.nc (elastogranular
      merge) before fitting and drawing
  preset:
    type: string
    enum:
    - reference
    - standard
    - fast
    default: standard
    description: numerics preset (src/elastogranular/presets.py)
  grid:
    type: object
    additionalProperties: false
    required:
    - mu
    - B
    - S_i
    - seeds
    description: 'the sweep: every combination is one run'
    properties:
      mu:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          minimum: 0
          maximum: 2
        description: sliding friction coefficients mu_s [1]
      B:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          minimum: 0
          maximum: 100
        description: loop bending coefficients [J]
      S_i:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          exclusiveMinimum: 0
          maximum: 100
        description: initial loop spacings [d]
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: integer
          minimum: 0
        description: packing seeds
      more_seeds:
        $ref: '#/$defs/more_seeds'
  scene:
    type: object
    additionalProperties: false
    default: {}
    description: physical parameters overriding the paper defaults (SI)
    properties:
      d:
        type: number
        description: grain diameter [m] (default 0.0115)
        minimum: 0.0001
        maximum: 0.1
      E_g:
        type: number
        description: grain Young's modulus [Pa] (default 1e+09)
        minimum: 100000.0
        maximum: 1000000000000.0
      nu_g:
        type: number
        description: grain Poisson ratio [1] (default 0.4)
        minimum: 0.0
        maximum: 0.49
      e_g:
        type: number
        description: coefficient of restitution (grain-grain, grain-floor) [1] (default 0.35)
        minimum: 0.01
        maximum: 0.99
      rho_g:
        type: number
        description: grain density [kg m-3] (default 2500)
        minimum: 10.0
        maximum: 20000.0
      mu_r_ratio:
        type: number
        description: 'rolling friction mu_r / mu_s (paper: 1) [1] (default 1)'
        minimum: 0.0
        maximum: 10.0
      k_r_ratio:
        type: number
        description: 'rolling stiffness K_r / K_t (paper: 0.1) [1] (default 0.1)'
        minimum: 0.0
        maximum: 10.0
      gamma_r:
        type: number
        description: 'rolling damping coefficient (paper: 1) [1] (default 1)'
        minimum: 0.0
        maximum: 100.0
      R_mold:
        type: number
        description: inner radius of the cylindrical mold [m] (default 0.04)
        minimum: 0.005
        maximum: 1.0
      H_i:
        type: number
        description: target fill height of the column [m] (default 0.16)
        minimum: 0.01
        maximum: 5.0
      mu_mold:
        type: number
        description: friction of grains and loops on the mold wall [1] (default 0)
        minimum: 0.0
        maximum: 2.0
      h:
        type: number
        description: loop thickness (bead diameter) [m] (default 0.0015)
        minimum: 1.0e-05
        maximum: 0.05
      E_l:
        type: number
        description: loop Young's modulus (sets bond stiffness Y = E_l*pi*h/8) [Pa] (default 1e+09)
        minimum: 100000.0
        maximum: 1000000000000.0
      nu_l:
        type: number
        description: loop Poisson ratio (bead contacts) [1] (default 0.4)
        minimum: 0.0
        maximum: 0.49
      rho_l:
        type: number
        description: 'loop material density (string: nylon twine) [kg m-3] (default 1150)'
        minimum: 10.0
        maximum: 20000.0
      g:
        type: number
        description: gravitational acceleration [m s-2] (default 9.81)
        minimum: 0.0
        maximum: 100.0
      ring_load_max:
        type: number
        description: 'ring_compression: largest point load as F l^2/EI (l = circumference; the loaded
          points meet near 320) [1] (default 250)'
        minimum: 1.0
        maximum: 300.0
      ring_load_levels:
        type: integer
        description: 'ring_compression: load levels, geometric from F l^2/EI = 1 [1] (default 14)'
        minimum: 2
        maximum: 200
      drop_height:
        type: number
        description: the filled mold is lifted by this much and dropped onto the floor before the lift
          (impact scene; 0 = none) [m] (default 0)
        minimum: 0.0
        maximum: 1.0
      uncoil_turns:
        type: integer
        description: 'helix: once the free column rests, this many turns of its helix are released one
          at a time from the top (each turn''s beads leave at once, as a turn peeled off; the column settles
          between releases); 0 = none [1] (default 0)'
        minimum: 0
        maximum: 1000
  protocol:
    type: object
    additionalProperties: false
    default: {}
    description: 'how the mold leaves the column (src/elastogranular/protocols.py): a named protocol and
      overrides of its keys; part of a run''s identity'
    properties:
      name:
        type: string
        enum:
        - authors
        - instant
        - lift
        - quasi_static
        - staged
        description: the named protocol (default lift)
      lift_speed:
        type: number
        description: mold lift speed; 0 = instant removal [m s-1] (default 0.2)
        minimum: 0.0
        maximum: 10.0
      lift_froude:
        type: number
        description: 'lift speed in physical terms: lift_speed = lift_froude * sqrt(g d); 0 = lift_speed
          as given [1] (default 0)'
        minimum: 0.0
        maximum: 100.0
      lift_stage:
        type: number
        description: 'staged lift: the mold rises in steps of this many d at lift_speed, each followed
          by a hold with the mold still for at least t_hold_min, then until the grains'' mean kinetic
          energy is below ke_hold (at most t_hold_max): quasi-static, paying only for the settling each
          step needs; 0 = a continuous lift [d] (default 0)'
        minimum: 0.0
        maximum: 10.0
      t_hold_min:
        type: number
        description: 'staged lift: the shortest hold after a step (the grains a step leaves unsupported
          need about sqrt(d/g) to start to move; a hold that ends at once lets the next step come before
          they do) [s] (default 0)'
        minimum: 0.0
        maximum: 10.0
      t_hold_max:
        type: number
        description: 'staged lift: the longest hold after a step [s] (default 0.5)'
        exclusiveMinimum: 0.0
        maximum: 10.0
      ke_hold:
        type: number
        description: 'staged lift: a hold ends once the mean grain kinetic energy is below this; 0 = ke_rest
          (a looser bound lets the last grains of a flow finish during the next step) [J] (default 0)'
        minimum: 0.0
        maximum: 1.0
      t_in_mold:
        type: number
        description: how long loops and grains settle together in the static mold before it leaves (the
          relax phase); 0 = the numerics' t_relax [s] (default 0)
        minimum: 0.0
        maximum: 5.0
      mold_as_grains:
        type: boolean
        description: the mold has the grains' contact model (sliding mu_s and rolling mu_r) while it holds
          and leaves the column, as the authors' input's mold; false = mu_mold (the pour wall keeps mu_mold
          either way) (default False)
      damp_grains:
        type: number
        description: 'viscous drag on each grain, as a rate: force = -damp_grains m_grain v (fix viscous),
          from the loops'' release on; 0 = none [s-1] (default 0)'
        minimum: 0.0
        maximum: 1000.0
      damp_loops:
        type: number
        description: 'viscous drag on the loops, as a rate on their true mass: each bead''s force = -damp_loops
          m_bead,true v, from their release on; 0 = none [s-1] (default 0)'
        minimum: 0.0
        maximum: 10000.0
  numerics:
    type: object
    additionalProperties: false
    default: {}
    description: numerics overriding the preset
    properties:
      dt_safety:
        type: number
        description: timestep as a fraction of the smallest critical (stability) step of the scene's elements
          (see timestep.py) [1] (default 0.5)
        exclusiveMinimum: 0.0
        maximum: 1.0
      dt:
        type: number
        description: explicit timestep; 0 = automatic [s] (default 0)
        minimum: 0.0
        maximum: 0.01
      dt_override:
        type: boolean
        description: allow an explicit dt above the automatic stable bound (recorded) (default False)
      E_g_scale:
        type: number
        description: 'grain softening: contact modulus = E_g * E_g_scale [1] (default 1)'
        minimum: 0.0001
        maximum: 1.0
      bead_spacing:
        type: number
        description: loop bead spacing r0 in units of h (EI, EA and linear density are kept when r0 >
          h; at r0 >= 2h a bead of another loop fits through the gap between two beads, so loops pass
          through each other) [h] (default 1.75)
        minimum: 1.0
        maximum: 4.0
      max_overlap:
        type: number
        description: 'grain softening in physical terms: E_g_scale is set so that the Hertz overlap under
          the weight of a stack of H_i/d grains is this fraction of d (softening only, E_g_scale <= 1);
          0 = E_g_scale as given [d] (default 0)'
        minimum: 0.0
        maximum: 0.1
      bead_mass_scale:
        type: number
        description: loop bead inertia multiplier (a larger dt); gravity on the beads is divided by it,
          so the loops keep their true weight [1] (default 15)
        minimum: 1.0
        maximum: 10000.0
      bead_mass_ratio:
        type: number
        description: 'bead inertia in physical terms: bead_mass_scale is set so that a bead''s inertia
          is this fraction of a grain''s mass (never below the bead''s true mass); 0 = bead_mass_scale
          as given [1] (default 0)'
        minimum: 0.0
        maximum: 10.0
      bond_stiffness_scale:
        type: number
        description: bond stiffness relative to Y = E_l*pi*h/8 [1] (default 0.1)
        minimum: 0.0001
        maximum: 1.0
      torsion_stiffness_scale:
        type: number
        description: 'helix: its torsional stiffness relative to GJ = EI/(1 + nu_l) (the rod''s torsion
          locks its bending plane; at full GJ its near-straight dihedrals need an 11x smaller step than
          the loops''; 0 = no torsion) [1] (default 0.01)'
        minimum: 0.0
        maximum: 1.0
      rolling_stiffness_scale:
        type: number
        description: rolling spring K_r relative to k_r_ratio*K_t (its Coulomb cap mu_r F_n is kept; only
          the elastic rolling before the cap grows) [1] (default 0.1)
        minimum: 0.0001
        maximum: 1.0
      t_pour_max:
        type: number
        description: maximum time for the poured grains to settle [s] (default 0.6)
        minimum: 0.01
        maximum: 20.0
      t_relax:
        type: number
        description: settling after trimming to H_i, loops released [s] (default 0.05)
        minimum: 0.0
        maximum: 5.0
      t_settle_max:
        type: number
        description: maximum settling time after the mold is gone [s] (default 1.5)
        minimum: 0.01
        maximum: 60.0
      ke_rest:
        type: number
        description: mean kinetic energy per grain below which the column is at rest (early stop); 0 =
          never stop early [J] (default 1e-06)
        minimum: 0.0
        maximum: 1.0
      settle_early_stop:
        type: boolean
        description: end the settle phase once the column is at rest (mean grain KE below ke_rest); false
          = settle for t_settle_max (the pour's early stop follows ke_rest alone) (default True)
      fate_stop:
        type: boolean
        description: 'stop a column (column, rigid_rings) once its fate is decided: the mold has left
          its top and the top is below fate_height H_i with fewer than fate_kept of its grains on the
          footprint; its heights are then upper bounds (collapsed by any gamma >= fate_height and keep
          >= fate_kept), and Appendix A leaves it out (default False)'
      fate_height:
        type: number
        description: 'fate_stop: the top''s bound, as a fraction of H_i [1] (default 0.75)'
        exclusiveMinimum: 0.0
        maximum: 1.0
      fate_kept:
        type: number
        description: 'fate_stop: the grains'' bound, as a fraction of the column''s [1] (default 0.75)'
        exclusiveMinimum: 0.0
        maximum: 1.0
      fill_overfill:
        type: number
        description: grains poured / grains needed to reach H_i [1] (default 1.3)
        minimum: 1.0
        maximum: 3.0
      shared_pour:
        type: boolean
        description: pour the grains once per (mu, seed, geometry, grain numerics) without loops and start
          every loop spacing and loop, lift or settle variant from that packing (a paired design); false
          = pour around the held loops in every run (column, rigid_rings, pedestal; a pile always pours
          in its own run) (default True)
      output_every:
        type: number
        description: time-series cadence (not part of identity) [s] (default 0.01)
        minimum: 1.0e-05
        maximum: 1.0
      dump_every:
        type: number
        description: trajectory dump cadence for animations (traj.dump; 0 = none; not part of identity)
          [s] (default 0)
        minimum: 0.0
        maximum: 1.0
      t_turn_max:
        type: number
        description: 'helix uncoiling: the longest settle after a turn''s release (it ends once the grains
          rest, after at least 0.05 s) [s] (default 1)'
        minimum: 0.01
        maximum: 60.0
      plate_speed:
        type: number
        description: 'compression: the plate''s constant downward speed (quasi-static when the inertial
          number stays below 1e-3: 8e-4 at the paper''s column''s own weight) [m s-1] (default 0.01)'
        exclusiveMinimum: 0.0
        maximum: 1.0
      strain_max:
        type: number
        description: 'compression: the plate stops at this strain (plate displacement / H_f) [1] (default
          0.15)'
        exclusiveMinimum: 0.0
        maximum: 0.9
      stress_max:
        type: number
        description: 'compression: the plate stops once its stress (force / pi R_mold^2) reaches this;
          with the strings'' hoop tension p R_mold S_i it bounds the bond strain (checked before the run)
          [Pa] (default 200000)'
        exclusiveMinimum: 0.0
        maximum: 100000000.0
  run:
    type: object
    additionalProperties: false
    default: {}
    properties:
      ranks:
        type: integer
        minimum: 1
        maximum: 1024
        default: 1
        description: MPI ranks per run
      timeout_s:
        type: integer
        minimum: 10
        default: 1800
        description: wall-time limit per run [s]
  fit:
    type: object
    additionalProperties: false
    default: {}
    properties:
      gamma:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.9
        description: 'tolerance: S_c is where H_f = gamma H_i [1]'
      min_points:
        type: integer
        minimum: 2
        default: 3
        description: collapsed points needed for a fit
      n_boot:
        type: integer
        minimum: 0
        default: 400
        description: seed-bootstrap resamples
      level:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.9
        description: confidence level of the S_c intervals (seed bootstrap) [1]
      gamma_rule:
        type: string
        enum:
        - plateau
        - fixed
        default: plateau
        description: 'the gamma each line is read at: plateau = the paper''s rule (the gamma_quantile
          of H_f/H_i over the columns at S_i <= plateau_fraction S_c), fixed = gamma on every line'
      gamma_quantile:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.1
        description: 'plateau gamma: the quantile of the plateau''s H_f/H_i (0.1: nine columns in ten
          surpass it) [1]'
      plateau_fraction:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.6
        description: 'plateau gamma: columns at S_i <= this x the escape S_c count as S_i << S_c [1]'
      keep:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.9
        description: 'escape criterion: a column stands while this fraction of its grains stays on its
          footprint [1]'
      measured_alpha:
        type:
        - boolean
        - array
        items:
          type: string
        default: false
        description: 'join each study''s pile''s measured angle of repose (its repose.nc) into its critical_spacing.nc
          and compare the theory at it (runs the pile first): true for every study with a pile (main and
          rigid_rings: scenes.pile; beta_he_sweep: scenes.beta_he_pile), or a list of the studies that
          do (the kinds with a repose_from)'
  refine:
    description: 'adaptive refinement of S_i per (mu, B, seed): the grid''s S_i are the start spacings;
      each round bisects every seed''s bracket (largest standing spacing below its first collapsed one,
      H_f/H_i >= gamma) until narrower than tolerance or max_rounds. false: the fixed grid'
    default: false
    oneOf:
    - type: boolean
      enum:
      - false
    - type: object
      additionalProperties: false
      required:
      - tolerance
      - max_rounds
      properties:
        tolerance:
          type: number
          minimum: 0.01
          maximum: 10
          description: stop once a seed's bracket is narrower than this [d]
        max_rounds:
          type: integer
          minimum: 0
          maximum: 10
          description: bisection rounds after the start grid [1]
        design:
          type: string
          enum:
          - bisect
          - staircase
          default: bisect
          description: 'bisect: every seed runs the start grid and bisects; staircase: only each line''s
            first pilot_seeds seeds do (the pilot), the others start at the pilot''s S_c and step by step
            (docs/s_c_reading.md, the design replay)'
        pilot_seeds:
          type: integer
          minimum: 1
          maximum: 1000
          default: 3
          description: 'staircase: seeds of each line that run the start grid [1]'
        step:
          type: number
          minimum: 0.01
          maximum: 5
          default: 0.125
          description: 'staircase: the step and final bracket width of the other seeds [d]; at 0.25 d
            the interval covers less than 87 % on a line whose switches spread by 0.11 d (docs/s_c_reading.md,
            the staircase in two stages)'
        max_steps:
          type: integer
          minimum: 1
          maximum: 20
          default: 8
          description: 'staircase: runs a seed may take after its first [1]'
        floor:
          type: number
          minimum: 0
          maximum: 10
          default: 0.25
          description: 'staircase: the smallest spacing a seed steps down to [d]'
  figures:
    type: object
    additionalProperties: false
    default: {}
    properties:
      common:
        type: object
        default: {}
        description: style for every figure
      heights_vs_spacings:
        type: object
        default: {}
      critical_vs_alpha:
        type: object
        default: {}
      sim_vs_theory:
        type: object
        default: {}
  scenes:
    type: object
    additionalProperties: false
    description: side studies; each is its own target (snakemake --cores 2 <name>); one set to null in
      a --configfile is switched off
    properties: {}
  snapshots:
    type: object
    additionalProperties: false
    required:
    - mu
    - B
    - seed
    - renderer
    description: final-column snapshots across S_i (runs of the main grid)
    properties:
      mu:
        type: number
        minimum: 0
        maximum: 2
        description: 'which runs: mu_s [1] (in grid.mu)'
      B:
        type: number
        minimum: 0
        maximum: 100
        description: 'which runs: B [J] (in grid.B)'
      seed:
        type: integer
        minimum: 0
        description: 'which runs: seed (in grid.seeds)'
      renderer:
        type: string
        enum:
        - auto
        - ovito
        - matplotlib
        default: auto
        description: 'auto: OVITO if installed, else matplotlib'
required:
- grid
