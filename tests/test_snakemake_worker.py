"""The Snakemake worker (tests/snakemake_worker.py) answers a query as a fresh ``python -m snakemake`` would.

A dry run's job list and a ``--summary``'s rows come out in an order that depends on hashes and memory addresses
(two fresh processes differ too), so answers are compared as sorted lines, each as its sorted words, without the
lines that name the moment (date, workflow id, job timestamps).
"""

import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import snakemake_worker
from conftest import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[1]
_MOMENT = re.compile(r"^\s*(Date|Workflow ID):|^\[\w{3} \w{3} +\d+ [\d:]+ \d{4}\]$")


def _normal(text):
    return sorted(tuple(sorted(re.split(r"[\s,;]+", line))) for line in text.splitlines() if not _MOMENT.match(line))


def _subprocess(args, cwd, env=None):
    return subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=cwd, capture_output=True, text=True,
                          env=env, timeout=HANG_GUARD_S)


def test_only_commands_that_run_no_job_go_to_a_worker():
    assert snakemake_worker.runs_no_job(["--cores", "1", "-n", "passive"])
    assert snakemake_worker.runs_no_job(["--summary", "--configfile", "a.yaml"])
    assert snakemake_worker.runs_no_job(["--list-changes", "code"])
    assert snakemake_worker.runs_no_job(["--touch", "--forceall"])
    assert not snakemake_worker.runs_no_job(["--cores", "2", "passive"])
    assert not snakemake_worker.runs_no_job(["--cores", "2", "--rerun-incomplete"])
    assert not snakemake_worker.runs_no_job(["--report", "report.zip", "-n"])
    assert not snakemake_worker.runs_no_job(["--profile", "workflow/profiles/slurm", "-n"])


@pytest.mark.workflow
@pytest.mark.parametrize("query", [["-n"], ["--summary"]], ids=["dry run", "summary"])
def test_a_query_answers_as_a_subprocess_does(query):
    # (the repository's worker is shared with the other tests: the second query at the latest is its second)
    args = ["--cores", "1", "--nolock", *query]
    answered, expected = snakemake_worker.run(args, ROOT, timeout=HANG_GUARD_S), _subprocess(args, ROOT)
    assert answered.returncode == expected.returncode == 0
    assert _normal(answered.stdout) == _normal(expected.stdout)
    assert _normal(answered.stderr) == _normal(expected.stderr)


@pytest.mark.workflow
def test_a_refused_config_fails_as_in_a_subprocess(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"outdir: {tmp_path / 'out'}\nvehicle: {{body_mass: -250.0}}\n")
    args = ["--cores", "1", "--nolock", "-n", "--configfile", str(bad)]
    answered, expected = snakemake_worker.run(args, ROOT, timeout=HANG_GUARD_S), _subprocess(args, ROOT)
    assert answered.returncode == expected.returncode != 0
    assert "vehicle.body_mass" in answered.stdout + answered.stderr
    assert _normal(answered.stdout) == _normal(expected.stdout)
    assert _normal(answered.stderr) == _normal(expected.stderr)


@pytest.fixture(scope="module")
def tiny_workflow(tmp_path_factory):
    """A workflow whose Snakefile imports a package of its folder (as the project's imports qsusp), keeps a memo
    in that package's module state, reports a global left by an earlier parse, and prints its command line (one
    for the module, so that its workers serve both tests)."""
    tmp_path = tmp_path_factory.mktemp("tiny_workflow")
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "__init__.py").write_text("VALUE = 1\nMEMO = []\n")
    (tmp_path / "Snakefile").write_text(
        "import sys\n"
        "import pkg\n"
        "pkg.MEMO.append(pkg.VALUE)\n"
        "print('value', pkg.VALUE, 'memo', pkg.MEMO, 'left over', 'LEFT_OVER' in globals(), 'argv', sys.argv[1:])\n"
        "LEFT_OVER = True\n"
        "rule all:\n"
        "    output: f'out_{pkg.VALUE}.txt'\n"
        "    shell: 'touch {output}'\n")
    return tmp_path, {**os.environ, "PYTHONPATH": str(tmp_path)}


@pytest.mark.workflow
def test_queries_side_by_side_run_in_workers_of_their_own(tiny_workflow):
    root, env = tiny_workflow
    args = ["--cores", "1", "--nolock", "-n"]
    with ThreadPoolExecutor(max_workers=2) as pool:
        answers = list(pool.map(lambda _: snakemake_worker.run(args, root, env=env, timeout=HANG_GUARD_S), range(4)))
    assert all(answer.returncode == 0 and "value 1 memo [1] left over False" in answer.stdout
               for answer in answers)
    workers = [pid for (cwd, _), pids in snakemake_worker.POOL.workers().items() if cwd == str(root.resolve())
               for pid in pids]
    assert 1 <= len(workers) <= 2 and all(pid != os.getpid() for pid in workers)


@pytest.mark.workflow
def test_an_edit_between_two_queries_is_seen_by_the_second(tiny_workflow):
    """The package's new value, a memo in its module state started afresh, no global of the earlier parse, and
    each query's own command line (what ``python -m snakemake`` started afresh shows)."""
    root, env = tiny_workflow
    args = ["--cores", "1", "--nolock", "-n"]
    first = snakemake_worker.run(args, root, env=env, timeout=HANG_GUARD_S)
    assert first.returncode == 0, first.stderr
    assert f"value 1 memo [1] left over False argv {args}" in first.stdout
    assert "out_1.txt" in first.stdout
    (root / "pkg" / "__init__.py").write_text("VALUE = 22\nMEMO = []\n")  # another size: never an old .pyc
    second = snakemake_worker.run([*args, "all"], root, env=env, timeout=HANG_GUARD_S)
    assert second.returncode == 0, second.stderr
    assert f"value 22 memo [22] left over False argv {[*args, 'all']}" in second.stdout
    assert "out_22.txt" in second.stdout and "out_1.txt" not in second.stdout
