"""Rerun triggers: the library code a rule hashes is exactly the code its script runs.

Each script rule's ``qsusp_code`` parameter hashes the qsusp modules that
:func:`qsusp.provenance.library_modules` finds statically. Here that set is checked against what Python really
loads: a fresh interpreter runs the script's import statements, then the imports inside the functions of every
qsusp module loaded (they run when those functions are called), until nothing new loads. A second test edits
each core module in a copy of the workflow whose outputs are all up to date and asks Snakemake which rules it
plans.
"""

import ast
import json
import os
import re
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from qsusp.provenance import library_module_names

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted((ROOT / "workflow" / "scripts").glob("*.py"))

#: Run in a fresh interpreter: the script's imports, then the function-level imports of the loaded qsusp modules.
_LOADER = r"""
import ast, json, sys

def run_imports(nodes, name, package):
    for node in nodes:
        exec(compile(ast.Module(body=[node], type_ignores=[]), name, "exec"),
             {"__name__": name, "__package__": package})

script = sys.argv[1]
run_imports([node for node in ast.walk(ast.parse(open(script).read()))
             if isinstance(node, (ast.Import, ast.ImportFrom))], "__main__", None)
done = set()
while True:
    pending = sorted(name for name in sys.modules if name.split(".")[0] == "qsusp" and name not in done)
    if not pending:
        break
    for name in pending:
        done.add(name)
        module = sys.modules[name]
        functions = [node for node in ast.walk(ast.parse(open(module.__file__).read()))
                     if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]
        run_imports([inner for function in functions for inner in ast.walk(function)
                     if isinstance(inner, (ast.Import, ast.ImportFrom))], name, module.__package__)
print(json.dumps(sorted(done)))
"""


def _environment():
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _loaded(script):
    result = subprocess.run([sys.executable, "-c", _LOADER, str(script)], capture_output=True, text=True,
                            cwd=ROOT.parent, env=_environment(), timeout=300)
    assert result.returncode == 0, result.stderr[-2000:]
    return set(json.loads(result.stdout)) - {"qsusp"}


@pytest.fixture(scope="session")
def loaded_modules():
    """Script name -> the qsusp modules it runs (the package's own ``__init__`` left out), measured."""
    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip((script.stem for script in SCRIPTS), pool.map(_loaded, SCRIPTS)))


@pytest.mark.workflow  # 42 fresh interpreters importing the scientific stack: minutes on a shared machine
@pytest.mark.slow
def test_every_script_hashes_exactly_the_modules_it_loads(loaded_modules):
    cache = {}
    differ = {}
    for script in SCRIPTS:
        hashed = library_module_names(script, ROOT / "qsusp", cache) - {"qsusp"}
        if hashed != loaded_modules[script.stem]:
            differ[script.stem] = {"hashed only": sorted(hashed - loaded_modules[script.stem]),
                                   "loaded only": sorted(loaded_modules[script.stem] - hashed)}
    assert not differ


def test_the_package_loads_only_what_is_asked_for():
    code = ("import sys, qsusp.road\n"
            "print(sorted(m for m in sys.modules if m.startswith('qsusp')))\n"
            "from qsusp import Band\n"
            "print(sorted(m for m in sys.modules if m.startswith('qsusp')))")
    first, second = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT.parent,
                                   env=_environment(), check=True).stdout.splitlines()
    assert "qsusp.search" not in first and "qsusp.linear" not in first and "qsusp.road" in first
    assert "qsusp.linear" in second


def test_resolver_follows_lazy_exports_subpackages_and_deferred_imports(tmp_path):
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("_DEFINED_IN = {'f': 'a', 'g': 'b'}\n")
    (pkg / "a.py").write_text("from .c import x\n")
    (pkg / "b.py").write_text("import numpy\n")
    (pkg / "c.py").write_text("x = 1\n")
    (pkg / "d.py").write_text("def later():\n    from . import e\n")
    (pkg / "e.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("_DEFINED_IN = {'h': 'one'}\n")
    (pkg / "sub" / "one.py").write_text("from ..b import numpy\nif TYPE_CHECKING:\n    from .. import c\n")
    (pkg / "sub" / "two.py").write_text("from .. import d\n")
    script = tmp_path / "script.py"

    def found(text):
        script.write_text(text)
        return library_module_names(script, pkg) - {"pkg"}

    assert found("from pkg import f\n") == {"pkg.a", "pkg.c"}
    assert found("from pkg.sub import h\n") == {"pkg.sub", "pkg.sub.one", "pkg.b"}
    assert found("import pkg.sub.two as two\n") == {"pkg.sub", "pkg.sub.two", "pkg.d", "pkg.e"}
    assert found("from pkg.sub import two\n") == {"pkg.sub", "pkg.sub.two", "pkg.d", "pkg.e"}
    assert found("import pkg\nimport numpy\n") == set()


# --- which rules a dry run plans after editing a module -------------------------------------------------------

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
    result = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "--nolock", *args],
                            cwd=root, capture_output=True, text=True, timeout=600,
                            env={**os.environ, "PYTHONPATH": str(root)})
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


def descendants(root, rules):
    """The rules downstream of ``rules`` in the rule graph (they rerun because their inputs do)."""
    dot = snakemake_in(root, "--rulegraph").stdout
    names = dict(re.findall(r"^\s*(\d+)\[label = \"(\w+)\"", dot, re.M))
    edges = [(names[a], names[b]) for a, b in re.findall(r"^\s*(\d+) -> (\d+)", dot, re.M)]
    found, pending = set(), set(rules)
    while pending:
        rule = pending.pop()
        for upstream, downstream in edges:
            if upstream == rule and downstream not in found:
                found.add(downstream)
                pending.add(downstream)
    return found


@pytest.fixture(scope="session")
def finished_copy(tmp_path_factory):
    """A copy of the workflow (thesis config) whose every output is present and recorded as up to date: the
    outputs are created empty, then ``--touch --forceall`` records each job's params as Snakemake would."""
    root = tmp_path_factory.mktemp("rerun") / "repo"
    _copy_workflow(root)
    outputs = file_rules(root)
    for path in outputs:
        (root / path).parent.mkdir(parents=True, exist_ok=True)
        (root / path).touch()
    snakemake_in(root, "--touch", "--forceall")
    assert planned_rules(snakemake_in(root, "-n")) == set()
    return root, outputs


@pytest.mark.workflow
@pytest.mark.slow
@pytest.mark.parametrize("module", ["linear", "road", "vehicle", "models", "weighting"])
def test_editing_a_module_plans_exactly_the_rules_that_run_it(finished_copy, loaded_modules, module):
    root, outputs = finished_copy
    users = {rule for rule, script in rule_scripts(root).items() if f"qsusp.{module}" in loaded_modules[script]}
    source = root / "qsusp" / f"{module}.py"
    original = source.read_bytes()
    try:
        source.write_bytes(original + b"\n# an edit\n")
        changed = params_changed(root)
        planned = planned_rules(snakemake_in(root, "-n"))
    finally:
        source.write_bytes(original)
    assert changed == users
    assert users <= planned <= users | descendants(root, users)


def test_rules_running_the_numba_simulator_declare_threads_and_pass_them_on():
    """A rule declares ``threads:`` exactly when its script hands them to numba (qsusp.parallel.use_threads), and
    every script that runs the compiled simulator (directly or through a semi-active search) is one of them."""
    threaded, passing, simulating = set(), set(), set()
    for path in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        for name, body in _RULE.findall(path.read_text()):
            script = _SCRIPT.search(body)
            if script and re.search(r"^\s+threads:", body, re.M):
                threaded.add(script.group(1))
    for script in SCRIPTS:
        text = script.read_text()
        if "use_threads(snakemake.threads)" in text:
            passing.add(script.stem)
        if re.search(r"\b(simulate|simulate_history|semiactive_design_for_targets|semiactive_envelope)\(", text) or (
                "best_designs(" in text and "qsusp.search.surrogate" in library_module_names(script, ROOT / "qsusp")
                and "semiactive" in script.stem):
            simulating.add(script.stem)
    assert threaded == passing
    assert simulating <= passing


@pytest.mark.workflow
@pytest.mark.slow
def test_a_finished_study_reports_itself_current_and_an_edit_names_the_passive_rules(finished_copy):
    """The README's check: on a finished study --summary shows every output ok and --list-changes code/input list
    nothing; after an edit of the one linear evaluator the passive rules show "params changed"."""
    root, _ = finished_copy
    assert {status for _, status in summary(root).values()} == {"ok"}
    for change in ("code", "input"):
        assert snakemake_in(root, "--list-changes", change).stdout.split() == []
    source = root / "qsusp" / "linear.py"
    original = source.read_bytes()
    try:
        source.write_bytes(original + b"\n# an edit\n")
        changed = params_changed(root)
    finally:
        source.write_bytes(original)
    assert {"passive_map", "passive_tables", "passive_absorber"} <= changed
