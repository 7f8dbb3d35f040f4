"""Benchmark of the workflow itself: ``python -m qsusp.bench_pipeline --json`` (or ``python -m qsusp.bench --pipeline``).

Three measurements on a private copy of the workflow (so that the edit of step 3
never touches the repository) with a fresh output directory:

1. cold run: ``snakemake --cores N`` from nothing to the report;
2. no-op rerun: the same command again (must find nothing to do);
3. restyling: a comment appended to a plotting script; the dry run must plan only
   that rule and the report (Snakemake's ``code`` rerun trigger), then the real
   rerun is timed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

if TYPE_CHECKING:
    from collections.abc import Sequence

__all__ = ["WORKFLOW_PATHS", "copy_workflow", "planned_jobs", "benchmark_pipeline", "main"]

#: What a workflow copy needs (relative to the repository root).
WORKFLOW_PATHS = ("Snakefile", "config.yaml", "workflow", "report")

#: Rules that a changed figure legitimately reruns besides its own.
REPORT_RULES = {"report_html", "report_part", "report_pdf", "all", "report"}


def copy_workflow(root: str | Path, destination: str | Path) -> None:
    """Copy the workflow files of ``root`` (not its results) into ``destination``.

    Parameters
    ----------
    root : path
        The workflow's folder (with the Snakefile).
    destination : path
        Created if missing.
    """
    root, destination = Path(root), Path(destination)
    destination.mkdir(parents=True, exist_ok=True)
    for name in WORKFLOW_PATHS:
        source = root / name
        if source.is_dir():
            shutil.copytree(source, destination / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(source, destination / name)


def planned_jobs(text: str) -> dict:
    """Rule -> job count from the "Job stats" table of a Snakemake (dry-)run log ({} when nothing to do).

    Parameters
    ----------
    text : str
        The run's output (stdout and stderr).

    Returns
    -------
    dict
        Rule name -> number of jobs.
    """
    match = re.search(r"Job stats:\n.*?\n-+\s+-+\n(.*?)\n\s*total\s+\d+", text, re.S)
    if not match:
        return {}
    jobs = {}
    for line in match.group(1).splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit():
            jobs[parts[0]] = int(parts[1])
    return jobs


def _snakemake(workdir, cores, *args):
    cmd = [sys.executable, "-m", "snakemake", "--cores", str(cores), "--nolock", *args]
    start = time.perf_counter()
    result = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed in {workdir}:\n{result.stderr[-4000:]}")
    return elapsed, result.stdout + result.stderr


def benchmark_pipeline(root: str | Path, cores: int = 2, plot_script: str = "workflow/scripts/passive_figures.py",
                       plot_rule: str = "passive_figures", workdir: str | Path | None = None,
                       targets: Sequence[str] = ()) -> dict:
    """Time a cold run, a no-op rerun and a rerun after a plotting script changes.

    Parameters
    ----------
    root : path
        Repository root (holding ``Snakefile``).
    cores : int
    plot_script, plot_rule : str
        The plotting script edited in step 3 and the rule that runs it.
    workdir : path, optional
        Where the copy goes (kept); by default a temporary folder, removed afterwards.
    targets : sequence of str
        Snakemake targets (default: the default target, everything).

    Returns
    -------
    dict
        ``cold_s, cold_jobs, noop_s, noop_nothing_to_do, restyle_planned, restyle_only_plots, restyle_s``
        and the settings.
    """
    temporary = workdir is None
    workdir = Path(tempfile.mkdtemp(prefix="qsusp-bench-") if temporary else workdir)
    try:
        copy_workflow(root, workdir)
        cold_s, log = _snakemake(workdir, cores, *targets)
        cold_jobs = sum(planned_jobs(log).values())
        noop_s, log = _snakemake(workdir, cores, *targets)
        nothing = "Nothing to be done" in log
        with open(workdir / plot_script, "a") as handle:
            handle.write("\n# restyled by qsusp.bench_pipeline\n")
        _, log = _snakemake(workdir, cores, "-n", *targets)
        planned = planned_jobs(log)
        restyle_s, _ = _snakemake(workdir, cores, *targets)
    finally:
        if temporary:
            shutil.rmtree(workdir, ignore_errors=True)
    return {
        "cores": cores,
        "cold_s": round(cold_s, 2),
        "cold_jobs": cold_jobs,
        "noop_s": round(noop_s, 2),
        "noop_nothing_to_do": nothing,
        "restyle_script": plot_script,
        "restyle_planned": sorted(planned),
        "restyle_only_plots": set(planned) <= {plot_rule, *REPORT_RULES, *targets} and plot_rule in planned,
        "restyle_s": round(restyle_s, 2),
    }


def main(argv: list[str] | None = None) -> dict:
    """Command line: ``python -m qsusp.bench_pipeline [--json] [--cores N] [--root DIR] [targets...]``.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    dict
        The benchmark's figures (also printed).
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON line")
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--root", default=".", help="repository root (default: the current folder)")
    parser.add_argument("--plot-script", default="workflow/scripts/passive_figures.py")
    parser.add_argument("--plot-rule", default="passive_figures")
    parser.add_argument("--workdir", help="keep the workflow copy and its results here")
    parser.add_argument("targets", nargs="*", help="snakemake targets (default: everything)")
    args = parser.parse_args(argv)
    result = benchmark_pipeline(args.root, args.cores, args.plot_script, args.plot_rule, args.workdir, args.targets)
    print_result(result, args.json)
    return result


def print_result(result, as_json):
    """Print a benchmark's result as one sorted JSON line or as aligned ``key value`` lines."""
    if as_json:
        print(json.dumps(result, sort_keys=True))
        return
    width = max(len(key) for key in result) + 2
    for key, value in result.items():
        print(f"{key:{width}s} {value}")


if __name__ == "__main__":
    main()
