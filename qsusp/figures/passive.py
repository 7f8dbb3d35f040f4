"""Figures 4.2-4.11 and 4.13-4.15 from the chapter 4 result tables.

Drawn from the chapter's result files only; :func:`passive_figures` is the whole of the rule's work.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..io import GROUP_SWS_CM, read_results_table, response_arrays
from ..plotting import apply_style, response_figure, save_figure, tradeoff_figure

if TYPE_CHECKING:
    from collections.abc import Mapping

__all__ = ["passive_figures"]


def passive_figures(inp: Mapping, out: Mapping, params: Mapping) -> None:
    """Draw the figures of chapter 4 from its result tables.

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
    out = out
    ratios = params.passive["mass_ratios"]
    passive_map = pd.read_csv(inp.passive_map)
    tables = [read_results_table(path, finite=["sws_cm", "rcp", "dtl_n"], design_rows=True)
              for path in (inp.table_4_1, inp.table_4_2)]

    # Figs 4.2, 4.3: performance against SWS along lines of constant gamma, with the table systems marked.
    for fig_name, ratio, table in zip(("fig_4_2", "fig_4_3"), ratios, tables):
        data = passive_map[np.isclose(passive_map["mass_ratio"], ratio)]
        fig, axes = plt.subplots(1, 3, figsize=(11, 3.8))
        for gamma, line in data.groupby("gamma"):
            for ax, column in zip(axes, ("rcp", "dtl_n", "fn_hz")):
                ax.plot(line["sws_cm"], line[column], label=f"γ = {gamma:.3g}")
        for ax, column, label in zip(axes, ("rcp", "dtl_n", "fn_hz"),
                                     ("ride comfort parameter (m/s$^2$)", "dynamic tyre load (N)", "fn (Hz)")):
            ax.plot(table["sws_cm"], table[column], "k.", label="Table systems")
            ax.set_xlabel("suspension working space, r.m.s. (cm)")
            ax.set_ylabel(label)
            ax.set_xlim(0.5, 4.0)
        axes[0].set_ylim(0.5, 3.0)
        axes[1].set_ylim(500, 1500)
        axes[0].legend(ncol=2)
        fig.suptitle(f"Two-mass passive systems, mw/mb = {ratio:g}")
        fig.tight_layout()
        save_figure(fig, out[fig_name])

    # Figs 4.4-4.9: responses of systems 1, 3, 5 of each group.
    responses = pd.read_csv(inp.responses)
    numbers = iter(range(4, 10))
    for ratio in ratios:
        for group in "abc":
            sel = responses[np.isclose(responses["mass_ratio"], ratio) & (responses["group"] == group)]
            f, gain, psd, keys = response_arrays(sel, ["group", "no"])
            fig = response_figure(f, gain, psd, [f"system ({no})" for _, no in keys],
                                  title=f"mw/mb = {ratio:g}, SWS = {GROUP_SWS_CM[group]} cm")
            save_figure(fig, out[f"fig_4_{next(numbers)}"])

    # Figs 4.10, 4.11: comfort against tyre load for each working-space group.
    for fig_name, ratio, table in zip(("fig_4_10", "fig_4_11"), ratios, tables):
        groups = {f"SWS {GROUP_SWS_CM[g]} cm": (t["rcp"], t["dtl_n"], t["no"]) for g, t in table.groupby("group")}
        save_figure(tradeoff_figure(groups, title=f"Two-mass passive systems, mw/mb = {ratio:g}"), out[fig_name])

    # Figs 4.13, 4.14: least-DTL three-mass systems: raw search results (points) and cubic fits (lines).
    optima = pd.read_csv(inp.optima)
    for fig_name, ratio in zip(("fig_4_13", "fig_4_14"), ratios):
        data = optima[np.isclose(optima["mass_ratio"], ratio)]
        fig, axes = plt.subplots(2, 4, figsize=(12, 5.4))
        panels = [("rcp", "RCP (m/s$^2$)"), ("dtl_n", "DTL (N)"), ("sws_cm", "SWS (cm)"), (None, None),
                  ("ks", "Ks (N/m)"), ("cs", "Cs (N s/m)"), ("ka", "Ka (N/m)"), ("ca", "Ca (N s/m)")]
        for ax, (column, label) in zip(axes.ravel(), panels):
            if column is None:
                ax.axis("off")
                continue
            ax.plot(data["absorber_ratio"], data[column], "o", ms=3, label="search")
            ax.plot(data["absorber_ratio"], data[f"{column}_fit"], "-", label="cubic fit")
            ax.set_xlabel("ma / mw")
            ax.set_ylabel(label)
        axes[0, 0].legend()
        fig.suptitle(f"Least-DTL three-mass passive systems, mw/mb = {ratio:g}")
        fig.tight_layout()
        save_figure(fig, out[fig_name])

    # Fig 4.15: two- against three-mass system at equal working space.
    absorber = pd.read_csv(inp.absorber_responses)
    f, gain, psd, keys = response_arrays(absorber, ["system"])
    save_figure(response_figure(f, gain, psd, keys, title="Two- and three-mass systems, SWS = 2.5 cm"), out.fig_4_15)
