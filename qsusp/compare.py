"""Comparison of suspension types (thesis chapter 8) and the quantitative claims of chapters 8 and 9.

Works on result tables only (pandas DataFrames with the output-contract columns ``group, no,
rcp, dtl_n, sws_cm``...); nothing here recomputes a chapter's systems. Each claim of the thesis
becomes a :class:`Claim`: the statement, the evidence and rule used, a number, and whether
the number supports the statement.

Conventions
-----------
* Groups ``a``, ``b``, ``c`` are the working spaces 1.5, 2.0 and 2.5 cm.
* Two system types are compared "at equal tyre load": the RCP of each is interpolated linearly
  along its group's RCP-DTL curve (rows sorted by DTL) and the relative RCP gap is averaged over
  the DTL values of both types' systems that lie in the overlap of their DTL ranges. This is the
  quantitative reading of how close two curves of Figs 8.1-8.3 lie.
* A system is "dominated" by a type if some system of that type has both a lower (or equal) RCP
  and a lower (or equal) DTL.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd

from .io import GROUP_SWS_CM  # (re-exported: the chapter 8 scripts read it from here)
from .models import two_mass
from .systems import THESIS_TYPES, table_labels

if TYPE_CHECKING:
    from collections.abc import Mapping
    from .vehicle import QuarterCar
    from collections.abc import Iterable
    import numpy.typing as npt

__all__ = [
    "GROUP_SWS_CM",
    "Claim",
    "ClaimCheck",
    "CLAIMS",
    "claims_frame",
    "sws_ratio",
    "improvement",
    "reduction",
    "rcp_gap_at_equal_dtl",
    "dominated_fraction",
    "bandwidth_fraction",
    "SYSTEM_TABLES",
    "on_target",
    "collect_systems",
    "static_stiffness",
    "evaluate_claims",
]


#: The chapters' own-design tables of systems at the three working spaces, with their type labels (from the
#: system-type registry, :mod:`qsusp.systems`).
SYSTEM_TABLES = table_labels(THESIS_TYPES)


def on_target(frame: pd.DataFrame, tolerance: float) -> np.ndarray:
    """Boolean mask of the systems whose r.m.s. working space is within ``tolerance`` of their group's.

    Parameters
    ----------
    frame : DataFrame
        With ``group`` and ``sws_cm``.
    tolerance : float
        Relative tolerance (0.03 = 3 %).

    Returns
    -------
    ndarray of bool
    """
    target = frame["group"].map(GROUP_SWS_CM).to_numpy(dtype=float)
    return np.abs(frame["sws_cm"].to_numpy(dtype=float) / target - 1.0) <= tolerance


def collect_systems(tables: dict, tolerance: float) -> pd.DataFrame:
    """All systems of the chapter tables in one long table, for Figs 8.1-8.3 and the claims.

    Parameters
    ----------
    tables : dict
        Table name (a key of :data:`SYSTEM_TABLES`) -> DataFrame with ``group, no, rcp, dtl_n, sws_cm``.
    tolerance : float
        Relative working-space tolerance of :func:`on_target`.

    Returns
    -------
    DataFrame
        Columns ``table, type, group, no, rcp, dtl_n, sws_cm, sws_target_cm, on_target``.
    """
    frames = []
    for name, frame in tables.items():
        rows = frame[["group", "no", "rcp", "dtl_n", "sws_cm"]].copy()
        rows.insert(0, "type", SYSTEM_TABLES.get(name, name))
        rows.insert(0, "table", name)
        rows["sws_target_cm"] = rows["group"].map(GROUP_SWS_CM)
        rows["on_target"] = on_target(rows, tolerance)
        frames.append(rows)
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(
        columns=["table", "type", "group", "no", "rcp", "dtl_n", "sws_cm", "sws_target_cm", "on_target"])


@dataclass(frozen=True)
class Claim:
    """One quantitative statement of the thesis checked against results.

    Attributes
    ----------
    claim : str
        The statement (paraphrased, with the thesis's numbers).
    chapter : str
        Where it is made ("8", "9", or "8, 9").
    evidence : str
        The result files and rule used, with the numbers behind ``value``.
    value : float
        The deciding number (its meaning is in ``evidence``).
    holds : bool
        Whether the results support the statement under the stated rule.
    id : str
        The registered claim's identifier (see :data:`CLAIMS`).
    """

    claim: str
    chapter: str
    evidence: str
    value: float
    holds: bool
    id: str = ""


def claims_frame(claims: Iterable[Claim]) -> pd.DataFrame:
    """The claims as a table with columns ``id, claim, chapter, evidence, value, holds``.

    Parameters
    ----------
    claims : iterable of Claim
        The checked claims, in the order of the table's rows.

    Returns
    -------
    pandas.DataFrame
        One row per claim (an empty table with those columns when there is none).
    """
    return pd.DataFrame([asdict(c) for c in claims], columns=["id", "claim", "chapter", "evidence", "value", "holds"])


def sws_ratio(sws: npt.ArrayLike, roughness: float, speed: float, exponent: float) -> np.ndarray:
    """Working space over the road's r.m.s. scale, SWS / sqrt(B1 U^(n1-1)) (chapter 8).

    Parameters
    ----------
    sws : array_like
        R.m.s. working space, m.
    roughness, speed, exponent : float
        B1, U (m/s) and n1 of the road spectrum.

    Returns
    -------
    ndarray
    """
    return np.asarray(sws, dtype=float) / np.sqrt(roughness * speed ** (exponent - 1.0))


def improvement(reference: npt.ArrayLike, value: npt.ArrayLike) -> np.ndarray:
    """Relative improvement (reference - value) / value, the convention of Table 4.3.

    Parameters
    ----------
    reference : array_like
        The measure of the system compared against (any unit, the same as ``value``'s).
    value : array_like
        The measure of the improved system.

    Returns
    -------
    ndarray
        The improvement as a fraction of ``value`` (0.25 is 25 %), broadcast over the two.
    """
    value = np.asarray(value, dtype=float)
    return (np.asarray(reference, dtype=float) - value) / value


def reduction(reference: npt.ArrayLike, value: npt.ArrayLike) -> np.ndarray:
    """Relative reduction (reference - value) / reference ("x % of the standard" reads 1 - reduction).

    Parameters
    ----------
    reference : array_like
        The measure of the standard (any unit, the same as ``value``'s).
    value : array_like
        The measure of the system compared with it.

    Returns
    -------
    ndarray
        The reduction as a fraction of ``reference`` (0.25 is 25 % less), broadcast over the two.
    """
    reference = np.asarray(reference, dtype=float)
    return (reference - np.asarray(value, dtype=float)) / reference


def _curve(frame):
    rows = frame.sort_values("dtl_n")
    return rows["dtl_n"].to_numpy(dtype=float), rows["rcp"].to_numpy(dtype=float)


def rcp_gap_at_equal_dtl(candidate: pd.DataFrame, reference: pd.DataFrame) -> float:
    """Mean relative RCP gap of one system type to another at equal DTL.

    Parameters
    ----------
    candidate, reference : DataFrame
        Systems of one working-space group, with ``rcp`` and ``dtl_n``.

    Returns
    -------
    float
        Mean of (RCP_candidate - RCP_reference) / RCP_reference over the systems' DTL values
        inside both DTL ranges; positive when the candidate is worse. NaN if the ranges do
        not overlap or either type has no system.
    """
    d_c, r_c = _curve(candidate)
    d_r, r_r = _curve(reference)
    if d_c.size == 0 or d_r.size == 0:
        return float("nan")
    lo, hi = max(d_c.min(), d_r.min()), min(d_c.max(), d_r.max())
    points = np.unique(np.concatenate([d_c, d_r]))
    points = points[(points >= lo) & (points <= hi)]
    if points.size == 0:
        return float("nan")
    gap = np.interp(points, d_c, r_c) / np.interp(points, d_r, r_r) - 1.0
    return float(np.mean(gap))


def dominated_fraction(systems: pd.DataFrame, by: pd.DataFrame) -> float:
    """Fraction of ``systems`` for which some system of ``by`` has RCP and DTL no larger.

    Parameters
    ----------
    systems, by : DataFrame
        With ``rcp`` and ``dtl_n``.

    Returns
    -------
    float
    """
    r, d = systems["rcp"].to_numpy(dtype=float), systems["dtl_n"].to_numpy(dtype=float)
    rb, db = by["rcp"].to_numpy(dtype=float), by["dtl_n"].to_numpy(dtype=float)
    dominated = (rb[None, :] <= r[:, None]) & (db[None, :] <= d[:, None])
    return float(np.mean(dominated.any(axis=1))) if r.size else float("nan")


def bandwidth_fraction(fc: npt.ArrayLike, rcp: npt.ArrayLike, fc_limit: float) -> float:
    """Share of the comfort gain of an unlimited actuator that a band-limited one achieves.

    Parameters
    ----------
    fc : array_like
        Actuator cut-off frequencies, Hz (the smallest is the reference, 0 = passive).
    rcp : array_like
        RCP at each cut-off.
    fc_limit : float
        The cut-off of interest (4 Hz in the thesis).

    Returns
    -------
    float
        (RCP(fc_min) - RCP(fc_limit)) / (RCP(fc_min) - RCP(fc_max)), RCP(fc_limit) interpolated.
    """
    fc, rcp = np.asarray(fc, dtype=float), np.asarray(rcp, dtype=float)
    order = np.argsort(fc)
    fc, rcp = fc[order], rcp[order]
    at_limit = np.interp(fc_limit, fc, rcp)
    return float((rcp[0] - at_limit) / (rcp[0] - rcp[-1]))


def static_stiffness(vehicle: QuarterCar, gains: npt.ArrayLike, road_relative: bool = False,
                     ks: npt.ArrayLike = 0.0) -> np.ndarray:
    """Static suspension stiffness of actively controlled quarter cars: body load per body-to-wheel deflection.

    The steady state under a constant force F on the body, with the road still, of the
    :func:`qsusp.models.two_mass` model with actuator law ``gains`` (velocity terms do not act):
    K x = (0, F), stiffness = F / (x2 - x1). For a passive spring alone it is Ks.

    Parameters
    ----------
    vehicle : QuarterCar
    gains : array_like, shape (..., 4)
        k1..k4 of the law (as in :func:`qsusp.models.two_mass`).
    road_relative : bool, optional
        Whether the displacement terms are relative to the road (full-state law).
    ks : array_like, optional
        A passive spring in parallel, N/m.

    Returns
    -------
    ndarray, shape (...)
        N/m.
    """
    model = two_mass(vehicle, ks, 0.0, gains=gains, road_relative=road_relative, name="static stiffness")
    mass = np.diag([vehicle.wheel_mass, vehicle.body_mass])
    stiffness = -(mass @ model.A[..., 2:, :2])
    load = np.broadcast_to(np.array([0.0, 1.0]), stiffness.shape[:-1])
    x = np.linalg.solve(stiffness, load[..., None])[..., 0]
    return 1.0 / (x[..., 1] - x[..., 0])


def _dropped_note(dropped, names, t):
    left_out = {n: dropped[n] for n in dict.fromkeys(names) if dropped.get(n)}
    if not left_out:
        return ""
    return (f" (left out, working space more than {100 * t['sws_tol']:g} % off target: "
            + ", ".join(f"{n}: {v} rows" for n, v in left_out.items()) + ")")


def _group(frame, group):
    return frame[frame["group"] == group]


def _pct(x):
    return f"{100 * x:+.1f} %"


def _exponent_text(value):
    """1e-06 printed as 1e-6."""
    return f"{value:g}".replace("e-0", "e-").replace("e+0", "e+")


def _gap_text(gaps):
    return "; ".join(f"{g}: {_pct(v)}" if np.isfinite(v) else f"{g}: no DTL overlap" for g, v in gaps.items())


def _largest(values):
    finite = [v for v in values if np.isfinite(v)]
    return max(finite) if finite else float("nan")


def _group_gaps(tables, candidate, reference):
    """Equal-DTL RCP gap of one table to another, per working-space group."""
    return {g: rcp_gap_at_equal_dtl(_group(tables[candidate], g), _group(tables[reference], g)) for g in GROUP_SWS_CM}


@dataclass(frozen=True)
class ClaimCheck:
    """One registered claim: how it is decided from the result tables.

    Attributes
    ----------
    id : str
        Stable identifier (the first column of ``claims.csv``).
    tables : tuple of str
        Result tables it needs (all present and non-empty, else the claim is skipped).
    thresholds : tuple of str
        Keys of ``config.compare.claims`` it reads (only these are passed to ``decide``).
    decide : callable
        ``decide(tables, thresholds, vehicle)`` -> :class:`Claim` (its ``id`` is filled in), or None
        (or raises ``_Undecided``) when the tables present cannot decide it.
    """

    id: str
    tables: tuple
    thresholds: tuple
    decide: object


class _Undecided(Exception):
    """Raised by a claim's helper when the tables present cannot decide the claim (it is then skipped)."""


#: The claims of chapters 8 and 9 in report order: id -> :class:`ClaimCheck`. Adding a claim is adding one
#: function decorated with :func:`_claim`.
CLAIMS = {}


def _claim(id, tables, thresholds=()):
    def register(decide):
        if id in CLAIMS:
            raise ValueError(f"claim id {id!r} registered twice")
        CLAIMS[id] = ClaimCheck(id, tuple(tables), tuple(thresholds), decide)
        return decide
    return register


def _present(tables, *names):
    return all(n in tables and tables[n] is not None and len(tables[n]) for n in names)


@_claim("sws_ratio", ["ch8_ratios"], ["ratio_tol"])
def _sws_ratio(r, t, vehicle):
    r = r["ch8_ratios"]
    dev = float(np.max(np.abs(r["ratio"] - r["ratio_thesis"])))
    return Claim(
        "The significant parameter is SWS / sqrt(B1 U^1.5): 1.49, 1.19 and 0.895 for 2.5, 2.0 and 1.5 cm.", "8",
        "tables/ch8_ratios.csv; value = largest |ratio - printed ratio|; holds if within "
        f"{t['ratio_tol']:g} (ratios " + ", ".join(f"{x:.3f}" for x in r["ratio"]) + ")",
        dev, bool(dev <= t["ratio_tol"]))


@_claim("roughness_scaling", ["ch8_scaling"], ["scaling_tol"])
def _roughness_scaling(r, t, vehicle):
    s = r["ch8_scaling"]
    factor = float(s["factor"].iloc[0])
    cols = [c for c in ("rcp", "dtl_n", "sws_cm") if f"{c}_ratio" in s]
    dev = max(float(np.max(np.abs(s[f"{c}_ratio"] / np.sqrt(factor) - 1.0))) for c in cols)
    return Claim(
        f"Multiplying B1 by {factor:g} multiplies every r.m.s. performance parameter by {np.sqrt(factor):g}, "
        "so the standard working spaces become 5, 4 and 3 cm.", "8",
        f"tables/ch8_scaling.csv: Table 4.1 systems re-evaluated at {factor:g} B1; value = largest relative "
        f"deviation of the RCP, DTL and SWS ratios from {np.sqrt(factor):g}; "
        f"holds below {_exponent_text(t['scaling_tol'])}",
        dev, bool(dev < t["scaling_tol"]))


_NOT_LIGHT_PASSIVE = ("table_4_1", "table_5_1", "table_5_2", "table_6_1", "table_6_2", "table_6_3", "table_7_1")


def _light_passive_and_rest(r):
    """Group c of the 0.125 passive systems and of every other type present (undecided without others)."""
    others = [n for n in _NOT_LIGHT_PASSIVE if _present(r, n)]
    if not others:
        raise _Undecided
    return _group(r["table_4_2"], "c"), pd.concat([_group(r[n], "c") for n in others]), others


@_claim("light_passive_best_at_2_5_cm", ["table_4_2"])
def _light_passive_best(r, t, vehicle):
    light, rest, others = _light_passive_and_rest(r)
    frac = dominated_fraction(rest, light)
    return Claim(
        "At 2.5 cm the passive systems with mass ratio 0.125 perform better than all other types "
        "(mass ratio 0.2).", "8",
        f"group c of table_4_2 against group c of {', '.join(others)}; value = fraction of those systems "
        "beaten in both RCP and DTL by a 0.125 passive system; holds if 1",
        frac, bool(frac >= 1.0))


@_claim("light_passive_best_tyre_load", ["table_4_2"])
def _light_passive_tyre_load(r, t, vehicle):
    light, rest, _ = _light_passive_and_rest(r)
    best_light, best_rest = light["dtl_n"].min(), rest["dtl_n"].min()
    return Claim(
        "At 2.5 cm the 0.125 mass-ratio passive systems give the best tyre-load control of all types.", "8",
        f"least DTL at 2.5 cm: {best_light:.0f} N (0.125 passive) against {best_rest:.0f} N (all other types); "
        "value = their ratio; holds if below 1",
        float(best_light / best_rest), bool(best_light < best_rest))


def _absorber_row(r):
    g = r["absorber_gain"]
    return g[g["absorber_ratio"] > 0].iloc[0]


@_claim("absorber_gains", ["absorber_gain"])
def _absorber_gains(r, t, vehicle):
    row = _absorber_row(r)
    worst = float(min(row["rcp_gain_pct"], row["dtl_gain_pct"]))
    return Claim(
        "Further gains come from a dynamic absorber of absorber-to-wheel mass ratio 0.2 on the 0.125 passive system.",
        "8", f"tables/absorber_gain.csv, '{row['system']}': RCP {row['rcp_gain_pct']:+.1f} %, DTL "
             f"{row['dtl_gain_pct']:+.1f} %; value = the smaller gain (%); holds if positive",
        worst, bool(worst > 0))


@_claim("absorber_small", ["absorber_gain"], ["small"])
def _absorber_small(r, t, vehicle):
    row = _absorber_row(r)
    best = float(max(row["rcp_gain_pct"], row["dtl_gain_pct"]))
    return Claim(
        "The benefits of a practically dimensioned dynamic absorber are very small.", "9",
        f"same row; value = the larger of its two gains (%); holds if below {100 * t['small']:g} %",
        best, bool(best < 100 * t["small"]))


@_claim("full_state_10_pct", ["table_4_1", "table_5_1"], ["about"])
def _full_state_ten_percent(r, t, vehicle):
    p3 = r["table_4_1"]
    p3 = p3[(p3["group"] == "c") & (p3["no"] == 3)]
    if not len(p3):
        return None
    p3 = p3.iloc[0]
    full = _group(r["table_5_1"], "c")
    better_tyre = full[full["dtl_n"] <= p3["dtl_n"]]
    gain = float(improvement(p3["rcp"], better_tyre["rcp"].min())) if len(better_tyre) else float("nan")
    return Claim(
        "At 2.5 cm the best full-state active system gives about a 10 % improvement in ride comfort over "
        "passive system 3(c) of Table 4.1, with some gain in road holding.", "8",
        f"passive 3(c): RCP {p3['rcp']:.4g}, DTL {p3['dtl_n']:.0f} N; best table_5_1 group-c RCP among systems "
        "with no more DTL; value = improvement (old - new)/new; holds if within "
        f"{100 * t['about']:g} % of 10 %",
        gain, bool(abs(gain - 0.10) <= t["about"] * 0.10))


@_claim("semiactive_near_active", [], ["nearly"])
def _semiactive_near_active(r, t, vehicle):
    pairs = [(s, a) for s, a in (("table_6_1", "table_5_1"), ("table_6_2", "table_5_2"), ("table_6_3", "table_5_2"))
             if _present(r, s, a)]
    if not pairs:
        return None
    gaps = {(s, a, g): v for s, a in pairs for g, v in _group_gaps(r, s, a).items()}
    worst = _largest(gaps.values())
    return Claim(
        "The semi-active systems perform nearly as well as the active systems on which they are based.", "8",
        "RCP gap at equal DTL of each semi-active table to its parent active table per group: "
        + "; ".join(f"{s}/{a} {g}: {_pct(v)}" if np.isfinite(v) else f"{s}/{a} {g}: no DTL overlap"
                    for (s, a, g), v in gaps.items())
        + f"; value = the largest gap; holds if at most {100 * t['nearly']:g} %",
        worst, bool(np.isfinite(worst) and worst <= t["nearly"]))


@_claim("semiactive_rarely_off", [], ["rarely"])
def _semiactive_rarely_off(r, t, vehicle):
    semi = [n for n in ("table_6_1", "table_6_2", "table_6_3") if _present(r, n) and "off_fraction" in r[n]]
    if not semi:
        return None
    off = float(np.mean(np.concatenate([r[n]["off_fraction"].to_numpy(dtype=float) for n in semi])))
    return Claim(
        "The semi-active systems rarely switch the damper off.", "8",
        f"mean off_fraction of {', '.join(semi)}; holds if below {t['rarely']:g}", off, bool(off < t["rarely"]))


@_claim("slowactive_near_limited_state", ["table_7_1", "table_5_2"], ["nearly"])
def _slowactive_near_limited(r, t, vehicle):
    gaps = _group_gaps(r, "table_7_1", "table_5_2")
    worst = _largest(abs(v) for v in gaps.values())
    return Claim(
        "The slow-active systems perform very close to the limited-state active systems.", "8",
        "RCP gap at equal DTL of table_7_1 to table_5_2: " + _gap_text(gaps)
        + f"; value = the largest |gap|; holds if at most {100 * t['nearly']:g} %",
        worst, bool(np.isfinite(worst) and worst <= t["nearly"]))


@_claim("active_advantage_grows", ["table_4_1", "table_5_1"])
def _active_advantage_grows(r, t, vehicle):
    adv, parts = {}, {}
    for g in GROUP_SWS_CM:
        p, a = _group(r["table_4_1"], g), _group(r["table_5_1"], g)
        if len(p) and len(a):
            parts[g] = (float(improvement(p["rcp"].min(), a["rcp"].min())),
                        float(improvement(p["dtl_n"].min(), a["dtl_n"].min())))
            adv[g] = float(np.mean(parts[g]))
    order = list(adv.values())  # from the smallest working space to the largest
    return Claim(
        "As the working space becomes more restricted the advantage of active over passive systems increases.", "8, 9",
        "improvement of the best table_5_1 RCP and DTL over the best table_4_1 ones per group (RCP, DTL): "
        + "; ".join(f"{g} ({GROUP_SWS_CM[g]:g} cm): {_pct(v[0])}, {_pct(v[1])}" for g, v in parts.items())
        + "; value = mean advantage at the smallest working space minus at the largest; holds if the mean "
          "advantage grows monotonically as the working space shrinks",
        order[0] - order[-1] if order else float("nan"),
        bool(len(order) >= 2 and all(x > y for x, y in zip(order, order[1:]))))


@_claim("self_levelling", ["table_4_1"], ["small"])
def _self_levelling(r, t, vehicle):
    if "fn_hz" not in r["table_4_1"]:
        return None
    gains = {}
    for g in GROUP_SWS_CM:
        rows = _group(r["table_4_1"], g)
        if len(rows) >= 2:
            stiff, best = rows.loc[rows["fn_hz"].idxmax()], rows.loc[rows["rcp"].idxmin()]
            gains[g] = (float(improvement(stiff["rcp"], best["rcp"])),
                        float(improvement(stiff["dtl_n"], best["dtl_n"])))
    if not gains:
        return None
    least = min(min(v) for v in gains.values())
    return Claim(
        "With self-levelling, a softer spring and more damping bring substantial improvements in comfort and "
        "tyre-load control for a given working space.", "9",
        "table_4_1, per group the stiffest system against the most comfortable one at the same SWS (RCP, DTL): "
        + "; ".join(f"{g}: {_pct(v[0])}, {_pct(v[1])}" for g, v in gains.items())
        + f"; value = the least improvement; holds if above {100 * t['small']:g} %",
        least, bool(least > t["small"]))


@_claim("passive_mass_ratios_converge", ["table_4_3"])
def _passive_mass_ratios_converge(r, t, vehicle):
    mean = r["table_4_3"].groupby("group")[["rcp_pct", "dtl_pct"]].mean()
    return Claim(
        "Towards small working spaces the two passive systems (mass ratios 0.2 and 0.125) come closer together.", "8",
        "mean Table 4.3 RCP change per group: " + "; ".join(f"{g}: {v:.1f} %" for g, v in mean["rcp_pct"].items())
        + "; value = group a minus group c (points); holds if negative",
        float(mean["rcp_pct"].get("a") - mean["rcp_pct"].get("c")),
        bool(mean["rcp_pct"].get("a") < mean["rcp_pct"].get("c")))


@_claim("unsprung_mass", ["table_4_3"])
def _unsprung_mass(r, t, vehicle):
    t43 = r["table_4_3"]
    rcp_mean, dtl_mean = float(t43["rcp_pct"].mean()), float(t43["dtl_pct"].mean())
    return Claim(
        "Reducing the unsprung mass gives slight gains in ride comfort and somewhat more in tyre-load control.", "9",
        f"Table 4.3 means: RCP {rcp_mean:.1f} %, DTL {dtl_mean:.1f} %; value = RCP mean (%); holds if "
        "0 < RCP gain < DTL gain",
        rcp_mean, bool(0 < rcp_mean < dtl_mean))


@_claim("full_vs_limited_state", ["table_5_1", "table_5_2"], ["nearly"])
def _full_vs_limited(r, t, vehicle):
    gaps = _group_gaps(r, "table_5_2", "table_5_1")
    best = {g: float(_group(r["table_5_2"], g)["rcp"].min() / _group(r["table_5_1"], g)["rcp"].min() - 1)
            for g in GROUP_SWS_CM}
    worst = _largest(gaps.values())
    return Claim(
        "There are no big differences between full- and limited-state active systems (the body-to-road "
        "sensor is of little value).", "9",
        "RCP gap at equal DTL of table_5_2 to table_5_1: " + _gap_text(gaps)
        + "; best-RCP gap: " + "; ".join(f"{g}: {_pct(v)}" for g, v in best.items())
        + f"; value = the largest equal-DTL gap; holds if at most {100 * t['nearly']:g} %",
        worst, bool(np.isfinite(worst) and worst <= t["nearly"]))


@_claim("height_sensor_value", ["table_5_1", "table_5_2"])
def _height_sensor_value(r, t, vehicle):
    order = list(_group_gaps(r, "table_5_2", "table_5_1").values())
    return Claim(
        "The value of the height sensor decreases towards small working spaces, where limited-state feedback "
        "becomes as good as full-state feedback.", "8",
        "same equal-DTL gaps; value = gap at 1.5 cm minus at 2.5 cm; holds if negative",
        float(order[0] - order[-1]) if np.all(np.isfinite(order)) else float("nan"),
        bool(np.all(np.isfinite(order)) and order[0] < order[-1]))


@_claim("parallel_damper_adds_nothing", ["table_6_2", "table_6_3"], ["small"])
def _parallel_damper(r, t, vehicle):
    gaps = _group_gaps(r, "table_6_3", "table_6_2")
    finite = [v for v in gaps.values() if np.isfinite(v)]
    beaten = float(np.mean([dominated_fraction(_group(r["table_6_2"], g), _group(r["table_6_3"], g))
                            for g in GROUP_SWS_CM if len(_group(r["table_6_2"], g))]))
    return Claim(
        "Adding a passive damper in parallel with the semi-active one adds nothing to the performance.", "8",
        "RCP gap at equal DTL of table_6_3 (with damper) to table_6_2 (without): " + _gap_text(gaps)
        + "; value = fraction of table_6_2 systems beaten in both RCP and DTL by a table_6_3 one of the same "
          f"group; holds if that is 0 and no equal-DTL gap favours the damper by more than {100 * t['small'] / 2:g} %",
        beaten, bool(beaten == 0 and all(v >= -t["small"] / 2 for v in finite)))


@_claim("semiactive_beats_passive", ["table_4_1"], ["majority"])
def _semiactive_beats_passive(r, t, vehicle):
    semi = [n for n in ("table_6_1", "table_6_2", "table_6_3") if _present(r, n)]
    if not semi:
        return None
    fracs = {g: dominated_fraction(_group(r["table_4_1"], g), pd.concat([_group(r[n], g) for n in semi]))
             for g in GROUP_SWS_CM}
    mean = float(np.mean(list(fracs.values())))
    return Claim(
        "Semi-active systems with suitable laws perform better than fixed-parameter passive systems.", "9",
        "fraction of table_4_1 systems beaten in both RCP and DTL by a semi-active system: "
        + "; ".join(f"{g}: {v:.2f}" for g, v in fracs.items()) + f"; value = mean; holds if above {t['majority']:g}",
        mean, bool(mean > t["majority"]))


@_claim("bandwidth_no_further_gain", ["slowactive_bandwidth"], ["bandwidth_hz", "small"])
def _bandwidth_no_gain(r, t, vehicle):
    beaten = {}
    margin = 1.0 - t["small"] / 2
    for k, rows in r["slowactive_bandwidth"].groupby(["ks", "gamma"]):
        at = rows.iloc[np.argmin(np.abs(rows["fc_hz"].to_numpy() - t["bandwidth_hz"]))]
        above = rows[rows["fc_hz"] > at["fc_hz"]]
        beaten[k] = bool(((above["rcp"] < margin * at["rcp"]) & (above["dtl_n"] < margin * at["dtl_n"])).any())
    return Claim(
        f"No significant gains occur beyond a {t['bandwidth_hz']:g} Hz actuator bandwidth.", "9",
        f"tables/slowactive_bandwidth.csv: per (Ks, gamma), whether a higher cut-off improves both RCP and DTL by "
        f"more than {50 * t['small']:g} % over {t['bandwidth_hz']:g} Hz (RCP alone: see the next claim): "
        + "; ".join(f"{k[0]:g} N/m, {k[1]:g}: {'yes' if v else 'no'}" for k, v in beaten.items())
        + "; value = number of families where it does; holds if 0",
        float(sum(beaten.values())), not any(beaten.values()))


@_claim("bandwidth_nearly_all", ["slowactive_bandwidth"], ["bandwidth_hz", "nearly_all"])
def _bandwidth_nearly_all(r, t, vehicle):
    families = r["slowactive_bandwidth"].groupby(["ks", "gamma"])
    fracs = {k: bandwidth_fraction(rows["fc_hz"], rows["rcp"], t["bandwidth_hz"]) for k, rows in families}
    dtl = {k: bandwidth_fraction(rows["fc_hz"], rows["dtl_n"], t["bandwidth_hz"]) for k, rows in families}
    worst = float(min(fracs.values()))
    return Claim(
        f"A {t['bandwidth_hz']:g} Hz actuator gains nearly all that an unlimited one does.", "9",
        f"tables/slowactive_bandwidth.csv: share of the RCP gain from the lowest to the highest cut-off reached at "
        f"{t['bandwidth_hz']:g} Hz per (Ks, gamma): "
        + "; ".join(f"{k[0]:g} N/m, {k[1]:g}: {v:.2f}" for k, v in fracs.items())
        + " (the same share for DTL: " + "; ".join(f"{v:.2f}" for v in dtl.values())
        + f"); value = the least RCP share; holds if at least {t['nearly_all']:g}",
        worst, bool(worst >= t["nearly_all"]))


@_claim("slowactive_typical_improvements", ["slowactive_comparison"], ["about"])
def _slowactive_typical(r, t, vehicle):
    sc = r["slowactive_comparison"]
    cols = [c for c in ("rcp", "dtl", "sws") if f"{c}_reduction_pct_thesis" in sc]
    first = sc[sc[[f"{c}_reduction_pct_thesis" for c in cols]].notna().all(axis=1)].head(1)
    if not len(first):
        return None
    row = first.iloc[0]
    rel = {c: abs(row[f"{c}_reduction_pct"] / row[f"{c}_reduction_pct_thesis"] - 1.0) for c in cols}
    worst = float(max(rel.values()))
    return Claim(
        "A 4 Hz actuator added to a conventional spring and damper gives typical improvements of 13 %, 8 % and "
        "30 % in RCP, DTL and SWS.", "9",
        f"tables/slowactive_comparison.csv, '{row['system']}' against '{sc['system'].iloc[0]}': reductions "
        + ", ".join(f"{c.upper()} {row[f'{c}_reduction_pct']:.1f} % (printed {row[f'{c}_reduction_pct_thesis']:g} %)"
                    for c in cols)
        + f"; value = the largest relative difference; holds if within {100 * t['about']:g} %",
        worst, bool(worst <= t["about"]))


@_claim("active_stiffer_statically", ["table_4_1"], ["stiffer"])
def _active_stiffer(r, t, vehicle):
    laws = [(n, rr) for n, rr in (("table_5_1", True), ("table_5_2", False), ("table_6_1", True), ("table_6_2", False),
                                  ("table_6_3", False)) if _present(r, n)]
    if vehicle is None or not laws:
        return None
    passive = r["table_4_1"]
    ks = passive["ks"] if "ks" in passive else vehicle.body_mass * (2 * np.pi * passive["fn_hz"]) ** 2
    best_ks = {g: float(ks[passive["group"] == g].to_numpy()[np.argmin(_group(passive, g)["rcp"].to_numpy())])
               for g in GROUP_SWS_CM}
    medians = {}
    for name, road_relative in laws:
        law = r[name]
        k = static_stiffness(vehicle, law[["k1", "k2", "k3", "k4"]].to_numpy(dtype=float), road_relative)
        medians[name] = float(np.median(k / law["group"].map(best_ks).to_numpy(dtype=float)))
    worst = min(medians.values())
    return Claim(
        "For a given working space the active and semi-active systems are much stiffer statically than the "
        "passive systems giving good ride comfort.", "8",
        "static body-load stiffness of each law (k1, k2 acting with the road still) over the Ks of the least-RCP "
        "table_4_1 system of its group, median per table: "
        + "; ".join(f"{n}: {v:.2f}" for n, v in medians.items())
        + f"; value = the least median; holds if at least {t['stiffer']:g}",
        worst, bool(worst >= t["stiffer"]))


def _strategy(r, strategy):
    s = r["adjustable_strategy"]
    return s[s["strategy"] == strategy].set_index("condition")


def _switched_gains(r):
    """RCP reduction of the switched-stiffness strategy against the standard car under the normal conditions."""
    switched = _strategy(r, "switched stiffness")
    return {c: float(1.0 - switched.loc[c, "rcp_ratio"]) for c in ("a", "b") if c in switched.index}


@_claim("adjustable_damping_range", ["adjustable_strategy"], ["damping_low", "damping_high"])
def _adjustable_damping_range(r, t, vehicle):
    damping = _strategy(r, "adjustable damping")
    lo, hi = float(damping["cs_over_standard"].min()), float(damping["cs_over_standard"].max())
    (low_min, low_max), (high_min, high_max) = t["damping_low"], t["damping_high"]
    return Claim(
        "Slowly variable damping needs the conventional spring; the damping should range from a little less than "
        "conventional to perhaps two and a half times conventional.", "8",
        f"tables/adjustable_strategy.csv, damping adjustable at the standard stiffness, comfort-best within 4 cm: "
        f"from {lo:.2f} to {hi:.2f} times the standard damping; value = the largest; holds if the range is "
        f"[{low_min:g}, {low_max:g}) to [{high_min:g}, {high_max:g}]",
        hi, bool(low_min <= lo < low_max and high_min <= hi <= high_max))


@_claim("switched_stiffness_normal_roads", ["adjustable_strategy"], ["switched_points"])
def _switched_normal(r, t, vehicle):
    gains, points = _switched_gains(r), t["switched_points"]
    return Claim(
        "Switching between the conventional spring rate and half of it, with a variable damper, offers 25 to 30 % "
        "(roughly 30 %) better ride comfort under normal conditions.", "8, 9",
        "RCP reduction against the standard car: " + "; ".join(f"({c}) {100 * v:.0f} %" for c, v in gains.items())
        + f"; value = the smaller; holds if every one is within {100 * points:g} points of 25-30 %",
        min(gains.values()), bool(all(0.25 - points <= v <= 0.30 + points for v in gains.values())))


@_claim("switched_stiffness_rough_roads", ["adjustable_strategy"])
def _switched_rough(r, t, vehicle):
    switched, std = _strategy(r, "switched stiffness"), _strategy(r, "standard")
    if not ("c" in switched.index and "b" in switched.index):
        return None
    rough = float(1.0 - switched.loc["c", "rcp_ratio"])
    return Claim(
        "With the switched stiffness the comfort gains are greater on rough roads (about 50 % of the standard's "
        "RCP under condition c).", "8, 9",
        f"RCP reduction under (c) {100 * rough:.0f} % against the standard car's linear Table A.2 value, which "
        f"needs {std.loc['c', 'sws_cm']:.2f} cm of working space; the thesis compares with an unpublished estimate "
        "of the standard car with limit-stop contact; value = the reduction; holds if above that under (b)",
        rough, bool(rough > _switched_gains(r).get("b", np.inf)))


@_claim("rough_road_damping", ["adjustable_strategy"])
def _rough_road_damping(r, t, vehicle):
    switched, std = _strategy(r, "switched stiffness"), _strategy(r, "standard")
    if not ("c" in switched.index and "b" in switched.index):
        return None
    d = _strategy(r, "adjustable damping").loc["c"]
    return Claim(
        "On rough roads, raising the damping to about two and a half times conventional (conventional spring) "
        "gives substantial improvements in ride comfort and tyre-load control.", "9",
        f"condition (c), damping {d['cs_over_standard']:.2f} times standard, SWS limited to {d['sws_cm']:.1f} cm: "
        f"RCP {d['rcp']:.3g} vs {std.loc['c', 'rcp']:.3g}, DTL {d['dtl_n']:.0f} vs {std.loc['c', 'dtl_n']:.0f} N "
        "(standard car, linear, over its working space); value = RCP ratio; holds if both ratios are below 1",
        float(d["rcp"] / std.loc["c", "rcp"]),
        bool(d["rcp"] < std.loc["c", "rcp"] and d["dtl_n"] < std.loc["c", "dtl_n"]))


@_claim("wide_stiffness_range_small", ["adjustable_strategy"], ["small"])
def _wide_stiffness_range(r, t, vehicle):
    wide, switched = _strategy(r, "switched stiffness (wide range)"), _strategy(r, "switched stiffness")
    if not len(wide):
        return None
    extra = {c: float(switched.loc[c, "rcp"] / wide.loc[c, "rcp"] - 1.0) for c in wide.index if c in switched.index}
    worst = max(extra.values())
    return Claim(
        "Increasing the range of stiffness variation beyond half the conventional rate provides only small "
        "additional benefits.", "8",
        "RCP of the two-stiffness strategy over that of the wider-range one: "
        + "; ".join(f"({c}) {_pct(v)}" for c, v in extra.items())
        + f"; value = the largest; holds if below {100 * t['small']:g} %",
        worst, bool(worst < t["small"]))


def _on_target_tables(tables, tolerance):
    """The tables with the systems that miss their group's working space left out, and how many were."""
    tables, dropped = dict(tables), {}
    for name in SYSTEM_TABLES:
        if name in tables and tables[name] is not None and "sws_cm" in tables[name]:
            keep = on_target(tables[name], tolerance)
            dropped[name] = int((~keep).sum())
            tables[name] = tables[name][keep]
    return tables, dropped


def evaluate_claims(tables: Mapping, thresholds: dict, vehicle: QuarterCar | None = None,
                    ids: Iterable[str] | None = None) -> list[Claim]:
    """The quantitative claims of chapters 8 and 9 that the available result tables can decide.

    Parameters
    ----------
    tables : mapping
        Result table name -> DataFrame; any may be missing (the claims needing it are then skipped):
        ``table_4_1``, ``table_4_2``, ``table_4_3``, ``absorber_gain``, ``table_5_1``, ``table_5_2``,
        ``table_6_1``, ``table_6_2``, ``table_6_3``, ``table_7_1``, ``slowactive_bandwidth``,
        ``slowactive_comparison``, ``ch8_ratios``, ``ch8_scaling``, ``adjustable_strategy``. The
        system tables need ``group, no, rcp, dtl_n, sws_cm`` (and ``k1..k4`` for the static-stiffness
        claim), so another set of designs with those columns can be passed under the same names.
    thresholds : dict
        ``config.compare.claims``: how the claims' words are read. ``sws_tol`` (systems whose working
        space misses their group's by more than this relative amount are left out, see :func:`on_target`)
        applies to all; each claim reads the keys its :class:`ClaimCheck` lists.
    vehicle : QuarterCar, optional
        The chapters 4-7 vehicle, for the static-stiffness claim (skipped without it).
    ids : iterable of str, optional
        Only these claims (keys of :data:`CLAIMS`), in registry order; default all.

    Returns
    -------
    list of Claim
    """
    tables, dropped = _on_target_tables(tables, thresholds["sws_tol"])
    claims = []
    for check in CLAIMS.values():
        if ids is not None and check.id not in ids:
            continue
        if not _present(tables, *check.tables):
            continue
        try:
            claim = check.decide(tables, {k: thresholds[k] for k in check.thresholds}, vehicle)
        except _Undecided:
            continue
        if claim is not None:
            note = _dropped_note(dropped, [n for n in dropped if n in claim.evidence], thresholds)
            claims.append(replace(claim, id=check.id, evidence=claim.evidence + note))
    return claims
