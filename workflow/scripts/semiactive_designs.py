"""Own designs for one of Tables 6.1-6.3: for each row, the parent active law (weights q1, q2) whose
semi-active version meets the row's SWS and DTL; its gains and RCP beside the thesis's."""

import time

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar
from qsusp import semiactive as sa
from qsusp.search import semiactive_design_for_targets, semiactive_design_start, weight_family_outcome
from qsusp.errors import InfeasibleDesignError
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import attach_thesis, read_thesis_table, script_logger, write_csv
from qsusp.parallel import use_threads

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
p, act = snakemake.params.semiactive, snakemake.params.active
vehicle = QuarterCar(**snakemake.params.vehicle)
y, fs = sa.profile_arrays(pd.read_csv(snakemake.input.profiles))
family = sa.TABLE_FAMILIES[f"table_6_{snakemake.wildcards.n}"]
thesis = read_thesis_table(snakemake.input.thesis)
sweep = pd.read_csv(snakemake.input.sweep)
sweep = sweep[sweep["family"] == family].reset_index(drop=True)
log_q = np.log(sweep[["q1", "q2"]].to_numpy())
simulation = dict(lag=p["lag"], time_constant=p["time_constant"], substeps=p["substeps"], transient=p["transient"],
                  band=Band(**snakemake.params.band))

metric_points = np.log(sweep[["sws_cm", "dtl_n"]].to_numpy())


def starts(targets):
    """The interpolated start, then the sweep points nearest the targets on other q1 lines (the map folds)."""
    start, inside, nearest = semiactive_design_start(log_q, sweep["sws_cm"] / 100.0, sweep["dtl_n"], *targets)
    distance = np.sum((metric_points - np.log([100.0 * targets[0], targets[1]])) ** 2, axis=1)
    per_line = sweep.assign(distance=distance).sort_values("distance").groupby("q1", sort=False).head(1)
    others = [i for i in per_line.index if i != nearest][: p["design"]["starts"] - 1]
    return inside, nearest, [(start, nearest)] + [(log_q[i], i) for i in others]


rows = []
for _, row in thesis.iterrows():
    name = f"Table 6.{snakemake.wildcards.n} system {row['no']}({row['group']})"
    targets = (row["sws_cm"] / 100.0, row["dtl_n"])
    inside, nearest, candidates = starts(targets)
    clock = time.perf_counter()
    designs, failures = [], []
    if inside:
        for start, i in candidates:
            K0 = None if family == "full_state" else -sweep.loc[i, GAINS].to_numpy(dtype=float)
            try:
                designs.append(semiactive_design_for_targets(
                    vehicle, family, y, fs, *targets, start, speed=snakemake.params.road["speed"],
                    form=act["limited_form"], alpha=act["alpha"], K0=K0,
                    rtol=p["design"]["rtol"], diff_step=p["design"]["diff_step"], name=name, **simulation))
            except InfeasibleDesignError as exc:
                failures.append(str(exc))
    else:
        failures.append(f"{name}: targets outside the (SWS, DTL) range of the parent family's converged laws")
    closest = sweep.loc[nearest]
    nearest_columns = {f"nearest_{c}": closest[c] for c in ("q1", "q2", "sws_cm", "dtl_n", "rcp")}
    evaluations = sum(x.search.evaluations for x in designs)
    if designs:
        d = min(designs, key=lambda design: float(design.result.metrics.rcp))  # the map folds: keep the best comfort
        m = d.result
        outcome = weight_family_outcome(
            name, {"q1": d.q1, "q2": d.q2, **dict(zip(GAINS, d.gains))}, m.metrics.rcp, m.metrics.dtl, m.metrics.sws,
            True, "", evaluations, time.perf_counter() - clock,
            {"off_fraction": float(m.off_fraction), "rcp_spread_pct": 100 * float(m.spread.rcp),
             "dtl_spread_pct": 100 * float(m.spread.dtl), "sws_spread_pct": 100 * float(m.spread.sws),
             "solutions": len(designs), **nearest_columns})
    else:
        # no design: the sweep law nearest to the targets shows how close the family comes
        outcome = weight_family_outcome(
            name, dict.fromkeys(["q1", "q2", *GAINS], np.nan), np.nan, np.nan, np.nan, False, failures[0],
            evaluations, time.perf_counter() - clock,
            {"off_fraction": np.nan, "rcp_spread_pct": np.nan, "dtl_spread_pct": np.nan, "sws_spread_pct": np.nan,
             "solutions": 0, **nearest_columns}, status="outside family" if not inside else "not met")
    log.info("%s: %s %s (%d solutions, RCP %s) in %.2f s", name, outcome.status, outcome.reason[:200], len(designs),
             [round(float(x.result.metrics.rcp), 3) for x in designs], outcome.seconds)
    rows.append({"group": row["group"], "no": row["no"], **outcome.record(timing=False)})

frame = pd.DataFrame(rows)
write_csv(attach_thesis(frame, thesis, ["group", "no"], GAINS + ["rcp", "dtl_n", "sws_cm"]), snakemake.output[0])
