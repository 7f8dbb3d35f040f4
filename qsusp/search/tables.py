"""The row loop of every thesis-method design table, written once.

A design table is one published table searched row by row: :func:`design_table` runs a search (``solve_row``: a
published row -> :class:`DesignOutcome`) on every row and writes the outcomes beside the published values. The
best-design tables have theirs in :mod:`.best_tables`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import pandas as pd

from ..io import GAIN_COLUMNS, attach_thesis

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence


__all__ = ["COMPARED_COLUMNS", "design_table"]

#: The reproduced columns of a design table that have a published value beside them (``c`` and ``c_thesis``).
COMPARED_COLUMNS = [*GAIN_COLUMNS, "rcp", "dtl_n", "sws_cm"]


def design_table(thesis: pd.DataFrame, solve_row: Callable, carried: Sequence[str] = (),
                 columns: Sequence[str] | None = None, compared: Sequence[str] = COMPARED_COLUMNS) -> pd.DataFrame:
    """A thesis-method design table: one search per published row, the outcomes beside the published values.

    Parameters
    ----------
    thesis : DataFrame
        The published table (``group``, ``no`` and the ``compared`` columns).
    solve_row : callable
        A published row (pandas Series) -> :class:`DesignOutcome`; it reports a row without a design as an
        outcome (status ``"infeasible"`` or ``"outside family"``), not by raising.
    carried : sequence of str, optional
        Published columns copied before the design's (for example the printed ``ks, cs`` of Table 7.1).
    columns : sequence of str, optional
        The table's columns in order (needed when a row without a design lacks the search's extras).
    compared : sequence of str, optional
        Reproduced columns to put beside their published values.

    Returns
    -------
    DataFrame
        One row per published row: ``group, no``, the carried columns, the outcome record (no ``seconds``, so
        that a rerun gives a byte-identical table) and each compared column's ``_thesis``.
    """
    rows = []
    for _, row in thesis.iterrows():
        outcome = solve_row(row)
        rows.append({"group": row["group"], "no": row["no"], **{c: row[c] for c in carried},
                     **outcome.record(timing=False)})
    frame = pd.DataFrame(rows, columns=None if columns is None else list(columns))
    return attach_thesis(frame, thesis, ["group", "no"], list(compared))
