# @package _global_
# A fine speed sweep: n1 = 200 ... 1000 r/min in 1001 points (steps of 0.8 r/min), the base
# model otherwise. Summary storage (gearpipe.storage): each point keeps its Poincare section
# and the mean, rms and peak-to-peak of every coordinate (results/runs/speed_fine/), its
# spectra are kept once, in the waterfall (float32):
#   snakemake -j2 results/waterfall/speed_fine.nc
sweep:
  axis: n1
  store: summary  # full: every time series, about 1.8 MB a point
hydra:
  sweeper:
    params:
      model.n1: range(200,1000.4,0.8)  # r/min
