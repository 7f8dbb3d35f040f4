"""The PDF report: WeasyPrint renders the same HTML (its relative figure paths resolve beside it)."""

import logging
from pathlib import Path

from qsusp.io import script_logger
from qsusp.report import write_pdf

log = script_logger(snakemake.log[0], "qsusp.report_pdf")
# WeasyPrint's own warnings (unsupported CSS and so on) go to the rule's log too
logging.getLogger("weasyprint").handlers[:] = log.handlers
pages = write_pdf(snakemake.input.html, snakemake.output.pdf)
log.info("wrote %s (%d pages, %.1f MB)", snakemake.output.pdf, pages, Path(snakemake.output.pdf).stat().st_size / 1e6)
