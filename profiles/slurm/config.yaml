# SLURM cluster profile (snakemake-executor-plugin-slurm, installed from environment.lock):
#   snakemake --profile profiles/slurm figures
# Run it from the activated project venv: every job runs the same environment's
# `python -m snakemake` (the plugin submits with --export=ALL), on a shared file system.
# profiles/default (the workflow profile) is merged over this file key by key: it sets
# none of the keys below (tests/test_profiles.py).
executor: slurm
jobs: 100                  # jobs queued at once
local-cores: 1             # the Snakefile's localrules (Table 1, waterfalls, report, ...)
                           # run on the login node, one at a time
latency-wait: 60           # shared file systems show a job's output late
rerun-incomplete: true
show-failed-logs: true
printshellcmds: true
retries: 1
# No `cores:` here nor in profiles/default: unset, a job's threads are not capped by the
# login node and each job step gets `--cores all` (the CPUs of its own allocation).
default-resources:
  mem_mb: 1000             # the largest job peaks near 0.3 GiB (README)
  runtime: 15              # minutes
  # no cpus_per_task: the plugin then asks --cpus-per-task=<the job's threads>, so a chunk
  # with `threads: N` gets N CPUs (a default here would pin every job to that number)
  # slurm_partition: <your partition>   # uncomment, or your site's default partition is used
  # slurm_account: <your account>
# A chunk's runs and their spectra go to SLURM as one job (each job costs two Snakemake
# start-ups): the chunk rules carry their group (workflow/rules/simulate.smk, spectra.smk).
# First status check after 2 s (the default 40 s dominates for jobs of a few seconds).
slurm-init-seconds-before-status-checks: 2
# Clusters without an accounting database (sacct fails silently there): uncomment.
# slurm-status-command: squeue
