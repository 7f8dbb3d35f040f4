"""Optimal active control with road preview (a road sensor d = U tau ahead of the wheel).

The plant and index are chapter 5's full-state problem on Thompson's coordinates
(:func:`qsusp.optimal.thompson_subsystem`),

    x' = A x + B u + G w,     x = (x1 - x0, x2 - x0, x1', x2'),   w = x0' (white road velocity),
    J = E[q1 (x1 - x0)^2 + q2 (x2 - x1)^2 + u^2],

with the road velocity known over the preview interval [t, t + tau]. The optimal law
(the continuous-time finite-preview solution of the LQ problem with a white disturbance,
Tomizuka 1976; Hac 1992 for the quarter car) is the full-state feedback of Table 5.1 plus a
feed-forward over the previewed road velocity,

    u(t) = -F x(t) + int_0^tau k(sigma) w(t + sigma) d sigma,
    k(sigma) = -R^-1 B^T exp(A_c^T sigma) P G,      A_c = A - B F,

P the Riccati solution of the problem without preview (white noise beyond the preview
horizon is unknown, so the feedback is unchanged). The kernel is used in this closed form,
not as a discrete delay chain: a chain of N delays approximates exp(-j w tau) only below
about N / (2 tau) rad/s and adds N states per design, whereas the closed form is exact at
every line of the band. In the frequency domain, per unit road displacement at the wheel,
the feed-forward force is

    T(jw) = jw int_0^tau k(sigma) e^{jw sigma} d sigma
          = -jw B^T (A_c^T + jw I)^-1 (e^{jw tau} exp(A_c^T tau) - I) P G,

the factor e^{jw tau} being the preview's advance (equivalently, the delay exp(-j w tau) of
the wheel's road behind the sensor's). The white-noise intensity of the road scales J only,
never F or k; the laws are evaluated on the thesis's spectrum by the one evaluator
(:func:`qsusp.linear.evaluate`, through :class:`qsusp.linear.RoadFeedForward`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass, replace

import numpy as np
from scipy import linalg

from .linear import MODAL_CONDITION_LIMIT, RoadFeedForward, evaluate
from .models import two_mass
from .optimal import full_state_law, printed_gains, quarter_car_system, thompson_subsystem

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    import numpy.typing as npt
    import pandas as pd
    from .linear import Band, LinearModel, Metrics
    from .road import Road
    from .search.outcome import DesignOutcome
    from .search.slsqp import SLSQPSettings
    from .vehicle import QuarterCar

__all__ = ["PreviewLaw", "optimal_preview", "preview_law", "PreviewLaws", "kernel", "feedforward_transfer", "sampled_transfer", "preview_model",
           "preview_structure", "preview_sweep", "preview_kernels", "preview_best", "preview_saturation",
           "preview_claim", "PREVIEW_COLUMNS",
           "KERNEL_COLUMNS"]

#: Columns of ``preview.csv`` and ``preview_kernels.csv``.
PREVIEW_COLUMNS = ["preview_s", "preview_m", "group", "no", "q1", "q2", "rcp", "dtl_n", "sws_cm", "rcp_gain_pct"]
KERNEL_COLUMNS = ["preview_s", "group", "no", "sigma_s", "kernel_n_per_m"]


@dataclass(frozen=True)
class PreviewLaw:
    """An optimal preview law u = -F x + int_0^tau k(sigma) w(t + sigma) d sigma.

    Attributes
    ----------
    preview_s : float
        tau, s.
    F, P, A_c, B, G, R : ndarray
        Feedback u = -F x, Riccati solution, closed-loop matrix A - B F, the input and
        disturbance columns and the control weight.
    J_feedback : float
        trace(P G G^T): the index without preview per unit disturbance intensity.
    q1, q2 : float
        The quarter car's weights (NaN for a general plant).
    gains : ndarray, shape (4,) or None
        The quarter car's feedback in the printed convention (``two_mass(..., road_relative=True)``).
    """

    preview_s: float
    F: np.ndarray
    P: np.ndarray
    A_c: np.ndarray
    B: np.ndarray
    G: np.ndarray
    R: np.ndarray
    J_feedback: float
    q1: float | None = None  # the weights, where the law was built from them (preview_law)
    q2: float | None = None
    gains: np.ndarray = None


def optimal_preview(A: np.ndarray, B: np.ndarray, G: np.ndarray, Q: np.ndarray, R: float | np.ndarray, preview_s: float,
                    name: str = "system") -> PreviewLaw:
    """The optimal LQ law with a white disturbance w previewed over [t, t + tau] (any plant).

    Parameters
    ----------
    A, B, G : ndarray, shape (n, n), (n, 1), (n, 1)
        x' = A x + B u + G w.
    Q : ndarray, shape (n, n)
    R : float or ndarray, shape (1, 1)
        J = E[x^T Q x + u^T R u].
    preview_s : float
        tau >= 0, s.
    name : str, optional

    Returns
    -------
    PreviewLaw
    """
    if not preview_s >= 0:
        raise ValueError(f"{name}: the preview must be >= 0 s, got {preview_s!r}")
    A, B, G = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, G))
    R = np.asarray(R, dtype=float).reshape(1, 1)
    law = full_state_law(A, B, Q, R, V=G @ G.T, name=name)
    return PreviewLaw(preview_s=float(preview_s), F=law.F, P=law.P, A_c=A - B @ law.F, B=B, G=G, R=R,
                      J_feedback=law.J)


def preview_law(vehicle: QuarterCar, q1: float, q2: float, preview_s: float) -> PreviewLaw:
    """The optimal quarter-car law with preview ``preview_s`` for chapter 5's index with weights q1, q2 (R = 1).

    Parameters
    ----------
    vehicle : QuarterCar
    q1, q2 : float
    preview_s : float
        tau >= 0, s.

    Returns
    -------
    PreviewLaw
        With ``gains``; at tau = 0 the full-state law of :func:`qsusp.optimal.quarter_car_full_state`.
    """
    A, B, G, C = thompson_subsystem(quarter_car_system(vehicle))
    law = optimal_preview(A, B, G, C.T @ np.diag([q1, q2]) @ C, 1.0, preview_s,
                          name=f"{vehicle.name} preview law q1={q1:.4g}, q2={q2:.4g}")
    return replace(law, q1=float(q1), q2=float(q2), gains=printed_gains(-law.F[0], "thompson"))


class PreviewLaws:
    """The quarter car's preview laws with one Riccati solution per pair of weights, whatever the previews.

    The feedback F, the Riccati solution P and the closed loop A - B F do not depend on the preview (the road
    beyond the horizon is white, unknown noise): the laws of one pair of weights at every preview differ only in
    tau. Every law asked for is :func:`preview_law`'s, bit for bit, but each pair's equation is solved once (a
    pair without a stabilising solution fails once, and again each time it is asked for). The solutions live as
    long as the object: a study's searches share them, nothing is kept across runs.

    Parameters
    ----------
    vehicle : QuarterCar
    """

    def __init__(self, vehicle: QuarterCar):
        self.vehicle = vehicle
        self._solved = {}  # (q1, q2) -> the law at tau = 0, or the error its Riccati equation raised

    def __call__(self, q1: float, q2: float, preview_s: float) -> PreviewLaw:
        """The law of weights q1, q2 with preview ``preview_s`` (s, >= 0), as :func:`preview_law` gives it."""
        from .errors import QsuspError

        if not preview_s >= 0:
            raise ValueError(f"{self.vehicle.name}: the preview must be >= 0 s, got {preview_s!r}")
        key = (float(q1), float(q2))
        if key not in self._solved:
            try:
                self._solved[key] = preview_law(self.vehicle, q1, q2, 0.0)
            except QsuspError as exc:
                self._solved[key] = exc
        law = self._solved[key]
        if isinstance(law, Exception):
            raise law
        return replace(law, preview_s=float(preview_s))

    @property
    def solved(self) -> int:
        """Riccati equations solved so far (distinct pairs of weights)."""
        return len(self._solved)


def kernel(law: PreviewLaw, sigma: npt.ArrayLike) -> np.ndarray:
    """The feed-forward kernel k(sigma) = -R^-1 B^T exp(A_c^T sigma) P G (N/m for the quarter car: force per road
    velocity per second of preview).

    Parameters
    ----------
    law : PreviewLaw
    sigma : array_like
        Preview times in [0, tau], s.

    Returns
    -------
    ndarray
        k at each sigma.
    """
    sigma = np.atleast_1d(np.asarray(sigma, dtype=float))
    w, V = np.linalg.eig(law.A_c.T)  # A_c is stable with distinct eigenvalues: exp by its eigenvectors
    left = -(np.linalg.solve(law.R, law.B.T) @ V)[0]
    right = np.linalg.solve(V, law.P @ law.G)[:, 0]
    return np.real(np.exp(np.outer(sigma, w)) @ (left * right))


def feedforward_transfer(law: PreviewLaw, f: npt.ArrayLike) -> np.ndarray:
    """T(jw): the feed-forward force per unit road displacement at the wheel (closed form), N/m.

    Parameters
    ----------
    law : PreviewLaw
    f : array_like
        Hz.

    Returns
    -------
    ndarray, complex, shape (nf,)
    """
    jw = 2j * np.pi * np.asarray(f, dtype=float)
    n = law.A_c.shape[0]
    if law.preview_s == 0.0:
        return np.zeros(jw.shape, dtype=complex)
    E = _transition(law.A_c.T, law.preview_s)
    PG = (law.P @ law.G)[:, 0]
    rhs = (np.exp(jw * law.preview_s)[:, None] * (E @ PG)[None, :] - PG[None, :])  # (nf, n)
    x = np.linalg.solve(law.A_c.T[None] + jw[:, None, None] * np.eye(n), rhs[..., None])[..., 0]
    return -jw * (x @ np.linalg.solve(law.R, law.B.T)[0])


def _transition(A: np.ndarray, t: float) -> np.ndarray:
    """exp(A t) by A's eigenvectors, as :func:`kernel` (A_c is stable with distinct eigenvalues); by ``expm`` where
    the eigenvectors are ill-conditioned (above :data:`qsusp.linear.MODAL_CONDITION_LIMIT`). The eigenvectors, not
    Pade's squarings: a few small LAPACK calls instead of a chain of matrix products, which on a busy machine with
    a threaded BLAS cost some 30 times more for a 4 x 4 matrix (the envelope builds a law per candidate and speed)."""
    w, V = np.linalg.eig(A)
    if np.linalg.cond(V) > MODAL_CONDITION_LIMIT:
        return linalg.expm(A * t)
    return np.real((V * np.exp(w * t)) @ np.linalg.inv(V))


def sampled_transfer(sigma: npt.ArrayLike, values: npt.ArrayLike, f: npt.ArrayLike) -> np.ndarray:
    """T(jw) from a sampled kernel by the trapezoidal rule: jw sum_trapz k(sigma) e^{jw sigma}.

    Parameters
    ----------
    sigma, values : array_like, shape (m,)
        Samples of the kernel (``preview_kernels.csv``).
    f : array_like
        Hz.

    Returns
    -------
    ndarray, complex, shape (nf,)
    """
    sigma, values = np.asarray(sigma, dtype=float), np.asarray(values, dtype=float)
    jw = 2j * np.pi * np.asarray(f, dtype=float)
    if sigma.size < 2:
        return np.zeros(jw.shape, dtype=complex)
    return jw * np.trapezoid(values[None, :] * np.exp(np.outer(jw, sigma)), sigma, axis=-1)


def preview_model(vehicle: QuarterCar, laws: Sequence[PreviewLaw], transfer: Callable | None = None,
                  name: str = "preview law") -> LinearModel:
    """The quarter car under preview laws as a LinearModel batch for the one evaluator.

    Parameters
    ----------
    vehicle : QuarterCar
    laws : sequence of PreviewLaw
    transfer : callable, optional
        f -> T of shape (len(laws), nf); the laws' closed forms by default (a sampled kernel's
        :func:`sampled_transfer` to check a table).
    name : str, optional

    Returns
    -------
    LinearModel
        Batch shape (len(laws),).
    """
    laws = list(laws)
    model = two_mass(vehicle, gains=np.array([law.gains for law in laws]), road_relative=True, name=name)
    # the force acts +u on the body and -u on the wheel (two_mass's convention); states (x1, x2, x1', x2')
    b_u = np.array([0.0, 0.0, -1.0 / vehicle.wheel_mass, 1.0 / vehicle.body_mass])
    d_u = np.array([1.0 / vehicle.body_mass, 0.0, 0.0])
    if transfer is None:
        transfer = lambda f: np.array([feedforward_transfer(law, f) for law in laws])
    return model.__class__(model.A, model.B, model.C, model.D, name=name, states=model.states,
                           feedforward=RoadFeedForward(b_u, d_u, transfer))


def _metrics(vehicle, road, band, laws, **kwargs):
    m = evaluate(preview_model(vehicle, laws, **kwargs), road, band)
    return m.rcp, m.dtl, m.sws


def preview_sweep(vehicle: QuarterCar, road: Road, band: Band, designs: pd.DataFrame,
                  previews_s: Sequence[float]) -> list[dict]:
    """Each design's weights with every preview: RCP, DTL, SWS and the RCP gain over no preview.

    Parameters
    ----------
    vehicle, road, band
    designs : DataFrame
        ``group``, ``no``, ``q1``, ``q2`` (Table 5.1's weight-family designs).
    previews_s : sequence of float
        tau values, s.

    Returns
    -------
    list of dict
        :data:`PREVIEW_COLUMNS` per (design, preview).
    """
    rows, law_of = [], PreviewLaws(vehicle)
    for _, d in designs.iterrows():
        laws = [law_of(d["q1"], d["q2"], tau) for tau in [0.0] + list(previews_s)]
        rcp, dtl, sws = _metrics(vehicle, road, band, laws)
        for law, r, t, s in zip(laws[1:], rcp[1:], dtl[1:], sws[1:]):
            rows.append({"preview_s": law.preview_s, "preview_m": law.preview_s * road.speed, "group": d["group"],
                         "no": int(d["no"]), "q1": law.q1, "q2": law.q2, "rcp": r, "dtl_n": t, "sws_cm": 100 * s,
                         "rcp_gain_pct": 100.0 * (rcp[0] - r) / rcp[0]})
    return rows


def preview_kernels(vehicle: QuarterCar, road: Road, band: Band, designs: pd.DataFrame, previews_s: Sequence[float],
                    points: int) -> tuple:
    """Sampled kernels of each design and preview, with the RCP their trapezoidal integral gives.

    Parameters
    ----------
    vehicle, road, band
    designs : DataFrame
        ``group``, ``no``, ``q1``, ``q2``.
    previews_s : sequence of float
        tau > 0 values (tau = 0 has no kernel).
    points : int
        Samples over [0, tau].

    Returns
    -------
    rows : list of dict
        :data:`KERNEL_COLUMNS`.
    checks : list of (group, no, tau, exact RCP, RCP of the sampled kernel)
    """
    rows, checks, law_of = [], [], PreviewLaws(vehicle)
    for _, d in designs.iterrows():
        laws = [law_of(d["q1"], d["q2"], tau) for tau in previews_s if tau > 0]
        samples = [np.linspace(0.0, law.preview_s, points) for law in laws]
        values = [kernel(law, sigma) for law, sigma in zip(laws, samples)]
        exact = _metrics(vehicle, road, band, laws)[0]
        sampled = _metrics(vehicle, road, band, laws, transfer=lambda f: np.array(
            [sampled_transfer(s, v, f) for s, v in zip(samples, values)]))[0]
        for law, sigma, value, e, s in zip(laws, samples, values, exact, sampled):
            rows += [{"preview_s": law.preview_s, "group": d["group"], "no": int(d["no"]), "sigma_s": x,
                      "kernel_n_per_m": k} for x, k in zip(sigma, value)]
            checks.append((d["group"], int(d["no"]), law.preview_s, float(e), float(s)))
    return rows, checks


def preview_structure(vehicle: QuarterCar, road: Road, band: Band, preview_s: float,
                      laws: PreviewLaws | None = None) -> Callable[[np.ndarray], Metrics]:
    """X (n, 2) of log10 (q1, q2) -> Metrics of the preview laws (NaN where a law has no solution).

    A structure for :func:`qsusp.search.best_designs`: the best preview law at a row's targets.

    Parameters
    ----------
    vehicle : QuarterCar
    road : Road
        The road the designs are evaluated on.
    band : Band
        The analysis lines.
    preview_s : float
        Preview time tau, s.
    laws : PreviewLaws, optional
        Shared with the structures of other previews, so that a pair of weights tried at several previews (the
        searches' screens start from the same weights) is solved once; a store of its own otherwise.
    """
    from .errors import QsuspError
    from .linear import Metrics

    law_of = PreviewLaws(vehicle) if laws is None else laws

    def structure(X):
        X = np.atleast_2d(np.asarray(X, dtype=float))
        trial, ok = [], np.ones(len(X), bool)
        for i, (l1, l2) in enumerate(X):
            try:
                trial.append(law_of(10.0 ** l1, 10.0 ** l2, preview_s))
            except QsuspError:
                ok[i] = False
        out = np.full((3, len(X)), np.nan)
        if trial:
            out[:, ok] = np.array(_metrics(vehicle, road, band, trial))
        return Metrics(rcp=out[0], dtl=out[1], sws=out[2])

    return structure


def preview_best(vehicle: QuarterCar, road: Road, band: Band, designs: pd.DataFrame, targets: dict,
                 previews_s: Sequence[float], log_bounds: dict, settings: SLSQPSettings,
                 method: str) -> list[tuple[float, str, int, DesignOutcome]]:
    """The least-RCP preview law at each row's targets, for each preview.

    Parameters
    ----------
    vehicle, road, band
    designs : DataFrame
        ``group``, ``no``, ``q1``, ``q2``: each row's weights (the start; the other rows of its group too).
    targets : dict
        (group, no) -> Targets.
    previews_s : sequence of float
    log_bounds : dict
        ``q1``, ``q2`` -> {min, max} of log10 of the weights.
    settings, method
        Of :func:`qsusp.search.best_designs`.

    Returns
    -------
    list of (preview_s, group, no, DesignOutcome)
        The outcome's parameters are log10 q1 and log10 q2 (``log_q1``, ``log_q2``).
    """
    from .search import Bounds, DesignProblem, best_designs

    bounds = Bounds(("log_q1", "log_q2"), [log_bounds["q1"]["min"], log_bounds["q2"]["min"]],
                    [log_bounds["q1"]["max"], log_bounds["q2"]["max"]])
    results, law_of = [], PreviewLaws(vehicle)  # one Riccati solution per pair of weights, whichever preview
    for tau in previews_s:
        structure = preview_structure(vehicle, road, band, tau, law_of)
        for _, d in designs.iterrows():
            group = designs[designs["group"] == d["group"]]
            starts = np.log10(group[["q1", "q2"]].to_numpy(dtype=float))
            labels = tuple(f"weights {d['group']}{n}" for n in group["no"])
            problem = DesignProblem(f"preview {tau:g} s at table_5_1 row {d['group']}{d['no']}",
                                    targets[(d["group"], int(d["no"]))], starts, labels)
            results.append((tau, d["group"], int(d["no"]), best_designs(structure, [problem], bounds, settings,
                                                                        method)[0]))
    return results


def preview_saturation(sweep: pd.DataFrame, step_s: float, gain_pct: float) -> pd.DataFrame:
    """Per design row, the preview beyond which a further ``step_s`` buys less than ``gain_pct`` RCP.

    The least tau of the sweep such that for it and every longer preview tau' of the sweep with tau' + step_s
    also in the sweep, (RCP(tau') - RCP(tau' + step_s)) / RCP(tau') < gain_pct / 100.

    Parameters
    ----------
    sweep : DataFrame
        ``preview.csv``.
    step_s, gain_pct : float

    Returns
    -------
    DataFrame
        ``group, no, saturation_s, saturation_m, gain_at_saturation_pct`` (NaN where no such tau is in the sweep).
    """
    import pandas as pd

    rows = []
    for (group, no), part in sweep.groupby(["group", "no"], sort=True):
        taus = part["preview_s"].to_numpy(dtype=float)
        rcp = dict(zip(np.round(taus, 9), part["rcp"].to_numpy(dtype=float)))
        speed = float((part["preview_m"] / part["preview_s"]).dropna().iloc[0]) if (taus > 0).any() else np.nan
        further = {}
        for t in taus:
            later = rcp.get(round(t + step_s, 9))
            if later is not None:
                further[t] = 100.0 * (rcp[round(t, 9)] - later) / rcp[round(t, 9)]
        found = [t for t in sorted(further) if all(g < gain_pct for u, g in further.items() if u >= t)]
        t = found[0] if found else np.nan
        rows.append({"group": group, "no": int(no), "saturation_s": t, "saturation_m": t * speed,
                     "gain_at_saturation_pct": float(part.loc[np.isclose(taus, t), "rcp_gain_pct"].iloc[0])
                     if found else np.nan})
    return pd.DataFrame(rows)


def preview_claim(best: pd.DataFrame, preview_s: float) -> dict:
    """Mean and range of the RCP gains of the best preview laws at ``preview_s`` over Table 5.1's laws (rows met).

    Parameters
    ----------
    best : DataFrame
        ``preview_best.csv``.
    preview_s : float

    Returns
    -------
    dict
        ``mean_pct, min_pct, max_pct, rows`` (rows whose targets are met).
    """
    part = best[np.isclose(best["preview_s"], preview_s) & best["targets_met"].astype(bool)]
    gains = part["rcp_gain_pct"].to_numpy(dtype=float)
    if gains.size == 0:
        return {"mean_pct": np.nan, "min_pct": np.nan, "max_pct": np.nan, "rows": 0}
    return {"mean_pct": float(gains.mean()), "min_pct": float(gains.min()), "max_pct": float(gains.max()),
            "rows": int(gains.size)}
