"""Fig 7.6: 4 Hz slow-active systems against SWS: for each (Ks, Cs) of Table 7.1, optimal laws along q1 = q2
(q3 fixed), each search started from the previous optimum."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, evaluate
from qsusp.errors import QsuspError
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import read_thesis_table, script_logger, write_csv
from qsusp.slowactive import law_settings, optimal_law, slow_active

log = script_logger(snakemake.log[0])
cfg, vc, rd = snakemake.params.slowactive, snakemake.params.vehicle, snakemake.params.road
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**rd), Band(**snakemake.params.band)
law_options = law_settings(cfg, rd)
fc = cfg["design_cutoff_hz"]
sweep = cfg["sweep_log_q"]
log_q = np.linspace(sweep["min"], sweep["max"], sweep["points"])

pairs = read_thesis_table(snakemake.input.table_7_1)[["ks", "cs"]].drop_duplicates().to_numpy(float)
rows = []
for ks, cs in pairs:
    start = None
    for lq in log_q:
        weights = (float(np.exp(lq)), float(np.exp(lq)), cfg["body_force_weight"])
        try:
            law = optimal_law(vehicle, ks, cs, fc, weights, start=start, **law_options)
        except QsuspError as exc:
            log.info("Ks=%g Cs=%g log q=%.1f: %s", ks, cs, lq, exc)
            continue
        start = law.gains
        m = evaluate(slow_active(vehicle, ks, cs, law.gains, fc, cfg["filter_damping"]), road, band)
        rows.append({"ks": ks, "cs": cs, "log_q": lq, "q1": weights[0], "q2": weights[1], "q3": weights[2],
                     **dict(zip(GAINS, law.gains)), "rcp": float(m.rcp), "dtl_n": float(m.dtl),
                     "sws_cm": float(m.sws_cm), "converged": law.converged})
    log.info("Ks=%g Cs=%g: %d laws", ks, cs, sum(1 for r in rows if r["ks"] == ks and r["cs"] == cs))
write_csv(pd.DataFrame(rows), snakemake.output[0])
