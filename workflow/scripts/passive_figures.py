"""Figures 4.2-4.11 and 4.13-4.15 from the chapter 4 result tables."""

from qsusp.figures.passive import passive_figures

passive_figures(snakemake.input, snakemake.output, snakemake.params)
