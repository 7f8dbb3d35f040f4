"""Tables 5.1 and 5.2 forward checks: the published gains evaluated in the frequency domain (eq 5.3/5.5 with
the body on +u and the wheel on -u, through qsusp.models.two_mass and qsusp.linear.evaluate), and how far each published
limited-state law is from being an optimum of the chapter-2 index for any weights."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, evaluate, two_mass
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import attach_thesis, read_thesis_table, script_logger, write_csv
from qsusp.optimal import stationary_weights

log = script_logger(snakemake.log[0])
cfg, vc = snakemake.params.active, snakemake.params.vehicle
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
COMPARED = ["rcp", "dtl_n", "sws_cm"]

for table, road_relative in (("table_5_1", True), ("table_5_2", False)):
    thesis = read_thesis_table(snakemake.input[table])
    gains = thesis[GAINS].to_numpy(float)
    m = evaluate(two_mass(vehicle, gains=gains, road_relative=road_relative, name=f"{table} published laws"), road, band)
    frame = thesis[["group", "no"] + GAINS].assign(rcp=m.rcp, dtl_n=m.dtl, sws_cm=m.sws_cm)
    checked = attach_thesis(frame, thesis, ["group", "no"], COMPARED)
    write_csv(checked, snakemake.output[table])
    for c in COMPARED:
        dev = np.abs(checked[c] / checked[f"{c}_thesis"] - 1)
        log.info("%s %s: worst deviation %.2f %% (row %s%s)", table, c, 100 * dev.max(),
                 *checked.loc[dev.idxmax(), ["group", "no"]])

thesis = read_thesis_table(snakemake.input.table_5_2)
rows = []
for _, row in thesis.iterrows():
    q, rel, _ = stationary_weights(vehicle, row[GAINS].to_numpy(float), cfg["limited_form"], alpha=cfg["alpha"],
                                   speed=snakemake.params.road["speed"])
    record = {"group": row["group"], "no": row["no"], "q1_fit": q[0], "q2_fit": q[1],
              **{f"rel_grad_{g}": r for g, r in zip(GAINS, rel)}, "max_rel_grad": np.abs(rel).max()}
    for alpha in cfg.get("stationarity_alphas", []):  # is the law an optimum for another road constant?
        _, rel_alpha, _ = stationary_weights(vehicle, row[GAINS].to_numpy(float), cfg["limited_form"], alpha=alpha,
                                             speed=snakemake.params.road["speed"])
        record[f"max_rel_grad_alpha_{alpha:g}"] = np.abs(rel_alpha).max()
    rows.append(record)
write_csv(pd.DataFrame(rows), snakemake.output.stationarity)
