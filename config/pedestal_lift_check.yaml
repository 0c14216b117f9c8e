# The tall columns on a pedestal (scenes.pedestal of config.yaml) at mu = 0.55 and
# S_i = 4.5 d lifted at the paper's 20 mm/s, on the same pours (the same pour ids;
# deterministic), in a results folder of its own: does the study's 0.2 m/s lift decide
# where the loops stop? Its target is the collected dataset alone:
#   snakemake --cores 2 --configfile config/pedestal_lift_check.yaml \
#     -- results/pedestal_lift_check/pedestal.nc
# against results/pedestal.nc (docs/adaptable_forms.md).

results_dir: results/pedestal_lift_check

run:
  timeout_s: 7200          # [s] a 20 mm/s lift of a 33 cm column: ~18 s simulated

scenes:
  pedestal:
    mu: [0.55]             # [1] a line where the main study reads S_c as a value by both
                           # criteria
    S_i: [4.5]             # [d] 6 loops: 2.5 S_c by escape
    seeds: [1, 2, 3]       # [1] the study's three pours (~700 CPU-s a column)
    protocol:
      lift_speed: 0.02     # [m/s] the paper's experiments' lift
