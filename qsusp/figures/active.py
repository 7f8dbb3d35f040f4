"""Figures 5.1-5.10 from the chapter 5 result tables.

Drawn from the chapter's result files only; :func:`active_figures` is the whole of the rule's work.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..io import GROUP_SWS_CM, response_arrays
from ..plotting import apply_style, response_figure, save_figure, tradeoff_figure

if TYPE_CHECKING:
    from collections.abc import Mapping

__all__ = ["active_figures"]


def active_figures(inp: Mapping, out: Mapping, params: Mapping) -> None:
    """Draw the figures of chapter 5 from its result tables.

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
    KIND = {"full": ("full state", "table_5_1", "Kf"), "limited": ("limited state", "table_5_2", "Kl")}
    PANELS = [("rcp", "ride comfort parameter (m/s$^2$)"), ("dtl_n", "dynamic tyre load (N)"), (None, None),
              ("k1", "{K}1 (N/m)"), ("k2", "{K}2 (N/m)"), ("k3", "{K}3 (N s/m)"), ("k4", "{K}4 (N s/m)")]

    # Figs 5.1, 5.2: performance and gains against SWS along lines of constant q1 (q2 varies along each line).
    for fig_name, kind in (("fig_5_1", "full"), ("fig_5_2", "limited")):
        label, table, K = KIND[kind]
        sweep = pd.read_csv(inp[f"sweep_{kind}"])
        designs = pd.read_csv(inp[f"{table}_designs"])
        check = pd.read_csv(inp[f"{table}_check"])
        fig, axes = plt.subplots(2, 4, figsize=(12, 5.8))
        axes = axes.ravel()
        q1_lines = np.unique(sweep["q1"])[::2]
        for q1 in q1_lines:
            line = sweep[np.isclose(sweep["q1"], q1) & sweep["ok"]].sort_values("sws_cm")
            for ax, (column, _) in zip(axes[[0, 1, 4, 5, 6, 7]], [p for p in PANELS if p[0]]):
                ax.plot(line["sws_cm"], line[column], lw=1.0, label=f"q1 = {q1:.2g}")
        for ax, (column, ylabel) in zip(axes[[0, 1, 4, 5, 6, 7]], [p for p in PANELS if p[0]]):
            met = designs[designs["targets_met"]]
            ax.plot(met["sws_cm"], met[column], "ko", ms=4, mfc="none", label="own designs (Table)")
            ax.plot(check["sws_cm"], check[column], "kx", ms=5, label="published laws (evaluated)")
            ax.set_xlabel("SWS, r.m.s. (cm)")
            ax.set_ylabel(ylabel.format(K=K))
            ax.set_xlim(0.8, 3.8)
        axes[0].set_ylim(0.4, 2.5)
        axes[1].set_ylim(600, 1500)
        handles, labels = axes[0].get_legend_handles_labels()
        axes[2].axis("off")
        axes[3].axis("off")
        axes[2].legend(handles, labels, loc="center", ncol=2, fontsize=7)
        fig.suptitle(f"Performance and design properties of {label} feedback active systems "
                     f"(q2 varies along each line; missing points: no finite optimum)")
        fig.tight_layout()
        save_figure(fig, out[fig_name])

    # Figs 5.3-5.8: responses of each group's three systems.
    responses = pd.read_csv(inp.responses)
    numbers = iter(range(3, 9))
    for kind in ("full", "limited"):
        label, table, _ = KIND[kind]
        for group in "abc":
            sel = responses[(responses["table"] == table) & (responses["group"] == group)]
            if kind == "full":
                sel = sel[sel["law"] == "thesis"]
            f, gain, psd, keys = response_arrays(sel, ["law", "no"])
            names = [f"system ({no})" if kind == "full" else f"{law} ({no})" for law, no in keys]
            fig = response_figure(f, gain, psd, names, title=f"{label} feedback active systems, SWS = {GROUP_SWS_CM[group]} cm")
            save_figure(fig, out[f"fig_5_{next(numbers)}"])

    # Figs 5.9, 5.10: comfort against tyre load for each working-space group.
    for fig_name, kind in (("fig_5_9", "full"), ("fig_5_10", "limited")):
        label, table, _ = KIND[kind]
        check = pd.read_csv(inp[f"{table}_check"])
        groups = {f"SWS {GROUP_SWS_CM[g]} cm, published": (t["rcp"], t["dtl_n"], t["no"]) for g, t in check.groupby("group")}
        if kind == "limited":
            designs = pd.read_csv(inp[f"{table}_designs"])
            designs = designs[designs["targets_met"]]
            groups.update({f"SWS {GROUP_SWS_CM[g]} cm, converged": (t["rcp"], t["dtl_n"], t["no"])
                           for g, t in designs.groupby("group")})
        save_figure(tradeoff_figure(groups, title=f"{label.capitalize()} feedback active systems"), out[fig_name])
