"""Section 2.4 example solutions: the full-state Riccati law, the initial limited-state estimate, and the
limited-state laws of the three measurement forms, printed against properly converged."""

import yaml

from qsusp import Band, QuarterCar, Road
from qsusp.io import script_logger, write_json
from qsusp.optimal_examples import section_2_4_examples

script_logger(snakemake.log[0])
cfg, vc = snakemake.params.active, snakemake.params.vehicle
thesis = yaml.safe_load(open(snakemake.input.thesis))
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
write_json(section_2_4_examples(vehicle, road, band, thesis, cfg), snakemake.output[0])
