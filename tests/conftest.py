"""Shared fixtures: the published tables and ONE reduced whole study that every workflow contract test reads.

Markers (registered in pyproject.toml): ``workflow`` for every test that runs Snakemake (``-m "not workflow"`` is
the fast suite), ``slow`` for library tests of several seconds, ``slurm`` for the real-SLURM run. A subprocess
timeout here is a guard against a hung run (an hour), never a speed check: a slow machine must not fail a test.

The reduced whole study starts in the background as soon as the session knows it will need it (after collection),
and the test modules that read it run last: the other tests run meanwhile on the cores its Snakemake run leaves
idle (its rules' chain is longer than two cores can fill), instead of after it.
"""

import inspect
import os
import signal
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
import snakemake_worker
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
THESIS_TABLES = ROOT / "workflow" / "resources" / "thesis"
#: the reduced whole study's overrides of config.yaml (another car, fewer points; see the file's header)
REDUCED_STUDY = ROOT / "tests" / "reduced_study.yaml"
#: seconds after which a Snakemake subprocess is taken to hang (a guard, not a speed check)
HANG_GUARD_S = 3600


def snakemake(configs, *args, cwd=ROOT, cores=2, lock=False):
    """Run Snakemake on the workflow with ``configs`` merged over config.yaml, in order.

    Parameters
    ----------
    configs : path or sequence of paths
        Config files given to ``--configfile`` (each merged over the previous).
    *args : str
        Targets and options (they go before ``--configfile``, which takes several values).
    cwd : path
        Working directory (the workflow's root, or a private copy of it).
    cores : int
        ``--cores``.
    lock : bool
        Use Snakemake's directory lock (without it, ``--nolock``, so tests may read one study side by side).

    Returns
    -------
    subprocess.CompletedProcess
        With text ``stdout`` and ``stderr``.
    """
    configs = [configs] if isinstance(configs, (str, Path)) else list(configs)
    args = ["--cores", str(cores), *([] if lock else ["--nolock"]), *args, "--configfile", *map(str, configs)]
    return snakemake_worker.run(args, cwd, timeout=HANG_GUARD_S)  # a worker answers it if it runs no job


def merged(base, changes):
    """``base`` with ``changes`` merged in recursively, as Snakemake merges ``--configfile`` files.

    Parameters
    ----------
    base, changes : dict

    Returns
    -------
    dict
        A new dict; mappings are merged key by key, any other value of ``changes`` replaces the base's.
    """
    result = dict(base)
    for key, value in changes.items():
        result[key] = merged(result[key], value) if isinstance(value, dict) and isinstance(result.get(key), dict) \
            else value
    return result


@dataclass(frozen=True)
class Study:
    """A finished reduced whole study.

    Attributes
    ----------
    outdir : Path
        Its results.
    configs : list of Path
        The ``--configfile`` files that made it (pass them on to rerun or dry-run against it).
    config : dict
        config.yaml with those files merged in (what the workflow saw).
    """

    outdir: Path
    configs: list
    config: dict


@pytest.fixture(scope="session")
def thesis_dir():
    return THESIS_TABLES


def _study_command(folder):
    """The Snakemake command of the reduced whole study into ``folder``/results, and its ``--configfile`` files."""
    (folder / "outdir.yaml").write_text(yaml.safe_dump({"outdir": str(folder / "results")}))
    configs = [REDUCED_STUDY, folder / "outdir.yaml"]
    return [sys.executable, "-m", "snakemake", "--cores", "2", "--nolock", "--configfile", *map(str, configs)], configs


#: the study's background run (started by pytest_collection_finish): folder, configs, process, log files
_BACKGROUND = {}


def _reads_the_study(item):
    """Whether a collected test uses this file's ``study`` fixture (not a module's own fixture of that name)."""
    info = getattr(item, "_fixtureinfo", None)
    definitions = info.name2fixturedefs.get("study", ()) if info is not None else ()
    return bool(definitions) and inspect.getsourcefile(definitions[-1].func) == __file__


def pytest_collection_modifyitems(session, config, items):
    """Run the test modules that read the study last (each module kept whole, so module fixtures are made once)."""
    later = {item.module.__name__ for item in items if _reads_the_study(item) and hasattr(item, "module")}
    items.sort(key=lambda item: getattr(item, "module", None) is not None and item.module.__name__ in later)


def pytest_collection_finish(session):
    """Start the reduced whole study in the background if a selected test reads it."""
    if session.config.option.collectonly or not any(_reads_the_study(item) for item in session.items):
        return
    folder = session.config._tmp_path_factory.mktemp("study")  # the tmp_path_factory fixture's own factory
    command, configs = _study_command(folder)
    stdout, stderr = open(folder / "snakemake.out", "w"), open(folder / "snakemake.err", "w")
    process = subprocess.Popen(command, cwd=ROOT, stdout=stdout, stderr=stderr, start_new_session=True)
    _BACKGROUND.update(folder=folder, configs=configs, process=process, logs=(stdout, stderr))


def pytest_sessionfinish(session, exitstatus):
    """Stop the background study if the session ends before it does (``-x``, Ctrl-C), and the Snakemake workers."""
    snakemake_worker.POOL.close()
    process = _BACKGROUND.get("process")
    if process is not None and process.poll() is None:
        os.killpg(process.pid, signal.SIGTERM)
        process.wait()


@pytest.fixture(scope="session")
def study(tmp_path_factory):
    """The reduced whole study (tests/reduced_study.yaml), run once per session, to the report.

    Tests read its outputs and may dry-run Snakemake against it (``-n`` with ``study.configs``); none may write
    into ``study.outdir``.
    """
    if _BACKGROUND:
        folder, configs, process = _BACKGROUND["folder"], _BACKGROUND["configs"], _BACKGROUND["process"]
        returncode = process.wait(timeout=HANG_GUARD_S)
        for log in _BACKGROUND["logs"]:
            log.close()
        stderr = (folder / "snakemake.err").read_text()
    else:  # the study was not foreseen at collection (a test asked for it by request.getfixturevalue)
        folder = tmp_path_factory.mktemp("study")
        command, configs = _study_command(folder)
        result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=HANG_GUARD_S)
        returncode, stderr = result.returncode, result.stderr
    assert returncode == 0, stderr[-4000:]
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    for path in configs:
        config = merged(config, yaml.safe_load(path.read_text()))
    return Study(folder / "results", configs, config)


@pytest.fixture(scope="session")
def finished_copy(tmp_path_factory):
    """A copy of the workflow (thesis config) whose every output is present and recorded as up to date: the
    outputs are created empty, then ``--touch --forceall`` records each job's params as Snakemake would.

    Defined here, once for the session, so that the rerun-trigger and key-matrix tests share one copy (a fixture
    imported into two test modules would be built once for each).

    Returns
    -------
    (Path, dict)
        The copy's root, and output file -> the rule that writes it.
    """
    from workflow_copy import _copy_workflow, file_rules, planned_rules, snakemake_in

    root = tmp_path_factory.mktemp("rerun") / "repo"
    _copy_workflow(root)
    outputs = file_rules(root)
    for path in outputs:
        (root / path).parent.mkdir(parents=True, exist_ok=True)
        (root / path).touch()
    snakemake_in(root, "--touch", "--forceall")
    assert planned_rules(snakemake_in(root, "-n")) == set()
    return root, outputs
