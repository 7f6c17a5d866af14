# @package _global_
# Figure 11: spectra versus eccentricity, rho1 = 1e-6 ... 6e-6 m in steps of 5e-7 (11 runs),
# with the driven gear's eccentricity tied to it, rho2 = 10 rho1.
#   python -m gearpipe.simulate -m experiment=eccentricity
sweep:
  axis: rho1
model:
  gear2:
    rho: ${times:10,${model.gear1.rho}}  # m
hydra:
  sweeper:
    params:
      model.gear1.rho: 1.0e-6,1.5e-6,2.0e-6,2.5e-6,3.0e-6,3.5e-6,4.0e-6,4.5e-6,5.0e-6,5.5e-6,6.0e-6
