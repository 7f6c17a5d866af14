# Orbits and Poincare sections of the paper's runs (gearpipe.views.orbits): the orbits are
# drawn from the run files themselves; their 0.6 s kept windows hold 20-28 revolutions of the
# driven gear, too few to classify, so each configuration also runs `sections` revolutions
# after the same transient for its Poincare points.
transient: 1.0   # s (the paper's t_keep)
sections: 80     # revolutions of the driven gear (see bifurcation_gamma0.yaml)
