"""Table 7.1, own designs: for each row's Ks and Cs, the weights (q1, q2; q3 fixed) whose optimal 4 Hz law meets the
row's SWS and DTL (or, where no optimal law meets both, its SWS with the DTL nearest to the row's)."""

import time

import numpy as np
import pandas as pd

from qsusp import Band, InfeasibleDesignError, QuarterCar, Road
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import attach_thesis, read_thesis_table, script_logger, write_csv
from qsusp.search import OUTCOME_COLUMNS, slowactive_design_for_targets, weight_family_outcome
from qsusp.slowactive import law_settings

log = script_logger(snakemake.log[0])
cfg, vc, rd = snakemake.params.slowactive, snakemake.params.vehicle, snakemake.params.road
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**rd), Band(**snakemake.params.band)
search_options = dict(law_settings(cfg, rd), log_q1_lines=cfg["log_q1_lines"], log_q2_scan=cfg["log_q2_scan"],
                      q3=cfg["body_force_weight"])

thesis = read_thesis_table(snakemake.input.table_7_1)
rows = []
for _, row in thesis.iterrows():
    name = f"Table 7.1 row {row['group']}{row['no']}"
    clock = time.perf_counter()
    try:
        d = slowactive_design_for_targets(vehicle, row["ks"], row["cs"], cfg["design_cutoff_hz"], row["sws_cm"] / 100.0,
                               row["dtl_n"], road, band, name=name, **search_options)
    except InfeasibleDesignError as exc:  # another car or road: the row's working space may be out of reach
        log.warning("%s", exc)
        outcome = weight_family_outcome(name, dict.fromkeys(["q1", "q2", "q3", *GAINS], np.nan), np.nan, np.nan,
                                        np.nan, False, exc.reason, 0, time.perf_counter() - clock, status="infeasible")
        rows.append({"group": row["group"], "no": row["no"], "ks": row["ks"], "cs": row["cs"], **outcome.record(timing=False)})
        continue
    log.info("%s: q = %s, gains %s, RCP %.3f (thesis %.3f), DTL %.1f, SWS %.3f cm, both targets met: %s", name,
             np.array2string(np.array(d.law.weights), precision=4), np.round(d.law.gains, 4), d.rcp, row["rcp"],
             d.dtl, 100 * d.sws, d.both_met)
    outcome = weight_family_outcome(
        name, {"q1": d.law.weights[0], "q2": d.law.weights[1], "q3": d.law.weights[2], **dict(zip(GAINS, d.law.gains))},
        d.rcp, d.dtl, d.sws, d.both_met, "" if d.both_met else "no optimal law meets both targets: the design meets "
        "the SWS with the DTL nearest to the row's", d.evaluations, time.perf_counter() - clock,
        # range of DTL over the optimal laws meeting the row's SWS (one per line of constant q1)
        {"relative_grad": d.law.relative_grad, "dtl_n_family_min": np.nanmin(d.lines[:, 3]),
         "dtl_n_family_max": np.nanmax(d.lines[:, 3])})
    rows.append({"group": row["group"], "no": row["no"], "ks": row["ks"], "cs": row["cs"], **outcome.record(timing=False)})
columns = ["group", "no", "ks", "cs", "q1", "q2", "q3", *GAINS, "rcp", "dtl_n", "sws_cm", *OUTCOME_COLUMNS,
           "relative_grad", "dtl_n_family_min", "dtl_n_family_max"]
write_csv(attach_thesis(pd.DataFrame(rows, columns=columns), thesis, ["group", "no"], GAINS + ["rcp", "dtl_n", "sws_cm"]),
          snakemake.output[0])
