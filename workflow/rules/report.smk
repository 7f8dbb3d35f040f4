# The report: reads results files only (tables, figures, json, and the rules' benchmark files).
# Figures are flagged report() in their rules' outputs (figure_outputs in common.smk); every script rule declares
# its library-code parameter (library_code in common.smk).


rule report_html:
    input:
        files=lambda wildcards: [path for paths in REPORT_INPUTS.values() for path in paths],
        sections=lambda wildcards: [f"report/sections/{chapter}.yaml" for chapter in REPORT_INPUTS],
        template="report/templates/report.html.j2",
        stylesheet="report/style.css",
    output:
        html=out("report/report.html"),
        # everything of report.html but the chapters, for the PDF's merge (report_pdf)
        front=out("report/parts/front.html"),
    benchmark:
        bench("report_html"),
    log:
        log_path("report_html"),
    params:
        outdir=lambda wildcards, output: str(Path(output.html).parents[1]),
        chapters=list(REPORT_INPUTS),
        benchmarks=out("benchmarks"),
        rules=lambda wildcards: BENCHMARKED_RULES,
        # the report prints the whole config (and its hash) and the method texts its values: every key reruns it
        config=config,
        qsusp_code=library_code("report_html.py"),
    script:
        f"{SCRIPTS}/report_html.py"


# The PDF is rendered per chapter, each part as soon as its chapter's report files exist (every chapter starts a
# page, so its pages are laid out as in the whole report), while the rest of the study runs; report_pdf then renders
# the front matter alone and merges (global page numbers, contents, links, outline).
rule report_part:
    input:
        files=lambda wildcards: REPORT_INPUTS[wildcards.chapter],
        section="report/sections/{chapter}.yaml",
        template="report/templates/report.html.j2",
        stylesheet="report/style.css",
    output:
        html=out("report/parts/{chapter}.html"),
        pdf=out("report/parts/{chapter}.pdf"),
        layout=out("report/parts/{chapter}.json"),
    wildcard_constraints:
        chapter="|".join(REPORT_INPUTS),
    benchmark:
        bench("report_part", ["chapter"]),
    log:
        log_path("report_part_{chapter}"),
    params:
        outdir=lambda wildcards, output: str(Path(output.html).parents[2]),
        # the chapter's method text prints config values (as in report_html): every key reruns it
        config=config,
        qsusp_code=library_code("report_part.py"),
    script:
        f"{SCRIPTS}/report_part.py"


rule report_pdf:
    input:
        front=out("report/parts/front.html"),
        parts=lambda wildcards: [out(f"report/parts/{chapter}.pdf") for chapter in REPORT_INPUTS],
        layouts=lambda wildcards: [out(f"report/parts/{chapter}.json") for chapter in REPORT_INPUTS],
        stylesheet="report/style.css",
        # its hash is the PDF's identifier
        html=out("report/report.html"),
    output:
        pdf=out("report/report.pdf"),
    benchmark:
        bench("report_pdf"),
    log:
        log_path("report_pdf"),
    params:
        qsusp_code=library_code("report_pdf.py"),
    script:
        f"{SCRIPTS}/report_pdf.py"


# Every file the report shows is a target of its own, so `snakemake report` restores a deleted figure or table
# (Snakemake does not rebuild a missing input of an up-to-date output), and the report is then rebuilt from it.
rule report:
    input:
        lambda wildcards: [path for paths in REPORT_INPUTS.values() for path in paths],
        out("report/report.html"),
        out("report/report.pdf"),


# Central passes over every rule defined so far (all chapters are included before this file).
# 1. Run times: each rule that runs code declares `benchmark: bench("<rule>")`; the report's provenance lists them.
BENCHMARKED_RULES = [_rule.name for _rule in workflow.rules if not _rule.norun]
_unbenchmarked = [_rule.name for _rule in workflow.rules if not _rule.norun and _rule.benchmark is None]
if _unbenchmarked:
    raise WorkflowError(f"rules without a benchmark: directive (add bench(\"<rule>\")): {_unbenchmarked}")
# 2. Library code: each script rule declares `qsusp_code=library_code("<script>.py")` among its params.
_untriggered = [_rule.name for _rule in workflow.rules if _rule.script and "qsusp_code" not in dict(_rule.params.items())]
if _untriggered:
    raise WorkflowError(f"script rules without qsusp_code=library_code(...) in params: {_untriggered}")
