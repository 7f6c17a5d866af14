# One-sided amplitude spectra of the kept window (t_keep <= t < t_end).
defaults:
  - spectrum_schema
  - _self_

window: hann    # hann | boxcar | flattop; amplitudes corrected by the window's coherent gain
detrend: true   # subtract the mean first; the mean is kept as <name>_mean
