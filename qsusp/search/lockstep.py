"""Many iterative searches in lockstep, their trial designs evaluated together: one structure call per round.

A search written as ordinary blocking code (scipy's SLSQP calls its objective and waits for the answer) asks for
the metrics of a few designs at a time: a stencil of 2p + 1 designs per iterate. Run one after another, each such
ask is one evaluator call of a few designs, and the call's fixed cost (building the models, the frequency lines'
arrays, numpy's per-call overhead) is most of its time. :func:`run_lockstep` runs many searches side by side
instead: each runs in a thread of its own until it asks, the asks of every search still running are gathered, and
every structure is called once per round on the concatenation of its searches' designs. The searches take turns
(one thread runs at a time, in the order given), so each sees exactly what it would see alone: the designs it
asked for, evaluated by the same structure, and its result is the same, bit for bit, as long as the structure's
value for a design does not depend on the other designs of its batch (true of the one linear evaluator, whose
every step acts on each design separately).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import threading

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence


__all__ = ["run_lockstep"]


class _Search:
    """One search of :func:`run_lockstep`: its thread, its pending ask and its answer."""

    def __init__(self, body, structure):
        self.body, self.structure = body, structure
        self.turn, self.paused = threading.Event(), threading.Event()
        self.request = self.answer = self.result = self.error = None
        self.done = False
        self.thread = threading.Thread(target=self._run, daemon=True)

    def ask(self, X):
        """Called by the search: hand X to the coordinator and wait for its metrics."""
        self.request = np.atleast_2d(np.asarray(X, dtype=float))
        self.paused.set()
        self.turn.wait()
        self.turn.clear()
        answer, self.answer = self.answer, None
        return answer

    def _run(self):
        self.turn.wait()
        self.turn.clear()
        try:
            self.result = self.body(self.ask)
        except BaseException as exc:  # handed to the coordinator, which raises it
            self.error = exc
        self.done = True
        self.paused.set()

    def resume(self, answer=None):
        """Let the search run until its next ask (or its end); one search runs at a time."""
        self.answer = answer
        self.paused.clear()
        if not self.thread.is_alive() and not self.done:
            self.thread.start()
        self.turn.set()
        self.paused.wait()
        if self.error is not None:
            raise self.error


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
        Each search's result, in the order given.
    """
    searches = [_Search(body, structure) for body, structure in zip(bodies, structures)]
    for search in searches:  # every search runs to its first ask
        search.resume()
    while True:
        waiting = [s for s in searches if not s.done]
        if not waiting:
            break
        groups = {}  # structure -> its waiting searches, in the order given
        for s in waiting:
            groups.setdefault(id(s.structure), []).append(s)
        answers = {}
        for group in groups.values():
            sizes = [len(s.request) for s in group]
            values = group[0].structure(np.concatenate([s.request for s in group]))
            edges = np.cumsum([0] + sizes)
            for s, a, b in zip(group, edges[:-1], edges[1:]):
                answers[id(s)] = tuple(v[a:b] for v in values)
        for s in waiting:
            s.request = None
            s.resume(answers[id(s)])
    return [s.result for s in searches]
