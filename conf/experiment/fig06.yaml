# @package _global_
# Figures 6 and 7: the base case at a higher speed.
model:
  n1: 700.0  # driving speed (r/min); n2 = 2800 r/min
