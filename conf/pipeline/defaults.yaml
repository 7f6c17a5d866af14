# Snakemake settings of the pipeline (read by workflow/rules/common.smk; --configfile and
# --config override them, e.g. --config chunk_size=1 for one process per point).
#
# chunk_size: points of one experiment simulated by one job, one process (gearpipe.batch).
#   A process costs about 1.5 s to start (Python, xarray, numba, the kernel from the cache);
#   a paper run about 0.1-0.3 s of integration. Larger chunks start fewer processes; smaller
#   ones rerun less after an edit of one point and spread better over many cores.
#   Workstation (-j2 .. -j8): 126 (a sweep of 33 points is one job, the 1001-point sweep
#   eight of 125-126 points, about 11 s each here: the start-up under a fifth of a job, and
#   an even count, so that -j2, -j4 or -j8 never ends on one job alone). Cluster: a chunk
#   per SLURM job with `threads` cores, e.g. chunk_size 256 and threads 32 (each job pays a
#   Snakemake start-up and a queue wait: make it minutes long).
chunk_size: 126
# threads: points a chunk integrates at once (threads of one process; the compiled RK4
#   loop releases the GIL). 1 on a workstation, where -j N runs N chunks side by side;
#   the cores of a cluster job otherwise.
threads: 1
# on_request: experiments that `figures` and the report leave out; their targets build them
#   (snakemake -j2 results/waterfall/speed_fine.nc)
on_request: [speed_fine]
