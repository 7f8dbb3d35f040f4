"""Tables 5.1 and 5.2, this project's own designs: for each published row, the weights (q1, q2) whose optimal
law has the row's SWS and DTL (a two-equation root find in log q), started from the nearest point of the sweep;
and Table 5.1 row a3 at its corrected DTL (the erratum in the config's ``best.corrected_targets``)."""

import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp.io import read_thesis_table, script_logger, write_csv, write_json
from qsusp.search import active_design_at, active_design_table, corrections_for

script_logger(snakemake.log[0])
vehicle = QuarterCar(**snakemake.params.vehicle, name="quarter car")
road, band, cfg = Road(**snakemake.params.road), Band(**snakemake.params.band), snakemake.params.active
for table, kind in (("table_5_1", "full"), ("table_5_2", "limited")):
    frame = active_design_table(vehicle, road, band, read_thesis_table(snakemake.input[table]), kind,
                                pd.read_csv(snakemake.input[f"sweep_{kind}"]), cfg, table)
    write_csv(frame, snakemake.output[table])

thesis, sweep = read_thesis_table(snakemake.input.table_5_1), pd.read_csv(snakemake.input.sweep_full)
units = {"sws_cm": "cm", "dtl_n": "N"}
notes = {f"table_5_1_{group}{no}_at_" + "_".join(f"{v:g}{units[c]}" for c, v in corrected.items()):
         active_design_at(vehicle, road, band, thesis, f"{group}{no}", sweep, cfg, **corrected)
         for (group, no), corrected in corrections_for(snakemake.params.corrected_targets, "table_5_1").items()}
write_json(notes, snakemake.output.notes)
