"""Figs 8.1-8.3: RCP against DTL of every system type at 2.5, 2.0 and 1.5 cm, read from the chapters' tables."""

import matplotlib.pyplot as plt
import pandas as pd

from qsusp.compare import GROUP_SWS_CM
from qsusp.plotting import save_figure, tradeoff_figure

LABELS = {
    "table_4_1": "passive, mw/mb = 0.2",
    "table_4_2": "passive, mw/mb = 0.125",
    "table_5_1": "active, full state",
    "table_5_2": "active, limited state",
    "table_6_1": "semi-active, full state",
    "table_6_2": "semi-active, limited state",
    "table_6_3": "semi-active, limited state + damper",
    "table_7_1": "slow-active (4 Hz)",
}
tables = {name: pd.read_csv(snakemake.input[name]) for name in LABELS}
absorber = pd.read_csv(snakemake.input.absorber_gain)
absorber = absorber[absorber["absorber_ratio"] > 0]
numbers = {"c": "8_1", "b": "8_2", "a": "8_3"}
for group, number in numbers.items():
    curves = {}
    for name, label in LABELS.items():
        rows = tables[name][tables[name]["group"] == group].sort_values("dtl_n")
        curves[label] = (rows["rcp"].to_numpy(), rows["dtl_n"].to_numpy(), rows["no"].astype(int).tolist())
    distance = (absorber["sws_cm"] - GROUP_SWS_CM[group]).abs()
    near = absorber[distance == distance.min()] if len(absorber) and distance.min() < 0.05 else absorber.iloc[:0]
    if len(near):
        curves["three-mass, ma/mw = 0.2 (mw/mb = 0.125)"] = (near["rcp"].to_numpy(), near["dtl_n"].to_numpy())
    fig = tradeoff_figure(curves, title=f"Ride comfort and dynamic tyre load of all systems, SWS = {GROUP_SWS_CM[group]:g} cm")
    ax = fig.axes[0]
    for k, line in enumerate(ax.lines):  # more types than the style's colour cycle: distinct colours and markers
        line.set_color(plt.cm.tab10(k % 10))
        line.set_marker("osD^v<>ph*"[k % 10])
    ax.legend(fontsize=6)
    save_figure(fig, snakemake.output[f"fig_{number}"])
