"""Shared fixtures: the published tables and ONE reduced whole study that every workflow contract test reads.

Markers (registered in pyproject.toml): ``workflow`` for every test that runs Snakemake (``-m "not workflow"`` is
the fast suite), ``slow`` for library tests of several seconds, ``slurm`` for the real-SLURM run. A subprocess
timeout here is a guard against a hung run (an hour), never a speed check: a slow machine must not fail a test.

The reduced whole study starts in the background as soon as the session knows it will need it (at the session's
start when the whole suite or a directory of it runs, else after collection if a selected test reads it), and the
test modules that read it run last: the other tests run meanwhile on the cores its Snakemake run leaves idle (its
rules' chain is longer than two cores can fill), instead of after it. It runs in two phases: every output
but the PDF, then the PDF (its chapters' parts, then their merge). ``study`` waits for the first, so its readers run
while the PDF renders; ``finished_study`` waits for the second (the PDF, a dry run of every target,
a hash of the whole outdir), and the tests that take it run last.
"""

import inspect
import os
import signal
import subprocess
import sys
import threading
import time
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


def _study_commands(folder):
    """The Snakemake commands of the reduced whole study into ``folder``/results (every output but the PDF and
    its chapters' parts, then the rest: the parts and the PDF), and their ``--configfile`` files."""
    (folder / "outdir.yaml").write_text(yaml.safe_dump({"outdir": str(folder / "results")}))
    configs = [REDUCED_STUDY, folder / "outdir.yaml"]
    start = [sys.executable, "-m", "snakemake", "--cores", "2", "--nolock"]
    files = ["--configfile", *map(str, configs)]
    return [start + ["--omit-from", "report_part", "report_pdf"] + files, start + files], configs


class _StudyRun:
    """The study's phases run one after the other by a thread, each a Snakemake process in a session of its own
    (so that it can be stopped with everything it started); a phase that fails ends the run."""

    def __init__(self, folder, commands):
        self.folder, self.commands = folder, commands
        self.done = [threading.Event() for _ in commands]
        self.returncodes = [None] * len(commands)
        self.process, self.stopped = None, False
        self._lock = threading.Lock()
        threading.Thread(target=self._run, daemon=True).start()

    def _run(self):
        for phase, command in enumerate(self.commands):
            with open(self.folder / f"snakemake_{phase}.out", "w") as stdout, \
                    open(self.folder / f"snakemake_{phase}.err", "w") as stderr:
                with self._lock:
                    if self.stopped:
                        break
                    self.process = subprocess.Popen(command, cwd=ROOT, stdout=stdout, stderr=stderr,
                                                    start_new_session=True)
                self.returncodes[phase] = self.process.wait()
            self.done[phase].set()
            if self.returncodes[phase] != 0:
                break
        for event in self.done:  # a failed or stopped run: nobody waits for the phases it did not start
            event.set()

    def wait(self, phase):
        """Wait for ``phase`` (0: all but the PDF, 1: the whole study) and assert it succeeded."""
        assert self.done[phase].wait(HANG_GUARD_S), f"the study's phase {phase} hangs"
        failed = next((k for k in range(phase + 1) if self.returncodes[k] != 0), None)
        if failed is not None:
            stderr = self.folder / f"snakemake_{failed}.err"
            raise AssertionError(f"the study's phase {failed} failed (return code {self.returncodes[failed]}):\n"
                                 + (stderr.read_text()[-4000:] if stderr.exists() else ""))

    def wait_for_kernel(self):
        """Wait until the study's first rule has compiled the simulator's kernel into numba's cache (it then writes
        ``semiactive/kernel.json``), or its first phase has ended."""
        kernel = self.folder / "results" / "semiactive" / "kernel.json"
        deadline = time.monotonic() + HANG_GUARD_S
        while not kernel.exists() and not self.done[0].is_set() and time.monotonic() < deadline:
            time.sleep(0.1)

    def stop(self):
        with self._lock:
            self.stopped = True
            if self.process is not None and self.process.poll() is None:
                os.killpg(self.process.pid, signal.SIGTERM)
                self.process.wait()


#: the study's background run (started by _start_study): folder, configs, run
_BACKGROUND = {}
#: the session fixtures of this file that serve the study, and the order their readers run in (0: neither)
_STUDY_FIXTURES = {"study": 1, "finished_study": 2}


def _study_level(item):
    """Which of this file's study fixtures a collected test uses (0 none, 1 ``study``, 2 ``finished_study``;
    a module's own fixture of either name does not count)."""
    info = getattr(item, "_fixtureinfo", None)
    level = 0
    for name, rank in _STUDY_FIXTURES.items():
        definitions = info.name2fixturedefs.get(name, ()) if info is not None else ()
        if definitions and inspect.getsourcefile(definitions[-1].func) == __file__:
            level = max(level, rank)
    return level


def _reads_the_study(item):
    """Whether a collected test uses this file's ``study`` or ``finished_study`` fixture."""
    return _study_level(item) > 0


def pytest_collection_modifyitems(session, config, items):
    """Run the test modules that read the study last (each module kept whole, so module fixtures are made once),
    those with a reader of the finished study after the others, and in such a module its finished-study readers
    last: the readers of the first phase run while the PDF renders."""
    module_level = {}
    for item in items:
        name = getattr(getattr(item, "module", None), "__name__", None)
        module_level[name] = max(module_level.get(name, 0), _study_level(item))
    items.sort(key=lambda item: (module_level[getattr(getattr(item, "module", None), "__name__", None)],
                                 _study_level(item) == 2))


def _start_study(tmp_path_factory):
    """Start the study's run in a new temporary folder (``tmp_path_factory``: the session's)."""
    folder = tmp_path_factory.mktemp("study")
    commands, configs = _study_commands(folder)
    _BACKGROUND.update(folder=folder, configs=configs, run=_StudyRun(folder, commands))


def _may_read_the_study(config):
    """Whether a session is the whole suite, or a directory of it (no marker or keyword selection, no test file
    or test named): it will read the study, so the study need not wait for collection."""
    if config.option.collectonly or config.option.markexpr or config.option.keyword:
        return False
    return all(Path(arg).is_dir() for arg in config.args)


def pytest_sessionstart(session):
    """Start the study before collection (several seconds) when the whole suite runs."""
    if _may_read_the_study(session.config):
        _start_study(session.config._tmp_path_factory)  # the tmp_path_factory fixture's own factory


def pytest_collection_finish(session):
    """Start the reduced whole study in the background if a selected test reads it (and stop one started before
    collection if none does)."""
    reads = not session.config.option.collectonly and any(_reads_the_study(item) for item in session.items)
    if reads and not _BACKGROUND:
        _start_study(session.config._tmp_path_factory)
    elif not reads and _BACKGROUND:
        _BACKGROUND.pop("run").stop()
        _BACKGROUND.clear()


def _kernel_is_cached():
    """Whether numba's cache holds a compiled simulator kernel: an index file of the kernel in the folder numba
    itself caches it in (``qsusp/__pycache__``, or its folder under NUMBA_CACHE_DIR); false on a fresh clone."""
    from qsusp import semiactive as sa  # (the tests import it anyway; numba, not a copy of its rules, names the folder)

    folder = Path(sa._kernel.stats.cache_path)
    return folder.is_dir() and any(folder.glob(f"semiactive.{sa._kernel_body.__qualname__}-*.nbi"))


_FIRST_TEST = {"pending": True}


def pytest_runtest_setup(item):
    """Before the session's first test, on a fresh clone (no compiled kernel in numba's cache) with the study
    running: wait for the study's first rule to compile the simulator's kernel, so that the tests load it from the
    cache instead of compiling it a second time beside that rule (about 10 s of CPU; the study's two jobs keep
    both cores busy meanwhile)."""
    if not _FIRST_TEST.pop("pending", False):
        return
    run = _BACKGROUND.get("run")
    if run is not None and not _kernel_is_cached():
        run.wait_for_kernel()


def pytest_sessionfinish(session, exitstatus):
    """Stop the background study if the session ends before it does (``-x``, Ctrl-C), and the Snakemake workers."""
    snakemake_worker.POOL.close()
    run = _BACKGROUND.get("run")
    if run is not None:
        run.stop()


def _study_phase(tmp_path_factory, phase):
    """The reduced whole study once its ``phase`` is done (run here, whole, if collection did not foresee it)."""
    if not _BACKGROUND:  # the study was not foreseen at collection (a test asked for it by request.getfixturevalue)
        _start_study(tmp_path_factory)
    folder, configs, run = _BACKGROUND["folder"], _BACKGROUND["configs"], _BACKGROUND["run"]
    run.wait(phase)
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    for path in configs:
        config = merged(config, yaml.safe_load(path.read_text()))
    return Study(folder / "results", configs, config)


@pytest.fixture(scope="session")
def study(tmp_path_factory):
    """The reduced whole study (tests/reduced_study.yaml), run once per session, with every output but the PDF
    (which may still be rendering: a test that needs it, a dry run of every target or the whole outdir's bytes
    takes ``finished_study``).

    Tests read its outputs and may dry-run Snakemake against it (``-n`` with ``study.configs``, for targets other
    than the report); none may write into ``study.outdir``.
    """
    return _study_phase(tmp_path_factory, 0)


@pytest.fixture(scope="session")
def finished_study(tmp_path_factory):
    """The reduced whole study of ``study`` to its last output, the PDF report."""
    return _study_phase(tmp_path_factory, 1)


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
