# Up and down speed sweeps by natural continuation (gearpipe.continuation, docs/nonlinear.md):
# every point starts from the previous point's final state (its torsional rigid-body drift
# removed), up the speed range and then back down from the last state.
key: model.n1
units: rpm
periods: 2      # per point, whole common periods of the forcing (36 revolutions of the driven
                # gear: 1.08 s at 500 r/min), the state handed over at a whole period
measure: 1      # the last of them measures the amplitudes (peak-to-peak)
tol: 0.05       # multi-valued where the two directions differ by more than 5 % of the
                # amplitude's range over the sweep (100 times the largest difference seen
                # where the response is single-valued, 5e-4 of the range)
min_points: 3   # ... over at least 3 consecutive points (a branch that coexists with another);
                # shorter runs of differences are listed as isolated: irregular motion
names: [x1, y1, y2, xb1, yb1, xb3, yb3]
sweeps:         # name -> base experiment, its overrides, and the speeds (r/min)
  clearance_0um:
    experiment: clearance
    overrides: [model.bearing1.gamma0=0.0]
    values: {start: 200.0, stop: 1000.0, step: 20.0}
  clearance_15um:
    experiment: clearance
    overrides: [model.bearing1.gamma0=1.5e-5]
    values: {start: 200.0, stop: 1000.0, step: 20.0}
  clearance_30um:
    experiment: clearance
    overrides: [model.bearing1.gamma0=3.0e-5]
    values: {start: 200.0, stop: 1000.0, step: 20.0}
  backlash_50um:  # issue 11: the teeth separate (65 % of the time at 560 r/min)
    experiment: fig04
    overrides: [model.mesh.backlash=5.0e-5]
    values: {start: 400.0, stop: 760.0, step: 10.0}
  backlash_50um_light_load:  # issue 11 at a light load and a smaller transmission error:
    experiment: fig04         # the vibro-impact regime of Kahraman and Singh
    overrides: [model.mesh.backlash=5.0e-5, model.Td=200.0, model.mesh.e_r=5.0e-6]
    values: {start: 440.0, stop: 600.0, step: 5.0}
