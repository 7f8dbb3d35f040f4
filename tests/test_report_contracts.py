"""The report reads every results table against its contract: a damaged table stops it, naming the file.

Each kind of file the report reads is written intact into an output folder, then damaged one way at a time (a row
removed, cut to half its bytes, a NaN in a value column, an empty key or verdict); reading the section (tables
shown, JSON data) or the findings (best-design tables, the envelope) must raise
:class:`qsusp.io.ResultsTableError` naming that file. A row removed is damage only where the contract fixes the rows:
the design tables (groups a, b, c numbered 1..n); a table of free length (a claims list, the envelope's cases) has
no row set to check it against, and its cut or NaN is what is caught.
"""

import numpy as np
import pandas as pd
import pytest
import yaml

from qsusp.io import ResultsTableError, write_csv, write_json
from qsusp.report import build_findings, load_section

DESIGNS = [{"group": g, "no": n, "gamma": 0.2 * n, "sws_cm": sws, "sws_cm_thesis": sws, "rcp": 1.0 + 0.1 * n,
            "rcp_thesis": 1.0 + 0.1 * n, "status": "met"} for g, sws in zip("abc", (1.5, 2.0, 2.5)) for n in (1, 2, 3)]

SECTION = {
    "order": 1, "title": "A chapter", "method": "<p>{{ data['Notes'].runs }} runs</p>",
    "tables": [
        {"name": "Designs", "file": "tables/table_4_1.csv", "key": ["group", "no"], "show": ["gamma"],
         "compare": {"sws_cm": 0.01, "rcp": 0.01}},
        {"name": "Systems", "file": "tables/systems.csv", "key": ["system"], "show": ["ks"],
         "compare": {"gain_pct": {"abs": 1.0}}},
        {"name": "Claims", "file": "tables/claims.csv", "show": ["id", "claim", "value", "holds"]},
        {"name": "Best", "file": "tables/table_5_1_best.csv", "key": ["group", "no"],  # as the best section shows it
         "show": ["targets_met", "rcp_gain_pct"]},
    ],
    "data": [{"name": "Notes", "file": "tables/notes.json"}],
}

#: file -> its intact frame (JSON data apart)
TABLES = {
    "tables/table_4_1.csv": pd.DataFrame(DESIGNS),
    "tables/systems.csv": pd.DataFrame({"system": ["two-mass", "three-mass"], "ks": [1.0e4, 2.0e4],
                                        "gain_pct": [3.0, 5.0], "gain_pct_thesis": [3.0, np.nan]}),
    "tables/claims.csv": pd.DataFrame({"id": ["c1", "c2"], "claim": ["x is small", "y is large"],
                                       "value": [0.05, np.nan], "holds": [True, False]}),
    "tables/table_5_1_best.csv": pd.DataFrame([{**row, "targets_met": True, "rcp_gain_pct": 1.5}
                                               for row in DESIGNS]),
    "tables/envelope.csv": pd.DataFrame({"system": ["passive", "active"], "road": ["A", "B"],
                                         "speed_ms": [20.0, 30.0], "comfort": ["fine", "poor"],
                                         "dtl_ratio": [0.2, 0.3]}),
}

#: (file, damage) -> the column it empties (NaN in a value column, an empty key or verdict)
EMPTIED = {"tables/table_4_1.csv": "rcp", "tables/systems.csv": "gain_pct", "tables/claims.csv": "holds",
           "tables/table_5_1_best.csv": "rcp_gain_pct", "tables/envelope.csv": "speed_ms"}
FIXED_ROWS = ("tables/table_4_1.csv", "tables/table_5_1_best.csv")


@pytest.fixture
def outdir(tmp_path):
    out = tmp_path / "results"
    for name, frame in TABLES.items():
        (out / name).parent.mkdir(parents=True, exist_ok=True)
        write_csv(frame, out / name)
    write_json({"runs": 3}, out / "tables" / "notes.json")
    (tmp_path / "chapter.yaml").write_text(yaml.safe_dump(SECTION))
    return out


def read_all(outdir):
    """What the report reads: the section (its tables and data), then the findings of every input file."""
    section = load_section(outdir.parent / "chapter.yaml", outdir)
    files = [str(outdir / name) for name in TABLES]
    return section, build_findings([section], files, outdir)


def test_the_intact_files_read(outdir):
    section, findings = read_all(outdir)
    assert "3 runs" in section["method"] and len(section["tables"]) == 4
    assert {f.topic for f in findings} >= {"Best designs", "Envelope", "Claims"}


def _damage(path, damage, column):
    lines = path.read_text().splitlines(keepends=True)
    if damage == "row removed":
        path.write_text("".join(lines[:3] + lines[4:]))
    elif damage == "cut in half":
        data = path.read_bytes()
        path.write_bytes(data[:len(data) // 2])
    else:
        frame = pd.read_csv(path)
        frame[column] = frame[column].astype(object)
        frame.loc[1, column] = np.nan
        frame.to_csv(path, index=False)


CASES = [(name, damage) for name in TABLES for damage in ("row removed", "cut in half", "NaN")
         if damage != "row removed" or name in FIXED_ROWS]


@pytest.mark.parametrize("name, damage", CASES, ids=[f"{n.split('/')[-1]}-{d}" for n, d in CASES])
def test_a_damaged_table_stops_the_report_naming_it(outdir, name, damage):
    path = outdir / name
    _damage(path, damage, EMPTIED[name])
    with pytest.raises(ResultsTableError, match=str(path)):
        read_all(outdir)


def test_a_damaged_json_file_stops_the_report_naming_it(outdir):
    path = outdir / "tables" / "notes.json"
    path.write_bytes(path.read_bytes()[:5])
    with pytest.raises(ResultsTableError, match=str(path)):
        read_all(outdir)


def test_an_infeasible_design_row_may_leave_its_compared_values_empty(outdir):
    """A row whose search found no design (status infeasible) has no values by contract: not damage."""
    frame = TABLES["tables/table_4_1.csv"].copy()
    frame.loc[8, ["sws_cm", "rcp", "status"]] = [np.nan, np.nan, "infeasible"]
    write_csv(frame, outdir / "tables" / "designs.csv")
    section, _ = read_all(outdir)
    assert len(section["frames"]["Designs"]) == 9
