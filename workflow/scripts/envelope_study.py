"""The envelope study: every configured system (and the best designs, where their tables exist) on ISO 8608 classes
and the thesis's road at every configured speed, fixed (published 20 m/s design) against adaptive (re-tuned per
condition within the working-space limit)."""

import json
import time

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp import envelope as env
from qsusp.errors import ConfigError
from qsusp.identification import VEHICLE_PARAMETERS, quarter_car
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import read_results_table, read_thesis_table, script_logger, write_csv, write_json
from qsusp.road import gd_n0, iso_class_of, road_profiles
from qsusp.semiactive import TABLE_FAMILIES, simulate
from qsusp.vehicle import damping_coefficient, spring_stiffness
from qsusp.weighting import comfort_reaction, wk
from qsusp.parallel import use_threads

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
cfg = snakemake.params.envelope
vc = snakemake.params.vehicle
vehicle = QuarterCar(**vc, name="quarter car")
band = Band(**snakemake.params.band)
thesis_road = Road(**snakemake.params.road)
roads, road_names = env.envelope_roads(cfg["classes"], cfg["speeds"], thesis_road if cfg["thesis_road"] else None,
                                       cfg["waviness"])
speeds = np.asarray(cfg["speeds"], dtype=float)
sws_limit, travel_limit = cfg["sws_limit_cm"] / 100.0, cfg["travel_limit_cm"] / 100.0
grid = lambda r: np.geomspace(r["min"], r["max"], r["points"])
gammas, fns = grid(cfg["candidates"]["gamma"]), grid(cfg["candidates"]["fn_hz"])
slow = snakemake.params.slowactive


def published(spec):
    table = read_thesis_table(snakemake.input[spec["table"]])
    group, no = spec["row"]
    row = table[(table["group"] == group) & (table["no"] == no)]
    if row.empty:
        raise ConfigError(f"envelope.systems[{spec['name']}]", f"{spec['table']} has no row ({group}){no}")
    return row.iloc[0]


def sweep_gains(name, family=None):
    sweep = pd.read_csv(snakemake.input[name])
    if "ok" in sweep:
        sweep = sweep[sweep["ok"].astype(bool)]
    if family is not None:
        sweep = sweep[sweep["family"] == family]
    return sweep


def slowactive_candidates(ks, cs):
    sweep = sweep_gains("slowactive_sweep")
    same = sweep[np.isclose(sweep["ks"], ks) & np.isclose(sweep["cs"], cs) & sweep["converged"].astype(bool)]
    return same[GAINS].to_numpy(float)


appendix = snakemake.params.adjustable
appendix_car = quarter_car([appendix["vehicle"][n] for n in VEHICLE_PARAMETERS], name="appendix car")
if "appendix" in snakemake.input.keys():
    appendix_summary = json.loads(open(snakemake.input.appendix).read())
    std_ks, std_cs = appendix_summary["standard_ks"], appendix_summary["standard_cs"]

linear, semi = [], []
for spec in cfg["systems"]:
    name, kind = spec["name"], spec["type"]
    if kind == "passive":
        row = published(spec)
        car = QuarterCar(vc["body_mass"], spec.get("mass_ratio", vehicle.mass_ratio) * vc["body_mass"],
                         vc["tyre_stiffness"], name=name)
        ks = spring_stiffness(row["fn_hz"], car.body_mass)
        cs = damping_coefficient(row["gamma"], ks, car.body_mass)
        linear.append(env.passive_system(name, car, ks, cs, gammas,
                                         fns if spec.get("adapt", "damping") == "spring_damping" else None))
    elif kind == "absorber":
        gain = pd.read_csv(snakemake.input.absorber)
        row = gain[gain["system"].str.contains("at SWS")].iloc[0]
        cmp = snakemake.params.passive["absorber_comparison"]
        car = QuarterCar(vc["body_mass"], cmp["mass_ratio"] * vc["body_mass"], vc["tyre_stiffness"], name=name)
        linear.append(env.absorber_system(name, car, row["ks"], row["cs"], row["absorber_ratio"] * car.wheel_mass,
                                          row["ka"], row["ca"], gammas))
    elif kind in ("active_full", "active_limited"):
        row = published(spec)
        sweep = sweep_gains("sweep_full" if kind == "active_full" else "sweep_limited")
        linear.append(env.active_system(name, vehicle, row[GAINS].to_numpy(float), sweep[GAINS].to_numpy(float),
                                        road_relative=kind == "active_full"))
    elif kind == "slowactive":
        row = published(spec)
        linear.append(env.slowactive_system(name, vehicle, row["ks"], row["cs"], row[GAINS].to_numpy(float),
                                            slowactive_candidates(row["ks"], row["cs"]), slow["design_cutoff_hz"],
                                            slow["filter_damping"]))
    elif kind == "semiactive":
        row = published(spec)
        family = TABLE_FAMILIES[spec["table"]]
        semi.append(env.semiactive_system(name, vehicle, row[GAINS].to_numpy(float), family,
                                          sweep_gains("semiactive_sweep", family)[GAINS].to_numpy(float)))
    elif kind == "standard":
        linear.append(env.passive_system(name, appendix_car, std_ks, std_cs, gammas))
    elif kind == "switched":
        linear.append(env.switched_system(name, appendix_car, std_ks, std_cs, appendix["switch_stiffnesses"], gammas))

# The best designs of the best-designs chapter, where its tables exist: their (c)2 row, if its targets are met.
best_tables = {key[len("best_"):]: read_results_table(path, finite=["sws_cm"], design_rows=True)
               for key, path in snakemake.input.items() if key.startswith("best_")}
for entry in env.best_rows(best_tables):
    kind = entry["kind"]
    if kind in ("active_full", "active_limited"):
        sweep = sweep_gains("sweep_full" if kind == "active_full" else "sweep_limited")
        linear.append(env.active_system(entry["name"], vehicle, entry["gains"], sweep[GAINS].to_numpy(float),
                                        road_relative=kind == "active_full"))
    elif kind == "slowactive":
        linear.append(env.slowactive_system(entry["name"], vehicle, entry["ks"], entry["cs"], entry["gains"],
                                            slowactive_candidates(entry["ks"], entry["cs"]),
                                            slow["design_cutoff_hz"], slow["filter_damping"]))
    else:
        semi.append(env.semiactive_system(entry["name"], vehicle, entry["gains"], entry["family"],
                                          sweep_gains("semiactive_sweep", entry["family"])[GAINS]
                                          .to_numpy(float)))
    log.info("best design %s joins the envelope", entry["name"])

# Fixed linear designs: one vectorised evaluation of every design x road x speed (timed: best of three).
fixed = env.linear_fixed(linear, roads, band)
times = []
for _ in range(3):
    start = time.perf_counter()
    env.linear_fixed(linear, roads, band)
    times.append(time.perf_counter() - start)
log.info("linear fixed envelope: %d designs x %d conditions in %.3f s", len(linear), roads.roughness.size, min(times))
# Scaling: Gd(n0) x 4 must double every linear r.m.s. value.
rough = Road(4.0 * roads.roughness, roads.exponent, roads.speed)
scaled = env.linear_fixed(linear, rough, band)
linear_ratios = np.concatenate([(getattr(scaled, k) / getattr(fixed, k)).ravel() for k in ("rcp", "dtl", "sws", "aw")])

records, choices, tiers = [], [], {}


RULES = {0: "SWS and DTL limits", 1: "SWS limit only", 2: "least SWS (limit unreachable)"}


def add(system, tuning, metrics, p_travel, index=None, tier=None):
    for r, road in enumerate(road_names):
        for j, u in enumerate(speeds):
            aw = float(metrics["aw"][r, j])
            records.append({"system": system.name, "road": road, "speed_ms": u, "tuning": tuning,
                            "rcp": metrics["rcp"][r, j], "aw_wk_ms2": aw, "comfort": comfort_reaction(aw),
                            "dtl_n": metrics["dtl"][r, j], "dtl_ratio": metrics["dtl"][r, j] / system.static_load,
                            "sws_cm": 100 * metrics["sws"][r, j], "p_travel": p_travel[r, j]})
            if index is not None:
                tiers.setdefault(system.name, []).append(int(tier[r, j]))
                choices.append({"system": system.name, "road": road, "speed_ms": u, "adapts": system.adapts,
                                "candidate": int(index[r, j]), "setting": system.labels[index[r, j]],
                                "rule": RULES[int(tier[r, j])]})


adaptive_time, alternative = 0.0, {}
for i, system in enumerate(linear):
    metrics = {k: getattr(fixed, k)[i] for k in ("rcp", "dtl", "sws", "aw")}
    add(system, "fixed", metrics, env.travel_probability(metrics["sws"], travel_limit))
    start = time.perf_counter()
    candidates = env.candidate_metrics(system, roads, band)
    chosen, index, tier = env.adaptive_choice(candidates, sws_limit, cfg["hold_dtl"])
    adaptive_time += time.perf_counter() - start
    alternative[system.name] = env.adaptive_choice(candidates, sws_limit, not cfg["hold_dtl"])[0]
    add(system, "adaptive", chosen, env.travel_probability(chosen["sws"], travel_limit), index, tier)
log.info("linear adaptive: %.2f s", adaptive_time)

semi_ratios, semi_time = [], 0.0
if semi:
    sim = snakemake.params.semiactive
    simulation = {k: sim[k] for k in ("lag", "time_constant", "substeps", "transient")}
    rows = [Road(roads.roughness[r], roads.exponent[r], roads.speed[r]) for r in range(len(road_names))]
    start = time.perf_counter()
    results = env.semiactive_envelope(semi, rows, band, snakemake.params.profiles, simulation, sws_limit, travel_limit,
                                      cfg["hold_dtl"])
    semi_time = time.perf_counter() - start
    log.info("semi-active: %d systems, %d laws, %d roads in %.2f s", len(semi),
             sum(s.candidates.spring.size for s in semi), len(rows), semi_time)
    for system, res in zip(semi, results):
        add(system, "fixed", res["fixed"], res["fixed"]["p_travel"])
        add(system, "adaptive", res["adaptive"], res["adaptive"]["p_travel"], res["index"], res["tier"])
        alternative[system.name] = env.adaptive_choice(res["candidates"], sws_limit, not cfg["hold_dtl"])[0]
    # Scaling of the semi-active fixed laws: the same seeded profiles of the thesis's road at 20 m/s, times 2.
    p = snakemake.params.profiles
    fs = p["sample_rate"]
    t = np.arange(int(round(p["duration"] * fs))) / fs
    base = road_profiles(thesis_road, band, t, p["n_profiles"], p["seed"])
    laws = env.concat_laws([s.fixed for s in semi])
    one = simulate(vehicle, laws, base, fs, band=band, aw_weighting=wk, **simulation)
    four = simulate(vehicle, laws, 2.0 * base, fs, band=band, aw_weighting=wk, **simulation)
    semi_ratios = np.concatenate([(getattr(four.metrics, k) / getattr(one.metrics, k)).ravel()
                                  for k in ("rcp", "dtl", "sws", "aw")])

frame = pd.DataFrame(records)
write_csv(frame, snakemake.output.envelope)
write_csv(pd.DataFrame(choices), snakemake.output.choices)
systems = linear + semi
write_csv(pd.DataFrame([{"system": s.name, "kind": "semi-active" if s in semi else "linear", "adapts": s.adapts,
                         "candidates": len(s.labels), "fixed_setting": s.labels[0], "static_load_n": s.static_load}
                        for s in systems]), snakemake.output.systems)

# Summary numbers of the report: who is best where, how often each fixed design runs out of working space,
# and what adapting buys.
key = ["road", "speed_ms"]
fx = frame[frame["tuning"] == "fixed"].set_index(["system"] + key)
ad = frame[frame["tuning"] == "adaptive"].set_index(["system"] + key)
n_conditions = len(road_names) * speeds.size
per_system = []
for s in systems:
    f_, a_ = fx.loc[s.name], ad.loc[s.name]
    over = f_["sws_cm"] > cfg["sws_limit_cm"] * (1 + 1e-9)
    gain = 100 * (1 - a_["rcp"] / f_["rcp"])
    gain_aw = 100 * (1 - a_["aw_wk_ms2"] / f_["aw_wk_ms2"])
    # the other adaptive rule (DTL held or not), in the table's (road, speed) order
    other = 100 * (1 - alternative[s.name]["rcp"].ravel() / f_["rcp"].to_numpy())
    design = next((n for n, (r, u) in enumerate(f_.index) if r == "thesis" and u == snakemake.params.road["speed"]),
                  None)
    per_system.append({
        "system": s.name, "adapts": s.adapts,
        "fixed_over_limit": int(over.sum()), "conditions": n_conditions,
        "fixed_max_p_travel": float(f_["p_travel"].max()), "adaptive_max_p_travel": float(a_["p_travel"].max()),
        "adaptive_over_limit": int((a_["sws_cm"] > cfg["sws_limit_cm"] * (1 + 1e-9)).sum()),
        "rcp_gain_pct_mean_within": float(gain[~over].mean()) if (~over).any() else None,
        "rcp_gain_pct_max_within": float(gain[~over].max()) if (~over).any() else None,
        "aw_gain_pct_mean_within": float(gain_aw[~over].mean()) if (~over).any() else None,
        "rcp_change_pct_mean_over": float(gain[over].mean()) if over.any() else None,
        "gain_over_5pct": int((gain[~over] > 5.0).sum()),
        "fixed_p_travel_mean_over": float(f_["p_travel"][over].mean()) if over.any() else None,
        "adaptive_p_travel_mean_over": float(a_["p_travel"][over].mean()) if over.any() else None,
        "other_rule_rcp_gain_pct_mean_within": float(np.mean(other[~over.to_numpy()])) if (~over).any() else None,
        "other_rule_rcp_gain_pct_max_within": float(np.max(other[~over.to_numpy()])) if (~over).any() else None,
        "other_rule_design_gain_pct": float(other[design]) if design is not None else None,
        "design_gain_pct": float(gain.loc[("thesis", snakemake.params.road["speed"])])
        if ("thesis", snakemake.params.road["speed"]) in gain.index else None,
        "rules": {RULES[k]: int(v) for k, v in zip(*np.unique(tiers[s.name], return_counts=True))},
    })
best = {}
for tuning, table in (("fixed", fx), ("adaptive", ad)):
    t = table.reset_index()
    ok = t[t["sws_cm"] <= cfg["sws_limit_cm"] * (1 + 1e-9)]
    winners = ok.loc[ok.groupby(key)["aw_wk_ms2"].idxmin()]
    best[tuning] = {"counts": winners["system"].value_counts().to_dict(),
                    "cells": [{"road": r, "speed_ms": float(u), "system": sy, "aw_wk_ms2": float(a)}
                              for r, u, sy, a in winners[["road", "speed_ms", "system", "aw_wk_ms2"]].values],
                    "conditions_without": int(n_conditions - len(winners))}
SHORT = dict(zip(RULES.values(), ("rule_both_limits", "rule_sws_only", "rule_least_sws")))
flat = [{k: v for k, v in p.items() if k != "rules"} | {SHORT[n]: p["rules"].get(n, 0) for n in RULES.values()}
        for p in per_system]
write_csv(pd.DataFrame(flat), snakemake.output.gains)
gd = gd_n0(thesis_road)
within_all = [p for p in per_system if p["rcp_gain_pct_mean_within"] is not None]
write_json({
    "thesis_gd_n0_m3": gd, "thesis_class": iso_class_of(gd),
    "n_linear": len(linear), "n_semiactive": len(semi), "n_conditions": n_conditions,
    "linear_fixed_seconds": min(times), "linear_fixed_designs": len(linear),
    "linear_adaptive_seconds": adaptive_time, "semiactive_seconds": semi_time,
    "linear_scaling_min": float(np.min(linear_ratios)), "linear_scaling_max": float(np.max(linear_ratios)),
    "semiactive_scaling_min": float(np.min(semi_ratios)) if len(semi_ratios) else None,
    "semiactive_scaling_max": float(np.max(semi_ratios)) if len(semi_ratios) else None,
    "sws_limit_cm": cfg["sws_limit_cm"], "hold_dtl": cfg["hold_dtl"], "candidates": cfg["candidates"],
    "switch_stiffnesses": appendix["switch_stiffnesses"], "travel_limit_cm": cfg["travel_limit_cm"],
    "systems": per_system, "best": best,
    "mean_gain_within_pct": float(np.mean([p["rcp_gain_pct_mean_within"] for p in within_all])) if within_all else None,
}, snakemake.output.summary)
log.info("envelope written: %d rows", len(frame))
