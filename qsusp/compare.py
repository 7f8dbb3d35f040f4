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

from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd

from .models import two_mass

__all__ = [
    "GROUP_SWS_CM",
    "Claim",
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

#: Working space of each group, cm.
GROUP_SWS_CM = {"a": 1.5, "b": 2.0, "c": 2.5}

#: The chapters' own-design tables of systems at the three working spaces, with their type labels.
SYSTEM_TABLES = {
    "table_4_1": "passive, mw/mb = 0.2",
    "table_4_2": "passive, mw/mb = 0.125",
    "table_5_1": "active, full state",
    "table_5_2": "active, limited state",
    "table_6_1": "semi-active, full state",
    "table_6_2": "semi-active, limited state",
    "table_6_3": "semi-active, limited state + damper",
    "table_7_1": "slow-active (4 Hz)",
}


def on_target(frame, tolerance):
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


def collect_systems(tables, tolerance):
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
    """

    claim: str
    chapter: str
    evidence: str
    value: float
    holds: bool


def claims_frame(claims):
    """The claims as a table with columns ``claim, chapter, evidence, value, holds``."""
    return pd.DataFrame([asdict(c) for c in claims], columns=["claim", "chapter", "evidence", "value", "holds"])


def sws_ratio(sws, roughness, speed, exponent=2.5):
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


def improvement(reference, value):
    """Relative improvement (reference - value) / value, the convention of Table 4.3."""
    value = np.asarray(value, dtype=float)
    return (np.asarray(reference, dtype=float) - value) / value


def reduction(reference, value):
    """Relative reduction (reference - value) / reference ("x % of the standard" reads 1 - reduction)."""
    reference = np.asarray(reference, dtype=float)
    return (reference - np.asarray(value, dtype=float)) / reference


def _curve(frame):
    rows = frame.sort_values("dtl_n")
    return rows["dtl_n"].to_numpy(dtype=float), rows["rcp"].to_numpy(dtype=float)


def rcp_gap_at_equal_dtl(candidate, reference):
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


def dominated_fraction(systems, by):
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


def bandwidth_fraction(fc, rcp, fc_limit):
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


def static_stiffness(vehicle, gains, road_relative=False, ks=0.0):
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


def evaluate_claims(results, thresholds, vehicle=None):
    """The quantitative claims of chapters 8 and 9 that the available results can decide.

    Parameters
    ----------
    results : dict
        Result tables by contract name; any may be missing (its claims are then skipped):
        ``table_4_1``, ``table_4_2``, ``table_4_3``, ``absorber_gain``, ``table_5_1``, ``table_5_2``,
        ``table_6_1``, ``table_6_2``, ``table_6_3``, ``table_7_1``, ``slowactive_bandwidth``,
        ``slowactive_comparison``, ``ch8_ratios``, ``ch8_scaling``, ``adjustable_strategy``.
    thresholds : dict
        ``nearly`` (relative RCP gap counted as "nearly as well", e.g. 0.10), ``rarely`` (largest
        mean damper-off fraction counted as "rarely"), ``small`` (relative gain counted as "small"),
        ``ratio_tol`` (absolute tolerance on the printed SWS ratios), ``about`` (relative tolerance
        on "about x %" statements), ``bandwidth_hz`` and ``nearly_all`` (share of the unlimited
        actuator's gain counted as "nearly all"), ``stiffer`` (static-stiffness ratio counted as
        "much stiffer") and ``sws_tol`` (systems of the chapter tables whose working space misses
        their group's by more than this relative amount are left out, see :func:`on_target`).
    vehicle : QuarterCar, optional
        The chapters 4-7 vehicle, for the static-stiffness claim (skipped without it).

    Returns
    -------
    list of Claim
    """
    t = thresholds
    results = dict(results)
    dropped = {}
    for name in SYSTEM_TABLES:
        if name in results and results[name] is not None and "sws_cm" in results[name]:
            keep = on_target(results[name], t["sws_tol"])
            dropped[name] = int((~keep).sum())
            results[name] = results[name][keep]
    have = lambda *names: all(n in results and results[n] is not None and len(results[n]) for n in names)
    claims = []

    if have("ch8_ratios"):
        r = results["ch8_ratios"]
        dev = float(np.max(np.abs(r["ratio"] - r["ratio_thesis"])))
        claims.append(Claim(
            "The significant parameter is SWS / sqrt(B1 U^1.5): 1.49, 1.19 and 0.895 for 2.5, 2.0 and 1.5 cm.", "8",
            "tables/ch8_ratios.csv; value = largest |ratio - printed ratio|; holds if within "
            f"{t['ratio_tol']:g} (ratios " + ", ".join(f"{x:.3f}" for x in r["ratio"]) + ")",
            dev, bool(dev <= t["ratio_tol"])))
    if have("ch8_scaling"):
        s = results["ch8_scaling"]
        factor = float(s["factor"].iloc[0])
        cols = [c for c in ("rcp", "dtl_n", "sws_cm") if f"{c}_ratio" in s]
        dev = max(float(np.max(np.abs(s[f"{c}_ratio"] / np.sqrt(factor) - 1.0))) for c in cols)
        claims.append(Claim(
            f"Multiplying B1 by {factor:g} multiplies every r.m.s. performance parameter by {np.sqrt(factor):g}, "
            "so the standard working spaces become 5, 4 and 3 cm.", "8",
            f"tables/ch8_scaling.csv: Table 4.1 systems re-evaluated at {factor:g} B1; value = largest relative "
            f"deviation of the RCP, DTL and SWS ratios from {np.sqrt(factor):g}; holds below 1e-6",
            dev, bool(dev < 1e-6)))

    others = [n for n in ("table_4_1", "table_5_1", "table_5_2", "table_6_1", "table_6_2", "table_6_3", "table_7_1")
              if have(n)]
    if have("table_4_2") and others:
        light = _group(results["table_4_2"], "c")
        rest = pd.concat([_group(results[n], "c") for n in others])
        frac = dominated_fraction(rest, light)
        claims.append(Claim(
            "At 2.5 cm the passive systems with mass ratio 0.125 perform better than all other types "
            "(mass ratio 0.2).", "8",
            f"group c of table_4_2 against group c of {', '.join(others)}; value = fraction of those systems "
            "beaten in both RCP and DTL by a 0.125 passive system; holds if 1",
            frac, bool(frac >= 1.0)))
        best_light, best_rest = light["dtl_n"].min(), rest["dtl_n"].min()
        claims.append(Claim(
            "At 2.5 cm the 0.125 mass-ratio passive systems give the best tyre-load control of all types.", "8",
            f"least DTL at 2.5 cm: {best_light:.0f} N (0.125 passive) against {best_rest:.0f} N (all other types); "
            "value = their ratio; holds if below 1",
            float(best_light / best_rest), bool(best_light < best_rest)))
    if have("absorber_gain"):
        g = results["absorber_gain"]
        row = g[g["absorber_ratio"] > 0].iloc[0]
        worst = float(min(row["rcp_gain_pct"], row["dtl_gain_pct"]))
        claims.append(Claim(
            "Further gains come from a dynamic absorber of absorber-to-wheel mass ratio 0.2 on the 0.125 passive system.",
            "8", f"tables/absorber_gain.csv, '{row['system']}': RCP {row['rcp_gain_pct']:+.1f} %, DTL "
                 f"{row['dtl_gain_pct']:+.1f} %; value = the smaller gain (%); holds if positive",
            worst, bool(worst > 0)))
        best = float(max(row["rcp_gain_pct"], row["dtl_gain_pct"]))
        claims.append(Claim(
            "The benefits of a practically dimensioned dynamic absorber are very small.", "9",
            f"same row; value = the larger of its two gains (%); holds if below {100 * t['small']:g} %",
            best, bool(best < 100 * t["small"])))
    p3 = results["table_4_1"] if have("table_4_1") else None
    p3 = p3[(p3["group"] == "c") & (p3["no"] == 3)] if p3 is not None else []
    if have("table_5_1") and len(p3):
        p3 = p3.iloc[0]
        full = _group(results["table_5_1"], "c")
        better_tyre = full[full["dtl_n"] <= p3["dtl_n"]]
        gain = float(improvement(p3["rcp"], better_tyre["rcp"].min())) if len(better_tyre) else float("nan")
        claims.append(Claim(
            "At 2.5 cm the best full-state active system gives about a 10 % improvement in ride comfort over "
            "passive system 3(c) of Table 4.1, with some gain in road holding.", "8",
            f"passive 3(c): RCP {p3['rcp']:.4g}, DTL {p3['dtl_n']:.0f} N; best table_5_1 group-c RCP among systems "
            "with no more DTL; value = improvement (old - new)/new; holds if within "
            f"{100 * t['about']:g} % of 10 %",
            gain, bool(abs(gain - 0.10) <= t["about"] * 0.10)))

    pairs = [("table_6_1", "table_5_1"), ("table_6_2", "table_5_2"), ("table_6_3", "table_5_2")]
    pairs = [(s, a) for s, a in pairs if have(s, a)]
    if pairs:
        gaps = {(s, a, g): rcp_gap_at_equal_dtl(_group(results[s], g), _group(results[a], g))
                for s, a in pairs for g in GROUP_SWS_CM}
        finite = [v for v in gaps.values() if np.isfinite(v)]
        worst = max(finite) if finite else float("nan")
        claims.append(Claim(
            "The semi-active systems perform nearly as well as the active systems on which they are based.", "8",
            "RCP gap at equal DTL of each semi-active table to its parent active table per group: "
            + "; ".join(f"{s}/{a} {g}: {_pct(v)}" if np.isfinite(v) else f"{s}/{a} {g}: no DTL overlap"
                        for (s, a, g), v in gaps.items())
            + f"; value = the largest gap; holds if at most {100 * t['nearly']:g} %",
            worst, bool(np.isfinite(worst) and worst <= t["nearly"])))
    semi = [n for n in ("table_6_1", "table_6_2", "table_6_3") if have(n) and "off_fraction" in results[n]]
    if semi:
        off = float(np.mean(np.concatenate([results[n]["off_fraction"].to_numpy(dtype=float) for n in semi])))
        claims.append(Claim(
            "The semi-active systems rarely switch the damper off.", "8",
            f"mean off_fraction of {', '.join(semi)}; holds if below {t['rarely']:g}", off, bool(off < t["rarely"])))
    if have("table_7_1", "table_5_2"):
        gaps = {g: rcp_gap_at_equal_dtl(_group(results["table_7_1"], g), _group(results["table_5_2"], g))
                for g in GROUP_SWS_CM}
        finite = [abs(v) for v in gaps.values() if np.isfinite(v)]
        worst = max(finite) if finite else float("nan")
        claims.append(Claim(
            "The slow-active systems perform very close to the limited-state active systems.", "8",
            "RCP gap at equal DTL of table_7_1 to table_5_2: "
            + "; ".join(f"{g}: {_pct(v)}" if np.isfinite(v) else f"{g}: no DTL overlap" for g, v in gaps.items())
            + f"; value = the largest |gap|; holds if at most {100 * t['nearly']:g} %",
            worst, bool(np.isfinite(worst) and worst <= t["nearly"])))
    if have("table_4_1", "table_5_1"):
        adv, parts = {}, {}
        for g in GROUP_SWS_CM:
            p, a = _group(results["table_4_1"], g), _group(results["table_5_1"], g)
            if len(p) and len(a):
                parts[g] = (float(improvement(p["rcp"].min(), a["rcp"].min())),
                            float(improvement(p["dtl_n"].min(), a["dtl_n"].min())))
                adv[g] = float(np.mean(parts[g]))
        order = list(adv.values())  # from the smallest working space to the largest
        claims.append(Claim(
            "As the working space becomes more restricted the advantage of active over passive systems increases.", "8, 9",
            "improvement of the best table_5_1 RCP and DTL over the best table_4_1 ones per group (RCP, DTL): "
            + "; ".join(f"{g} ({GROUP_SWS_CM[g]:g} cm): {_pct(v[0])}, {_pct(v[1])}" for g, v in parts.items())
            + "; value = mean advantage at the smallest working space minus at the largest; holds if the mean "
              "advantage grows monotonically as the working space shrinks",
            order[0] - order[-1] if order else float("nan"),
            bool(len(order) >= 2 and all(x > y for x, y in zip(order, order[1:])))))
    if have("table_4_1") and "fn_hz" in results["table_4_1"]:
        gains = {}
        for g in GROUP_SWS_CM:
            rows = _group(results["table_4_1"], g)
            if len(rows) >= 2:
                stiff, best = rows.loc[rows["fn_hz"].idxmax()], rows.loc[rows["rcp"].idxmin()]
                gains[g] = (float(improvement(stiff["rcp"], best["rcp"])), float(improvement(stiff["dtl_n"], best["dtl_n"])))
        if gains:
            least = min(min(v) for v in gains.values())
            claims.append(Claim(
                "With self-levelling, a softer spring and more damping bring substantial improvements in comfort and "
                "tyre-load control for a given working space.", "9",
                "table_4_1, per group the stiffest system against the most comfortable one at the same SWS (RCP, DTL): "
                + "; ".join(f"{g}: {_pct(v[0])}, {_pct(v[1])}" for g, v in gains.items())
                + f"; value = the least improvement; holds if above {100 * t['small']:g} %",
                least, bool(least > t["small"])))
    if have("table_4_3"):
        t43 = results["table_4_3"]
        mean = t43.groupby("group")[["rcp_pct", "dtl_pct"]].mean()
        claims.append(Claim(
            "Towards small working spaces the two passive systems (mass ratios 0.2 and 0.125) come closer together.", "8",
            "mean Table 4.3 RCP change per group: " + "; ".join(f"{g}: {v:.1f} %" for g, v in mean["rcp_pct"].items())
            + "; value = group a minus group c (points); holds if negative",
            float(mean["rcp_pct"].get("a") - mean["rcp_pct"].get("c")),
            bool(mean["rcp_pct"].get("a") < mean["rcp_pct"].get("c"))))
        rcp_mean, dtl_mean = float(t43["rcp_pct"].mean()), float(t43["dtl_pct"].mean())
        claims.append(Claim(
            "Reducing the unsprung mass gives slight gains in ride comfort and somewhat more in tyre-load control.", "9",
            f"Table 4.3 means: RCP {rcp_mean:.1f} %, DTL {dtl_mean:.1f} %; value = RCP mean (%); holds if "
            "0 < RCP gain < DTL gain",
            rcp_mean, bool(0 < rcp_mean < dtl_mean)))
    if have("table_5_1", "table_5_2"):
        gaps = {g: rcp_gap_at_equal_dtl(_group(results["table_5_2"], g), _group(results["table_5_1"], g))
                for g in GROUP_SWS_CM}
        best = {g: float(_group(results["table_5_2"], g)["rcp"].min() / _group(results["table_5_1"], g)["rcp"].min() - 1)
                for g in GROUP_SWS_CM}
        finite = [v for v in gaps.values() if np.isfinite(v)]
        worst = max(finite) if finite else float("nan")
        claims.append(Claim(
            "There are no big differences between full- and limited-state active systems (the body-to-road "
            "sensor is of little value).", "9",
            "RCP gap at equal DTL of table_5_2 to table_5_1: "
            + "; ".join(f"{g}: {_pct(v)}" if np.isfinite(v) else f"{g}: no DTL overlap" for g, v in gaps.items())
            + "; best-RCP gap: " + "; ".join(f"{g}: {_pct(v)}" for g, v in best.items())
            + f"; value = the largest equal-DTL gap; holds if at most {100 * t['nearly']:g} %",
            worst, bool(np.isfinite(worst) and worst <= t["nearly"])))
        order = [gaps[g] for g in GROUP_SWS_CM]
        claims.append(Claim(
            "The value of the height sensor decreases towards small working spaces, where limited-state feedback "
            "becomes as good as full-state feedback.", "8",
            "same equal-DTL gaps; value = gap at 1.5 cm minus at 2.5 cm; holds if negative",
            float(order[0] - order[-1]) if np.all(np.isfinite(order)) else float("nan"),
            bool(np.all(np.isfinite(order)) and order[0] < order[-1])))
    if have("table_6_2", "table_6_3"):
        gaps = {g: rcp_gap_at_equal_dtl(_group(results["table_6_3"], g), _group(results["table_6_2"], g))
                for g in GROUP_SWS_CM}
        finite = [v for v in gaps.values() if np.isfinite(v)]
        beaten = float(np.mean([dominated_fraction(_group(results["table_6_2"], g), _group(results["table_6_3"], g))
                                for g in GROUP_SWS_CM if len(_group(results["table_6_2"], g))]))
        claims.append(Claim(
            "Adding a passive damper in parallel with the semi-active one adds nothing to the performance.", "8",
            "RCP gap at equal DTL of table_6_3 (with damper) to table_6_2 (without): "
            + "; ".join(f"{g}: {_pct(v)}" if np.isfinite(v) else f"{g}: no DTL overlap" for g, v in gaps.items())
            + "; value = fraction of table_6_2 systems beaten in both RCP and DTL by a table_6_3 one of the same "
              f"group; holds if that is 0 and no equal-DTL gap favours the damper by more than {100 * t['small'] / 2:g} %",
            beaten, bool(beaten == 0 and all(v >= -t["small"] / 2 for v in finite))))
    semi_all = [n for n in ("table_6_1", "table_6_2", "table_6_3") if have(n)]
    if semi_all and have("table_4_1"):
        fracs = {g: dominated_fraction(_group(results["table_4_1"], g),
                                       pd.concat([_group(results[n], g) for n in semi_all])) for g in GROUP_SWS_CM}
        mean = float(np.mean(list(fracs.values())))
        claims.append(Claim(
            "Semi-active systems with suitable laws perform better than fixed-parameter passive systems.", "9",
            "fraction of table_4_1 systems beaten in both RCP and DTL by a semi-active system: "
            + "; ".join(f"{g}: {v:.2f}" for g, v in fracs.items()) + "; value = mean; holds if above 0.5",
            mean, bool(mean > 0.5)))
    if have("slowactive_bandwidth"):
        b = results["slowactive_bandwidth"]
        fracs = {k: bandwidth_fraction(rows["fc_hz"], rows["rcp"], t["bandwidth_hz"])
                 for k, rows in b.groupby(["ks", "gamma"])}
        dtl = {k: bandwidth_fraction(rows["fc_hz"], rows["dtl_n"], t["bandwidth_hz"])
               for k, rows in b.groupby(["ks", "gamma"])}
        worst = float(min(fracs.values()))
        beaten = {}
        for k, rows in b.groupby(["ks", "gamma"]):
            at = rows.iloc[np.argmin(np.abs(rows["fc_hz"].to_numpy() - t["bandwidth_hz"]))]
            above = rows[rows["fc_hz"] > at["fc_hz"]]
            margin = 1.0 - t["small"] / 2
            beaten[k] = bool(((above["rcp"] < margin * at["rcp"]) & (above["dtl_n"] < margin * at["dtl_n"])).any())
        claims.append(Claim(
            f"No significant gains occur beyond a {t['bandwidth_hz']:g} Hz actuator bandwidth.", "9",
            f"tables/slowactive_bandwidth.csv: per (Ks, gamma), whether a higher cut-off improves both RCP and DTL by "
            f"more than {50 * t['small']:g} % over {t['bandwidth_hz']:g} Hz (RCP alone: see the next claim): "
            + "; ".join(f"{k[0]:g} N/m, {k[1]:g}: {'yes' if v else 'no'}" for k, v in beaten.items())
            + "; value = number of families where it does; holds if 0",
            float(sum(beaten.values())), not any(beaten.values())))
        claims.append(Claim(
            f"A {t['bandwidth_hz']:g} Hz actuator gains nearly all that an unlimited one does.", "9",
            f"tables/slowactive_bandwidth.csv: share of the RCP gain from the lowest to the highest cut-off reached at "
            f"{t['bandwidth_hz']:g} Hz per (Ks, gamma): "
            + "; ".join(f"{k[0]:g} N/m, {k[1]:g}: {v:.2f}" for k, v in fracs.items())
            + " (the same share for DTL: " + "; ".join(f"{v:.2f}" for v in dtl.values())
            + f"); value = the least RCP share; holds if at least {t['nearly_all']:g}",
            worst, bool(worst >= t["nearly_all"])))
    if have("slowactive_comparison"):
        sc = results["slowactive_comparison"]
        cols = [c for c in ("rcp", "dtl", "sws") if f"{c}_reduction_pct_thesis" in sc]
        first = sc[sc[[f"{c}_reduction_pct_thesis" for c in cols]].notna().all(axis=1)].head(1)
        if len(first):
            row = first.iloc[0]
            rel = {c: abs(row[f"{c}_reduction_pct"] / row[f"{c}_reduction_pct_thesis"] - 1.0) for c in cols}
            worst = float(max(rel.values()))
            claims.append(Claim(
                "A 4 Hz actuator added to a conventional spring and damper gives typical improvements of 13 %, 8 % and "
                "30 % in RCP, DTL and SWS.", "9",
                f"tables/slowactive_comparison.csv, '{row['system']}' against '{sc['system'].iloc[0]}': reductions "
                + ", ".join(f"{c.upper()} {row[f'{c}_reduction_pct']:.1f} % (printed {row[f'{c}_reduction_pct_thesis']:g} %)"
                            for c in cols)
                + f"; value = the largest relative difference; holds if within {100 * t['about']:g} %",
                worst, bool(worst <= t["about"])))
    laws = [(n, rr) for n, rr in (("table_5_1", True), ("table_5_2", False), ("table_6_1", True), ("table_6_2", False),
                                  ("table_6_3", False)) if have(n)]
    if vehicle is not None and laws and have("table_4_1"):
        passive = results["table_4_1"]
        ks = passive["ks"] if "ks" in passive else vehicle.body_mass * (2 * np.pi * passive["fn_hz"]) ** 2
        best_ks = {g: float(ks[passive["group"] == g].to_numpy()[np.argmin(_group(passive, g)["rcp"].to_numpy())])
                   for g in GROUP_SWS_CM}
        medians = {}
        for name, road_relative in laws:
            law = results[name]
            k = static_stiffness(vehicle, law[["k1", "k2", "k3", "k4"]].to_numpy(dtype=float), road_relative)
            medians[name] = float(np.median(k / law["group"].map(best_ks).to_numpy(dtype=float)))
        worst = min(medians.values())
        claims.append(Claim(
            "For a given working space the active and semi-active systems are much stiffer statically than the "
            "passive systems giving good ride comfort.", "8",
            "static body-load stiffness of each law (k1, k2 acting with the road still) over the Ks of the least-RCP "
            "table_4_1 system of its group, median per table: "
            + "; ".join(f"{n}: {v:.2f}" for n, v in medians.items())
            + f"; value = the least median; holds if at least {t['stiffer']:g}",
            worst, bool(worst >= t["stiffer"])))
    if have("adjustable_strategy"):
        claims += _adjustable_claims(results["adjustable_strategy"], t)
    return [replace(c, evidence=c.evidence + _dropped_note(dropped, [n for n in dropped if n in c.evidence], t))
            for c in claims]


def _adjustable_claims(s, t):
    pick = lambda strategy: s[s["strategy"] == strategy].set_index("condition")
    damping, switched = pick("adjustable damping"), pick("switched stiffness")
    std = pick("standard")
    lo, hi = float(damping["cs_over_standard"].min()), float(damping["cs_over_standard"].max())
    claims = [Claim(
        "Slowly variable damping needs the conventional spring; the damping should range from a little less than "
        "conventional to perhaps two and a half times conventional.", "8",
        f"tables/adjustable_strategy.csv, damping adjustable at the standard stiffness, comfort-best within 4 cm: "
        f"from {lo:.2f} to {hi:.2f} times the standard damping; value = the largest; holds if the range is "
        "[0.8, 1) to [2, 3]",
        hi, bool(0.8 <= lo < 1.0 and 2.0 <= hi <= 3.0))]
    normal = [c for c in ("a", "b") if c in switched.index]
    gains = {c: float(1.0 - switched.loc[c, "rcp_ratio"]) for c in normal}
    claims.append(Claim(
        "Switching between the conventional spring rate and half of it, with a variable damper, offers 25 to 30 % "
        "(roughly 30 %) better ride comfort under normal conditions.", "8, 9",
        "RCP reduction against the standard car: " + "; ".join(f"({c}) {100 * v:.0f} %" for c, v in gains.items())
        + "; value = the smaller; holds if every one is within 7 points of 25-30 %",
        min(gains.values()), bool(all(0.18 <= v <= 0.37 for v in gains.values()))))
    if "c" in switched.index and "b" in switched.index:
        rough = float(1.0 - switched.loc["c", "rcp_ratio"])
        claims.append(Claim(
            "With the switched stiffness the comfort gains are greater on rough roads (about 50 % of the standard's "
            "RCP under condition c).", "8, 9",
            f"RCP reduction under (c) {100 * rough:.0f} % against the standard car's linear Table A.2 value, which "
            f"needs {std.loc['c', 'sws_cm']:.2f} cm of working space; the thesis compares with an unpublished estimate "
            "of the standard car with limit-stop contact; value = the reduction; holds if above that under (b)",
            rough, bool(rough > gains.get("b", np.inf))))
        d = damping.loc["c"]
        claims.append(Claim(
            "On rough roads, raising the damping to about two and a half times conventional (conventional spring) "
            "gives substantial improvements in ride comfort and tyre-load control.", "9",
            f"condition (c), damping {d['cs_over_standard']:.2f} times standard, SWS limited to {d['sws_cm']:.1f} cm: "
            f"RCP {d['rcp']:.3g} vs {std.loc['c', 'rcp']:.3g}, DTL {d['dtl_n']:.0f} vs {std.loc['c', 'dtl_n']:.0f} N "
            "(standard car, linear, over its working space); value = RCP ratio; holds if both ratios are below 1",
            float(d["rcp"] / std.loc["c", "rcp"]),
            bool(d["rcp"] < std.loc["c", "rcp"] and d["dtl_n"] < std.loc["c", "dtl_n"])))
    wide = pick("switched stiffness (wide range)")
    if len(wide):
        extra = {c: float(switched.loc[c, "rcp"] / wide.loc[c, "rcp"] - 1.0) for c in wide.index if c in switched.index}
        worst = max(extra.values())
        claims.append(Claim(
            "Increasing the range of stiffness variation beyond half the conventional rate provides only small "
            "additional benefits.", "8",
            "RCP of the two-stiffness strategy over that of the wider-range one: "
            + "; ".join(f"({c}) {_pct(v)}" for c, v in extra.items())
            + f"; value = the largest; holds if below {100 * t['small']:g} %",
            worst, bool(worst < t["small"])))
    return claims
