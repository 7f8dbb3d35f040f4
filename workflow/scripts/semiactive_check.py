"""Tables 6.1-6.3 simulated from their printed gains, the lag-placement comparison, the step
convergence and the always-on cross-check against the frequency-domain evaluator (qsusp.semiactive_checks)."""

import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp import semiactive as sa
from qsusp.io import read_thesis_table, script_logger, write_csv
from qsusp.parallel import use_threads
from qsusp.semiactive_checks import semiactive_checks

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
p, act = snakemake.params.semiactive, snakemake.params.active
y, fs = sa.profile_arrays(pd.read_csv(snakemake.input.profiles))
published = {name: read_thesis_table(snakemake.input[name]) for name in sa.TABLE_FAMILIES}
checks = semiactive_checks(QuarterCar(**snakemake.params.vehicle), published, y, fs, Road(**snakemake.params.road),
                           Band(**snakemake.params.band), p, act["limited_form"], act["alpha"],
                           act["noise_intensity"], p["design"]["parent_gtol"])
for name, frame in checks.tables.items():
    write_csv(frame, snakemake.output[name])
write_csv(checks.stationarity, snakemake.output.stationarity)
write_csv(checks.lags, snakemake.output.lags)
write_csv(checks.convergence.drop(columns="seconds"), snakemake.output.convergence)
log.info("convergence timings (s): %s", checks.convergence[["table", "substeps", "seconds"]].to_dict("records"))
write_csv(checks.crosscheck, snakemake.output.crosscheck)
log.info("%s", sa.kernel_summary())  # loaded from the cache semiactive_kernel filled, not compiled
