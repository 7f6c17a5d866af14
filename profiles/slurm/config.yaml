# SLURM cluster profile (snakemake-executor-plugin-slurm, installed from environment.lock):
#   snakemake --profile profiles/slurm figures
# Run it from the activated project venv: every job runs the same environment's
# `python -m snakemake` (the plugin submits with --export=ALL), on a shared file system.
executor: slurm
jobs: 100                  # jobs queued at once
local-cores: 1             # the cheap rules marked localrule run on the login node
latency-wait: 60           # shared file systems show a job's output late
rerun-incomplete: true
show-failed-logs: true
retries: 1
default-resources:
  mem_mb: 1000             # the largest job peaks near 0.3 GiB (README)
  runtime: 15              # minutes
  cpus_per_task: 1
  # slurm_partition: <your partition>   # uncomment, or your site's default partition is used
  # slurm_account: <your account>
# A run and its spectrum go to SLURM as one job (each job costs two Snakemake start-ups).
groups:
  simulate: point
  spectrum: point
# First status check after 2 s (the default 40 s dominates for jobs of a few seconds).
slurm-init-seconds-before-status-checks: 2
# Clusters without an accounting database (sacct fails silently there): uncomment.
# slurm-status-command: squeue
