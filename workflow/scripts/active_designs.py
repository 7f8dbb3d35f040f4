"""Tables 5.1 and 5.2, this project's own designs: for each published row, the weights (q1, q2) whose optimal
law has the row's SWS and DTL (a two-equation root find in log q), started from the nearest point of the sweep."""

import time

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp.search import active_design_for_targets, weight_family_outcome
from qsusp.errors import InfeasibleDesignError
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import attach_thesis, read_thesis_table, script_logger, write_csv, write_json

log = script_logger(snakemake.log[0])
cfg, vc = snakemake.params.active, snakemake.params.vehicle
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)


def nearest(sweep, sws_cm, dtl):
    """The converged sweep point closest to the targets in (log SWS, log DTL)."""
    ok = sweep[sweep["ok"]]
    distance = np.hypot(np.log(ok["sws_cm"] / sws_cm), np.log(ok["dtl_n"] / dtl))
    return ok.loc[distance.idxmin()]


def design(row, kind, sweep, dtl=None):
    dtl = row["dtl_n"] if dtl is None else dtl
    start = nearest(sweep, row["sws_cm"], dtl)
    K0 = -start[GAINS].to_numpy(float) if kind == "limited" and cfg["limited_form"] == "separate" else None
    name = f"Table {'5.1' if kind == 'full' else '5.2'} row {row['group']}{row['no']}"
    return active_design_for_targets(vehicle, road, band, row["sws_cm"] / 100.0, dtl, np.log(start[["q1", "q2"]]
                                                                                             .to_numpy(float)),
                                     kind=kind, form=cfg["limited_form"], K0=K0, alpha=cfg["alpha"], name=name,
                                     rtol=cfg["design_tolerance"], closest=kind == "limited")


notes = {}
for table, kind in (("table_5_1", "full"), ("table_5_2", "limited")):
    thesis = read_thesis_table(snakemake.input[table])
    sweep = pd.read_csv(snakemake.input[f"sweep_{kind}"])
    rows = []
    for _, row in thesis.iterrows():
        clock = time.perf_counter()
        try:
            d = design(row, kind, sweep)
            miss = 100 * np.expm1(d.search.residual)
            outcome = weight_family_outcome(
                f"{table} row {row['group']}{row['no']}", {"q1": d.q1, "q2": d.q2, **dict(zip(GAINS, d.gains))},
                d.rcp, d.dtl, d.sws, d.search.met, "" if d.search.met else
                f"no converged optimal law meets both targets; the closest misses SWS by {miss[0]:+.2f} % and DTL by "
                f"{miss[1]:+.2f} %", d.search.evaluations, time.perf_counter() - clock,
                {"J": d.J, "sws_miss_pct": miss[0], "dtl_miss_pct": miss[1]})
            log.info("%s %s%s: q = (%.4g, %.4g), gains %s, RCP %.4f (thesis %.3f), met %s", table, row["group"],
                     row["no"], d.q1, d.q2, np.round(d.gains), d.rcp, row["rcp"], d.search.met)
        except InfeasibleDesignError as exc:
            outcome = weight_family_outcome(
                f"{table} row {row['group']}{row['no']}", dict.fromkeys(["q1", "q2", *GAINS], np.nan), np.nan, np.nan,
                np.nan, False, exc.reason, 0, time.perf_counter() - clock,
                {"J": np.nan, "sws_miss_pct": np.nan, "dtl_miss_pct": np.nan}, status="infeasible")
            log.info("%s %s%s: no converged optimal law reaches the row (%s)", table, row["group"], row["no"], exc)
        rows.append({"group": row["group"], "no": row["no"], **outcome.record(timing=False)})
    frame = attach_thesis(pd.DataFrame(rows), thesis, ["group", "no"], GAINS + ["rcp", "dtl_n", "sws_cm"])
    frame["rcp_gain_pct"] = 100 * (frame["rcp_thesis"] - frame["rcp"]) / frame["rcp_thesis"]
    write_csv(frame, snakemake.output[table])

# Table 5.1 row a3: its published gains give DTL 862 N, not the printed 826 (digits transposed, by the check);
# the design for 862 N shows which printed values belong together.
thesis = read_thesis_table(snakemake.input.table_5_1)
a3 = thesis[(thesis["group"] == "a") & (thesis["no"] == 3)].iloc[0]
try:
    d = design(a3, "full", pd.read_csv(snakemake.input.sweep_full), dtl=862.0)
    notes["table_5_1_a3_at_862N"] = {"q1": d.q1, "q2": d.q2, "gains": d.gains, "gains_thesis": a3[GAINS].to_numpy(float),
                                     "rcp": d.rcp, "rcp_thesis": a3["rcp"], "dtl_n": d.dtl, "sws_cm": 100 * d.sws}
except InfeasibleDesignError as exc:  # another car or road: the thesis's 1.5 cm, 862 N point may be out of reach
    log.warning("%s", exc)
    notes["table_5_1_a3_at_862N"] = {"unreachable": exc.reason}
write_json(notes, snakemake.output.notes)
