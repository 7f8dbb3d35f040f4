"""Best designs of Table 6.1, 6.2 or 6.3: for each row, the least-RCP semi-active law of the table's family with the
row's SWS and at most its DTL (the published law's DTL as simulated where it differs from the print), within the
configured bounds, simulated on the chapter-3 road profiles (qsusp.search, batched trust-region surrogate; every row
and start of the table in one simulation per iteration)."""

import pandas as pd

from qsusp import Band, QuarterCar
from qsusp import semiactive as sa
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import read_results_table, read_thesis_table, script_logger, write_csv
from qsusp.parallel import use_threads
from qsusp.search import gain_bounds, semiactive_best_table, settings_from_config

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
table, best = f"table_6_{snakemake.wildcards.n}", snakemake.params.best
y, fs = sa.profile_arrays(pd.read_csv(snakemake.input.profiles))
thesis = read_thesis_table(snakemake.input.thesis)
weight_family = read_results_table(snakemake.input.weight_family, finite=["sws_cm"], design_rows=True)
method, settings = settings_from_config(best["semiactive"])
frame = semiactive_best_table(QuarterCar(**snakemake.params.vehicle, name="quarter car"), sa.TABLE_FAMILIES[table], y,
                              fs, thesis, weight_family, best, table, gain_bounds(GAINS, **best["bounds"]["active"]),
                              settings, method, GAINS, dict(snakemake.params.simulation, band=Band(**snakemake.params.band)))
write_csv(frame, snakemake.output[0])
log.info("%s", sa.kernel_summary())  # loaded from the cache semiactive_kernel filled, not compiled
