"""Temporary files never outlive their job, and the PDF report is byte-identical from the same HTML."""

import os
import subprocess
import sys
import time

import pandas as pd
import pytest
from conftest import HANG_GUARD_S

from qsusp.io import atomic_path, remove_stale_temporaries, write_csv


def _dead_pid():
    process = subprocess.Popen([sys.executable, "-c", "pass"])
    process.wait()
    return process.pid


def test_a_killed_writer_s_temporary_is_removed_by_the_next_writer(tmp_path):
    target = tmp_path / "report.pdf"
    stale = tmp_path / f".report.pdf.{_dead_pid()}.tmp.pdf"  # what kill -9 during report_pdf leaves
    stale.write_bytes(b"%PDF-half")
    live = tmp_path / f".report.pdf.{os.getppid()}.tmp.pdf"  # a writer still running: left alone
    live.write_bytes(b"%PDF-busy")
    other = tmp_path / f".table.csv.{_dead_pid()}.tmp.csv"  # another target's: left to its own writer
    other.write_text("x")
    with atomic_path(target) as temporary:
        temporary.write_bytes(b"%PDF-1.7 whole")
    assert target.read_bytes() == b"%PDF-1.7 whole"
    assert not stale.exists() and live.exists() and other.exists()
    write_csv(pd.DataFrame({"a": [1]}), tmp_path / "table.csv")
    assert not other.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["report.pdf", live.name, "table.csv"])
    assert remove_stale_temporaries(target) == []


def test_a_killed_process_leaves_nothing_after_the_rerun(tmp_path):
    target = tmp_path / "out.csv"
    code = ("import os, signal, sys; from qsusp.io import atomic_path\n"
            f"with atomic_path({str(target)!r}) as t:\n    t.write_text('half'); os.kill(os.getpid(), signal.SIGKILL)\n")
    subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": os.getcwd()}, timeout=HANG_GUARD_S)
    assert [p.name for p in tmp_path.iterdir()][0].startswith(".out.csv.")  # the killed job's temporary
    write_csv(pd.DataFrame({"a": [1]}), target)  # the rerun
    assert [p.name for p in tmp_path.iterdir()] == ["out.csv"]


def test_pdf_is_byte_identical_from_the_same_html(tmp_path, monkeypatch):
    pytest.importorskip("weasyprint")
    from qsusp.report import write_pdf

    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    html = tmp_path / "report.html"
    html.write_text("<html><head><title>qsusp</title></head><body><h1>Report</h1><p>RCP 1.139</p></body></html>")
    write_pdf(html, tmp_path / "a.pdf")
    time.sleep(1.1)  # the clock has moved: font subsets and dates would differ
    write_pdf(html, tmp_path / "b.pdf")
    assert (tmp_path / "a.pdf").read_bytes() == (tmp_path / "b.pdf").read_bytes()
    assert "SOURCE_DATE_EPOCH" not in os.environ
    html.write_text(html.read_text().replace("1.139", "1.140"))
    write_pdf(html, tmp_path / "c.pdf")
    assert (tmp_path / "c.pdf").read_bytes() != (tmp_path / "a.pdf").read_bytes()
