"""The PDF report rendered per part (rule report_part) and merged (rule report_pdf, qsusp.report.merge_pdf_parts)."""

import json
import logging
import re
import time
from pathlib import Path

import pandas as pd
import pytest

from qsusp.report import build_report, load_section

ROOT = Path(__file__).resolve().parents[1]
STYLESHEET = ROOT / "report/style.css"
TEMPLATE = ROOT / "report/templates/report.html.j2"


def _document(body):
    return (f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>t</title>"
            f"<style>{STYLESHEET.read_text()}</style></head><body>{body}</body></html>")


def _front():
    """A front matter as the template's front part has it: title page with contents, summary, errata."""
    contents = "".join(f'<li><a href="#{anchor}">{label}</a></li>' for anchor, label in
                       [("summary", "Summary"), ("one", "Chapter one"), ("two", "Chapter two"),
                        ("three", "Chapter three"), ("errata", "Errata")])
    return _document(f'<section class="title-page"><h1>Report</h1><nav class="toc"><h2>Contents</h2>'
                     f'<ul>{contents}</ul></nav></section>'
                     f'<section id="summary"><h2>Summary</h2><p><a href="#two-table">the table of chapter two</a></p>'
                     f'</section><section id="errata"><h2>Errata</h2><p id="E1">an erratum</p></section>')


#: the report's parts: name -> (HTML, its chapters' keys and orders); the first part renders chapters one and three,
#: which chapter two, of the other part, separates in the report
PARTS = {
    # chapter one: two pages, a second one forced, with a link into the other part and one into the front matter;
    # chapter three: one page
    "odd": (_document('<section class="chapter" id="one"><h2>Chapter one</h2><p>first page</p>'
                      '<p style="break-before: page">second page: <a href="#two-table">chapter two\'s table</a>, '
                      '<a href="#E1">erratum E1</a>, <a href="#one">this chapter</a>, '
                      '<a href="#nowhere">a lost link</a></p></section>'
                      '<section class="chapter" id="three"><h2>Chapter three</h2><p>third chapter</p></section>'),
            [("three", 2), ("one", 0)]),
    # chapter two: a portrait page and a landscape one (the report's wide tables)
    "two": (_document('<section class="chapter" id="two"><h2>Chapter two</h2><p>portrait</p>'
                      '<div class="landscape" id="two-table"><h3>A wide table</h3></div></section>'),
            [("two", 1)]),
}


@pytest.fixture(scope="module")
def merged(tmp_path_factory):
    pytest.importorskip("weasyprint")
    pytest.importorskip("pypdf")
    from qsusp.report import merge_pdf_parts, write_pdf_part

    folder = tmp_path_factory.mktemp("pdf")
    records = []
    handler = logging.Handler()
    handler.emit = records.append
    for name in ("weasyprint", "qsusp.report"):
        logging.getLogger(name).addHandler(handler)
    parts = []
    for key, (html, chapters) in PARTS.items():
        (folder / f"{key}.html").write_text(html)
        write_pdf_part(folder / f"{key}.html", folder / f"{key}.pdf", folder / f"{key}.json", chapters,
                       extra={"part": key})
        parts.append((folder / f"{key}.pdf", json.loads((folder / f"{key}.json").read_text())))
    (folder / "front.html").write_text(_front())
    (folder / "report.html").write_text("the whole report")  # the identifier's source
    pages = merge_pdf_parts(folder / "front.html", parts, STYLESHEET, folder / "report.pdf", folder / "report.html")
    for name in ("weasyprint", "qsusp.report"):
        logging.getLogger(name).removeHandler(handler)
    return folder, parts, pages, records


def _dest_page(reader, name):
    return reader.get_page_number(reader.named_destinations[name].page)


def test_a_part_records_its_anchors_and_the_links_that_leave_it(merged):
    _, parts, _, _ = merged
    one = parts[0][1]
    assert one["part"] == "odd" and len(one["pages"]) == 3 and one["anchors"]["one"][0] == 0
    # each chapter's pages in the part, in the report's order whatever order the chapters were named in
    assert one["chapters"] == [["one", 0, 0, 2], ["three", 2, 2, 3]] and parts[1][1]["chapters"] == [["two", 1, 0, 2]]
    # the links to chapter two and to the erratum leave the part (page 2), the link to itself stays
    assert sorted(target for page, target, _ in one["links"]) == ["E1", "nowhere", "two-table"]
    assert all(page == 1 for page, _, _ in one["links"])
    width, height = one["pages"][0]
    assert (round(width), round(height)) == (595, 842)  # A4 portrait, in points
    assert [round(v) for v in parts[1][1]["pages"][1]] == [842, 595]  # the wide table's landscape page


def test_merged_pages_are_numbered_globally(merged):
    from pypdf import PdfReader

    folder, _, pages, _ = merged
    reader = PdfReader(folder / "report.pdf")
    # title, summary, chapter one (2), chapter two (2), chapter three (from the first part again), errata
    assert pages == len(reader.pages) == 8
    texts = [page.extract_text() for page in reader.pages]
    assert "page 1 of" not in texts[0]  # no footer on the title page, as @page :first has it
    for number, text in enumerate(texts[1:], start=2):
        assert f"qsusp reproduction report \u2014 page {number} of 8" in text, (number, text)
    assert "second page" in texts[3] and "portrait" in texts[4] and "A wide table" in texts[5]
    assert "third chapter" in texts[6] and "an erratum" in texts[7]
    assert reader.pages[5].mediabox.width > reader.pages[5].mediabox.height  # landscape kept


def test_contents_give_each_anchor_its_global_page(merged):
    from pypdf import PdfReader

    folder, _, _, _ = merged
    reader = PdfReader(folder / "report.pdf")
    contents = reader.pages[0].extract_text()
    numbers = {label: int(number) for label, number in
               re.findall(r"(Summary|Chapter one|Chapter two|Chapter three|Errata)\s*\.+\s*(\d+)", contents)}
    assert numbers == {"Summary": 2, "Chapter one": 3, "Chapter two": 5, "Chapter three": 7, "Errata": 8}


def test_links_between_parts_point_at_the_right_page(merged):
    from pypdf import PdfReader

    folder, _, _, _ = merged
    reader = PdfReader(folder / "report.pdf")
    assert _dest_page(reader, "two-table") == 5 and _dest_page(reader, "E1") == 7 and _dest_page(reader, "one") == 2
    assert _dest_page(reader, "three") == 6

    def targets(page):
        return sorted(str(a.get_object()["/Dest"]) for a in reader.pages[page].get("/Annots", [])
                      if "/Dest" in a.get_object())

    assert "two-table" in targets(3) and "E1" in targets(3) and "one" in targets(3)  # part -> part, part -> front
    assert "two-table" in targets(1)  # front matter -> a part
    assert {"summary", "one", "two", "three", "errata"} <= set(targets(0))  # the contents
    annotation = next(a.get_object() for a in reader.pages[3]["/Annots"] if a.get_object()["/Dest"] == "two-table")
    x1, y1, x2, y2 = (float(v) for v in annotation["/Rect"])
    assert 0 < x1 < x2 < 595 and 0 < y2 < y1 < 842  # where the link's text is, on the page
    outline = [(item.title, reader.get_destination_page_number(item)) for item in reader.outline
               if not isinstance(item, list)]
    assert outline[0] == ("Report", 0)
    children = [(item.title, reader.get_destination_page_number(item)) for item in reader.outline[1]
                if not isinstance(item, list)]
    assert [title for title, _ in children] == ["Contents", "Summary", "Chapter one", "Chapter two", "Chapter three",
                                                "Errata"]
    assert ("Chapter one", 2) in children and ("Chapter two", 4) in children and ("Chapter three", 6) in children
    assert ("Errata", 7) in children


def test_only_a_link_to_no_anchor_of_the_report_is_reported_and_dropped(merged):
    from pypdf import PdfReader

    folder, _, _, records = merged
    # the links between pieces are no errors of WeasyPrint's; the one whose target the whole report lacks is named
    assert [record.getMessage() for record in records if "anchor" in record.getMessage()] == \
        ["no anchor #nowhere for an internal link"]
    reader = PdfReader(folder / "report.pdf")
    targets = {str(a.get_object().get("/Dest")) for page in reader.pages for a in page.get("/Annots", [])}
    assert "nowhere" not in targets and "two-table" in targets


def test_a_second_merge_gives_the_same_bytes(merged, monkeypatch):
    from qsusp.report import merge_pdf_parts

    folder, parts, _, _ = merged
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    time.sleep(1.1)  # the clock has moved: font subsets and dates would differ
    merge_pdf_parts(folder / "front.html", parts, STYLESHEET, folder / "again.pdf", folder / "report.html")
    assert (folder / "again.pdf").read_bytes() == (folder / "report.pdf").read_bytes()
    from pypdf import PdfReader

    identifier = PdfReader(folder / "again.pdf").trailer["/ID"]
    assert identifier[0] == identifier[1] and len(identifier[0]) == 32  # the report's hash, not random


def test_a_broken_part_leaves_no_report(merged, tmp_path):
    from qsusp.report import merge_pdf_parts

    folder, parts, _, _ = merged
    (tmp_path / "one.pdf").write_bytes(b"%PDF-1.7\nnot a finished PDF")  # a part cut short
    broken = [(tmp_path / "one.pdf", parts[0][1]), parts[1]]
    with pytest.raises(Exception):
        merge_pdf_parts(folder / "front.html", broken, STYLESHEET, tmp_path / "report.pdf", folder / "report.html")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["one.pdf"]  # no report.pdf, no temporary file


def test_a_part_whose_chapters_are_not_where_it_says_is_refused(tmp_path):
    pytest.importorskip("weasyprint")
    from qsusp.report import write_pdf_part

    (tmp_path / "two.html").write_text(PARTS["two"][0])
    with pytest.raises(ValueError, match="no chapter anchor #three"):
        write_pdf_part(tmp_path / "two.html", tmp_path / "two.pdf", tmp_path / "two.json", [("two", 1), ("three", 2)])
    assert not (tmp_path / "two.json").exists() and not (tmp_path / "two.pdf").exists()


def test_the_parts_are_the_report_cut_at_its_chapters(tmp_path):
    """build_report's parts: the front matter is the report without its chapters, a chapter's part is its section of
    the report, with the same document head (stylesheet), so its pages are laid out alike."""
    for name in ("tables", "report"):
        (tmp_path / name).mkdir()
    pd.DataFrame({"group": ["a"], "no": [1], "rcp": [1.0], "rcp_thesis": [1.0]}).to_csv(tmp_path / "tables/t.csv",
                                                                                     index=False)
    sections = []
    for order, key in enumerate(["first", "second"]):
        (tmp_path / f"{key}.yaml").write_text(
            f"order: {order}\ntitle: '{key}'\nmethod: '<p>{key} method</p>'\n"
            f"tables:\n  - {{name: Table {order}, file: tables/t.csv, key: [group, no], compare: {{rcp: 0.01}}}}\n"
            f"figures: []\nerrata:\n  - 'an erratum of {key}'\n")
        sections.append(load_section(tmp_path / f"{key}.yaml", tmp_path))
    whole = build_report(sections, TEMPLATE, STYLESHEET)
    front = build_report(sections, TEMPLATE, STYLESHEET, part="front")
    chapter = build_report([sections[1]], TEMPLATE, STYLESHEET, part="second")
    head = whole[:whole.index("<body>")]
    assert front.startswith(head) and chapter.startswith(head)
    assert 'class="chapter"' not in front and 'id="errata"' in front and 'href="#second"' in front
    assert chapter.count("<section") == 1 and 'id="errata"' not in chapter
    section = re.search(r'<section class="chapter" id="second">.*?</section>', whole, re.S).group(0)
    assert section in chapter
    # the whole report is the front matter with the chapters between findings and errata
    chapters = re.findall(r'<section class="chapter".*?</section>', whole, re.S)
    without_chapters = whole
    for chapter_html in chapters:
        without_chapters = without_chapters.replace(chapter_html, "")
    assert len(chapters) == 2 and without_chapters.split() == front.split()  # (up to the blank lines between)
    with pytest.raises(ValueError, match="no section"):
        build_report(sections, TEMPLATE, STYLESHEET, part="third")


@pytest.mark.workflow
def test_the_study_pdf_is_its_parts_merged(finished_study):
    from pypdf import PdfReader

    report = finished_study.outdir / "report"
    layouts = [json.loads(path.read_text()) for path in sorted((report / "parts").glob("*.json"))]
    chapters = re.findall(r'<section class="chapter" id="([^"]+)">', (report / "report.html").read_text())
    rendered = [chapter for layout in layouts for chapter in layout["chapters"]]
    assert sorted(key for key, *_ in rendered) == sorted(chapters)  # every chapter of the report in one part
    assert len(layouts) < len(chapters)  # (the parts group chapters)
    reader = PdfReader(report / "report.pdf")
    total = len(reader.pages)
    assert total > sum(len(layout["pages"]) for layout in layouts)  # the parts and the front matter
    assert f"page {total} of {total}" in reader.pages[-1].extract_text()
    # every chapter starts on the page its part gives it, counted from the first chapter's page
    by_order = sorted(rendered, key=lambda chapter: chapter[1])
    chapter_page = _dest_page(reader, by_order[0][0])
    page = chapter_page
    for key, _, first, end in by_order:
        assert _dest_page(reader, key) == page, key
        page += end - first
    contents = reader.pages[0].extract_text()
    assert re.search(rf"\.\s*{chapter_page + 1}\b", contents)  # its page in the contents
    assert f"page {chapter_page + 1} of {total}" in reader.pages[chapter_page].extract_text()
