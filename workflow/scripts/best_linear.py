"""Best designs of Table 5.1, 5.2 or 7.1: for each row, the least-RCP law of the row's structure with the row's SWS
and at most its DTL, within the configured bounds (qsusp.search, SLSQP on the one linear evaluator)."""

from qsusp import Band, QuarterCar, Road
from qsusp.io import GAIN_COLUMNS as GAINS
from qsusp.io import read_results_table, read_thesis_table, script_logger, write_csv
from qsusp.models import two_mass
from qsusp.search import best_problems, best_table, gain_bounds, linear_structure, published_metrics, settings_from_config
from qsusp.slowactive import slow_active

script_logger(snakemake.log[0])
table, best, filt = f"table_{snakemake.wildcards.t}", snakemake.params.best, snakemake.params.filter
vehicle = QuarterCar(**snakemake.params.vehicle, name="quarter car")
road, band = Road(**snakemake.params.road), Band(**snakemake.params.band)
thesis, family = read_thesis_table(snakemake.input.thesis), read_results_table(snakemake.input.weight_family, finite=["sws_cm"], design_rows=True)
slow = table == "table_7_1"
if slow:  # each row has its own printed spring and damper: one structure per row
    structures = [linear_structure(lambda X, ks=row["ks"], cs=row["cs"]: slow_active(
        vehicle, ks, cs, X, filt["design_cutoff_hz"], filt["filter_damping"], name=f"{table} best design"), road, band)
        for _, row in thesis.iterrows()]
else:
    structures = [linear_structure(lambda X: two_mass(vehicle, gains=X, road_relative=table == "table_5_1",
                                                      name=f"{table} best design"), road, band)] * len(thesis)
published = published_metrics(structures, thesis[list(GAINS)].to_numpy(float))
problems, notes = best_problems(thesis, family, best, table, published=published)
method, settings = settings_from_config(best["linear"])
bounds = gain_bounds(GAINS, **best["bounds"]["slowactive" if slow else "active"])
frame, _ = best_table(thesis, problems, notes, structures, bounds, settings, method, GAINS, weight_family=family,
                      fixed=["ks", "cs"] if slow else [], dominance_rtol=best["dominance_rtol"], published=published)
write_csv(frame, snakemake.output[0])
