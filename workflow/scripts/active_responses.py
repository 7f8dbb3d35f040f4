"""Figs 5.3-5.8 data: frequency responses and output PSDs of each group's systems, for the published laws and
this project's converged designs."""

import pandas as pd

from qsusp import Band, QuarterCar, Road, two_mass
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import response_frame, script_logger, write_csv
from qsusp.linear import frequency_response, output_psd

log = script_logger(snakemake.log[0])
vc = snakemake.params.vehicle
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
f = band.frequencies
frames = []
for table, road_relative in (("table_5_1", True), ("table_5_2", False)):
    designs = pd.read_csv(snakemake.input[table])
    for law, columns in (("thesis", [f"{g}_thesis" for g in GAINS]), ("converged", GAINS)):
        chosen = designs[designs[columns].notna().all(axis=1)]
        if law == "converged":
            chosen = chosen[chosen["targets_met"]]
        model = two_mass(vehicle, gains=chosen[columns].to_numpy(float), road_relative=road_relative,
                         name=f"{table} {law} laws")
        systems = chosen[["group", "no"]].assign(table=table, law=law).reset_index(drop=True)
        frames.append(response_frame(f, frequency_response(model, f), output_psd(model, road, f), systems))
        log.info("%s: %d %s laws", table, len(chosen), law)
write_csv(pd.concat(frames, ignore_index=True), snakemake.output[0])
