# The run-up of gearpipe.runup (docs/model.md, "Run-up"; snakemake -j2 dynamics):
# the base model (conf/model) driven by model/driver=speed_ramp, 200 -> 1000 r/min in 20 s.
overrides:              # Hydra overrides of the run (after them, the pipeline's own)
  - model/driver=speed_ramp
  - model.n1=200
  - solver.t_end=20.5
  - solver.t_keep=0.5     # stored from the start of the ramp
  - solver.save_every=10  # 5 kHz sampling: Nyquist 2.5 kHz above fm at 1000 r/min (1667 Hz)
signals: [y1, yb1]      # the spectrograms: gear 1 and bearing 1 along the line of action
stft:
  window_s: 0.25        # Hann window length (s): see docs/model.md, "Run-up" (analysis)
  overlap: 0.75         # fraction of a window shared by neighbouring frames (-)
f_max_Hz: 2000.0        # highest frequency kept in the spectrogram (Hz)
prominence_dB: 6.0      # a resonance passage: a peak of an order's amplitude against speed
                        # standing this far above its surroundings (a factor 2 in amplitude)
min_width_windows: 3    # ... and lasting, at half that prominence, at least this many window
                        # lengths of speed travel (3 x 10 r/min): narrower bumps are beats
                        # with neighbouring lines, inside the window's own smoothing
