"""The road section shows every configured profile, whatever their number."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from qsusp.report import compare_table, read_section_spec

ROAD_SECTION = Path(__file__).resolve().parents[1] / "report" / "sections" / "road.yaml"


@pytest.mark.parametrize("n_profiles", [1, 3, 5, 16])
def test_road_profiles_table_has_one_column_per_profile(n_profiles):
    spec = next(t for t in read_section_spec(ROAD_SECTION)["tables"] if t["name"] == "Road profiles")
    frame = pd.DataFrame({"t": np.arange(10) / 10.0,
                          **{f"profile_{i + 1}": np.full(10, 0.001 * (i + 1)) for i in range(n_profiles)}})
    table = compare_table(frame, spec)
    assert table.header == ["t"] + [f"profile_{i + 1}" for i in range(n_profiles)]
    assert len(table.rows) == min(10, int(spec["max_rows"]))
    assert float(table.rows[0][-1]["text"]) == pytest.approx(0.001 * n_profiles)
