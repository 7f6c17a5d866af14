# Modes and Campbell diagram (gearpipe.modal, gearpipe.campbell; docs/model.md, "Modes and
# Campbell diagram"). Read by the rules of workflow/rules/modal.smk; not a Hydra group.
modes:
  cage_angles: 24            # grid points per bearing set over one ball pass of its cage
  #                            (2 pi/Nb): 24 x 24 pairs of cage angles
  name_energy_fraction: 0.6  # a mode is named by its largest coordinate groups until they
  #                            hold this share of its energy (half kinetic, half strain)
  name_max_parts: 2          # at most this many groups in a name
campbell:
  n1_min: 200.0              # driving speed range (r/min)
  n1_max: 1000.0
  n1_points: 161             # grid of the diagram (the crossings are solved exactly)
  excitations:               # excitation lines (gearpipe.params.Derived) and their low
  #                            harmonic orders
    f1: [1, 2]
    f2: [1, 2]
    f3: [1, 2]
    f4: [1, 2]
    fm: [1, 2]
  speed_check_points: 5      # n1 values at which the modes are recomputed from the model
  #                            to show the bands do not depend on the speed
  crossing_tolerance: 0.1    # crossing_for: a crossing explains a sweep peak within this
  #                            relative distance in n1 (or inside the band's n1 interval)
figure:
  frequency_min_Hz: 5.0      # frequency axis of the Campbell diagram (log scale)
  frequency_max_Hz: 4000.0
