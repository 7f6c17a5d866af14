# The paper's figures, Table 1, and the small previews of docs/gallery/.


for _label, _names in FIGURE_JOBS.items():

    rule:
        # The figures of gearpipe.figures.FIGURES that read the same files (FIGURE_JOBS:
        # Figures 4 and 5, a 3D spectrum and its map, the schematics) as PNG (200 dpi) and
        # PDF, in one process: editing one figure's module redraws its partners too
        name:
            f"figure_{_label}"
        input:
            **figure_inputs(_names),
        output:
            figure_files(_names),
        params:
            names=list(_names),
            model=lambda w, _names=_names: (base_model() if any(FIGURES[n].model for n in _names)
                                            else {}),
            version=VERSION,
        # as soon as its inputs are there, after the runs and spectra of the longest chains
        # (1000 + points): the end of the workflow waits for no figure drawn late; the 3D
        # spectra (a waterfall's figures, 6-7 s, the longest jobs) before the other figure
        # and modal jobs (2-6 s): the longest first, so that none is left alone at the end
        priority: 1001 if any(FIGURES[n].waterfalls for n in _names) else 1000
        log:
            f"results/logs/figures/{_label}.log",
        benchmark:
            f"results/benchmarks/figures/{_label}.tsv"
        script:
            "../scripts/figure.py"


rule table1:
    """Table 1 (the parameters of the base model) as Markdown and CSV."""
    input:
        code=code_inputs("gearpipe.pipeline.table1_files"),
    output:
        md="results/tables/table1.md",
        csv="results/tables/table1.csv",
    params:
        model=lambda w: base_model(),
        version=VERSION,
    log:
        "results/logs/table1.log",
    benchmark:
        "results/benchmarks/table1.tsv"
    script:
        "../scripts/table1.py"


rule gallery:
    """Previews (under 200 kB each) of every figure beside the paper's caption, then the
    figures beyond the paper (conf/validation/beyond.yaml) beside theirs."""
    input:
        pngs=[f"results/figures/{name}.png" for name in FIGURES]
        + [f.path for f in BEYOND_FIGURES.values()],
        code=code_inputs("gearpipe.pipeline.gallery_files"),
    output:
        GALLERY_FILES,
    params:
        names=[*FIGURES, *BEYOND_FIGURES],
        captions={k: f.caption for k, f in BEYOND_FIGURES.items()},
    log:
        "results/logs/gallery.log",
    localrule: True
    script:
        "../scripts/gallery.py"
