import pytest

from qsusp.bench_pipeline import benchmark_pipeline, planned_jobs

LOG = """Job stats:
job                count
---------------  -------
passive_figures        1
report_html            1
all                    1
total                  3
"""


def test_planned_jobs_reads_the_job_stats():
    assert planned_jobs(LOG) == {"passive_figures": 1, "report_html": 1, "all": 1}
    assert planned_jobs("Nothing to be done (all requested files are present and up to date).") == {}


@pytest.mark.workflow
def test_restyling_a_plot_reruns_only_that_plot(tmp_path):
    """On the smallest target that has a plot and the computation it draws (road_figures, fed by road_profiles):
    a cold run of both, a no-op rerun, and after a comment appended to the plotting script only the plot reruns.
    (That an edit of a library module plans exactly the rules that run it, over the whole rule graph, is
    test_rerun_triggers's.)"""
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    result = benchmark_pipeline(root, cores=2, plot_script="workflow/scripts/road_figures.py",
                                plot_rule="road_figures", workdir=tmp_path / "wf", targets=["road_figures"])
    assert result["cold_jobs"] == 2  # road_profiles, road_figures
    assert result["noop_nothing_to_do"]
    assert result["restyle_planned"] == ["road_figures"] and result["restyle_only_plots"]
    assert (tmp_path / "wf/results/figures/fig_3_1.png").exists()
    assert not (root / "workflow/scripts/road_figures.py").read_text().endswith("qsusp.bench_pipeline\n")
