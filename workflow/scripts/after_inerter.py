"""Best inerter struts: for each working space's least-RCP conventional design and each design row of Table 5.1, the
least-RCP design of every strut layout (qsusp.inerter, SLSQP on the one linear evaluator) beside the best
conventional strut, and the least-RCP full-state active law at each working space's equal SWS and DTL."""

import os

# Every trial design is a few 4 x 4 to 6 x 6 solves: BLAS threads only contend for the cores (one thread was 11 times
# faster for the preview laws, measured side by side on the shared 2-core machine); set before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp.inerter import INERTER_COLUMNS, full_state_reference, inerter_best, inerter_problems, stiffness_study
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import read_thesis_table, script_logger, write_csv
from qsusp.search import Targets, corrections_for, gain_bounds, settings_from_config

log = script_logger(snakemake.log[0])
best, inerter = snakemake.params.best, snakemake.params.inerter
vehicle = QuarterCar(**snakemake.params.vehicle, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
thesis = read_thesis_table(snakemake.input.thesis)
method, settings = settings_from_config(best["linear"])
targets = inerter_problems(thesis, corrections_for(best["corrected_targets"], "table_5_1"), best["sws_rtol"],
                           best["dtl_rtol"], inerter["unconstrained_dtl_n"])
rows = inerter_best(vehicle, road, band, targets, inerter["layouts"], inerter["bounds"], inerter["starts"], settings,
                    method)
frame = pd.DataFrame(rows, columns=INERTER_COLUMNS)
for r in rows:
    log.info("%s %s%d: %s, RCP %.4f, DTL %.1f N, SWS %.4f cm, gain %.2f %%", r["layout"], r["group"], r["no"],
             r["status"], r["rcp"], r["dtl_n"], r["sws_cm"], r["rcp_gain_pct"])
write_csv(frame, snakemake.output.table)

# the full-state law at each working space's equal SWS and DTL (the conventional optimum's), for the gap claim
matched = frame[(frame["layout"] == "conventional") & (frame["no"] == 0) & frame["targets_met"]]
references = full_state_reference(
    vehicle, road, band, thesis,
    [(r["group"], Targets(r["sws_target_cm"] / 100.0, r["dtl_target_n"], best["sws_rtol"], best["dtl_rtol"]))
     for _, r in matched.iterrows()], gain_bounds(GAINS, **best["bounds"]["active"]), settings, method)
write_csv(pd.DataFrame([{"group": g, "sws_target_cm": r["sws_target_cm"], "dtl_target_n": r["dtl_target_n"],
                         **o.record(timing=False)} for (g, r), o in zip(matched.set_index("group").iterrows(),
                                                                         references)]),
          snakemake.output.active)

# Smith and Wang's question: each layout's least RCP at a held static stiffness, with no SWS or DTL limit
write_csv(pd.DataFrame(stiffness_study(vehicle, road, band, inerter["layouts"], inerter["stiffness"]["ks"],
                                       inerter["stiffness"]["gamma"], inerter["bounds"], inerter["starts"], settings,
                                       method)), snakemake.output.stiffness)
