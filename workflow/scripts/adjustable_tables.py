"""Appendix: Tables A.1 and A.2, the standard vehicle's damping, Fig A.8's optima and the adjustment strategies.

Uses the configured appendix vehicle and band (identified by adjustable_identify; replaceable in config).
"""

from qsusp.adjustable import appendix_setup, appendix_tables
from qsusp.io import attach_thesis, read_thesis_table, script_logger, write_csv, write_json

log = script_logger(snakemake.log[0])
p, inp, out = snakemake.params.adjustable, snakemake.input, snakemake.output
a1 = read_thesis_table(inp.table_a_1)
tables = appendix_tables(appendix_setup(p), p, a1, read_thesis_table(inp.table_a_2),
                         read_thesis_table(inp.best_damping), read_thesis_table(inp.strategy), log)
write_csv(attach_thesis(tables.table_a_1, a1, ["group", "no"], ["rcp", "dtl_n", "cs"]), out.table_a_1)
write_csv(tables.table_a_2, out.table_a_2)
write_csv(tables.best_damping, out.best_damping)
write_csv(tables.strategy, out.strategy)
write_json(tables.summary, out.summary)
log.info("tables and strategies done")
