"""Inerter suspension struts as :class:`qsusp.linear.LinearModel` batches, and their best designs.

An inerter (Smith 2002) is a two-terminal element whose force is b times the relative
acceleration of its terminals; its admittance (force per relative velocity) is ``b s``,
the network dual of the spring's ``k / s``. A strut between body and wheel is a network
of a spring k_s and a damper c_s with, here, one inerter b and at most one further
spring k2 (the class of struts with one damper and one inerter that Smith and Wang
compared on a quarter car). Each layout is named after its network (``||`` parallel,
``-`` series):

========================  ==============================  =====================================
layout                    network                          admittance Y(s)
========================  ==============================  =====================================
``conventional``          ks || cs                         ks/s + cs
``parallel``              ks || cs || b                    ks/s + cs + b s
``series``                ks || (cs - b)                   ks/s + 1/(1/cs + 1/(b s))
``damper_series_k2b``     ks || (cs - (k2 || b))           ks/s + 1/(1/cs + 1/(k2/s + b s))
``spring_series_cb``      ks || (k2 - (cs || b))           ks/s + 1/(s/k2 + 1/(cs + b s))
========================  ==============================  =====================================

The parallel inerter enters the mass matrix (b couples the wheel and body accelerations);
each series branch adds its own states (one for ``series``: the inerter's relative velocity;
two for the layouts with k2: the deflection and rate of the inner pair), so every layout is
an ordinary state space for the one evaluator :func:`qsusp.linear.evaluate`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass, replace

import numpy as np

from .linear import LinearModel, evaluate
from .models import two_mass
from .vehicle import damping_coefficient, spring_stiffness

if TYPE_CHECKING:
    from collections.abc import Sequence
    import numpy.typing as npt
    import pandas as pd
    from .linear import Band
    from .road import Road
    from .search.outcome import DesignOutcome
    from .search.problems import Bounds, Targets
    from .search.slsqp import SLSQPSettings
    from .vehicle import QuarterCar

__all__ = ["Layout", "LAYOUTS", "NETWORKS", "strut_model", "admittance", "evaluate_admittance", "layout_bounds",
           "layout_starts", "inerter_problems", "full_state_reference", "inerter_best", "layout_summary", "gap_recovered",
           "stiffness_study", "INERTER_COLUMNS"]


@dataclass(frozen=True)
class Layout:
    """One strut layout.

    Attributes
    ----------
    name : str
        Key of :data:`LAYOUTS`, the table's ``layout`` value.
    network : str
        The network in words (``||`` parallel, ``-`` series).
    parameters : tuple of str
        Its parameter columns, in the order of a design vector: a subset of (ks, cs, b_kg, k2).
    admittance : str
        Y(s), force per relative velocity, as a Python expression in ``s`` and the parameters.
    branch_states : int
        States the series branch adds to the two-mass model.
    """

    name: str
    network: str
    parameters: tuple
    admittance: str
    branch_states: int


#: The strut layouts, conventional first.
LAYOUTS = {layout.name: layout for layout in (
    Layout("conventional", "ks || cs", ("ks", "cs"), "ks/s + cs", 0),
    Layout("parallel", "ks || cs || b", ("ks", "cs", "b_kg"), "ks/s + cs + b_kg*s", 0),
    Layout("series", "ks || (cs - b)", ("ks", "cs", "b_kg"), "ks/s + 1/(1/cs + 1/(b_kg*s))", 1),
    Layout("damper_series_k2b", "ks || (cs - (k2 || b))", ("ks", "cs", "b_kg", "k2"),
           "ks/s + 1/(1/cs + 1/(k2/s + b_kg*s))", 2),
    Layout("spring_series_cb", "ks || (k2 - (cs || b))", ("ks", "cs", "b_kg", "k2"),
           "ks/s + 1/(s/k2 + 1/(cs + b_kg*s))", 2),
)}

#: Each layout's network as a tree for the diagrams: ("par" | "ser", [children]), leaves "ks", "cs", "b", "k2".
NETWORKS = {
    "conventional": ("par", ["ks", "cs"]),
    "parallel": ("par", ["ks", "cs", "b"]),
    "series": ("par", ["ks", ("ser", ["cs", "b"])]),
    "damper_series_k2b": ("par", ["ks", ("ser", ["cs", ("par", ["k2", "b"])])]),
    "spring_series_cb": ("par", ["ks", ("ser", ["k2", ("par", ["cs", "b"])])]),
}

#: The columns of ``inerter_best.csv``, in order.
INERTER_COLUMNS = ["layout", "group", "no", "sws_target_cm", "dtl_target_n", "ks", "cs", "b_kg", "k2", "admittance",
                   "rcp", "dtl_n", "sws_cm", "rcp_gain_pct", "targets_met", "status", "reason", "on_bound"]


def _layout(name):
    if name not in LAYOUTS:
        raise ValueError(f"unknown strut layout {name!r}; known: {', '.join(LAYOUTS)}")
    return LAYOUTS[name]


def admittance(layout: str) -> str:
    """Y(s) of a layout as a Python expression in ``s`` and its parameter columns.

    Parameters
    ----------
    layout : str
        A strut layout of :data:`LAYOUTS`.
    """
    return _layout(layout).admittance


def evaluate_admittance(expression: str, s: npt.ArrayLike, **parameters: float) -> np.ndarray:
    """Evaluate an admittance expression of ``inerter_best.csv`` at complex frequencies ``s``.

    Parameters
    ----------
    expression : str
        As in the table's ``admittance`` column.
    s : array_like
        Complex frequencies, rad/s.
    **parameters : float
        The row's parameter columns (ks, cs, b_kg, k2).

    Returns
    -------
    ndarray
        Y(s), N s/m.
    """
    return eval(expression, {"__builtins__": {}}, {"s": np.asarray(s, dtype=complex), **parameters})


def strut_model(vehicle: QuarterCar, layout: str, ks: npt.ArrayLike, cs: npt.ArrayLike, b_kg: npt.ArrayLike = 0.0,
                k2: npt.ArrayLike = np.inf, name: str | None = None) -> LinearModel:
    """The two-mass quarter car with a strut of a given layout, as a LinearModel batch.

    States (x1, x2, x1', x2') of the wheel and body, then the branch's states: for ``series``
    the inerter's relative velocity w (b w' = cs (d' - w), d = x2 - x1); for
    ``damper_series_k2b`` the deflection u of (k2 || b) and u' (b u'' = cs (d' - u') - k2 u); for
    ``spring_series_cb`` the deflection u of (cs || b) and u' (b u'' = k2 (d - u) - cs u').
    The parallel inerter adds b [[1, -1], [-1, 1]] to the mass matrix.

    Parameters
    ----------
    vehicle : QuarterCar
    layout : str
        A key of :data:`LAYOUTS`.
    ks, cs, b_kg, k2 : array_like
        Spring (N/m), damper (N s/m), inertance (kg) and further spring (N/m); broadcast
        together. ``b_kg`` is ignored by ``conventional``, ``k2`` by the layouts without it;
        the series layouts need b > 0.
    name : str, optional

    Returns
    -------
    LinearModel
        Outputs body acceleration, tyre load, SWS as every model of the evaluator.
    """
    spec = _layout(layout)
    if layout == "conventional":  # the thesis's own two-mass model (the same matrices, bit for bit)
        return two_mass(vehicle, ks, cs, name=name or "conventional strut (ks || cs)")
    ks, cs, b, k2 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (ks, cs, b_kg, k2)))
    shape, nb = ks.shape, spec.branch_states
    mw, mb, kt, ct = vehicle.wheel_mass, vehicle.body_mass, vehicle.tyre_stiffness, vehicle.tyre_damping
    parallel_b = b if layout == "parallel" else np.zeros(shape)
    if layout in ("series", "damper_series_k2b", "spring_series_cb") and np.any(b <= 0):
        raise ValueError(f"{layout}: a series inerter needs b_kg > 0 (b = 0 leaves the branch without a path)")
    # mass matrix of (wheel, body) with the parallel inerter; its inverse in closed form (2 x 2)
    m11, m22, m12 = mw + parallel_b, mb + parallel_b, -parallel_b
    det = m11 * m22 - m12 ** 2
    Minv = np.stack([np.stack([m22, -m12], -1), np.stack([-m12, m11], -1)], -2) / det[..., None, None]
    n = 4 + nb
    # generalised forces on (wheel, body) as rows over (x1, x2, x1', x2', z..., x0, x0')
    forces = np.zeros(shape + (2, n + 2))
    d_disp = np.array([-1.0, 1.0])  # d = x2 - x1 on (x1, x2)
    for i, sign in ((0, 1.0), (1, -1.0)):  # the strut pulls the body down (-) and the wheel up (+) as d grows
        forces[..., i, 0:2] = sign * ks[..., None] * d_disp
        if nb == 0:  # the damper across the strut (in the series layouts it sits in the branch)
            forces[..., i, 2:4] = sign * cs[..., None] * d_disp
    forces[..., 0, 0] -= kt  # tyre on the wheel: kt (x0 - x1) + ct (x0' - x1')
    forces[..., 0, 2] -= ct
    forces[..., 0, n] += kt
    forces[..., 0, n + 1] += ct
    A = np.zeros(shape + (n, n))
    B = np.zeros(shape + (n, 2))
    A[..., 0, 2] = A[..., 1, 3] = 1.0
    branch = np.zeros(shape + (n + 2,))  # the branch force g (pulling body and wheel together as d grows)
    if layout == "series":  # g = cs (d' - w), w' = (cs / b) (d' - w)
        branch[..., 2], branch[..., 3], branch[..., 4] = -cs, cs, -cs
        A[..., 4, 2], A[..., 4, 3], A[..., 4, 4] = -cs / b, cs / b, -cs / b
    elif layout == "damper_series_k2b":  # g = cs (d' - u'), b u'' = g - k2 u
        branch[..., 2], branch[..., 3], branch[..., 5] = -cs, cs, -cs
        A[..., 4, 5] = 1.0
        A[..., 5, 2], A[..., 5, 3], A[..., 5, 4], A[..., 5, 5] = -cs / b, cs / b, -k2 / b, -cs / b
    elif layout == "spring_series_cb":  # g = k2 (d - u), b u'' = g - cs u'
        branch[..., 0], branch[..., 1], branch[..., 4] = -k2, k2, -k2
        A[..., 4, 5] = 1.0
        A[..., 5, 0], A[..., 5, 1], A[..., 5, 4], A[..., 5, 5] = -k2 / b, k2 / b, -k2 / b, -cs / b
    forces[..., 0, :] += branch
    forces[..., 1, :] -= branch
    accel = np.einsum("...ij,...jk->...ik", Minv, forces)  # (wheel, body) accelerations
    A[..., 2:4, :] = accel[..., :n]
    B[..., 2:4, :] = accel[..., n:]
    C = np.zeros(shape + (3, n))
    D = np.zeros(shape + (3, 2))
    C[..., 0, :], D[..., 0, :] = A[..., 3, :], B[..., 3, :]
    C[..., 1, 0], C[..., 1, 2] = -kt, -ct
    D[..., 1, :] = [kt, ct]
    C[..., 2, 0], C[..., 2, 1] = 1.0, -1.0
    states = ("x1", "x2", "x1_dot", "x2_dot") + {0: (), 1: ("w",), 2: ("u", "u_dot")}[nb]
    return LinearModel(A, B, C, D, name=name or f"{layout} strut ({spec.network})", states=states)


def layout_bounds(layout: str, bounds: dict) -> Bounds:
    """The :class:`qsusp.search.Bounds` of a layout's parameters from the config's ``inerter.bounds``.

    Parameters
    ----------
    layout : str
    bounds : dict
        Parameter name -> {min, max} (``ks``, ``cs``, ``b_kg``, ``k2``).
    """
    from .search import Bounds

    names = _layout(layout).parameters
    return Bounds(names, np.array([bounds[p]["min"] for p in names]), np.array([bounds[p]["max"] for p in names]))


def layout_starts(layout: str, vehicle: QuarterCar, starts: dict, seeds: Sequence[tuple[str, dict]] = ()) -> tuple:
    """Starting designs of a layout: the grid of the config's ``inerter.starts`` plus given seeds.

    Parameters
    ----------
    layout : str
    vehicle : QuarterCar
        Its body mass turns the starts' body frequencies and damping ratios into ks and cs.
    starts : dict
        ``fn_hz``, ``gamma``, ``b_kg``, ``k2`` lists: every combination the layout uses.
    seeds : sequence of (label, dict)
        Further starts (e.g. the best conventional design with the least inertance).

    Returns
    -------
    X : ndarray, shape (s, p)
    labels : tuple of str
    """
    names = _layout(layout).parameters
    grids = {"b_kg": starts["b_kg"], "k2": starts["k2"]}
    rows, labels = [], []
    for fn in starts["fn_hz"]:
        ks = spring_stiffness(fn, vehicle.body_mass)
        for gamma in starts["gamma"]:
            base = {"ks": ks, "cs": damping_coefficient(gamma, ks, vehicle.body_mass)}
            combos = [{}]
            for extra in ("b_kg", "k2"):
                if extra in names:
                    combos = [{**c, extra: v} for c in combos for v in grids[extra]]
            for c in combos:
                rows.append([{**base, **c}[p] for p in names])
                labels.append("grid " + ", ".join(f"{p}={v:.4g}" for p, v in {**base, **c}.items()))
    for label, design in seeds:
        rows.append([design[p] for p in names])
        labels.append(label)
    return np.array(rows, dtype=float), tuple(labels)


def inerter_problems(thesis: pd.DataFrame, corrections: dict, sws_rtol: float, dtl_rtol: float,
                     unconstrained_dtl_n: float) -> list[tuple[str, int, float, float, Targets]]:
    """The target rows: per working space the conventional strut's least-RCP design, then Table 5.1's design rows.

    Parameters
    ----------
    thesis : DataFrame
        Table 5.1 as published (``group``, ``no``, ``sws_cm``, ``dtl_n``).
    corrections : dict
        (group, no) -> corrected ``sws_cm`` / ``dtl_n`` (:func:`qsusp.search.corrections_for`).
    sws_rtol, dtl_rtol : float
        Acceptance tolerances of the targets.
    unconstrained_dtl_n : float
        The DTL limit standing for "no limit" (far above any design's), N.

    Returns
    -------
    list of (group, no, sws_cm, dtl_n, Targets)
        ``no`` 0 marks a group's unconstrained row: its conventional strut is designed with no DTL
        limit (``dtl_n`` NaN, Targets' DTL ``unconstrained_dtl_n``), and the other layouts (and the
        full-state reference of :func:`full_state_reference`) are designed at that design's SWS and
        DTL, so the row compares them all at equal working space and tyre load.
    """
    from .search import Targets

    rows = []
    for group, part in thesis.groupby("group", sort=True):
        sws = float(part["sws_cm"].iloc[0])
        rows.append((group, 0, sws, np.nan, Targets(sws / 100.0, unconstrained_dtl_n, sws_rtol, dtl_rtol)))
        for _, r in part.iterrows():
            fix = corrections.get((r["group"], int(r["no"])), {})
            s, d = fix.get("sws_cm", float(r["sws_cm"])), fix.get("dtl_n", float(r["dtl_n"]))
            rows.append((group, int(r["no"]), s, d, Targets(s / 100.0, d, sws_rtol, dtl_rtol)))
    return rows


def _matched(targets, outcome):
    """The row's targets with the DTL limit at a design's DTL (equal tyre load)."""
    return replace(targets, dtl=float(outcome.dtl))


def full_state_reference(vehicle: QuarterCar, road: Road, band: Band, thesis: pd.DataFrame,
                         rows: Sequence[tuple[str, Targets]], bounds: Bounds, settings: SLSQPSettings,
                         method: str) -> list[DesignOutcome]:
    """The least-RCP full-state active law at given targets (the gap an inerter strut is measured against).

    The same constrained search as the best designs of Table 5.1 (``qsusp.search.best_designs`` on
    the road-relative four-gain law of :func:`qsusp.models.two_mass`), started from the published
    laws of the row's group.

    Parameters
    ----------
    vehicle, road, band
    thesis : DataFrame
        Table 5.1 as published (its gains k1..k4 are the starts).
    rows : sequence of (group, Targets)
    bounds : Bounds
        Gain bounds (the config's ``best.bounds.active``).
    settings, method
        Of :func:`qsusp.search.best_designs`.

    Returns
    -------
    list of DesignOutcome
    """
    from .models import two_mass
    from .search import DesignProblem, best_designs, linear_structure

    gains = list(bounds.names)
    structure = linear_structure(lambda X: two_mass(vehicle, gains=X, road_relative=True, name="full-state law"),
                                 road, band)
    problems = []
    for group, target in rows:
        part = thesis[thesis["group"] == group]
        problems.append(DesignProblem(f"full-state law at {100 * target.sws:.4g} cm, {target.dtl:.4g} N", target,
                                      part[gains].to_numpy(dtype=float),
                                      tuple(f"published {group}{n}" for n in part["no"])))
    return best_designs(structure, problems, bounds, settings, method)  # every row searched together


def inerter_best(vehicle: QuarterCar, road: Road, band: Band, targets: list, layouts: Sequence[str], bounds: dict,
                 starts: dict, settings: SLSQPSettings, method: str) -> list[dict]:
    """The best design of every layout at every target row, beside the best conventional strut.

    For each row the conventional strut is designed first (its least-RCP design meeting the
    targets, or, where it cannot, its least-DTL design at the row's SWS: the DTL floor). In a
    group's unconstrained row (``no`` 0) the other layouts are then held to the conventional
    design's SWS and DTL. Each inerter layout starts from the config's grid and from the
    conventional design with the least inertance and the stiffest k2 (the layout nearest the
    conventional strut, so that its search sees at least what the conventional strut reaches).
    ``rcp_gain_pct`` is against the conventional design of the row when both meet the targets.

    Parameters
    ----------
    vehicle : QuarterCar
    road : Road
    band : Band
    targets : list
        As returned by :func:`inerter_problems`.
    layouts : sequence of str
        Keys of :data:`LAYOUTS`; ``conventional`` is always designed.
    bounds, starts : dict
        The config's ``inerter.bounds`` and ``inerter.starts``.
    settings, method
        Of :func:`qsusp.search.best_designs` (the config's ``best.linear``).

    Returns
    -------
    list of dict
        One row per (target row, layout), with the keys :data:`INERTER_COLUMNS`.
    """
    from .search import DesignProblem, best_designs, dtl_floors, linear_structure

    def structure(layout):
        names = LAYOUTS[layout].parameters
        return linear_structure(lambda X: strut_model(vehicle, layout, **{p: X[:, k] for k, p in enumerate(names)}),
                                road, band)

    def search(layout, problems):
        """The layout's best design of every row, searched together; the DTL floor where a row is out of reach."""
        lb, evaluator = layout_bounds(layout, bounds), structure(layout)
        outcomes = best_designs(evaluator, problems, lb, settings, method)
        unmet = [k for k, o in enumerate(outcomes) if not o.targets_met]
        if unmet:  # out of reach: the least DTL the layout has at the SWS target
            for k, floor in zip(unmet, dtl_floors(evaluator, [problems[k] for k in unmet], lb, settings, method)):
                outcomes[k] = replace(floor, targets_met=False, status="dtl floor",
                                      reason=f"targets out of reach: the least DTL at SWS "
                                             f"{100 * problems[k].targets.sws:.4g} cm is {floor.dtl:.4g} N")
        return outcomes

    def problem(layout, name, target, seeds):
        X, labels = layout_starts(layout, vehicle, starts, seeds)
        return DesignProblem(name, target, X, labels)

    names = [f"table_5_1 row {group}{no}" if no else f"{group}: least RCP at {sws_cm:g} cm"
             for group, no, sws_cm, _, _ in targets]
    conventional = search("conventional", [problem("conventional", name, row[4], ())
                                           for name, row in zip(names, targets)])
    held = []  # per row: the other layouts' targets and DTL limit (a group's unconstrained row: the conventional
    for (group, no, sws_cm, dtl_n, target), conv in zip(targets, conventional):  # optimum's tyre load), seeds
        if no == 0 and conv.targets_met:
            target, dtl_n = _matched(target, conv), float(conv.dtl)
        seeds = [("conventional", {**conv.parameters, "b_kg": bounds["b_kg"]["min"],
                                   "k2": bounds["k2"]["max"]})] if np.isfinite(conv.rcp) else []
        held.append((target, dtl_n, seeds))
    others = [lay for lay in layouts if lay != "conventional"]
    found = {"conventional": conventional}
    for layout in others:
        found[layout] = search(layout, [problem(layout, name, target, seeds)
                                        for name, (target, _, seeds) in zip(names, held)])
    rows = []
    for k, ((group, no, sws_cm, _, _), (_, dtl_n, _)) in enumerate(zip(targets, held)):
        conv = conventional[k]
        for layout in ["conventional"] + others:
            o = found[layout][k]
            gain = (100.0 * (conv.rcp - o.rcp) / conv.rcp if o.targets_met and conv.targets_met else np.nan)
            rows.append({"layout": layout, "group": group, "no": no, "sws_target_cm": sws_cm,
                         "dtl_target_n": dtl_n,
                         **{p: o.parameters.get(p, np.nan) for p in ("ks", "cs", "b_kg", "k2")},
                         "admittance": LAYOUTS[layout].admittance, "rcp": o.rcp, "dtl_n": o.dtl,
                         "sws_cm": 100.0 * o.sws, "rcp_gain_pct": gain, "targets_met": o.targets_met,
                         "status": o.status, "reason": o.reason, "on_bound": " ".join(o.on_bound)})
    return rows


def layout_summary(frame: pd.DataFrame) -> pd.DataFrame:
    """Per inerter layout: its largest RCP gain over the best conventional strut at equal targets, and where.

    Also the largest DTL cut where the conventional strut cannot meet a row: the conventional strut's least DTL at
    the row's SWS minus the layout's DTL there.

    Parameters
    ----------
    frame : DataFrame
        ``inerter_best.csv``.

    Returns
    -------
    DataFrame
        ``layout, network, largest_gain_pct, at_group, at_no, at_ks, at_b_kg, at_k2, rows_met, conventional_met,
        rows_met_where_conventional_not, largest_floor_cut_n``.
    """
    import pandas as pd

    rows = []
    conv = frame[frame["layout"] == "conventional"].set_index(["group", "no"])
    for layout in [lay for lay in LAYOUTS if lay != "conventional" and lay in set(frame["layout"])]:
        part = frame[frame["layout"] == layout].set_index(["group", "no"])
        gains = part["rcp_gain_pct"].dropna()
        best = gains.idxmax() if len(gains) else None
        conv_met = conv["targets_met"].astype(bool).reindex(part.index)
        met = part["targets_met"].astype(bool)
        # where the conventional strut is at its DTL floor: by how much less tyre load the layout has at that SWS
        # (its own floor, or, where it meets the row, its DTL at the row's limit: a lower bound of the cut)
        floors = conv[conv["status"] == "dtl floor"]["dtl_n"]
        own = part.loc[floors.index.intersection(part.index), "dtl_n"]
        cut = (floors.reindex(own.index) - own).max() if len(own) else np.nan
        rows.append({"layout": layout, "network": LAYOUTS[layout].network,
                     "largest_gain_pct": float(gains.max()) if best is not None else np.nan,
                     "at_group": best[0] if best is not None else "", "at_no": best[1] if best is not None else -1,
                     **{f"at_{p}": float(part.loc[best, p]) if best is not None else np.nan
                        for p in ("ks", "b_kg", "k2")},
                     "rows_met": int(met.sum()), "conventional_met": int(conv_met.sum()),
                     "rows_met_where_conventional_not": int((met & ~conv_met).sum()),
                     "largest_floor_cut_n": float(cut)})
    return pd.DataFrame(rows)


def gap_recovered(frame: pd.DataFrame, active: pd.DataFrame) -> pd.DataFrame:
    """Share of the RCP gap between the best conventional strut and the full-state law an inerter strut recovers.

    At each working space's conventional optimum (rows ``no`` 0: equal SWS and DTL for all), the best layout's
    (RCP_conventional - RCP_layout) / (RCP_conventional - RCP_active).

    Parameters
    ----------
    frame : DataFrame
        ``inerter_best.csv``.
    active : DataFrame
        ``inerter_active.csv`` (``group``, ``rcp``, ``targets_met``): the full-state law at the same targets.

    Returns
    -------
    DataFrame
        ``group, sws_target_cm, dtl_target_n, rcp_conventional, best_layout, rcp_layout, rcp_active,
        recovered_pct``.
    """
    import pandas as pd

    rows = []
    matched = frame[frame["no"] == 0]
    for group, part in matched.groupby("group", sort=True):
        conv = part[part["layout"] == "conventional"].iloc[0]
        ref = active[(active["group"] == group) & active["targets_met"].astype(bool)]
        others = part[(part["layout"] != "conventional") & part["targets_met"].astype(bool)]
        if not bool(conv["targets_met"]) or ref.empty:
            continue
        best = others.loc[others["rcp"].idxmin()] if len(others) else None
        rcp_layout = min(float(best["rcp"]), float(conv["rcp"])) if best is not None else float(conv["rcp"])
        layout = best["layout"] if best is not None and float(best["rcp"]) < float(conv["rcp"]) else "conventional"
        rcp_active = float(ref["rcp"].iloc[0])
        rows.append({"group": group, "sws_target_cm": conv["sws_target_cm"], "dtl_target_n": conv["dtl_target_n"],
                     "rcp_conventional": float(conv["rcp"]), "best_layout": layout, "rcp_layout": rcp_layout,
                     "rcp_active": rcp_active,
                     "recovered_pct": 100.0 * (float(conv["rcp"]) - rcp_layout) / (float(conv["rcp"]) - rcp_active)})
    return pd.DataFrame(rows)


def stiffness_study(vehicle: QuarterCar, road: Road, band: Band, layouts: Sequence[str], ks_values: Sequence[float],
                    gammas: Sequence[float], bounds: dict, starts: dict, settings: SLSQPSettings,
                    method: str) -> list[dict]:
    """The least RCP of each layout at a fixed static stiffness, with no SWS or DTL limit (Smith and Wang's question).

    The constrained optimiser of the best designs (:func:`qsusp.search.best_designs`) on a structure whose SWS
    always equals its target and whose DTL is always within its limit, so that only the RCP and the bounds act;
    ``ks`` is held, the layout's other parameters are searched from the config's grid.

    Parameters
    ----------
    vehicle, road, band
    layouts : sequence of str
        Keys of :data:`LAYOUTS` (``conventional`` is always included).
    ks_values : sequence of float
        Static stiffnesses, N/m.
    gammas : sequence of float
        Damping ratios of the conventional strut's starts at each ks (its RCP has more than one minimum in cs at
        stiff springs).
    bounds, starts : dict
        The config's ``inerter.bounds`` and ``inerter.starts``.
    settings, method
        Of :func:`qsusp.search.best_designs`.

    Returns
    -------
    list of dict
        ``layout, ks, cs, b_kg, k2, rcp, dtl_n, sws_cm, rcp_gain_pct`` (gain against the conventional strut at
        the same ks), ``on_bound``.
    """
    from .linear import Metrics
    from .search import Bounds, DesignProblem, Targets, best_design_search, run_lockstep
    from .search.outcome import _Counter

    ks_values = [float(ks) for ks in ks_values]
    found = {ks: [] for ks in ks_values}  # per ks, its rows layout by layout (the seeds of the later layouts)
    for layout in ["conventional"] + [lay for lay in layouts if lay != "conventional"]:
        names = tuple(p for p in LAYOUTS[layout].parameters if p != "ks")
        full = layout_bounds(layout, bounds)
        keep = [k for k, p in enumerate(full.names) if p != "ks"]
        free = Bounds(names, full.lower[keep], full.upper[keep])

        def true(Xk, layout=layout, names=names):  # Xk: (ks, the free parameters) per design, every ks in one batch
            Xk = np.asarray(Xk, dtype=float)
            return evaluate(strut_model(vehicle, layout, ks=Xk[:, 0], **{p: Xk[:, k + 1] for k, p in enumerate(names)}),
                            road, band, require_stable=False)

        def rcp_only(Xk, true=true):
            m = true(Xk)
            ones = np.where(np.isfinite(m.rcp), 1.0, np.nan)
            return Metrics(rcp=m.rcp, dtl=0.5 * ones, sws=ones)  # SWS on target, DTL within 1 N: RCP alone

        searches = []
        for ks in ks_values:
            # seeds: every design found at this ks, with the least inertance and either extreme of k2 (the layouts
            # nearest it: a stiff k2 or a soft one turns a k2 layout into the parallel or the series strut)
            seeds = [(f"{r['layout']} optimum, k2 {k2}", {"ks": ks, "cs": r["cs"], "k2": bounds["k2"][k2],
                                                         "b_kg": bounds["b_kg"]["min"] if np.isnan(r["b_kg"])
                                                         else r["b_kg"]})
                     for r in found[ks] for k2 in ("min", "max")]
            seeds += [(f"gamma {g:g} at ks", {"ks": ks, "cs": damping_coefficient(g, ks, vehicle.body_mass),
                                               "b_kg": bounds["b_kg"]["min"], "k2": bounds["k2"]["max"]})
                      for g in gammas]
            X, labels = layout_starts(layout, vehicle, starts, seeds)
            X = X[:, [LAYOUTS[layout].parameters.index(p) for p in names]]
            unique, index = np.unique(X, axis=0, return_index=True)
            problem = DesignProblem(f"{layout} at ks = {ks:g} N/m", Targets(1.0, 1.0, 0.0, 0.0), unique,
                                    tuple(labels[i] for i in index))
            body = best_design_search(problem, free, settings, method)
            # the search sees its free parameters; the shared structure gets each design with its ks in front
            searches.append(lambda ask, body=body, ks=ks: body(lambda X: ask(np.column_stack([np.full(len(X), ks),
                                                                                               X]))))
        outcomes = run_lockstep(searches, [_Counter(rcp_only)] * len(searches))
        m = true(np.array([[ks] + [o.parameters[p] for p in names] for ks, o in zip(ks_values, outcomes)]))
        for k, (ks, o) in enumerate(zip(ks_values, outcomes)):
            rcp = float(m.rcp[k])
            conventional_rcp = found[ks][0]["rcp"] if found[ks] else rcp
            found[ks].append({"layout": layout, "ks": ks, **{p: o.parameters.get(p, np.nan) for p in
                                                            ("cs", "b_kg", "k2")},
                              "rcp": rcp, "dtl_n": float(m.dtl[k]), "sws_cm": 100.0 * float(m.sws[k]),
                              "rcp_gain_pct": 100.0 * (conventional_rcp - rcp) / conventional_rcp,
                              "on_bound": " ".join(o.on_bound)})
    return [row for ks in ks_values for row in found[ks]]
