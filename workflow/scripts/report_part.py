"""One part of the PDF report: its chapters' sections alone through the report's template, rendered by WeasyPrint
(without page footers; the merge, rule report_pdf, numbers the pages), with the layout the merge needs."""

import logging

from qsusp.io import script_logger, write_text
from qsusp.report import build_report, load_section, write_pdf_part

log = script_logger(snakemake.log[0], "qsusp.report_part")
logging.getLogger("weasyprint").handlers[:] = log.handlers  # WeasyPrint's warnings go to the rule's log too
sections = [load_section(path, snakemake.params.outdir, dict(snakemake.config)) for path in snakemake.input.sections]
# the part sits in <outdir>/report/parts: the figures are ../../figures/...
html = build_report(sections, snakemake.input.template, snakemake.input.stylesheet,
                    extra={"config": dict(snakemake.config)}, part=[s["key"] for s in sections], figure_prefix="../..")
write_text(html, snakemake.output.html)
pages = write_pdf_part(snakemake.output.html, snakemake.output.pdf, snakemake.output.layout,
                       [(s["key"], s.get("order", 0)) for s in sections], extra={"part": snakemake.wildcards.part})
log.info("wrote %s (%d pages: %s)", snakemake.output.pdf, pages, ", ".join(s["key"] for s in sections))
