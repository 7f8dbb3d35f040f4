"""The surrogate search converges: an independent local search (another method, a fresh perturbed start) cannot
improve the design it returns by more than the dominance tolerance, at the same working space and tyre load."""

from dataclasses import replace

import numpy as np
import pytest
from scipy import optimize

from qsusp.linear import Metrics
from qsusp.search import Bounds, DesignProblem, SurrogateSettings, Targets, best_designs

TOLERANCE = 0.005  # the config's best.dominance_rtol: what "no better design nearby" means
SETTINGS = SurrogateSettings(iterations=3, samples=10, radius=0.2, penalty=20.0, seed=11, select_tol=1e-3,
                             bound_rtol=1e-3, polish_maxiter=30, polish_fd_step=1e-2, polish_ftol=1e-8)


def valley(X):
    """A curved, non-quadratic valley with small deterministic jumps (as the simulator's switching events give).

    RCP = exp((x1 - 2)^2 / 4 + 3 (x2 - x1^2 / 4)^2) (1 + 1e-5 sin(1e4 x1)), SWS = x1 + x2, DTL = exp(x1 - x2):
    the constrained optimum is not where a quadratic fitted around a start puts it.
    """
    x1, x2 = X[:, 0], X[:, 1]
    rcp = np.exp((x1 - 2.0) ** 2 / 4.0 + 3.0 * (x2 - x1**2 / 4.0) ** 2) * (1.0 + 1e-5 * np.sin(1e4 * x1))
    return Metrics(rcp=rcp, dtl=np.exp(x1 - x2), sws=x1 + x2)


BOX = Bounds(("x1", "x2"), [-4.0, -4.0], [4.0, 4.0])
TARGETS = Targets(sws=1.6, dtl=2.0, sws_rtol=0.005, dtl_rtol=0.005)
PROBLEM = DesignProblem("valley", TARGETS, np.array([[0.3, 1.3]]), ("published",))


def independent_improvement(structure, targets, x, rcp, seed, select_tol):
    """The RCP gain (fraction) Nelder-Mead finds from a fresh perturbation of ``x``, on designs at the targets.

    A design counts when it is on the constraints as the search's own selection counts it
    (|log SWS / target| + max(0, log DTL / target) <= ``select_tol``), so no gain comes from the tolerances.
    """
    rng = np.random.default_rng(seed)
    found = [rcp]

    def penalised(z):
        m = structure(z[None, :])
        r, d, s = float(m.rcp[0]), float(m.dtl[0]), float(m.sws[0])
        violation = max(0.0, float(targets.violation(s, d)) - select_tol)
        if violation == 0.0:
            found.append(r)
        return r / rcp + 100.0 * violation

    start = x * np.exp(0.02 * rng.standard_normal(x.size))
    simplex = np.vstack([start] + [start + 0.05 * np.eye(x.size)[k] for k in range(x.size)])
    optimize.minimize(penalised, start, method="Nelder-Mead",
                      options={"initial_simplex": simplex, "maxfev": 600, "xatol": 1e-7, "fatol": 1e-9})
    return 1.0 - min(found) / rcp


def returned(settings):
    o, = best_designs(valley, [PROBLEM], BOX, settings, "surrogate")
    assert o.targets_met
    return o, np.array([o.parameters["x1"], o.parameters["x2"]])


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_an_independent_search_cannot_improve_the_polished_design(seed):
    o, x = returned(SETTINGS)
    assert independent_improvement(valley, TARGETS, x, o.rcp, seed, SETTINGS.select_tol) <= TOLERANCE


def test_without_the_polish_the_surrogate_stops_short():
    # the check above can fail: the surrogate alone, stopped after its iterations, leaves a better design nearby
    o, x = returned(replace(SETTINGS, polish_maxiter=0))
    assert independent_improvement(valley, TARGETS, x, o.rcp, 1, SETTINGS.select_tol) > TOLERANCE


def test_the_polish_counts_its_evaluations_and_keeps_the_targets():
    bare, _ = returned(replace(SETTINGS, polish_maxiter=0))
    polished, _ = returned(SETTINGS)
    assert polished.evaluations > bare.evaluations and polished.rcp <= bare.rcp
    assert polished.targets_met and float(TARGETS.violation(polished.sws, polished.dtl)) <= SETTINGS.select_tol


def test_the_rows_polished_side_by_side_are_the_rows_polished_alone():
    # the lockstep batches every row's stencils into one call; each row's result must not depend on the others
    other = DesignProblem("valley 2", Targets(2.2, 3.0, 0.005, 0.005), np.array([[1.0, 1.0]]), ("published",))
    calls = []

    def counted(X):
        calls.append(len(X))
        return valley(X)

    together = best_designs(counted, [PROBLEM, other], BOX, SETTINGS, "surrogate")
    joint_calls = len(calls)
    alone = [best_designs(valley, [p], BOX, SETTINGS, "surrogate")[0] for p in (PROBLEM, other)]
    for a, b in zip(together, alone):
        assert a.parameters == b.parameters and a.rcp == b.rcp and a.evaluations == b.evaluations
    calls.clear()
    best_designs(counted, [PROBLEM], BOX, SETTINGS, "surrogate")
    assert joint_calls <= 1.5 * len(calls)  # the second row rides in the first's calls, not after them


def test_a_failing_simulation_reaches_the_caller():
    def broken(X):
        if len(X) == 5:  # a polish stencil (2p + 1 = 5 designs; the surrogate evaluates 2, 11 or 12 at a time)
            raise FloatingPointError("simulation blew up")
        return valley(X)

    with pytest.raises(FloatingPointError, match="blew up"):
        best_designs(broken, [PROBLEM], BOX, SETTINGS, "surrogate")
