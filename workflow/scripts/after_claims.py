"""The after chapter's numbers: per inerter layout its largest gain and where, the share of the passive-to-active
RCP gap an inerter strut recovers, the preview saturation and the preview claim (computed in qsusp; the report reads
these tables)."""

import pandas as pd

from qsusp.compare import Claim, claims_frame
from qsusp.inerter import gap_recovered, layout_summary
from qsusp.io import script_logger, write_csv
from qsusp.preview import preview_claim, preview_saturation

log = script_logger(snakemake.log[0])
p = snakemake.params.preview
inerter, active = pd.read_csv(snakemake.input.inerter), pd.read_csv(snakemake.input.inerter_active)
sweep, best = pd.read_csv(snakemake.input.preview), pd.read_csv(snakemake.input.preview_best)

summary = layout_summary(inerter)
gaps = gap_recovered(inerter, active)
saturation = preview_saturation(sweep, p["claim_step_s"], p["claim_gain_pct"])
claim = preview_claim(best, p["claim_preview_s"])
write_csv(summary, snakemake.output.layouts)
write_csv(gaps, snakemake.output.gaps)
write_csv(saturation, snakemake.output.saturation)

top = gaps.loc[gaps["recovered_pct"].idxmax()] if len(gaps) else None
claims = [
    Claim("a passive inerter strut recovers X % of the RCP gap between the best passive strut and the full-state "
          "active law at equal SWS and DTL", "after",
          "; ".join(f"{r.sws_target_cm:g} cm, {r.dtl_target_n:.0f} N: conventional {r.rcp_conventional:.4f}, "
                    f"{r.best_layout} {r.rcp_layout:.4f}, full state {r.rcp_active:.4f} m/s2: {r.recovered_pct:.2f} %"
                    for r in gaps.itertuples()) + " (tables/inerter_gap.csv); X is the largest",
          float(top["recovered_pct"]) if top is not None else float("nan"),
          bool(top is not None and top["recovered_pct"] > 0), "after_inerter_gap"),
    Claim(f"a preview of {p['claim_preview_s']:g} s buys Y % RCP over the full-state law", "after",
          f"least-RCP preview laws at each Table 5.1 row's SWS and DTL against the row's law: mean "
          f"{claim['mean_pct']:.2f} %, {claim['min_pct']:.2f}-{claim['max_pct']:.2f} % over {claim['rows']} rows met "
          f"(tables/preview_best.csv)", claim["mean_pct"], bool(claim["rows"] > 0 and claim["mean_pct"] > 0),
          "after_preview_gain"),
    Claim(f"beyond a preview of T s a further {p['claim_step_s']:g} s buys less than {p['claim_gain_pct']:g} % RCP",
          "after", "Table 5.1's weights with preview (tables/preview.csv): T per row "
          + ", ".join(f"{r.group}{r.no} {r.saturation_s:g} s" for r in saturation.itertuples())
          + " (tables/preview_saturation.csv); T is the largest", float(saturation["saturation_s"].max()),
          bool(saturation["saturation_s"].notna().all()), "after_preview_saturation"),
]
for c in claims:
    log.info("%s: %.4g (%s)", c.id, c.value, c.evidence)
write_csv(claims_frame(claims), snakemake.output.claims)
