"""Best designs on noisy, batch-efficient structures (the semi-active simulations): a batched
trust-region quadratic response surface, every start of every row simulated in one call per iteration, then a
constrained polish of each row's best design on the simulator itself."""

from __future__ import annotations

from typing import TYPE_CHECKING

import functools
import time
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from .lockstep import run_lockstep
from .outcome import _CountedAsk, _Counter, _scales, _select
from .slsqp import _slsqp

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    from ..linear import Metrics
    from .outcome import DesignOutcome
    from .problems import Bounds, DesignProblem


__all__ = ["SurrogateSettings", "surrogate_designs"]


@dataclass(frozen=True)
class SurrogateSettings:
    """Settings of :func:`surrogate_designs` (the config's ``best.semiactive`` block).

    Attributes
    ----------
    iterations : int
        Trust-region iterations.
    samples : int
        Latin-hypercube designs per start and iteration (at least the (p + 1)(p + 2) / 2
        terms of a quadratic in p parameters).
    radius : float
        Initial trust radius, as a fraction of each parameter's scale.
    penalty : float
        Weight of the constraint violation against log RCP when a centre moves.
    seed : int
        Seed of the samples.
    select_tol, bound_rtol : float
        As in :class:`SLSQPSettings`.
    polish_maxiter : int
        SLSQP iterations of the final polish of each row's best design on the simulated metrics themselves
        (the same road profiles throughout: common random numbers, so the metrics are a deterministic function
        of the design); 0 leaves the surrogate's design as it is.
    polish_fd_step : float
        Central-difference step of the polish, as a fraction of each parameter's magnitude: above the
        switching noise of the simulation, far below the trust radius.
    polish_ftol : float
        SLSQP's tolerance on the objective (RCP over the surrogate design's RCP) of the polish.
    """

    iterations: int
    samples: int
    radius: float
    penalty: float
    seed: int
    select_tol: float
    bound_rtol: float
    polish_maxiter: int
    polish_fd_step: float
    polish_ftol: float




@functools.lru_cache(maxsize=None)
def _upper_pairs(p):
    """The index pairs (i, j), i <= j, of a quadratic in p parameters (made once per p: the surrogate step's
    SLSQP evaluates the fitted quadratics thousands of times per table)."""
    i, j = np.triu_indices(p)
    i.flags.writeable = j.flags.writeable = False
    return i, j


def _quadratic_features(d):
    """Columns 1, d_i, d_i d_j (i <= j) of a quadratic in d (n, p)."""
    n, p = d.shape
    i, j = _upper_pairs(p)
    return np.hstack([np.ones((n, 1)), d, d[:, i] * d[:, j]])


def _quadratic_at(x):
    """:func:`_quadratic_features` of one point x (p,), as a vector (the same values, without the 2-D stacking)."""
    i, j = _upper_pairs(x.size)
    return np.concatenate([[1.0], x, x[i] * x[j]])


def _quadratic_gradient(coef, d):
    """Gradient at d (p,) of the quadratic with coefficients ``coef`` in :func:`_quadratic_features` order."""
    p = d.size
    i, j = _upper_pairs(p)
    g = coef[1:p + 1].copy()
    c = coef[p + 1:]
    np.add.at(g, i, c * d[j])
    np.add.at(g, j, c * d[i])
    return g


def _surrogate_step(d, y, targets, lo, hi):
    """Minimise the fitted log RCP subject to the fitted log SWS = target and log DTL <= target, within [lo, hi].

    Parameters
    ----------
    d : ndarray, shape (n, p)
        Sample offsets from the centre in trust-radius units.
    y : ndarray, shape (n, 3)
        log RCP, log SWS, log DTL at the samples.

    Returns
    -------
    ndarray, shape (p,)
        The proposed offset.
    """
    coef = np.linalg.lstsq(_quadratic_features(d), y, rcond=None)[0]
    value = lambda x, k: float(_quadratic_at(x) @ coef[:, k])
    gradient = lambda x, k: _quadratic_gradient(coef[:, k], x)
    log_sws, log_dtl = np.log(targets.sws), np.log(targets.dtl)
    constraints = [{"type": "eq", "fun": lambda x: value(x, 1) - log_sws, "jac": lambda x: gradient(x, 1)},
                   {"type": "ineq", "fun": lambda x: log_dtl - value(x, 2), "jac": lambda x: -gradient(x, 2)}]
    x0 = np.clip(np.zeros(d.shape[1]), lo, hi)
    result = optimize.minimize(lambda x: value(x, 0), x0, jac=lambda x: gradient(x, 0), method="SLSQP",
                               bounds=list(zip(lo, hi)), constraints=constraints, options={"maxiter": 100})
    return np.clip(result.x, lo, hi)


def surrogate_designs(structure: Callable[[np.ndarray], Metrics], problems: Sequence[DesignProblem], bounds: Bounds,
                      settings: SurrogateSettings) -> list[DesignOutcome]:
    """Best designs of a batch-efficient structure, every problem and start advanced together.

    A trust-region response-surface method: each start of each problem has a centre and a
    radius; per iteration, ``settings.samples`` seeded Latin-hypercube designs in each
    trust box and the previous proposals are evaluated in ONE call of ``structure``; a
    quadratic in the normalised parameters is fitted by least squares to log RCP, log SWS
    and log DTL (which smooths the simulation's switching noise), and SLSQP solves the
    fitted constrained problem within the box. The centre moves to the best evaluated
    design by log RCP + ``settings.penalty`` x violation; the radius halves when no design
    of the iteration improved on the centre.

    The time of each problem is its share (by designs evaluated) of the joint wall time.

    Parameters
    ----------
    structure, problems, bounds
        As for :func:`slsqp_designs`.
    settings : SurrogateSettings

    Returns
    -------
    list of DesignOutcome
    """
    from scipy.stats import qmc

    clock = time.perf_counter()
    p = len(bounds.names)
    if settings.samples < (p + 1) * (p + 2) // 2:
        raise ValueError(f"surrogate_designs: {settings.samples} samples cannot fit a quadratic in {p} parameters")
    runs = []  # one per (problem, start): problem index, label, scale, centre z, radius, centre merit
    prepared = []
    for k, problem in enumerate(problems):
        starts, labels, dropped = problem.usable_starts(bounds)
        scale = _scales(starts, bounds)
        prepared.append((scale, dropped))
        runs += [dict(problem=k, label=label, scale=scale, z=x / scale, radius=settings.radius, merit=np.inf)
                 for x, label in zip(starts, labels)]
    candidates = [[] for _ in problems]
    evaluations = np.zeros(len(problems), dtype=int)
    sampler = qmc.LatinHypercube(d=p, seed=settings.seed)

    def merit(run, rcp, dtl, sws):
        violation = problems[run["problem"]].targets.violation(sws, dtl)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(np.isfinite(rcp) & (rcp > 0), np.log(rcp) + settings.penalty * violation, np.inf)

    proposals = [np.zeros((0, p)) for _ in runs]
    for iteration in range(settings.iterations + 1):
        unit = 2.0 * sampler.random(settings.samples) - 1.0
        blocks = []
        for run, proposal in zip(runs, proposals):
            offsets = np.vstack([np.zeros((1, p)), proposal, unit]) if iteration < settings.iterations else \
                np.vstack([np.zeros((1, p)), proposal])
            blocks.append(offsets)
        Z = [run["z"] + run["radius"] * offsets for run, offsets in zip(runs, blocks)]
        X = np.vstack([np.clip(z * run["scale"], bounds.lower, bounds.upper) for z, run in zip(Z, runs)])
        m = structure(X)
        rcp, dtl, sws = (np.asarray(a, dtype=float).reshape(-1) for a in (m.rcp, m.dtl, m.sws))
        at = 0
        for r, (run, z) in enumerate(zip(runs, Z)):
            n = len(z)
            x, f, d, s = X[at:at + n], rcp[at:at + n], dtl[at:at + n], sws[at:at + n]
            at += n
            evaluations[run["problem"]] += n
            valid = np.isfinite(f) & np.isfinite(d) & np.isfinite(s)
            candidates[run["problem"]] += [(x[i], f[i], d[i], s[i], run["label"]) for i in np.flatnonzero(valid)]
            score = merit(run, f, d, s)
            best = int(np.argmin(score))
            improved = score[best] < run["merit"] - 1e-12
            if improved:
                run["z"], run["merit"] = x[best] / run["scale"], float(score[best])
            elif iteration > 0:
                run["radius"] *= 0.5
            if iteration == settings.iterations:
                continue
            # fit on this iteration's samples around the (old) centre, propose a step from the new centre
            sample = valid & (f > 0)
            offsets = (x[sample] / run["scale"] - run["z"]) / run["radius"]
            if sample.sum() < (p + 1) * (p + 2) // 2:
                proposals[r] = np.zeros((0, p))
                continue
            y = np.log(np.column_stack([f[sample], s[sample], d[sample]]))
            lo = np.maximum(-1.0, (bounds.lower / run["scale"] - run["z"]) / run["radius"])
            hi = np.minimum(1.0, (bounds.upper / run["scale"] - run["z"]) / run["radius"])
            proposals[r] = _surrogate_step(offsets, y, problems[run["problem"]].targets, lo, hi)[None, :]
    seconds = time.perf_counter() - clock
    total = max(int(evaluations.sum()), 1)
    outcomes = [_select(problem, bounds, candidates[k], settings, int(evaluations[k]),
                        seconds * evaluations[k] / total, prepared[k][1]) for k, problem in enumerate(problems)]
    return _polish(structure, problems, bounds, settings, outcomes, candidates, [d for _, d in prepared])


def _polish(structure, problems, bounds, settings, outcomes, candidates, dropped):
    """Every problem's surrogate design polished by SLSQP on the simulated metrics (a local optimum of them).

    The trust-region surrogate stops where its fitted quadratics stop improving, short of the simulator's own
    constrained optimum; SLSQP from that design, with central differences on the same (common random number) road
    profiles, converges to it. The problems' SLSQP runs advance side by side, their stencils simulated in one call
    (:func:`qsusp.search.lockstep.run_lockstep`); each outcome is chosen again from every design either search
    evaluated, and its time is its share (by designs evaluated) of the polish's wall time.
    """
    if settings.polish_maxiter <= 0:
        return outcomes
    clock = time.perf_counter()
    todo, jobs = [], []
    for k, outcome in enumerate(outcomes):
        x0 = np.array([outcome.parameters[name] for name in bounds.names], dtype=float)
        if not (np.all(np.isfinite(x0)) and np.isfinite(outcome.rcp)):
            continue
        scale = _scales(x0[None, :], bounds)  # the design's own magnitudes: the step is relative to each gain
        jobs.append(lambda evaluate, x0=x0, scale=scale, targets=problems[k].targets, rcp=outcome.rcp: _slsqp(
            evaluate, x0, bounds, targets, scale, rcp, settings.polish_fd_step, settings.polish_maxiter,
            settings.polish_ftol))
        todo.append(k)
    asks = [None] * len(jobs)  # each job's ask, counting its designs (its share of the polish's time)

    def counted(job, k):
        def body(ask):
            asks[k] = _CountedAsk(ask)
            return job(asks[k])
        return body

    results = run_lockstep([counted(job, k) for k, job in enumerate(jobs)], [_Counter(structure)] * len(jobs))
    seconds = time.perf_counter() - clock
    counts = [ask.evaluations for ask in asks]
    total = max(sum(counts), 1)
    outcomes = list(outcomes)
    for k, (seen, message), count in zip(todo, results, counts):
        o = outcomes[k]
        polished = candidates[k] + [(x, r, d, s, o.start) for x, r, d, s in seen]
        outcomes[k] = _select(problems[k], bounds, polished, settings, o.evaluations + count,
                              o.seconds + seconds * count / total, dropped[k], note=f" (polish: {message})")
    return outcomes


#: Design methods by name: (function (structure, problems, bounds, settings) -> list of DesignOutcome, settings class).
