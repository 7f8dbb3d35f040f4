"""The physical bounds of the best-design searches, as a table for the report."""

import pandas as pd

from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import script_logger, write_csv
from qsusp.search import gain_bounds

log = script_logger(snakemake.log[0])
UNITS = {"active": ("N/m", "N/m", "N s/m", "N s/m"), "slowactive": ("-", "-", "s", "s")}
TABLES = {"active": "5.1, 5.2, 6.1, 6.2, 6.3", "slowactive": "7.1"}
rows = []
for kind, limits in snakemake.params.bounds.items():
    b = gain_bounds(GAINS, **limits)
    rows += [{"laws": kind, "tables": TABLES[kind], "parameter": name, "lower": lo, "upper": hi, "unit": unit}
             for name, lo, hi, unit in zip(b.names, b.lower, b.upper, UNITS[kind])]
write_csv(pd.DataFrame(rows), snakemake.output[0])
log.info("wrote %d bounds", len(rows))
