# Workstation profile: Snakemake reads profiles/default/ by itself (top-level Snakefile).
#   snakemake -j2 figures
cores: all                 # -j N on the command line overrides
printshellcmds: true
show-failed-logs: true     # print the log of a failed job
rerun-incomplete: true     # a job interrupted mid-way is rerun, never trusted
keep-going: false
# (no latency-wait here: Snakemake merges this profile into --profile runs key by key, and a
#  value here would override profiles/slurm's 60 s)
