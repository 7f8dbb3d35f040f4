"""Rerun triggers: the library code a rule hashes is exactly the code its script runs.

Each script rule's ``qsusp_code`` parameter hashes the qsusp modules that
:func:`qsusp.provenance.library_modules` finds statically. Here that set is checked against what Python really
loads: a fresh interpreter runs the script's import statements, then the imports inside the functions of every
qsusp module loaded (they run when those functions are called), until nothing new loads. A second test edits
each core module in a copy of the workflow whose outputs are all up to date and asks Snakemake which rules it
plans.
"""

import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from conftest import HANG_GUARD_S

from qsusp.provenance import library_module_names
from workflow_copy import _RULE, _SCRIPT, descendants, params_changed, planned_rules, rule_scripts, snakemake_in, summary

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted((ROOT / "workflow" / "scripts").glob("*.py"))

#: Run in one interpreter: import the third-party packages that qsusp and the scripts import (never a qsusp
#: module), then fork one child per script, so that each child starts with no qsusp module loaded, as a fresh
#: interpreter does, without importing the scientific stack again. A child runs its script's import statements,
#: then the imports inside the functions of every qsusp module loaded (they run when those functions are called),
#: until nothing new loads, and prints one JSON line: the script and the qsusp modules loaded.
_LOADER = r"""
import ast, json, os, pathlib, sys

def imports(path):
    return [node for node in ast.walk(ast.parse(pathlib.Path(path).read_text()))
            if isinstance(node, (ast.Import, ast.ImportFrom))]

def run_imports(nodes, name, package):
    for node in nodes:
        exec(compile(ast.Module(body=[node], type_ignores=[]), name, "exec"),
             {"__name__": name, "__package__": package})

package_dir, scripts = pathlib.Path(sys.argv[1]), sys.argv[2:]
third_party = set()
for path in [*package_dir.rglob("*.py"), *scripts]:
    for node in imports(path):
        if isinstance(node, ast.Import):
            third_party.update(alias.name for alias in node.names)
        elif node.module and not node.level:
            third_party.add(node.module)
for name in sorted(third_party):
    if name.split(".")[0] not in ("qsusp", "__future__"):
        try:
            __import__(name)
        except ImportError:
            pass  # an optional package (the child then fails to import it exactly as a fresh interpreter would)
assert not [name for name in sys.modules if name.split(".")[0] == "qsusp"], "a package imported qsusp"
sys.stdout.flush()
for script in scripts:
    pid = os.fork()
    if pid == 0:
        try:
            run_imports(imports(script), "__main__", None)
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
            print(json.dumps([script, sorted(done)]))
            sys.stdout.flush()
            os._exit(0)
        except BaseException:
            import traceback
            traceback.print_exc()
            sys.stderr.flush()
            os._exit(1)
    _, status = os.waitpid(pid, 0)
    if status:
        sys.exit(f"loading the imports of {script} failed")
"""


def _environment():
    return {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg"}


@pytest.fixture(scope="session")
def loaded_modules():
    """Script name -> the qsusp modules it runs (the package's own ``__init__`` left out), measured."""
    result = subprocess.run([sys.executable, "-c", _LOADER, str(ROOT / "qsusp"), *map(str, SCRIPTS)],
                            capture_output=True, text=True, cwd=ROOT.parent, env=_environment(), timeout=HANG_GUARD_S)
    assert result.returncode == 0, result.stderr[-2000:]
    found = dict(json.loads(line) for line in result.stdout.splitlines())
    assert sorted(found) == sorted(map(str, SCRIPTS))
    return {Path(script).stem: set(modules) - {"qsusp"} for script, modules in found.items()}


@pytest.mark.workflow  # no Snakemake, but the import of every script: with the workflow tests, out of the fast suite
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


# --- which rules a dry run plans after editing a module (on conftest's finished_copy) -------------------------

#: The core modules edited, one at a time.
EDITED_MODULES = ("linear", "road", "vehicle", "models", "weighting")


@pytest.fixture(scope="module")
def module_edits(finished_copy):
    """Module -> (rules whose params changed, rules a dry run plans) after appending a comment to it in the copy.

    The two read-only Snakemake queries on one edited copy run side by side (2 cores); the edits one after the
    other, each undone before the next.
    """
    root, _ = finished_copy
    found = {}
    with ThreadPoolExecutor(max_workers=2) as pool:
        for module in EDITED_MODULES:
            source = root / "qsusp" / f"{module}.py"
            original = source.read_bytes()
            try:
                source.write_bytes(original + b"\n# an edit\n")
                changed = pool.submit(params_changed, root)
                planned = pool.submit(lambda: planned_rules(snakemake_in(root, "-n")))
                found[module] = changed.result(), planned.result()
            finally:
                source.write_bytes(original)
    return found


@pytest.mark.workflow
@pytest.mark.slow
@pytest.mark.parametrize("module", EDITED_MODULES)
def test_editing_a_module_plans_exactly_the_rules_that_run_it(finished_copy, loaded_modules, module_edits, module):
    root, outputs = finished_copy
    users = {rule for rule, script in rule_scripts(root).items() if f"qsusp.{module}" in loaded_modules[script]}
    changed, planned = module_edits[module]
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
def test_a_finished_study_reports_itself_current_and_an_edit_names_the_passive_rules(finished_copy, module_edits):
    """The README's check: on a finished study --summary shows every output ok and --list-changes code/input list
    nothing; after an edit of the one linear evaluator the passive rules show "params changed"."""
    root, _ = finished_copy
    with ThreadPoolExecutor(max_workers=2) as pool:
        statuses = pool.submit(lambda: {status for _, status in summary(root).values()})
        listed = list(pool.map(lambda change: snakemake_in(root, "--list-changes", change).stdout.split(),
                               ("code", "input")))
    assert statuses.result() == {"ok"}
    assert listed == [[], []]
    changed, _ = module_edits["linear"]
    assert {"passive_map", "passive_tables", "passive_absorber"} <= changed
