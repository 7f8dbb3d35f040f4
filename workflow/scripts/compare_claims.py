"""Chapters 8 and 9: each quantitative claim as a row of tables/claims.csv, decided from the chapters' outputs."""

from qsusp import QuarterCar
from qsusp.compare import claims_frame, evaluate_claims
from qsusp.io import read_results_table, script_logger, write_csv

log = script_logger(snakemake.log[0])
results = {name: read_results_table(path, design_rows=name.startswith("table_"))
           for name, path in snakemake.input.items()}
# best-design tables: only the rows that meet their targets are designs
results.update({name: results[name][results[name]["targets_met"].astype(bool)] for name in snakemake.params.met_only})
vc = snakemake.params.vehicle
vehicle = QuarterCar(**vc, name="chapters 4-7 vehicle")
claims = evaluate_claims(results, snakemake.params.claims, vehicle)
frame = claims_frame(claims)
write_csv(frame, snakemake.output[0])
log.info("%d claims, %d hold", len(frame), int(frame["holds"].sum()))
