# @package _global_
# Figures 9 and 10: the base case with both eccentricities doubled.
model:
  gear1:
    rho: 4.0e-6  # m
  gear2:
    rho: 4.0e-5  # m
