# Shared helpers for every chapter's rules.
OUTDIR = config["outdir"]
THESIS = "workflow/resources/thesis"
SCRIPTS = "../scripts"

# chapter key -> every file its report section reads; filled by each chapter's .smk
REPORT_INPUTS = {}


def out(path):
    """A path under the configured output directory."""
    return f"{OUTDIR}/{path}"


def log_path(rule_name):
    return f"{OUTDIR}/logs/{rule_name}.log"


def bench(rule_name, wildcards=()):
    """Benchmark file of a rule (wall time, memory), listed in the report's provenance.

    A rule with wildcards gets one file per job: ``benchmarks/<rule>/<wildcard values>.tsv``.
    """
    if wildcards:
        return f"{OUTDIR}/benchmarks/{rule_name}/" + "_".join(f"{{{name}}}" for name in wildcards) + ".tsv"
    return f"{OUTDIR}/benchmarks/{rule_name}.tsv"
