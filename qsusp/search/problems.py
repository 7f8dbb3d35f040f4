"""Design problems: physical bounds, targets, one row's problem and the table-level problem builders."""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass

import numpy as np

from ..linear import evaluate

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    import numpy.typing as npt
    import pandas as pd
    from ..linear import Band
    from ..road import Road
    from collections.abc import Iterable


__all__ = ["Bounds", "Targets", "DesignProblem", "linear_structure", "gain_bounds", "corrections_for", "table_problems", "ensemble_ci_pct"]


@dataclass(frozen=True)
class Bounds:
    """Physical bounds on a design's parameters.

    Attributes
    ----------
    names : tuple of str
        Parameter names, in the order of the parameter vector.
    lower, upper : ndarray, shape (p,)
        Bounds in the parameters' own units (lower < upper).
    """

    names: tuple
    lower: np.ndarray
    upper: np.ndarray

    def __post_init__(self):
        lower, upper = np.asarray(self.lower, dtype=float), np.asarray(self.upper, dtype=float)
        if lower.shape != (len(self.names),) or upper.shape != lower.shape:
            raise ValueError(f"Bounds: need one lower and one upper bound per parameter {self.names}")
        if not np.all(np.isfinite(lower) & np.isfinite(upper) & (lower < upper)):
            raise ValueError(f"Bounds: need finite lower < upper, got {lower}, {upper}")
        object.__setattr__(self, "lower", lower)
        object.__setattr__(self, "upper", upper)

    def contains(self, x):
        """Whether each row of ``x`` (..., p) lies within the bounds."""
        x = np.asarray(x, dtype=float)
        return np.all((x >= self.lower) & (x <= self.upper), axis=-1)

    def active(self, x, rtol):
        """Names of the parameters of ``x`` (p,) within ``rtol`` of the bound range of a bound."""
        near = np.minimum(x - self.lower, self.upper - x) <= rtol * (self.upper - self.lower)
        return tuple(name for name, hit in zip(self.names, near) if hit)


@dataclass(frozen=True)
class Targets:
    """The targets of a design row.

    Attributes
    ----------
    sws : float
        R.m.s. working space to meet, m (an equality).
    dtl : float
        R.m.s. dynamic tyre load not to exceed, N.
    sws_rtol : float
        Accepted |SWS / target - 1|.
    dtl_rtol : float
        Accepted DTL / target - 1.
    """

    sws: float
    dtl: float
    sws_rtol: float
    dtl_rtol: float

    def __post_init__(self):
        if not (self.sws > 0 and self.dtl > 0 and self.sws_rtol >= 0 and self.dtl_rtol >= 0):
            raise ValueError(f"Targets: need positive targets and non-negative tolerances, got {self}")

    def met(self, sws, dtl):
        """Element-wise: both targets met within their tolerances (False for NaN)."""
        sws, dtl = np.asarray(sws, dtype=float), np.asarray(dtl, dtype=float)
        with np.errstate(invalid="ignore"):
            return (np.abs(sws / self.sws - 1.0) <= self.sws_rtol) & (dtl / self.dtl - 1.0 <= self.dtl_rtol)

    def violation(self, sws, dtl):
        """Element-wise |log(SWS / target)| + max(0, log(DTL / target)); +inf for NaN."""
        sws, dtl = np.asarray(sws, dtype=float), np.asarray(dtl, dtype=float)
        with np.errstate(invalid="ignore", divide="ignore"):
            v = np.abs(np.log(sws / self.sws)) + np.maximum(0.0, np.log(dtl / self.dtl))
        return np.where(np.isfinite(v), v, np.inf)


@dataclass(frozen=True)
class DesignProblem:
    """One design row: its name, targets and starting designs.

    Attributes
    ----------
    name : str
    targets : Targets
    starts : ndarray, shape (s, p)
        Starting designs; rows that are not finite or lie outside the bounds are not used.
    start_labels : tuple of str
        A label per start ("published", "weight family", ...).
    """

    name: str
    targets: Targets
    starts: np.ndarray
    start_labels: tuple

    def __post_init__(self):
        starts = np.atleast_2d(np.asarray(self.starts, dtype=float))
        if len(self.start_labels) != len(starts):
            raise ValueError(f"{self.name}: one label per start needed, got {self.start_labels}")
        object.__setattr__(self, "starts", starts)
        object.__setattr__(self, "start_labels", tuple(self.start_labels))

    def usable_starts(self, bounds):
        """(starts, labels, dropped labels): the finite starts within the bounds."""
        ok = np.all(np.isfinite(self.starts), axis=1)
        ok[ok] = bounds.contains(self.starts[ok])
        labels = [label for label, k in zip(self.start_labels, ok) if k]
        dropped = tuple(label for label, k in zip(self.start_labels, ok) if not k)
        if not labels:
            raise ValueError(f"{self.name}: every starting design ({', '.join(dropped)}) is non-finite or lies "
                             f"outside the bounds")
        return self.starts[ok], labels, dropped


def linear_structure(model_of: Callable, road: Road, band: Band) -> Callable:
    """A batch evaluator for linear designs: X (n, p) -> Metrics through the one linear evaluator.

    A design asked for again is answered from the structure's own record instead of being evaluated again: the
    searches of a table ask for the same designs more than once (a row's DTL floor screens the population its best
    design screened, rows with the same starts screen the same population), and the evaluator's value for a design
    does not depend on the other designs of its batch, so the answer is the same to the bit. The record lives as
    long as the structure (one rule's searches).

    Parameters
    ----------
    model_of : callable
        X (n, p) -> :class:`qsusp.linear.LinearModel` of batch shape (n,).
    road : Road
    band : Band

    Returns
    -------
    callable
        X -> Metrics of shape (n,), NaN for unstable designs.
    """
    from ..linear import Metrics

    known = {}  # design bytes -> (rcp, dtl, sws)

    def structure(X):
        X = np.atleast_2d(np.asarray(X, dtype=float))
        keys = [x.tobytes() for x in X]
        new = {}  # the designs not met before, each once, in the order asked
        for i, key in enumerate(keys):
            if key not in known and key not in new:
                new[key] = i
        if new:
            m = evaluate(model_of(X[list(new.values())]), road, band, require_stable=False)
            known.update(zip(new, zip(*(np.asarray(a, dtype=float).reshape(len(new)) for a in (m.rcp, m.dtl, m.sws)))))
        rcp, dtl, sws = (np.array([known[key][k] for key in keys], dtype=float) for k in range(3))
        return Metrics(rcp=rcp, dtl=dtl, sws=sws)

    return structure


def gain_bounds(names: Sequence, displacement: float, velocity: float) -> Bounds:
    """Symmetric bounds |k| <= displacement on the two displacement gains and |k| <= velocity on the two velocity gains.

    Parameters
    ----------
    names : sequence of str, length 4
        Gain names (displacement, displacement, velocity, velocity), e.g. k1..k4.
    displacement, velocity : float
        The limits (N/m and N s/m for an active force law; dimensionless and s for a slow-active
        displacement demand).

    Returns
    -------
    Bounds
    """
    limit = np.array([displacement, displacement, velocity, velocity], dtype=float)
    return Bounds(tuple(names), -limit, limit)


def corrections_for(entries: Iterable[dict], table: str) -> dict[tuple[str, int], dict[str, float]]:
    """The corrected targets of one table: (group, no) -> {column: value} from the config's list.

    Each entry names its ``table``, its ``row`` as group and number (``"a3"``) and the corrected
    ``sws_cm`` and/or ``dtl_n``.

    Parameters
    ----------
    entries : iterable of dict
        The config's list of corrected targets (entries of every table).
    table : str
        The table whose entries are kept (``"table_5_1"`` ...).

    Returns
    -------
    dict
        (group, no) -> {``"sws_cm"``: cm and/or ``"dtl_n"``: N}; empty when the table has no correction.
    """
    return {(e["row"][0], int(e["row"][1:])): {c: float(v) for c, v in e.items() if c not in ("table", "row")}
            for e in entries if e["table"] == table}


def table_problems(thesis: pd.DataFrame, parameters: Sequence[str], targets: Callable, corrections: dict,
                   weight_family: pd.DataFrame | None, spread_starts: int, spread: float, seed: int,
                   table: str = "table") -> tuple:
    """One :class:`DesignProblem` per row of a published design table.

    Each row's targets are its printed SWS (an equality) and DTL (an upper limit), unless
    ``corrections`` replaces a printed value the errata show to be wrong. Its starts are the
    published law of the row, the weight-family design of the row where one met its targets,
    the published laws of the other rows of its group, and ``spread_starts`` seeded
    log-normal perturbations of the published law.

    Parameters
    ----------
    thesis : DataFrame
        The published table: ``group``, ``no``, ``sws_cm``, ``dtl_n`` and the ``parameters`` columns.
    parameters : sequence of str
        The design's parameter columns (e.g. k1..k4).
    targets : callable
        (sws in m, dtl in N) -> :class:`Targets` (fixing the tolerances).
    corrections : dict
        (group, no) -> {column: corrected value} for ``sws_cm`` or ``dtl_n``.
    weight_family : DataFrame or None
        The weight-family designs (``group``, ``no``, ``targets_met`` and the parameter columns).
    spread_starts : int
    spread : float
        Standard deviation of the log-normal factor of the spread starts.
    seed : int
    table : str, optional
        Table name used in the problems' names.

    Returns
    -------
    problems : list of DesignProblem
    notes : list of str
        Per row, which printed target was corrected (empty if none).
    """
    rng = np.random.default_rng(seed)
    family = {} if weight_family is None else {
        (r["group"], int(r["no"])): r for _, r in weight_family.iterrows() if bool(r["targets_met"])}
    problems, notes = [], []
    for i, row in thesis.iterrows():
        key = (row["group"], int(row["no"]))
        fix = corrections.get(key, {})
        sws_cm, dtl_n = fix.get("sws_cm", row["sws_cm"]), fix.get("dtl_n", row["dtl_n"])
        notes.append("; ".join(f"{c} {fix[c]:g} instead of the printed {row[c]:g} (errata)" for c in sorted(fix)))
        published = row[list(parameters)].to_numpy(dtype=float)
        starts, labels = [published], ["published"]
        if key in family:
            starts.append(family[key][list(parameters)].to_numpy(dtype=float))
            labels.append("weight family")
        for j, other in thesis[(thesis["group"] == row["group"]) & (thesis.index != i)].iterrows():
            starts.append(other[list(parameters)].to_numpy(dtype=float))
            labels.append(f"published {other['group']}{other['no']}")
        for k in range(spread_starts):
            starts.append(published * np.exp(spread * rng.standard_normal(published.size)))
            labels.append(f"spread {k + 1}")
        problems.append(DesignProblem(f"{table} row {row['group']}{row['no']}", targets(sws_cm / 100.0, dtl_n),
                                      np.array(starts), tuple(labels)))
    return problems, notes


def ensemble_ci_pct(values: npt.ArrayLike, confidence: float) -> np.ndarray:
    """Half-width of the confidence interval of the mean over ensembles, in per cent of the mean.

    Student's t interval: t_{(1 + confidence)/2, n-1} s / sqrt(n), s the sample standard deviation.

    Parameters
    ----------
    values : array_like, shape (..., n)
        One value per ensemble (n >= 2).
    confidence : float
        e.g. 0.95.

    Returns
    -------
    ndarray, shape (...)
    """
    from scipy import stats

    values = np.asarray(values, dtype=float)
    n = values.shape[-1]
    if n < 2:
        raise ValueError(f"ensemble_ci_pct: need at least two ensembles, got {n}")
    half = stats.t.ppf(0.5 * (1.0 + confidence), n - 1) * np.std(values, axis=-1, ddof=1) / np.sqrt(n)
    return 100.0 * half / np.mean(values, axis=-1)
