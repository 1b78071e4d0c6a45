rule scorecard:
    input:
        metrics=expand("results/metrics/{target}.json", target=TARGETS),
        claims=str(BASE / "workflow" / "paper_values.yaml"),
        protocols=expand("results/sensitivity/points/{variant}.json", variant=PROTOCOLS),
        src=sources("scorecard.py"),
    output:
        csv="results/scorecard.csv",
        md="results/scorecard.md",
    log:
        "results/logs/scorecard.log",
    benchmark:
        "results/benchmarks/scorecard.tsv"
    script:
        "../scripts/scorecard.py"


rule report_section:
    input:
        notebook=str(BASE / "notebooks" / "{section}.py"),
        metrics=lambda w: [f"results/metrics/{t}.json" for t in REPORT_SECTIONS[w.section]],
        figures=lambda w: [f"results/figures/{t}.png" for t in REPORT_SECTIONS[w.section]],
        scorecard="results/scorecard.csv",
        scorecard_md="results/scorecard.md",
        src=lambda w: sorted(set(provenance.sources(BASE / "notebooks" / f"{w.section}.py")) | set(REPORT_SRC)),
        extra=lambda w: (["results/sensitivity/ranking.md", "results/figures/sensitivity_dt.png"] if w.section == "sensitivity" else [])
        + [f for t in REPORT_SECTIONS[w.section] for f in target_extra_outputs(t)],
    output:
        ipynb="results/reports/{section}.ipynb",
        html="results/reports/{section}.html",
    log:
        "results/logs/report/{section}.log",
    benchmark:
        "results/benchmarks/report/{section}.tsv"
    wildcard_constraints:
        section="|".join(REPORT_SECTIONS),
    params:
        targets=lambda w: ",".join(REPORT_SECTIONS[w.section]),
        root=lambda w: str(Path("results").resolve()),
    script:
        "../scripts/report_section.py"


rule report_index:
    input:
        html=expand("results/reports/{section}.html", section=REPORT_SECTIONS),
        scorecard="results/scorecard.md",
        scorecard_csv="results/scorecard.csv",
        figures=expand("results/figures/{target}.png", target=TARGETS),
        movies=[f for t in TARGETS for f in target_extra_outputs(t)],
        src=sources("report_index.py"),
    output:
        "results/reports/index.html",
    log:
        "results/logs/report/index.log",
    benchmark:
        "results/benchmarks/report/index.tsv"
    params:
        sections=REPORT_SECTIONS,
        captions=CAPTIONS,
    script:
        "../scripts/report_index.py"
