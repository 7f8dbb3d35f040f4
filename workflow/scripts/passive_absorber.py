"""Section 4.3: least-DTL three-mass systems over absorber mass ratio, and the 2.5 cm comparison."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road
from qsusp.search import absorber_comparison, absorber_sweep
from qsusp.io import read_thesis_table, response_frame, script_logger, write_csv
from qsusp.linear import frequency_response, output_psd

log = script_logger(snakemake.log[0])
p = snakemake.params.passive
vc = snakemake.params.vehicle
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
FITTED = ["rcp", "dtl_n", "sws_cm", "ks", "cs", "ka", "ca"]


def row(design, ratio, absorber_ratio):
    return {"mass_ratio": ratio, "absorber_ratio": absorber_ratio, "ks": design.ks, "cs": design.cs,
            "ka": design.ka, "ca": design.ca, "rcp": design.rcp, "dtl_n": design.dtl, "sws_cm": 100 * design.sws,
            "converged": design.converged}


rows = [row(design, ratio, absorber_ratio) for ratio in p["mass_ratios"]
        for absorber_ratio, design in absorber_sweep(QuarterCar(**vc).with_mass_ratio(ratio), p["absorber_ratios"],
                                                     road, band, log)]
optima = pd.DataFrame(rows)
# The thesis smoothed its search results with cubic least-squares fits (flat DTL near the minimum).
for ratio, group in optima.groupby("mass_ratio"):
    for column in FITTED:
        fit = np.polynomial.Polynomial.fit(group["absorber_ratio"], group[column], 3)
        optima.loc[group.index, f"{column}_fit"] = fit(group["absorber_ratio"])
write_csv(optima, snakemake.output.optima)

# Comparison at the chosen working space: system 3 of Table 4.2 against the least-DTL absorber system.
cmp = p["absorber_comparison"]
vehicle = QuarterCar(**vc).with_mass_ratio(cmp["mass_ratio"])
two = pd.read_csv(snakemake.input.table_4_2)
gain, models, labels = absorber_comparison(vehicle, two[(two["group"] == "c") & (two["no"] == 3)].iloc[0], optima, cmp,
                                           read_thesis_table(snakemake.input.thesis_gain).iloc[0], road, band)
write_csv(gain, snakemake.output.gain)
f = band.frequencies
write_csv(pd.concat([response_frame(f, frequency_response(m, f)[None], output_psd(m, road, f)[None],
                                    pd.DataFrame({"system": [label]})) for m, label in zip(models, labels)],
                    ignore_index=True), snakemake.output.responses)
