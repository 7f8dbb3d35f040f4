"""The operating envelope: every system over ISO 8608 road classes and speeds, fixed against adaptive.

A system is a fixed design (its published 20 m/s, thesis-road tuning) and a batch of
candidate tunings of the same structure (passive: damping, or spring and damping;
active and slow-active: laws of other weights; semi-active: laws of its parent family;
the switched-stiffness car: its switchable springs with any damping), built in one
place, :func:`build_systems`. The adaptive system, in each condition (road, speed), takes
the most comfortable candidate (a_w or RCP) among those whose r.m.s. working space is
within the limit and whose DTL is no larger than the fixed design's in that condition;
failing that, within the working space alone; failing that, the candidate of least
working space (:func:`choose_adaptive`).

Every system here is positively homogeneous (linear, or the semi-active laws of eq 6.2-6.4),
and conditions of one spectrum slope differ by a factor only (:func:`spectrum_shapes`), so
the candidates are evaluated (:func:`qsusp.linear.evaluate`) or simulated
(:func:`qsusp.semiactive.simulate`, every law of every system as a lane) once per spectrum
shape and scaled to each condition. Each row carries the tyre contact (static wheel load,
lift-off probability :func:`lift_probability`), the travel probability and Rice's bump-stop
strike rate (:func:`strike_rate`); the semi-active ones are counted on long Gaussian profiles
with 95 % intervals (:func:`history_statistics`). :func:`summarise` draws the verdicts over the
conditions where the tyre keeps contact.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import special, stats

from .errors import ConfigError
from .io import GAIN_COLUMNS
from .linear import LinearModel, Metrics, evaluate, stack_models
from .models import three_mass, two_mass
from .slowactive import slow_active
from .vehicle import QuarterCar, damping_coefficient, spring_stiffness
from .road import ISO_WAVINESS, Road, gaussian_profiles, iso_road, road_profiles
from .semiactive import TABLE_FAMILIES, SemiActiveLaw, semiactive_law, simulate, simulate_history
from .weighting import wk

if TYPE_CHECKING:
    from collections.abc import Callable
    from collections.abc import Sequence
    import numpy.typing as npt
    from .linear import Band, Metrics

__all__ = [
    "GRAVITY",
    "BEST_KINDS",
    "LinearSystem",
    "SemiActiveSystem",
    "envelope_roads",
    "travel_probability",
    "choose_adaptive",
    "linear_fixed",
    "candidate_metrics",
    "adaptive_choice",
    "concat_laws",
    "semiactive_envelope",
    "best_rows",
    "passive_system",
    "absorber_system",
    "active_system",
    "slowactive_system",
    "switched_system",
    "semiactive_system",
    "lift_probability",
    "strike_rate",
    "static_wheel_load",
    "spectrum_shapes",
    "repeated_conditions",
    "batch_mean_interval",
    "history_statistics",
    "linear_frequencies",
    "EnvelopeSources",
    "build_systems",
    "RULES",
    "ENVELOPE_COLUMNS",
    "linear_probabilities",
    "envelope_records",
    "choice_records",
    "summarise",
    "thesis_contact",
    "band_convergence",
]

#: Standard gravity, m/s^2 (static wheel load of the DTL ratio).
GRAVITY = 9.80665

#: History elements (law x profile x channel x sample) held at once when counting probabilities
#: (about 160 MB of float64): a memory bound, not a numerical setting.
_HISTORY_ELEMENTS = 20_000_000

def _best_kinds():
    """Best table id -> (envelope system kind, law family or None), from the registry: the thesis's types whose
    designs are the four gains k1..k4 (the chapters with best-design tables); the simulated ones are the envelope's
    ``semiactive`` kind of their law family."""
    from .systems import best_design_types

    return {t.table.removeprefix("table_"): ("semiactive", t.law_family) if t.law_family else (t.name, None)
            for t in best_design_types()}


#: The best-design tables of the other chapters: table id -> (system kind, law family or None).
BEST_KINDS = _best_kinds()


@dataclass(frozen=True)
class LinearSystem:
    """A linear system of the envelope: fixed design and candidate tunings.

    Attributes
    ----------
    name : str
    fixed : LinearModel
        The published design (no batch).
    candidates : LinearModel
        Candidate tunings, batch shape (n,).
    labels : tuple of str
        One per candidate (its parameters, for the adaptive choices table).
    static_load : float
        Static wheel load, N (the DTL ratio's denominator).
    adapts : str
        What the adaptive system retunes (for the report).
    wheel_mass : float
        Unsprung mass, kg (verdicts compare like with like: systems of one wheel mass).
    speeds : tuple of float, optional
        Empty for a system that is the same at every speed. A system whose law depends on the speed (a road
        sensor a fixed distance ahead of the wheel: preview time d / U) holds one design per speed here:
        ``fixed`` has batch (n_speeds,) and ``candidates`` (n_candidates, n_speeds), and each condition is
        evaluated with the design of its speed.
    """

    name: str
    fixed: LinearModel
    candidates: LinearModel
    labels: tuple
    static_load: float
    adapts: str
    wheel_mass: float
    speeds: tuple = ()


@dataclass(frozen=True)
class SemiActiveSystem:
    """A semi-active system of the envelope: fixed law and candidate laws (batch (n,)).

    Attributes
    ----------
    name : str
    vehicle : QuarterCar
        The car the laws are simulated on.
    fixed : SemiActiveLaw
        The published law (no batch).
    candidates : SemiActiveLaw
        Candidate laws, batch shape (n,), the fixed law first.
    labels : tuple of str
        One per candidate (its gains, for the adaptive choices table).
    static_load : float
        Static wheel load, N (the DTL ratio's denominator).
    adapts : str
        What the adaptive system retunes (for the report).
    wheel_mass : float
        Unsprung mass, kg.
    """

    name: str
    vehicle: object
    fixed: SemiActiveLaw
    candidates: SemiActiveLaw  # the fixed law first
    labels: tuple
    static_load: float
    adapts: str
    wheel_mass: float


def envelope_roads(classes: Sequence[str], speeds: Sequence[float], thesis_road: Road | None = None,
                   waviness: float = ISO_WAVINESS) -> tuple:
    """The envelope's roads as one batch of shape (n_roads, n_speeds).

    Parameters
    ----------
    classes : sequence of str
        ISO 8608 classes, each at its geometric-mean Gd(n0).
    speeds : sequence of float
        m/s.
    thesis_road : Road, optional
        A further row: this road's roughness and slope at every speed.
    waviness : float, optional

    Returns
    -------
    roads : Road
        Array fields of shape (n_roads, n_speeds).
    names : list of str
        Row names (the classes, then ``"thesis"``).
    """
    speeds = np.asarray(speeds, dtype=float)
    iso = iso_road(np.asarray(classes)[:, None], speeds[None, :], waviness)
    roughness, exponent = iso.roughness, np.full(iso.roughness.shape, float(waviness))
    names = list(classes)
    if thesis_road is not None:
        roughness = np.vstack([roughness, np.full(speeds.size, thesis_road.roughness)])
        exponent = np.vstack([exponent, np.full(speeds.size, thesis_road.exponent)])
        names.append("thesis")
    return Road(roughness, exponent, np.broadcast_to(speeds, roughness.shape).copy()), names


def travel_probability(sws: npt.ArrayLike, limit: npt.ArrayLike) -> np.ndarray:
    """P(|x1 - x2| > limit) of a zero-mean Gaussian working space of r.m.s. ``sws`` (same units).

    Parameters
    ----------
    sws : array_like
        R.m.s. working space (m, or any unit).
    limit : array_like
        The travel limit, in ``sws``'s unit.

    Returns
    -------
    ndarray
        The probability, broadcast over the two.
    """
    return special.erfc(np.asarray(limit) / (np.sqrt(2.0) * np.asarray(sws)))


def lift_probability(dtl: npt.ArrayLike, static_load: npt.ArrayLike) -> np.ndarray:
    """P(dynamic tyre load < -static load) of a zero-mean Gaussian tyre load of r.m.s. ``dtl`` (N): lift-off.

    Parameters
    ----------
    dtl : array_like
        R.m.s. dynamic tyre load, N.
    static_load : array_like
        Static wheel load, N (:func:`static_wheel_load`).

    Returns
    -------
    ndarray
        The probability that the wheel leaves the road, broadcast over the two.
    """
    return 0.5 * special.erfc(np.asarray(static_load) / (np.sqrt(2.0) * np.asarray(dtl)))


def strike_rate(sws: npt.ArrayLike, sws_rate: npt.ArrayLike, limit: float, speed: npt.ArrayLike) -> np.ndarray:
    """Expected bump-stop strikes per km: Rice's rate of crossings of |x1 - x2| = limit.

    For a zero-mean Gaussian working space of r.m.s. ``sws`` whose rate has r.m.s.
    ``sws_rate``, the up-crossings of +limit and the down-crossings of -limit each occur
    (sws_rate / (2 pi sws)) exp(-limit^2 / (2 sws^2)) times a second; divided by the speed,
    per km of road.

    Parameters
    ----------
    sws, sws_rate : array_like
        m and m/s.
    limit : float
        m.
    speed : array_like
        m/s.

    Returns
    -------
    ndarray
        Strikes per km.
    """
    sws, sws_rate = np.asarray(sws, dtype=float), np.asarray(sws_rate, dtype=float)
    per_second = sws_rate / (np.pi * sws) * np.exp(-0.5 * (limit / sws) ** 2)
    return 1000.0 * per_second / np.asarray(speed, dtype=float)


def static_wheel_load(vehicle: QuarterCar, extra_mass: float = 0.0) -> float:
    """Static load on the tyre, N: body, wheel and any further sprung or unsprung mass, times g.

    Parameters
    ----------
    vehicle : QuarterCar
    extra_mass : float
        Mass carried besides the body and wheel (an absorber's), kg.

    Returns
    -------
    float
        N (with :data:`GRAVITY`).
    """
    return (vehicle.body_mass + vehicle.wheel_mass + extra_mass) * GRAVITY


def choose_adaptive(rcp: np.ndarray, sws: np.ndarray, sws_limit: float, dtl: np.ndarray | None = None,
                    dtl_limit: npt.ArrayLike | None = None) -> tuple:
    """Index (along axis 0) of the adaptive choice in each condition.

    The rule: least RCP among the candidates within the working-space limit whose DTL is
    no larger than ``dtl_limit`` (the fixed design's DTL in the same condition, so that
    adapting buys comfort without spending road holding); if none, least RCP within the
    working-space limit alone; if none, least working space.

    Parameters
    ----------
    rcp, sws : ndarray, shape (n_candidates, ...)
    sws_limit : float
        Same units as ``sws``.
    dtl : ndarray, shape (n_candidates, ...), optional
    dtl_limit : array_like, shape (...), optional

    Returns
    -------
    index : ndarray of int, shape (...)
    tier : ndarray of int, shape (...)
        0: both limits met, 1: the working space only, 2: neither (least working space).
    """
    rcp, sws = np.asarray(rcp, dtype=float), np.asarray(sws, dtype=float)
    space = np.isfinite(rcp) & np.isfinite(sws) & (sws <= sws_limit)
    both = space & (np.asarray(dtl) <= np.asarray(dtl_limit) * (1 + 1e-9)) if dtl is not None else space
    least = lambda ok: np.argmin(np.where(ok, rcp, np.inf), axis=0)
    least_sws = np.argmin(np.where(np.isfinite(sws), sws, np.inf), axis=0)
    tier = np.where(both.any(axis=0), 0, np.where(space.any(axis=0), 1, 2))
    return np.choose(tier, [least(both), least(space), least_sws]), tier


def linear_fixed(systems: Sequence[LinearSystem], roads: Road, band: Band) -> Metrics:
    """Every linear system's fixed design over the road batch: one call of the evaluator.

    Parameters
    ----------
    systems : sequence of LinearSystem
    roads : Road
        A batch of roads (:func:`envelope_roads`).
    band : Band
        The analysis lines (log-spaced, :func:`linear_frequencies`).

    Returns
    -------
    Metrics
        Shape (n_systems,) + roads.batch_shape, with ``aw`` (ISO 2631-1 Wk).
    """
    stacked = stack_models([s.fixed for s in systems], name="envelope fixed designs")
    metrics = evaluate(stacked, roads, band, aw_weighting=wk, sws_rate=True)
    if not any(s.speeds for s in systems):
        return metrics
    sizes = [int(np.prod(s.fixed.batch_shape)) for s in systems]
    offsets = np.concatenate([[0], np.cumsum(sizes)])

    def per_system(values):  # each system's designs to its conditions (speed-dependent ones: the design of each speed)
        return np.stack([_at_speeds(values[a:b], s, roads, axis=0) if s.speeds else values[a]
                         for s, a, b in zip(systems, offsets[:-1], offsets[1:])])

    return Metrics(*(per_system(getattr(metrics, k)) for k in ("rcp", "dtl", "sws")), aw=per_system(metrics.aw),
                   sws_rate=per_system(metrics.sws_rate))


def _at_speeds(values, system, roads, axis):
    """From values over a speed-dependent system's designs (along ``axis``) x the road batch, each condition's
    value with the design of its own speed (``ValueError`` where a condition's speed has no design)."""
    speed = np.broadcast_to(roads.speed, roads.batch_shape)
    designed = np.asarray(system.speeds, dtype=float)
    match = np.isclose(speed[..., None], designed, rtol=1e-12, atol=0.0)
    if not match.any(axis=-1).all():
        missing = sorted(set(np.ravel(speed)[~match.any(axis=-1).ravel()]))
        raise ValueError(f"{system.name}: no design for the speed(s) {missing} m/s (designed for {list(designed)})")
    index = np.argmax(match, axis=-1)
    index = np.expand_dims(index, tuple(range(axis + 1)))
    return np.take_along_axis(values, index, axis=axis).squeeze(axis)


def linear_frequencies(band: Band, points: int) -> np.ndarray:
    """The linear evaluator's lines over a band: ``points`` log-spaced from f_min to f_max, Hz.

    Log spacing resolves a lightly damped resonance at 1 Hz as finely as the wheel hop at 10 Hz,
    with far fewer lines than a uniform grid down to a low lower edge (the envelope's
    0.05-80 Hz: 300 points integrate within 0.06 % of a 0.002 Hz grid, where 0.05 Hz lines
    are 0.8 % off for gamma = 0.05).

    Parameters
    ----------
    band : Band
        Its ``f_min`` and ``f_max`` (Hz) bound the lines.
    points : int
        Number of lines.

    Returns
    -------
    ndarray, shape (points,)
        Hz, both band edges included.
    """
    return np.geomspace(band.f_min, band.f_max, int(points))


def candidate_metrics(system: LinearSystem, roads: Road, band: Band | npt.ArrayLike) -> dict:
    """Every candidate tuning of a linear system over the road batch: one evaluator call per spectrum shape.

    The linear systems are homogeneous, so each candidate is evaluated on one reference road per
    spectrum shape (:func:`spectrum_shapes`) and every condition of that shape follows by its
    amplitude factor (the frequency response, the costly part, is computed once per candidate).

    Parameters
    ----------
    system : LinearSystem
    roads : Road
        Batch of any shape.
    band : Band or array_like
        As for :func:`qsusp.linear.evaluate`.

    Returns
    -------
    dict
        ``rcp``, ``dtl``, ``sws``, ``aw``, ``sws_rate`` of shape (n_candidates,) + roads.batch_shape;
        unstable candidates are NaN.
    """
    n = system.candidates.batch_shape[0]
    if system.speeds:  # a law that changes with the speed: every candidate's design of each speed on the roads
        m = evaluate(system.candidates, roads, band, require_stable=False, aw_weighting=wk, sws_rate=True,
                     method="modal")
        return {key: _at_speeds(getattr(m, key), system, roads, axis=1) for key in ("rcp", "dtl", "sws", "aw",
                                                                                      "sws_rate")}
    groups = spectrum_shapes(roads)
    references = Road(np.array([g[3] for g in groups]), np.array([g[0] for g in groups]), 1.0)
    m = evaluate(system.candidates, references, band, require_stable=False, aw_weighting=wk, sws_rate=True,
                 method="modal")  # thousands of candidates on hundreds of lines: the modal response
    out = {}
    for key in ("rcp", "dtl", "sws", "aw", "sws_rate"):
        value = np.empty((n, int(np.prod(roads.batch_shape))))
        for g, (_, index, factor, _) in enumerate(groups):
            value[:, index] = getattr(m, key)[:, g, None] * factor[None, :]
        out[key] = value.reshape((n,) + roads.batch_shape)
    return out


def adaptive_choice(metrics: Metrics | dict, sws_limit: float, hold_dtl: bool = True, comfort: str = "aw") -> tuple:
    """The adaptive tuning in every condition from the candidates' metrics (candidate 0: the fixed design).

    Parameters
    ----------
    metrics : Metrics or dict
        ``rcp``, ``dtl``, ``sws``, ``aw`` of shape (n_candidates, ...).
    sws_limit : float
        m.
    hold_dtl : bool, optional
        True: the DTL may not exceed the fixed design's in the same condition (see :func:`choose_adaptive`).
    comfort : {"aw", "rcp"}, optional
        The comfort measure the choice minimises: ISO 2631-1 a_w (the envelope's) or the thesis's RCP.

    Returns
    -------
    chosen : dict
        ``rcp``, ``dtl``, ``sws``, ``aw`` of the chosen candidates, shape (...).
    index : ndarray of int
    tier : ndarray of int
        Which rule of :func:`choose_adaptive` decided.
    """
    get = (lambda k: metrics[k]) if isinstance(metrics, dict) else (lambda k: getattr(metrics, k))
    dtl = get("dtl")
    index, tier = choose_adaptive(get(comfort), get("sws"), sws_limit, dtl if hold_dtl else None,
                                  dtl[0] if hold_dtl else None)
    pick = lambda a: np.take_along_axis(a, index[None], axis=0)[0]
    keys = [k for k in ("rcp", "dtl", "sws", "aw", "sws_rate") if (k in metrics if isinstance(metrics, dict)
                                                                    else getattr(metrics, k, None) is not None)]
    return {k: pick(get(k)) for k in keys}, index, tier


def concat_laws(laws: Sequence[SemiActiveLaw], name: str = "semi-active laws") -> SemiActiveLaw:
    """One flat batch of semi-active laws from several (their batches flattened, in order).

    Parameters
    ----------
    laws : sequence of SemiActiveLaw
        Laws of any batch shapes.
    name : str
        The batch's name (in a diverging simulation's message).

    Returns
    -------
    SemiActiveLaw
        Batch shape (total laws,).
    """
    flat = lambda a, k: np.reshape(a, (-1,) + k)
    return SemiActiveLaw(np.concatenate([flat(law.spring, ()) for law in laws]),
                         np.concatenate([flat(law.damper, ()) for law in laws]),
                         np.concatenate([flat(law.saf, (5,)) for law in laws]), name=name)


def spectrum_shapes(roads: Road) -> list[tuple[float, np.ndarray, np.ndarray, float]]:
    """The conditions grouped by the shape of their temporal road spectrum.

    D(f) = B1 U^(n1 - 1) f^-n1: conditions of one slope n1 differ by the factor
    B1 U^(n1 - 1) only, so a positively homogeneous system (linear, or the semi-active
    laws of eq 6.2-6.4) simulated on one of them gives every other by scaling its
    responses by the square root of that factor.

    Parameters
    ----------
    roads : Road
        A batch of roads (any shape).

    Returns
    -------
    list of (float, ndarray of int, ndarray, float)
        Per distinct slope: n1, the flat indices of its conditions, each condition's
        amplitude factor relative to the group's reference, and the reference level
        B1 U^(n1 - 1) (the geometric mean of the group's; ``Road(level, n1, 1.0)``).
    """
    exponent = np.broadcast_to(roads.exponent, roads.batch_shape).ravel()
    level = np.ravel(np.broadcast_to(roads.roughness * roads.speed ** (roads.exponent - 1.0), roads.batch_shape))
    groups = []
    for n1 in np.unique(exponent):
        index = np.flatnonzero(exponent == n1)
        reference = np.exp(np.mean(np.log(level[index])))
        groups.append((float(n1), index, np.sqrt(level[index] / reference), float(reference)))
    return groups


def repeated_conditions(roads: Road, names: Sequence[str], speeds: Sequence[float],
                        rtol: float = 1e-9) -> list[tuple[tuple[str, float], tuple[str, float]]]:
    """Pairs of conditions whose temporal spectra are equal (ISO class k at 4U is class k+1 at U).

    Parameters
    ----------
    roads : Road
        The batch of roads, shape (len(names), len(speeds)).
    names : sequence of str
        The road of each row.
    speeds : sequence of float
        The speed of each column, m/s.
    rtol : float
        Relative tolerance within which two spectrum levels B1 U^(n1 - 1) are equal (their slopes n1 must be
        equal exactly): rounding, not a setting (the levels of repeated conditions agree to the last digits).

    Returns
    -------
    list of ((str, float), (str, float))
        (road name, speed) of each repeated condition and of the first condition it repeats.
    """
    exponent = np.broadcast_to(roads.exponent, roads.batch_shape)
    level = np.broadcast_to(roads.roughness * roads.speed ** (roads.exponent - 1.0), roads.batch_shape)
    cells = [(r, j) for r in range(len(names)) for j in range(len(speeds))]
    out = []
    for a, (r, j) in enumerate(cells):
        for (q, k) in cells[:a]:
            if exponent[r, j] == exponent[q, k] and np.isclose(level[r, j], level[q, k], rtol=rtol, atol=0.0):
                out.append(((names[r], float(speeds[j])), (names[q], float(speeds[k]))))
                break
    return out


def batch_mean_interval(per_batch: np.ndarray, floor: float) -> np.ndarray:
    """Mean over independent batches and the half-width of its 95 % interval (Student t).

    Batches are whole profiles, independent by construction, so the interval accounts for
    the autocorrelation of the samples within a profile.

    Parameters
    ----------
    per_batch : ndarray, shape (n_batches, ...)
    floor : float
        Smallest half-width reported (where every batch counts the same, e.g. zero: the
        rule-of-three bound of the sample count).

    Returns
    -------
    mean, half_width : ndarray, shape (...)
    """
    n = per_batch.shape[0]
    half = stats.t.ppf(0.975, n - 1) * np.std(per_batch, axis=0, ddof=1) / np.sqrt(n)
    return per_batch.mean(axis=0), np.maximum(half, floor)


def history_statistics(vehicle: QuarterCar, laws: SemiActiveLaw, profiles: np.ndarray, sample_rate: float,
                       simulation: dict, factors: np.ndarray, travel_limit: float, static_load: float,
                       speeds: np.ndarray, max_elements: int = _HISTORY_ELEMENTS) -> dict:
    """Travel and lift-off probabilities, and bump-stop strikes, counted from simulated histories.

    The laws are simulated once on the reference profiles; a condition whose road is the
    reference times ``factor`` scales every response by the factor (positive homogeneity),
    so its thresholds are the limits divided by the factor.

    Parameters
    ----------
    vehicle : QuarterCar
    laws : SemiActiveLaw
        Batch (n,).
    profiles : ndarray, shape (n_profiles, nt)
    sample_rate : float
    simulation : dict
        ``lag``, ``time_constant``, ``substeps``, ``transient``.
    factors : ndarray, shape (m,)
        Amplitude factor of each condition over the reference profiles.
    travel_limit : float
        m.
    static_load : float
        N.
    speeds : ndarray, shape (m,)
        m/s (strikes per km).
    max_elements : int, optional
        Bound on the history elements held at once (the laws are simulated in chunks).

    Returns
    -------
    dict
        ``p_travel``, ``p_travel_ci``, ``p_lift``, ``p_lift_ci``, ``strikes_per_km`` of shape (n, m).
    """
    first = int(round(simulation["transient"] * sample_rate))
    n_p, nt = profiles.shape
    n_rec = nt - first
    floor = 3.0 / (n_p * n_rec)
    travel = np.asarray(travel_limit / factors, dtype=float)
    lift = np.asarray(static_load / factors, dtype=float)
    n = laws.spring.size
    keys = ("p_travel", "p_travel_ci", "p_lift", "p_lift_ci", "strikes_per_km")
    out = {k: np.empty((n, factors.size)) for k in keys}
    per_chunk = max(1, int(max_elements // (7 * n_p * nt)))
    for start in range(0, n, per_chunk):
        rows = slice(start, min(n, start + per_chunk))
        part = SemiActiveLaw(laws.spring[rows], laws.damper[rows], laws.saf[rows])
        history = simulate_history(vehicle, part, profiles, sample_rate, **simulation)
        sws = np.abs(history.sws[..., first:])  # (laws, profiles, samples)
        tyre = history.tyre_load[..., first:]
        for i in range(sws.shape[0]):
            over = np.sort(sws[i], axis=-1)
            # fraction of samples beyond each condition's threshold, per profile (the batches)
            beyond = np.stack([1.0 - np.searchsorted(row, travel, side="right") / n_rec for row in over])
            low = np.sort(tyre[i], axis=-1)
            lifted = np.stack([np.searchsorted(row, -lift, side="left") / n_rec for row in low])
            k = start + i
            out["p_travel"][k], out["p_travel_ci"][k] = batch_mean_interval(beyond, floor)
            out["p_lift"][k], out["p_lift_ci"][k] = batch_mean_interval(lifted, floor)
            # up-crossings of |x1 - x2| through each threshold, per second of the analysed window
            inside = sws[i][..., :, None] > travel  # (profiles, samples, conditions)
            crossings = np.sum(inside[:, 1:] & ~inside[:, :-1], axis=(0, 1)) / (n_p * (n_rec - 1) / sample_rate)
            out["strikes_per_km"][k] = 1000.0 * crossings / speeds
    return out


def semiactive_envelope(systems: Sequence[SemiActiveSystem], roads: Road, band: Band, profile_settings: dict,
                        statistics: dict, simulation: dict, sws_limit: float, travel_limit: float,
                        hold_dtl: bool | None = True, comfort: str | None = "aw") -> tuple:
    """Semi-active systems over the envelope: one simulation batch per spectrum shape, every law as a lane.

    Every candidate law of every system is simulated on the seeded eq 3.3 profiles of one
    reference road per spectrum shape (:func:`spectrum_shapes`); every condition of that
    shape follows by scaling (the laws are positively homogeneous), so no simulation runs
    per condition. The fixed and chosen laws are then simulated on long Gaussian profiles
    (:func:`qsusp.road.gaussian_profiles`) for the travel and lift-off probabilities with
    their 95 % intervals (:func:`history_statistics`).

    Parameters
    ----------
    systems : sequence of SemiActiveSystem
        All on the same vehicle (one static wheel load).
    roads : Road
        Batch (n_roads, n_speeds) (:func:`envelope_roads`).
    band : Band
    profile_settings : dict
        ``n_profiles``, ``duration``, ``sample_rate``, ``seed`` of the eq 3.3 profiles (the r.m.s. values).
    statistics : dict
        ``n_profiles``, ``duration``, ``seed`` of the Gaussian profiles (the probabilities).
    simulation : dict
        ``lag``, ``time_constant``, ``substeps``, ``transient`` of the simulator.
    sws_limit, travel_limit : float
        R.m.s. working-space limit of the adaptive choice and the travel limit, m.
    hold_dtl, comfort : optional
        As for :func:`adaptive_choice`.

    Returns
    -------
    list of dict
        Per system: ``fixed`` and ``adaptive`` metrics (``rcp``, ``dtl``, ``sws``, ``aw``,
        ``p_travel``, ``p_travel_ci``, ``p_lift``, ``p_lift_ci``, ``strikes_per_km``; arrays
        (n_roads, n_speeds)), ``index`` and ``tier`` of the adaptive choice, and ``candidates``
        (``rcp``, ``dtl``, ``sws``, ``aw`` of every candidate, (n, n_roads, n_speeds)).
    dict
        ``simulated_lanes`` and ``statistics_lanes`` (law x profile lanes simulated) and the
        number of spectrum shapes.
    """
    vehicle = systems[0].vehicle
    sizes = [s.candidates.spring.size for s in systems]
    batch = concat_laws([s.candidates for s in systems])  # each system's first candidate is its fixed law
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    fs = profile_settings["sample_rate"]
    t = np.arange(int(round(profile_settings["duration"] * fs))) / fs
    n_p = profile_settings["n_profiles"]
    first = int(round(simulation["transient"] * fs))
    shape = roads.batch_shape
    n_c = int(np.prod(shape))
    speeds = np.broadcast_to(roads.speed, shape).ravel()
    metric_keys = ("rcp", "dtl", "sws", "aw")
    candidates = {k: np.empty((batch.spring.size, n_c)) for k in metric_keys}
    groups = spectrum_shapes(roads)
    for n1, index, factor, level in groups:
        profiles = road_profiles(Road(level, n1, 1.0), band, t, n_p, profile_settings["seed"])
        res = simulate(vehicle, batch, profiles, fs, band=band, aw_weighting=wk, **simulation)
        for k in metric_keys:  # ensemble means on the reference road, times each condition's factor
            candidates[k][:, index] = np.mean(getattr(res.ensemble, k), axis=-1)[:, None] * factor[None, :]
    keys = metric_keys + ("p_travel", "p_travel_ci", "p_lift", "p_lift_ci", "strikes_per_km")
    results = []
    for i, system in enumerate(systems):
        part = {k: v[offsets[i]:offsets[i + 1]] for k, v in candidates.items()}
        chosen, index, tier = adaptive_choice(part, sws_limit, hold_dtl, comfort)
        results.append({"fixed": {k: part[k][0].copy() for k in metric_keys} | {k: np.empty(n_c) for k in keys[4:]},
                        "adaptive": chosen | {k: np.empty(n_c) for k in keys[4:]},
                        "index": index, "tier": tier, "candidates": part})
    # the probabilities: the fixed and the chosen laws on long Gaussian profiles, once per spectrum shape
    period = int(round(statistics["duration"] * fs))
    lanes = 0
    static_load = systems[0].static_load  # one vehicle: one static wheel load
    for n1, cells, factor, level in groups:
        profiles = gaussian_profiles(Road(level, n1, 1.0), band, fs, period, first + period, statistics["n_profiles"],
                                     statistics["seed"])
        # every system's fixed law and the laws it chooses on this shape's conditions: one history batch
        needed = [np.unique(np.concatenate([[0], out["index"][cells]])) for out in results]
        picked = np.concatenate([offsets[i] + n for i, n in enumerate(needed)])
        laws = SemiActiveLaw(batch.spring[picked], batch.damper[picked], batch.saf[picked])
        counted = history_statistics(vehicle, laws, profiles, fs, simulation, factor, travel_limit, static_load,
                                     speeds[cells])
        lanes += picked.size * statistics["n_profiles"]
        start = np.concatenate([[0], np.cumsum([n.size for n in needed])])
        for i, out in enumerate(results):
            where = start[i] + np.searchsorted(needed[i], out["index"][cells])
            for k in keys[4:]:
                out["fixed"][k][cells] = counted[k][start[i]]
                out["adaptive"][k][cells] = counted[k][where, np.arange(cells.size)]
    for out in results:
        for part in ("fixed", "adaptive"):
            out[part] = {k: np.reshape(v, shape) for k, v in out[part].items()}
        out["index"], out["tier"] = out["index"].reshape(shape), out["tier"].reshape(shape)
        out["candidates"] = {k: v.reshape((-1,) + shape) for k, v in out["candidates"].items()}
    return results, {"simulated_lanes": int(batch.spring.size * n_p * len(groups)), "statistics_lanes": int(lanes),
                     "spectrum_shapes": len(groups)}


def best_rows(tables: dict) -> list[dict]:
    """The (c)2 row of each best-design table whose targets are met, as extra envelope systems.

    Parameters
    ----------
    tables : dict
        Table id (``"5_1"`` ... ``"7_1"``) -> DataFrame with ``group``, ``no``, ``k1``..``k4``,
        ``targets_met`` (and ``ks``, ``cs`` for ``7_1``).

    Returns
    -------
    list of dict
        ``name`` ("best 5.1 (c)2"), ``table``, ``kind``, ``family``, ``gains`` (4,), and
        ``ks``, ``cs`` for the slow-active table.
    """
    out = []
    for table, frame in tables.items():
        if table not in BEST_KINDS:
            raise ValueError(f"best_rows: unknown best table {table!r} (one of {', '.join(BEST_KINDS)})")
        met = frame["targets_met"].astype(str).str.strip().str.lower().isin(["true", "1", "1.0", "yes"])
        row = frame[(frame["group"].astype(str) == "c") & (frame["no"].astype(int) == 2) & met]
        if row.empty:
            continue
        row = row.iloc[0]
        kind, family = BEST_KINDS[table]
        entry = {"name": f"best {table.replace('_', '.')} (c)2", "table": table, "kind": kind, "family": family,
                 "gains": row[["k1", "k2", "k3", "k4"]].to_numpy(dtype=float)}
        if kind == "slowactive":
            entry.update(ks=float(row["ks"]), cs=float(row["cs"]))
        out.append(entry)
    return out


def semiactive_system(name: str, vehicle: QuarterCar, gains: npt.ArrayLike, family: str,
                      candidate_gains: npt.ArrayLike) -> SemiActiveSystem:
    """A semi-active system from printed gains; candidates: the law itself, then laws of the same family.

    Parameters
    ----------
    name : str
    vehicle : QuarterCar
    gains : array_like, shape (4,)
        The printed law's k1, k2 (N/m), k3, k4 (N s/m).
    family : str
        The law family (:data:`qsusp.semiactive.FAMILIES`).
    candidate_gains : array_like, shape (n, 4) or (4 n,)
        The other candidate laws' gains, same units.

    Returns
    -------
    SemiActiveSystem
        The printed law is also the first candidate.
    """
    batch = np.vstack([np.asarray(gains, dtype=float), np.asarray(candidate_gains, dtype=float).reshape(-1, 4)])
    labels = tuple(_label(k1=a, k2=b, k3=c, k4=d) for a, b, c, d in batch)
    return SemiActiveSystem(name, vehicle, semiactive_law(np.asarray(gains, dtype=float), family, name=name),
                            semiactive_law(batch, family), labels, static_wheel_load(vehicle),
                            f"law ({family} parent active laws of other weights)", vehicle.wheel_mass)



def _label(**values):
    return " ".join(f"{k}={v:.6g}" for k, v in values.items())


def passive_system(name: str, vehicle: QuarterCar, ks: float, cs: float, gammas: npt.ArrayLike,
                   fn_hz: npt.ArrayLike | None = None) -> LinearSystem:
    """A two-mass passive system; candidates: damping ratios ``gammas`` at its spring, or every (fn, gamma).

    Parameters
    ----------
    name : str
    vehicle : QuarterCar
    ks, cs : float
        The fixed design, N/m and N s/m.
    gammas : array_like
        Candidate damping ratios gamma = Cs / (2 sqrt(Ks mb)).
    fn_hz : array_like, optional
        Candidate body frequencies (Hz); given, the spring is retuned as well.

    Returns
    -------
    LinearSystem
        The fixed design is also the first candidate.
    """
    mb = vehicle.body_mass
    gammas = np.asarray(gammas, dtype=float)
    if fn_hz is None:
        k = np.full(gammas.size, float(ks))
        g = gammas
        adapts = "damping (spring fixed)"
    else:
        fn, g = (a.ravel() for a in np.meshgrid(np.asarray(fn_hz, dtype=float), gammas, indexing="ij"))
        k = spring_stiffness(fn, mb)
        adapts = "spring and damping"
    k = np.concatenate([[ks], k])
    c = np.concatenate([[cs], damping_coefficient(g, k[1:], mb)])
    labels = tuple(_label(ks=a, cs=b) for a, b in zip(k, c))
    return LinearSystem(name, two_mass(vehicle, ks, cs, name=name), two_mass(vehicle, k, c, name=name), labels,
                        static_wheel_load(vehicle), adapts, vehicle.wheel_mass)


def absorber_system(name: str, vehicle: QuarterCar, ks: float, cs: float, absorber_mass: float, ka: float,
                    ca: float, gammas: npt.ArrayLike) -> LinearSystem:
    """A three-mass (dynamic absorber) system; candidates: suspension damping ratios at its spring and absorber.

    Parameters
    ----------
    name : str
    vehicle : QuarterCar
    ks, cs : float
        The suspension's spring (N/m) and damper (N s/m).
    absorber_mass : float
        The absorber's mass on the wheel, kg.
    ka, ca : float
        The absorber's spring (N/m) and damper (N s/m).
    gammas : array_like
        Candidate suspension damping ratios gamma = Cs / (2 sqrt(Ks mb)).

    Returns
    -------
    LinearSystem
        The fixed design is also the first candidate.
    """
    g = np.asarray(gammas, dtype=float)
    c = np.concatenate([[cs], damping_coefficient(g, ks, vehicle.body_mass)])
    labels = tuple(_label(ks=ks, cs=b) for b in c)
    return LinearSystem(name, three_mass(vehicle, ks, cs, absorber_mass, ka, ca, name=name),
                        three_mass(vehicle, ks, c, absorber_mass, ka, ca, name=name), labels,
                        static_wheel_load(vehicle, absorber_mass), "suspension damping (spring and absorber fixed)", vehicle.wheel_mass)


def active_system(name: str, vehicle: QuarterCar, gains: npt.ArrayLike, candidate_gains: npt.ArrayLike,
                  road_relative: bool) -> LinearSystem:
    """A full-state (``road_relative``) or limited-state active law; candidates: laws of other weights.

    Parameters
    ----------
    name : str
    vehicle : QuarterCar
    gains : array_like, shape (4,)
        The printed law's k1, k2 (N/m), k3, k4 (N s/m).
    candidate_gains : array_like, shape (n, 4) or (4 n,)
        The other candidate laws' gains, same units.
    road_relative : bool
        Whether the displacement feedback is relative to the road (the full-state law) or absolute.

    Returns
    -------
    LinearSystem
        The printed law is also the first candidate.
    """
    gains = np.asarray(gains, dtype=float)
    batch = np.vstack([gains, np.asarray(candidate_gains, dtype=float).reshape(-1, 4)])
    labels = tuple(_label(k1=a, k2=b, k3=c, k4=d) for a, b, c, d in batch)
    return LinearSystem(name, two_mass(vehicle, gains=gains, road_relative=road_relative, name=name),
                        two_mass(vehicle, gains=batch, road_relative=road_relative, name=name), labels,
                        static_wheel_load(vehicle), "weights of the optimal law", vehicle.wheel_mass)


def slowactive_system(name: str, vehicle: QuarterCar, ks: float, cs: float, gains: npt.ArrayLike,
                      candidate_gains: npt.ArrayLike, fc: float, filter_damping: float) -> LinearSystem:
    """A slow-active system (actuator of bandwidth fc in series with Ks); candidates: laws of other weights.

    Parameters
    ----------
    name : str
    vehicle : QuarterCar
    ks, cs : float
        The spring in series with the actuator (N/m) and the damper (N s/m).
    gains : array_like, shape (4,)
        The printed law's (Ks1, Ks2, Ks3, Ks4): dimensionless, dimensionless, s, s (eq 7.3).
    candidate_gains : array_like, shape (n, 4) or (4 n,)
        The other candidate laws' gains, same units.
    fc : float
        The actuator's filter cut-off frequency (its bandwidth), Hz.
    filter_damping : float
        Damping ratio zeta of the actuator's second-order filter.

    Returns
    -------
    LinearSystem
        The printed law is also the first candidate.
    """
    gains = np.asarray(gains, dtype=float)
    batch = np.vstack([gains, np.asarray(candidate_gains, dtype=float).reshape(-1, 4)])
    labels = tuple(_label(k1=a, k2=b, k3=c, k4=d) for a, b, c, d in batch)
    return LinearSystem(name, slow_active(vehicle, ks, cs, gains, fc, filter_damping, name=name),
                        slow_active(vehicle, ks, cs, batch, fc, filter_damping, name=name), labels,
                        static_wheel_load(vehicle), "weights of the optimal law (Ks, Cs and bandwidth fixed)",
                        vehicle.wheel_mass)


def switched_system(name: str, vehicle: QuarterCar, ks: float, cs: float, stiffnesses: npt.ArrayLike,
                    gammas: npt.ArrayLike) -> LinearSystem:
    """The appendix's switched-stiffness car: fixed at (ks, cs); candidates: each switchable spring at any damping.

    Parameters
    ----------
    name : str
    vehicle : QuarterCar
    ks, cs : float
        The fixed design, N/m and N s/m.
    stiffnesses : array_like
        The springs it switches among, N/m.
    gammas : array_like
        Candidate damping ratios gamma = Cs / (2 sqrt(Ks mb)) at each spring.

    Returns
    -------
    LinearSystem
        The fixed design is also the first candidate.
    """
    k, g = (a.ravel() for a in np.meshgrid(np.asarray(stiffnesses, dtype=float), np.asarray(gammas, float),
                                           indexing="ij"))
    k = np.concatenate([[ks], k])
    c = np.concatenate([[cs], damping_coefficient(g, k[1:], vehicle.body_mass)])
    labels = tuple(_label(ks=a, cs=b) for a, b in zip(k, c))
    return LinearSystem(name, two_mass(vehicle, ks, cs, name=name), two_mass(vehicle, k, c, name=name), labels,
                        static_wheel_load(vehicle), "stiffness switched among " + ", ".join(f"{x:g}" for x in stiffnesses)
                        + " N/m, damping adjusted", vehicle.wheel_mass)


@dataclass(frozen=True)
class EnvelopeSources:
    """The other chapters' results the envelope's systems are built from (read by the caller).

    Attributes
    ----------
    tables : dict
        Thesis table name (``"table_4_1"`` ...) -> DataFrame of the published rows.
    sweeps : dict
        ``"sweep_full"``, ``"sweep_limited"``, ``"semiactive_sweep"``, ``"slowactive_sweep"`` -> DataFrame
        (those the configured types need).
    absorber : DataFrame or None
        The passive chapter's absorber comparison (``tables/absorber_gain.csv``).
    appendix : dict or None
        ``car`` (QuarterCar), ``ks``, ``cs`` (the standard car) and ``switch_stiffnesses`` (N/m).
    """

    tables: dict
    sweeps: dict
    absorber: object = None
    appendix: dict = None


def _published_row(sources, spec):
    table = sources.tables[spec["table"]]
    group, no = spec["row"]
    row = table[(table["group"] == group) & (table["no"] == no)]
    if row.empty:
        raise ConfigError(f"envelope.systems[{spec['name']}]", f"{spec['table']} has no row ({group}){no}")
    return row.iloc[0]


def _sweep(sources, name, family=None):
    sweep = sources.sweeps[name]
    if "ok" in sweep:
        sweep = sweep[sweep["ok"].astype(bool)]
    if family is not None:
        sweep = sweep[sweep["family"] == family]
    return sweep


def _slowactive_candidates(sources, ks, cs):
    sweep = _sweep(sources, "slowactive_sweep")
    same = sweep[np.isclose(sweep["ks"], ks) & np.isclose(sweep["cs"], cs) & sweep["converged"].astype(bool)]
    return same[GAIN_COLUMNS].to_numpy(float)


def build_systems(specs: Sequence[dict], vehicle: QuarterCar, sources: EnvelopeSources, candidates: dict,
                  slowactive: dict, absorber_mass_ratio: float, best: Sequence[dict] = ()) -> tuple:
    """Every system of the envelope, from the configured specs and the best designs: the one place a type is added.

    Parameters
    ----------
    specs : sequence of dict
        ``envelope.systems`` of the config: ``name``, ``type`` (passive, absorber, active_full,
        active_limited, slowactive, semiactive, standard, switched) and, per type, ``table``,
        ``row``, ``mass_ratio``, ``adapt``.
    vehicle : QuarterCar
        The chapters 4-7 car.
    sources : EnvelopeSources
    candidates : dict
        ``gamma`` and ``fn_hz``: the candidate grids of the passive tunings (arrays), and
        ``static_deflection_max_m``: the largest static deflection g / (2 pi fn)^2 of a retuned spring.
    slowactive : dict
        ``design_cutoff_hz`` and ``filter_damping`` of the slow-active chapter.
    absorber_mass_ratio : float
        Wheel-to-body mass ratio of the absorber comparison's car.
    best : sequence of dict, optional
        Entries of :func:`best_rows` (the best designs joining as systems).

    Returns
    -------
    linear : list of LinearSystem
    semi : list of SemiActiveSystem
    """
    gammas = candidates["gamma"]
    # a retuned spring may not sag more than the static-deflection bound: fn >= sqrt(g / d_max) / (2 pi)
    fns = candidates["fn_hz"][candidates["fn_hz"] >= np.sqrt(GRAVITY / candidates["static_deflection_max_m"])
                              / (2.0 * np.pi) * (1 - 1e-12)]
    linear, semi = [], []
    for spec in specs:
        name, kind = spec["name"], spec["type"]
        if kind == "passive":
            row = _published_row(sources, spec)
            car = QuarterCar(vehicle.body_mass, spec.get("mass_ratio", vehicle.mass_ratio) * vehicle.body_mass,
                             vehicle.tyre_stiffness, vehicle.tyre_damping, name=name)
            ks = spring_stiffness(row["fn_hz"], car.body_mass)
            cs = damping_coefficient(row["gamma"], ks, car.body_mass)
            linear.append(passive_system(name, car, ks, cs, gammas,
                                         fns if spec.get("adapt", "damping") == "spring_damping" else None))
        elif kind == "absorber":
            gain = sources.absorber
            row = gain[gain["system"].str.contains("at SWS")].iloc[0]
            car = QuarterCar(vehicle.body_mass, absorber_mass_ratio * vehicle.body_mass, vehicle.tyre_stiffness,
                             vehicle.tyre_damping, name=name)
            linear.append(absorber_system(name, car, row["ks"], row["cs"], row["absorber_ratio"] * car.wheel_mass,
                                          row["ka"], row["ca"], gammas))
        elif kind in ("active_full", "active_limited"):
            row = _published_row(sources, spec)
            sweep = _sweep(sources, "sweep_full" if kind == "active_full" else "sweep_limited")
            linear.append(active_system(name, vehicle, row[GAIN_COLUMNS].to_numpy(float),
                                        sweep[GAIN_COLUMNS].to_numpy(float), road_relative=kind == "active_full"))
        elif kind == "slowactive":
            row = _published_row(sources, spec)
            linear.append(slowactive_system(name, vehicle, row["ks"], row["cs"], row[GAIN_COLUMNS].to_numpy(float),
                                            _slowactive_candidates(sources, row["ks"], row["cs"]),
                                            slowactive["design_cutoff_hz"], slowactive["filter_damping"]))
        elif kind == "semiactive":
            row = _published_row(sources, spec)
            family = TABLE_FAMILIES[spec["table"]]
            semi.append(semiactive_system(name, vehicle, row[GAIN_COLUMNS].to_numpy(float), family,
                                          _sweep(sources, "semiactive_sweep", family)[GAIN_COLUMNS].to_numpy(float)))
        elif kind == "standard":
            app = sources.appendix
            linear.append(passive_system(name, app["car"], app["ks"], app["cs"], gammas))
        elif kind == "switched":
            app = sources.appendix
            linear.append(switched_system(name, app["car"], app["ks"], app["cs"], app["switch_stiffnesses"], gammas))
        else:
            raise ConfigError(f"envelope.systems[{name}].type", f"unknown system type {kind!r}")
    for entry in best:
        kind = entry["kind"]
        if kind in ("active_full", "active_limited"):
            sweep = _sweep(sources, "sweep_full" if kind == "active_full" else "sweep_limited")
            linear.append(active_system(entry["name"], vehicle, entry["gains"], sweep[GAIN_COLUMNS].to_numpy(float),
                                        road_relative=kind == "active_full"))
        elif kind == "slowactive":
            linear.append(slowactive_system(entry["name"], vehicle, entry["ks"], entry["cs"], entry["gains"],
                                            _slowactive_candidates(sources, entry["ks"], entry["cs"]),
                                            slowactive["design_cutoff_hz"], slowactive["filter_damping"]))
        else:
            semi.append(semiactive_system(entry["name"], vehicle, entry["gains"], entry["family"],
                                          _sweep(sources, "semiactive_sweep", entry["family"])[GAIN_COLUMNS]
                                          .to_numpy(float)))
    return linear, semi


#: The adaptive choice's rules (tier of :func:`choose_adaptive`), as the tables name them.
RULES = {0: "SWS and DTL limits", 1: "SWS limit only", 2: "least SWS (no candidate within the limit)"}

#: The envelope table's columns, in order (the first eleven as the study has always written them).
ENVELOPE_COLUMNS = ["system", "road", "speed_ms", "tuning", "rcp", "aw_wk_ms2", "comfort", "dtl_n", "dtl_ratio",
                    "sws_cm", "p_travel", "p_travel_ci", "strikes_per_km", "p_lift", "p_lift_ci", "contact_ok"]


def linear_probabilities(metrics: dict, static_load: float, travel_limit: float, speed: npt.ArrayLike) -> dict:
    """The exact Gaussian travel and lift-off probabilities and Rice's strike rate of a linear system.

    Parameters
    ----------
    metrics : dict
        ``sws``, ``sws_rate``, ``dtl`` (arrays of one shape).
    static_load : float
        N.
    travel_limit : float
        m.
    speed : array_like
        m/s, broadcasting against the metrics.

    Returns
    -------
    dict
        ``p_travel``, ``p_lift``, ``strikes_per_km``, and intervals ``p_travel_ci``, ``p_lift_ci`` of 0 (exact).
    """
    zero = np.zeros_like(np.asarray(metrics["sws"], dtype=float))
    return {"p_travel": travel_probability(metrics["sws"], travel_limit), "p_travel_ci": zero,
            "p_lift": lift_probability(metrics["dtl"], static_load), "p_lift_ci": zero,
            "strikes_per_km": strike_rate(metrics["sws"], metrics["sws_rate"], travel_limit, speed)}


def envelope_records(system: LinearSystem | SemiActiveSystem, tuning: str, metrics: dict, road_names: Sequence,
                     speeds: Sequence, max_p_lift: float, comfort_reaction: Callable) -> list[dict]:
    """Rows of the envelope table for one system and tuning (every road x speed).

    Parameters
    ----------
    system : LinearSystem or SemiActiveSystem
    tuning : str
        ``"fixed"`` or ``"adaptive"``.
    metrics : dict
        ``rcp``, ``aw``, ``dtl``, ``sws``, ``p_travel``, ``p_travel_ci``, ``strikes_per_km``,
        ``p_lift``, ``p_lift_ci``: arrays (n_roads, n_speeds).
    road_names, speeds : sequence
    max_p_lift : float
        Largest lift-off probability at which the tyre is taken to stay in contact.
    comfort_reaction : callable
        a_w -> ISO 2631-1 words.

    Returns
    -------
    list of dict
        Keys :data:`ENVELOPE_COLUMNS`.
    """
    rows = []
    for r, road in enumerate(road_names):
        for j, u in enumerate(speeds):
            value = lambda k: float(metrics[k][r, j])
            rows.append({"system": system.name, "road": road, "speed_ms": float(u), "tuning": tuning,
                         "rcp": value("rcp"), "aw_wk_ms2": value("aw"), "comfort": comfort_reaction(value("aw")),
                         "dtl_n": value("dtl"), "dtl_ratio": value("dtl") / system.static_load,
                         "sws_cm": 100 * value("sws"), "p_travel": value("p_travel"),
                         "p_travel_ci": value("p_travel_ci"), "strikes_per_km": value("strikes_per_km"),
                         "p_lift": value("p_lift"), "p_lift_ci": value("p_lift_ci"),
                         "contact_ok": bool(value("p_lift") <= max_p_lift)})
    return rows


def choice_records(system: LinearSystem | SemiActiveSystem, index: np.ndarray, tier: np.ndarray,
                   road_names: Sequence[str], speeds: Sequence[float]) -> list[dict]:
    """Rows of the adaptive choices table: the candidate chosen in every condition and the rule that decided.

    Parameters
    ----------
    system : LinearSystem or SemiActiveSystem
    index : ndarray of int, shape (n_roads, n_speeds)
        The candidate chosen in each condition (:func:`choose_adaptive`).
    tier : ndarray of int, shape (n_roads, n_speeds)
        The rule that chose it (a key of :data:`RULES`).
    road_names : sequence of str
        The road of each row.
    speeds : sequence of float
        The speed of each column, m/s.

    Returns
    -------
    list of dict
        One row per condition, roads outer, speeds inner.
    """
    return [{"system": system.name, "road": road, "speed_ms": float(u), "adapts": system.adapts,
             "candidate": int(index[r, j]), "setting": system.labels[index[r, j]], "rule": RULES[int(tier[r, j])]}
            for r, road in enumerate(road_names) for j, u in enumerate(speeds)]


def _clean(value):
    """A summary number rounded to 1e-9 (a gain of -6.5e-15 is 0, not "-0.0" in the report)."""
    return float(np.round(value, 9) + 0.0)


def _mean_or_none(values):
    values = np.asarray(values, dtype=float)
    return _clean(np.mean(values)) if values.size else None


def _max_or_none(values):
    values = np.asarray(values, dtype=float)
    return _clean(np.max(values)) if values.size else None


def _best_where(table, key, sws_limit_cm, contact):
    """Least a_w per condition among rows within the working space (and, with ``contact``, keeping tyre contact)."""
    ok = table[(table["sws_cm"] <= sws_limit_cm * (1 + 1e-9)) & (table["contact_ok"] | (not contact))]
    if ok.empty:
        return ok.assign(system=[]).set_index(key)["system"]
    return ok.loc[ok.groupby(key)["aw_wk_ms2"].idxmin()].set_index(key)["system"]


def summarise(frame: pd.DataFrame, systems: Sequence[LinearSystem | SemiActiveSystem], alternative: dict, tiers: dict,
              sws_limit_cm: float, design_condition: tuple[str, float], n_conditions: int) -> tuple:
    """The envelope's verdicts: per system, and who is best where, over the conditions where the tyre keeps contact.

    A condition is valid for a system where both its fixed and its adaptive rows keep the tyre on the road
    (``contact_ok``); every per-system figure is computed over the valid conditions and the invalid ones are
    counted. "Best where" is the least a_w among the systems within the working space and in contact, across
    all systems and among systems of the same wheel mass; ``changed_by_contact`` counts the conditions whose
    winner the contact check changes.

    Parameters
    ----------
    frame : DataFrame
        The envelope table (:data:`ENVELOPE_COLUMNS`).
    systems : sequence of LinearSystem or SemiActiveSystem
    alternative : dict
        System name -> the other rule's adaptive metrics (``rcp``, ``aw``, arrays (n_roads, n_speeds), in the table's order).
    tiers : dict
        System name -> array of the rule tiers (n_roads, n_speeds).
    sws_limit_cm : float
    design_condition : (str, float)
        Road name and speed of the published designs' condition.
    n_conditions : int

    Returns
    -------
    per_system : list of dict
    best : dict
    """
    key = ["road", "speed_ms"]
    fx = frame[frame["tuning"] == "fixed"].set_index(["system"] + key)
    ad = frame[frame["tuning"] == "adaptive"].set_index(["system"] + key)
    limit = sws_limit_cm * (1 + 1e-9)
    per_system = []
    for s in systems:
        f_, a_ = fx.loc[s.name], ad.loc[s.name]
        valid = (f_["contact_ok"] & a_["contact_ok"]).to_numpy(bool)
        over = (f_["sws_cm"] > limit).to_numpy() & valid
        within = ~over & valid
        gain = 100 * (1 - a_["rcp"] / f_["rcp"]).to_numpy()
        gain_aw = 100 * (1 - a_["aw_wk_ms2"] / f_["aw_wk_ms2"]).to_numpy()
        dtl_change = 100 * (a_["dtl_n"] / f_["dtl_n"] - 1).to_numpy()
        other = 100 * (1 - alternative[s.name]["rcp"].ravel() / f_["rcp"].to_numpy())
        other_aw = 100 * (1 - alternative[s.name]["aw"].ravel() / f_["aw_wk_ms2"].to_numpy())
        design = next((n for n, cell in enumerate(f_.index) if cell == tuple(design_condition)), None)
        counts = dict(zip(*np.unique(tiers[s.name], return_counts=True)))
        per_system.append({
            "system": s.name, "adapts": s.adapts, "wheel_mass_kg": float(s.wheel_mass),
            "design_sws_cm": float(f_["sws_cm"].iloc[design]) if design is not None else None,
            "fixed_over_limit": int(over.sum()), "conditions": n_conditions,
            "invalid_conditions": int((~valid).sum()),
            "fixed_contact_lost": int((~f_["contact_ok"]).sum()), "adaptive_contact_lost": int((~a_["contact_ok"]).sum()),
            "fixed_max_p_lift": float(f_["p_lift"].max()),
            "fixed_max_p_travel": _max_or_none(f_["p_travel"][valid]),
            "adaptive_max_p_travel": _max_or_none(a_["p_travel"][valid]),
            "adaptive_over_limit": int(((a_["sws_cm"] > limit).to_numpy() & valid).sum()),
            "adaptive_max_sws_cm": _max_or_none(a_["sws_cm"][valid]),
            "rcp_gain_pct_mean_within": _mean_or_none(gain[within]),
            "rcp_gain_pct_max_within": _max_or_none(gain[within]),
            "aw_gain_pct_mean_within": _mean_or_none(gain_aw[within]),
            "aw_gain_pct_max_within": _max_or_none(gain_aw[within]),
            "dtl_change_pct_mean_within": _mean_or_none(dtl_change[within]),
            "dtl_change_pct_max": _max_or_none(dtl_change[valid]),
            "rcp_change_pct_mean_over": _mean_or_none(gain[over]),
            "aw_change_pct_mean_over": _mean_or_none(gain_aw[over]),
            "dtl_change_pct_mean_over": _mean_or_none(dtl_change[over]),
            "gain_over_5pct": int((gain[within] > 5.0).sum()),
            "fixed_p_travel_mean_over": _mean_or_none(f_["p_travel"][over]),
            "adaptive_p_travel_mean_over": _mean_or_none(a_["p_travel"][over]),
            "other_rule_rcp_gain_pct_mean_within": _mean_or_none(other[within]),
            "other_rule_rcp_gain_pct_max_within": _max_or_none(other[within]),
            "other_rule_design_gain_pct": float(other[design]) if design is not None else None,
            "other_rule_aw_gain_pct_mean_within": _mean_or_none(other_aw[within]),
            "other_rule_aw_gain_pct_max_within": _max_or_none(other_aw[within]),
            "other_rule_aw_design_gain_pct": float(other_aw[design]) if design is not None else None,
            "design_gain_pct": float(gain[design]) if design is not None else None,
            "rules": {RULES[int(k)]: int(v) for k, v in counts.items()},
        })
    wheel = {s.name: float(s.wheel_mass) for s in systems}
    best = {}
    for tuning, table in (("fixed", fx), ("adaptive", ad)):
        t = table.reset_index()
        winners = _best_where(t, key, sws_limit_cm, contact=True)
        unchecked = _best_where(t, key, sws_limit_cm, contact=False)
        both = winners.index.intersection(unchecked.index)
        changed = int((winners.loc[both] != unchecked.loc[both]).sum()) + int(len(winners.index.symmetric_difference(
            unchecked.index)))
        by_mass = {}
        for mass in sorted(set(wheel.values())):
            part = _best_where(t[t["system"].map(wheel) == mass], key, sws_limit_cm, contact=True)
            by_mass[f"{mass:g}"] = {"counts": part.value_counts().to_dict(),
                                    "conditions_without": int(n_conditions - len(part))}
        best[tuning] = {"counts": winners.value_counts().to_dict(),
                        "cells": [{"road": r, "speed_ms": float(u), "system": sy} for (r, u), sy in winners.items()],
                        "conditions_without": int(n_conditions - len(winners)),
                        "changed_by_contact": changed, "by_wheel_mass": by_mass}
    return per_system, best


def thesis_contact(tables: dict, static_loads: dict, max_p_lift: float) -> list[dict]:
    """The published rows (Tables 4.1-7.1) whose printed DTL means the tyre leaves the road.

    Parameters
    ----------
    tables : dict
        Table name -> DataFrame with ``group``, ``no``, ``dtl_n``.
    static_loads : dict
        Table name -> static wheel load of its car, N.
    max_p_lift : float
        The contact limit on P(lift-off) (Gaussian, as the tables' linear or near-linear systems).

    Returns
    -------
    list of dict
        ``table``, ``row`` ("(b)3"), ``dtl_n``, ``dtl_ratio``, ``p_lift`` of each row beyond the limit.
    """
    out = []
    for name, table in tables.items():
        if "dtl_n" not in table or name not in static_loads:
            continue
        p = lift_probability(table["dtl_n"].to_numpy(float), static_loads[name])
        for (_, row), value in zip(table.iterrows(), p):
            if value > max_p_lift:
                out.append({"table": name, "row": f"({row['group']}){int(row['no'])}", "dtl_n": float(row["dtl_n"]),
                            "dtl_ratio": float(row["dtl_n"]) / static_loads[name], "p_lift": float(value)})
    return out


def band_convergence(frame: pd.DataFrame, thesis_band_values: dict, condition: tuple[str, float], thesis_band: Band,
                     band: Band) -> pd.DataFrame:
    """Each system's fixed design at one condition on the thesis's band against the envelope's band.

    Parameters
    ----------
    frame : DataFrame
        The envelope table (computed on ``band``).
    thesis_band_values : dict
        System name -> ``aw`` (m/s^2), ``dtl`` (N), ``sws`` (m) of its fixed design on the thesis's band.
    condition : (str, float)
        Road name and speed.
    thesis_band, band : Band

    Returns
    -------
    DataFrame
        ``system``, the two bands' limits, and per measure (a_w, DTL, SWS) its value on each band and the change, %.
    """
    road, speed = condition
    fixed = frame[(frame["tuning"] == "fixed") & (frame["road"] == road) & (frame["speed_ms"] == speed)]
    rows = []
    for _, row in fixed.iterrows():
        ref = thesis_band_values[row["system"]]
        wide = {"aw": row["aw_wk_ms2"], "dtl": row["dtl_n"], "sws": row["sws_cm"] / 100.0}
        entry = {"system": row["system"], "thesis_band_hz": f"{thesis_band.f_min:g}-{thesis_band.f_max:g}",
                 "envelope_band_hz": f"{band.f_min:g}-{band.f_max:g}"}
        for key, unit in (("aw", 1.0), ("dtl", 1.0), ("sws", 100.0)):
            name = {"aw": "aw_wk_ms2", "dtl": "dtl_n", "sws": "sws_cm"}[key]
            entry[f"{name}_thesis_band"] = float(ref[key]) * unit
            entry[f"{name}_envelope_band"] = float(wide[key]) * unit
            entry[f"{key}_change_pct"] = _clean(100.0 * (wide[key] / ref[key] - 1.0))
        rows.append(entry)
    return pd.DataFrame(rows)


def registry_systems(tables, vehicle, row, grids, speeds, preview_distance_m, design_speed):
    """The designs of the registered system types with an adjustable version, as envelope systems.

    Every type of :data:`qsusp.systems.SYSTEM_TYPES` that declares :attr:`~qsusp.systems.SystemType.adjustable`
    and whose result table is given joins with its design of ``row`` (targets met), built by the registry
    (:func:`qsusp.systems.fixed_designs`, :func:`qsusp.systems.build_model`): so a type registered beyond the
    thesis (the inerter struts, the preview law) is in the envelope without a branch here. A type with a
    preview parameter (:attr:`~qsusp.systems.SystemType.preview`) is a road sensor ``preview_distance_m`` ahead
    of the wheel: its fixed design is the row designed with the preview d / U at the design speed (or the nearest
    preview the table was designed for, which its ``adapts`` text then names), and at each
    speed U of the envelope its law (fixed and candidates) has the preview d / U (the feed-forward kernel over
    the interval the sensor sees at that speed; the weights are what stays fixed).

    Parameters
    ----------
    tables : dict
        Result table name (:attr:`~qsusp.systems.SystemType.table`, e.g. ``"inerter_best"``) -> DataFrame.
    vehicle : QuarterCar
        The car the tables were designed on.
    row : (str, int)
        ``(group, no)`` of the design that joins.
    grids : dict
        Candidate grids handed to each type's ``adjustable``: ``gamma`` (damping ratios), ``q1``, ``q2``
        (weights of the full-state sweep).
    speeds : sequence of float
        The envelope's speeds, m/s.
    preview_distance_m : float
        Distance of the road sensor ahead of the wheel, m.
    design_speed : float
        The speed the tables' designs were made for (the configured road's), m/s.

    Returns
    -------
    list of LinearSystem
    """
    from .systems import SYSTEM_TYPES, build_model, fixed_designs

    speeds = tuple(float(u) for u in speeds)
    out = []
    for t in SYSTEM_TYPES.values():
        if t.adjustable is None or t.table not in tables:
            continue
        designs = fixed_designs(t.name, tables[t.table], rows=[row])
        note = ""
        if t.preview and designs:
            # the weights of the design made for the sensor's preview at the design speed (the nearest designed
            # preview where the table has none at exactly d / U: a variant's other road speed)
            tau = preview_distance_m / design_speed
            designed = min((d[t.preview] for _, d in designs), key=lambda v: abs(v - tau))
            designs = [(f"{label}, sensor {preview_distance_m:g} m ahead", d) for label, d in designs
                       if d[t.preview] == designed]
            if not np.isclose(designed, tau, rtol=1e-9, atol=0.0):
                note = f"; weights of the {designed:g} s design, the nearest to d / U = {tau:.3g} s at {design_speed:g} m/s"
        for label, design in designs:
            candidates, adapts = t.adjustable(vehicle, design, grids)
            adapts += note
            n = int(np.broadcast(*candidates.values()).size)
            shown = [p for p in t.parameter_names if p != t.preview]
            labels = tuple(_label(**{p: float(np.broadcast_to(candidates[p], (n,))[i]) for p in shown})
                           for i in range(n))
            if t.preview:
                at_speed = preview_distance_m / np.asarray(speeds)
                fixed = build_model(t.name, vehicle, **(design | {t.preview: at_speed}))
                candidates = {p: np.broadcast_to(v, (n,))[:, None] for p, v in candidates.items()}
                model = build_model(t.name, vehicle, **(candidates | {t.preview: at_speed[None, :]}))
            else:
                fixed = build_model(t.name, vehicle, **design)
                model = build_model(t.name, vehicle, **candidates)
            out.append(LinearSystem(label, fixed, model, labels, static_wheel_load(vehicle), adapts,
                                    vehicle.wheel_mass, speeds if t.preview else ()))
    return out


def read_sources(inputs, appendix, read_table, read_best):
    """The other chapters' result files of the envelope's systems, read.

    Parameters
    ----------
    inputs : dict
        Input name -> path: ``table_<t>`` (published tables), the sweeps (``sweep_full``, ``sweep_limited``,
        ``semiactive_sweep``, ``slowactive_sweep``), ``absorber``, ``appendix`` (the adjustable summary),
        ``best_<t>`` (best-design tables) and ``registry_<table>`` (result tables of registered types).
    appendix : dict
        Config section ``adjustable`` (``vehicle``, ``switch_stiffnesses``).
    read_table, read_best : callable
        Readers of a published table and of a best-design table (``qsusp.io``).

    Returns
    -------
    sources : EnvelopeSources
    best_tables : dict
        Best table id -> DataFrame.
    registry_tables : dict
        Registered type's table name -> DataFrame.
    """
    import json

    from .identification import VEHICLE_PARAMETERS, quarter_car

    appendix_source = None
    if "appendix" in inputs:
        with open(inputs["appendix"]) as handle:
            summary = json.load(handle)
        appendix_source = {"car": quarter_car([appendix["vehicle"][n] for n in VEHICLE_PARAMETERS], name="appendix car"),
                           "ks": summary["standard_ks"], "cs": summary["standard_cs"],
                           "switch_stiffnesses": appendix["switch_stiffnesses"]}
    sources = EnvelopeSources(
        tables={k: read_table(v) for k, v in inputs.items() if k.startswith("table_")},
        sweeps={k: pd.read_csv(inputs[k]) for k in ("sweep_full", "sweep_limited", "semiactive_sweep",
                                                     "slowactive_sweep") if k in inputs},
        absorber=pd.read_csv(inputs["absorber"]) if "absorber" in inputs else None, appendix=appendix_source)
    best_tables = {k[len("best_"):]: read_best(v) for k, v in inputs.items() if k.startswith("best_")}
    registry_tables = {k[len("registry_"):]: pd.read_csv(v) for k, v in inputs.items() if k.startswith("registry_")}
    return sources, best_tables, registry_tables


def envelope_study(settings, vehicle, thesis_road, thesis_band, sources, best_tables, registry_tables, profiles,
                   simulation, slowactive, passive, switch_stiffnesses, log):
    """The whole envelope study: every system over the roads and speeds, fixed and adaptive, and its verdicts.

    Parameters
    ----------
    settings : dict
        Config section ``envelope``.
    vehicle : QuarterCar
        The chapters' car.
    thesis_road : Road
        The configured road (its speed is the designs' speed).
    thesis_band : Band
        The chapters' band (the band-convergence table's reference).
    sources, best_tables, registry_tables
        As :func:`read_sources` returns them.
    profiles : dict
        ``n_profiles``, ``duration``, ``sample_rate``, ``seed`` of section ``road_profiles``.
    simulation : dict
        ``lag``, ``time_constant``, ``substeps``, ``transient`` of section ``semiactive``.
    slowactive : dict
        ``design_cutoff_hz``, ``filter_damping``.
    passive : dict
        ``absorber_comparison`` (its ``mass_ratio``) and ``mass_ratios`` (of Tables 4.1, 4.2).
    switch_stiffnesses : sequence of float
        The appendix's switchable springs, N/m (for the summary).
    log : logging.Logger

    Returns
    -------
    dict
        DataFrames ``envelope``, ``choices``, ``systems``, ``gains``, ``bands`` and the dict ``summary``.
    """
    import time

    from .linear import Band
    from .road import gd_n0, iso_class_of
    from .weighting import comfort_reaction

    cfg = settings
    band = Band(**cfg["band"])  # the envelope's: wide enough for a_w (Wk's own band limits) and a converged DTL and SWS
    roads, road_names = envelope_roads(cfg["classes"], cfg["speeds"], thesis_road if cfg["thesis_road"] else None,
                                       cfg["waviness"])
    speeds = np.asarray(cfg["speeds"], dtype=float)
    repeated = repeated_conditions(roads, road_names, speeds)
    if repeated:
        (r, u), (q, w) = repeated[0]
        raise ConfigError("envelope.speeds", f"{len(repeated)} conditions repeat another's temporal spectrum (road {r} "
                          f"at {u:g} m/s is road {q} at {w:g} m/s); choose speeds or classes so that none repeats")
    sws_limit, travel_limit = cfg["sws_limit_cm"] / 100.0, cfg["travel_limit_cm"] / 100.0
    grid = lambda r: np.geomspace(r["min"], r["max"], r["points"])
    gammas = grid(cfg["candidates"]["gamma"])
    linear, semi = build_systems(cfg["systems"], vehicle, sources,
                                 {"gamma": gammas, "fn_hz": grid(cfg["candidates"]["fn_hz"]),
                                  "static_deflection_max_m": cfg["candidates"]["static_deflection_max_m"]},
                                 slowactive, passive["absorber_comparison"]["mass_ratio"], best_rows(best_tables))
    registered = []
    if registry_tables:  # the registered types beyond the thesis (inerter struts, preview), built by the registry
        weights = _sweep(sources, "sweep_full")
        registered = registry_systems(registry_tables, vehicle, tuple(cfg["registry_row"]),
                                   {"gamma": gammas, "q1": weights["q1"].to_numpy(float),
                                    "q2": weights["q2"].to_numpy(float)},
                                   speeds, cfg["preview_distance_m"], thesis_road.speed)
        linear += registered

    # Fixed linear designs: one vectorised evaluation of every design x road x speed (timed: best of three), on
    # log-spaced lines over the envelope's band.
    lines = linear_frequencies(band, cfg["linear_points"])
    fixed = linear_fixed(linear, roads, lines)
    times = []
    for _ in range(3):
        start = time.perf_counter()
        linear_fixed(linear, roads, lines)
        times.append(time.perf_counter() - start)
    log.info("linear fixed envelope: %d designs x %d conditions in %.3f s", len(linear), roads.roughness.size,
             min(times))
    # Scaling: Gd(n0) x 4 must double every linear r.m.s. value.
    scaled = linear_fixed(linear, Road(4.0 * roads.roughness, roads.exponent, roads.speed), lines)
    linear_ratios = np.concatenate([(getattr(scaled, k) / getattr(fixed, k)).ravel() for k in ("rcp", "dtl", "sws",
                                                                                               "aw")])

    speed_grid = np.broadcast_to(roads.speed, roads.batch_shape)
    records, choices, tiers, alternative = [], [], {}, {}
    row = lambda system, tuning, metrics: envelope_records(system, tuning, metrics, road_names, speeds,
                                                           cfg["contact_max_p_lift"], comfort_reaction)
    start = time.perf_counter()
    for i, system in enumerate(linear):
        metrics = {k: getattr(fixed, k)[i] for k in ("rcp", "dtl", "sws", "aw", "sws_rate")}
        records += row(system, "fixed", metrics | linear_probabilities(metrics, system.static_load, travel_limit,
                                                                       speed_grid))
        candidates = candidate_metrics(system, roads, lines)
        chosen, index, tier = adaptive_choice(candidates, sws_limit, cfg["hold_dtl"], cfg["adapt_comfort"])
        alternative[system.name] = adaptive_choice(candidates, sws_limit, not cfg["hold_dtl"], cfg["adapt_comfort"])[0]
        records += row(system, "adaptive", chosen | linear_probabilities(chosen, system.static_load, travel_limit,
                                                                         speed_grid))
        choices += choice_records(system, index, tier, road_names, speeds)
        tiers[system.name] = tier
    adaptive_time = time.perf_counter() - start
    log.info("linear fixed and adaptive rows: %.2f s", adaptive_time)

    semi_ratios, semi_time, lanes = [], 0.0, {}
    if semi:
        # the eq 3.3 profiles on the envelope band: an analysed window of 1 / df, so its lines are the band's
        envelope_profiles = dict(profiles, duration=simulation["transient"] + 1.0 / band.df)
        if envelope_profiles["sample_rate"] <= 2.0 * band.f_max:
            raise ConfigError("envelope.band.f_max", f"{band.f_max} Hz needs road profiles sampled above twice that "
                              f"(road_profiles.sample_rate is {envelope_profiles['sample_rate']})")
        start = time.perf_counter()
        results, lanes = semiactive_envelope(semi, roads, band, envelope_profiles, cfg["statistics"], simulation,
                                             sws_limit, travel_limit, cfg["hold_dtl"], cfg["adapt_comfort"])
        semi_time = time.perf_counter() - start
        log.info("semi-active: %d systems, %d laws, %d spectrum shapes in %.2f s (%s)", len(semi),
                 sum(s.candidates.spring.size for s in semi), lanes["spectrum_shapes"], semi_time, lanes)
        for system, res in zip(semi, results):
            records += row(system, "fixed", res["fixed"]) + row(system, "adaptive", res["adaptive"])
            choices += choice_records(system, res["index"], res["tier"], road_names, speeds)
            tiers[system.name] = res["tier"]
            alternative[system.name] = adaptive_choice(res["candidates"], sws_limit, not cfg["hold_dtl"],
                                                       cfg["adapt_comfort"])[0]
        # The homogeneity the study relies on, checked: the same seeded profiles of the thesis's road, times 2.
        fs = profiles["sample_rate"]
        base = road_profiles(thesis_road, thesis_band, np.arange(int(round(profiles["duration"] * fs))) / fs,
                             profiles["n_profiles"], profiles["seed"])
        laws = concat_laws([s.fixed for s in semi])
        one = simulate(vehicle, laws, base, fs, band=thesis_band, aw_weighting=wk, **simulation)
        two = simulate(vehicle, laws, 2.0 * base, fs, band=thesis_band, aw_weighting=wk, **simulation)
        semi_ratios = np.concatenate([(getattr(two.metrics, k) / getattr(one.metrics, k)).ravel()
                                      for k in ("rcp", "dtl", "sws", "aw")])

    frame = pd.DataFrame(records, columns=ENVELOPE_COLUMNS)
    # Band convergence: every fixed design at the thesis's road and speed on the thesis's band against the envelope's.
    on_thesis_band = linear_fixed(linear, thesis_road, thesis_band)
    thesis_band_values = {s.name: {"aw": on_thesis_band.aw[i], "dtl": on_thesis_band.dtl[i],
                                   "sws": on_thesis_band.sws[i]} for i, s in enumerate(linear)}
    if semi:
        thesis_band_values |= {s.name: {"aw": one.metrics.aw[i], "dtl": one.metrics.dtl[i], "sws": one.metrics.sws[i]}
                               for i, s in enumerate(semi)}
    bands = band_convergence(frame, thesis_band_values, ("thesis", thesis_road.speed), thesis_band, band)
    systems = linear + semi
    system_table = pd.DataFrame([{"system": s.name, "kind": "semi-active" if s in semi else "linear",
                                  "adapts": s.adapts, "candidates": len(s.labels), "fixed_setting": s.labels[0],
                                  "static_load_n": s.static_load, "wheel_mass_kg": s.wheel_mass} for s in systems])

    n_conditions = len(road_names) * speeds.size
    per_system, best = summarise(frame, systems, alternative, tiers, cfg["sws_limit_cm"],
                                 ("thesis", thesis_road.speed), n_conditions)
    short = dict(zip(RULES.values(), ("rule_both_limits", "rule_sws_only", "rule_least_sws")))
    gains = pd.DataFrame([{k: v for k, v in p.items() if k != "rules"}
                          | {short[n]: p["rules"].get(n, 0) for n in RULES.values()} for p in per_system])
    # The thesis's own rows against the same contact limit (Tables 4.1, 4.2 on their mass ratios, 5.1-7.1 on the car).
    ratios = dict(zip(("table_4_1", "table_4_2"), passive["mass_ratios"]))
    static_loads = {name: static_wheel_load(vehicle.with_mass_ratio(ratios[name]))
                    if name in ratios else static_wheel_load(vehicle) for name in sources.tables}
    thesis_lost = thesis_contact(sources.tables, static_loads, cfg["contact_max_p_lift"])
    gd = gd_n0(thesis_road)
    within_all = [p["rcp_gain_pct_mean_within"] for p in per_system if p["rcp_gain_pct_mean_within"] is not None]
    semi_rows = frame[frame["system"].isin([s.name for s in semi])]
    summary = {
        "thesis_gd_n0_m3": gd, "thesis_class": iso_class_of(gd),
        "n_linear": len(linear), "n_semiactive": len(semi), "n_conditions": n_conditions,
        "linear_fixed_seconds": min(times), "linear_fixed_designs": len(linear),
        "linear_adaptive_seconds": adaptive_time, "semiactive_seconds": semi_time, "semiactive_lanes": lanes,
        "linear_scaling_min": float(np.min(linear_ratios)), "linear_scaling_max": float(np.max(linear_ratios)),
        "semiactive_scaling_min": float(np.min(semi_ratios)) if len(semi_ratios) else None,
        "semiactive_scaling_max": float(np.max(semi_ratios)) if len(semi_ratios) else None,
        "sws_limit_cm": cfg["sws_limit_cm"], "hold_dtl": cfg["hold_dtl"], "adapt_comfort": cfg["adapt_comfort"],
        "candidates": cfg["candidates"],
        "switch_stiffnesses": switch_stiffnesses,
        "travel_limit_cm": cfg["travel_limit_cm"],
        "contact_max_p_lift": cfg["contact_max_p_lift"], "statistics": cfg["statistics"],
        "rows": len(frame), "rows_contact_lost": int((~frame["contact_ok"]).sum()),
        "semiactive_max_p_travel_ci": float(semi_rows["p_travel_ci"].max()) if len(semi_rows) else None,
        "semiactive_max_p_lift_ci": float(semi_rows["p_lift_ci"].max()) if len(semi_rows) else None,
        "thesis_rows_contact_lost": thesis_lost, "band": cfg["band"], "thesis_band": thesis_band_dict(thesis_band),
        "band_aw_change_pct_max": float(bands["aw_change_pct"].abs().max()),
        "band_dtl_change_pct_max": float(bands["dtl_change_pct"].abs().max()),
        "band_sws_change_pct_max": float(bands["sws_change_pct"].abs().max()), "systems": per_system, "best": best,
        "mean_gain_within_pct": float(np.mean(within_all)) if within_all else None,
        "registry_systems": [{"system": s.name, "adapts": s.adapts, "per_speed": bool(s.speeds)} for s in registered],
        "registry_row": list(cfg["registry_row"]), "preview_distance_m": cfg["preview_distance_m"],
    }
    log.info("envelope written: %d rows, %d without tyre contact", len(frame), int((~frame["contact_ok"]).sum()))
    return {"envelope": frame, "choices": pd.DataFrame(choices), "systems": system_table, "gains": gains,
            "bands": bands, "summary": summary}


def thesis_band_dict(band):
    """A Band as the config writes it (``f_min``, ``f_max``, ``df``)."""
    return {"f_min": band.f_min, "f_max": band.f_max, "df": band.df}
