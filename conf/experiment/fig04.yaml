# @package _global_
# Figures 4 and 5: the base case of Table 1 (n1 = 500 r/min, rho1 = 2e-6 m, rho2 = 2e-5 m).
# Nothing to change: the experiment is the base model itself.
