# Motion classification of a Poincare section (gearpipe.classify; docs/nonlinear.md).
# Section points are scaled per coordinate by that coordinate's peak-to-peak over the kept
# window (a map: by the points' own range), so the tolerances are fractions of the vibration.
tol: 1.0e-2           # periodic with period k when |P_{i+k} - P_i| <= tol for every i and
                      # coordinate. 1 % of the vibration: 2.5e5 times the integration and
                      # sampling error of the base case (4e-8, dt against dt/2) and 10 times
                      # the drift of the constant-torque rigid-body deceleration over a
                      # 2.4 s window (<= 1e-3); docs/nonlinear.md
max_period: 40        # longest period tried (sections); the forcing of the paper's model
                      # repeats every 36 revolutions of the driven gear (f3 = 56/9 f1)
min_repeats: 2        # a period k needs >= min_repeats * k sections (each point seen twice)
min_sections: 80      # below this many sections, a section that is not periodic with a
                      # period <= n/min_repeats is "unresolved"
lines: 4              # the quasi-periodic test: the share of the section sequence's power
line_halfwidth: 2     # (Hann window, mean removed) in the `lines` strongest spectral peaks,
                      # each +- line_halfwidth bins (the Hann main lobe)
quasi_periodic_min: 0.9   # share >= this: discrete spectrum, quasi-periodic
chaotic_max: 0.8          # share <= this: broadband spectrum, chaotic; between: unresolved
                          # (white noise: 0.5 at 80 sections, the logistic map at r = 4:
                          # 0.55-0.75; an irrational rotation with 3 harmonics: 0.9995)
