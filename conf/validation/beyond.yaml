# "Beyond the paper": the registry of the sections of results/beyond.md and .html (target
# `snakemake -j2 dynamics`, rule `beyond` in workflow/rules/report.smk; docs/decisions.md D13).
# Each analysis beyond the paper contributes one section:
#   name:     key of the section (an anchor, the gallery's group)
#   title:    its heading
#   target:   how its data and figures are made (shown in the section)
#   findings: "module.function" of gearpipe, called with the `data` paths in order; returns
#             the section's Markdown lines, every number computed from those files
#   data:     result files read by `findings` (inputs of the rule: Snakemake makes them)
#   figures:  PNGs shown with their captions (also previewed in docs/gallery/)
# Paths are relative to the working directory of the pipeline. Adding a section is adding an
# entry here once the rules that make its files are in the Snakefile (see the examples at
# the end); results/report.md lists the titles and points to results/beyond.html.
sections:
  - name: mesh
    title: "Mesh stiffness and backlash: TVMS and impact regimes"
    target: "`snakemake -j2 mesh` and rule `mesh_map` (docs/model.md, \"Mesh options\")"
    findings: gearpipe.mesh_findings.findings
    data:
      - results/mesh/impact_map.nc
      - results/mesh/runs/tvms_off.nc
      - results/mesh/runs/tvms_on.nc
    figures:
      - path: results/mesh/tvms_wave.png
        caption: "Rectangular time-varying mesh stiffness against the mesh position (base
          pitches turned by gear 1), mean km and the double-contact part (contact ratio - 1)
          marked."
      - path: results/mesh/tvms_comparison.png
        caption: "Base case with the TVMS off and on: waveforms and Hann spectra of y1 and
          theta2, the mesh harmonics k fm and their sidebands k fm +- f1, f2 labelled."
      - path: results/mesh/impact_map.png
        caption: "Impact regimes of the mesh with backlash over n1 x backlash (no impact,
          single-sided, double-sided), and the time fractions apart and on the back flank."
# On main now (rules in workflow/rules/modal.smk and runup.smk); to wire them, uncomment and
# make their previews (`snakemake -j2 gallery`; tests/test_report_beyond.py checks them):
#  - name: modes
#    title: "Modes and Campbell diagram"
#    target: "rules `modal_modes`, `modal_campbell` (workflow/rules/modal.smk)"
#    findings: gearpipe.campbell.findings
#    data: [results/modal/modes.nc, results/modal/campbell.nc]
#    figures:
#      - {path: results/figures/mode_shapes.png, caption: "..."}
#      - {path: results/figures/campbell_diagram.png, caption: "..."}
#  - name: runup
#    title: "Run-up 200-1000 r/min"
#    target: "rule `runup` (workflow/rules/runup.smk)"
#    findings: gearpipe.runup.findings
#    data: [results/dynamics/runup.nc]
#    figures:
#      - {path: results/figures/runup_spectrogram.png, caption: "..."}
