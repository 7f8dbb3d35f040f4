"""Searches side by side (qsusp.search.lockstep): the same results as one after another, in fewer evaluator calls."""

from dataclasses import asdict

import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road
from qsusp.models import two_mass
from qsusp.search import (Bounds, DesignProblem, SLSQPSettings, Targets, best_design_search, linear_structure,
                          run_lockstep, slsqp_designs)

CAR = QuarterCar(250.0, 50.0, 180000.0, 0.0, name="test car")
ROAD = Road(5.0e-6, 2.5, 20.0)
BAND = Band(0.25, 15.0, 0.25)
SETTINGS = SLSQPSettings(population=6, spread=0.3, polish=2, fd_step=1.0e-4, maxiter=30, ftol=1.0e-10, seed=7,
                         select_tol=1.0e-4, bound_rtol=1.0e-3)
BOUNDS = Bounds(("ks", "cs"), np.array([5000.0, 100.0]), np.array([100000.0, 10000.0]))


class CountingStructure:
    """The passive two-mass car's (ks, cs) -> metrics, counting its calls and the designs it was given."""

    def __init__(self):
        self.calls, self.designs = 0, 0
        self.structure = linear_structure(lambda X: two_mass(CAR, X[:, 0], X[:, 1]), ROAD, BAND)

    def __call__(self, X):
        self.calls += 1
        self.designs += len(X)
        return self.structure(X)


def problems():
    starts = np.array([[10000.0, 800.0], [20000.0, 1500.0]])
    return [DesignProblem(f"SWS {s} cm", Targets(s / 100.0, dtl, 1.0e-3, 1.0e-3), starts, ("soft", "stiff"))
            for s, dtl in ((1.5, 1.0e4), (2.0, 1.0e4), (2.5, 1.0e4))]


def same(a, b):
    """Outcomes equal in every field but the wall time (NaN equal to NaN)."""
    a, b = asdict(a), asdict(b)
    a.pop("seconds"), b.pop("seconds")
    return np.array_equal(np.array(list(map(str, a.values()))), np.array(list(map(str, b.values()))))


def test_rows_searched_together_give_each_row_its_own_design_in_fewer_calls():
    alone = [CountingStructure() for _ in problems()]
    one_by_one = [slsqp_designs(structure, [p], BOUNDS, SETTINGS)[0] for structure, p in zip(alone, problems())]
    together = CountingStructure()
    side_by_side = slsqp_designs(together, problems(), BOUNDS, SETTINGS)
    assert all(same(a, b) for a, b in zip(one_by_one, side_by_side))
    assert together.designs == sum(s.designs for s in alone)  # the same trial designs ...
    assert [o.evaluations for o in side_by_side] == [s.designs for s in alone]  # ... each counted by its own row
    # ... in rounds of every row's and start's stencils: as many calls as the longest search makes alone
    assert together.calls == max(s.calls for s in alone) < sum(s.calls for s in alone) / 2
    assert all(o.targets_met for o in side_by_side)


def test_lockstep_runs_each_search_to_its_end_and_batches_per_structure():
    calls = {"a": [], "b": []}

    def structure(key):
        def evaluate(X):
            calls[key].append(len(X))
            return (X[:, 0] * 2.0,)
        return evaluate

    a, b = structure("a"), structure("b")

    def search(asks, offset):
        def body(ask):
            return [float(ask(np.full((k + 1, 1), offset + k))[0][0]) for k in range(asks)]
        return body

    results = run_lockstep([search(3, 0.0), search(1, 10.0), search(2, 20.0)], [a, a, b])
    assert results == [[0.0, 2.0, 4.0], [20.0], [40.0, 42.0]]
    assert calls["a"] == [1 + 1, 2, 3]  # the first round holds both searches of a, then the longer one alone
    assert calls["b"] == [1, 2]


def test_an_error_in_a_search_reaches_the_caller():
    def failing(ask):
        ask(np.zeros((1, 1)))
        raise RuntimeError("search failed")

    with pytest.raises(RuntimeError, match="search failed"):
        run_lockstep([failing, lambda ask: ask(np.zeros((2, 1)))], [lambda X: (X[:, 0],)] * 2)


def test_a_search_body_extended_by_its_caller_finds_what_the_problem_finds_alone():
    # the cs search at a held ks, its designs given their ks in front by the caller (as the inerter's stiffness study)
    ks = 20000.0
    held = CountingStructure()
    free = Bounds(("cs",), np.array([100.0]), np.array([10000.0]))
    problem = DesignProblem("cs at 1.5 cm", Targets(0.015, 1.0e4, 1.0e-3, 1.0e-3), np.array([[800.0]]), ("cs",))
    alone = slsqp_designs(lambda X: held.structure(np.column_stack([np.full(len(X), ks), X])), [problem], free,
                          SETTINGS)[0]
    body = best_design_search(problem, free, SETTINGS, "slsqp")
    from qsusp.search.outcome import _Counter
    [extended] = run_lockstep([lambda ask: body(lambda X: ask(np.column_stack([np.full(len(X), ks), X])))],
                              [_Counter(held)])
    assert same(alone, extended)
    with pytest.raises(ValueError, match="method must be one of"):
        best_design_search(problem, free, SETTINGS, "surrogate")


def test_a_linear_structure_evaluates_each_design_once_and_answers_as_the_evaluator():
    from qsusp.linear import evaluate

    built = []
    structure = linear_structure(lambda X: built.append(len(X)) or two_mass(CAR, X[:, 0], X[:, 1]), ROAD, BAND)
    X = np.array([[10000.0, 800.0], [20000.0, 1500.0], [10000.0, 800.0], [15000.0, -9000.0]])  # last: unstable
    first = structure(X)
    again = structure(np.vstack([X[1:], [[12000.0, 900.0]]]))
    assert built == [3, 1]  # the repeated design, and every design asked again, not rebuilt
    direct = evaluate(two_mass(CAR, X[:, 0], X[:, 1]), ROAD, BAND, require_stable=False)
    for key in ("rcp", "dtl", "sws"):
        assert np.array_equal(getattr(first, key), getattr(direct, key), equal_nan=True)
        assert np.array_equal(getattr(again, key)[:3], getattr(direct, key)[1:], equal_nan=True)
    assert np.isnan(first.rcp[3]) and np.isfinite(first.rcp[:3]).all()
