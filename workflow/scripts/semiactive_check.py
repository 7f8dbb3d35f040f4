"""Tables 6.1-6.3 simulated from their printed gains, the lag-placement comparison, the step
convergence and the always-on cross-check against the frequency-domain evaluator."""

import time

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, evaluate
from qsusp import semiactive as sa
from qsusp.errors import QsuspError
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import attach_thesis, read_thesis_table, script_logger, write_csv
from qsusp.optimal import quarter_car_limited_state, stationary_weights
from qsusp.parallel import use_threads

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
p = snakemake.params.semiactive
vehicle = QuarterCar(**snakemake.params.vehicle)
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
y, fs = sa.profile_arrays(pd.read_csv(snakemake.input.profiles))
FAMILY = sa.TABLE_FAMILIES
options = dict(time_constant=p["time_constant"], transient=p["transient"], band=band)


def run(law, lag=p["lag"], **kw):
    return sa.simulate(vehicle, law, y, fs, lag=lag, **{"substeps": p["substeps"], **options, **kw})


def deviation_pct(a, b):
    return 100.0 * (np.asarray(a) / np.asarray(b) - 1.0)


lag_rows, convergence_rows, cross_rows, stationarity_rows = [], [], [], []
for name, family in FAMILY.items():
    thesis = read_thesis_table(snakemake.input[name])
    law = sa.semiactive_law(thesis[GAINS].to_numpy(), family, name=name)
    published = (thesis["rcp"].to_numpy(), thesis["dtl_n"].to_numpy(), thesis["sws_cm"].to_numpy())

    # the chosen lag: the check table
    start = time.perf_counter()
    res = run(law)
    log.info("%s: %d laws x %d profiles in %.3f s", name, len(thesis), y.shape[0], time.perf_counter() - start)
    active = evaluate(sa.always_on_model(vehicle, law, "none"), road, band)
    frame = thesis[["group", "no"] + GAINS].assign(
        rcp=res.metrics.rcp, dtl_n=res.metrics.dtl, sws_cm=res.metrics.sws_cm, off_fraction=res.off_fraction,
        rcp_spread_pct=100 * res.spread.rcp, dtl_spread_pct=100 * res.spread.dtl, sws_spread_pct=100 * res.spread.sws,
        rcp_active=active.rcp, dtl_active_n=active.dtl, sws_active_cm=active.sws_cm)
    write_csv(attach_thesis(frame, thesis, ["group", "no"], ["rcp", "dtl_n", "sws_cm"]), snakemake.output[name])

    # where the lag sits: every placement against the published values
    for lag in p["lags_compared"]:
        m = res if lag == p["lag"] else run(law, lag=lag)
        dev = [deviation_pct(a, b) for a, b in zip((m.metrics.rcp, m.metrics.dtl, m.metrics.sws_cm), published)]
        worst = np.max(np.abs(dev), axis=0)
        lag_rows.append({"table": name, "lag": lag,
                         "rcp_mean_pct": np.mean(dev[0]), "dtl_mean_pct": np.mean(dev[1]),
                         "sws_mean_pct": np.mean(dev[2]),
                         "rcp_worst_pct": np.max(np.abs(dev[0])), "dtl_worst_pct": np.max(np.abs(dev[1])),
                         "sws_worst_pct": np.max(np.abs(dev[2])),
                         "rows_within_4pct": int(np.sum(worst <= 4.0)), "off_fraction": np.mean(m.off_fraction)})
        log.info("%s lag %s: worst |dev| %.2f %%", name, lag, np.max(worst))

    # step convergence: every metric against the finest step
    runs = {}
    for sub in p["convergence_substeps"]:
        start = time.perf_counter()
        runs[sub] = (run(law, substeps=sub).metrics, time.perf_counter() - start)
    finest = runs[max(runs)][0]
    for sub, (m, seconds) in runs.items():
        convergence_rows.append({"table": name, "substeps": sub, "step_ms": 1000.0 / (fs * sub),
                                 **{f"{c}_change_pct": np.max(np.abs(deviation_pct(a, b))) for c, a, b in
                                    (("rcp", m.rcp, finest.rcp), ("dtl", m.dtl, finest.dtl),
                                     ("sws", m.sws, finest.sws))},
                                 "seconds": seconds})

    # a law that never switches off is linear: simulation against the frequency-domain evaluator
    for lag in p["lags_compared"]:
        sim = run(law, lag=lag, switching=False).metrics
        lin = evaluate(sa.always_on_model(vehicle, law, lag, p["time_constant"]), road, band)
        cross_rows.append({"table": name, "lag": lag, **{f"{c}_dev_pct": np.max(np.abs(deviation_pct(a, b))) for c, a, b in
                                                         (("rcp", sim.rcp, lin.rcp), ("dtl", sim.dtl, lin.dtl),
                                                          ("sws", sim.sws, lin.sws))}})

    # are the printed limited-state laws optima of the limited-state index? (the weights closest to making them
    # stationary, then the optimiser started from the printed law at those weights)
    if family != "full_state":
        for (_, row), gains in zip(thesis.iterrows(), thesis[GAINS].to_numpy(dtype=float)):
            q, relative_grad, _ = stationary_weights(vehicle, gains, snakemake.params.active["limited_form"],
                                                     alpha=snakemake.params.active["alpha"], speed=road.speed)
            record = {"table": name, "group": row["group"], "no": row["no"], "q1": q[0], "q2": q[1],
                      "relative_grad_max": np.max(np.abs(relative_grad))}
            try:
                law = quarter_car_limited_state(vehicle, *np.abs(q), snakemake.params.active["limited_form"], -gains,
                                                alpha=snakemake.params.active["alpha"], speed=road.speed,
                                                gtol=1e-6)
                record.update(optimum="converged", **{f"optimum_{k}": v for k, v in zip(GAINS, law.gains)},
                              optimum_gain_ratio=np.max(np.abs(law.gains / gains)))
            except QsuspError as exc:
                record.update(optimum=f"none: {type(exc).__name__}", **{f"optimum_{k}": np.nan for k in GAINS},
                              optimum_gain_ratio=np.nan)
            stationarity_rows.append(record)

write_csv(pd.DataFrame(stationarity_rows), snakemake.output.stationarity)
write_csv(pd.DataFrame(lag_rows), snakemake.output.lags)
convergence = pd.DataFrame(convergence_rows)
write_csv(convergence.drop(columns="seconds"), snakemake.output.convergence)
log.info("convergence timings (s): %s", convergence[["table", "substeps", "seconds"]].to_dict("records"))
write_csv(pd.DataFrame(cross_rows), snakemake.output.crosscheck)
