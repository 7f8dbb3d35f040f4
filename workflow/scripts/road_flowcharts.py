"""Figs 3.3 (linear analysis) and 3.4 (non-linear analysis): each flowchart beside the workflow's rule graph."""

import pandas as pd

from qsusp import Band, Road
from qsusp.diagrams import RuleGraph, analysis_figure, linear_analysis_steps, nonlinear_analysis_steps
from qsusp.io import script_logger
from qsusp.plotting import save_figure

log = script_logger(snakemake.log[0], "qsusp.road_flowcharts")
p = snakemake.params
rules = pd.read_csv(snakemake.input.rules, keep_default_na=False)
edges = pd.read_csv(snakemake.input.edges, keep_default_na=False)
split = lambda text: tuple(t for t in str(text).split(";") if t)  # noqa: E731
graph = RuleGraph(tuple(rules["rule"]), dict(zip(rules["rule"], rules["outputs"].map(split))),
                  tuple(zip(edges["upstream"], edges["downstream"], edges["files"].map(split))))
uses = {rule: set(split(m)) for rule, m in zip(rules["rule"], rules["modules"])}
road = Road(**p.road)
# linear: rules whose scripts use the linear evaluator and not the simulator; non-linear: the simulator's rules
# and the road rules that feed them their profiles
nonlinear = {r for r, m in uses.items() if "semiactive" in m}
nonlinear |= {a for a, b, _ in graph.edges if b in nonlinear and a.startswith("road_")}
linear = {r for r, m in uses.items() if "linear" in m} - nonlinear
figures = {
    "fig_3_3": (linear_analysis_steps(road, Band(**p.band)), "Linear analysis", linear),
    "fig_3_4": (nonlinear_analysis_steps(road, p.road_profiles, p.transient), "Non-linear analysis", nonlinear),
}
for name, (steps, title, highlight) in figures.items():
    fig = analysis_figure(steps, title, graph, highlight,
                          f"the workflow's rules ({len(graph.rules)}), from snakemake --rulegraph: "
                          f"{len(highlight)} do the {title.lower()}")
    save_figure(fig, snakemake.output[name])
    log.info("%s: %d rules highlighted: %s", name, len(highlight), sorted(highlight))
