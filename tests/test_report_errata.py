"""The summary's three numbers per table: cells within tolerance, cells an erratum explains (linked to it), cells
unexplained; and the headline's separate forward reproduction, method reruns and best designs."""

from pathlib import Path

import pandas as pd
import pytest

from qsusp.report import Erratum, build_findings, build_report, compare_table, errata_of, erratum_labels, load_section

ROOT = Path(__file__).resolve().parents[1]


def test_errata_are_strings_or_mappings_with_anchors():
    spec = {"errata": ["plain", {"id": "row-a2", "text": "the printed a2 is wrong",
                                 "explains": [{"table": "T", "rows": [{"group": "a", "no": 2}], "columns": ["rcp"]}]}]}
    plain, linked = errata_of(spec, "ch4")
    assert (plain.id, plain.text, plain.explains) == ("erratum-ch4-1", "plain", ())
    assert linked.id == "erratum-ch4-row-a2" and str(linked) == "the printed a2 is wrong"
    with pytest.raises(ValueError, match="unknown keys"):
        errata_of({"errata": [{"text": "x", "explain": []}]}, "ch4")


def test_cells_beyond_tolerance_are_explained_only_by_an_erratum_that_covers_them():
    frame = pd.DataFrame({"group": ["a", "a", "b"], "no": [1, 2, 1], "rcp": [1.0, 1.05, 1.05],
                          "rcp_thesis": [1.0, 1.0, 1.0], "dtl_n": [800.0, 900.0, 800.0],
                          "dtl_n_thesis": [800.0, 800.0, 800.0]})
    spec = {"name": "T", "file": "t.csv", "key": ["group", "no"], "compare": {"rcp": 0.01, "dtl_n": 0.01}}
    erratum = Erratum("erratum-x-a2", "a2", ({"table": "T", "rows": [{"group": "a", "no": 2}], "columns": ["rcp"]},))
    other_table = Erratum("erratum-x-u", "u", ({"table": "U"},))
    table = compare_table(frame, spec, [other_table, erratum])
    # a2's rcp is explained; a2's dtl_n (another column) and b1's rcp (another row) are not
    assert (table.cells, table.within, table.explained, table.unexplained) == (6, 3, 1, 2)
    assert table.errata == ["erratum-x-a2"]
    whole = Erratum("erratum-x-all", "all", ({"table": "T"},))  # no rows, no columns: the whole table
    table = compare_table(frame, spec, [whole])
    assert (table.within, table.explained, table.unexplained) == (3, 3, 0)


def _outdir(tmp_path):
    (tmp_path / "tables").mkdir()
    pd.DataFrame({"group": ["a", "a", "b"], "no": [1, 2, 1], "rcp": [1.0, 1.2, 1.2],
                  "rcp_thesis": [1.0, 1.0, 1.0]}).to_csv(tmp_path / "tables/t.csv", index=False)
    pd.DataFrame({"group": ["a"], "no": [1], "rcp": [1.5], "rcp_thesis": [1.0]}).to_csv(tmp_path / "tables/own.csv",
                                                                                      index=False)
    section = tmp_path / "five.yaml"
    section.write_text(
        "order: 50\ntitle: 'Chapter 5'\nmethod: '<p>m</p>'\ntables:\n"
        "  - {name: Table 5.9, file: tables/t.csv, key: [group, no], compare: {rcp: 0.01}}\n"
        "  - {name: Table 5.9 (own designs), file: tables/own.csv, key: [group, no], compare: {rcp: 0.01}}\n"
        "figures: []\n"
        "errata:\n  - 'a plain erratum'\n"
        "  - {id: a2, text: 'row a2 was printed from other gains',"
        " explains: [{table: Table 5.9, rows: [{group: a, no: 2}], columns: [rcp]}]}\n")
    return load_section(section, tmp_path)


def test_the_summary_links_each_explained_cell_to_its_erratum(tmp_path):
    section = _outdir(tmp_path)
    forward = section["tables"][0]
    assert (forward.within, forward.explained, forward.unexplained) == (1, 1, 1)
    assert erratum_labels([section]) == {"erratum-five-1": "E1", "erratum-five-a2": "E2"}
    html = build_report([section], ROOT / "report/templates/report.html.j2", ROOT / "report/style.css")
    summary = html[html.index('id="summary"'):html.index('id="findings"')]
    # the forward table's row: 1 / 3 within, 1 explained (linked to E2), 1 unexplained; the rerun apart
    assert '<td>1 / 3</td><td>1 <a href="#erratum-five-a2">E2</a></td>\n<td>1</td>' in summary
    assert "1 / 3 cells within\ntolerance in 1 tables, 1 explained by an erratum, 1\nunexplained." in summary
    assert "<b>Thesis-method reruns</b>" in summary and "0 / 1 in 1 tables" in summary
    errata = html[html.index('<section id="errata">'):]
    assert '<li id="erratum-five-a2"><b>E2. Chapter 5.</b> row a2 was printed from other gains</li>' in errata
    assert '<li id="erratum-five-1"><b>E1. Chapter 5.</b> a plain erratum</li>' in errata
    lines = [f.text for f in build_findings([section])]
    assert any("1 explained by an erratum, 1 unexplained" in line for line in lines)
    assert any('1 explained by <a href="#erratum-five-a2">' in line for line in lines)


def test_a_rerun_is_marked_by_its_name_or_its_section_entry():
    from qsusp.report import is_method_rerun

    frame = pd.DataFrame({"group": ["a"], "no": [1], "rcp": [1.0], "rcp_thesis": [1.0]})
    spec = {"name": "Table 7.9", "file": "t.csv", "key": ["group", "no"], "compare": {"rcp": 0.01}}
    assert not is_method_rerun(compare_table(frame, spec))
    assert is_method_rerun(compare_table(frame, {**spec, "rerun": True}))
    assert is_method_rerun(compare_table(frame, {**spec, "name": "Table 7.9 (own designs)"}))
