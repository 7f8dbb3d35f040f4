"""Figures 5.1-5.10 from the chapter 5 result tables."""

from qsusp.figures.active import active_figures

active_figures(snakemake.input, snakemake.output, snakemake.params)
