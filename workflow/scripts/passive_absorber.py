"""Section 4.3: least-DTL three-mass systems over absorber mass ratio, and the 2.5 cm comparison."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, three_mass, two_mass
from qsusp.search import absorber_start, absorber_sweep, optimal_absorber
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

# Comparison at the chosen working space: system 3 of Table 4.2 against the least-DTL absorber system,
# both as the search finds it (its SWS is the thesis's "same" 2.5 cm) and constrained to exactly the target SWS.
cmp = p["absorber_comparison"]
vehicle = QuarterCar(**vc).with_mass_ratio(cmp["mass_ratio"])
two = pd.read_csv(snakemake.input.table_4_2)
base = two[(two["group"] == "c") & (two["no"] == 3)].iloc[0]
seed = optima[(optima["mass_ratio"] == cmp["mass_ratio"]) & np.isclose(optima["absorber_ratio"], cmp["absorber_ratio"])]
ma = cmp["absorber_ratio"] * vehicle.wheel_mass
start = absorber_start(seed[["ks", "cs", "ka", "ca"]].iloc[0] if len(seed) else None, base["ks"], base["cs"], ma)
free = optimal_absorber(vehicle, ma, road, band, start)
fixed = optimal_absorber(vehicle, ma, road, band, start, sws_target=cmp["sws_cm"] / 100.0)
systems = [("two-mass, Table 4.2 system c3", base["rcp"], base["dtl_n"], base["sws_cm"], base["ks"], base["cs"], 0, 0)]
for label, d in (("three-mass, least DTL", free), (f"three-mass, least DTL at SWS {cmp['sws_cm']:g} cm", fixed)):
    systems.append((label, d.rcp, d.dtl, 100 * d.sws, d.ks, d.cs, d.ka, d.ca))
gain = pd.DataFrame(systems, columns=["system", "rcp", "dtl_n", "sws_cm", "ks", "cs", "ka", "ca"])
gain.insert(1, "absorber_ratio", [0.0, cmp["absorber_ratio"], cmp["absorber_ratio"]])
# Percentages relative to the improved system, the convention of Table 4.3 (NOTES: 9 % and 4 % come out so).
gain["rcp_gain_pct"] = 100 * (base["rcp"] - gain["rcp"]) / gain["rcp"]
published = read_thesis_table(snakemake.input.thesis_gain).iloc[0]
gain["rcp_gain_pct_thesis"] = [np.nan, published["rcp_gain_pct"], published["rcp_gain_pct"]]
gain["dtl_gain_pct"] = 100 * (base["dtl_n"] - gain["dtl_n"]) / gain["dtl_n"]
gain["dtl_gain_pct_thesis"] = [np.nan, published["dtl_gain_pct"], published["dtl_gain_pct"]]
write_csv(gain, snakemake.output.gain)

f = band.frequencies
models = [two_mass(vehicle, base["ks"], base["cs"]), three_mass(vehicle, free.ks, free.cs, ma, free.ka, free.ca)]
frames = [response_frame(f, frequency_response(m, f)[None], output_psd(m, road, f)[None],
                         pd.DataFrame({"system": [label]}))
          for m, label in zip(models, ["two-mass (Table 4.2, c3)", f"three-mass, ma/mw={cmp['absorber_ratio']:g}"])]
write_csv(pd.concat(frames, ignore_index=True), snakemake.output.responses)
