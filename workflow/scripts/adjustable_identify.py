"""Appendix: identify the lost base vehicle (mb, mw, Kt, Ct) of Fig A.1 from Table A.1 and the text's hints
(qsusp.identification.identify_appendix_vehicle: a weighted least-squares fit for each candidate band, the band of
least cost selected)."""

from qsusp.identification import identify_appendix_vehicle
from qsusp.io import read_thesis_table, script_logger, write_csv, write_json

script_logger(snakemake.log[0])
identified = identify_appendix_vehicle(snakemake.params.adjustable, read_thesis_table(snakemake.input.table_a_1))
write_csv(identified.candidates, snakemake.output.candidates)
write_csv(identified.residuals, snakemake.output.residuals)
write_json(identified.record, snakemake.output.vehicle)
