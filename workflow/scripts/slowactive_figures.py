"""Figures 7.2-7.11 from the chapter 7 result tables."""

from qsusp.figures.slowactive import slowactive_figures

slowactive_figures(snakemake.input, snakemake.output, snakemake.params)
