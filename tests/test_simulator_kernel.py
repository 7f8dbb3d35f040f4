"""The simulator's kernel is compiled once per study: one signature for every caller, compiled (or loaded) by the
rule semiactive_kernel, loaded from numba's cache by every job that simulates."""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import HANG_GUARD_S
from workflow_copy import _RULE, _SCRIPT

from qsusp import Band, bench
from qsusp import semiactive as sa

ROOT = Path(__file__).resolve().parents[1]
SETTINGS = dict(lag="gate", time_constant=9.764e-3, substeps=1, transient=0.25)  # config.yaml's time constant
BAND = Band(2.0, 14.0, 2.0)  # the lines of the 0.5 s analysed window below
FS = bench.SAMPLE_RATE


def _profiles():
    t = np.arange(int(0.75 * FS)) / FS
    f = bench.BAND.frequencies
    return bench.sine_sum_profiles(t, f, bench.ROAD.psd(f), bench.BAND.df, bench.random_phases(3, f.size, 5))


def test_every_caller_runs_the_one_signature_compile_kernel_compiles():
    """Arguments of other layouts, dtypes, writeability or scalar types give the kernel the same signature: a caller
    that reached it with another would compile it again in every cold job (about 13 s of CPU)."""
    record = sa.compile_kernel()
    assert len(record["signatures"]) == 1 and record["numba"] and record["function"].endswith("_kernel_body")
    profiles = _profiles()
    law = bench._laws(bench.VEHICLE, 4, 5)
    read_only = profiles.copy()
    read_only.flags.writeable = False
    odd_law = sa.SemiActiveLaw(np.broadcast_to(np.float32(law.spring[0]), (4,)),  # read-only, float32, 0-stride
                               np.asarray(law.damper, dtype=np.float32), np.asfortranarray(law.saf), "odd law")
    odd = dict(lag="gate", time_constant=np.float32(9.764e-3), substeps=np.int32(1), transient=np.float32(0.25))
    for roads in (profiles, np.asfortranarray(profiles), profiles[::-1], read_only, profiles.astype(np.float32)):
        sa.simulate(bench.VEHICLE, law, roads, FS, band=BAND, **SETTINGS)
    sa.simulate(bench.VEHICLE, odd_law, profiles.T.copy().T, np.float32(FS), band=BAND, **odd)
    sa.simulate(bench.VEHICLE, law, profiles, FS, band=BAND, switching=False, **{**SETTINGS, "lag": "force"})
    sa.simulate_history(bench.VEHICLE, odd_law, profiles[:, ::1][1:], FS, **odd)
    sa.law_structure(bench.VEHICLE, "limited_state", read_only, FS, band=BAND, **SETTINGS)(
        np.asfortranarray([[2.0e4, -1.0e3, 1.0e3, 2.0e3], [1.5e4, -5.0e2, 8.0e2, 1.5e3]]))
    assert [str(signature) for signature in sa._kernel.signatures] == record["signatures"]
    assert "1 signature(s)" in sa.kernel_summary()


def test_a_process_after_compile_kernel_loads_the_kernel_from_the_cache_instead_of_compiling_it():
    """What the study relies on: once semiactive_kernel's process has compiled (or loaded) the kernel, another
    process that simulates finds it in numba's cache (a simulation's signature other than compile_kernel's would be
    compiled there: a miss)."""
    compile_once = "from qsusp import semiactive as sa; sa.compile_kernel(); print(sa.kernel_summary())"
    simulate = (
        "import json, numpy as np\n"
        "from qsusp import Band, bench, semiactive as sa\n"
        "t = np.arange(384) / bench.SAMPLE_RATE\n"
        "profiles = np.asfortranarray(np.sin(2.0 * np.pi * np.outer([2.0, 6.0], t)) * 1e-3)\n"
        "sa.simulate(bench.VEHICLE, bench._laws(bench.VEHICLE, 2, 1), profiles, bench.SAMPLE_RATE, lag='command',\n"
        "            time_constant=9.764e-3, substeps=2, transient=0.25, band=Band(2.0, 14.0, 2.0))\n"
        "stats = sa._kernel.stats\n"
        "print(json.dumps([sum(stats.cache_hits.values()), sum(stats.cache_misses.values())]))\n")
    env = {"PYTHONPATH": str(ROOT)}
    for code in (compile_once, simulate):
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                              env={**os.environ, **env}, timeout=HANG_GUARD_S)
        assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout.splitlines()[-1]) == [1, 0]


def test_every_simulating_rule_waits_for_the_kernel():
    """The rules whose scripts run the simulator (those declaring threads:, checked in test_rerun_triggers) take the
    kernel's record as input, so none starts before the one compile; the record is ancient (it reruns nothing)."""
    rules = {}
    for path in sorted((ROOT / "workflow" / "rules").glob("*.smk")):
        rules.update({name: body for name, body in _RULE.findall(path.read_text())})
    threaded = {name for name, body in rules.items() if re.search(r"^\s+threads:", body, re.M)}
    waiting = {name for name, body in rules.items() if re.search(r"^\s+kernel=SIMULATOR_KERNEL,", body, re.M)}
    assert threaded and waiting == threaded
    assert _SCRIPT.search(rules["semiactive_kernel"]).group(1) == "semiactive_kernel"
    rules_text = (ROOT / "workflow" / "rules" / "semiactive.smk").read_text()
    assert 'SIMULATOR_KERNEL = ancient(out("semiactive/kernel.json"))' in rules_text


@pytest.mark.workflow
def test_the_studys_simulating_jobs_loaded_the_kernel_compiled_once(study):
    """In the reduced study every job of a simulating rule logs how it got the kernel: none compiled it, each that
    simulated loaded its one signature from the cache (a job whose rows need no simulation has none); the kernel's
    record names that signature."""
    record = json.loads((study.outdir / "semiactive" / "kernel.json").read_text())
    assert len(record["signatures"]) == 1
    lines = {}
    for log in sorted((study.outdir / "logs").glob("*.log")):
        found = [line for line in log.read_text().splitlines() if "simulator kernel:" in line]
        if found:
            lines[log.stem] = found[-1]
    expected = {"semiactive_check", "semiactive_histories", "semiactive_sweep", "envelope_study",
                *(f"semiactive_designs_{n}" for n in (1, 2, 3)), *(f"best_semiactive_{n}" for n in (1, 2, 3))}
    assert expected <= set(lines) - {"semiactive_kernel"}
    loaded = set()
    for name in expected:
        match = re.search(r"kernel: (\d+) signature\(s\), (\d+) loaded from numba's cache, (\d+) compiled here",
                          lines[name])
        signatures, hits, misses = map(int, match.groups())
        assert misses == 0 and signatures == hits <= 1, (name, lines[name])
        loaded |= {name} if hits else set()
    assert {"semiactive_check", "semiactive_histories", "semiactive_sweep", "envelope_study"} <= loaded
