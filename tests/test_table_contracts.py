"""Every reader of a results table checks it against its contract and stops naming the file."""

import numpy as np
import pandas as pd
import pytest

from qsusp.io import ResultsTableError, read_results_table, write_csv


@pytest.fixture
def design_table(tmp_path):
    """A Table 4.1-like design table: groups a, b, c of five rows each."""
    rows = [{"group": g, "no": n, "sws_cm": sws, "rcp": 1.0 + 0.1 * n, "dtl_n": 900.0 - n, "ks": 1e4 * n,
             "cs": 500.0 + n} for g, sws in zip("abc", (1.5, 2.0, 2.5)) for n in range(1, 6)]
    path = tmp_path / "table_4_1.csv"
    write_csv(pd.DataFrame(rows), path)
    return path


def read(path):
    return read_results_table(path, columns=["ks", "cs"], finite=["sws_cm", "rcp", "dtl_n"], design_rows=True)


def test_an_intact_table_reads(design_table):
    assert len(read(design_table)) == 15


@pytest.mark.parametrize("damage", ["last row removed", "a middle row removed", "half its bytes", "a NaN",
                                    "empty", "a column dropped", "binary garbage"])
def test_a_damaged_table_stops_its_reader_naming_the_file(design_table, damage):
    lines = design_table.read_text().splitlines(keepends=True)
    data = design_table.read_bytes()
    if damage == "last row removed":
        design_table.write_text("".join(lines[:-1]))
    elif damage == "a middle row removed":
        design_table.write_text("".join(lines[:7] + lines[8:]))
    elif damage == "half its bytes":
        design_table.write_bytes(data[:len(data) // 2])
    elif damage == "a NaN":
        frame = pd.read_csv(design_table)
        frame.loc[4, "rcp"] = np.nan
        frame.to_csv(design_table, index=False)
    elif damage == "empty":
        design_table.write_bytes(b"")
    elif damage == "a column dropped":
        pd.read_csv(design_table).drop(columns="dtl_n").to_csv(design_table, index=False)
    else:
        design_table.write_bytes(bytes(range(256)) * 4)
    with pytest.raises(ResultsTableError, match=str(design_table)):
        read(design_table)


def test_an_infeasible_row_may_leave_its_values_empty_but_no_other_row(tmp_path):
    """A thesis-method row whose search found no design (status "infeasible", as Table 5.2 (c)2) has no values by
    contract; the same empty values in a row that claims a design are damage."""
    rows = [{"group": g, "no": n, "sws_cm": 2.5, "status": "met"} for g in "abc" for n in (1, 2)]
    rows[5] = {"group": "c", "no": 2, "sws_cm": np.nan, "status": "infeasible"}
    path = tmp_path / "table_5_2.csv"
    write_csv(pd.DataFrame(rows), path)
    assert len(read_results_table(path, finite=["sws_cm"], design_rows=True)) == 6
    rows[5]["status"] = "outside family"  # Table 6.1 (c)1: no converged law of the parent family reaches it
    write_csv(pd.DataFrame(rows), path)
    assert len(read_results_table(path, finite=["sws_cm"], design_rows=True)) == 6
    rows[5]["status"] = "not met"
    write_csv(pd.DataFrame(rows), path)
    with pytest.raises(ResultsTableError, match="table_5_2.csv"):
        read_results_table(path, finite=["sws_cm"], design_rows=True)
