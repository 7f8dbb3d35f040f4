"""The PDF report: the front matter rendered by WeasyPrint and merged with the chapters' parts (rule report_part)
in the report's order, with global page numbers, contents, links and outline (qsusp.report.merge_pdf_parts)."""

import json
import logging
from pathlib import Path

from qsusp.io import script_logger
from qsusp.report import merge_pdf_parts

log = script_logger(snakemake.log[0], "qsusp.report_pdf")
# WeasyPrint's own warnings (unsupported CSS and so on) go to the rule's log too
logging.getLogger("weasyprint").handlers[:] = log.handlers
# (the merge puts the parts' chapters in the report's order by their layouts)
parts = [(pdf, json.loads(Path(layout).read_text()))
         for pdf, layout in zip(snakemake.input.parts, snakemake.input.layouts)]
pages = merge_pdf_parts(snakemake.input.front, parts, snakemake.input.stylesheet, snakemake.output.pdf,
                        identifier_path=snakemake.input.html)
log.info("wrote %s (%d pages from %d parts, %.1f MB)", snakemake.output.pdf, pages, len(parts),
         Path(snakemake.output.pdf).stat().st_size / 1e6)
