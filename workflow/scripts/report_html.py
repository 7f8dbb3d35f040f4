"""Render the HTML report from the section files and the result files they name."""

from pathlib import Path

from qsusp.report import build_report, load_section

outdir = snakemake.params.outdir
sections = [load_section(path, outdir) for path in snakemake.input.sections]
html = build_report(sections, snakemake.input.template, snakemake.input.stylesheet)
Path(snakemake.output.html).write_text(html)
