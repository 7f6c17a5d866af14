# The paper's figures, Table 1, and the small previews of docs/gallery/.


rule figure:
    """One figure of gearpipe.figures.FIGURES as PNG (200 dpi) and PDF."""
    input:
        unpack(figure_inputs),
    output:
        png="results/figures/{figure}.png",
        pdf="results/figures/{figure}.pdf",
    params:
        model=lambda w: base_model() if FIGURES[w.figure].model else {},
        version=VERSION,
    # as soon as its inputs are there, after the runs and spectra of the longest chains
    # (1000 + points): the end of the workflow waits for no figure drawn late
    priority: 1000
    log:
        "results/logs/figures/{figure}.log",
    benchmark:
        "results/benchmarks/figures/{figure}.tsv"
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
