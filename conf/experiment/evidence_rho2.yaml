# @package _global_
# Evidence for the validation report: the base case with the driven gear's eccentricity cut
# tenfold, rho2 = rho1 = 2e-6 m. It tests whether rho2 = 2e-5 m (whose once-per-rev force at
# f2 = 33.3 Hz excites the 30 Hz lateral mode) explains the large f2 lines in y1, x2, y2 and
# the slow torsional drift of the rigid-body mode.
model:
  gear2:
    rho: 2.0e-6  # m (base 2e-5)
