# qsusp: reproduce the thesis's tables and figures, then the report.
#   snakemake --cores 2            everything
#   snakemake --cores 2 passive    one chapter (road, passive, active, semiactive, slowactive, adjustable, compare,
#                                  envelope)
import sys
from pathlib import Path

from snakemake.utils import min_version

from qsusp.config import load_schema, validate_config

# the lowest Snakemake this workflow runs on (pyproject.toml's bound; the lock file pins the tested version)
min_version("9.0")


configfile: "config.yaml"


# Validated at parse time: a bad config (NaN, unknown key, too much work, unwritable outdir) stops snakemake before
# any job, touching no output. Numbers YAML 1.1 reads as text (1.0e6) are read as numbers, with a note.
_notes = []
_SCHEMA = load_schema()
config.update(validate_config(config, _SCHEMA,
                              notes=_notes))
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
