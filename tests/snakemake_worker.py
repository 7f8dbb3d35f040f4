"""Snakemake queries that run no job, answered by long-lived Snakemake processes instead of one process each.

Each ``python -m snakemake`` spends about two CPU seconds importing Snakemake and its plugins before it reads the
Snakefile; a ``--summary`` or dry run of this workflow costs under one more. The tests ask several dozen such
queries (the key matrix, the rerun triggers, the dry runs against the study), so here a worker process imports
Snakemake once and answers query after query with Snakemake's own command-line entry (``snakemake.cli.main``),
in-process. Runs that execute jobs stay separate processes (:func:`run` decides by the command line).

A query must see what a fresh process would, so before each one the worker:

- drops every module imported from the working directory or ``PYTHONPATH`` (the project's ``qsusp``, with its
  memo dicts and caches), so the Snakefile imports the library as it is on disk now;
- restores ``snakemake.workflow``'s module namespace, which is the Snakefile's globals (``Workflow`` executes the
  Snakefile in that module's ``globals()``), so no name of the previous parse survives;
- clears Snakemake's ``functools`` caches (``snakemake.jobs.get_script_mtime`` would keep a script's old mtime);
- sets ``os.environ``, ``sys.argv`` (the Snakefile reads it to tell planning from running), ``sys.path``, the
  working directory, the warning filters and the signal handlers as the process had them, and restores them after;
- redirects file descriptors 1 and 2 to temporary files (Snakemake's log handlers write to the ``sys.stdout`` and
  ``sys.stderr`` of their run, print() and C code to the descriptors), so the answer holds everything a
  subprocess would have written.

One worker answers one query at a time; :class:`WorkerPool` keeps, for each working directory and set of
``PYTHON*`` variables (read only when an interpreter starts), as many workers as callers asked side by side, so
queries from a thread pool still run in parallel on the machine's cores.
"""

from __future__ import annotations

import atexit
import base64
import functools
import json
import locale
import os
import select
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

#: Options of a Snakemake command that runs no job: planning and reporting on the DAG, and ``--touch`` (it marks
#: outputs up to date and records their metadata, as a real run would, but runs no rule's code). A command with
#: any of them, as a whole word, is answered by a worker; any other is a real subprocess.
NO_JOB_OPTIONS = frozenset({
    "-n", "--dry-run", "--dryrun", "--summary", "-S", "--detailed-summary", "-D", "--list-changes", "--lc",
    "--list-code-changes", "--list-input-changes", "--list-params-changes", "--rulegraph", "--dag", "--filegraph",
    "--list-rules", "-l", "--list-target-rules", "--lt", "--touch", "-t",
})

#: Options that make even a dry run do more than plan (start a reporter, another executor's plugin, an editor):
#: left to a subprocess.
_SUBPROCESS_OPTIONS = frozenset({"--report", "--profile", "--workflow-profile", "--executor", "-e", "--edit-notebook",
                                 "--containerize", "--archive", "--generate-unit-tests"})


def runs_no_job(args) -> bool:
    """Whether a Snakemake command line (without the interpreter) only plans or touches, so a worker may answer it.

    Parameters
    ----------
    args : sequence of str
        Snakemake's arguments.

    Returns
    -------
    bool
    """
    words = {arg.split("=", 1)[0] for arg in args}
    return bool(words & NO_JOB_OPTIONS) and not words & _SUBPROCESS_OPTIONS


def _text(data: bytes) -> str:
    """Bytes a process wrote, as ``subprocess.run(text=True)`` gives them (locale encoding, universal newlines)."""
    return data.decode(locale.getpreferredencoding(False)).replace("\r\n", "\n").replace("\r", "\n")


class WorkerDied(RuntimeError):
    """A worker process ended without answering (its own log is in the message)."""


class _Worker:
    """One Snakemake worker process in ``cwd``, with the environment it was started with, and its two pipes."""

    def __init__(self, cwd: Path, env: dict):
        requests_read, self._requests = os.pipe()
        self._responses, responses_write = os.pipe()
        self._log = tempfile.TemporaryFile()
        self.process = subprocess.Popen(
            [sys.executable, __file__, str(requests_read), str(responses_write)], cwd=cwd, env=env,
            stdin=subprocess.DEVNULL, stdout=self._log, stderr=self._log, pass_fds=(requests_read, responses_write))
        os.close(requests_read)
        os.close(responses_write)
        self._pending = b""
        self._closed = False

    def ask(self, args, env: dict, timeout: float) -> tuple[int, bytes, bytes]:
        """Run one query; its return code, stdout and stderr (bytes).

        Raises
        ------
        subprocess.TimeoutExpired
            No answer within ``timeout`` seconds (the worker is killed: a hung query).
        WorkerDied
            The worker ended without answering.
        """
        try:
            os.write(self._requests, json.dumps({"args": list(args), "env": env}).encode() + b"\n")
        except BrokenPipeError:
            self._died()
        deadline = time.monotonic() + timeout
        while b"\n" not in self._pending:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                self.close(kill=True)
                raise subprocess.TimeoutExpired(["snakemake", *args], timeout)
            if not select.select([self._responses], [], [], min(remaining, 60.0))[0]:
                continue  # (select takes no infinite timeout as a number: waited for in steps)
            chunk = os.read(self._responses, 1 << 16)
            if not chunk:
                self._died()
            self._pending += chunk
        line, self._pending = self._pending.split(b"\n", 1)
        answer = json.loads(line)
        return answer["returncode"], base64.b64decode(answer["stdout"]), base64.b64decode(answer["stderr"])

    def _died(self):
        try:  # its end of the pipe is closed: it is exiting, and its traceback is in the log once it has
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            pass
        self._log.seek(0)
        log = self._log.read()[-3000:].decode(errors="replace")
        self.close(kill=True)
        raise WorkerDied(f"the Snakemake worker ended without answering; its log ends:\n{log}")

    def close(self, kill: bool = False):
        """End the worker: closing its request pipe ends its loop; ``kill`` for one that may be stuck."""
        if self._closed:  # a worker killed after a timeout is in the pool's list still (its numbers may be reused)
            return
        self._closed = True
        os.close(self._requests)
        os.close(self._responses)
        if kill:
            self.process.kill()
        try:
            self.process.wait(timeout=60)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        self._log.close()


class WorkerPool:
    """Idle workers by (working directory, ``PYTHON*`` variables); a query takes one or starts one, then gives it
    back, so there are as many workers per key as queries ran side by side."""

    def __init__(self):
        self._idle: dict[tuple, list[_Worker]] = {}
        self._all: list[_Worker] = []
        self._lock = threading.Lock()

    @staticmethod
    def _key(cwd: Path, env: dict) -> tuple:
        return str(cwd), tuple(sorted((name, value) for name, value in env.items() if name.startswith("PYTHON")))

    def ask(self, args, cwd, env: dict, timeout: float) -> tuple[int, bytes, bytes]:
        """Answer one query in a worker of ``cwd`` and ``env`` (see :meth:`_Worker.ask`)."""
        cwd = Path(cwd).resolve()
        key = self._key(cwd, env)
        with self._lock:
            idle = self._idle.setdefault(key, [])
            worker = idle.pop() if idle else None
        if worker is None:
            worker = _Worker(cwd, env)
            with self._lock:
                self._all.append(worker)
        answer = worker.ask(args, env, timeout)  # a worker that failed is closed and never given back
        with self._lock:
            self._idle[key].append(worker)
        return answer

    def workers(self) -> dict[tuple, list[int]]:
        """The process ids of the idle workers, by (working directory, ``PYTHON*`` variables)."""
        with self._lock:
            return {key: [worker.process.pid for worker in idle] for key, idle in self._idle.items()}

    def close(self):
        """End every worker (at the end of the session)."""
        with self._lock:
            workers, self._all, self._idle = self._all, [], {}
        for worker in workers:
            worker.close()


#: the session's workers (ended at interpreter exit, or earlier by conftest's pytest_sessionfinish)
POOL = WorkerPool()
atexit.register(POOL.close)


def run(args, cwd, env=None, timeout=None) -> subprocess.CompletedProcess:
    """Run ``python -m snakemake`` with ``args`` in ``cwd``: in a worker if it runs no job, else as a subprocess.

    Parameters
    ----------
    args : sequence of str
        Snakemake's arguments.
    cwd : path
        Working directory.
    env : dict, optional
        Environment (default: this process's).
    timeout : float, optional
        Seconds after which the query is taken to hang (``subprocess.TimeoutExpired``).

    Returns
    -------
    subprocess.CompletedProcess
        As ``subprocess.run(..., capture_output=True, text=True)`` gives it.
    """
    command = [sys.executable, "-m", "snakemake", *map(str, args)]
    env = dict(os.environ if env is None else env)
    if not runs_no_job(command[3:]):
        return subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    returncode, stdout, stderr = POOL.ask(command[3:], cwd, env, float("inf") if timeout is None else timeout)
    return subprocess.CompletedProcess(command, returncode, _text(stdout), _text(stderr))


# --- the worker process ---------------------------------------------------------------------------------------

def _project_modules(roots):
    """Names of the loaded modules whose files lie under ``roots`` (the project's own code), not in an installed
    environment that happens to sit there (a virtualenv inside the repository)."""
    installed = {Path(prefix).resolve() for prefix in (sys.prefix, sys.base_prefix, sys.exec_prefix)}
    found = []
    for name, module in list(sys.modules.items()):
        if name == "__main__":  # this file, the worker itself (under the repository's tests/)
            continue
        paths = [getattr(module, "__file__", None), *list(getattr(module, "__path__", None) or [])]
        for path in filter(None, paths):
            resolved = Path(path).resolve()
            if any(resolved.is_relative_to(root) for root in roots) and not any(
                    resolved.is_relative_to(prefix) for prefix in installed) and \
                    not {"site-packages", "dist-packages"} & set(resolved.parts):
                found.append(name)
                break
    return found


def _clear_snakemake_caches():
    """Empty the ``functools`` caches of Snakemake's functions and methods (of the modules loaded).

    Only ``functools`` cache wrappers are cleared: a module may hold objects that answer any attribute (the
    Snakefile's ``storage`` proxy in ``snakemake.workflow``).
    """
    cached = functools._lru_cache_wrapper  # the type of lru_cache's and cache's wrappers
    for name, module in list(sys.modules.items()):
        if name.split(".")[0] != "snakemake" or module is None:
            continue
        for value in list(vars(module).values()):
            if isinstance(value, cached):
                value.cache_clear()
            elif isinstance(value, type) and value.__module__ == name:
                for member in vars(value).values():
                    if isinstance(member, cached):
                        member.cache_clear()


class _Captured:
    """File descriptors 1 and 2 redirected to temporary files for one query; what was written, as bytes."""

    def __enter__(self):
        sys.stdout.flush()
        sys.stderr.flush()
        self.files = [tempfile.TemporaryFile(), tempfile.TemporaryFile()]
        self.saved = [os.dup(1), os.dup(2)]
        for fd, file in zip((1, 2), self.files):
            os.dup2(file.fileno(), fd)
        return self

    def __exit__(self, *exc):
        sys.stdout.flush()
        sys.stderr.flush()
        for fd, saved in zip((1, 2), self.saved):
            os.dup2(saved, fd)
            os.close(saved)
        self.output = []
        for file in self.files:
            file.seek(0)
            self.output.append(file.read())
            file.close()
        return False


def _exit_code(error: SystemExit) -> int:
    """The exit status an interpreter ending with ``error`` gives (a message is printed, as Python does)."""
    if error.code is None:
        return 0
    if isinstance(error.code, int):
        return error.code
    print(error.code, file=sys.stderr)
    return 1


def _answer(request, snakemake_globals, base_path, base_environ, signals):
    """Run one query in this process, as a fresh ``python -m snakemake`` would; (return code, stdout, stderr)."""
    import importlib
    import linecache
    import signal
    import traceback
    import warnings

    import snakemake.cli
    import snakemake.workflow

    cwd = os.getcwd()
    pythonpath = [folder for folder in request["env"].get("PYTHONPATH", "").split(os.pathsep) if folder]
    for name in _project_modules([Path(cwd).resolve(), *(Path(folder).resolve() for folder in pythonpath)]):
        del sys.modules[name]
    namespace = vars(snakemake.workflow)
    namespace.clear()
    namespace.update(snakemake_globals)
    _clear_snakemake_caches()
    importlib.invalidate_caches()  # a module file created since the last query is found
    linecache.clearcache()  # a traceback quotes the source on disk now
    os.environ.clear()
    os.environ.update(request["env"])
    sys.argv = [str(Path(snakemake.cli.__file__).with_name("__main__.py")), *request["args"]]  # as for -m
    sys.path[:] = base_path
    try:
        with _Captured() as captured, warnings.catch_warnings():  # entering resets the once-per-place registry
            try:
                snakemake.cli.main(request["args"])
                returncode = 0
            except SystemExit as error:
                returncode = _exit_code(error)
            except BaseException:  # what would end a fresh interpreter with a traceback
                traceback.print_exc()
                returncode = 1
    finally:
        os.chdir(cwd)
        os.environ.clear()
        os.environ.update(base_environ)
        sys.path[:] = base_path
        for number, handler in signals.items():
            signal.signal(number, handler)
    return returncode, *captured.output


def _serve(requests_fd: int, responses_fd: int):
    """Answer the JSON-line queries read from ``requests_fd`` on ``responses_fd`` until the first is closed."""
    import signal

    sys.path[0] = os.getcwd()  # as for `python -m snakemake` started here (not this file's folder)
    import snakemake.cli  # noqa: F401  (the import paid once: the point of a worker)
    import snakemake.workflow

    snakemake_globals = dict(vars(snakemake.workflow))
    base_path, base_environ = list(sys.path), dict(os.environ)
    signals = {number: signal.getsignal(number) for number in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)}
    with os.fdopen(requests_fd, "rb") as requests, os.fdopen(responses_fd, "wb") as responses:
        for line in requests:
            returncode, stdout, stderr = _answer(json.loads(line), snakemake_globals, base_path, base_environ,
                                                 signals)
            responses.write(json.dumps({"returncode": returncode, "stdout": base64.b64encode(stdout).decode(),
                                        "stderr": base64.b64encode(stderr).decode()}).encode() + b"\n")
            responses.flush()


if __name__ == "__main__":
    _serve(int(sys.argv[1]), int(sys.argv[2]))
