"""Maps of two-mass passive performance over fn and gamma for each mass ratio (Figs 4.2, 4.3)."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, damping_coefficient, evaluate, spring_stiffness, two_mass
from qsusp.io import write_csv

p = snakemake.params.passive
vehicle_config = snakemake.params.vehicle
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
mb = vehicle_config["body_mass"]
fn = np.geomspace(p["map_fn_hz"]["min"], p["map_fn_hz"]["max"], p["map_fn_hz"]["points"])
gamma = np.asarray(p["map_gammas"], dtype=float)
frames = []
for ratio in p["mass_ratios"]:
    vehicle = QuarterCar(**vehicle_config).with_mass_ratio(ratio)
    fn_grid, gamma_grid = np.meshgrid(fn, gamma, indexing="ij")
    ks = spring_stiffness(fn_grid, mb)
    cs = damping_coefficient(gamma_grid, ks, mb)
    metrics = evaluate(two_mass(vehicle, ks, cs, name=vehicle.name), road, band)
    frames.append(pd.DataFrame({
        "mass_ratio": ratio, "fn_hz": fn_grid.ravel(), "gamma": gamma_grid.ravel(), "ks": ks.ravel(),
        "cs": cs.ravel(), "rcp": metrics.rcp.ravel(), "dtl_n": metrics.dtl.ravel(), "sws_cm": metrics.sws_cm.ravel(),
    }))
write_csv(pd.concat(frames, ignore_index=True), snakemake.output[0])
