# Shared helpers for every chapter's rules.
import os
import sys

from qsusp.provenance import canonical as _canonical

# Params compare by value: sorted keys, numbers as floats where the schema says number, so that a variant restating
# a value (road: {speed: 20.0}) or listing keys in another order reruns nothing.
config.update(_canonical(dict(config), _SCHEMA))
# The output folder with its symlinks resolved before any path is built: under a symlink's name a run shares the
# folder's records and lock. The folder must hold this config's study (its .qsusp-study.json, written by the first
# run that fills it): a run with another config stops here, before any job, unless QSUSP_FORCE_STUDY=1. Planning
# commands (dry run, --summary, --list-changes: Snakemake does not tell the Snakefile, hence the command line) only
# warn, so a variant can still be planned against the finished study.
from qsusp.errors import ConfigError as _ConfigError
from qsusp.provenance import FORCE_STUDY_VARIABLE, claim_outdir, resolved_outdir

OUTDIR = resolved_outdir(config["outdir"])
_PLANNING = any(arg in ("--dry-run", "--dryrun", "--summary", "--detailed-summary", "--list-changes", "--lc",
                        "--rulegraph", "--dag", "--filegraph", "--list-rules", "--lint", "--unlock")
                or (arg.startswith("-") and not arg.startswith("--") and set(arg[1:]) & set("nSDl"))
                for arg in sys.argv[1:])
try:
    claim_outdir(OUTDIR, config, force=os.environ.get(FORCE_STUDY_VARIABLE) == "1", record_study=not _PLANNING)
except _ConfigError as _error:
    if not _PLANNING:
        raise
    print(f"warning: {_error}", file=sys.stderr)

THESIS = "workflow/resources/thesis"
SCRIPTS = "../scripts"
#: threads of a rule that runs the numba simulator (its script passes them on through qsusp.parallel.use_threads);
#: capped by --cores, and the SLURM profile's --cpus-per-task follows them. One: these jobs also spend much of
#: their time in serial Python (searches, imports), so on 2 cores two of them side by side finish sooner than each
#: alone on both (cold thesis run 306 s against 391 s with 2); `--set-threads <rule>=N` gives a rule more
NUMBA_THREADS = 1
#: priority of the rules on the longest chain of the DAG (the designs and best designs whose tables the envelope
#: study reads, the envelope, its figures; the report waits for them): started first, the other rules fill the
#: other core around them instead of leaving the chain to run alone at the end
ENVELOPE_CHAIN = 10
#: priority of a long job off that chain whose short chain the report also waits for (the appendix's identification,
#: 15 s before its diagrams): started before the figure rules, which fill the cores at the end, instead of after them
#: with a core idle beside it
LONG_JOB = 5

# chapter key -> every file its report section reads; filled by each chapter's .smk
REPORT_INPUTS = {}


def out(path):
    """A path under the configured output directory."""
    return f"{OUTDIR}/{path}"


def log_path(rule_name):
    return f"{OUTDIR}/logs/{rule_name}.log"


def bench(rule_name, wildcards=()):
    """Benchmark file of a rule (wall time, memory), listed in the report's provenance.

    With wildcards, one file per job, ``benchmarks/<rule>/<wildcard values>.tsv``.
    """
    if wildcards:
        return f"{OUTDIR}/benchmarks/{rule_name}/" + "_".join(f"{{{name}}}" for name in wildcards) + ".tsv"
    return f"{OUTDIR}/benchmarks/{rule_name}.tsv"


def pick(section, *keys):
    """The keys of a config section that a rule reads (changing any other key of it reruns none of its jobs).

    A dotted key picks within a subsection: ``pick("best", "sws_rtol", "bounds.active")`` gives
    ``{"bounds": {"active": ...}, "sws_rtol": ...}``; keys come out sorted, as the config does.
    """
    picked = {}
    for key in sorted(keys):
        *parents, leaf = key.split(".")
        source, target = config[section], picked
        for parent in parents:
            source, target = source[parent], target.setdefault(parent, {})
        target[leaf] = source[leaf]
    return picked


# Library code as a rerun trigger. Snakemake reruns a rule when its script changes, but not when the qsusp modules
# the script runs change. Each script rule declares the parameter `qsusp_code=library_code("<script>.py")`, a hash
# of the sources of the qsusp modules its script runs: those defining the names it imports (re-exports of a package
# resolved), what they import, transitively, and nothing else (qsusp.provenance.library_modules), so a change to
# the numerics reruns exactly the rules that use them (Snakemake's "params" rerun trigger), and a fresh clone
# reruns nothing. Each module is parsed and hashed once per run, and a module's parse is kept between runs in
# .snakemake/qsusp/imports.json, keyed by its source's content (a changed module is parsed again), so that a
# no-op rerun reads the sources and their hashes but parses none; the Snakefile saves the memo after the rules.
from qsusp.provenance import ImportMemo as _ImportMemo

_PARSED_MODULES = {}
_MODULE_DIGESTS = {}
_IMPORT_MEMO = _ImportMemo(Path(".snakemake", "qsusp", "imports.json"))


def library_code(script_name):
    import qsusp
    from qsusp.provenance import code_hash, library_modules

    script = Path(workflow.basedir, "workflow", "scripts", script_name)
    return code_hash(library_modules(script, Path(qsusp.__file__).parent, _PARSED_MODULES, _IMPORT_MEMO),
                     _MODULE_DIGESTS)


def figure_outputs(chapter, names):
    """A figure rule's outputs (name -> path), each flagged report() for `snakemake --report` with the chapter as
    category and the figure's number and caption from report/sections/<chapter>.yaml as labels."""
    from qsusp.report import read_section_spec

    spec = read_section_spec(Path(workflow.basedir, "report", "sections", f"{chapter}.yaml"))
    listed = {figure["file"]: figure for figure in spec.get("figures", []) or []}
    outputs = {}
    for name in names:
        path = f"figures/{name}.png"
        figure = listed.get(path)
        outputs[name] = out(path) if figure is None else report(
            out(path), caption="../../report/snakemake/figure.rst", category=spec.get("title", chapter),
            labels={"figure": f"Fig. {figure['number']}", "caption": figure.get("caption", "")})
    return outputs
