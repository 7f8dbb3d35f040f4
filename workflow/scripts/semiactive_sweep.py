"""Figs 6.1-6.3 data: every law of the active weight sweeps (Figs 5.1, 5.2) simulated as a semi-active law."""

import time

import pandas as pd

from qsusp import Band, QuarterCar
from qsusp import semiactive as sa
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import script_logger, write_csv
from qsusp.parallel import use_threads

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
p = snakemake.params.semiactive
vehicle = QuarterCar(**snakemake.params.vehicle)
y, fs = sa.profile_arrays(pd.read_csv(snakemake.input.profiles))
PARENT = {"full_state": "sweep_full", "limited_state": "sweep_limited", "limited_state_damper": "sweep_limited"}
frames = []
for family, parent in PARENT.items():
    sweep = pd.read_csv(snakemake.input[parent])
    sweep = sweep[sweep["ok"].astype(bool)].reset_index(drop=True)
    start = time.perf_counter()
    res = sa.simulate(vehicle, sa.semiactive_law(sweep[GAINS].to_numpy(), family, name=family), y, fs, lag=p["lag"],
                      time_constant=p["time_constant"], substeps=p["substeps"], transient=p["transient"],
                      band=Band(**snakemake.params.band))
    log.info("%s: %d laws x %d profiles in %.2f s", family, len(sweep), y.shape[0], time.perf_counter() - start)
    frames.append(pd.DataFrame({
        "family": family, "q1": sweep["q1"], "q2": sweep["q2"], **{k: sweep[k] for k in GAINS},
        "rcp": res.metrics.rcp, "dtl_n": res.metrics.dtl, "sws_cm": res.metrics.sws_cm,
        "off_fraction": res.off_fraction, "rcp_spread_pct": 100 * res.spread.rcp,
        "active_rcp": sweep["rcp"], "active_dtl_n": sweep["dtl_n"], "active_sws_cm": sweep["sws_cm"],
    }))
write_csv(pd.concat(frames, ignore_index=True), snakemake.output[0])
log.info("%s", sa.kernel_summary())  # loaded from the cache semiactive_kernel filled, not compiled
