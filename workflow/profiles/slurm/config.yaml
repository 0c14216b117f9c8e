# SLURM profile: snakemake --workflow-profile workflow/profiles/slurm [--configfile ...]
# Needs: pip install snakemake-executor-plugin-slurm. Simulations go to the scheduler
# (one job per column, each rule's `threads`/`resources` mapped by the plugin); gather, fit and
# figures run locally (rules marked `localrule: True`).
executor: slurm
jobs: 100                          # columns queued at once
latency-wait: 30                   # shared file systems lag [s]
rerun-incomplete: true
slurm-no-account: true             # clusters with accounting: drop this, pass --slurm-account
slurm-status-command: squeue       # works without slurmdbd; sacct where accounting exists
slurm-init-seconds-before-status-checks: 5
# Per-job memory, runtime and MPI tasks come from each rule's resources (the simulate
# rule's tasks = run.ranks of the config); override here per cluster, e.g.
# set-resources: {simulate: {slurm_partition: short}}
