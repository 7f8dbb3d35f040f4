"""Model diagrams (Figs 2.1, 4.1, 4.12, 7.1, A.1) from the run's config and results: the rule's outputs say which."""

import json

import pandas as pd

from qsusp import QuarterCar, Road, damping_coefficient
from qsusp.diagrams import (absorber_diagram, active_diagram, appendix_diagram, diagram_labels, draw_model,
                            passive_diagram, slow_active_diagram)
from qsusp.io import script_logger
from qsusp.plotting import save_figure

log = script_logger(snakemake.log[0], "qsusp.model_diagrams")
p, inp = snakemake.params, snakemake.input
vehicle = QuarterCar(**p.vehicle) if "vehicle" in p.keys() else None
road = Road(**p.road) if "road" in p.keys() else None


def fig_2_1():
    return active_diagram(vehicle, road)


def fig_4_1():
    return passive_diagram(vehicle, p.passive["mass_ratios"], road)


def fig_4_12():
    # the printed design: the run's least-DTL three-mass system at the comparison working space
    comparison = p.passive["absorber_comparison"]
    gain = pd.read_csv(inp.absorber_gain)
    three_mass = gain[gain["absorber_ratio"] > 0]
    design = three_mass.loc[(three_mass["sws_cm"] - comparison["sws_cm"]).abs().idxmin()]
    ratio = comparison["mass_ratio"]
    car = vehicle.with_mass_ratio(ratio, name="quarter car")
    return absorber_diagram(car, p.passive["absorber_ratios"], design.to_dict(), road)


def fig_7_1():
    s, comparison = p.slowactive, p.slowactive["comparison"]
    ks = comparison["ks"]
    cs = float(damping_coefficient(comparison["gamma"], ks, vehicle.body_mass))
    return slow_active_diagram(vehicle, s["design_cutoff_hz"], s["filter_damping"], ks, cs, road)


def fig_a_1():
    identified = json.loads(open(inp.vehicle).read())
    ks = p.adjustable["map_ks"]
    return appendix_diagram(identified["values"], identified["std_errors"], identified["configured"],
                            identified["band"], (ks["min"], ks["max"]))


for name in snakemake.output.keys():
    diagram = globals()[name]()
    save_figure(draw_model(diagram), snakemake.output[name])
    log.info("wrote %s: %s", snakemake.output[name], "; ".join(diagram_labels(diagram)))
