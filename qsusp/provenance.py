"""Provenance of a reproduction run: code version, configuration, packages and rule run times.

Small functions that describe where a set of results came from, for the report's
provenance section. Nothing here touches the numerics; the only I/O is reading
benchmark files (Snakemake's ``benchmark:`` TSVs) and asking git for the commit.
"""

import hashlib
import json
import subprocess
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["PACKAGES", "Provenance", "git_commit", "config_hash", "package_versions", "read_benchmarks",
           "collect"]

#: Packages whose versions the report records.
PACKAGES = ("qsusp", "numpy", "scipy", "control", "pandas", "matplotlib", "numba", "jinja2", "snakemake",
            "weasyprint")


def git_commit(root):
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


def config_hash(config):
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


def package_versions(names=PACKAGES):
    """Installed version of each named distribution (``"not installed"`` when absent).

    Returns
    -------
    dict
        name -> version string, in the order given.
    """
    versions = {}
    for name in names:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def _read_tsv(path):
    try:
        frame = pd.read_csv(path, sep="\t", na_values=["-", "NA"])
    except (pd.errors.EmptyDataError, pd.errors.ParserError):
        return None
    if not len(frame):
        return None
    last = frame.iloc[-1]
    return tuple(float(last.get(column, float("nan"))) for column in ("s", "max_rss", "cpu_time"))


def read_benchmarks(directory, rules=None):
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
    timings: pd.DataFrame

    @property
    def total_seconds(self):
        """Sum of the rules' recorded wall-clock times (rules without a record count 0)."""
        return float(self.timings["seconds"].fillna(0).sum())


def collect(root, config, benchmark_dir, rules=None, generated=None):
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
