"""A copy of the workflow whose outputs are all recorded as up to date, and the Snakemake queries run on it.

The rerun-trigger and key-matrix tests ask Snakemake which rules a change would rerun (``--summary``'s
"params changed", a dry run's job table) without running any job: the copy's outputs are empty files that
``--touch --forceall`` records with the params each job would have (conftest's ``finished_copy`` fixture).
"""

import os
import re
import shutil
from functools import lru_cache
from pathlib import Path

import snakemake_worker
from conftest import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[1]

_RULE = re.compile(r"^rule (\w+):(.*?)(?=^rule |^use rule |\Z)", re.M | re.S)
_USE_RULE = re.compile(r"^use rule (\w+) as (\w+)", re.M)
_SCRIPT = re.compile(r"\{SCRIPTS\}/(\w+)\.py")


def rule_scripts(root=ROOT):
    """Rule name -> its script's name, read from the rule files (``use rule a as b`` runs a's script)."""
    found, derived = {}, []
    for path in sorted((root / "workflow" / "rules").glob("*.smk")):
        text = path.read_text()
        for name, body in _RULE.findall(text):
            script = _SCRIPT.search(body)
            if script:
                found[name] = script.group(1)
        derived += _USE_RULE.findall(text)
    for parent, name in derived:
        if parent in found:
            found[name] = found[parent]
    return found


def _copy_workflow(target):
    ignore = shutil.ignore_patterns(".git", ".snakemake", "results", ".venv*", "tests", "__pycache__", "*.egg-info")
    shutil.copytree(ROOT, target, ignore=ignore)


def snakemake_in(root, *args):
    """Run Snakemake in ``root`` (its own qsusp on the path) without a lock; the result, which must succeed.

    A query that runs no job (all of those here) is answered by one of :mod:`snakemake_worker`'s processes.
    """
    result = snakemake_worker.run(["--cores", "1", "--nolock", *args], root,
                                  env={**os.environ, "PYTHONPATH": str(root)}, timeout=HANG_GUARD_S)
    assert result.returncode == 0, result.stderr[-3000:]
    return result


def planned_rules(result):
    """Rules of a dry run's job table (empty when there is nothing to do)."""
    text = result.stdout + result.stderr
    if "Nothing to be done" in text:
        return set()
    table = text.split("Job stats:")[1].split("total")[0].splitlines()[3:]
    return {line.split()[0] for line in table if line.strip()} - {"all"}


def summary(root, *args):
    """Output file -> (its rule, its status) from ``snakemake --summary``."""
    lines = snakemake_in(root, "--summary", *args).stdout.splitlines()
    header = lines[0].split("\t")
    rows = (line.split("\t") for line in lines[1:])
    return {fields[0]: (fields[header.index("rule")], fields[header.index("status")]) for fields in rows if fields}


def file_rules(root):
    """Output file -> the rule that writes it."""
    return {path: rule for path, (rule, _) in summary(root).items()}


def params_changed(root, *args):
    """The rules whose params differ from those recorded with their outputs.

    (``--summary``'s status, not ``--list-changes params``: Snakemake 9.27 lists every recorded output there, changed
    or not, as its ParamsChange iterates its files even when it holds no change.)
    """
    return {rule for rule, status in summary(root, *args).values() if status == "params changed"}


@lru_cache
def rule_edges(root):
    """(upstream, downstream) rule pairs of the copy's rule graph (asked once: no edit of a module changes it)."""
    dot = snakemake_in(root, "--rulegraph").stdout
    names = dict(re.findall(r"^\s*(\d+)\[label = \"(\w+)\"", dot, re.M))
    return tuple((names[a], names[b]) for a, b in re.findall(r"^\s*(\d+) -> (\d+)", dot, re.M))


def descendants(root, rules):
    """The rules downstream of ``rules`` in the rule graph (they rerun because their inputs do)."""
    edges = rule_edges(root)
    found, pending = set(), set(rules)
    while pending:
        rule = pending.pop()
        for upstream, downstream in edges:
            if upstream == rule and downstream not in found:
                found.add(downstream)
                pending.add(downstream)
    return found
