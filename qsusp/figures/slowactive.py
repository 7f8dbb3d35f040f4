"""Figures 7.2-7.11 from the chapter 7 result tables.

Drawn from the chapter's result files only; :func:`slowactive_figures` is the whole of the rule's work.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import pandas as pd

from ..io import GROUP_SWS_CM, response_arrays
from ..plotting import apply_style, response_figure, save_figure, tradeoff_figure

if TYPE_CHECKING:
    from collections.abc import Mapping

__all__ = ["slowactive_figures"]


def slowactive_figures(inp: Mapping, out: Mapping, params: Mapping) -> None:
    """Draw the figures of chapter 7 from its result tables.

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
    GAIN_LABELS = [("k1", "Ks1 (-)"), ("k2", "Ks2 (-)"), ("k3", "Ks3 (s)"), ("k4", "Ks4 (s)")]
    PERFORMANCE = [("rcp", "ride comfort parameter (m/s$^2$)"), ("dtl_n", "dynamic tyre load (N)"),
                   ("sws_cm", "SWS, r.m.s. (cm)")]

    # Fig 7.2: second-order low-pass filters, damping 0.707.
    filters = pd.read_csv(inp.filters)
    fig, (ax_gain, ax_phase) = plt.subplots(1, 2, figsize=(9, 3.6))
    for fc, sel in filters.groupby("fc_hz"):
        ax_gain.loglog(sel["f_hz"], sel["gain"], label=f"fc = {fc:g} Hz")
        ax_phase.semilogx(sel["f_hz"], sel["phase_deg"])
    ax_gain.set_ylabel("|H|")
    ax_phase.set_ylabel("phase (deg)")
    for ax in (ax_gain, ax_phase):
        ax.set_xlabel("frequency (Hz)")
    ax_gain.set_ylim(1e-3, 2)
    ax_gain.legend()
    fig.suptitle(f"Frequency responses of second order low-pass filters (damping {params.slowactive['filter_damping']})")
    fig.tight_layout()
    save_figure(fig, out.fig_7_2)


    def property_panels(title):
        fig, axes = plt.subplots(2, 4, figsize=(12, 5.8))
        axes = axes.ravel()
        axes[3].axis("off")
        fig.suptitle(title)
        return fig, axes, list(axes[[0, 1, 2, 4, 5, 6, 7]])


    # Figs 7.3-7.5: performance and gains against the filter cut-off.
    bandwidth = pd.read_csv(inp.bandwidth)
    for fig_name, ks in zip(("fig_7_3", "fig_7_4", "fig_7_5"), params.slowactive["bandwidth"]["stiffnesses"]):
        fig, axes, panels = property_panels(f"Performance and design properties of slow-active systems, "
                                            f"spring stiffness = {ks:g} N/m (fc = 0: passive)")
        for gamma, sel in bandwidth[bandwidth["ks"] == ks].groupby("gamma"):
            sel = sel.sort_values("fc_hz")
            stalled = sel[~sel["converged"]]
            for ax, (column, label) in zip(panels, PERFORMANCE + GAIN_LABELS):
                ax.plot(sel["fc_hz"], sel[column], "o-", ms=3, label=f"damping ratio {gamma:g}")
                ax.plot(stalled["fc_hz"], stalled[column], "kx", ms=6,
                        label="search not converged" if gamma == sel["gamma"].iloc[0] and ax is panels[0] else None)
                ax.set_ylabel(label)
                ax.set_xlabel("filter cut-off frequency (Hz)")
        handles, labels = panels[0].get_legend_handles_labels()
        unique = dict(zip(labels, handles))
        axes[3].legend(unique.values(), unique.keys(), loc="center")
        fig.tight_layout()
        save_figure(fig, out[fig_name])

    # Fig 7.6: 4 Hz systems against SWS.
    sweep = pd.read_csv(inp.sweep)
    designs = pd.read_csv(inp.designs)
    check = pd.read_csv(inp.check)
    fig, axes, panels = property_panels("Performance and design properties of slow-active systems of 4 Hz bandwidth "
                                        "(q1 = q2 varies along each line)")
    panels = [panels[i] for i in (0, 1, 3, 4, 5, 6)]
    columns = [PERFORMANCE[0], PERFORMANCE[1]] + GAIN_LABELS
    for (ks, cs), sel in sweep.groupby(["ks", "cs"]):
        sel = sel.sort_values("sws_cm")
        for ax, (column, _) in zip(panels, columns):
            ax.plot(sel["sws_cm"], sel[column], lw=1.0, label=f"Ks = {ks:g}, Cs = {cs:g}")
    for ax, (column, label) in zip(panels, columns):
        ax.plot(designs["sws_cm"], designs[column], "ko", ms=4, mfc="none", label="own designs (Table 7.1)")
        ax.plot(check["sws_cm"], check[column], "kx", ms=5, label="published laws (evaluated)")
        ax.set_xlabel("SWS, r.m.s. (cm)")
        ax.set_ylabel(label)
        ax.set_xlim(1.0, 3.5)
    panels[0].set_ylim(0.6, 2.0)
    panels[1].set_ylim(700, 1200)
    axes[2].axis("off")
    handles, labels = panels[0].get_legend_handles_labels()
    axes[3].legend(handles, labels, loc="center", fontsize=7)
    fig.tight_layout()
    save_figure(fig, out.fig_7_6)

    # Figs 7.7-7.9: responses of each group's published systems.
    responses = pd.read_csv(inp.responses)
    for fig_name, group in zip(("fig_7_7", "fig_7_8", "fig_7_9"), "abc"):
        f, gain, psd, keys = response_arrays(responses[responses["group"] == group], ["no"])
        names = [f"system {no}({group})" for no in keys]
        save_figure(response_figure(f, gain, psd, names, title=f"Slow-active systems, SWS = {GROUP_SWS_CM[group]} cm"),
                    out[fig_name])

    # Fig 7.10: comfort against tyre load for each working-space group.
    groups = {f"SWS {GROUP_SWS_CM[g]} cm, published": (t["rcp"], t["dtl_n"], t["no"]) for g, t in check.groupby("group")}
    groups.update({f"SWS {GROUP_SWS_CM[g]} cm, own designs": (t["rcp"], t["dtl_n"], t["no"])
                   for g, t in designs.groupby("group")})
    save_figure(tradeoff_figure(groups, title="Ride comfort and dynamic tyre load of slow-active systems (4 Hz)"),
                out.fig_7_10)

    # Fig 7.11: the conventional passive system and two slow-active ones.
    comparison = pd.read_csv(inp.comparison).set_index("system")
    f, gain, psd, keys = response_arrays(pd.read_csv(inp.comparison_responses), ["system"])
    names = [s if s == "passive" else f"{s} (RCP -{comparison.loc[s, 'rcp_reduction_pct']:.0f} %, DTL "
             f"-{comparison.loc[s, 'dtl_reduction_pct']:.0f} %, SWS -{comparison.loc[s, 'sws_reduction_pct']:.0f} %)"
             for s in keys]
    save_figure(response_figure(f, gain, psd, names, title="Slow-active and passive systems"), out.fig_7_11)
