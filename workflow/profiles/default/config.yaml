# Default workflow profile (picked up automatically by snakemake).
cores: 2                 # this machine's cores; each column run takes one
rerun-incomplete: true   # a run interrupted mid-way is redone, never taken as complete
printshellcmds: false
show-failed-logs: true   # print the run's log when a job fails
