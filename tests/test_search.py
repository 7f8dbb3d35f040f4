"""Tests of qsusp.search: the constrained design searches and their outcome record."""

import numpy as np
import pandas as pd
import pytest

from qsusp import Band, QuarterCar, Road
from qsusp.linear import Metrics
from qsusp.models import two_mass
from qsusp.search import (METHODS, Bounds, DesignProblem, SLSQPSettings, SurrogateSettings, Targets, best_designs,
                          corrections_for, dtl_floors, ensemble_ci_pct, gain_bounds, linear_structure,
                          settings_from_config, table_problems)

SLSQP = SLSQPSettings(population=50, spread=0.3, polish=3, fd_step=1e-6, maxiter=200, ftol=1e-12, seed=3,
                      select_tol=1e-5, bound_rtol=1e-3)
SURROGATE = SurrogateSettings(iterations=15, samples=12, radius=0.3, penalty=20.0, seed=3, select_tol=1e-4,
                              bound_rtol=1e-3, polish_maxiter=30, polish_fd_step=1e-6, polish_ftol=1e-12)
SETTINGS = {"slsqp": SLSQP, "surrogate": SURROGATE}
# how close each method comes to a flat optimum: the surrogate picks the least RCP within select_tol of the
# constraints, which on this bowl may sit up to ~1e-2 from the exact point (at an RCP difference of ~1e-4)
XTOL = {"slsqp": 1e-4, "surrogate": 1.5e-2}


def bowl(X):
    """RCP = 1 + x1^2 + x2^2, SWS = x1 + x2, DTL = exp(x1 - x2): a problem with a closed-form constrained optimum."""
    x1, x2 = X[:, 0], X[:, 1]
    return Metrics(rcp=1.0 + x1**2 + x2**2, dtl=np.exp(x1 - x2), sws=x1 + x2)


def problem(sws, dtl, starts=((0.5, 0.5), (1.5, 0.2))):
    return DesignProblem("bowl", Targets(sws, dtl, 0.005, 0.005), np.array(starts), tuple(f"s{i}" for i in
                                                                                          range(len(starts))))


BOX = Bounds(("x1", "x2"), [-3.0, -3.0], [3.0, 3.0])


@pytest.mark.parametrize("method", sorted(METHODS))
def test_equality_constrained_optimum(method):
    # minimise x1^2 + x2^2 on x1 + x2 = 2 (DTL limit slack): x1 = x2 = 1
    o, = best_designs(bowl, [problem(2.0, 10.0)], BOX, SETTINGS[method], method)
    assert o.targets_met and o.status == "met" and o.reason == ""
    assert o.parameters["x1"] == pytest.approx(1.0, abs=XTOL[method]) and o.parameters["x2"] == pytest.approx(1.0, abs=XTOL[method])
    assert o.rcp == pytest.approx(3.0, rel=1e-3) and o.sws == pytest.approx(2.0, rel=1e-3)
    assert o.evaluations > 0 and o.seconds >= 0 and o.on_bound == ()


@pytest.mark.slow
@pytest.mark.parametrize("method", sorted(METHODS))
def test_active_inequality(method):
    # DTL = exp(x1 - x2) <= exp(-0.4) binds: x1 - x2 = -0.4 with x1 + x2 = 2, so x = (0.8, 1.2), RCP 3.08
    o, = best_designs(bowl, [problem(2.0, np.exp(-0.4))], BOX, SETTINGS[method], method)
    assert o.targets_met
    assert o.parameters["x1"] == pytest.approx(0.8, abs=XTOL[method]) and o.parameters["x2"] == pytest.approx(1.2, abs=XTOL[method])
    assert o.dtl <= np.exp(-0.4) * (1 + 1e-4)


@pytest.mark.parametrize("method", sorted(METHODS))
def test_bounds_are_respected_and_reported(method):
    # with x2 <= 0.7 the optimum of x1 + x2 = 2 is the bound x2 = 0.7, x1 = 1.3
    box = Bounds(("x1", "x2"), [-3.0, -3.0], [3.0, 0.7])
    o, = best_designs(bowl, [problem(2.0, 10.0, starts=((1.5, 0.5),))], box, SETTINGS[method], method)
    assert o.targets_met and o.parameters["x2"] <= 0.7
    assert o.parameters["x1"] == pytest.approx(1.3, abs=XTOL[method])
    assert o.on_bound == ("x2",)


@pytest.mark.slow
@pytest.mark.parametrize("method", sorted(METHODS))
def test_unreachable_target_is_reported_not_nan(method):
    # x1 + x2 <= 2 inside the box [-1, 1]^2: an SWS of 3 cannot be met
    box = Bounds(("x1", "x2"), [-1.0, -1.0], [1.0, 1.0])
    o, = best_designs(bowl, [problem(3.0, 10.0, starts=((0.5, 0.5),))], box, SETTINGS[method], method)
    assert not o.targets_met and o.status == "not met"
    assert "no design within the bounds meets SWS" in o.reason
    assert np.isfinite([o.rcp, o.dtl, o.sws]).all() and o.sws == pytest.approx(2.0, rel=1e-2)


def test_dtl_floor_is_the_least_dtl_on_the_sws_target():
    # least exp(x1 - x2) on x1 + x2 = 2 in the box [-3, 3]^2: x1 = -1, x2 = 3, DTL exp(-4)
    o, = dtl_floors(bowl, [problem(2.0, 1.0)], BOX, SLSQP, "slsqp")
    assert o.dtl == pytest.approx(np.exp(-4.0), rel=1e-3) and o.sws == pytest.approx(2.0, rel=1e-3)


def test_invalid_designs_everywhere_are_infeasible():
    nowhere = lambda X: Metrics(*(np.full(len(X), np.nan),) * 3)
    o, = best_designs(nowhere, [problem(2.0, 1.0)], BOX, SLSQP, "slsqp")
    assert o.status == "infeasible" and not o.targets_met and np.isnan(o.rcp)


def test_starts_outside_the_bounds_are_dropped_or_refused():
    p = problem(2.0, 10.0, starts=((0.5, 0.5), (9.0, 0.0)))
    o, = best_designs(bowl, [p], BOX, SLSQP, "slsqp")
    assert o.details["starts_outside_bounds"] == "s1" and o.targets_met
    with pytest.raises(ValueError, match="outside the bounds"):
        best_designs(bowl, [problem(2.0, 10.0, starts=((9.0, 0.0),))], BOX, SLSQP, "slsqp")


def test_method_and_settings_must_agree():
    with pytest.raises(TypeError):
        best_designs(bowl, [problem(2.0, 10.0)], BOX, SURROGATE, "slsqp")
    with pytest.raises(ValueError, match="method must be one of"):
        best_designs(bowl, [problem(2.0, 10.0)], BOX, SLSQP, "newton")


def test_settings_from_config_checks_the_keys():
    block = {"method": "surrogate", "iterations": 3, "samples": 15, "radius": 0.1, "penalty": 10.0, "seed": 1,
             "select_tol": 1e-3, "bound_rtol": 1e-3, "polish_maxiter": 10, "polish_fd_step": 1e-2, "polish_ftol": 1e-6}
    method, settings = settings_from_config(block)
    assert method == "surrogate" and settings.samples == 15
    with pytest.raises(ValueError, match="unknown"):
        settings_from_config({**block, "population": 3})
    with pytest.raises(ValueError, match="missing"):
        settings_from_config({k: v for k, v in block.items() if k != "radius"})


def test_too_few_samples_for_a_quadratic():
    few = SurrogateSettings(iterations=2, samples=5, radius=0.1, penalty=1.0, seed=1, select_tol=1e-3, bound_rtol=0.0,
                            polish_maxiter=0, polish_fd_step=1e-2, polish_ftol=1e-6)
    with pytest.raises(ValueError, match="cannot fit a quadratic"):
        best_designs(bowl, [problem(2.0, 10.0)], BOX, few, "surrogate")


def test_gain_bounds_and_corrections():
    b = gain_bounds(("k1", "k2", "k3", "k4"), 2.5e5, 2e4)
    assert list(b.lower) == [-2.5e5, -2.5e5, -2e4, -2e4] and list(b.upper) == [2.5e5, 2.5e5, 2e4, 2e4]
    entries = [{"table": "table_5_1", "row": "a3", "dtl_n": 862.0}, {"table": "table_6_1", "row": "b2", "sws_cm": 2.1}]
    assert corrections_for(entries, "table_5_1") == {("a", 3): {"dtl_n": 862.0}}
    assert corrections_for(entries, "table_7_1") == {}


def test_table_problems_targets_and_starts():
    thesis = pd.DataFrame({"group": ["a", "a", "b"], "no": [1, 2, 1], "sws_cm": [1.5, 1.5, 2.0],
                           "dtl_n": [800.0, 826.0, 770.0], "k1": [1.0, 2.0, 3.0], "k2": [-1.0, -2.0, -3.0]})
    family = pd.DataFrame({"group": ["a", "a", "b"], "no": [1, 2, 1], "targets_met": [True, False, True],
                           "k1": [1.1, 9.9, np.nan], "k2": [-1.1, -9.9, np.nan]})
    make = lambda sws, dtl: Targets(sws, dtl, 0.005, 0.005)
    problems, notes = table_problems(thesis, ["k1", "k2"], make, {("a", 2): {"dtl_n": 862.0}}, family, 2, 0.2, 7)
    a1, a2, b1 = problems
    assert a1.start_labels == ("published", "weight family", "published a2", "spread 1", "spread 2")
    assert a2.start_labels == ("published", "published a1", "spread 1", "spread 2")  # a2's family design missed
    assert a2.targets.dtl == 862.0 and "862" in notes[1] and notes[0] == ""
    assert a1.targets.sws == pytest.approx(0.015) and b1.start_labels[1] == "weight family"
    again, _ = table_problems(thesis, ["k1", "k2"], make, {}, family, 2, 0.2, 7)
    np.testing.assert_array_equal(again[0].starts, a1.starts)  # seeded


def test_ensemble_ci_by_hand():
    # mean 3, s = sqrt(2.5), t(0.975, 4) = 2.776445: half-width 2.776445 * 1.581139 / sqrt(5) = 1.963243
    assert ensemble_ci_pct([1.0, 2.0, 3.0, 4.0, 5.0], 0.95) == pytest.approx(100 * 1.963243 / 3.0, rel=1e-6)
    with pytest.raises(ValueError):
        ensemble_ci_pct([1.0], 0.95)


def test_best_full_state_law_beats_the_published_row():
    # Table 5.1 row c2 (SWS 2.5 cm, DTL 785 N, RCP 1.000): the evaluator's best full-state law meets the row, better
    vehicle = QuarterCar(body_mass=250.0, wheel_mass=50.0, tyre_stiffness=120000.0)
    structure = linear_structure(lambda X: two_mass(vehicle, gains=X, road_relative=True),
                                 Road(roughness=3.14e-6, exponent=2.5, speed=20.0), Band(f_min=0.25, f_max=15.0, df=0.25))
    p = DesignProblem("Table 5.1 c2", Targets(0.025, 785.0, 0.005, 0.005), [[22164.0, -4000.0, 1212.0, -1517.0]],
                      ("published",))
    o, = best_designs(structure, [p], gain_bounds(("k1", "k2", "k3", "k4"), 2.5e5, 2e4), SLSQP, "slsqp")
    assert o.targets_met and o.sws == pytest.approx(0.025, rel=1e-3) and o.dtl <= 785.0 * (1 + 1e-4)
    assert o.rcp < 0.98  # published 1.000; the converged optimum is about 0.970


def test_every_design_table_row_comes_from_one_outcome_record():
    from qsusp.search import OUTCOME_COLUMNS, weight_family_outcome

    met = weight_family_outcome("row a1", {"q1": 1e9, "k1": 2.0}, 1.2, 800.0, 0.015, True, "", 42, 0.5, {"J": 3.0})
    missed = weight_family_outcome("row a2", {"q1": np.nan, "k1": np.nan}, np.nan, np.nan, np.nan, False,
                                   "outside the family", 0, 0.1, status="outside family")
    assert met.status == "met" and missed.status == "outside family" and not missed.targets_met
    for outcome in (met, missed):
        record = outcome.record()
        assert set(OUTCOME_COLUMNS) <= set(record) and {"q1", "k1", "rcp", "dtl_n", "sws_cm"} <= set(record)
    assert met.record()["sws_cm"] == pytest.approx(1.5) and met.record()["J"] == 3.0
    assert "seconds" in met.record() and "seconds" not in met.record(timing=False)
    o, = best_designs(bowl, [problem(2.0, 10.0)], BOX, SLSQP, "slsqp")
    assert set(OUTCOME_COLUMNS) <= set(o.record())
