"""Tables 4.1-4.3: for each group's SWS target and gamma, the fn meeting the target (root finding)."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar, Road, damping_coefficient, evaluate, spring_stiffness, two_mass
from qsusp.search import fn_for_sws
from qsusp.io import attach_thesis, read_thesis_table, response_frame, script_logger, write_csv
from qsusp.linear import frequency_response, output_psd

log = script_logger(snakemake.log[0])
p = snakemake.params.passive
vc = snakemake.params.vehicle
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
mb = vc["body_mass"]
COLUMNS = ["sws_cm", "rcp", "dtl_n", "fn_hz"]
reproduced, responses = {}, []
for table, ratio in zip(("table_4_1", "table_4_2"), p["mass_ratios"]):
    thesis = read_thesis_table(snakemake.input[table])
    vehicle = QuarterCar(**vc).with_mass_ratio(ratio)
    fn = np.array([fn_for_sws(vehicle, g, s / 100.0, road, band, fn_range=p["fn_bracket_hz"])
                   for g, s in zip(thesis["gamma"], thesis["sws_cm"])])
    ks = spring_stiffness(fn, mb)
    cs = damping_coefficient(thesis["gamma"].to_numpy(), ks, mb)
    model = two_mass(vehicle, ks, cs, name=vehicle.name)
    metrics = evaluate(model, road, band)
    frame = pd.DataFrame({"group": thesis["group"], "no": thesis["no"], "sws_cm": metrics.sws_cm, "rcp": metrics.rcp,
                          "dtl_n": metrics.dtl, "fn_hz": fn, "gamma": thesis["gamma"], "ks": ks, "cs": cs})
    reproduced[table] = frame
    out = attach_thesis(frame, thesis, ["group", "no"], COLUMNS)
    write_csv(out, snakemake.output[table])
    worst = max(np.max(np.abs(out[c] / out[f"{c}_thesis"] - 1)) for c in ("rcp", "dtl_n", "fn_hz"))
    log.info("%s: worst relative deviation of rcp, dtl_n, fn_hz %.3f %%", table, 100 * worst)
    shown = frame["no"].isin([1, 3, 5]).to_numpy()
    f = band.frequencies
    systems = frame.loc[shown, ["group", "no"]].assign(mass_ratio=ratio).reset_index(drop=True)
    sub = two_mass(vehicle, ks[shown], cs[shown], name=vehicle.name)
    responses.append(response_frame(f, frequency_response(sub, f), output_psd(sub, road, f), systems))
write_csv(pd.concat(responses, ignore_index=True), snakemake.output.responses)

# Table 4.3: the improvement from mass ratio 0.2 to 0.125, relative to the 0.125 system (the thesis's convention,
# found from its numbers: row a1 RCP (1.9549 - 1.7854) / 1.7854 = 9.5 %).
heavy, light = reproduced["table_4_1"], reproduced["table_4_2"]
change = pd.DataFrame({
    "group": heavy["group"], "no": heavy["no"],
    "rcp_pct": 100 * (heavy["rcp"] - light["rcp"]) / light["rcp"],
    "dtl_pct": 100 * (heavy["dtl_n"] - light["dtl_n"]) / light["dtl_n"],
    "fn_pct": 100 * (light["fn_hz"] - heavy["fn_hz"]) / light["fn_hz"],
    "gamma": heavy["gamma"],
})
write_csv(attach_thesis(change, read_thesis_table(snakemake.input.table_4_3), ["group", "no"],
                        ["rcp_pct", "dtl_pct", "fn_pct"]), snakemake.output.table_4_3)
