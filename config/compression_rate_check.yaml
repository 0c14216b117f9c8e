# The compression study's quasi-static check: its mu = 0.3 columns at 0.5 and 0.9 S_c with
# the plate at half the speed (0.005 m/s), on the same pours (the same pour ids;
# deterministic), in a results folder of its own. Its target is the collected dataset alone:
#   snakemake --cores 2 --configfile config/compression_rate_check.yaml \
#     -- results/compression_rate_check/compression.nc
# against results/compression.nc at 0.01 m/s (docs/compression.md).

results_dir: results/compression_rate_check

scenes:
  compression:
    mu: [0.3]              # [1]
    S_i: [0.8, 1.5]        # [d] 0.49 S_c (strong, smooth) and 0.92 S_c (slipping)
    rigid_S_i: []          # strings only
    numerics:
      plate_speed: 0.005   # [m/s] half the study's
