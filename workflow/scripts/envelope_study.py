"""The envelope study: every configured system (and the best designs, where their tables exist) on ISO 8608 classes
and the thesis's road at every configured speed, fixed (published 20 m/s design) against adaptive (re-tuned per
condition within the working-space limit). An adapter: the systems, the simulations and the verdicts are
qsusp.envelope's."""

import json
import time

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp import envelope as env
from qsusp.errors import ConfigError
from qsusp.identification import VEHICLE_PARAMETERS, quarter_car
from qsusp.io import read_results_table, read_thesis_table, script_logger, write_csv, write_json
from qsusp.parallel import use_threads
from qsusp.road import gd_n0, iso_class_of, road_profiles
from qsusp.semiactive import simulate
from qsusp.weighting import comfort_reaction, wk

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
cfg = snakemake.params.envelope
vehicle = QuarterCar(**snakemake.params.vehicle, name="quarter car")
thesis_band = Band(**snakemake.params.band)  # the thesis's chapters' band (the convergence table's reference)
band = Band(**cfg["band"])  # the envelope's: wide enough for a_w (Wk's own band limits) and a converged DTL and SWS
thesis_road = Road(**snakemake.params.road)
roads, road_names = env.envelope_roads(cfg["classes"], cfg["speeds"], thesis_road if cfg["thesis_road"] else None,
                                       cfg["waviness"])
speeds = np.asarray(cfg["speeds"], dtype=float)
repeated = env.repeated_conditions(roads, road_names, speeds)
if repeated:
    (r, u), (q, w) = repeated[0]
    raise ConfigError("envelope.speeds", f"{len(repeated)} conditions repeat another's temporal spectrum (road {r} at "
                      f"{u:g} m/s is road {q} at {w:g} m/s); choose speeds or classes so that none repeats")
sws_limit, travel_limit = cfg["sws_limit_cm"] / 100.0, cfg["travel_limit_cm"] / 100.0
grid = lambda r: np.geomspace(r["min"], r["max"], r["points"])
appendix = snakemake.params.adjustable

# The other chapters' results the configured systems are built from.
inputs = dict(snakemake.input.items())
appendix_source = None
if "appendix" in inputs:
    summary = json.loads(open(inputs["appendix"]).read())
    appendix_source = {"car": quarter_car([appendix["vehicle"][n] for n in VEHICLE_PARAMETERS], name="appendix car"),
                       "ks": summary["standard_ks"], "cs": summary["standard_cs"],
                       "switch_stiffnesses": appendix["switch_stiffnesses"]}
sources = env.EnvelopeSources(
    tables={k: read_thesis_table(v) for k, v in inputs.items() if k.startswith("table_")},
    sweeps={k: pd.read_csv(inputs[k]) for k in ("sweep_full", "sweep_limited", "semiactive_sweep", "slowactive_sweep")
            if k in inputs},
    absorber=pd.read_csv(inputs["absorber"]) if "absorber" in inputs else None, appendix=appendix_source)
best_tables = {k[len("best_"):]: read_results_table(v, finite=["sws_cm"], design_rows=True)
               for k, v in inputs.items() if k.startswith("best_")}
linear, semi = env.build_systems(cfg["systems"], vehicle, sources,
                                 {"gamma": grid(cfg["candidates"]["gamma"]), "fn_hz": grid(cfg["candidates"]["fn_hz"]),
                                  "static_deflection_max_m": cfg["candidates"]["static_deflection_max_m"]},
                                 snakemake.params.slowactive, snakemake.params.passive["absorber_comparison"]["mass_ratio"],
                                 env.best_rows(best_tables))

# Fixed linear designs: one vectorised evaluation of every design x road x speed (timed: best of three), on
# log-spaced lines over the envelope's band.
lines = env.linear_frequencies(band, cfg["linear_points"])
fixed = env.linear_fixed(linear, roads, lines)
times = []
for _ in range(3):
    start = time.perf_counter()
    env.linear_fixed(linear, roads, lines)
    times.append(time.perf_counter() - start)
log.info("linear fixed envelope: %d designs x %d conditions in %.3f s", len(linear), roads.roughness.size, min(times))
# Scaling: Gd(n0) x 4 must double every linear r.m.s. value.
scaled = env.linear_fixed(linear, Road(4.0 * roads.roughness, roads.exponent, roads.speed), lines)
linear_ratios = np.concatenate([(getattr(scaled, k) / getattr(fixed, k)).ravel() for k in ("rcp", "dtl", "sws", "aw")])

speed_grid = np.broadcast_to(roads.speed, roads.batch_shape)
records, choices, tiers, alternative = [], [], {}, {}
row = lambda system, tuning, metrics: env.envelope_records(system, tuning, metrics, road_names, speeds,
                                                           cfg["contact_max_p_lift"], comfort_reaction)
start = time.perf_counter()
for i, system in enumerate(linear):
    metrics = {k: getattr(fixed, k)[i] for k in ("rcp", "dtl", "sws", "aw", "sws_rate")}
    records += row(system, "fixed", metrics | env.linear_probabilities(metrics, system.static_load, travel_limit,
                                                                        speed_grid))
    candidates = env.candidate_metrics(system, roads, lines)
    chosen, index, tier = env.adaptive_choice(candidates, sws_limit, cfg["hold_dtl"], cfg["adapt_comfort"])
    alternative[system.name] = env.adaptive_choice(candidates, sws_limit, not cfg["hold_dtl"], cfg["adapt_comfort"])[0]
    records += row(system, "adaptive", chosen | env.linear_probabilities(chosen, system.static_load, travel_limit,
                                                                          speed_grid))
    choices += env.choice_records(system, index, tier, road_names, speeds)
    tiers[system.name] = tier
adaptive_time = time.perf_counter() - start
log.info("linear fixed and adaptive rows: %.2f s", adaptive_time)

semi_ratios, semi_time, lanes = [], 0.0, {}
if semi:
    sim = snakemake.params.semiactive
    simulation = {k: sim[k] for k in ("lag", "time_constant", "substeps", "transient")}
    # the eq 3.3 profiles on the envelope band: an analysed window of 1 / df, so its lines are the band's
    envelope_profiles = dict(snakemake.params.profiles, duration=sim["transient"] + 1.0 / band.df)
    if envelope_profiles["sample_rate"] <= 2.0 * band.f_max:
        raise ConfigError("envelope.band.f_max", f"{band.f_max} Hz needs road profiles sampled above twice that "
                          f"(road_profiles.sample_rate is {envelope_profiles['sample_rate']})")
    start = time.perf_counter()
    results, lanes = env.semiactive_envelope(semi, roads, band, envelope_profiles, cfg["statistics"],
                                             simulation, sws_limit, travel_limit, cfg["hold_dtl"], cfg["adapt_comfort"])
    semi_time = time.perf_counter() - start
    log.info("semi-active: %d systems, %d laws, %d spectrum shapes in %.2f s (%s)", len(semi),
             sum(s.candidates.spring.size for s in semi), lanes["spectrum_shapes"], semi_time, lanes)
    for system, res in zip(semi, results):
        records += row(system, "fixed", res["fixed"]) + row(system, "adaptive", res["adaptive"])
        choices += env.choice_records(system, res["index"], res["tier"], road_names, speeds)
        tiers[system.name] = res["tier"]
        alternative[system.name] = env.adaptive_choice(res["candidates"], sws_limit, not cfg["hold_dtl"],
                                                       cfg["adapt_comfort"])[0]
    # The homogeneity the study relies on, checked: the same seeded profiles of the thesis's road at 20 m/s, times 2.
    p = snakemake.params.profiles
    fs = p["sample_rate"]
    base = road_profiles(thesis_road, thesis_band, np.arange(int(round(p["duration"] * fs))) / fs, p["n_profiles"],
                         p["seed"])
    laws = env.concat_laws([s.fixed for s in semi])
    one = simulate(vehicle, laws, base, fs, band=thesis_band, aw_weighting=wk, **simulation)
    two = simulate(vehicle, laws, 2.0 * base, fs, band=thesis_band, aw_weighting=wk, **simulation)
    semi_ratios = np.concatenate([(getattr(two.metrics, k) / getattr(one.metrics, k)).ravel()
                                  for k in ("rcp", "dtl", "sws", "aw")])

frame = pd.DataFrame(records, columns=env.ENVELOPE_COLUMNS)
# Band convergence: every fixed design at the thesis's road and speed on the thesis's band against the envelope's.
on_thesis_band = env.linear_fixed(linear, thesis_road, thesis_band)
thesis_band_values = {s.name: {"aw": on_thesis_band.aw[i], "dtl": on_thesis_band.dtl[i], "sws": on_thesis_band.sws[i]}
                      for i, s in enumerate(linear)}
if semi:
    thesis_band_values |= {s.name: {"aw": one.metrics.aw[i], "dtl": one.metrics.dtl[i], "sws": one.metrics.sws[i]}
                           for i, s in enumerate(semi)}
bands = env.band_convergence(frame, thesis_band_values, ("thesis", thesis_road.speed), thesis_band, band)
write_csv(bands, snakemake.output.bands)
write_csv(frame, snakemake.output.envelope)
write_csv(pd.DataFrame(choices), snakemake.output.choices)
systems = linear + semi
write_csv(pd.DataFrame([{"system": s.name, "kind": "semi-active" if s in semi else "linear", "adapts": s.adapts,
                         "candidates": len(s.labels), "fixed_setting": s.labels[0], "static_load_n": s.static_load,
                         "wheel_mass_kg": s.wheel_mass} for s in systems]), snakemake.output.systems)

n_conditions = len(road_names) * speeds.size
per_system, best = env.summarise(frame, systems, alternative, tiers, cfg["sws_limit_cm"],
                                 ("thesis", snakemake.params.road["speed"]), n_conditions)
SHORT = dict(zip(env.RULES.values(), ("rule_both_limits", "rule_sws_only", "rule_least_sws")))
write_csv(pd.DataFrame([{k: v for k, v in p.items() if k != "rules"}
                        | {SHORT[n]: p["rules"].get(n, 0) for n in env.RULES.values()} for p in per_system]),
          snakemake.output.gains)
# The thesis's own rows against the same contact limit (Tables 4.1, 4.2 on their mass ratios, 5.1-7.1 on the car).
ratios = dict(zip(("table_4_1", "table_4_2"), snakemake.params.passive["mass_ratios"]))
static_loads = {name: env.static_wheel_load(vehicle.with_mass_ratio(ratios[name]))
                if name in ratios else env.static_wheel_load(vehicle) for name in sources.tables}
thesis_lost = env.thesis_contact(sources.tables, static_loads, cfg["contact_max_p_lift"])
gd = gd_n0(thesis_road)
within_all = [p["rcp_gain_pct_mean_within"] for p in per_system if p["rcp_gain_pct_mean_within"] is not None]
semi_rows = frame[frame["system"].isin([s.name for s in semi])]
write_json({
    "thesis_gd_n0_m3": gd, "thesis_class": iso_class_of(gd),
    "n_linear": len(linear), "n_semiactive": len(semi), "n_conditions": n_conditions,
    "linear_fixed_seconds": min(times), "linear_fixed_designs": len(linear),
    "linear_adaptive_seconds": adaptive_time, "semiactive_seconds": semi_time, "semiactive_lanes": lanes,
    "linear_scaling_min": float(np.min(linear_ratios)), "linear_scaling_max": float(np.max(linear_ratios)),
    "semiactive_scaling_min": float(np.min(semi_ratios)) if len(semi_ratios) else None,
    "semiactive_scaling_max": float(np.max(semi_ratios)) if len(semi_ratios) else None,
    "sws_limit_cm": cfg["sws_limit_cm"], "hold_dtl": cfg["hold_dtl"], "adapt_comfort": cfg["adapt_comfort"], "candidates": cfg["candidates"],
    "switch_stiffnesses": appendix["switch_stiffnesses"], "travel_limit_cm": cfg["travel_limit_cm"],
    "contact_max_p_lift": cfg["contact_max_p_lift"], "statistics": cfg["statistics"],
    "rows": len(frame), "rows_contact_lost": int((~frame["contact_ok"]).sum()),
    "semiactive_max_p_travel_ci": float(semi_rows["p_travel_ci"].max()) if len(semi_rows) else None,
    "semiactive_max_p_lift_ci": float(semi_rows["p_lift_ci"].max()) if len(semi_rows) else None,
    "thesis_rows_contact_lost": thesis_lost, "band": cfg["band"], "thesis_band": snakemake.params.band,
    "band_aw_change_pct_max": float(bands["aw_change_pct"].abs().max()),
    "band_dtl_change_pct_max": float(bands["dtl_change_pct"].abs().max()),
    "band_sws_change_pct_max": float(bands["sws_change_pct"].abs().max()), "systems": per_system, "best": best,
    "mean_gain_within_pct": float(np.mean(within_all)) if within_all else None,
}, snakemake.output.summary)
log.info("envelope written: %d rows, %d without tyre contact", len(frame), int((~frame["contact_ok"]).sum()))
