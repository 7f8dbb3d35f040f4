"""Figs 5.1 and 5.2 data: optimal full- and limited-state laws over a log-spaced grid of weights (q1, q2)."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp.optimal import active_sweep
from qsusp.io import script_logger, write_csv

log = script_logger(snakemake.log[0])
cfg, vc = snakemake.params.active, snakemake.params.vehicle
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
grid = {k: np.geomspace(v["min"], v["max"], v["points"]) for k, v in cfg["sweep"].items()}
q2_descending = grid["q2"][::-1]  # warm starts run from stiff (small SWS) to soft laws

for kind in ("full", "limited"):
    s = active_sweep(vehicle, road, band, grid["q1"], q2_descending, kind=kind, form=cfg["limited_form"],
                     alpha=cfg["alpha"], noise_intensity=cfg["noise_intensity"], gtol=cfg["gtol"])
    frame = pd.DataFrame({
        "q1": s["q1"].ravel(), "q2": s["q2"].ravel(), "ok": s["ok"].ravel(),
        **{f"k{i + 1}": s["gains"][..., i].ravel() for i in range(4)},
        "J": s["J"].ravel(), "rcp": s["rcp"].ravel(), "dtl_n": s["dtl"].ravel(), "sws_cm": 100 * s["sws"].ravel(),
    })
    write_csv(frame, snakemake.output[kind])
    log.info("%s-state sweep: %d of %d weight pairs have a converged, stable optimum", kind, s["ok"].sum(), s["ok"].size)
