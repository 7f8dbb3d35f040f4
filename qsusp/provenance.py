"""Provenance of a reproduction run: code version, configuration, packages and rule run times.

Small functions that describe where a set of results came from, for the report's
provenance section. Nothing here touches the numerics; the only I/O is reading
benchmark files (Snakemake's ``benchmark:`` TSVs) and asking git for the commit.
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
import platform
import re
import subprocess
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas

__all__ = ["PACKAGES", "Provenance", "git_commit", "config_hash", "package_versions", "read_benchmarks",
           "collect", "LOCK_FILE", "lock_status", "canonical", "STUDY_RECORD", "FORCE_STUDY_VARIABLE", "resolved_outdir", "study_hash", "claim_outdir", "library_modules", "library_module_names", "script_imports", "code_hash", "ImportMemo"]

#: Packages whose versions the report records.
PACKAGES = ("qsusp", "numpy", "scipy", "control", "pandas", "matplotlib", "numba", "jinja2", "snakemake",
            "weasyprint")


def git_commit(root: "str | Path") -> str:
    """The git commit of ``root`` (with ``-dirty`` if the tree has uncommitted changes), or ``"unknown"``.

    Parameters
    ----------
    root : path
        A directory inside the repository.

    Returns
    -------
    str
    """
    def git(*args):
        return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, timeout=10,
                              check=True).stdout.strip()

    try:
        commit = git("rev-parse", "HEAD")
        dirty = git("status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return commit + ("-dirty" if dirty else "")


def config_hash(config: Mapping) -> str:
    """SHA-256 (first 16 hex digits) of a configuration, independent of key order.

    Parameters
    ----------
    config : mapping
        The parsed configuration (JSON-serialisable values).

    Returns
    -------
    str
    """
    text = json.dumps(config, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _schema_at(schema, node):
    """A schema node with its ``$ref`` (``#/definitions/...``) followed."""
    while isinstance(node, dict) and "$ref" in node:
        target = schema
        for part in node["$ref"].lstrip("#/").split("/"):
            target = target[part]
        node = target
    return node if isinstance(node, dict) else {}


def canonical(value: object, schema: Mapping, node: Mapping | None = None) -> object:
    """A configuration value in one canonical form, so that equal settings compare equal as rule params.

    Mappings get sorted keys; an integer where the schema says ``number`` becomes a float (``20`` and ``20.0``
    are one speed). Snakemake compares params by their text, so without this a restated value or another key order
    reruns jobs.

    Parameters
    ----------
    value : object
        A parsed config value (the whole config with ``node`` None).
    schema : mapping
        The config's JSON schema.
    node : mapping, optional
        The schema node describing ``value``; the schema's root by default.

    Returns
    -------
    object
    """
    node = _schema_at(schema, schema if node is None else node)
    if isinstance(value, dict):
        properties = node.get("properties", {})
        extra = node.get("additionalProperties")
        return {key: canonical(value[key], schema, properties.get(key, extra if isinstance(extra, dict) else {}))
                for key in sorted(value)}
    if isinstance(value, list):
        items = node.get("items", {})
        return [canonical(item, schema, items if isinstance(items, dict) else {}) for item in value]
    types = node.get("type")
    types = {types} if isinstance(types, str) else set(types or ())
    for branch in node.get("anyOf", []) + node.get("oneOf", []):
        branch_type = _schema_at(schema, branch).get("type")
        types |= {branch_type} if isinstance(branch_type, str) else set(branch_type or ())
    if isinstance(value, int) and not isinstance(value, bool) and "number" in types and "integer" not in types:
        return float(value)
    return value


#: The file in an output folder naming the configuration that filled it.
STUDY_RECORD = ".qsusp-study.json"

#: Set to 1 to let a run with another configuration take over a folder (the record is then rewritten).
FORCE_STUDY_VARIABLE = "QSUSP_FORCE_STUDY"


def resolved_outdir(outdir: str | Path, cwd: str | Path | None = None) -> str:
    """The output folder with every symbolic link resolved, relative to ``cwd`` when inside it.

    Snakemake keeps its records and locks per path string; resolving first makes a symlinked name of a folder the
    same paths as the folder itself, so it shares its records and its lock.

    Parameters
    ----------
    outdir : path
        The configured output folder.
    cwd : path, optional
        The folder relative paths start from; the current one when None.
    """
    cwd = Path.cwd() if cwd is None else Path(cwd)
    real = (cwd / outdir).resolve()
    try:
        return str(real.relative_to(cwd.resolve()))
    except ValueError:
        return str(real)


def study_hash(config: Mapping) -> str:
    """The configuration hash a folder records: every setting but the folder's own name.

    Parameters
    ----------
    config : mapping
        The run's validated configuration.
    """
    return config_hash({key: value for key, value in config.items() if key != "outdir"})


def claim_outdir(outdir: str | Path, config: Mapping, force: bool = False, record_study: bool = True) -> str:
    """Check that an output folder holds this configuration's study, recording it in a new folder.

    Parameters
    ----------
    outdir : path
        The output folder (symlinks resolved by the caller, see :func:`resolved_outdir`).
    config : mapping
        The run's validated configuration.
    force : bool
        Take the folder over even when another configuration filled it (its record is rewritten).
    record_study : bool
        Write the record (a run that will fill the folder); false only checks (a dry run).

    Returns
    -------
    str
        The configuration's hash.

    Raises
    ------
    ConfigError
        When the folder's record names another configuration and ``force`` is false; the message names the folder
        and both hashes.
    """
    from .errors import ConfigError

    current = study_hash(config)
    record = Path(outdir) / STUDY_RECORD
    if record.is_file():
        try:
            recorded = json.loads(record.read_text()).get("config_hash")
        except (ValueError, AttributeError):
            recorded = None
        if recorded == current:
            return current
        if not force:
            raise ConfigError(
                "outdir", f"{outdir} holds the results of configuration {recorded}, not of this configuration {current}: "
                f"choose another outdir, or set {FORCE_STUDY_VARIABLE}=1 to rerun this study into it (its "
                f"record in {record} is then rewritten)")
    if record_study:
        record.parent.mkdir(parents=True, exist_ok=True)
        record.write_text(json.dumps({"config_hash": current}, indent=1) + "\n")
    return current


def package_versions(names: Sequence[str] = PACKAGES) -> dict[str, str]:
    """Python's version and the installed version of each named distribution (``"not installed"`` when absent).

    Parameters
    ----------
    names : sequence of str, optional
        Distribution names (default: qsusp's dependencies).

    Returns
    -------
    dict
        ``python`` (with the platform), then name -> version string, in the order given.
    """
    versions = {"python": f"{platform.python_version()} ({platform.platform(terse=True)})"}
    for name in names:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def _read_tsv(path):
    import pandas as pd  # imported where used: the Snakefile hashes library code through this module

    try:
        frame = pd.read_csv(path, sep="\t", na_values=["-", "NA"])
    except (pd.errors.EmptyDataError, pd.errors.ParserError):
        return None
    if not len(frame):
        return None
    last = frame.iloc[-1]
    return tuple(float(last.get(column, float("nan"))) for column in ("s", "max_rss", "cpu_time"))


def read_benchmarks(directory: "str | Path", rules: Iterable[str] | None = None) -> "pandas.DataFrame":
    """Wall-clock time and peak memory of each rule from Snakemake benchmark files.

    Parameters
    ----------
    directory : path
        Folder of ``<rule>.tsv`` files written by ``benchmark:`` directives; a rule
        with wildcards has a folder ``<rule>/`` of one file per job.
    rules : iterable of str, optional
        Rules to list. A rule without a benchmark file is listed with empty
        values; by default every rule found is listed.

    Returns
    -------
    DataFrame
        Columns ``rule, jobs, seconds, max_rss_mb, cpu_seconds``, sorted by rule name;
        times are summed over a rule's jobs and memory is their peak.
    """
    import numpy as np  # numpy and pandas imported where used: the Snakefile hashes library code through this module
    import pandas as pd

    directory = Path(directory)
    found = {}
    if directory.is_dir():
        found = {p.stem: [p] for p in directory.glob("*.tsv")}
        for folder in (p for p in directory.iterdir() if p.is_dir()):
            found.setdefault(folder.name, []).extend(sorted(folder.glob("*.tsv")))
    names = sorted(set(rules) if rules is not None else found)
    rows = []
    for name in names:
        records = [r for r in (_read_tsv(path) for path in found.get(name, [])) if r is not None]
        if records:
            seconds, rss, cpu = np.array(records).T
            rows.append({"rule": name, "jobs": len(records), "seconds": seconds.sum(), "max_rss_mb": rss.max(),
                         "cpu_seconds": cpu.sum()})
        else:
            rows.append({"rule": name, "jobs": 0, "seconds": np.nan, "max_rss_mb": np.nan, "cpu_seconds": np.nan})
    return pd.DataFrame(rows, columns=["rule", "jobs", "seconds", "max_rss_mb", "cpu_seconds"])


#: The pinned environment of the reproduction, relative to the repository (see README's install command).
LOCK_FILE = Path("requirements") / "lock-py311-linux.txt"

_LOCK_LINE = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;\\]+)", re.M)


def _normalised(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def lock_status(lock_file: str | Path) -> tuple:
    """The lock file's SHA-256 and every locked package whose installed version differs from it.

    Parameters
    ----------
    lock_file : path
        A ``pip-compile`` (or ``uv pip compile``) output: ``name==version`` lines.

    Returns
    -------
    sha256 : str
        Of the file's bytes, or ``"missing"``.
    differing : dict
        Package name -> ``(locked, installed)`` (``installed`` ``"not installed"`` when absent), sorted by name.
    """
    lock_file = Path(lock_file)
    if not lock_file.is_file():
        return "missing", {}
    data = lock_file.read_bytes()
    differing = {}
    for name, locked in sorted(_LOCK_LINE.findall(data.decode())):
        try:
            installed = metadata.version(name)
        except metadata.PackageNotFoundError:
            installed = "not installed"
        if _normalised(installed) != _normalised(locked):
            differing[_normalised(name)] = (locked, installed)
    return hashlib.sha256(data).hexdigest(), differing


@dataclass(frozen=True)
class Provenance:
    """Everything the report says about where its numbers came from.

    Attributes
    ----------
    generated : str
        Time stamp of the report (UTC, ISO 8601).
    commit : str
    config_hash : str
    packages : dict
        name -> version.
    timings : DataFrame
        As returned by :func:`read_benchmarks`.
    lock_sha256 : str
        SHA-256 of the lock file (:data:`LOCK_FILE`), or ``"missing"``.
    lock_differences : dict
        Package -> ``(locked, installed)`` for every installed version that differs from the lock.
    """

    generated: str
    commit: str
    config_hash: str
    packages: dict
    timings: "pandas.DataFrame"
    lock_sha256: str = "missing"
    lock_differences: dict = None

    @property
    def total_seconds(self):
        """Sum of the rules' recorded wall-clock times (rules without a record count 0)."""
        return float(self.timings["seconds"].fillna(0).sum())


def collect(root: "str | Path", config: Mapping, benchmark_dir: "str | Path", rules: Iterable[str] | None = None,
            generated: str | None = None) -> "Provenance":
    """Gather the provenance of a run.

    Parameters
    ----------
    root : path
        Repository (workflow) directory, for the git commit.
    config : mapping
    benchmark_dir : path
    rules : iterable of str, optional
        Rules expected to have benchmark files.
    generated : str, optional
        Time stamp; defaults to now (UTC).

    Returns
    -------
    Provenance
    """
    if generated is None:
        from datetime import datetime, timezone
        generated = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    lock_sha256, lock_differences = lock_status(Path(root) / LOCK_FILE)
    return Provenance(generated=generated, commit=git_commit(root), config_hash=config_hash(config),
                      packages=package_versions(), timings=read_benchmarks(benchmark_dir, rules),
                      lock_sha256=lock_sha256, lock_differences=lock_differences)


@dataclass(frozen=True)
class _ModuleImports:
    """What executing one module of the package imports (dotted names, relative imports resolved).

    ``eager`` are its module-level imports (run when it is loaded), ``deferred`` the imports inside its functions
    (run when they are called), each a tuple of ``(module, names)`` with ``names`` None for ``import a.b``;
    ``lazy`` maps the public names of a package ``__init__`` that loads them on first use (PEP 562
    ``__getattr__`` over a ``_DEFINED_IN`` table of name -> submodule) to the module defining them.
    """

    eager: tuple
    deferred: tuple
    lazy: dict


def _is_type_checking(test):
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING"
            or isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _absolute(module, level, current, is_package):
    """The absolute name of a (possibly relative) import made in module ``current``."""
    if not level:
        return module
    parts = current.split(".") if is_package else current.split(".")[:-1]
    base = parts[:len(parts) - (level - 1)]
    return ".".join(base + ([module] if module else []))


def _parse_imports(source, current, is_package):
    """The imports of a module's source, split into module-level and function-level ones."""
    tree = ast.parse(source)
    eager, deferred, lazy = [], [], {}

    def record(node, into):
        if isinstance(node, ast.Import):
            into.extend((alias.name, None) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            into.append((_absolute(node.module, node.level, current, is_package),
                         tuple(alias.name for alias in node.names)))

    def walk(body, into):
        # statements only: imports are statements, so expressions are never visited (this keeps a parse cheap)
        for node in body:
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                record(node, into)
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                walk(node.body, deferred)  # runs when the function is called
            elif isinstance(node, ast.ClassDef):
                walk(node.body, into)  # a class body runs when the module is loaded; its methods do not
            elif isinstance(node, ast.If) and _is_type_checking(node.test):
                walk(node.orelse, into)  # imports for type checkers only are never run
            elif (is_package and into is eager and isinstance(node, (ast.Assign, ast.AnnAssign))
                  and any(isinstance(target, ast.Name) and target.id == "_DEFINED_IN"
                          for target in (node.targets if isinstance(node, ast.Assign) else [node.target]))):
                table = ast.literal_eval(node.value)  # name -> submodule, for the package's __getattr__
                lazy.update({name: f"{current}.{module.lstrip('.')}" for name, module in table.items()})
            else:
                for field in ("body", "orelse", "finalbody", "handlers", "cases"):
                    for child in getattr(node, field, ()):
                        walk([child] if isinstance(child, ast.stmt) else child.body, into)

    walk(tree.body, eager)
    return _ModuleImports(tuple(eager), tuple(deferred), lazy)


class ImportMemo:
    """The parsed imports of module sources, kept between runs in a JSON file and keyed by the source's content.

    Every Snakemake invocation parses the Snakefile, which hashes the library modules of every script
    (``library_code`` in ``workflow/rules/common.smk``); parsing some 60 modules with :mod:`ast` each time is most of
    that. A module whose bytes are unchanged has the same imports, so its parse is read back from the memo; a changed
    or new module is parsed again. An entry is keyed by the SHA-256 of the module's name, kind (package or not) and
    source, so a stale entry can never be used; the whole memo is dropped when this file (the parser) changes.

    Parameters
    ----------
    path : path
        The memo file (for the workflow ``.snakemake/qsusp/imports.json``); missing or unreadable means empty.
    """

    def __init__(self, path):
        self.path = Path(path)
        self.parser = hashlib.sha256(Path(__file__).read_bytes()).hexdigest()[:16]
        self.used = {}
        self.stored = {}
        try:
            data = json.loads(self.path.read_text())
            if data.get("parser") == self.parser and isinstance(data.get("modules"), dict):
                self.stored = data["modules"]
        except (OSError, ValueError, AttributeError):
            pass  # no memo yet, or a damaged one: every module is parsed (and the memo rewritten)

    def imports(self, source, module, is_package):
        """The :class:`_ModuleImports` of a module's source (bytes), from the memo or parsed."""
        key = hashlib.sha256(f"{module}\0{int(is_package)}\0".encode() + source).hexdigest()
        if key not in self.used:
            entry = self.stored.get(key)
            try:
                self.used[key] = _ModuleImports(_statements(entry["eager"]), _statements(entry["deferred"]),
                                                dict(entry["lazy"]))
            except (TypeError, KeyError, ValueError):
                self.used[key] = _parse_imports(source.decode("utf-8"), module, is_package)
        return self.used[key]

    def save(self):
        """Write the entries this run used (and only those: the memo never grows beyond the package), atomically;
        nothing is written when they are what the file holds. A folder that cannot be written is left alone."""
        if set(self.used) == set(self.stored):
            return
        modules = {key: {"eager": [list(s) for s in parsed.eager], "deferred": [list(s) for s in parsed.deferred],
                         "lazy": parsed.lazy} for key, parsed in sorted(self.used.items())}
        temporary = self.path.with_name(f"{self.path.name}.{os.getpid()}.tmp")
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            temporary.write_text(json.dumps({"parser": self.parser, "modules": modules}))
            os.replace(temporary, self.path)  # concurrent runs: each replaces the file whole, none reads a torn one
        except OSError:
            temporary.unlink(missing_ok=True)
        self.stored = modules


def _statements(entries):
    """``(module, names)`` import statements from their JSON form (``names`` a list or null)."""
    return tuple((str(module), None if names is None else tuple(map(str, names))) for module, names in entries)


class _Package:
    """The modules of one package on disk, each parsed once (shared by every script of a run)."""

    def __init__(self, package_dir, cache, memo=None):
        self.root = Path(package_dir)
        self.name = self.root.name
        self.cache = cache
        self.memo = memo

    def path(self, module):
        """Source file of a dotted module name of the package, or None if it is not one of its modules."""
        key = ("path", module)
        if key not in self.cache:
            self.cache[key] = self._find(module)
        return self.cache[key]

    def _find(self, module):
        parts = module.split(".")
        if parts[0] != self.name:
            return None
        base = self.root.joinpath(*parts[1:])
        if (base / "__init__.py").is_file():
            return base / "__init__.py"
        if len(parts) > 1 and base.with_suffix(".py").is_file():
            return base.with_suffix(".py")
        return None

    def imports(self, module):
        if module not in self.cache:
            path = self.path(module)
            is_package = path.name == "__init__.py"
            self.cache[module] = (_parse_imports(path.read_text(), module, is_package) if self.memo is None
                                  else self.memo.imports(path.read_bytes(), module, is_package))
        return self.cache[module]

    def load(self, module, loaded):
        """Add to ``loaded`` the modules that ``import <module>`` executes: every package on its path, the module
        and, transitively, their module-level imports."""
        parts = module.split(".")
        for end in range(1, len(parts) + 1):
            name = ".".join(parts[:end])
            if name in loaded or self.path(name) is None:
                continue
            loaded.add(name)
            for imported in self.imports(name).eager:
                self.execute(imported, loaded)

    def execute(self, statement, loaded):
        """Add to ``loaded`` what one import statement ``(module, names)`` executes."""
        module, names = statement
        if self.path(module) is None:
            return
        self.load(module, loaded)
        for name in names or ():
            if self.path(f"{module}.{name}") is not None:
                self.load(f"{module}.{name}", loaded)  # from pkg import submodule
            elif name in self.imports(module).lazy:
                self.load(self.imports(module).lazy[name], loaded)  # a package's name loaded on first use

    def closure(self, statements):
        """Modules run by import statements, then by the function-level imports of every module they load (found
        once per set of statements: the rule graph's params ask again for every script)."""
        key = ("closure", tuple(statements))
        if key not in self.cache:
            self.cache[key] = frozenset(self._closure(statements))
        return set(self.cache[key])

    def _closure(self, statements):
        loaded = set()
        for statement in statements:
            self.execute(statement, loaded)
        done = set()
        while loaded - done:
            module = min(loaded - done)
            done.add(module)
            for statement in self.imports(module).deferred:
                self.execute(statement, loaded)
        return loaded


def script_imports(script: str | Path) -> list[tuple[str, list[str] | None]]:
    """Every import statement of a script, as ``(module, names)`` pairs (``names`` None for ``import a.b``);
    imports inside its functions included (they run when the script calls them).

    Parameters
    ----------
    script : path
        A Python source file (a workflow script).
    """
    imports = _parse_imports(Path(script).read_text(), "__main__", False)
    return [(module, names) for module, names in imports.eager + imports.deferred if module]


def _cached_script_imports(script, cache, memo=None):
    key = ("script", str(Path(script).resolve()))
    if key not in cache:
        if memo is None:
            cache[key] = script_imports(script)
        else:
            imports = memo.imports(Path(script).read_bytes(), "__main__", False)
            cache[key] = [(module, names) for module, names in imports.eager + imports.deferred if module]
    return cache[key]


def library_module_names(script: str | Path, package_dir: str | Path, cache: dict | None = None,
                         memo: ImportMemo | None = None) -> set[str]:
    """The dotted names of the package's modules that a script runs.

    These are the modules defining the names it imports (re-exports and lazily exported names of a package
    resolved to the module that defines them), every module those import at module level, transitively, and the
    modules imported inside the functions of any of them (run when called). The package's own top-level
    ``__init__`` is included: every import of the package runs it.

    Parameters
    ----------
    script : path
        A Python source file (a workflow script).
    package_dir : path
        The package's folder (``qsusp/``).
    cache : dict, optional
        Module name -> its parsed imports; pass the same dict for many scripts so that each module is parsed once.
    memo : ImportMemo, optional
        Parsed imports kept between runs (a module whose source is unchanged is not parsed again).

    Returns
    -------
    set of str
    """
    cache = {} if cache is None else cache
    return _Package(package_dir, cache, memo).closure(_cached_script_imports(script, cache, memo))


def library_modules(script: str | Path, package_dir: str | Path, cache: dict | None = None,
                    memo: ImportMemo | None = None) -> list[Path]:
    """The source files of the package that a script runs (see :func:`library_module_names`).

    Parameters
    ----------
    script : path
        A Python source file (a workflow script).
    package_dir : path
        The package's folder (``qsusp/``).
    cache : dict, optional
        Shared between calls so that each module is parsed once per run.
    memo : ImportMemo, optional
        Parsed imports kept between runs (see :func:`library_module_names`).

    Returns
    -------
    list of Path
        Sorted; the top-level package's ``__init__`` (its table of names, run by every script) is left out, so
        that a new public name reruns nothing.
    """
    cache = {} if cache is None else cache
    package = _Package(package_dir, cache, memo)
    names = package.closure(_cached_script_imports(script, cache, memo)) - {package.name}
    return sorted(package.path(name) for name in names)


def code_hash(paths: Iterable[str | Path], cache: dict | None = None) -> str:
    """SHA-256 (first 16 hex digits) of the contents of source files, in the order given.

    Parameters
    ----------
    paths : iterable of path
    cache : dict, optional
        Path -> digest of its contents; pass the same dict for many calls so that each file is read once.
    """
    cache = {} if cache is None else cache
    digest = hashlib.sha256()
    for path in map(Path, paths):
        if path not in cache:
            cache[path] = hashlib.sha256(path.read_bytes()).digest()
        digest.update(f"{path.parent.name}/{path.name}".encode() + b"\0" + cache[path])
    return digest.hexdigest()[:16]
