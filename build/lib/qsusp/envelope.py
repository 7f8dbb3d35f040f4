"""The operating envelope: every system over ISO 8608 road classes and speeds, fixed against adaptive.

A system is a fixed design (its published 20 m/s, thesis-road tuning) and a batch of
candidate tunings of the same structure (passive: damping, or spring and damping;
active and slow-active: laws of other weights; semi-active: laws of its parent family;
the switched-stiffness car: its switchable springs with any damping). The adaptive
system, in each condition (road, speed), takes the candidate of least RCP among those
whose r.m.s. working space is within the limit and whose DTL is no larger than the fixed
design's in that condition (the best comfort the working space allows without spending
road holding); failing that, within the working space alone; failing that, the candidate
of least working space (:func:`choose_adaptive`).
Linear systems go through :func:`qsusp.linear.evaluate` (every design x road x speed in
one call, the road batch broadcast against the design batch); semi-active ones through
:func:`qsusp.semiactive.simulate`, one batch per road whose ensembles are the seeded
profiles at every speed.
"""

from dataclasses import dataclass

import numpy as np
from scipy import special

from .linear import LinearModel, evaluate, stack_models
from .models import three_mass, two_mass
from .slowactive import slow_active
from .vehicle import damping_coefficient, spring_stiffness
from .road import ISO_WAVINESS, Road, iso_road, road_profiles
from .semiactive import SemiActiveLaw, semiactive_law, simulate, simulate_history
from .weighting import wk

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
]

#: Standard gravity, m/s^2 (static wheel load of the DTL ratio).
GRAVITY = 9.80665

#: The best-design tables of the other chapters: table id -> (system kind, law family or None).
BEST_KINDS = {
    "5_1": ("active_full", None),
    "5_2": ("active_limited", None),
    "6_1": ("semiactive", "full_state"),
    "6_2": ("semiactive", "limited_state"),
    "6_3": ("semiactive", "limited_state_damper"),
    "7_1": ("slowactive", None),
}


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
    """

    name: str
    fixed: LinearModel
    candidates: LinearModel
    labels: tuple
    static_load: float
    adapts: str


@dataclass(frozen=True)
class SemiActiveSystem:
    """A semi-active system of the envelope: fixed law and candidate laws (batch (n,))."""

    name: str
    vehicle: object
    fixed: SemiActiveLaw
    candidates: SemiActiveLaw  # the fixed law first
    labels: tuple
    static_load: float
    adapts: str


def envelope_roads(classes, speeds, thesis_road=None, waviness=ISO_WAVINESS):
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


def travel_probability(sws, limit):
    """P(|x1 - x2| > limit) of a zero-mean Gaussian working space of r.m.s. ``sws`` (same units)."""
    return special.erfc(np.asarray(limit) / (np.sqrt(2.0) * np.asarray(sws)))


def choose_adaptive(rcp, sws, sws_limit, dtl=None, dtl_limit=None):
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


def linear_fixed(systems, roads, band):
    """Every linear system's fixed design over the road batch: one call of the evaluator.

    Returns
    -------
    Metrics
        Shape (n_systems,) + roads.batch_shape, with ``aw`` (ISO 2631-1 Wk).
    """
    stacked = stack_models([s.fixed for s in systems], name="envelope fixed designs")
    return evaluate(stacked, roads, band, aw_weighting=wk)


def candidate_metrics(system, roads, band):
    """Every candidate tuning of a linear system over the road batch, in one evaluator call.

    Returns
    -------
    Metrics
        Shape (n_candidates,) + roads.batch_shape, with ``aw``; unstable candidates are NaN.
    """
    return evaluate(system.candidates, roads, band, require_stable=False, aw_weighting=wk)


def adaptive_choice(metrics, sws_limit, hold_dtl=True):
    """The adaptive tuning in every condition from the candidates' metrics (candidate 0: the fixed design).

    Parameters
    ----------
    metrics : Metrics or dict
        ``rcp``, ``dtl``, ``sws``, ``aw`` of shape (n_candidates, ...).
    sws_limit : float
        m.
    hold_dtl : bool, optional
        True: the DTL may not exceed the fixed design's in the same condition (see :func:`choose_adaptive`).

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
    index, tier = choose_adaptive(get("rcp"), get("sws"), sws_limit, dtl if hold_dtl else None,
                                  dtl[0] if hold_dtl else None)
    pick = lambda a: np.take_along_axis(a, index[None], axis=0)[0]
    return {k: pick(get(k)) for k in ("rcp", "dtl", "sws", "aw")}, index, tier


def concat_laws(laws, name="semi-active laws"):
    """One flat batch of semi-active laws from several (their batches flattened, in order)."""
    flat = lambda a, k: np.reshape(a, (-1,) + k)
    return SemiActiveLaw(np.concatenate([flat(law.spring, ()) for law in laws]),
                         np.concatenate([flat(law.damper, ()) for law in laws]),
                         np.concatenate([flat(law.saf, (5,)) for law in laws]), name=name)


def semiactive_envelope(systems, road_rows, band, profile_settings, simulation, sws_limit, travel_limit,
                        hold_dtl=True):
    """Semi-active systems over the envelope: one simulation batch per road (every law x every speed).

    Parameters
    ----------
    systems : sequence of SemiActiveSystem
        All on the same vehicle.
    road_rows : sequence of Road
        Per road, a batch of shape (n_speeds,) (one row of :func:`envelope_roads`).
    band : Band
    profile_settings : dict
        ``n_profiles``, ``duration``, ``sample_rate``, ``seed`` (the seeded eq 3.3 profiles).
    simulation : dict
        ``lag``, ``time_constant``, ``substeps``, ``transient`` of the simulator.
    sws_limit, travel_limit : float
        R.m.s. working-space limit of the adaptive choice and the travel limit, m.
    hold_dtl : bool, optional
        As for :func:`adaptive_choice`.

    Returns
    -------
    list of dict
        Per system: ``fixed`` and ``adaptive`` metrics (``rcp``, ``dtl``, ``sws``, ``aw``,
        ``p_travel``; arrays (n_roads, n_speeds)), ``index`` and ``tier`` of the adaptive choice,
        and ``candidates`` (``rcp``, ``dtl``, ``sws``, ``aw`` of every candidate, (n, n_roads, n_speeds)).
    """
    vehicle = systems[0].vehicle
    sizes = [s.candidates.spring.size for s in systems]
    batch = concat_laws([s.candidates for s in systems])  # each system's first candidate is its fixed law
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    fs = profile_settings["sample_rate"]
    t = np.arange(int(round(profile_settings["duration"] * fs))) / fs
    n_p = profile_settings["n_profiles"]
    first = int(round(simulation["transient"] * fs))
    n_roads, n_speeds = len(road_rows), road_rows[0].batch_shape[0]
    keys = ("rcp", "dtl", "sws", "aw", "p_travel")
    results = [{"fixed": {k: np.empty((n_roads, n_speeds)) for k in keys},
                "adaptive": {k: np.empty((n_roads, n_speeds)) for k in keys},
                "index": np.empty((n_roads, n_speeds), dtype=int), "tier": np.empty((n_roads, n_speeds), dtype=int),
               "candidates": {k: np.empty((n, n_roads, n_speeds)) for k in ("rcp", "dtl", "sws", "aw")}}
               for n in sizes]
    options = dict(lag=simulation["lag"], time_constant=simulation["time_constant"],
                   substeps=simulation["substeps"], transient=simulation["transient"])
    for r, row in enumerate(road_rows):
        roads = [Road(float(row.roughness[j]), float(row.exponent[j]), float(row.speed[j])) for j in range(n_speeds)]
        profiles = np.concatenate([road_profiles(road, band, t, n_p, profile_settings["seed"]) for road in roads])
        res = simulate(vehicle, batch, profiles, fs, band=band, aw_weighting=wk, **options)
        per_speed = {k: np.mean(np.reshape(getattr(res.ensemble, k), (-1, n_speeds, n_p)), axis=-1)
                     for k in ("rcp", "dtl", "sws", "aw")}
        chosen = []
        for i, out in enumerate(results):
            part = {k: v[offsets[i]:offsets[i + 1]] for k, v in per_speed.items()}
            chosen_metrics, index, tier = adaptive_choice(part, sws_limit, hold_dtl)
            out["index"][r], out["tier"][r] = index, tier
            for k in ("rcp", "dtl", "sws", "aw"):
                out["candidates"][k][:, r] = part[k]
                out["fixed"][k][r] = part[k][0]
                out["adaptive"][k][r] = chosen_metrics[k]
            chosen.append(np.concatenate([[offsets[i]], offsets[i] + index]))
        # travel counted from the time histories of the fixed and chosen laws (analysed window, every profile)
        rows = np.concatenate(chosen)
        pick = SemiActiveLaw(batch.spring[rows], batch.damper[rows], batch.saf[rows])
        history = simulate_history(vehicle, pick, profiles, fs, **options)
        exceed = np.mean(np.abs(history.sws[..., first:]) > travel_limit, axis=-1).reshape(rows.size, n_speeds, n_p)
        exceed = exceed.mean(axis=-1)
        k = 0
        for i, out in enumerate(results):
            out["fixed"]["p_travel"][r] = exceed[k]
            out["adaptive"]["p_travel"][r] = exceed[k + 1 + np.arange(n_speeds), np.arange(n_speeds)]
            k += 1 + n_speeds
    return results


def best_rows(tables):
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


def semiactive_system(name, vehicle, gains, family, candidate_gains):
    """A semi-active system from printed gains; candidates: the law itself, then laws of the same family."""
    batch = np.vstack([np.asarray(gains, dtype=float), np.asarray(candidate_gains, dtype=float).reshape(-1, 4)])
    labels = tuple(_label(k1=a, k2=b, k3=c, k4=d) for a, b, c, d in batch)
    return SemiActiveSystem(name, vehicle, semiactive_law(np.asarray(gains, dtype=float), family, name=name),
                            semiactive_law(batch, family), labels, _static_load(vehicle),
                            f"law ({family} parent active laws of other weights)")



def _static_load(vehicle, extra_mass=0.0):
    return (vehicle.body_mass + vehicle.wheel_mass + extra_mass) * GRAVITY


def _label(**values):
    return " ".join(f"{k}={v:.6g}" for k, v in values.items())


def passive_system(name, vehicle, ks, cs, gammas, fn_hz=None):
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
                        _static_load(vehicle), adapts)


def absorber_system(name, vehicle, ks, cs, absorber_mass, ka, ca, gammas):
    """A three-mass (dynamic absorber) system; candidates: suspension damping ratios at its spring and absorber."""
    g = np.asarray(gammas, dtype=float)
    c = np.concatenate([[cs], damping_coefficient(g, ks, vehicle.body_mass)])
    labels = tuple(_label(ks=ks, cs=b) for b in c)
    return LinearSystem(name, three_mass(vehicle, ks, cs, absorber_mass, ka, ca, name=name),
                        three_mass(vehicle, ks, c, absorber_mass, ka, ca, name=name), labels,
                        _static_load(vehicle, absorber_mass), "suspension damping (spring and absorber fixed)")


def active_system(name, vehicle, gains, candidate_gains, road_relative):
    """A full-state (``road_relative``) or limited-state active law; candidates: laws of other weights."""
    gains = np.asarray(gains, dtype=float)
    batch = np.vstack([gains, np.asarray(candidate_gains, dtype=float).reshape(-1, 4)])
    labels = tuple(_label(k1=a, k2=b, k3=c, k4=d) for a, b, c, d in batch)
    return LinearSystem(name, two_mass(vehicle, gains=gains, road_relative=road_relative, name=name),
                        two_mass(vehicle, gains=batch, road_relative=road_relative, name=name), labels,
                        _static_load(vehicle), "weights of the optimal law")


def slowactive_system(name, vehicle, ks, cs, gains, candidate_gains, fc, filter_damping):
    """A slow-active system (actuator of bandwidth fc in series with Ks); candidates: laws of other weights."""
    gains = np.asarray(gains, dtype=float)
    batch = np.vstack([gains, np.asarray(candidate_gains, dtype=float).reshape(-1, 4)])
    labels = tuple(_label(k1=a, k2=b, k3=c, k4=d) for a, b, c, d in batch)
    return LinearSystem(name, slow_active(vehicle, ks, cs, gains, fc, filter_damping, name=name),
                        slow_active(vehicle, ks, cs, batch, fc, filter_damping, name=name), labels,
                        _static_load(vehicle), "weights of the optimal law (Ks, Cs and bandwidth fixed)")


def switched_system(name, vehicle, ks, cs, stiffnesses, gammas):
    """The appendix's switched-stiffness car: fixed at (ks, cs); candidates: each switchable spring at any damping."""
    k, g = (a.ravel() for a in np.meshgrid(np.asarray(stiffnesses, dtype=float), np.asarray(gammas, float),
                                           indexing="ij"))
    k = np.concatenate([[ks], k])
    c = np.concatenate([[cs], damping_coefficient(g, k[1:], vehicle.body_mass)])
    labels = tuple(_label(ks=a, cs=b) for a, b in zip(k, c))
    return LinearSystem(name, two_mass(vehicle, ks, cs, name=name), two_mass(vehicle, k, c, name=name), labels,
                        _static_load(vehicle), "stiffness switched among " + ", ".join(f"{x:g}" for x in stiffnesses)
                        + " N/m, damping adjusted")
