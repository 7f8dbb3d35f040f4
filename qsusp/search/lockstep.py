"""Many iterative searches in lockstep, their trial designs evaluated together: one structure call per round.

A search written as ordinary blocking code (scipy's SLSQP calls its objective and waits for the answer) asks for
the metrics of a few designs at a time: a stencil of 2p + 1 designs per iterate. Run one after another, each such
ask is one evaluator call of a few designs, and the call's fixed cost (building the models, the frequency lines'
arrays, numpy's per-call overhead) is much of its time. :func:`run_lockstep` runs many searches side by side
instead: each runs as a greenlet (a coroutine with its own stack, switched in user space: no thread, no lock, no
system call) until it asks, the asks of every search still running are gathered, and every structure is called
once per round on the concatenation of its searches' designs. The searches take turns in the order given, so each
sees exactly what it would see alone: the designs it asked for, evaluated by the same structure, and its result is
the same, bit for bit, as long as the structure's value for a design does not depend on the other designs of its
batch (true of the one linear evaluator and of the simulator, whose every step acts on each design separately).
Lockstep runs nest: a search may itself run searches in lockstep (a problem's SLSQP runs from several starts),
its rounds then being its own asks.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence


__all__ = ["run_lockstep"]


class _Finished:
    """What a search's greenlet hands back when its body returns (an ask hands back its designs)."""

    def __init__(self, result):
        self.result = result


def run_lockstep(bodies: Sequence[Callable], structures: Sequence[Callable]) -> list:
    """Run searches side by side, every round's asks of one structure evaluated in one call.

    Parameters
    ----------
    bodies : sequence of callable
        ``body(ask) -> result``: a search that calls ``ask(X)`` (X of shape (n, p)) for the values of
        its structure at n designs, as often as it likes, and returns its result.
    structures : sequence of callable
        Per search, its structure ``X (N, p) -> tuple of arrays of shape (N,)`` (e.g. a
        :class:`qsusp.search.outcome._Counter`'s plain (rcp, dtl, sws)); searches given the same
        object share its calls.

    Returns
    -------
    list
        Each search's result, in the order given. An exception raised by a search or a structure
        reaches the caller.
    """
    from greenlet import getcurrent, greenlet

    coordinator = getcurrent()

    def ask(X):  # from a search: hand the designs to the coordinator, resume with their values
        return coordinator.switch(np.atleast_2d(np.asarray(X, dtype=float)))

    searches = [greenlet(lambda body=body: _Finished(body(ask))) for body in bodies]  # children of this greenlet
    results, pending = [None] * len(searches), {}

    def step(k, handed):
        if isinstance(handed, _Finished):
            results[k] = handed.result
        else:
            pending[k] = handed

    for k, search in enumerate(searches):  # every search runs to its first ask
        step(k, search.switch())
    while pending:
        groups = {}  # structure -> its asking searches, in the order given
        for k in sorted(pending):
            groups.setdefault(id(structures[k]), []).append(k)
        answers = {}
        for group in groups.values():
            values = structures[group[0]](np.concatenate([pending[k] for k in group]))
            edges = np.cumsum([0] + [len(pending[k]) for k in group])
            for k, a, b in zip(group, edges[:-1], edges[1:]):
                answers[k] = tuple(v[a:b] for v in values)
        pending.clear()
        for k in sorted(answers):
            step(k, searches[k].switch(answers[k]))
    return results
