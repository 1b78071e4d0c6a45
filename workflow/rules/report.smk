rule scorecard:
    """The scorecard of the active root (results/, or a scenario's folder under --config scenario=NAME)."""
    input:
        f"{P.active}/scorecard.csv",
        f"{P.active}/scorecard.md",


rule scorecard_table:
    """Every claim of the paper against the metrics of one root (results/ or a scenario's folder);
    results/'s also carries the sensitivity study's protocol columns and, where asked for
    (compare_scenarios), a column per named scenario from that scenario's own build.  A target outside
    all_figures is read once it has been built (its beyond-the-paper rows say how to build it until then)."""
    input:
        metrics=lambda w: [f"{w.root}/metrics/{t}.json" for t in P.figure_targets + P.optional_built(w.root)],
        claims=str(P.base / "workflow" / "paper_values.yaml"),
        protocols=lambda w: (expand("results/sensitivity/points/{variant}.json", variant=P.layout.sens_protocols) if w.root == P.default_root else []),
        scenarios=lambda w: [f"{r}/metrics/{t}.json" for r in P.scenario_roots_built(w.root) for t in P.figure_targets],
        src=P.sources("scorecard.py"),
    output:
        csv="{root}/scorecard.csv",
        md="{root}/scorecard.md",
    log:
        "{root}/logs/scorecard.log",
    benchmark:
        "{root}/benchmarks/scorecard.tsv"
    wildcard_constraints:
        root=P.root_re,
    params:
        reading=lambda w: P.reading(w.root),
        scenarios=lambda w: {P.scenario_of[r]: [f"{r}/metrics/{t}.json" for t in P.figure_targets] for r in P.scenario_roots_built(w.root)},
    script:
        "../scripts/scorecard.py"


rule report_section:
    input:
        notebook=str(P.base / "notebooks" / "{section}.py"),
        metrics=lambda w: [f"{w.root}/metrics/{t}.json" for t in P.report_sections[w.section]],
        figures=lambda w: [f"{w.root}/figures/{t}{x}.png" for t in P.report_sections[w.section] for x in ("", "_si") if not x or P.has_supplement(t)],
        scorecard="{root}/scorecard.csv",
        scorecard_md="{root}/scorecard.md",
        src=lambda w: P.notebook_src(w.section),
        extra=lambda w: (["results/sensitivity/ranking.md", "results/figures/sensitivity_dt.png"] if w.section == "sensitivity" else [])
        + [f for t in P.report_sections[w.section] for f in P.target_extra_outputs(t, w.root)],
    output:
        ipynb="{root}/reports/{section}.ipynb",
        html="{root}/reports/{section}.html",
    log:
        "{root}/logs/report/{section}.log",
    benchmark:
        "{root}/benchmarks/report/{section}.tsv"
    wildcard_constraints:
        section="|".join(P.report_sections),
        root=P.root_re,
    params:
        targets=lambda w: ",".join(P.report_sections[w.section]),
        root=lambda w: str(Path(w.root).resolve()),
    script:
        "../scripts/report_section.py"


rule report_index:
    input:
        html=lambda w: [f"{w.root}/reports/{s}.html" for s in P.sections_of(w.root)],
        scorecard="{root}/scorecard.md",
        scorecard_csv="{root}/scorecard.csv",
        figures=lambda w: [f"{w.root}/figures/{t}.png" for t in P.figure_targets],
        movies=lambda w: [f for t in P.figure_targets for f in P.target_extra_outputs(t, w.root)],
        article="{root}/reports/article.md",  # its abstract heads the page (issue 49)
        questions="{root}/reports/questions.html",  # linked from the page
        src=P.sources("report_index.py"),
    output:
        "{root}/reports/index.html",
    log:
        "{root}/logs/report/index.log",
    benchmark:
        "{root}/benchmarks/report/index.tsv"
    wildcard_constraints:
        root=P.root_re,
    params:
        sections=lambda w: P.sections_of(w.root),
        captions=lambda w: P.captions[w.root],
        reading=lambda w: P.reading(w.root),
        # the scenarios built so far (their scorecards, read when this page is written; not inputs:
        # building a scenario does not rebuild results/'s page, the next build of it lists it)
        scenarios=lambda w: f"{P.default_root}/scenarios" if w.root == P.default_root else "",
    script:
        "../scripts/report_index.py"


rule article:
    """The replication article (replicate.article): every number from this root's results; Markdown, HTML and the
    questions for the authors (the PDF is rule article_pdf's, so that a failed typesetting loses none of these)."""
    input:
        scorecard="{root}/scorecard.csv",
        metrics=lambda w: [f"{w.root}/metrics/{t}.json" for t in P.figure_targets],
        sensitivity=lambda w: ["results/metrics/sensitivity.json"] if w.root == P.default_root else [],
        figures=lambda w: [f"{w.root}/figures/{t}.png" for t in P.figure_targets],
        templates=sorted(str(f) for f in (P.base / "workflow" / "article").glob("*.j2")),
        config=str(P.base / "config.yaml"),  # the choices' reasons are its comments (replicate.rescience)
        records=lambda w: [f for f in P.readings_records if w.root == P.default_root and os.path.exists(f)],
        # the build's own check of the committed record (rule record_check): what lets the article take it
        # after a change that kept its numbers, with no hand step (replicate.records.record.choose)
        record_check=lambda w: ["results/readings/record_check.json"] if w.root == P.default_root else [],
        src=P.sources("article.py"),
    output:
        md="{root}/reports/article.md",
        html="{root}/reports/article.html",
        questions_md="{root}/reports/questions.md",  # the questions for the authors (issue 49)
        questions_html="{root}/reports/questions.html",
    log:
        "{root}/logs/report/article.log",
    benchmark:
        "{root}/benchmarks/report/article.tsv"
    wildcard_constraints:
        root=P.root_re,
    params:
        root=lambda w: w.root,
        # the whole config: the record's family part is fingerprinted by all of it (replicate.records.record)
        cfg=lambda w: P.cfgs[w.root],
        targets=P.figure_targets,
        with_readings=lambda w: w.root == P.default_root,
    script:
        "../scripts/article.py"


rule article_pdf:
    """The article's PDF (replicate.typeset, the typst wheel) from its Markdown and the figures it shows."""
    input:
        md="{root}/reports/article.md",
        figures=lambda w: [f"{w.root}/figures/{t}.png" for t in P.figure_targets],
        src=P.sources("article_pdf.py"),
    output:
        pdf="{root}/reports/article.pdf",
        typ="{root}/reports/article.typ",
    log:
        "{root}/logs/report/article_pdf.log",
    benchmark:
        "{root}/benchmarks/report/article_pdf.tsv"
    wildcard_constraints:
        root=P.root_re,
    params:
        root=lambda w: w.root,
    script:
        "../scripts/article_pdf.py"


rule scenario_overrides:
    """What a scenario's folder was built from (issue 52): its leaves that differ from config.yaml, as an override
    file (build it again: --configfile results/scenarios/NAME/overrides.yaml --config scenario=NAME)."""
    input:
        src=P.sources("scenario_overrides.py"),
    output:
        "{root}/overrides.yaml",
    log:
        "{root}/logs/report/overrides.log",
    benchmark:
        "{root}/benchmarks/report/overrides.tsv"
    wildcard_constraints:
        root=P.scenario_roots_re,
    params:
        overrides=lambda w: P.overrides_of(w.root),
        layers=lambda w: "; ".join(P.scen.announced) if w.root == P.active else f"declared scenario {P.scenario_of[w.root]}",
    script:
        "../scripts/scenario_overrides.py"
