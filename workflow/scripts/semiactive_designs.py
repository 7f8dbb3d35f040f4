"""Own designs for one of Tables 6.1-6.3: for each row, the parent active law (weights q1, q2) whose
semi-active version meets the row's SWS and DTL; its gains and RCP beside the thesis's."""

import pandas as pd

from qsusp import Band, QuarterCar
from qsusp import semiactive as sa
from qsusp.io import read_thesis_table, script_logger, write_csv
from qsusp.parallel import use_threads
from qsusp.search import semiactive_design_table

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
p, act, n = snakemake.params.semiactive, snakemake.params.active, snakemake.wildcards.n
y, fs = sa.profile_arrays(pd.read_csv(snakemake.input.profiles))
family = sa.TABLE_FAMILIES[f"table_6_{n}"]
sweep = pd.read_csv(snakemake.input.sweep)
simulation = sa.simulation_settings(p, Band(**snakemake.params.band))
frame = semiactive_design_table(QuarterCar(**snakemake.params.vehicle), family, y, fs,
                                read_thesis_table(snakemake.input.thesis), sweep[sweep["family"] == family],
                                f"Table 6.{n}", speed=snakemake.params.road["speed"], form=act["limited_form"],
                                alpha=act["alpha"], noise_intensity=act["noise_intensity"], design=p["design"],
                                simulation=simulation)
write_csv(frame, snakemake.output[0])
log.info("%s", sa.kernel_summary())  # loaded from the cache semiactive_kernel filled, not compiled
