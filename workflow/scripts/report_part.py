"""One chapter's part of the PDF report: its section alone through the report's template, rendered by WeasyPrint
(without page footers; the merge, rule report_pdf, numbers the pages), with the layout the merge needs."""

import logging

from qsusp.io import script_logger, write_text
from qsusp.report import build_report, load_section, write_pdf_part

log = script_logger(snakemake.log[0], "qsusp.report_part")
logging.getLogger("weasyprint").handlers[:] = log.handlers  # WeasyPrint's warnings go to the rule's log too
section = load_section(snakemake.input.section, snakemake.params.outdir, dict(snakemake.config))
# the part sits in <outdir>/report/parts: the figures are ../../figures/...
html = build_report([section], snakemake.input.template, snakemake.input.stylesheet,
                    extra={"config": dict(snakemake.config)}, part=section["key"], figure_prefix="../..")
write_text(html, snakemake.output.html)
pages = write_pdf_part(snakemake.output.html, snakemake.output.pdf, snakemake.output.layout,
                       extra={"key": section["key"], "order": section.get("order", 0)})
log.info("wrote %s (%d pages)", snakemake.output.pdf, pages)
