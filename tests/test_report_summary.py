"""The summary separates the forward reproduction from the thesis-method reruns."""

from qsusp.report import ComparedTable, build_findings, is_method_rerun


def table(name, within, cells):
    return ComparedTable(name, "", f"tables/{name}.csv", [], [], cells=cells, within=within, compared=True)


def test_reruns_are_counted_apart_from_the_forward_reproduction():
    forward, rerun = table("Table 5.1", 9, 10), table("Table 5.1 (own designs)", 2, 10)
    assert not is_method_rerun(forward) and is_method_rerun(rerun)
    found = [f.text for f in build_findings([{"title": "ch5", "tables": [forward, rerun]}]) if f.source == "summary"]
    assert found[0].startswith("1 tables compared with the thesis: 0 entirely within tolerance; 9 of 10")
    assert found[1].startswith("Thesis-method reruns (own designs), apart: 1 tables, 2 of 10")
