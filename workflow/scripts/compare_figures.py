"""Figs 8.1-8.3: RCP against DTL of every system type at 2.5, 2.0 and 1.5 cm, read from the chapters' tables.

Filled markers: systems whose working space is on their group's target; hollow: off target (left out of the claims).
Grey-edged stars: qsusp's best designs of Tables 5.1-7.1 (best chapter), in the colour of their type.
"""

import matplotlib.pyplot as plt
import pandas as pd

from qsusp.compare import GROUP_SWS_CM
from qsusp.plotting import save_figure, tradeoff_figure
from qsusp.systems import best_design_types

systems = pd.read_csv(snakemake.input.systems)
best = pd.read_csv(snakemake.input.systems_best)
best = best[best["table"].isin([t.table for t in best_design_types()])]  # the registry's types with best designs
absorber = pd.read_csv(snakemake.input.absorber_gain)
absorber = absorber[absorber["absorber_ratio"] > 0]
numbers = {"c": "8_1", "b": "8_2", "a": "8_3"}
MARKERS = "osD^v<>ph*"
for group, number in numbers.items():
    rows = systems[systems["group"] == group]
    types = list(dict.fromkeys(systems["type"]))
    curves = {}
    for label in types:
        on = rows[(rows["type"] == label) & rows["on_target"]].sort_values("dtl_n")
        curves[label] = (on["rcp"].to_numpy(), on["dtl_n"].to_numpy(), on["no"].astype(int).tolist())
    distance = (absorber["sws_cm"] - GROUP_SWS_CM[group]).abs()
    near = absorber[distance == distance.min()] if len(absorber) and distance.min() < 0.05 else absorber.iloc[:0]
    if len(near):
        curves["three-mass, ma/mw = 0.2 (mw/mb = 0.125)"] = (near["rcp"].to_numpy(), near["dtl_n"].to_numpy())
    fig = tradeoff_figure(curves, title=f"Ride comfort and dynamic tyre load of all systems, SWS = {GROUP_SWS_CM[group]:g} cm")
    ax = fig.axes[0]
    for k, line in enumerate(ax.lines):  # more types than the style's colour cycle: distinct colours and markers
        line.set_color(plt.cm.tab10(k % 10))
        line.set_marker(MARKERS[k % 10])
    for k, label in enumerate(types):
        off = rows[(rows["type"] == label) & ~rows["on_target"]]
        if len(off):
            ax.plot(off["dtl_n"], off["rcp"], MARKERS[k % 10], mfc="none", color=plt.cm.tab10(k % 10))
    for k, label in enumerate(types):
        mine = best[(best["group"] == group) & (best["type"] == label) & best["on_target"]].sort_values("dtl_n")
        if len(mine):
            ax.plot(mine["dtl_n"], mine["rcp"], "*", ms=9, color=plt.cm.tab10(k % 10), mec="0.3", mew=0.6,
                    label=f"best: {label}")
    ax.legend(fontsize=6, title="hollow: SWS off target; stars: qsusp's best designs", title_fontsize=6, ncol=2)
    save_figure(fig, snakemake.output[f"fig_{number}"])
