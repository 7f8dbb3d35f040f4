"""Chapter 8: the working-space ratio SWS / sqrt(B1 U^1.5) of Figs 8.1-8.3, and the scaling run at k times B1.

The scaling run re-evaluates the reproduced Table 4.1 systems (their Ks and Cs) on the chapter road and on the
same road with k times the roughness, through the one linear evaluator.
"""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, evaluate, two_mass
from qsusp.compare import GROUP_SWS_CM, sws_ratio
from qsusp.io import attach_thesis, read_results_table, read_thesis_table, script_logger, write_csv

log = script_logger(snakemake.log[0])
road_cfg, band = snakemake.params.road, Band(**snakemake.params.band)
factor = float(snakemake.params.factor)
road = Road(**road_cfg)
scaled = Road(factor * road.roughness, road.exponent, road.speed)

sws_cm = np.array(sorted(set(GROUP_SWS_CM.values()), reverse=True))
ratios = pd.DataFrame({"sws_cm": sws_cm, "ratio": sws_ratio(sws_cm / 100.0, road.roughness, road.speed, road.exponent),
                       "sws_cm_scaled": sws_cm * np.sqrt(factor)})
write_csv(attach_thesis(ratios, read_thesis_table(snakemake.input.thesis), ["sws_cm"], ["ratio"]), snakemake.output.ratios)

passive = read_results_table(snakemake.input.table_4_1, finite=["ks", "cs"], design_rows=True)
vc = snakemake.params.vehicle
vehicle = QuarterCar(**vc, name="Table 4.1 vehicle")
model = two_mass(vehicle, passive["ks"].to_numpy(), passive["cs"].to_numpy(), name="Table 4.1 systems")
base, high = evaluate(model, road, band), evaluate(model, scaled, band)
scaling = pd.DataFrame({"group": passive["group"], "no": passive["no"], "ks": passive["ks"], "cs": passive["cs"],
                        "factor": factor, "rcp": base.rcp, "rcp_scaled": high.rcp, "dtl_n": base.dtl,
                        "dtl_n_scaled": high.dtl, "sws_cm": base.sws_cm, "sws_cm_scaled": high.sws_cm})
for column, new in (("rcp", high.rcp / base.rcp), ("dtl_n", high.dtl / base.dtl), ("sws_cm", high.sws / base.sws)):
    scaling[f"{column}_ratio"] = new
write_csv(scaling, snakemake.output.scaling)
log.info("scaling run: SWS ratios %s", scaling["sws_cm_ratio"].unique())
