import pandas as pd
import pytest

from qsusp.report import compare_table, format_number, load_section


def test_compare_table_marks_cells_beyond_tolerance():
    frame = pd.DataFrame({"group": ["a", "a"], "no": [1, 2], "rcp": [1.0, 1.05], "rcp_thesis": [1.005, 1.0],
                          "pct": [9.0, 7.0], "pct_thesis": [9.2, 9.0]})
    spec = {"name": "Table X", "file": "t.csv", "key": ["group", "no"],
            "compare": {"rcp": 0.01, "pct": {"abs": 0.5}}}
    table = compare_table(frame, spec)
    assert table.header == ["group", "no", "rcp", "rcp (thesis)", "deviation", "pct", "pct (thesis)", "deviation"]
    assert table.cells == 4 and table.within == 2
    classes = [[c["cls"] for c in row if c["cls"] in ("ok", "bad")] for row in table.rows]
    assert classes == [["ok", "ok"], ["bad", "bad"]]
    assert table.worst == pytest.approx(2.0)


def test_missing_thesis_column_is_an_error():
    with pytest.raises(KeyError, match="rcp_thesis"):
        compare_table(pd.DataFrame({"rcp": [1.0]}), {"name": "T", "file": "t.csv", "compare": {"rcp": 0.01}})


def test_format_number():
    assert [format_number(v) for v in (1.23456, 978.4, 30118.2, 3, True)] == ["1.235", "978.4", "30118", "3", "yes"]


def test_section_keeps_a_column_named_no(tmp_path):
    (tmp_path / "tables").mkdir()
    pd.DataFrame({"group": ["a"], "no": [1], "x": [1.0], "x_thesis": [1.0]}).to_csv(tmp_path / "tables/t.csv", index=False)
    section = tmp_path / "s.yaml"
    section.write_text("title: T\nmethod: '<p>{{ tables.T.x[0] }}</p>'\ntables:\n"
                       "  - {name: T, file: tables/t.csv, key: [group, no], compare: {x: 0.01}}\n")
    loaded = load_section(section, tmp_path)
    assert loaded["tables"][0].header[:2] == ["group", "no"]
    assert loaded["method"] == "<p>1.0</p>"
