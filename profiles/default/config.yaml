# Workstation profile: Snakemake reads profiles/default/ by itself (top-level Snakefile).
#   snakemake -j2 figures
cores: all                 # -j N on the command line overrides
printshellcmds: true
show-failed-logs: true     # print the log of a failed job
rerun-incomplete: true     # a job interrupted mid-way is rerun, never trusted
keep-going: false
latency-wait: 5
