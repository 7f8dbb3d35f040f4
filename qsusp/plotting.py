"""Figure style and the figure types shared by several chapters.

Plotting is kept apart from the numerics: functions take arrays and return
matplotlib figures; workflow scripts save them.
"""

import os
from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from numpy.typing import ArrayLike  # noqa: E402

from .weighting import comfort_weighting  # noqa: E402

__all__ = ["apply_style", "response_figure", "tradeoff_figure", "save_figure", "OUTPUT_LABELS"]

OUTPUT_LABELS = (
    ("weighted body acceleration", "(m/s$^2$)/m", "(m/s$^2$)$^2$/Hz"),
    ("dynamic tyre load", "N/m", "N$^2$/Hz"),
    ("suspension working space", "m/m", "m$^2$/Hz"),
)


def apply_style() -> None:
    """The report's one figure style (sizes legible in the HTML and the A4 PDF)."""
    plt.rcParams.update({
        "figure.dpi": 100,
        "savefig.dpi": 150,
        "font.size": 9,
        "axes.titlesize": 9,
        "axes.labelsize": 9,
        "legend.fontsize": 8,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "lines.linewidth": 1.4,
        "axes.prop_cycle": plt.cycler(color=["#1f4e79", "#c0392b", "#2e8b57", "#8e44ad", "#d35400", "#555555",
                                             "#17becf", "#b8860b"]),
        "svg.hashsalt": "qsusp",
    })


def response_figure(f: ArrayLike, response: ArrayLike, psd: ArrayLike, labels: Sequence[str],
                    title: str | None = None) -> "matplotlib.figure.Figure":
    """Frequency responses (top) and output PSDs (bottom) of several systems.

    Parameters
    ----------
    f : ndarray, shape (nf,)
        Hz.
    response : ndarray, shape (nsys, nf, 3)
        Responses per metre of road, complex or magnitudes (as from
        ``qsusp.linear.frequency_response`` or ``qsusp.io.response_arrays``); the
        acceleration is shown weighted by sqrt(W2).
    psd : ndarray, shape (nsys, nf, 3)
        Output PSDs (as from ``qsusp.linear.output_psd``).
    labels : sequence of str
        One legend entry per system.
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    apply_style()
    gain = np.abs(response).copy()
    gain[..., 0] *= np.sqrt(comfort_weighting(f))
    fig, axes = plt.subplots(2, 3, figsize=(10, 5.6), sharex=True)
    for i, (name, unit_h, unit_psd) in enumerate(OUTPUT_LABELS):
        for k, label in enumerate(labels):
            axes[0, i].semilogy(f, gain[k, :, i], label=label)
            axes[1, i].plot(f, psd[k, :, i], label=label)
        axes[0, i].set_title(name)
        axes[0, i].set_ylabel(f"|H| {unit_h}")
        axes[1, i].set_ylabel(f"PSD {unit_psd}")
        axes[1, i].set_xlabel("frequency (Hz)")
    axes[0, 0].legend()
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def tradeoff_figure(groups: dict, title: str | None = None) -> "matplotlib.figure.Figure":
    """RCP against DTL, one curve per working-space group (Figs 4.10, 5.9, ...).

    Parameters
    ----------
    groups : dict
        label -> (rcp array, dtl array[, point labels]).
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    apply_style()
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    for label, values in groups.items():
        rcp, dtl = values[0], values[1]
        ax.plot(dtl, rcp, "o-", label=label)
        if len(values) > 2:
            for x, y, text in zip(dtl, rcp, values[2]):
                ax.annotate(str(text), (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7)
    ax.set_xlabel("dynamic tyre load, r.m.s. (N)")
    ax.set_ylabel("ride comfort parameter (m/s$^2$)")
    ax.legend()
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return fig


def save_figure(fig: "matplotlib.figure.Figure", path: "str | os.PathLike") -> None:
    """Save a figure as PNG without time-stamped metadata (reruns are byte-identical) atomically, and close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : path-like
        Where to write it (``.png``).
    """
    from .io import atomic_path

    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    if isinstance(fig.get_layout_engine(), PlaceHolderLayoutEngine):
        # what fig.tight_layout() leaves behind: a layout engine that does nothing, but whose presence makes
        # savefig draw the whole figure twice (a dry run for a layout engine, then the image); the figure is
        # laid out already, so it is drawn once (the same pixels, a third less CPU per figure)
        fig._layout_engine = None
    try:
        with atomic_path(path) as temporary:
            fig.savefig(temporary, metadata={"Software": None})
    finally:
        plt.close(fig)
