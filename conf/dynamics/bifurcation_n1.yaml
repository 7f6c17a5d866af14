# Bifurcation diagram against the driving speed (gearpipe.bifurcation, docs/nonlinear.md):
# n1 = 200 ... 1000 r/min in 401 points (step 2 r/min), base case otherwise. Each point runs
# the same number of revolutions of the driven gear (n2 = 4 n1), so the low speeds run longest.
experiment: speed
key: model.n1
units: rpm
long_name: driving speed
values: {start: 200.0, stop: 1000.0, num: 401}
overrides: []
transient: 1.0   # s discarded (see bifurcation_gamma0.yaml)
sections: 80     # revolutions of the driven gear kept
chunks: 10       # jobs
