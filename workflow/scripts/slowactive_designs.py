"""Table 7.1, own designs: for each row's Ks and Cs, the weights (q1, q2; q3 fixed) whose optimal 4 Hz law meets the
row's SWS and DTL (or, where no optimal law meets both, its SWS with the DTL nearest to the row's)."""

from qsusp import Band, QuarterCar, Road
from qsusp.io import read_thesis_table, script_logger, write_csv
from qsusp.search import slowactive_design_table, slowactive_search_settings

script_logger(snakemake.log[0])
cfg, rd = snakemake.params.slowactive, snakemake.params.road
frame = slowactive_design_table(QuarterCar(**snakemake.params.vehicle, name="quarter car"),
                                read_thesis_table(snakemake.input.table_7_1), cfg["design_cutoff_hz"], Road(**rd),
                                Band(**snakemake.params.band), slowactive_search_settings(cfg, rd))
write_csv(frame, snakemake.output[0])
