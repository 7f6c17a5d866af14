# @package _global_
# Figure 12: spectra versus bearing clearance, gamma0 of both bearing sets together from 0 to
# 15e-6 m in steps of 5e-7 (31 runs); the paper's axis reads 0, 7.5, 15 with a 1e-6 multiplier.
#   python -m gearpipe.simulate -m experiment=clearance
sweep:
  axis: gamma0
model:
  bearing2:
    gamma0: ${model.bearing1.gamma0}  # m: both sets share the swept clearance
hydra:
  sweeper:
    params:
      model.bearing1.gamma0: 0.0e-6,0.5e-6,1.0e-6,1.5e-6,2.0e-6,2.5e-6,3.0e-6,3.5e-6,4.0e-6,4.5e-6,5.0e-6,5.5e-6,6.0e-6,6.5e-6,7.0e-6,7.5e-6,8.0e-6,8.5e-6,9.0e-6,9.5e-6,10.0e-6,10.5e-6,11.0e-6,11.5e-6,12.0e-6,12.5e-6,13.0e-6,13.5e-6,14.0e-6,14.5e-6,15.0e-6
