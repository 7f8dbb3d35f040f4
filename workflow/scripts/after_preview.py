"""Road preview: Table 5.1's weight-family laws with every preview of the sweep, their feed-forward kernels, and the
least-RCP preview law at each Table 5.1 row's targets (qsusp.preview through the one linear evaluator)."""

import os

# Every trial design is a few 4 x 4 to 6 x 6 solves: BLAS threads only contend for the cores (one thread was 11 times
# faster for the preview laws, measured side by side on the shared 2-core machine); set before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp.io import read_thesis_table, script_logger, write_csv
from qsusp.preview import KERNEL_COLUMNS, PREVIEW_COLUMNS, preview_best, preview_kernels, preview_sweep
from qsusp.search import Targets, corrections_for, settings_from_config

log = script_logger(snakemake.log[0])
best, preview = snakemake.params.best, snakemake.params.preview
vehicle = QuarterCar(**snakemake.params.vehicle, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
designs = pd.read_csv(snakemake.input.table_5_1)
designs = designs[designs["targets_met"].astype(bool)][["group", "no", "q1", "q2", "rcp"]]

write_csv(pd.DataFrame(preview_sweep(vehicle, road, band, designs, preview["previews_s"]), columns=PREVIEW_COLUMNS),
          snakemake.output.sweep)

kernels, checks = preview_kernels(vehicle, road, band, designs, preview["previews_s"], preview["kernel_points"])
worst = max(abs(sampled / exact - 1.0) for *_, exact, sampled in checks)
log.info("sampled kernels (%d points): largest RCP deviation from the closed form %.2e", preview["kernel_points"],
         worst)
write_csv(pd.DataFrame(kernels, columns=KERNEL_COLUMNS), snakemake.output.kernels)

thesis = read_thesis_table(snakemake.input.thesis)
fix = corrections_for(best["corrected_targets"], "table_5_1")
targets = {(r["group"], int(r["no"])): Targets(fix.get((r["group"], int(r["no"])), {}).get("sws_cm", r["sws_cm"]) / 100.0,
                                               fix.get((r["group"], int(r["no"])), {}).get("dtl_n", r["dtl_n"]),
                                               best["sws_rtol"], best["dtl_rtol"]) for _, r in thesis.iterrows()}
method, settings = settings_from_config(preview["search"])
rows = []
reference = {(d["group"], int(d["no"])): d["rcp"] for _, d in designs.iterrows()}
for tau, group, no, o in preview_best(vehicle, road, band, designs, targets, preview["best_previews_s"],
                                      preview["log_weight_bounds"], settings, method):
    log.info("preview %.3g s, row %s%d: %s, RCP %.4f, DTL %.1f N, SWS %.4f cm", tau, group, no, o.status, o.rcp,
             o.dtl, 100 * o.sws)
    rec = o.record(timing=False)
    rows.append({"preview_s": tau, "preview_m": tau * road.speed, "group": group, "no": no,
                 "q1": 10.0 ** rec.pop("log_q1"), "q2": 10.0 ** rec.pop("log_q2"), "rcp": o.rcp, "dtl_n": o.dtl,
                 "sws_cm": 100.0 * o.sws,
                 "rcp_gain_pct": 100.0 * (reference[(group, no)] - o.rcp) / reference[(group, no)],
                 **{k: rec[k] for k in ("sws_target_cm", "dtl_target_n", "targets_met", "status", "reason",
                                        "on_bound", "start", "evaluations")}})
write_csv(pd.DataFrame(rows), snakemake.output.best)
