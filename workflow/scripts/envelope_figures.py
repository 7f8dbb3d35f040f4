"""Envelope figures: ISO 8608 class bands with the thesis's road, the weightings, and per-system heat maps of a_w,
p_travel and the adaptive gain over road x speed."""

from qsusp.figures.envelope import envelope_figures

envelope_figures(snakemake.input, snakemake.output, snakemake.params)
