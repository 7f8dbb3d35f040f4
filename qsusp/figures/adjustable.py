"""Appendix figures A.2-A.8 from the map tables (plotting only).

Drawn from the chapter's result files only; :func:`adjustable_figures` is the whole of the rule's work.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..plotting import apply_style, save_figure

if TYPE_CHECKING:
    from collections.abc import Mapping

__all__ = ["adjustable_figures"]


def adjustable_figures(inp: Mapping, out: Mapping, params: Mapping) -> None:
    """Draw the figures of the appendix from its result tables.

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
    maps = pd.read_csv(inp.map)
    along = pd.read_csv(inp.sws_limit)
    table_a_1 = pd.read_csv(inp.table_a_1)
    fig8 = pd.read_csv(inp.fig_a_8)
    best = pd.read_csv(inp.best_damping)
    limit = params.sws_limit_cm
    numbers = {"a": (2, 3), "b": (4, 5), "c": (6, 7)}
    QUANTITIES = (("rcp", "RCP (m/s$^2$)"), ("dtl_n", "DTL (N)"), ("sws_cm", "SWS (cm)"))

    for condition, (n_map, n_limit) in numbers.items():
        m = maps[maps["condition"] == condition]
        fig, axes = plt.subplots(1, 3, figsize=(10, 3.4))
        groups = list(m.groupby("gamma"))
        colours = plt.cm.viridis(np.linspace(0.0, 0.9, len(groups)))
        for colour, (gamma, rows) in zip(colours, groups):
            for ax, (column, label) in zip(axes, QUANTITIES):
                ax.loglog(rows["ks"], rows[column], color=colour, label=f"$\\gamma$ = {gamma:g}")
                ax.set_ylabel(label)
        axes[2].axhline(limit, color="k", ls="--", lw=0.8)
        for ax in axes:
            ax.set_xlabel("Ks (N/m)")
        axes[0].legend(fontsize=7)
        fig.suptitle(f"Passive systems of the appendix vehicle against stiffness and damping, condition ({condition})")
        fig.tight_layout()
        save_figure(fig, out[f"fig_a_{n_map}"])

        a = along[along["condition"] == condition]
        t = table_a_1[table_a_1["group"] == condition]
        fig, axes = plt.subplots(1, 3, figsize=(10, 3.4))
        for ax, (column, label) in zip(axes, (("rcp", "RCP (m/s$^2$)"), ("dtl_n", "DTL (N)"), ("cs", "Cs (N s/m)"))):
            ax.semilogx(a["ks"], a[column], label="reproduced")
            ax.plot(t["ks"], t[f"{column}_thesis"], "o", mfc="none", label="Table A.1")
            ax.set_xlabel("Ks (N/m)")
            ax.set_ylabel(label)
        axes[0].legend()
        fig.suptitle(f"Systems needing SWS = {limit:g} cm, condition ({condition})")
        fig.tight_layout()
        save_figure(fig, out[f"fig_a_{n_limit}"])

    first = fig8["condition"].iloc[0]
    f8 = fig8[fig8["condition"] == first]
    fig, axes = plt.subplots(1, 3, figsize=(10, 3.4))
    for ks, rows in f8.groupby("ks"):
        for ax, (column, label) in zip(axes, QUANTITIES):
            line, = ax.semilogx(rows["cs"], rows[column], label=f"Ks = {ks:g} N/m")
            for _, b in best[best["ks"] == ks].iterrows():
                ax.plot(b["cs"], b[column], "v" if b["criterion"] == "rcp" else "s", color=line.get_color(), ms=5)
            ax.set_xlabel("Cs (N s/m)")
            ax.set_ylabel(label)
    axes[2].axhline(limit, color="k", ls="--", lw=0.8)
    axes[0].legend()
    fig.suptitle(f"Against damping, condition ({first}) (scale by $\\sqrt{{B_1 U^{{1.5}}}}$ for the others); "
                 "triangles: least RCP, squares: least DTL")
    fig.tight_layout()
    save_figure(fig, out.fig_a_8)
