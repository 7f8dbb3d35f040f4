"""Appendix figures A.2-A.8 from the map tables (plotting only)."""

from qsusp.figures.adjustable import adjustable_figures

adjustable_figures(snakemake.input, snakemake.output, snakemake.params)
