"""Table 7.1 forward check: the published Ks, Cs and gains evaluated by this code (eq 7.1-7.3 with the actuator
sign that reproduces the table), their frequency responses (Figs 7.7-7.9) and the filter responses of Fig 7.2."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, evaluate
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import attach_thesis, read_thesis_table, response_frame, script_logger, write_csv
from qsusp.linear import frequency_response, output_psd
from qsusp.slowactive import filter_response, slow_active

log = script_logger(snakemake.log[0])
cfg, vc = snakemake.params.slowactive, snakemake.params.vehicle
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
COMPARED = ["rcp", "dtl_n", "sws_cm"]
fc = cfg["design_cutoff_hz"]

thesis = read_thesis_table(snakemake.input.table_7_1)
model = slow_active(vehicle, thesis["ks"].to_numpy(float), thesis["cs"].to_numpy(float), thesis[GAINS].to_numpy(float),
                    fc, cfg["filter_damping"], name="Table 7.1 published laws")
m = evaluate(model, road, band)
# the same laws with Ks1 and Ks2 both replaced by their mean (the "equal_displacement" form of the own designs)
gains = thesis[GAINS].to_numpy(float)
gains[:, :2] = gains[:, :2].mean(axis=1, keepdims=True)
e = evaluate(slow_active(vehicle, thesis["ks"].to_numpy(float), thesis["cs"].to_numpy(float), gains, fc,
                         cfg["filter_damping"], name="Table 7.1 laws with Ks1 = Ks2"), road, band)
change = np.max(np.abs([e.rcp / m.rcp - 1, e.dtl / m.dtl - 1, e.sws / m.sws - 1]), axis=0)
frame = thesis[["group", "no", "ks", "cs"] + GAINS].assign(rcp=m.rcp, dtl_n=m.dtl, sws_cm=m.sws_cm,
                                                           equal_gains_change_pct=100 * change)
checked = attach_thesis(frame, thesis, ["group", "no"], COMPARED)
write_csv(checked, snakemake.output.check)
for c in COMPARED:
    dev = np.abs(checked[c] / checked[f"{c}_thesis"] - 1)
    log.info("table_7_1 %s: worst deviation %.2f %% (row %s%s)", c, 100 * dev.max(),
             *checked.loc[dev.idxmax(), ["group", "no"]])

f = band.frequencies
systems = thesis[["group", "no", "ks", "cs"]].reset_index(drop=True)
write_csv(response_frame(f, frequency_response(model, f), output_psd(model, road, f), systems),
          snakemake.output.responses)

f_filter = np.geomspace(0.1, 100.0, 400)
cutoffs = np.asarray(cfg["filter_cutoffs_hz"], float)
h = filter_response(f_filter, cutoffs, cfg["filter_damping"])
write_csv(pd.DataFrame({"fc_hz": np.repeat(cutoffs, f_filter.size), "f_hz": np.tile(f_filter, cutoffs.size),
                        "gain": np.abs(h).ravel(), "phase_deg": np.degrees(np.angle(h)).ravel()}),
          snakemake.output.filters)
