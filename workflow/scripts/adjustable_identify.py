"""Appendix: identify the lost base vehicle (mb, mw, Kt, Ct) of Fig A.1 from Table A.1 and the text's hints.

Every row of Table A.1 is a (Ks, Cs) design that needs 4 cm r.m.s. working space under its road condition and has
the printed RCP and DTL. The fit minimises, over log(mb, mw, Kt, Ct), the squared log-ratios of the model's RCP, DTL
and SWS to the printed values, each divided by the printed value's rounding (half a unit of the last digit; for
the SWS, the rounding of the printed Cs) combined with a model floor, plus the fn/gamma hints of the text. It is
repeated for several analysis bands; the band of least cost is the one the appendix's calculations used.
"""

import numpy as np
import pandas as pd

from qsusp import Band, Road
from qsusp.identification import (VEHICLE_PARAMETERS, Hint, PassiveObservations, identify_candidates,
                                  passive_metrics, quarter_car, rounding_sigma, vehicle_residual)
from qsusp.io import read_thesis_table, script_logger, write_csv, write_json

log = script_logger(snakemake.log[0])
p = snakemake.params.adjustable
fit = p["identification"]
thesis = read_thesis_table(snakemake.input.table_a_1)
roads = tuple(Road(p["conditions"][g]["roughness"], p["exponent"], p["conditions"][g]["speed"]) for g in thesis["group"])
sws_target = p["sws_limit_cm"] / 100.0
floor = fit["model_floor"]
observed = np.stack([thesis["rcp"], thesis["dtl_n"], np.full(len(thesis), sws_target)], axis=-1)
sigma = np.stack([rounding_sigma(thesis["rcp"], 4, floor), rounding_sigma(thesis["dtl_n"], 0, floor),
                  rounding_sigma(thesis["cs"], 0, floor)], axis=-1)
observations = PassiveObservations(thesis["ks"].to_numpy(), thesis["cs"].to_numpy(), roads, observed, sigma)
hints = [Hint(**h) for h in fit["hints"]]
bands = {tuple(b): Band(*b) for b in fit["candidate_bands"]}
residuals = {key: vehicle_residual(observations, band, hints) for key, band in bands.items()}
fits, best = identify_candidates(residuals, fit["start"], VEHICLE_PARAMETERS, lower=[1.0, 1.0, 1e3, 1e-3],
                                 upper=[5e3, 1e3, 1e8, 1e5])

rows = []
for key, result in fits.items():
    rel = np.log(passive_metrics(quarter_car(result.values), observations, bands[key]) / observed)
    rows.append({"f_min": key[0], "f_max": key[1], "df": key[2], **result.as_dict(), "cost": result.cost,
                 "cost_per_dof": result.cost / result.dof, "rcp_rms_pct": 100 * np.sqrt(np.mean(rel[:, 0] ** 2)),
                 "dtl_rms_pct": 100 * np.sqrt(np.mean(rel[:, 1] ** 2)), "sws_rms_pct": 100 * np.sqrt(np.mean(rel[:, 2] ** 2)),
                 "worst_pct": 100 * np.max(np.abs(rel)), "selected": key == best})
    log.info("band %s: %s cost %.4g", key, result.as_dict(), result.cost)
write_csv(pd.DataFrame(rows), snakemake.output.candidates)

result = fits[best]
vehicle = quarter_car(result.values)
model = passive_metrics(vehicle, observations, bands[best])
configured = quarter_car([p["vehicle"][n] for n in VEHICLE_PARAMETERS])
at_config = passive_metrics(configured, observations, Band(**p["band"]))
residual_table = pd.DataFrame({
    "group": thesis["group"], "no": thesis["no"], "ks": thesis["ks"], "cs": thesis["cs"],
    "rcp": model[:, 0], "rcp_thesis": thesis["rcp"], "dtl_n": model[:, 1], "dtl_n_thesis": thesis["dtl_n"],
    "sws_cm": 100 * model[:, 2], "sws_cm_thesis": 100 * sws_target,
    "rcp_config_pct": 100 * (at_config[:, 0] / thesis["rcp"] - 1), "dtl_config_pct": 100 * (at_config[:, 1] / thesis["dtl_n"] - 1),
    "sws_config_pct": 100 * (at_config[:, 2] / sws_target - 1),
})
write_csv(residual_table, snakemake.output.residuals)
n_hint = 2 * len(hints)
write_json({
    "method": "weighted least squares on log(mb, mw, Kt, Ct) (scipy least_squares, trust-region reflective)",
    "parameters": VEHICLE_PARAMETERS,
    "values": result.as_dict(),
    "std_errors": dict(zip(VEHICLE_PARAMETERS, result.std_errors)),
    "configured": {n: p["vehicle"][n] for n in VEHICLE_PARAMETERS},
    "band": dict(zip(("f_min", "f_max", "df"), best)),
    "configured_band": p["band"],
    "cost": result.cost, "dof": result.dof, "cost_per_dof": result.cost / result.dof,
    "n_table_residuals": int(result.residuals.size - n_hint), "n_hint_residuals": n_hint,
    "hint_residuals": result.residuals[-n_hint:] if n_hint else [],
    "worst_table_pct": float(100 * np.max(np.abs(np.log(model / observed)))),
    "worst_config_pct": float(100 * np.max(np.abs(np.log(at_config / observed)))),
    "fn_of_hints": {str(h.ks): float(np.sqrt(h.ks / result.values[0]) / (2 * np.pi)) for h in hints},
    "success": result.success, "nfev": result.nfev,
}, snakemake.output.vehicle)
log.info("selected band %s: %s", best, result.as_dict())
