# @package _global_
# Figure 8: spectra versus driving speed, n1 = 200 ... 1000 r/min in steps of 25 (33 runs);
# gear 2 turns at n2 = 4 n1.
#   python -m gearpipe.simulate -m experiment=speed
sweep:
  axis: n1
hydra:
  sweeper:
    params:
      model.n1: range(200,1001,25)  # r/min
