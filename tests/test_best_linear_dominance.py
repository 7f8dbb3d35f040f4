"""The linear best tables are judged against their published laws as the one evaluator gives them, as the
semi-active ones are: ``dominates_published`` and, where a row does not dominate, the reason."""

import numpy as np
import pandas as pd

from qsusp.linear import Metrics
from qsusp.search import Bounds, SLSQPSettings, best_table, judge_against_published, DesignOutcome, dominance_reasons

SLSQP = SLSQPSettings(population=40, spread=0.3, polish=3, fd_step=1e-6, maxiter=200, ftol=1e-12, seed=3,
                      select_tol=1e-5, bound_rtol=1e-3)


def bowl(X):
    """RCP = 1 + k1^2 + k2^2, SWS = k1 + k2, DTL = exp(k1 - k2) (the optimum at SWS s: k1 = k2 = s / 2)."""
    k1, k2 = X[:, 0], X[:, 1]
    return Metrics(rcp=1.0 + k1**2 + k2**2, dtl=np.exp(k1 - k2), sws=k1 + k2)


def thesis_rows(laws):
    """A published table whose printed SWS and DTL are the laws' own (as a forward reproduction gives them)."""
    laws = np.asarray(laws, dtype=float)
    m = bowl(laws)
    return pd.DataFrame({"group": ["a"] * len(laws), "no": np.arange(1, len(laws) + 1), "k1": laws[:, 0],
                         "k2": laws[:, 1], "rcp": m.rcp, "dtl_n": m.dtl, "sws_cm": 100 * m.sws})


def table(laws, bounds):
    from qsusp.search import DesignProblem, Targets

    thesis = thesis_rows(laws)
    problems = [DesignProblem(f"row {k}", Targets(r["sws_cm"] / 100, r["dtl_n"], 0.005, 0.005),
                              np.array([[r["k1"], r["k2"]], [0.3, 0.2]]), ("published", "other"))
                for k, (_, r) in enumerate(thesis.iterrows())]
    frame, outcomes = best_table(thesis, problems, [""] * len(thesis), bowl, bounds, SLSQP, "slsqp", ["k1", "k2"],
                                 dominance_rtol=0.005)
    return thesis, frame, outcomes


def test_a_best_design_dominates_a_published_law_off_the_optimum():
    thesis, frame, _ = table([[0.8, 0.2], [0.5, 0.5]], Bounds(("k1", "k2"), [-3.0, -3.0], [3.0, 3.0]))
    assert frame["dominates_published"].tolist() == [True, True]
    assert np.allclose(frame["rcp_published_sim"], thesis["rcp"]) and np.allclose(frame["dtl_published_sim_n"],
                                                                                   thesis["dtl_n"])
    assert frame.columns[-1] == "dominates_published"
    assert frame["rcp"].iloc[0] < thesis["rcp"].iloc[0] * 0.99  # the off-optimum law is beaten, not just matched


def test_a_published_law_outside_the_bounds_is_named_as_the_reason():
    # the published a1 needs k1 = 2.5 (beyond the bound 1.0): the structure searched cannot reach its SWS of 3 cm
    thesis, frame, _ = table([[2.5, 0.5], [0.5, 0.5]], Bounds(("k1", "k2"), [-1.0, -1.0], [1.0, 1.0]))
    assert frame["dominates_published"].tolist() == [False, True]
    assert "outside the searched bounds (k1)" in frame["reason"].iloc[0]
    assert "does not dominate" not in str(frame["reason"].iloc[1])


def test_the_reasons_name_the_higher_metric_and_the_published_law_off_its_row():
    outcome = DesignOutcome("row", {"k1": 0.5, "k2": 0.5}, 1.5, 823.0, 0.025, True, "met", "", 1, 0.0,
                            details={"sws_target_cm": 2.5, "dtl_target_n": 823.0})
    published = Metrics(rcp=np.array([1.6]), dtl=np.array([818.7]), sws=np.array([0.0225]))
    bounds = Bounds(("k1", "k2"), [-1.0, -1.0], [1.0, 1.0])
    why, = dominance_reasons([outcome], published, 0.005, np.array([[0.4, 0.4]]), bounds)
    assert "DTL 823.0 N is above the published law's 818.7 N" in why and "limit 823.0 N" in why
    assert "at SWS 2.25 cm, not the row's 2.5 cm" in why and "RCP" not in why
    frame = judge_against_published(pd.DataFrame({"reason": [""]}), [outcome], published, np.array([[0.4, 0.4]]),
                                    bounds, 0.005)
    assert not frame["dominates_published"].iloc[0] and frame["reason"].iloc[0] == why
