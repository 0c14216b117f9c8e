# A helix column under the plate (the paper's Fig. 5c: "stable in compression") beside the
# compression study's strings at the same spacing, on the same pours (the same pour ids;
# deterministic: its strings' runs repeat results/compression.nc's), in a results folder of
# its own. Its target is the collected dataset alone:
#   snakemake --cores 2 --configfile config/compression_helix.yaml \
#     -- results/compression_helix/compression.nc
# (docs/adaptable_forms.md). 8 runs on 4 pours: 4 strings (2.5-4 core-min each), 4 helices
# (19-23 each, measured): 52 min on 2 cores.

results_dir: results/compression_helix

scenes:
  compression:
    mu: [0.3, 0.55]        # [1] the compression study's
    S_i: [0.8]             # [d] strings: its strongest spacing (0.49 and 0.47 S_c)
    rigid_S_i: []          # no rigid rings
    seeds: [1, 2]          # [1]
    helix:
      S_i: [0.8]           # pitch [d]: it stands there (the helix study's stood at 1 d)
      B: [1.66]            # [J] the helix study's stiff rod (at 0.166 it falls at 1 d)
      numerics:            # torsion at 0.1 GJ: at the standard 0.01 the helix unwinds
        torsion_stiffness_scale: 0.1   # under the plate (benchmarks/helix_compression.py)
        strain_max: 0.08   # [1] half the strings' plate travel: 7x their steps a second
