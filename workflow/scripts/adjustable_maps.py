"""Appendix maps: Figs A.2-A.7 (performance over stiffness and damping, and along SWS = 4 cm) and Fig A.8 data."""

import numpy as np
import pandas as pd

from qsusp import damping_coefficient, evaluate, two_mass
from qsusp.adjustable import appendix_setup
from qsusp.search import cs_for_sws
from qsusp.io import script_logger, write_csv

log = script_logger(snakemake.log[0])
p = snakemake.params.adjustable
setup = appendix_setup(p)
vehicle, band, roads, limit = setup.vehicle, setup.band, setup.roads, setup.sws_limit
mb = vehicle.body_mass
ks = np.geomspace(p["map_ks"]["min"], p["map_ks"]["max"], p["map_ks"]["points"])
gammas = np.asarray(p["map_gammas"], dtype=float)
KS, G = np.meshgrid(ks, gammas, indexing="ij")
CS = damping_coefficient(G, KS, mb)
frames, along = [], []
for condition, road in roads.items():
    m = evaluate(two_mass(vehicle, KS, CS, name=f"appendix map ({condition})"), road, band)
    frames.append(pd.DataFrame({"condition": condition, "ks": KS.ravel(), "gamma": G.ravel(), "cs": CS.ravel(),
                                "fn_hz": np.sqrt(KS.ravel() / mb) / (2 * np.pi), "rcp": m.rcp.ravel(),
                                "dtl_n": m.dtl.ravel(), "sws_cm": m.sws_cm.ravel()}))
    cs4 = np.array([cs_for_sws(vehicle, k, limit, road, band, cs_range=setup.cs_bracket) for k in ks])
    m4 = evaluate(two_mass(vehicle, ks, cs4), road, band)
    along.append(pd.DataFrame({"condition": condition, "ks": ks, "cs": cs4, "fn_hz": np.sqrt(ks / mb) / (2 * np.pi),
                               "gamma": cs4 / (2 * np.sqrt(ks * mb)), "rcp": m4.rcp, "dtl_n": m4.dtl, "sws_cm": m4.sws_cm}))
    log.info("condition %s mapped", condition)
write_csv(pd.concat(frames, ignore_index=True), snakemake.output.map)
write_csv(pd.concat(along, ignore_index=True), snakemake.output.sws_limit)

d = p["damping_range"]
cs = np.geomspace(d["min"], d["max"], d["points"])
stiff = np.asarray(p["switch_stiffnesses"], dtype=float)
K8, C8 = np.meshgrid(stiff, cs, indexing="ij")
rows = []
for condition, road in roads.items():
    m = evaluate(two_mass(vehicle, K8, C8, name=f"Fig A.8 ({condition})"), road, band)
    rows.append(pd.DataFrame({"condition": condition, "ks": K8.ravel(), "cs": C8.ravel(), "rcp": m.rcp.ravel(),
                              "dtl_n": m.dtl.ravel(), "sws_cm": m.sws_cm.ravel()}))
write_csv(pd.concat(rows, ignore_index=True), snakemake.output.fig_a_8)
