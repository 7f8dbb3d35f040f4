import json

from qsusp import bench

KEYS = {"semiactive_sims_per_s", "baseline_sims_per_s", "semiactive_speedup_vs_solve_ivp", "batch_max_rel_error",
        "baseline_rtol", "baseline_max_rel_error", "baseline_equal_accuracy", "numpy_sims_per_s"}


def test_bench_json_keys(capsys):
    """Smoke test of the command line with tiny sizes (figures are not checked: it is not a timed test)."""
    bench.main(["--json", "--systems", "4", "--baseline", "1", "--repeats", "1"])
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 1
    result = json.loads(lines[0])
    assert KEYS <= set(result)
    assert result["batch_sims"] == 20 and result["semiactive_sims_per_s"] > 0 and result["baseline_sims_per_s"] > 0
    assert result["semiactive_speedup_vs_solve_ivp"] == result["semiactive_sims_per_s"] / result["baseline_sims_per_s"]
    # the batch scheme is close to the fine-step reference; solve_ivp is run until it is at least as close
    assert result["batch_max_rel_error"] < 5e-3
    assert result["baseline_equal_accuracy"] == (result["baseline_max_rel_error"] <= result["batch_max_rel_error"])
