"""Figures of the after chapter: the strut layouts, RCP against DTL at 2.5 cm of every system type (as Fig 8.1) with
the inerter struts and the preview laws, and RCP against preview length."""

import matplotlib.pyplot as plt
import pandas as pd

from qsusp.compare import GROUP_SWS_CM
from qsusp.diagrams import strut_diagrams
from qsusp.inerter import LAYOUTS, NETWORKS
from qsusp.plotting import apply_style, save_figure
from qsusp.systems import comparison_systems, get_system, plot_style

apply_style()
layouts = ["conventional"] + snakemake.params.layouts
save_figure(strut_diagrams([NETWORKS[k] for k in layouts], [f"{k}\n{LAYOUTS[k].network}" for k in layouts]),
            snakemake.output.fig_after_1)

tables = {name: pd.read_csv(path) for name, path in snakemake.input.items()
          if name.startswith("table_")}
inerter, preview_best = pd.read_csv(snakemake.input.inerter), pd.read_csv(snakemake.input.preview_best)
active = pd.read_csv(snakemake.input.inerter_active)
systems = comparison_systems(tables, inerter, preview_best, tolerance=snakemake.params.sws_tol)
group = snakemake.params.group
fig, ax = plt.subplots(figsize=(9.0, 4.6))
for label, part in systems[systems["group"] == group].groupby("label", sort=False):
    part = part.sort_values("dtl_n")
    style = plot_style(part["type"].iloc[0])
    if part["type"].iloc[0] == "preview":
        style["linestyle"] = ":"
    ax.plot(part["dtl_n"], part["rcp"], label=label, **style)
ref = active[active["group"] == group]
ax.plot(ref["dtl_n"], ref["rcp"], "x", color=get_system("active_full").style["color"], ms=8,
        label="full state at the conventional optimum's SWS and DTL")
ax.set_xlabel("r.m.s. dynamic tyre load (N)")
ax.set_ylabel("RCP (m/s$^2$)")
ax.set_title(f"All system types at SWS = {GROUP_SWS_CM[group]:g} cm, with inerter struts and preview")
ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0))
fig.tight_layout()
save_figure(fig, snakemake.output.fig_after_2)

sweep = pd.read_csv(snakemake.input.preview)
fig, ax = plt.subplots(figsize=(7.0, 4.2))
for k, ((g, no), part) in enumerate(sweep.groupby(["group", "no"], sort=True)):
    line, = ax.plot(part["preview_s"], part["rcp"], marker=".", label=f"Table 5.1 ({g}){no}, weights held")
    best = preview_best[(preview_best["group"] == g) & (preview_best["no"] == no) & preview_best["targets_met"]]
    ax.plot(best["preview_s"], best["rcp"], "*", ms=8, color=line.get_color(), mec="0.3", mew=0.5)
ax.set_xlabel("preview time tau (s)")
ax.set_ylabel("RCP (m/s$^2$)")
ax.set_title("Full-state law with road preview (stars: least RCP at the row's SWS and DTL)")
ax.legend(fontsize=6, ncol=3)
save_figure(fig, snakemake.output.fig_after_3)
