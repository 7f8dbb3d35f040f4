# qsusp: reproduce the thesis's tables and figures, then the report.
#   snakemake --cores 2            everything
#   snakemake --cores 2 passive    one chapter (road, passive, active, semiactive, slowactive, adjustable, compare,
#                                  envelope)
import sys
from pathlib import Path

from qsusp.config import load_schema, workflow_config


configfile: "config.yaml"


# Validated at parse time: a bad config (NaN, unknown or duplicate key, too much work, a dangerous outdir) stops
# snakemake before any job, touching no output. Snakemake's own reader keeps the last of two equal keys, so the
# config files are re-read through qsusp's (configfile: first, then --configfile in order, then --config).
_notes = []
_cli_files = [Path(f).absolute() for f in workflow.overwrite_configfiles]
_own_files = [] if workflow.config_settings.replace_workflow_config else [
    f for f in workflow.configfiles if Path(f).absolute() not in _cli_files]
_validated = workflow_config(_own_files, _cli_files, workflow.config_settings.config,
                             load_schema(workflow.source_path("workflow/schemas/config.schema.yaml")), notes=_notes,
                             repository=workflow.basedir)
config.clear()
config.update(_validated)
for _note in _notes:
    print(f"config: {_note}", file=sys.stderr)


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
