# Run-up driver (docs/model.md, "Run-up"): the PI speed controller of speed_control with a
# set point that ramps from model.n1 to n1_end over [ramp_start, ramp_start + ramp_duration]
# along the cycloidal law (acceleration continuous, zero at both ends) and holds after; the feed-forward torque of the accelerating rigid chain
# is added to Td. Every phase (mesh, transmission error, eccentricities, cages) follows the
# reference rotation of the set point.
defaults:
  - driver_schema
  - _self_

kind: speed_control
bandwidth_Hz: 0.2        # Hz, as speed_control
damping_ratio: 0.7       # -
n1_end: 1000.0           # r/min at the end of the ramp (from model.n1)
ramp_start: 0.5          # s: the start-up transient at n1 decays first
ramp_duration: 20.0      # s: 40 (r/min)/s on average, 80 at the middle
