"""Figs 6.4-6.6 (RCP against DTL of the Table 6.1-6.3 systems) and 6.7-6.11 (time histories).

Drawn from the chapter's result files only; :func:`semiactive_figures` is the whole of the rule's work.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..io import GROUP_SWS_CM
from ..plotting import apply_style, save_figure, tradeoff_figure
from ..families import TABLE_FAMILIES

if TYPE_CHECKING:
    from collections.abc import Mapping

__all__ = ["semiactive_figures"]


def semiactive_figures(inp: Mapping, out: Mapping, params: Mapping) -> None:
    """Draw the figures of chapter 6 from its result tables.

    Parameters
    ----------
    inp : mapping
        The rule's input files by name (``snakemake.input``).
    out : mapping
        The figure files to write by name (``snakemake.output``).
    params : mapping
        The rule's params (``snakemake.params``): the config values the figures name.
    """
    apply_style()
    p = params.semiactive
    TITLES = {
        "table_6_1": "full-state laws, no passive damper",
        "table_6_2": "limited-state laws, no passive damper",
        "table_6_3": "limited-state laws with a passive damper",
    }

    FAMILY = TABLE_FAMILIES
    sweep = pd.read_csv(inp.sweep)
    PANELS = (("rcp", "RCP (m/s$^2$)"), ("dtl_n", "DTL (N)"), ("off_fraction", "fraction of time off"),
              ("k1", "k1 = spring (N/m)"), ("k2", "k2 (N/m)"), ("k3", "k3 (N s/m)"), ("k4", "k4 (N s/m)"))
    for number, table in zip((1, 2, 3), TITLES):
        family = sweep[sweep["family"] == FAMILY[table]]
        thesis = pd.read_csv(inp[table])
        own = pd.read_csv(inp[f"design_{table}"])
        fig, axes = plt.subplots(2, 4, figsize=(11, 5.6), sharex=True)
        axes = axes.ravel()
        lines = sorted(family["q1"].unique())
        colours = plt.cm.viridis(np.linspace(0, 0.9, len(lines)))
        for q1, colour in zip(lines, colours):
            line = family[family["q1"] == q1].sort_values("sws_cm")
            for ax, (column, _) in zip(axes, PANELS):
                ax.plot(line["sws_cm"], line[column], color=colour, lw=0.9, label=f"q1 = {q1:.2g}")
        for ax, (column, label) in zip(axes, PANELS):
            if column in thesis:
                published = f"{column}_thesis" if f"{column}_thesis" in thesis else column
                ax.plot(thesis["sws_cm_thesis"], thesis[published], "kx", ms=5, label="thesis table")
            met = own[own["status"] == "met"]
            ax.plot(met["sws_cm"], met[column], "o", mfc="none", color="C1", ms=5, label="own design")
            ax.set_ylabel(label)
            # a few sweep laws of the limited-state optimiser have outlying gains: scale to the bulk and the tables
            shown = family.loc[family["sws_cm"].between(0.8, 4.0), column]
            values = np.concatenate([shown.quantile([0.03, 0.97]).to_numpy(), own[column].dropna().to_numpy(),
                                     thesis[published if column in thesis else column].to_numpy() if column in thesis else []])
            lo, hi = np.nanmin(values), np.nanmax(values)
            ax.set_ylim(lo - 0.08 * (hi - lo), hi + 0.08 * (hi - lo))
        axes[-1].axis("off")
        handles, labels = axes[0].get_legend_handles_labels()
        axes[-1].legend(handles, labels, fontsize=6, ncol=2, loc="center")
        for ax in axes[3:7]:
            ax.set_xlabel("SWS, r.m.s. (cm)")
        axes[0].set_xlim(0.8, 4.0)
        fig.suptitle(f"Fig 6.{number}: semi-active systems from {TITLES[table]} (parent active laws over q1, q2)")
        fig.tight_layout()
        save_figure(fig, out[f"fig_6_{number}"])

    for number, table in zip((4, 5, 6), TITLES):
        check = pd.read_csv(inp[table])
        groups = {}
        for group, rows in check.groupby("group"):
            groups[f"{GROUP_SWS_CM[group]} cm simulated"] = (rows["rcp"], rows["dtl_n"], rows["no"])
        fig = tradeoff_figure(groups, title=f"Fig 6.{number}: semi-active, {TITLES[table]}")
        ax = fig.axes[0]
        for k, (group, rows) in enumerate(check.groupby("group")):
            ax.plot(rows["dtl_n_thesis"], rows["rcp_thesis"], "x--", color=f"C{k}", alpha=0.6,
                    label=f"{GROUP_SWS_CM[group]} cm thesis")
            ax.plot(rows["dtl_active_n"], rows["rcp_active"], "s:", color=f"C{k}", alpha=0.4, ms=3,
                    label=f"{GROUP_SWS_CM[group]} cm active parent")
        ax.legend(fontsize=6, ncol=3)
        save_figure(fig, out[f"fig_6_{number}"])

    histories = pd.read_csv(inp.histories, dtype={"figure": str})
    t0, t1 = p["history_window"]
    for figure, h in histories.groupby("figure", sort=False):
        h = h[(h["t"] >= t0) & (h["t"] <= t1)]
        first = h.iloc[0]
        fig, axes = plt.subplots(3, 1, figsize=(7.5, 6.0), sharex=True)
        axes[0].plot(h["t"], 1000 * h["road"], color="C5")
        axes[0].set_ylabel("road x0 (mm)")
        axes[1].plot(h["t"], h["demanded"], label="demanded S.A.F.", color="C1", lw=0.9)
        axes[1].plot(h["t"], h["delivered"], label="delivered", color="C0", lw=1.1)
        off = h["on"].to_numpy() == 0
        axes[1].fill_between(h["t"], 0, 1, where=off, transform=axes[1].get_xaxis_transform(), color="0.85",
                             step="mid", label="damper off")
        axes[1].set_ylabel("damper force (N)")
        axes[1].legend(ncol=3, loc="upper right")
        axes[2].plot(h["t"], 100 * h["sws"], color="C2")
        axes[2].set_ylabel("x1 - x2 (cm)")
        axes[2].set_xlabel("time (s)")
        fig.suptitle(f"Fig {figure}: Table {first['table'][-3:].replace('_', '.')} system {first['no']}({first['group']}), "
                     f"damper off {100 * np.mean(off):.0f} % of the time shown")
        fig.tight_layout()
        save_figure(fig, out[f"fig_{figure.replace('.', '_')}"])
