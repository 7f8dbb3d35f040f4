"""ISO 2631-1 Wk, BS 6841 Wb and the thesis's W2 on the analysis band; the ISO 8608 classes and the thesis's road."""

import pandas as pd

from qsusp import Band, Road
from qsusp.io import read_thesis_table, write_csv
from qsusp.road import ISO_CLASSES, gd_n0, iso_class_bounds, iso_class_of, iso_gd_n0
from qsusp.weighting import WB, WK, w2_amplitude, wb, wk

f = Band(**snakemake.params.band).frequencies
write_csv(pd.DataFrame({"f_hz": f, "w2": w2_amplitude(f), "wk": wk(f), "wb": wb(f)}), snakemake.output.weightings)

# The filters against the standards' tabulated factors (w_thesis: the standard's value).
table = read_thesis_table(snakemake.input.tabulated)
filters = {"wk": WK, "wb": WB}
check = table.assign(w_thesis=table["w"], w=[float(filters[n](x)) for n, x in zip(table["weighting"], table["f_hz"])],
                     in_band=(table["f_hz"] >= f.min()) & (table["f_hz"] <= f.max()))
write_csv(check[["weighting", "f_hz", "in_band", "w", "w_thesis"]], snakemake.output.check)

# the classes at the envelope's waviness (ISO 8608's w = 2 by default), the thesis's road at its own slope
rows = [{"road_class": c, "gd_n0_m3": iso_gd_n0(c), "gd_lower_m3": iso_class_bounds(c)[0],
         "gd_upper_m3": iso_class_bounds(c)[1], "iso_class": c, "waviness": snakemake.params.waviness} for c in ISO_CLASSES]
road = Road(**snakemake.params.road)
gd = gd_n0(road)
thesis_class = iso_class_of(gd)
lower, upper = iso_class_bounds(thesis_class)
rows.append({"road_class": "thesis", "gd_n0_m3": gd, "gd_lower_m3": lower, "gd_upper_m3": upper,
             "iso_class": thesis_class, "waviness": road.exponent})
write_csv(pd.DataFrame(rows), snakemake.output.road_classes, digits=8)
