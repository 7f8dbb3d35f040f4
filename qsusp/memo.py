"""The last few results of a repeated computation, by key: the one bounded memo of the library.

A design search calls the same computation many times on the same inputs (the stabilisability test of one plant for
every trial weight, the output weights and road spectrum of one band, the refined road of one set of profiles); a
:class:`RecentResults` keeps the last few answers, dropping the oldest first, so memory stays bounded whatever the
search does. Keys are the inputs' bytes (the caller builds them), so an answer is always the computation's own.
"""

from collections.abc import Callable, Hashable
from typing import Any

__all__ = ["RecentResults"]


class RecentResults(dict):
    """A dict of at most ``kept`` results, the oldest dropped first (:meth:`get_or_compute`).

    Parameters
    ----------
    kept : int
        How many results are kept (at least 1).
    """

    def __init__(self, kept: int) -> None:
        super().__init__()
        if kept < 1:
            raise ValueError(f"RecentResults: kept must be at least 1, got {kept!r}")
        self.kept = kept

    def get_or_compute(self, key: Hashable, compute: Callable[[], Any]) -> Any:
        """The result kept under ``key``, or ``compute()`` kept under it (the oldest result dropped if full).

        Parameters
        ----------
        key : hashable
            The computation's inputs, as bytes or other exact values.
        compute : callable
            Called without arguments when ``key`` is not kept.

        Returns
        -------
        object
            The result (the kept object itself: callers hand out copies or read-only views).
        """
        if key not in self:
            while len(self) >= self.kept:
                del self[next(iter(self))]
            self[key] = compute()
        return self[key]
