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


# The PDF is rendered in parts, each part's chapters together as soon as their report files exist (every chapter
# starts a page, so its pages are laid out as in the whole report), while the rest of the study runs; report_pdf then
# renders the front matter alone and merges (global page numbers, contents, links, outline). A part's job has a fixed
# cost (its start, WeasyPrint's import, its own font subsets: about 3 s of a core) and renders only when its last
# chapter's files exist, so the chapters are grouped by when the DAG finishes them: the last to finish (the comparison
# reads every chapter's tables) renders alone, so that little is left to render after the study. A chapter listed
# in no part (a new one) is a part of its own.
REPORT_PART_CHAPTERS = {
    "linear": ["road", "passive", "active", "slowactive", "adjustable"],
    "simulated": ["semiactive", "best", "after", "envelope"],
    "comparison": ["compare"],
}


def _report_parts():
    listed = [chapter for chapters in REPORT_PART_CHAPTERS.values() for chapter in chapters]
    unknown = sorted(set(listed) - set(REPORT_INPUTS))
    if unknown or len(listed) != len(set(listed)):
        raise WorkflowError(f"REPORT_PART_CHAPTERS lists chapters that are not in REPORT_INPUTS ({unknown}) or a "
                            f"chapter twice: {REPORT_PART_CHAPTERS}")
    parts = {part: list(chapters) for part, chapters in REPORT_PART_CHAPTERS.items() if chapters}
    parts.update({chapter: [chapter] for chapter in REPORT_INPUTS if chapter not in listed})
    return parts


REPORT_PARTS = _report_parts()


rule report_part:
    input:
        files=lambda wildcards: [path for chapter in REPORT_PARTS[wildcards.part] for path in REPORT_INPUTS[chapter]],
        sections=lambda wildcards: [f"report/sections/{chapter}.yaml" for chapter in REPORT_PARTS[wildcards.part]],
        template="report/templates/report.html.j2",
        stylesheet="report/style.css",
    output:
        html=out("report/parts/{part}.html"),
        pdf=out("report/parts/{part}.pdf"),
        layout=out("report/parts/{part}.json"),
    wildcard_constraints:
        part="|".join(REPORT_PARTS),
    benchmark:
        bench("report_part", ["part"]),
    log:
        log_path("report_part_{part}"),
    params:
        outdir=lambda wildcards, output: str(Path(output.html).parents[2]),
        # the chapters' method texts print config values (as in report_html): every key reruns it
        config=config,
        qsusp_code=library_code("report_part.py"),
    script:
        f"{SCRIPTS}/report_part.py"


rule report_pdf:
    input:
        front=out("report/parts/front.html"),
        parts=lambda wildcards: [out(f"report/parts/{part}.pdf") for part in REPORT_PARTS],
        layouts=lambda wildcards: [out(f"report/parts/{part}.json") for part in REPORT_PARTS],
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
