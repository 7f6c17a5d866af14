# Adaptive 8th-order Dormand-Prince (scipy.integrate.solve_ivp): the reference route.
# Output sampled at the same instants as RK4 (every dt*save_every).
defaults:
  - rk4
  - _self_

method: dop853
rtol: 1.0e-9
atol: 1.0e-13
