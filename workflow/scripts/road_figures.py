"""Fig 3.1 (road profiles) and Fig 3.2 (the comfort weighting)."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from qsusp.linear import Band
from qsusp.plotting import apply_style, save_figure
from qsusp.weighting import comfort_weighting

apply_style()
profiles = pd.read_csv(snakemake.input.profiles)
shown = profiles[profiles["t"] <= snakemake.params.plot_duration]
columns = [c for c in profiles.columns if c != "t"]
fig, axes = plt.subplots(len(columns), 1, figsize=(7, 1.3 * len(columns) + 0.6), sharex=True, sharey=True)
for ax, column in zip(np.atleast_1d(axes), columns):
    ax.plot(shown["t"], 1000 * shown[column])
    ax.set_ylabel(f"{column.split('_')[-1]}: mm")
np.atleast_1d(axes)[-1].set_xlabel("time (s)")
fig.suptitle("Road profiles of eq 3.3, different phase sets")
fig.tight_layout()
save_figure(fig, snakemake.output.fig_3_1)

band = Band(**snakemake.params.band)
f = np.linspace(band.f_min, band.f_max, 600)
fig, ax = plt.subplots(figsize=(5.5, 3.6))
ax.loglog(f, comfort_weighting(f))
ax.set_xlabel("frequency (Hz)")
ax.set_ylabel("weight on squared acceleration")
ax.set_title("Comfort weighting W2(f) (Fig 3.2)")
fig.tight_layout()
save_figure(fig, snakemake.output.fig_3_2)
