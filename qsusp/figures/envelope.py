"""The envelope chapter's figures from its result tables: ISO 8608 class bands with the thesis's road, the
weightings, and per-system heat maps of a_w, p_travel and the adaptive gain over road x speed (every system of
``envelope.csv``: the configured ones, the best designs and the registered types beyond the thesis).

Drawn from the chapter's result files only; :func:`envelope_figures` is the whole of the rule's work.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..plotting import apply_style, save_figure
from ..road import ISO_N0, Road, wavenumber_psd

if TYPE_CHECKING:
    from collections.abc import Mapping

__all__ = ["envelope_figures"]


def envelope_figures(inp: Mapping, out: Mapping, params: Mapping) -> None:
    """Draw Figs env 1-5 from the envelope's tables.

    Parameters
    ----------
    inp : mapping
        The rule's input files by name (``snakemake.input``: ``envelope``, ``weightings``, ``road_classes``).
    out : mapping
        The figure files to write by name (``fig_env_1`` ... ``fig_env_5``).
    params : mapping
        The rule's params: ``road`` (the configured road) and ``envelope`` (``travel_limit_cm``).
    """
    apply_style()
    frame = pd.read_csv(inp.envelope)
    classes = pd.read_csv(inp.road_classes)
    weights = pd.read_csv(inp.weightings)
    cfg = params.envelope
    road = Road(**params.road)

    # Fig env 1: the ISO 8608 class bands (w = 2) and the thesis's road.
    nu = np.geomspace(0.01, 10.0, 200)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    iso = classes[classes["road_class"] != "thesis"]
    for k, row in enumerate(iso.itertuples()):
        lower = wavenumber_psd(nu, row.gd_lower_m3 * ISO_N0**row.waviness, row.waviness)
        upper = wavenumber_psd(nu, row.gd_upper_m3 * ISO_N0**row.waviness, row.waviness)
        ax.fill_between(nu, lower, upper, color=plt.cm.Greys(0.15 + 0.08 * (k % 2)), lw=0)
        ax.text(0.012, np.sqrt(lower[0] * upper[0]), row.road_class, va="center", fontsize=8)
    ax.loglog(nu, wavenumber_psd(nu, road.roughness, road.exponent), color="#c0392b",
              label=f"thesis: B1 = {road.roughness:.3g}, n1 = {road.exponent:g}")
    thesis = classes[classes["road_class"] == "thesis"].iloc[0]
    ax.plot([ISO_N0], [thesis["gd_n0_m3"]], "o", color="#c0392b")
    ax.axvline(ISO_N0, color="k", lw=0.6, ls=":")
    ax.set_xlabel("wavenumber n (cycles/m)")
    ax.set_ylabel("Gd(n) (m$^3$)")
    ax.set_title(f"ISO 8608 classes A-H (w = 2) and the thesis's road (class {thesis['iso_class']} at n0 = 0.1)")
    ax.legend(loc="upper right")
    fig.tight_layout()
    save_figure(fig, out.fig_env_1)

    # Fig env 2: the three weightings as amplitude factors on the analysis band.
    fig, ax = plt.subplots(figsize=(6.0, 3.8))
    for column, label in (("w2", "thesis W2 (sqrt of its weight on a$^2$)"), ("wk", "ISO 2631-1 Wk"),
                          ("wb", "BS 6841 Wb")):
        ax.semilogx(weights["f_hz"], weights[column], label=label)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("amplitude factor")
    ax.set_title("Acceleration weightings on the analysis band")
    ax.legend()
    fig.tight_layout()
    save_figure(fig, out.fig_env_2)

    systems = list(dict.fromkeys(frame["system"]))
    roads = list(dict.fromkeys(frame["road"]))
    speeds = sorted(frame["speed_ms"].unique())
    grid = lambda tuning, column: _grid(frame, systems, roads, speeds, tuning, column)
    heat_maps = lambda *args, **kwargs: _heat_maps(systems, roads, speeds, *args, **kwargs)
    lost_fixed = {s: v < 0.5 for s, v in grid("fixed", "contact_ok").items()}
    lost_adaptive = {s: v < 0.5 for s, v in grid("adaptive", "contact_ok").items()}
    heat_maps(grid("fixed", "aw_wk_ms2"), "ISO 2631-1 a_w of the fixed designs", "a_w (m/s$^2$)", out.fig_env_3,
              "viridis", log=True, lost=lost_fixed)
    p = grid("fixed", "p_travel")
    heat_maps({s: 100 * v for s, v in p.items()},
              f"Probability that the fixed designs' working space exceeds {cfg['travel_limit_cm']:g} cm",
              "p_travel (%)", out.fig_env_4, "magma_r", vmin=0.0, fmt="{:.1f}", lost=lost_fixed)
    fixed_rcp, adaptive_rcp = grid("fixed", "rcp"), grid("adaptive", "rcp")
    heat_maps({s: 100 * (1 - adaptive_rcp[s] / fixed_rcp[s]) for s in systems},
              f"RCP gain of adapting over the fixed {road.speed:g} m/s design (negative: the fixed design overruns the "
              "working space)", "RCP gain (%)", out.fig_env_5, "RdBu", fmt="{:.0f}", centre=0.0,
              lost={s: lost_fixed[s] | lost_adaptive[s] for s in systems})

def _grid(frame, systems, roads, speeds, tuning, column):
    """System -> (road x speed) array of one column of the envelope table for one tuning."""
    table = frame[frame["tuning"] == tuning].pivot_table(index=["system", "road"], columns="speed_ms", values=column)
    return {s: table.loc[s].reindex(roads)[speeds].to_numpy() for s in systems}


def _heat_maps(systems, roads, speeds, values, title, label, path, cmap, vmin=None, vmax=None, fmt="{:.2f}", log=False,
               centre=None, lost=None):
    """One heat map per system (rows: roads, columns: speeds); ``lost`` (system -> bool grid): cells where the tyre
    loses contact, greyed and hatched (the linear, always-in-contact model does not hold there)."""
    n = len(systems)
    cols = 4
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.7 * cols + 1.0, 2.3 * rows + 0.9), squeeze=False)
    all_values = np.concatenate([v.ravel() for v in values.values()])
    lo = np.nanmin(all_values) if vmin is None else vmin
    hi = np.nanmax(all_values) if vmax is None else vmax
    if log:
        norm = plt.matplotlib.colors.LogNorm(max(lo, 1e-6), hi)
    elif centre is not None:
        norm = plt.matplotlib.colors.TwoSlopeNorm(centre, min(lo, centre - 1e-9), max(hi, centre + 1e-9))
    else:
        norm = plt.Normalize(lo, hi)
    for ax, s in zip(axes.ravel(), systems):
        image = ax.imshow(values[s], cmap=cmap, norm=norm, aspect="auto", origin="upper")
        ax.set_xticks(range(len(speeds)), [f"{u:g}" for u in speeds], fontsize=6)
        ax.set_yticks(range(len(roads)), roads, fontsize=6)
        ax.set_title(s, fontsize=7)
        for (i, j), v in np.ndenumerate(values[s]):
            ax.text(j, i, fmt.format(v), ha="center", va="center", fontsize=5)
        if lost is not None:
            for i, j in zip(*np.nonzero(lost[s])):
                ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, facecolor=(0.6, 0.6, 0.6, 0.75),
                                           edgecolor="0.25", hatch="////", lw=0))
        ax.grid(False)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    fig.subplots_adjust(left=0.05, right=0.88, top=0.88, bottom=0.05, wspace=0.35, hspace=0.45)
    fig.colorbar(image, cax=fig.add_axes([0.90, 0.15, 0.015, 0.65]), label=label)
    note = "; hatched: the tyre leaves the road (P(lift-off) above the contact limit)" if lost is not None else ""
    fig.suptitle(title + "\nrows: road (ISO class or the thesis's), columns: speed (m/s)" + note)
    save_figure(fig, path)
