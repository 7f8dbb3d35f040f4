"""Render the HTML report from the section files, the result files they name and the run's provenance."""

from pathlib import Path

import yaml

from qsusp.io import script_logger, write_text
from qsusp.provenance import collect
from qsusp.report import build_findings, build_report, load_section

log = script_logger(snakemake.log[0], "qsusp.report_html")
outdir = snakemake.params.outdir
sections = []
for path in snakemake.input.sections:
    log.info("section %s", path)
    sections.append(load_section(path, outdir, dict(snakemake.config)))
provenance = collect(Path(snakemake.scriptdir).parents[1], snakemake.config, snakemake.params.benchmarks,
                     rules=snakemake.params.rules)
log.info("commit %s, config hash %s, %d rules timed", provenance.commit, provenance.config_hash,
         int(provenance.timings["seconds"].notna().sum()))
config_text = yaml.safe_dump(dict(snakemake.config), sort_keys=False, default_flow_style=None, width=110)
# findings: the sections' tables, claims and errata, and every input file a finding reader knows
findings = build_findings(sections, snakemake.input.files, outdir)
log.info("%d findings", len(findings))
variables = {"provenance": provenance, "config_text": config_text, "config": dict(snakemake.config)}
html = build_report(sections, snakemake.input.template, snakemake.input.stylesheet, extra=variables, findings=findings)
write_text(html, snakemake.output.html)
# the same report without its chapters: the PDF's front matter (the chapters' pages are rendered by report_part)
write_text(build_report(sections, snakemake.input.template, snakemake.input.stylesheet, extra=variables,
                        findings=findings, part="front"), snakemake.output.front)
log.info("wrote %s (%d sections)", snakemake.output.html, len(sections))
