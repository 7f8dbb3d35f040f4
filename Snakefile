# qsusp: reproduce the thesis's tables and figures, then the report.
#   snakemake --cores 2            everything
#   snakemake --cores 2 passive    one chapter (road, passive, active, semiactive, slowactive, adjustable, compare,
#                                  envelope)
import sys
from pathlib import Path

from snakemake.utils import min_version

from qsusp.config import load_schema, workflow_config

# the lowest Snakemake this workflow runs on (pyproject.toml's bound; the lock file pins the tested version)
min_version("9.0")


configfile: "config.yaml"


# Validated at parse time: a bad config (NaN, unknown or duplicate key, too much work, a dangerous outdir) stops
# snakemake before any job, touching no output. Snakemake's own reader keeps the last of two equal keys, so the
# config files are re-read through qsusp's (configfile: first, then --configfile in order, then --config).
_notes = []
_SCHEMA = load_schema()
_cli_files = [Path(f).absolute() for f in workflow.overwrite_configfiles]
_own_files = [] if workflow.config_settings.replace_workflow_config else [
    f for f in workflow.configfiles if Path(f).absolute() not in _cli_files]
_validated = workflow_config(_own_files, _cli_files, workflow.config_settings.config,
                             _SCHEMA, notes=_notes,
                             repository=workflow.basedir,
                             # a config validated before with the same files and code is not checked again
                             memo=Path(".snakemake", "qsusp", "config.json"))
config.clear()
config.update(_validated)
for _note in _notes:
    print(f"config: {_note}", file=sys.stderr)


# The chapters in dependency order: a rule file may use the names of the files above it (compare.smk and
# envelope.smk read best.smk's BEST_TABLES; every file common.smk's helpers and REPORT_INPUTS), and report.smk
# reads what every chapter put in REPORT_INPUTS. A new chapter's file is added here, below what it reads.
include: "workflow/rules/common.smk"
include: "workflow/rules/road.smk"
include: "workflow/rules/passive.smk"
include: "workflow/rules/active.smk"
include: "workflow/rules/semiactive.smk"
include: "workflow/rules/slowactive.smk"
include: "workflow/rules/adjustable.smk"
include: "workflow/rules/best.smk"
include: "workflow/rules/compare.smk"
include: "workflow/rules/envelope.smk"
include: "workflow/rules/after.smk"
include: "workflow/rules/report.smk"


_IMPORT_MEMO.save()  # the library modules' parsed imports, for the next run (common.smk)


rule all:
    default_target: True
    input:
        [path for paths in REPORT_INPUTS.values() for path in paths],
        out("report/report.html"),
        out("report/report.pdf"),
