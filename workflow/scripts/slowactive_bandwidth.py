"""Figs 7.3-7.5: optimal slow-active laws against the actuator cut-off for each Ks and damping ratio, all under the
one performance index of the first slow-active system of section 7.3 (so that the Ks = 16000 N/m, gamma = 0.2 curve
passes through it at 4 Hz). fc = 0 is the passive system; each fc's search starts from the previous optimum."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, damping_coefficient, evaluate, two_mass
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import script_logger, write_csv
from qsusp.slowactive import law_settings, optimal_laws_over_cutoff, slow_active

log = script_logger(snakemake.log[0])
cfg, vc, rd = snakemake.params.slowactive, snakemake.params.vehicle, snakemake.params.road
vehicle = QuarterCar(**vc, name="quarter car")
road, band = Road(**rd), Band(**snakemake.params.band)
law_options = law_settings(cfg, rd)

comparison = pd.read_csv(snakemake.input.comparison)
index = comparison[comparison["system"] == "slow-active 1"].iloc[0]
weights = (float(index["q1"]), float(index["q2"]), float(index["q3"]))
log.info("weights of the bandwidth study (those of slow-active 1): %s", weights)

cutoffs = np.asarray(cfg["bandwidth"]["cutoffs_hz"], float)
active = cutoffs[cutoffs > 0]
rows = []
for ks in cfg["bandwidth"]["stiffnesses"]:
    for gamma in cfg["bandwidth"]["gammas"]:
        cs = float(damping_coefficient(gamma, ks, vehicle.body_mass))
        laws = optimal_laws_over_cutoff(vehicle, ks, cs, active, weights, **law_options)
        gains = np.array([law.gains for law in laws])
        m = evaluate(slow_active(vehicle, ks, cs, gains, active, cfg["filter_damping"],
                                 name=f"slow-active Ks={ks:g} gamma={gamma:g}"), road, band)
        p = evaluate(two_mass(vehicle, ks, cs), road, band)
        if np.any(cutoffs == 0):
            rows.append({"ks": ks, "gamma": gamma, "cs": cs, "fc_hz": 0.0, "rcp": float(p.rcp), "dtl_n": float(p.dtl),
                         "sws_cm": float(p.sws_cm), **dict.fromkeys(GAINS, 0.0), "converged": True,
                         "relative_grad": 0.0})
        for i, law in enumerate(laws):
            rows.append({"ks": ks, "gamma": gamma, "cs": cs, "fc_hz": law.fc, "rcp": m.rcp[i], "dtl_n": m.dtl[i],
                         "sws_cm": m.sws_cm[i], **dict(zip(GAINS, law.gains)), "converged": law.converged,
                         "relative_grad": law.relative_grad})
        log.info("Ks=%g gamma=%g: %d cut-offs, %d converged", ks, gamma, len(laws), sum(l.converged for l in laws))
frame = pd.DataFrame(rows).assign(q1=weights[0], q2=weights[1], q3=weights[2])
write_csv(frame, snakemake.output[0])
