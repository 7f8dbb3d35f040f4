import json

import pytest

from qsusp import bench

KEYS = {"semiactive_sims_per_s", "baseline_sims_per_s", "semiactive_speedup_vs_solve_ivp", "batch_max_rel_error",
        "baseline_rtol", "baseline_max_rel_error", "baseline_equal_accuracy", "numpy_sims_per_s",
        "flops_per_simulation", "semiactive_flops_per_s", "peak_flops_per_s", "fraction_of_peak"}


@pytest.mark.slow
def test_bench_json_keys(capsys):
    """Smoke test of the command line with tiny sizes (figures are not checked: it is not a timed test)."""
    bench.main(["--json", "--systems", "4", "--baseline", "1", "--repeats", "1"])
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 1
    result = json.loads(lines[0])
    assert KEYS <= set(result)
    assert result["batch_sims"] == 20 and result["semiactive_sims_per_s"] > 0 and result["baseline_sims_per_s"] > 0
    # the batch scheme is close to the fine-step reference; among the default tolerances (down to 1e-8) RK45
    # reaches that accuracy, so the baseline is timed at equal accuracy
    assert result["batch_max_rel_error"] < 5e-3
    assert result["baseline_equal_accuracy"] is True and result["baseline_rtol"] >= 1e-8


def test_a_loose_baseline_is_reported_as_less_accurate():
    """With RK45 allowed only a 50 % tolerance it cannot match RK4 at 512 Hz: the figures say so (answer False)."""
    result = bench.benchmark(n_systems=2, n_baseline=1, repeats=1, rtols=(0.5,), n_numpy=0)
    assert result["baseline_rtol"] == 0.5 and result["baseline_equal_accuracy"] is False
    assert result["baseline_max_rel_error"] > 2 * result["batch_max_rel_error"]


def test_flops_per_step_counts_the_step_code():
    """The count of the gate-lag step: 4 derivative evaluations of 28 operations, 3 x 10 for the stage inputs,
    5 x 7 for the weighted sum, 9 for the recorded channels and the off count (186); without a lag each
    evaluation costs 2 fewer (no gate state to drive, only the switched force)."""
    law = bench._laws(bench.VEHICLE, 1, 1)
    assert bench.flops_per_step(bench.VEHICLE, law, "gate") == 186
    assert bench.flops_per_step(bench.VEHICLE, law, "none") == 178
