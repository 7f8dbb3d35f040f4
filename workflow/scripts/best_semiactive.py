"""Best designs of Table 6.1, 6.2 or 6.3: for each row, the least-RCP semi-active law of the table's family with the
row's SWS and at most its DTL, within the configured bounds, simulated on the chapter-3 road profiles (qsusp.search,
batched trust-region surrogate; every row and start of the table in one simulation per iteration)."""

import numpy as np
import pandas as pd

from qsusp import Band, QuarterCar
from qsusp import semiactive as sa
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import best_design_table, read_thesis_table, script_logger, write_csv
from qsusp.search import (Targets, best_designs, corrections_for, dominates, dtl_floor_bound, dtl_floors,
                          ensemble_ci_pct, gain_bounds, settings_from_config, table_problems)

log = script_logger(snakemake.log[0])
table = f"table_6_{snakemake.wildcards.n}"
best, simulation = snakemake.params.best, dict(snakemake.params.simulation)
vehicle = QuarterCar(**snakemake.params.vehicle, name="quarter car")
band = Band(**snakemake.params.band)
y, fs = sa.profile_arrays(pd.read_csv(snakemake.input.profiles))
family = sa.TABLE_FAMILIES[table]
thesis = read_thesis_table(snakemake.input.thesis)
weight_family = pd.read_csv(snakemake.input.weight_family)
method, settings = settings_from_config(best["semiactive"])
bounds = gain_bounds(GAINS, **best["bounds"]["active"])
structure = sa.law_structure(vehicle, family, y, fs, band=band, **simulation)
# The published laws in this simulator: where one simulates at another DTL than printed (beyond the print's 1 N),
# that is the row's DTL target (the fair comparison is in one simulator; the printed value comes from the thesis's
# own simulation), so that a best design meeting it dominates the published law as simulated.
published = structure(thesis[GAINS].to_numpy(float))
corrections, simulated_rows = corrections_for(best["corrected_targets"], table), set()
for k, (_, row) in enumerate(thesis.iterrows()):
    key = (row["group"], int(row["no"]))
    if abs(published.dtl[k] - corrections.get(key, {}).get("dtl_n", row["dtl_n"])) > 0.5:
        corrections[key] = corrections.get(key, {}) | {"dtl_n": round(float(published.dtl[k]), 1)}
        simulated_rows.add(key)
problems, notes = table_problems(
    thesis, GAINS, lambda sws, dtl: Targets(sws, dtl, best["sws_rtol"], best["dtl_rtol"]),
    corrections, weight_family, best["starts"]["spread"], best["starts"]["sigma"], best["starts"]["seed"], table=table)
notes = [note.replace("(errata)", "(the published law as simulated here)")
         if (row["group"], int(row["no"])) in simulated_rows else note for note, (_, row) in zip(notes, thesis.iterrows())]
outcomes = best_designs(structure, problems, bounds, settings, method)
# where a row is not met: the least DTL the family reaches at the row's SWS (all such rows in one search), and
# never above a design of the table at that working space (every searched design is one the family reaches)
unmet = [k for k, o in enumerate(outcomes) if not o.targets_met]
floors = np.full(len(outcomes), np.nan)
if unmet:
    floors[unmet] = [o.dtl for o in dtl_floors(structure, [problems[k] for k in unmet], bounds, settings, method)]
    floors = dtl_floor_bound(floors, outcomes, problems)

# the chosen laws once more, for their ensemble confidence intervals and off fractions
gains = np.array([[o.parameters[g] for g in GAINS] for o in outcomes])
found = np.all(np.isfinite(gains), axis=1)
ci, off = np.full(len(outcomes), np.nan), np.full(len(outcomes), np.nan)
if found.any():
    result = sa.simulate(vehicle, sa.semiactive_law(gains[found], family), y, fs, band=band, **simulation)
    ci[found] = ensemble_ci_pct(result.ensemble.rcp, best["confidence"])
    off[found] = result.off_fraction
for o in outcomes:
    log.info("%s: %s, RCP %.4f, DTL %.1f N, SWS %.4f cm, from %s, %d designs in %.2f s%s%s", o.name, o.status, o.rcp,
             o.dtl, 100 * o.sws, o.start, o.evaluations, o.seconds, f", on bound {o.on_bound}" if o.on_bound else "",
             f": {o.reason}" if o.reason else "")
frame = best_design_table(thesis, outcomes, notes, GAINS, weight_family=weight_family)
frame.insert(frame.columns.get_loc("seconds") + 1, "rcp_ci_pct", ci)
frame.insert(frame.columns.get_loc("rcp_ci_pct") + 1, "off_fraction", off)
frame["dtl_floor_n"] = floors
# Dominance over the published law as simulated: SWS at the row's target, DTL and RCP no higher (within 0.5 %).
frame["rcp_published_sim"], frame["dtl_published_sim_n"] = published.rcp, published.dtl
frame["sws_published_sim_cm"] = 100 * published.sws
frame["dominates_published"] = dominates(outcomes, published, best["dominance_rtol"])
write_csv(frame, snakemake.output[0])
