"""The SLURM profile on a real SLURM: a one-node cluster started by workflow/profiles/slurm/local-cluster.sh.

Runs where the SLURM and munge binaries are installed (Debian: ``apt-get install slurm-wlm munge``) and the
tests run as root; skipped elsewhere.
"""

import os
import re
import shutil
import socket
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest
from conftest import HANG_GUARD_S, REDUCED_STUDY
import yaml

from qsusp.bench_pipeline import copy_workflow, planned_jobs

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "workflow/profiles/slurm/local-cluster.sh"
BINARIES = ("sbatch", "squeue", "sinfo", "slurmctld", "slurmd", "munged")
CHAPTERS = ("road", "passive")
# The cluster has no job accounting, so job states come from squeue; the first status check comes 3 s after a
# submission instead of the plugin's 40 s; successful jobs keep their SLURM logs so that the test can count them.
SLURM_OPTIONS = ("--slurm-status-command", "squeue", "--slurm-init-seconds-before-status-checks", "3",
                 "--slurm-keep-successful-logs")

pytestmark = [pytest.mark.slurm, pytest.mark.workflow]


def _skip_reason():
    missing = [name for name in BINARIES if shutil.which(name) is None]
    if missing:
        return f"SLURM is not installed ({', '.join(missing)} not found; Debian: apt-get install slurm-wlm munge)"
    if os.geteuid() != 0:
        return "starting slurmd needs root"
    if os.path.lexists("/etc/slurm/slurm.conf"):
        return "/etc/slurm/slurm.conf exists: this machine has a SLURM configuration of its own (or a local " \
               "cluster still runs: workflow/profiles/slurm/local-cluster.sh stop)"
    return None


def _free_port_pair():
    """A port p with p and p + 1 free (slurmctld and slurmd)."""
    for _ in range(50):
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            port = probe.getsockname()[1]
        if port > 65000:
            continue
        try:
            with socket.socket() as a, socket.socket() as b:
                a.bind(("127.0.0.1", port))
                b.bind(("127.0.0.1", port + 1))
            return port
        except OSError:
            continue
    raise RuntimeError("no two consecutive free ports")


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    reason = _skip_reason()
    if reason:
        pytest.skip(reason)
    directory = tmp_path_factory.mktemp("slurm")
    env = {**os.environ, "QSUSP_SLURM_DIR": str(directory), "QSUSP_SLURM_PORT": str(_free_port_pair())}
    started = subprocess.run([str(SCRIPT), "start"], env=env, capture_output=True, text=True, timeout=HANG_GUARD_S)
    try:
        assert started.returncode == 0, started.stdout + started.stderr
        yield directory, {**os.environ, "SLURM_CONF": str(directory / "slurm.conf")}
    finally:
        stopped = subprocess.run([str(SCRIPT), "stop"], env=env, capture_output=True, text=True, timeout=HANG_GUARD_S)
        assert stopped.returncode == 0, stopped.stdout + stopped.stderr
        left = subprocess.run(["ps", "-eo", "pid,args"], capture_output=True, text=True).stdout
        assert str(directory) not in left, left
        assert not os.path.lexists("/etc/slurm/slurm.conf")


def _run_chapters(tmp_path, name, args, env):
    """Run each chapter in a fresh copy of the workflow; the seconds each took, the jobs and the combined log."""
    workdir = tmp_path / name
    copy_workflow(ROOT, workdir)
    # the reduced study's config, with the same relative outdir in both copies, so that tables listing output
    # paths compare equal
    config = workdir / "outdir.yaml"
    config.write_text(yaml.safe_dump({"outdir": "results"}))
    outdir = workdir / "results"
    seconds, jobs, log = {}, Counter(), ""
    for chapter in CHAPTERS:
        cmd = [sys.executable, "-m", "snakemake", *args, chapter, "--configfile", str(REDUCED_STUDY), str(config)]
        start = time.perf_counter()
        result = subprocess.run(cmd, cwd=workdir, env=env, capture_output=True, text=True, timeout=HANG_GUARD_S)
        seconds[chapter] = time.perf_counter() - start
        assert result.returncode == 0, result.stderr[-4000:]
        log += result.stdout + result.stderr
        jobs.update(planned_jobs(result.stdout + result.stderr))
    return workdir, outdir, seconds, jobs, log


def _tables(outdir):
    return {str(p.relative_to(outdir)): p.read_bytes() for p in sorted(outdir.rglob("*.csv"))}


def test_road_and_passive_run_through_slurm_byte_identical_to_a_local_run(cluster, tmp_path):
    directory, env = cluster
    workdir, outdir, slurm_seconds, jobs, log = _run_chapters(
        tmp_path, "slurm", ["--profile", "workflow/profiles/slurm", *SLURM_OPTIONS], env)
    _, local_outdir, local_seconds, local_jobs, _ = _run_chapters(tmp_path, "local", ["--cores", "2"], os.environ)

    # every job but the chapter targets went through sbatch, and SLURM ran each to completion
    assert jobs == local_jobs
    local_rules = set(re.findall(r"^localrule (\w+):", log, re.M))
    assert local_rules == set(CHAPTERS)
    remote = {rule: n for rule, n in jobs.items() if rule not in local_rules}
    logs = workdir / ".snakemake/slurm_logs"
    assert {p.name.removeprefix("rule_"): len(list(p.rglob("*.log"))) for p in logs.iterdir()} == remote
    assert len(re.findall(r"has been submitted with SLURM jobid", log)) == sum(remote.values())
    records = (directory / "log/jobcomp.txt").read_text().splitlines()
    assert len(records) == sum(remote.values()) and all("JobState=COMPLETED" in r for r in records)

    tables = _tables(outdir)
    assert "road/profiles.csv" in tables and "tables/table_4_1.csv" in tables
    assert tables == _tables(local_outdir)
    print(f"\nwall time through SLURM {slurm_seconds}, local --cores 2 {local_seconds}; "
          f"{sum(remote.values())} SLURM jobs")
