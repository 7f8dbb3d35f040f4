# The report: reads results files only (tables, figures, json, and the rules' benchmark files).
import sys

from snakemake.io import ReportObject as _ReportObject, flag as _flag

from qsusp.report import read_section_spec as _read_section_spec


rule report_html:
    input:
        files=lambda wildcards: [path for paths in REPORT_INPUTS.values() for path in paths],
        sections=lambda wildcards: [f"report/sections/{chapter}.yaml" for chapter in REPORT_INPUTS],
        template="report/templates/report.html.j2",
        stylesheet="report/style.css",
    output:
        html=out("report/report.html"),
    benchmark:
        bench("report_html"),
    log:
        log_path("report_html"),
    params:
        outdir=OUTDIR,
        chapters=list(REPORT_INPUTS),
        benchmarks=out("benchmarks"),
        rules=lambda wildcards: BENCHMARKED_RULES,
    script:
        f"{SCRIPTS}/report_html.py"


rule report_pdf:
    input:
        html=out("report/report.html"),
        files=lambda wildcards: [path for paths in REPORT_INPUTS.values() for path in paths],
    output:
        pdf=out("report/report.pdf"),
    benchmark:
        bench("report_pdf"),
    log:
        log_path("report_pdf"),
    script:
        f"{SCRIPTS}/report_pdf.py"


rule report:
    input:
        out("report/report.html"),
        out("report/report.pdf"),


# Central passes over every rule defined so far (all chapters are included before this file).
# 1. Run times: each rule that runs code declares `benchmark: bench("<rule>")`; the report's provenance lists them.
BENCHMARKED_RULES = [_rule.name for _rule in workflow.rules if not _rule.norun]
_unbenchmarked = [_rule.name for _rule in workflow.rules if not _rule.norun and _rule.benchmark is None]
if _unbenchmarked:
    raise WorkflowError(f"rules without a benchmark: directive (add bench(\"<rule>\")): {_unbenchmarked}")


# 2. `snakemake --report`: every figure a report section lists is flagged report(), with the chapter as
#    category and the thesis's figure number and caption as labels, so the chapter files need no edits.
def _figure_flags():
    flags = {}
    for chapter in REPORT_INPUTS:
        section = Path(workflow.basedir, "report", "sections", f"{chapter}.yaml")
        if not section.exists():  # report_html then stops on the missing input
            continue
        spec = _read_section_spec(section)
        for figure in spec.get("figures", []) or []:
            flags[out(figure["file"])] = _ReportObject(
                caption=workflow.current_basedir.join("../../report/snakemake/figure.rst"),
                category=spec.get("title", chapter), subcategory=None,
                labels={"figure": f"Fig. {figure['number']}", "caption": figure.get("caption", "")},
                patterns=[], htmlindex=None)
    return flags


def _flag_figures():
    flags = _figure_flags()
    for rule_ in list(workflow.rules):
        for file_ in rule_.output:
            if str(file_) in flags and "report" not in file_.flags:
                # IOFile keeps its flags on the string it wraps; what report(path, ...) in the rule would do
                file_._file = _flag(file_._file, "report", flags[str(file_)])


try:
    _flag_figures()
except Exception as _error:  # noqa: BLE001  (a failure only leaves snakemake --report without figures)
    print(f"qsusp: figures not flagged for snakemake --report: {_error!r}", file=sys.stderr)


# 3. Library code as a rerun trigger. Snakemake reruns a rule when its script changes, but not when the qsusp
#    modules the script imports change. Each script rule gets a parameter `qsusp_code`: a hash of the sources of
#    the modules its script uses (from its import statements, transitively), so a change to the numerics reruns
#    exactly the rules that use them (Snakemake's "params" trigger), and a fresh clone reruns nothing.
def _add_library_trigger():
    import qsusp as _qsusp
    from qsusp.provenance import code_hash, library_modules

    package, parsed = Path(_qsusp.__file__).parent, {}
    for rule_ in list(workflow.rules):
        if not rule_.script or "qsusp_code" in rule_.params._names:
            continue
        script = Path(rule_.basedir.get_path_or_uri(secret_free=True), rule_.script)
        if script.exists():
            rule_.set_params(qsusp_code=code_hash(library_modules(script, package, parsed)))


try:
    _add_library_trigger()
except Exception as _error:  # noqa: BLE001  (a failure only loses the trigger)
    print(f"qsusp: library changes will not rerun rules: {_error!r}", file=sys.stderr)
