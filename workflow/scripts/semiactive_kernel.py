"""The semi-active simulator's compiled kernel, compiled once per study (or loaded from numba's cache) before any
simulating job starts, so that those jobs load it instead of each compiling it side by side; its record (numba's
version, the one signature, the cache) is what the rule writes."""

from qsusp import semiactive as sa
from qsusp.io import script_logger, write_json

log = script_logger(snakemake.log[0])
record = sa.compile_kernel()
log.info("%s", sa.kernel_summary())
write_json(record, snakemake.output[0])
