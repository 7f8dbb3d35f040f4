"""Five road profiles by eq 3.3 (section 3.2), phases seeded from the config."""

import numpy as np
import pandas as pd

from qsusp.io import write_csv
from qsusp.linear import Band
from qsusp.road import Road, road_profiles

p = snakemake.params.profiles
t = np.arange(int(round(p["duration"] * p["sample_rate"]))) / p["sample_rate"]
profiles = road_profiles(Road(**snakemake.params.road), Band(**snakemake.params.band), t, p["n_profiles"], p["seed"])
table = pd.DataFrame({"t": t, **{f"profile_{k + 1}": y for k, y in enumerate(profiles)}})
write_csv(table, snakemake.output[0], digits=9)
