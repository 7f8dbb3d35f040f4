"""Five road profiles by eq 3.3 (section 3.2), phases seeded from the config."""

import numpy as np
import pandas as pd

from qsusp.io import write_csv
from qsusp.linear import Band
from qsusp.road import Road, random_phases, sine_sum_profiles

p = snakemake.params.profiles
band = Band(**snakemake.params.band)
road = Road(**snakemake.params.road)
f = band.frequencies
t = np.arange(int(round(p["duration"] * p["sample_rate"]))) / p["sample_rate"]
phases = random_phases(p["n_profiles"], f.size, p["seed"])
profiles = sine_sum_profiles(t, f, road.psd(f), band.df, phases)
table = pd.DataFrame({"t": t, **{f"profile_{k + 1}": y for k, y in enumerate(profiles)}})
write_csv(table, snakemake.output[0], digits=9)
