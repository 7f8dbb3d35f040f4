"""Chapter 8: every system of the chapters' own-design tables in one table (type, group, RCP, DTL, SWS, on target)."""

from qsusp.compare import SYSTEM_TABLES, collect_systems
from qsusp.io import read_results_table, script_logger, write_csv

log = script_logger(snakemake.log[0])
tables = {name: read_results_table(snakemake.input[name], finite=["sws_cm"], design_rows=True) for name in SYSTEM_TABLES}
# best-design tables: only the rows that meet their targets are designs
tables.update({name: tables[name][tables[name]["targets_met"].astype(bool)] for name in snakemake.params.met_only})
systems = collect_systems(tables, snakemake.params.sws_tol)
write_csv(systems, snakemake.output[0])
log.info("%d systems, %d on target", len(systems), int(systems["on_target"].sum()))
