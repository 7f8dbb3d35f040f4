"""Provenance of a reproduction run: code version, configuration, packages and rule run times.

Small functions that describe where a set of results came from, for the report's
provenance section. Nothing here touches the numerics; the only I/O is reading
benchmark files (Snakemake's ``benchmark:`` TSVs) and asking git for the commit.
"""

import ast
import hashlib
import json
import platform
import re
import subprocess
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np

__all__ = ["PACKAGES", "Provenance", "git_commit", "config_hash", "package_versions", "read_benchmarks",
           "collect", "library_modules", "code_hash"]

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
    import pandas as pd  # imported where used: the Snakefile hashes library code through this module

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
    """

    generated: str
    commit: str
    config_hash: str
    packages: dict
    timings: "pandas.DataFrame"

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
    return Provenance(generated=generated, commit=git_commit(root), config_hash=config_hash(config),
                      packages=package_versions(), timings=read_benchmarks(benchmark_dir, rules))


#: Import statements at the start of a line (any indentation), parenthesised name lists included.
_IMPORT_LINE = re.compile(r"^[ \t]*(?:from[ \t]+[\w.]+[ \t]+import[ \t]+(?:\([^)]*\)|[^\n]*)|import[ \t]+[^\n]*)", re.M)


def _import_statements(source):
    """The import statements of a source, parsed one by one (much faster than walking the whole module's tree)."""
    statements = []
    for match in _IMPORT_LINE.finditer(source):
        text = match.group(0).strip().split("#")[0].rstrip("\\ ")
        try:
            statements.extend(ast.parse(text).body)
        except SyntaxError:  # an 'import' in a docstring or a string, not a statement
            continue
    return statements


def _imported(tree, package, current=None):
    """Module names of ``package`` that a parsed source imports (``current``: its own module, for relative imports)."""
    found = set()
    for node in tree:
        if isinstance(node, ast.Import):
            found |= {alias.name.split(".")[1] for alias in node.names if alias.name.startswith(package + ".")}
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0 and node.module == package or node.level == 1 and current and not node.module:
                found |= {alias.name for alias in node.names}  # from qsusp import x / from . import x
            elif node.level == 0 and node.module and node.module.startswith(package + "."):
                found.add(node.module.split(".")[1])
            elif node.level == 1 and current and node.module:
                found.add(node.module.split(".")[0])
    return found


def library_modules(script: "str | Path", package_dir: "str | Path", cache: dict | None = None) -> list[Path]:
    """The modules of a package that a script uses, directly or through the modules it imports.

    Parameters
    ----------
    script : path
        A Python source file (a workflow script).
    package_dir : path
        The package's folder (``qsusp/``).
    cache : dict, optional
        Module name -> the package modules it imports; pass the same dict for many scripts
        so that each module is parsed once.

    Returns
    -------
    list of Path
        Source files of the package, sorted; names that are not modules (``from qsusp import Band``)
        are left out, and so is the package's ``__init__``.
    """
    package_dir = Path(package_dir)
    package = package_dir.name
    cache = {} if cache is None else cache
    pending = _imported(_import_statements(Path(script).read_text()), package)
    seen = set()
    while pending:
        name = pending.pop()
        path = package_dir / f"{name}.py"
        if name in seen or not path.exists():
            continue
        seen.add(name)
        if name not in cache:
            cache[name] = _imported(_import_statements(path.read_text()), package, current=name)
        pending |= cache[name]
    return sorted(package_dir / f"{name}.py" for name in seen)


def code_hash(paths: "Iterable[str | Path]") -> str:
    """SHA-256 (first 16 hex digits) of the contents of source files, in the order given.

    Parameters
    ----------
    paths : iterable of path-like
        Each file's name and bytes enter the hash.

    Returns
    -------
    str
    """
    digest = hashlib.sha256()
    for path in paths:
        digest.update(Path(path).name.encode() + b"\0" + Path(path).read_bytes() + b"\0")
    return digest.hexdigest()[:16]
