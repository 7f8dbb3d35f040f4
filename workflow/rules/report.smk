# The report: reads results files only.


rule report_html:
    input:
        files=lambda wildcards: [path for paths in REPORT_INPUTS.values() for path in paths],
        sections=lambda wildcards: [f"report/sections/{chapter}.yaml" for chapter in REPORT_INPUTS],
        template="report/templates/report.html.j2",
        stylesheet="report/style.css",
    output:
        html=out("report/report.html"),
    log:
        log_path("report_html"),
    params:
        outdir=OUTDIR,
        chapters=list(REPORT_INPUTS),
    script:
        f"{SCRIPTS}/report_html.py"


rule report:
    input:
        out("report/report.html"),
