# Workstation profile: Snakemake reads profiles/default/ by itself (top-level Snakefile).
#   snakemake -j2 figures
# Snakemake 9 also merges this "workflow profile" into every --profile run, after the
# --profile and key by key over it (snakemake/cli.py, parse_args): a key set here would
# silently override profiles/slurm. So only keys that hold on a cluster too belong here;
# in particular no `cores:` (with `cores: all` a SLURM run caps every job's threads at the
# login node's core count, and passes that count to every job step as --cores). Give the
# cores on the command line: -j N (tests/test_profiles.py checks the merged settings).
printshellcmds: true
show-failed-logs: true     # print the log of a failed job
rerun-incomplete: true     # a job interrupted mid-way is rerun, never trusted
keep-going: false
