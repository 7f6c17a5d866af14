# Bifurcation diagram against the bearing clearance (gearpipe.bifurcation, docs/nonlinear.md):
# gamma0 of both bearing sets together (the composition of experiment `clearance`) from 0 to
# 30 um in 201 points, at the base case otherwise (n1 = 500 r/min).
experiment: clearance
key: model.bearing1.gamma0
units: m
long_name: radial clearance of both bearing sets
values: {start: 0.0, stop: 3.0e-5, num: 201}
overrides: []
transient: 1.0   # s discarded: the paper's t_keep (the slowest vibration mode, 29.6 Hz, has
                 # decayed there: the period-36 return error of x1 is 3e-5 of its amplitude)
sections: 80     # revolutions of the driven gear kept: a period up to 40 is seen twice, the
                 # 36 of the forcing (f3 = 56/9 f1) among them
chunks: 6        # jobs
