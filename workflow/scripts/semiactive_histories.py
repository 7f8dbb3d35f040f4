"""Time histories of the systems of Figs 6.7-6.11 (road, demanded and delivered damper force, SWS)."""

import pandas as pd

from qsusp import QuarterCar
from qsusp import semiactive as sa
from qsusp.io import read_thesis_table, script_logger, write_csv
from qsusp.parallel import use_threads

log = script_logger(snakemake.log[0])
use_threads(snakemake.threads)  # numba's parallel loops get the job's threads, no more
p = snakemake.params.semiactive
vehicle = QuarterCar(**snakemake.params.vehicle)
profiles, fs = sa.profile_arrays(pd.read_csv(snakemake.input.profiles))
y = profiles[p["history_profile"] - 1]
FAMILY = sa.TABLE_FAMILIES
frames = []
# in figure order (6.7 before 6.10: the canonical config sorts the figures' names as text)
for figure, (table, group, no) in sorted(p["histories"].items(), key=lambda item: tuple(map(int, item[0].split(".")))):
    thesis = read_thesis_table(snakemake.input[table])
    row = thesis[(thesis["group"] == group) & (thesis["no"] == no)]
    law = sa.semiactive_law(row[["k1", "k2", "k3", "k4"]].to_numpy()[0], FAMILY[table], name=f"{table} {no}({group})")
    h = sa.simulate_history(vehicle, law, y[None, :], fs, lag=p["lag"], time_constant=p["time_constant"],
                            substeps=p["substeps"], transient=p["transient"])
    frames.append(pd.DataFrame({"figure": figure, "table": table, "group": group, "no": no, "t": h.t,
                                "road": h.road[0], "demanded": h.demanded[0], "delivered": h.delivered[0],
                                "sws": h.sws[0], "body_acceleration": h.body_acceleration[0],
                                "tyre_load": h.tyre_load[0], "on": h.on[0]}))
    log.info("Fig %s: %s %d(%s), off %.1f %% of the record", figure, table, no, group, 100 * (1 - h.on[0].mean()))
write_csv(pd.concat(frames, ignore_index=True), snakemake.output[0])
log.info("%s", sa.kernel_summary())  # loaded from the cache semiactive_kernel filled, not compiled
