"""Best designs on smooth structures (the linear systems): a seeded screen, then SLSQP from the best starts."""

from __future__ import annotations

from typing import TYPE_CHECKING

import time
from dataclasses import dataclass, replace

import numpy as np
from scipy import optimize

from .lockstep import run_lockstep
from .outcome import _CountedAsk, _Counter, _scales, _select

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    from .outcome import DesignOutcome
    from .problems import Bounds, DesignProblem


__all__ = ["SLSQPSettings", "slsqp_search", "slsqp_designs"]


@dataclass(frozen=True)
class SLSQPSettings:
    """Settings of :func:`slsqp_designs` (the config's ``best.linear`` block).

    Attributes
    ----------
    population : int
        Seeded random candidates drawn around each start and screened in one batch.
    spread : float
        Standard deviation of the candidates' log-normal factor on each parameter.
    polish : int
        Number of screened candidates (every start first, then the best others) SLSQP starts from.
    fd_step : float
        Central-difference step, as a fraction of each parameter's scale.
    maxiter : int
        SLSQP iterations per start.
    ftol : float
        SLSQP's tolerance on the (normalised) objective.
    seed : int
        Seed of the candidates.
    select_tol : float
        Largest |log(SWS / target)| + max(0, log(DTL / target)) of a design counted as on the
        constraints when the least-RCP design is chosen (far below the acceptance tolerances of
        :class:`Targets`, so no design is better only by using them).
    bound_rtol : float
        A parameter is reported on a bound when within this fraction of its range of it.
    """

    population: int
    spread: float
    polish: int
    fd_step: float
    maxiter: int
    ftol: float
    seed: int
    select_tol: float
    bound_rtol: float




def _population(starts, bounds, scale, settings):
    """The starts and seeded candidates around each (log-normal factors plus a little additive noise), in bounds."""
    rng = np.random.default_rng(settings.seed)
    rows = [starts]
    for x in starts:
        factor = np.exp(settings.spread * rng.standard_normal((settings.population, x.size)))
        jitter = 0.1 * settings.spread * scale * rng.standard_normal((settings.population, x.size))
        rows.append(x * factor + jitter)
    return np.clip(np.concatenate(rows), bounds.lower, bounds.upper)


def _slsqp(evaluate_, x0, bounds, targets, scale, rcp_ref, fd_step, maxiter, ftol):
    """SLSQP from x0; the objective, constraints and their central differences from one batched stencil.

    ``fd_step`` is the central-difference step in units of ``scale``, ``maxiter`` and ``ftol`` SLSQP's own. Returns
    ``(seen, message)``: (x, rcp, dtl, sws) of every valid stencil centre, and SLSQP's exit message.
    """
    p, h = x0.size, fd_step
    cache, seen = {}, []  # seen: (x, rcp, dtl, sws) of every valid stencil centre

    def stencil(z):
        key = z.tobytes()
        if key not in cache:
            Z = np.vstack([z, z + h * np.eye(p), z - h * np.eye(p)])
            rcp, dtl, sws = evaluate_(np.clip(Z * scale, bounds.lower, bounds.upper))
            with np.errstate(invalid="ignore", divide="ignore"):
                f, c_eq, c_in = rcp / rcp_ref, np.log(sws / targets.sws), np.log(targets.dtl / dtl)
            bad = ~(np.isfinite(f) & np.isfinite(c_eq) & np.isfinite(c_in))
            # an unstable trial: a large objective far from the constraints, so that SLSQP's line search backtracks
            f, c_eq, c_in = np.where(bad, 1e3, f), np.where(bad, 10.0, c_eq), np.where(bad, -10.0, c_in)
            grad = lambda v: (v[1:p + 1] - v[p + 1:]) / (2.0 * h)
            cache.clear()
            cache[key] = (f[0], grad(f), c_eq[0], grad(c_eq), c_in[0], grad(c_in))
            if not bad[0]:
                seen.append((z * scale, rcp[0], dtl[0], sws[0]))
        return cache[key]

    lo, hi = bounds.lower / scale, bounds.upper / scale
    constraints = [{"type": "eq", "fun": lambda z: stencil(z)[2], "jac": lambda z: stencil(z)[3]},
                   {"type": "ineq", "fun": lambda z: stencil(z)[4], "jac": lambda z: stencil(z)[5]}]
    result = optimize.minimize(lambda z: stencil(z)[0], x0 / scale, jac=lambda z: stencil(z)[1], method="SLSQP",
                               bounds=list(zip(lo, hi)), constraints=constraints,
                               options={"maxiter": maxiter, "ftol": ftol})
    stencil(np.clip(result.x, lo, hi))
    return seen, result.message


def slsqp_search(problem: DesignProblem, bounds: Bounds, settings: SLSQPSettings) -> Callable:
    """The search of one problem as a lockstep body (:func:`qsusp.search.lockstep.run_lockstep`).

    A seeded population around the problem's starts is screened in one ask; SLSQP then runs from each start and
    from the best screened candidates (``settings.polish`` in all), all of them side by side, each iterate's
    objective, constraints and central differences one stencil of 2p + 1 designs, so that every round asks for the
    stencils of all the problem's SLSQP runs at once.

    Parameters
    ----------
    problem : DesignProblem
    bounds : Bounds
    settings : SLSQPSettings

    Returns
    -------
    callable
        ``body(ask) -> DesignOutcome``, ``ask(X)`` giving (rcp, dtl, sws) of the designs X.
    """
    def body(ask):
        clock = time.perf_counter()
        starts, labels, dropped = problem.usable_starts(bounds)
        counted = _CountedAsk(ask)  # the problem's own count: every member of every batch it asked for
        scale = _scales(starts, bounds)
        X = _population(starts, bounds, scale, settings)
        origin = np.concatenate([np.arange(len(starts)), np.repeat(np.arange(len(starts)), settings.population)])
        rcp, dtl, sws = counted(X)
        valid = np.isfinite(rcp) & np.isfinite(dtl) & np.isfinite(sws)
        candidates = [(X[i], rcp[i], dtl[i], sws[i], labels[origin[i]]) for i in np.flatnonzero(valid)]
        messages = []
        if candidates:
            rcp_ref = float(np.min(rcp[valid]))
            merit = np.where(valid, rcp / rcp_ref + 10.0 * problem.targets.violation(sws, dtl), np.inf)
            ranked = [i for i in np.argsort(merit, kind="stable") if np.isfinite(merit[i])]
            own = [i for i in range(len(starts)) if valid[i]]  # every valid start is polished
            chosen = list(dict.fromkeys(own + ranked))[: max(settings.polish, len(own))]
            runs = [lambda ask_, x0=X[i]: _slsqp(ask_, x0, bounds, problem.targets, scale, rcp_ref, settings.fd_step,
                                                  settings.maxiter, settings.ftol) for i in chosen]
            for i, (seen, message) in zip(chosen, run_lockstep(runs, [counted] * len(runs))):
                candidates += [(x, r, d, s, labels[origin[i]]) for x, r, d, s in seen]
                messages.append(message)
        note = f" (SLSQP: {messages[-1]})" if messages else ""
        return _select(problem, bounds, candidates, settings, counted.evaluations, time.perf_counter() - clock,
                       dropped, note)

    return body


def slsqp_designs(structure: Callable, problems: Sequence[DesignProblem], bounds: Bounds,
                  settings: SLSQPSettings) -> list[DesignOutcome]:
    """Best designs of a smooth structure, every problem searched side by side (:func:`slsqp_search`).

    Every round of the searches is one call of the structure on the stencils of all problems' SLSQP runs (and
    the first, on all their screened populations); each problem's design is the one it finds searched alone, and
    its time its share (by designs evaluated) of the searches' wall time.

    Parameters
    ----------
    structure : callable
        X (n, p) -> Metrics of shape (n,), NaN where a design is invalid.
    problems : sequence of DesignProblem
    bounds : Bounds
    settings : SLSQPSettings

    Returns
    -------
    list of DesignOutcome
    """
    clock, plain = time.perf_counter(), _Counter(structure)
    outcomes = run_lockstep([slsqp_search(problem, bounds, settings) for problem in problems], [plain] * len(problems))
    # the searches share the wall time: each its share by designs evaluated
    seconds, total = time.perf_counter() - clock, max(sum(o.evaluations for o in outcomes), 1)
    return [replace(o, seconds=seconds * o.evaluations / total) for o in outcomes]
