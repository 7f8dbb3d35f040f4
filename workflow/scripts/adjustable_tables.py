"""Appendix: Tables A.1 and A.2, the standard vehicle's damping, Fig A.8's optima and the adjustment strategies.

Uses the configured appendix vehicle and band (identified by adjustable_identify; replaceable in config).
"""

import numpy as np
import pandas as pd

from qsusp.adjustable import (appendix_setup, best_damping, fit_standard_damping, limited_damping, setting,
                               switched_stiffness)
from qsusp.search import cs_for_sws
from qsusp.io import attach_thesis, read_thesis_table, script_logger, write_csv, write_json

log = script_logger(snakemake.log[0])
p = snakemake.params.adjustable
setup = appendix_setup(p)
vehicle, band, roads, limit = setup.vehicle, setup.band, setup.roads, setup.sws_limit
interval = setup.damping_interval

# Table A.1: for each printed Ks, the Cs giving the working-space limit, and its RCP and DTL.
a1 = read_thesis_table(snakemake.input.table_a_1)
rows = []
for group, no, ks in zip(a1["group"], a1["no"], a1["ks"]):
    cs = cs_for_sws(vehicle, ks, limit, roads[group], band, cs_range=setup.cs_bracket)
    s = setting(vehicle, ks, cs, roads[group], band)
    rows.append({"group": group, "no": int(no), "rcp": s.rcp, "dtl_n": s.dtl, "ks": ks, "cs": cs, "sws_cm": s.sws_cm,
                 "fn_hz": np.sqrt(ks / vehicle.body_mass) / (2 * np.pi), "gamma": cs / (2 * np.sqrt(ks * vehicle.body_mass))})
table_a_1 = pd.DataFrame(rows)
write_csv(attach_thesis(table_a_1, a1, ["group", "no"], ["rcp", "dtl_n", "cs"]), snakemake.output.table_a_1)
log.info("Table A.1 done")

# The standard vehicle: Ks from the text, Cs fitted to its printed row of Table A.2 under its condition.
a2 = read_thesis_table(snakemake.input.table_a_2)
std_ks, std_condition = p["standard"]["ks"], p["standard"]["condition"]
printed = a2[(a2["system"] == "standard") & (a2["condition"] == std_condition)].iloc[0]
standard_fit = fit_standard_damping(vehicle, std_ks, roads[std_condition], band, printed, p["standard"]["cs_start"],
                                    p["standard"]["fit_floor"])
std_cs = standard_fit.cs
log.info("standard damping %.1f +- %.1f", std_cs, standard_fit.std_error)

# Table A.2: the best system of each condition, and the standard vehicle, under every condition.
systems = {name: tuple(table_a_1[(table_a_1["group"] == g) & (table_a_1["no"] == n)][["ks", "cs"]].iloc[0])
           for name, (g, n) in p["systems"].items()}
systems["standard"] = (std_ks, std_cs)
rows = []
for name, (ks, cs) in systems.items():
    for condition, road in roads.items():
        s = setting(vehicle, ks, cs, road, band)
        rows.append({"system": name, "condition": condition, "rcp": s.rcp, "dtl_n": s.dtl, "sws_cm": s.sws_cm,
                     "ks": ks, "cs": cs, "exceeds_limit": bool(s.sws > limit * (1 + 1e-6))})
table_a_2 = attach_thesis(pd.DataFrame(rows), a2, ["system", "condition"], ["rcp", "dtl_n", "sws_cm"])
table_a_2 = table_a_2.merge(a2[["system", "condition", "flagged"]].rename(columns={"flagged": "exceeds_limit_thesis"}),
                            on=["system", "condition"], how="left")
write_csv(table_a_2, snakemake.output.table_a_2)

# Fig A.8 optima: comfort-best and tyre-load-best damping of each switchable stiffness (road-independent).
first = next(iter(roads))
thesis_best = read_thesis_table(snakemake.input.best_damping).set_index(["ks", "criterion"])
rows = []
for ks in p["switch_stiffnesses"]:
    for output in ("rcp", "dtl"):
        b = best_damping(vehicle, ks, roads[first], band, output, setup.damping_interval)
        published = thesis_best.loc[(ks, output)] if (ks, output) in thesis_best.index else {"cs": np.nan, "sws_cm": np.nan}
        rows.append({"ks": ks, "criterion": output, "cs": b.cs, "cs_thesis": published["cs"],
                     "gamma": b.cs / (2 * np.sqrt(ks * vehicle.body_mass)), "rcp": b.rcp, "dtl_n": b.dtl,
                     "sws_cm": b.sws_cm, "sws_cm_thesis": published["sws_cm"],
                     "condition": first})
best = pd.DataFrame(rows)
write_csv(best, snakemake.output.best_damping)

# Strategies under each condition: fixed standard, adjustable damping at the standard stiffness, switched stiffness.
ratio_thesis = read_thesis_table(snakemake.input.strategy).set_index(["condition", "strategy"])["rcp_ratio"]
rows = []
for condition, road in roads.items():
    std = setting(vehicle, std_ks, std_cs, road, band)
    strategies = {"standard": std,
                  "adjustable damping": limited_damping(vehicle, std_ks, road, band, limit, "rcp", interval),
                  "switched stiffness": switched_stiffness(vehicle, p["switch_stiffnesses"], road, band, limit, interval),
                  "switched stiffness (wide range)": switched_stiffness(vehicle, p["wide_stiffnesses"], road, band, limit,
                                                                        interval)}
    for name, s in strategies.items():
        rows.append({"condition": condition, "strategy": name, "ks": s.ks, "cs": s.cs, "rcp": s.rcp, "dtl_n": s.dtl,
                     "sws_cm": s.sws_cm, "sws_limited": s.limited, "rcp_ratio": s.rcp / std.rcp,
                     "rcp_ratio_thesis": ratio_thesis.get((condition, name), np.nan),
                     "cs_over_standard": s.cs / std_cs})
strategy = pd.DataFrame(rows)
write_csv(strategy, snakemake.output.strategy)
write_json({"standard_cs": std_cs, "standard_cs_std_error": standard_fit.std_error,
            "standard_fit_residual_pct": standard_fit.residual_pct,
            "standard_ks": std_ks, "standard_condition": std_condition,
            "standard_gamma": std_cs / (2 * np.sqrt(std_ks * vehicle.body_mass)),
            "max_adjustable_cs_over_standard": float(strategy[strategy["strategy"] == "adjustable damping"]["cs_over_standard"].max()),
            "vehicle": p["vehicle"], "band": p["band"]}, snakemake.output.summary)
log.info("strategies done")
