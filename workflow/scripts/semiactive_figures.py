"""Figs 6.4-6.6 (RCP against DTL of the Table 6.1-6.3 systems) and 6.7-6.11 (time histories)."""

from qsusp.figures.semiactive import semiactive_figures

semiactive_figures(snakemake.input, snakemake.output, snakemake.params)
