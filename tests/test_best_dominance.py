"""Best designs against the published laws as simulated: the dominance test and DTL floors that are lower bounds."""

import numpy as np

from qsusp.linear import Metrics
from qsusp.search import DesignOutcome, DesignProblem, Targets, dominates, dtl_floor_bound


def outcome(rcp, dtl, sws, met=True):
    return DesignOutcome("row", {"k1": 1.0}, rcp, dtl, sws, met, "met" if met else "dtl", "", 1, 0.0)


def problem(sws):
    return DesignProblem("row", Targets(sws, 800.0, 0.005, 0.005), np.zeros((1, 1)), ("published",))


def test_dominates_needs_the_targets_and_no_higher_rcp_or_dtl():
    published = Metrics(rcp=np.array([1.0, 1.0, 1.0, 1.0]), dtl=np.array([800.0, 800.0, 800.0, 800.0]),
                        sws=np.full(4, 0.025))
    found = [outcome(0.99, 799.0, 0.025), outcome(1.004, 803.0, 0.025), outcome(1.01, 790.0, 0.025),
             outcome(0.9, 700.0, 0.025, met=False)]
    assert dominates(found, published, 0.005).tolist() == [True, True, False, False]


def test_floors_are_never_above_a_design_found_at_the_same_working_space():
    outcomes = [outcome(1.0, 782.4, 0.025, met=False), outcome(1.1, 770.0, 0.02501), outcome(0.9, 700.0, 0.020)]
    problems = [problem(0.025), problem(0.025), problem(0.020)]
    floors = dtl_floor_bound([786.9, np.nan, 650.0], outcomes, problems)
    # row 1's floor search stopped at 786.9 N, but designs at 2.5 cm reach 770 N: that is the floor
    assert floors[0] == 770.0 and np.isnan(floors[1]) and floors[2] == 650.0
    for k, p in enumerate(problems):  # the bound holds against every design of the table at the row's SWS
        if np.isfinite(floors[k]):
            assert all(o.dtl >= floors[k] for o in outcomes if abs(o.sws / p.targets.sws - 1) <= p.targets.sws_rtol)
