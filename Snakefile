# qsusp: reproduce the thesis's tables and figures, then the report.
#   snakemake --cores 2            everything
#   snakemake --cores 2 passive    one chapter (road, passive, active, semiactive, slowactive, adjustable, compare,
#                                  envelope)
from pathlib import Path

from qsusp.config import load_schema, validate_config


configfile: "config.yaml"


# Validated at parse time: a bad config stops snakemake before any job, touching no output.
validate_config(config, load_schema(workflow.source_path("workflow/schemas/config.schema.yaml")))


include: "workflow/rules/common.smk"


for _rules in sorted(Path(workflow.basedir, "workflow/rules").glob("*.smk")):
    if _rules.stem not in ("common", "report"):
        include: str(_rules)


include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        [path for paths in REPORT_INPUTS.values() for path in paths],
        out("report/report.html"),
        out("report/report.pdf"),
