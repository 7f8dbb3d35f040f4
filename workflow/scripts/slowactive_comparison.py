"""Fig 7.11 and section 7.3: a band-limited actuator added to a conventional passive system. The two slow-active
systems keep the passive Ks and Cs; their weights are found so that their SWS and DTL reductions are the thesis's
(or, where no optimal law has both, its SWS reduction with the nearest DTL); the RCP reductions are then checks."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, damping_coefficient, evaluate, two_mass
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import attach_thesis, read_thesis_table, response_frame, script_logger, write_csv
from qsusp.linear import frequency_response, output_psd
from qsusp.search import slowactive_design_for_targets, slowactive_search_settings
from qsusp.slowactive import slow_active

log = script_logger(snakemake.log[0])
cfg, vc, rd = snakemake.params.slowactive, snakemake.params.vehicle, snakemake.params.road
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**rd), Band(**snakemake.params.band)
REDUCTIONS = ["rcp_reduction_pct", "dtl_reduction_pct", "sws_reduction_pct"]
search_options = slowactive_search_settings(cfg, rd)
fc = cfg["design_cutoff_hz"]

ks = cfg["comparison"]["ks"]
cs = float(damping_coefficient(cfg["comparison"]["gamma"], ks, vehicle.body_mass))
passive_model = two_mass(vehicle, ks, cs, name=f"passive Ks={ks:g} Cs={cs:.4g}")
p = evaluate(passive_model, road, band)
rows = [{"system": "passive", "ks": ks, "cs": cs, "q1": np.nan, "q2": np.nan, "q3": np.nan,
         **dict.fromkeys(GAINS, 0.0), "rcp": float(p.rcp), "dtl_n": float(p.dtl), "sws_cm": float(p.sws_cm),
         **dict.fromkeys(REDUCTIONS, 0.0), "targets_met": True}]
models = [passive_model]
thesis = read_thesis_table(snakemake.input.section_7_3)
for _, row in thesis.iterrows():
    d = slowactive_design_for_targets(vehicle, ks, cs, fc, (1 - row["sws_reduction_pct"] / 100) * float(p.sws),
                           (1 - row["dtl_reduction_pct"] / 100) * float(p.dtl), road, band,
                           name=f"section 7.3 {row['system']}", **search_options)
    reductions = [100 * (1 - d.rcp / float(p.rcp)), 100 * (1 - d.dtl / float(p.dtl)), 100 * (1 - d.sws / float(p.sws))]
    log.info("%s: reductions RCP %.1f %%, DTL %.1f %%, SWS %.1f %% (thesis %s)", row["system"], *reductions,
             row[REDUCTIONS].tolist())
    rows.append({"system": row["system"], "ks": ks, "cs": cs, "q1": d.law.weights[0], "q2": d.law.weights[1],
                 "q3": d.law.weights[2], **dict(zip(GAINS, d.law.gains)), "rcp": d.rcp, "dtl_n": d.dtl,
                 "sws_cm": 100 * d.sws, **dict(zip(REDUCTIONS, reductions)), "targets_met": d.both_met})
    models.append(slow_active(vehicle, ks, cs, d.law.gains, fc, cfg["filter_damping"], name=row["system"]))
frame = pd.DataFrame(rows)
write_csv(attach_thesis(frame, thesis, ["system"], REDUCTIONS), snakemake.output.comparison)

f = band.frequencies
write_csv(pd.concat([response_frame(f, frequency_response(m, f)[None], output_psd(m, road, f)[None],
                                    pd.DataFrame({"system": [name]}))
                     for m, name in zip(models, frame["system"])], ignore_index=True), snakemake.output.responses)
