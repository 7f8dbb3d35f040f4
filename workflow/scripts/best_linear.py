"""Best designs of Table 5.1, 5.2 or 7.1: for each row, the least-RCP law of the row's structure with the row's SWS
and at most its DTL, within the configured bounds (qsusp.search, SLSQP on the one linear evaluator)."""

from qsusp import Band, QuarterCar, Road
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import best_design_table, read_results_table, read_thesis_table, script_logger, write_csv
from qsusp.models import two_mass
from qsusp.search import (Targets, best_designs, corrections_for, dtl_floors, gain_bounds, linear_structure,
                          settings_from_config, table_problems)
from qsusp.slowactive import slow_active

log = script_logger(snakemake.log[0])
table = f"table_{snakemake.wildcards.t}"
best = snakemake.params.best
vehicle = QuarterCar(**snakemake.params.vehicle, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
thesis = read_thesis_table(snakemake.input.thesis)
family = read_results_table(snakemake.input.weight_family, finite=["sws_cm"], design_rows=True)
method, settings = settings_from_config(best["linear"])
slow = table == "table_7_1"
bounds = gain_bounds(GAINS, **best["bounds"]["slowactive" if slow else "active"])
problems, notes = table_problems(
    thesis, GAINS, lambda sws, dtl: Targets(sws, dtl, best["sws_rtol"], best["dtl_rtol"]),
    corrections_for(best["corrected_targets"], table), family, best["starts"]["spread"], best["starts"]["sigma"],
    best["starts"]["seed"], table=table)

if slow:  # each row has its own printed spring and damper: one structure per row
    filt = snakemake.params.filter
    structures = [linear_structure(lambda X, ks=row["ks"], cs=row["cs"]: slow_active(
        vehicle, ks, cs, X, filt["design_cutoff_hz"], filt["filter_damping"], name=f"{table} best design"), road, band)
        for _, row in thesis.iterrows()]
else:
    structures = [linear_structure(lambda X: two_mass(vehicle, gains=X, road_relative=table == "table_5_1",
                                                      name=f"{table} best design"), road, band)] * len(problems)
outcomes = [best_designs(structure, [problem], bounds, settings, method)[0]
            for structure, problem in zip(structures, problems)]
# where a row is not met: the least DTL its structure reaches at the row's SWS
floors = [dtl_floors(structure, [problem], bounds, settings, method)[0].dtl if not outcome.targets_met else float("nan")
          for structure, problem, outcome in zip(structures, problems, outcomes)]

for o in outcomes:
    log.info("%s: %s, RCP %.4f, DTL %.1f N, SWS %.4f cm, from %s, %d designs in %.2f s%s%s", o.name, o.status, o.rcp,
             o.dtl, 100 * o.sws, o.start, o.evaluations, o.seconds, f", on bound {o.on_bound}" if o.on_bound else "",
             f": {o.reason}" if o.reason else "")
frame = best_design_table(thesis, outcomes, notes, GAINS, fixed=["ks", "cs"] if slow else [], weight_family=family)
frame["dtl_floor_n"] = floors
write_csv(frame, snakemake.output[0])
